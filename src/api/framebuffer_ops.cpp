// Whole-framebuffer operations: glClear (GL 1.5 § 4.2.3), glReadPixels (§ 4.3.2) and
// the pixel-store parameters that lay out client memory (§ 3.6.1, § 4.3.2).
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "fragment/blend.hpp"
#include "lists/record.hpp"
#include "raster/raster_state.hpp"
#include "setup/setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace mgl;

namespace mgl::api {
void clear_accum(Context& ctx, const raster::Rect& r);  // api/accum.cpp
}

namespace {

int components(GLenum format) {
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT: case GL_STENCIL_INDEX: return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
  }
}

int type_size(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
  }
}

bool is_packed_type(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
      return true;
    default: return false;
  }
}

// Rounds to nearest with halves towards +infinity, so that 0.0 (exactly -0.5 in the
// signed formula) stores 0, as Mesa stores it.
long long round_half_up(double v) { return static_cast<long long>(std::floor(v + 0.5)); }

// Stores a normalized value by table 4.7 (unsigned: c (2^n - 1); signed:
// ((2^n - 1) c - 1) / 2), rounding to nearest.
void store_normalized(GLenum type, double c, unsigned char* dst) {
  const double x = std::clamp(c, type == GL_FLOAT ? -1e300 : -1.0, type == GL_FLOAT ? 1e300 : 1.0);
  switch (type) {
    case GL_UNSIGNED_BYTE: { const GLubyte v = static_cast<GLubyte>(std::lround(std::max(x, 0.0) * 255.0)); std::memcpy(dst, &v, 1); break; }
    case GL_BYTE: { const GLbyte v = static_cast<GLbyte>(round_half_up((255.0 * x - 1.0) / 2.0)); std::memcpy(dst, &v, 1); break; }
    case GL_UNSIGNED_SHORT: { const GLushort v = static_cast<GLushort>(std::lround(std::max(x, 0.0) * 65535.0)); std::memcpy(dst, &v, 2); break; }
    case GL_SHORT: { const GLshort v = static_cast<GLshort>(round_half_up((65535.0 * x - 1.0) / 2.0)); std::memcpy(dst, &v, 2); break; }
    case GL_UNSIGNED_INT: { const GLuint v = static_cast<GLuint>(std::llround(std::max(x, 0.0) * 4294967295.0)); std::memcpy(dst, &v, 4); break; }
    case GL_INT: { const GLint v = static_cast<GLint>(round_half_up((4294967295.0 * x - 1.0) / 2.0)); std::memcpy(dst, &v, 4); break; }
    default: { const GLfloat v = static_cast<GLfloat>(c); std::memcpy(dst, &v, 4); break; }
  }
}

// Stencil indices are integers, stored without normalization.
void store_integer(GLenum type, unsigned value, unsigned char* dst) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: { const GLubyte v = static_cast<GLubyte>(value); std::memcpy(dst, &v, 1); break; }
    case GL_UNSIGNED_SHORT: case GL_SHORT: { const GLushort v = static_cast<GLushort>(value); std::memcpy(dst, &v, 2); break; }
    case GL_UNSIGNED_INT: case GL_INT: { const GLuint v = value; std::memcpy(dst, &v, 4); break; }
    default: { const GLfloat v = static_cast<GLfloat>(value); std::memcpy(dst, &v, 4); break; }
  }
}

}  // namespace

MGLAPI void APIENTRY mglClear(GLbitfield mask) {
  MGL_COMPILE(mglClear, mask);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  constexpr GLbitfield kValid = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if (mask & ~kValid) return record_error(*ctx, GL_INVALID_VALUE);
  Framebuffer& fb = ctx->framebuffer;
  if (!fb.attached()) return;
  // § 4.2.3: the scissor test bounds the cleared region; the viewport does not. The
  // write masks of § 4.2.2 apply; a buffer masked whole is not touched.
  const raster::Rect r = setup::window_rect(*ctx, false);
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  backend::ClearCommand clear;
  clear.rect = r;
  const std::uint32_t color_mask = fragment::color_write_mask(ctx->blend, ctx->color_buffer.draw_buffer);
  if ((mask & GL_COLOR_BUFFER_BIT) && color_mask != 0) {
    const glm::vec4& c = ctx->color_buffer.clear_color;
    clear.color = true;
    clear.color_value = pack_rgba8(c.r, c.g, c.b, c.a);
    clear.color_mask = color_mask;
  }
  // The depth write mask applies to clears too (§ 4.2.3).
  if ((mask & GL_DEPTH_BUFFER_BIT) && fb.has_depth() && ctx->depth.write_mask) {
    // Mesa packs the clear value rounding to nearest (util_pack_z), fragments truncate.
    clear.depth = true;
    clear.depth_value =
        static_cast<std::uint32_t>(std::llround(std::clamp(ctx->depth.clear, 0.0, 1.0) * fb.depth_max()));
  }
  // The stencil write mask applies too; the value is the clear value's low 8 bits (Mesa's
  // pipe clear and its clear quad's REPLACE both store it so).
  if ((mask & GL_STENCIL_BUFFER_BIT) && fb.has_stencil() && (ctx->stencil.write_mask & 0xFFu) != 0) {
    clear.stencil = true;
    clear.stencil_value = static_cast<std::uint8_t>(ctx->stencil.clear & 0xFF);
    clear.stencil_mask = static_cast<std::uint8_t>(ctx->stencil.write_mask & 0xFFu);
  }
  // Deferred like drawing: a tile command, run in order with the primitives binned.
  if (clear.color || clear.depth || clear.stencil) ctx->bins.add_clear(clear);
  if (mask & GL_ACCUM_BUFFER_BIT) api::clear_accum(*ctx, r);
}

MGLAPI void APIENTRY mglReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                   GLvoid* pixels) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (width < 0 || height < 0) return record_error(*ctx, GL_INVALID_VALUE);
  // § 4.3.2: colour indices cannot be read from an RGBA framebuffer.
  if (format == GL_COLOR_INDEX) return record_error(*ctx, GL_INVALID_OPERATION);
  const int ncomp = components(format);
  if (ncomp == 0) return record_error(*ctx, GL_INVALID_ENUM);
  if (type_size(type) == 0 && !is_packed_type(type) && type != GL_BITMAP) return record_error(*ctx, GL_INVALID_ENUM);
  if (type == GL_BITMAP && format != GL_STENCIL_INDEX) return record_error(*ctx, GL_INVALID_ENUM);
  Framebuffer& fb = ctx->framebuffer;
  if (format == GL_DEPTH_COMPONENT && !fb.has_depth()) return record_error(*ctx, GL_INVALID_OPERATION);
  if (format == GL_STENCIL_INDEX && !fb.has_stencil()) return record_error(*ctx, GL_INVALID_OPERATION);
  // glReadBuffer(GL_NONE): no colour to read (Mesa's "no readbuffer").
  if (format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX && ctx->read_buffer == GL_NONE)
    return record_error(*ctx, GL_INVALID_OPERATION);
  if (type_size(type) == 0) {
    // Packed pixel types and bitmaps arrive with the pixel-rectangle work.
    api::unimplemented("glReadPixels with a packed or bitmap type");
    return;
  }
  if (!pixels || !fb.attached() || width == 0 || height == 0) return;
  api::flush(*ctx);

  const PixelStoreState& ps = ctx->pack;
  const int size = type_size(type);
  const std::size_t group = static_cast<std::size_t>(ncomp) * size;
  const std::size_t row_pixels = static_cast<std::size_t>(ps.row_length > 0 ? ps.row_length : width);
  std::size_t stride = row_pixels * group;
  const std::size_t align = static_cast<std::size_t>(ps.alignment);
  if (static_cast<std::size_t>(size) < align) stride = (stride + align - 1) / align * align;
  auto* base = static_cast<unsigned char*>(pixels) + static_cast<std::size_t>(ps.skip_rows) * stride +
               static_cast<std::size_t>(ps.skip_pixels) * group;

  for (GLsizei j = 0; j < height; ++j) {
    const long fy = static_cast<long>(y) + j;
    if (fy < 0 || fy >= fb.height()) continue;  // outside the window: left undefined (untouched)
    unsigned char* row = base + static_cast<std::size_t>(j) * stride;
    for (GLsizei i = 0; i < width; ++i) {
      const long fx = static_cast<long>(x) + i;
      if (fx < 0 || fx >= fb.width()) continue;
      unsigned char* dst = row + static_cast<std::size_t>(i) * group;
      const int px = static_cast<int>(fx), py = static_cast<int>(fy);
      if (format == GL_DEPTH_COMPONENT) {
        const std::uint32_t d = fb.depth_row(py)[px];
        if (type == GL_UNSIGNED_INT && fb.depth_bits() < 32) {
          // Replicate the high bits into the low ones, so 1.0 reads as 0xFFFFFFFF (Mesa).
          const int bits = fb.depth_bits();
          const GLuint v = bits == 24 ? (d << 8) | (d >> 16) : (d << 16) | d;
          std::memcpy(dst, &v, 4);
        } else if (type == GL_FLOAT) {
          const GLfloat v = static_cast<GLfloat>(static_cast<double>(d) / fb.depth_max());
          std::memcpy(dst, &v, 4);
        } else {
          store_normalized(type, static_cast<double>(d) / fb.depth_max(), dst);
        }
        continue;
      }
      if (format == GL_STENCIL_INDEX) {
        store_integer(type, fb.stencil_row(py)[px], dst);
        continue;
      }
      const std::uint32_t c = fb.color_row(py)[px];
      if ((format == GL_RGBA || format == GL_RGB) && type == GL_UNSIGNED_BYTE) {
        std::memcpy(dst, &c, static_cast<std::size_t>(ncomp));
        continue;
      }
      // Exact fractions c / 255 for the integer types; float reads as Mesa computes them.
      const std::uint32_t ch[4] = {c & 0xFF, (c >> 8) & 0xFF, (c >> 16) & 0xFF, c >> 24};
      double comp[4];
      for (int k = 0; k < 4; ++k)
        comp[k] = type == GL_FLOAT ? static_cast<double>(static_cast<float>(ch[k]) * (1.0f / 255.0f))
                                   : static_cast<double>(ch[k]) / 255.0;
      const double r = comp[0], g = comp[1], b = comp[2], a = comp[3];
      double out[4];
      switch (format) {
        case GL_RED: out[0] = r; break;
        case GL_GREEN: out[0] = g; break;
        case GL_BLUE: out[0] = b; break;
        case GL_ALPHA: out[0] = a; break;
        case GL_LUMINANCE: out[0] = std::min(1.0, r + g + b); break;
        case GL_LUMINANCE_ALPHA: out[0] = std::min(1.0, r + g + b); out[1] = a; break;
        case GL_RGB: out[0] = r; out[1] = g; out[2] = b; break;
        case GL_BGR: out[0] = b; out[1] = g; out[2] = r; break;
        case GL_BGRA: out[0] = b; out[1] = g; out[2] = r; out[3] = a; break;
        default: out[0] = r; out[1] = g; out[2] = b; out[3] = a; break;
      }
      for (int k = 0; k < ncomp; ++k) store_normalized(type, out[k], dst + static_cast<std::size_t>(k) * size);
    }
  }
}

namespace {
void pixel_store(GLenum pname, double value) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const bool pack = pname >= GL_PACK_SWAP_BYTES && pname <= GL_PACK_ALIGNMENT;
  const bool pack3d = pname == GL_PACK_SKIP_IMAGES || pname == GL_PACK_IMAGE_HEIGHT;
  PixelStoreState& ps = (pack || pack3d) ? ctx->pack : ctx->unpack;
  const GLint iv = static_cast<GLint>(std::lround(value));
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_UNPACK_SWAP_BYTES: ps.swap_bytes = value != 0.0; return;
    case GL_PACK_LSB_FIRST: case GL_UNPACK_LSB_FIRST: ps.lsb_first = value != 0.0; return;
    case GL_PACK_ALIGNMENT: case GL_UNPACK_ALIGNMENT:
      if (iv != 1 && iv != 2 && iv != 4 && iv != 8) return record_error(*ctx, GL_INVALID_VALUE);
      ps.alignment = iv;
      return;
    default: break;
  }
  GLint* field = nullptr;
  switch (pname) {
    case GL_PACK_ROW_LENGTH: case GL_UNPACK_ROW_LENGTH: field = &ps.row_length; break;
    case GL_PACK_SKIP_PIXELS: case GL_UNPACK_SKIP_PIXELS: field = &ps.skip_pixels; break;
    case GL_PACK_SKIP_ROWS: case GL_UNPACK_SKIP_ROWS: field = &ps.skip_rows; break;
    case GL_PACK_IMAGE_HEIGHT: case GL_UNPACK_IMAGE_HEIGHT: field = &ps.image_height; break;
    case GL_PACK_SKIP_IMAGES: case GL_UNPACK_SKIP_IMAGES: field = &ps.skip_images; break;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
  if (iv < 0) return record_error(*ctx, GL_INVALID_VALUE);
  *field = iv;
}
}  // namespace

MGLAPI void APIENTRY mglPixelStorei(GLenum pname, GLint param) { pixel_store(pname, param); }
MGLAPI void APIENTRY mglPixelStoref(GLenum pname, GLfloat param) { pixel_store(pname, param); }
