// Pixel rectangles: glDrawPixels (GL 1.5 § 3.6.4-3.6.5) and glReadPixels (§ 4.3.2). The
// conversions are pixel/'s: the formats and layout of client memory (pixel_format.hpp),
// unpacking (unpack.hpp) and packing (pack.hpp), the pixel transfer operations
// (transfer.hpp); the drawing is a tile command (raster/pixels.hpp).
//
// glDrawPixels follows Mesa's state tracker (st_cb_drawpixels.c), which draws the image
// as a NEAREST-sampled texture on a quad: the raster position rounded by lroundf, the
// quad [x, x + w zoom_x] x [y, y + h zoom_y] through llvmpipe's snapping and fill rule,
// the colour's scale and bias in the fragment shader (a multiply, then an add, each
// rounded: fusing them made 5 pixels of drawpixels_transfer, scale 1/3, differ), the colour
// maps through its 256x256 RGBA8 map texture, depth scale and bias on the CPU at upload,
// stencil images written under the stencil write mask alone.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "pixel/bitmap.hpp"
#include "pixel/depth.hpp"
#include "pixel/pack.hpp"
#include "pixel/pixel_format.hpp"
#include "pixel/transfer.hpp"
#include "pixel/unpack.hpp"
#include "fragment/blend.hpp"
#include "lists/record.hpp"
#include "raster/pixels.hpp"
#include "pipeline/validate.hpp"
#include "surface/framebuffer.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <new>
#include <vector>

using namespace mgl;

namespace {

// Mesa's _mesa_clip_readpixels: the rectangle cut to the buffer, the skips advanced by
// what was cut; a row length of 0 becomes the width asked for, so rows keep their stride.
bool clip_to_buffer(const Framebuffer& fb, GLint& x, GLint& y, GLsizei& w, GLsizei& h, PixelStoreState& ps) {
  if (ps.row_length == 0) ps.row_length = w;
  long long x0 = x, y0 = y, x1 = x0 + w, y1 = y0 + h;
  // The skips added in 64 bits and kept to GLint's range (only a skip already near INT_MAX
  // gets there).
  const auto skip = [](GLint s, long long by) { return GLint(std::min<long long>(s + by, INT_MAX)); };
  if (x0 < 0) {
    ps.skip_pixels = skip(ps.skip_pixels, -x0);
    x0 = 0;
  }
  if (y0 < 0) {
    ps.skip_rows = skip(ps.skip_rows, -y0);
    y0 = 0;
  }
  x1 = std::min<long long>(x1, fb.width());
  y1 = std::min<long long>(y1, fb.height());
  if (x1 <= x0 || y1 <= y0) return false;
  x = GLint(x0);
  y = GLint(y0);
  w = GLsizei(x1 - x0);
  h = GLsizei(y1 - y0);
  return true;
}

constexpr GLsizei kMaxDrawPixelsSize = 16384;

// The values unpack_image gives a width x height image of `format`.
std::size_t image_values(GLenum format, GLsizei width, GLsizei height) {
  if (width <= 0 || height <= 0) return 0;
  const std::size_t per = format == GL_STENCIL_INDEX || format == GL_COLOR_INDEX ? 1 : format == GL_DEPTH_COMPONENT ? 2 : 4;
  return per * std::size_t(width) * std::size_t(height);
}

// Mesa's lroundf: halves away from zero; huge or NaN positions give LONG_MIN (x86-64).
long round_position(float v) { return std::fabs(v) < 1e18f ? std::lround(v) : LONG_MIN; }

// The pixels whose centres lie in [a, b) along x (left edge in, right edge out, as
// llvmpipe's fill rule with its 1/256 snapping decides for the quad).
void covered_columns(float a, float b, int& lo, int& hi) {
  const float l = std::min(a, b), r = std::max(a, b);
  const double sl = std::nearbyint((double(l) - 0.5) * 256.0), sr = std::nearbyint((double(r) - 0.5) * 256.0);
  lo = int(std::clamp(std::ceil(sl / 256.0), -1e9, 1e9));
  hi = int(std::clamp(std::ceil(sr / 256.0), -1e9, 1e9));
}

// Along GL's y: the quad is drawn y-down (row yd = H - y), where the bottom edge (GL's
// lower one) is in and the top edge out.
void covered_rows(float a, float b, int fb_height, int& lo, int& hi) {
  const float top = float(fb_height) - std::max(a, b), bottom = float(fb_height) - std::min(a, b);
  const double st = std::nearbyint((double(top) - 0.5) * 256.0), sb = std::nearbyint((double(bottom) - 0.5) * 256.0);
  // y-down rows r with st < 256 r <= sb; GL row = H - 1 - r.
  const int r0 = int(std::clamp(std::floor(st / 256.0) + 1.0, -1e9, 1e9));
  const int r1 = int(std::clamp(std::floor(sb / 256.0), -1e9, 1e9));
  lo = fb_height - 1 - r1;
  hi = fb_height - r0;
}

// Mesa's colour map texture (st_atom_pixeltransfer.c load_color_map_texture): entry i
// of 256 is map[floor(i size / 256)] in 8 bits; a component c reads entry
// clamp(floor(256 c), 0, 255) (NEAREST, clamped to the edge).
float map_color(const PixelMap& m, float c) {
  const float t = c * 256.0f;
  const int i = !(t > 0.0f) ? 0 : t >= 255.0f ? 255 : int(t);
  const int k = i * m.size / 256;
  return float(float_to_unorm<8>(m.values[std::size_t(k)])) * (1.0f / 255.0f);
}

// The image's values where pixels come from: a client image unpacked (glDrawPixels) or
// the framebuffer read back (glCopyPixels).
struct Source {
  const float* values = nullptr;           // 4 per pixel (colour) or 1 (indices, depth)
  const std::uint32_t* rgba8 = nullptr;    // glCopyPixels' colour
  const std::uint8_t* stencil = nullptr;   // glCopyPixels' stencil, already transferred
  bool copy = false;
};

// Bins the command drawing a width x height image at the raster position (§ 3.6.4's
// rasterization, § 4.3.3's for glCopyPixels). `format` is the image's (GL_RGBA for a
// colour copy), `type` its client type (GL_UNSIGNED_BYTE for a copy). A raw copy (a blit)
// writes only the pixels in `only`.
void draw_image(Context& context, GLsizei width, GLsizei height, GLenum format, GLenum type, const Source& src,
                bool raw = false, const raster::Rect* only = nullptr) {
  Context* ctx = &context;
  Framebuffer& fb = ctx->framebuffer;
  const RasterPosState& rp = ctx->current.raster;
  const long lx = round_position(rp.position.x), ly = round_position(rp.position.y);
  if (lx < -(1l << 30) || lx > (1l << 30) || ly < -(1l << 30) || ly > (1l << 30)) return;
  const PixelTransferState& t = ctx->pixel;
  const float* image = src.values;
  raster::DrawPixelsCommand cmd;
  cmd.raw = raw;
  cmd.state = validate(*ctx).setup.state;
  cmd.state.color_sum = false;  // the quad carries no secondary colour
  fragment::derive_choices(cmd.state, ctx->framebuffer);
  cmd.x = int(lx);
  cmd.y = int(ly);
  cmd.zoom_x = t.zoom_x;
  cmd.zoom_y = t.zoom_y;
  cmd.width = width;
  cmd.height = height;
  // The quad's z to normalized coordinates and back through a 0.5/0.5 viewport, the
  // second step fused in the draw module's generated code (as for glBitmap).
  cmd.z = std::fma(rp.position.z * 2.0f - 1.0f, 0.5f, 0.5f);
  for (int k = 0; k < 4; ++k) cmd.texcoord[k] = ctx->current.texcoord[0][k];
  // A depth copy is coloured by the current colour, a depth image by the raster colour.
  for (int k = 0; k < 4; ++k) cmd.color[k] = src.copy ? ctx->current.color[k] : rp.color[k];
  covered_columns(float(cmd.x), float(cmd.x) + float(width) * t.zoom_x, cmd.covered.x0, cmd.covered.x1);
  covered_rows(float(cmd.y), float(cmd.y) + float(height) * t.zoom_y, fb.height(), cmd.covered.y0, cmd.covered.y1);
  if (only)
    cmd.covered = {std::max(cmd.covered.x0, only->x0), std::max(cmd.covered.y0, only->y0),
                   std::min(cmd.covered.x1, only->x1), std::min(cmd.covered.y1, only->y1)};
  const raster::Rect window = setup::window_rect(*ctx, false);
  const raster::Rect r{std::max(cmd.covered.x0, window.x0), std::max(cmd.covered.y0, window.y0),
                       std::min(cmd.covered.x1, window.x1), std::min(cmd.covered.y1, window.y1)};
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  const std::size_t n = std::size_t(width) * std::size_t(height);
  if (format == GL_STENCIL_INDEX) {
    cmd.kind = raster::DrawPixelsCommand::Kind::stencil;
    cmd.stencil_write_mask = std::uint8_t(ctx->stencil.write_mask & 0xFFu);
    auto* s = static_cast<std::uint8_t*>(ctx->bins.add_payload(n));
    if (src.stencil) std::memcpy(s, src.stencil, n);
    // The index's low 8 bits; GL_MAP_STENCIL on the texture upload, which copies
    // GL_UNSIGNED_BYTE data as it is. The index shift and offset never apply.
    const PixelMap& m = ctx->pixel_maps[GL_PIXEL_MAP_S_TO_S];
    const bool map = t.map_stencil && type != GL_UNSIGNED_BYTE;
    for (std::size_t i = 0; i < n && !src.stencil; ++i) {
      std::uint8_t v = std::uint8_t(std::uint32_t(image[i]));
      if (map) {
        const float f = m.values[v & std::uint32_t(m.size - 1)];
        v = std::uint8_t(pixel::trunc_u64(f));  // (GLuint) of the entry, as x86-64 converts it
      }
      s[i] = v;
    }
    cmd.stencil = s;
  } else if (format == GL_DEPTH_COMPONENT) {
    cmd.kind = raster::DrawPixelsCommand::Kind::depth;
    auto* d = static_cast<float*>(ctx->bins.add_payload(n * sizeof(float)));
    const bool scale_bias = t.depth_scale != 1.0f || t.depth_bias != 0.0f;
    const auto transfer = [&](float v) {
      v = v * t.depth_scale + t.depth_bias;
      return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (src.copy)  // the depth buffer as llvmpipe samples it, then § 4.3.3's transfer
        d[i] = scale_bias ? transfer(image[i]) : image[i];
      else  // an image: unpack_image's pair (Mesa's value, the depth drawn without transfer)
        d[i] = scale_bias ? pixel::drawpixels_depth(type, transfer(image[2 * i])) : image[2 * i + 1];
    }
    cmd.depth = d;
  } else {
    cmd.kind = raster::DrawPixelsCommand::Kind::color;
    const bool scale_bias = format != GL_COLOR_INDEX && t.scale_or_bias();
    const bool map = format != GL_COLOR_INDEX && t.map_color;
    if (src.rgba8 && !scale_bias && !map) {
      auto* c = static_cast<std::uint32_t*>(ctx->bins.add_payload(n * 4));
      std::memcpy(c, src.rgba8, n * 4);
      cmd.rgba8 = c;
    } else if (src.rgba8) {
      auto* c = static_cast<float*>(ctx->bins.add_payload(n * 4 * sizeof(float)));
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < 4; ++k) {
          float v = float((src.rgba8[i] >> (8 * k)) & 0xFFu) * (1.0f / 255.0f);
          if (scale_bias) v = v * t.scale[k] + t.bias[k];
          if (map) v = map_color(ctx->pixel_maps[GLenum(GL_PIXEL_MAP_R_TO_R + k)], v);
          c[4 * i + k] = v;
        }
      cmd.rgba = c;
    } else if (format == GL_COLOR_INDEX || (!scale_bias && !map && type == GL_UNSIGNED_BYTE)) {
      // Exact in 8 bits: colour indices through the I_TO_* maps into Mesa's RGBA8
      // texture, 8-bit colours as they are.
      auto* c = static_cast<std::uint32_t*>(ctx->bins.add_payload(n * 4));
      const auto& maps = ctx->pixel_maps;
      for (std::size_t i = 0; i < n; ++i) {
        if (format == GL_COLOR_INDEX) {
          const std::uint32_t k = std::uint32_t(image[i]);
          const auto at = [&](GLenum name) {
            const PixelMap& m = maps[name];
            return m.values[k & std::uint32_t(m.size - 1)];
          };
          c[i] = pack_rgba8(at(GL_PIXEL_MAP_I_TO_R), at(GL_PIXEL_MAP_I_TO_G), at(GL_PIXEL_MAP_I_TO_B),
                            at(GL_PIXEL_MAP_I_TO_A));
        } else {
          c[i] = pack_rgba8(image[4 * i], image[4 * i + 1], image[4 * i + 2], image[4 * i + 3]);
        }
      }
      cmd.rgba8 = c;
    } else {
      auto* c = static_cast<float*>(ctx->bins.add_payload(n * 4 * sizeof(float)));
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < 4; ++k) {
          float v = image[4 * i + k];
          if (scale_bias) v = v * t.scale[k] + t.bias[k];
          if (map) v = map_color(ctx->pixel_maps[GLenum(GL_PIXEL_MAP_R_TO_R + k)], v);
          c[4 * i + k] = v;
        }
      cmd.rgba = c;
    }
  }
  ctx->bins.add_command_object(r, raster::run_draw_pixels, false, cmd);
}

// glDrawPixels' checks in Mesa's order; true when there is something to draw.
bool draw_pixels_begins(Context& ctx, GLsizei width, GLsizei height, GLenum format, GLenum type) {
  if (width < 0 || height < 0) return record_error(ctx, GL_INVALID_VALUE), false;
  if (const GLenum e = pixel::check_format_and_type(format, type); e != GL_NO_ERROR) return record_error(ctx, e), false;
  const Framebuffer& fb = ctx.framebuffer;
  if ((format == GL_STENCIL_INDEX && !fb.has_stencil()) || (format == GL_DEPTH_COMPONENT && !fb.has_depth()))
    return record_error(ctx, GL_INVALID_OPERATION), false;
  const RasterPosState& rp = ctx.current.raster;
  if (!rp.valid) return false;
  // § 5.3: the raster position as a GL_DRAW_PIXEL_TOKEN vertex, whatever the size (Mesa).
  if (ctx.render_mode.mode == GL_FEEDBACK)
    ctx.render_mode.feedback.write_pixel_token(GL_DRAW_PIXEL_TOKEN, &rp.position[0], &rp.color[0], &rp.texcoord[0][0]);
  if (ctx.render_mode.mode != GL_RENDER) return false;
  return width > 0 && height > 0 && fb.attached();
}

// glDrawPixels with its image already unpacked (at compile time in a list, § 5.4).
void draw_pixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const float* image) {
  const Context* current = current_context();
  const bool recording = current && current->lists.recording();
  MGL_COMPILE(draw_pixels, width, height, format, type,
              lists::copy(image, image && recording ? image_values(format, width, height) : 0));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || !draw_pixels_begins(*ctx, width, height, format, type) || !image) return;
  Source src;
  src.values = image;
  try {
    draw_image(*ctx, width, height, format, type, src);
  } catch (const std::bad_alloc&) {
    record_error(*ctx, GL_OUT_OF_MEMORY);  // the image's payload (§ 2.5: no exception through GL)
  }
}

// Whether glCopyPixels of colour may be a blit, as Mesa's is (st_cb_drawpixels.c
// blit_copy_pixels): zoom 1, one colour buffer drawn, and no state that would change the
// copied values. Mesa's blit also ignores the colour mask, which § 4.3.3 applies: miniGL
// blits only without one.
bool copy_is_blit(const Context& ctx) {
  const bool depth_ok = !ctx.enabled[GL_DEPTH_TEST] || (ctx.depth.func == GL_ALWAYS && !ctx.depth.write_mask);
  const bool stencil_ok = !ctx.enabled[GL_STENCIL_TEST] ||
                          (ctx.stencil.fail == GL_KEEP && ctx.stencil.zfail == GL_KEEP && ctx.stencil.zpass == GL_KEEP);
  // Under an active occlusion query Mesa draws the copy as a quad, whose fragments the
  // query counts (run_draw_pixels counts the blit's pixels too).
  return ctx.queries.samples_passed == 0 && ctx.framebuffer.draw_color_count() == 1 && ctx.pixel.zoom_x == 1.0f && ctx.pixel.zoom_y == 1.0f &&
         !pixel::rgba_transfer(ctx.pixel) &&
         !ctx.enabled[GL_BLEND] && !ctx.enabled[GL_ALPHA_TEST] &&
         (!ctx.enabled[GL_COLOR_LOGIC_OP] || ctx.logic_op.op == GL_COPY) && depth_ok && !ctx.enabled[GL_FOG] &&
         stencil_ok && fragment::color_write_mask(ctx.blend, ctx.color_buffer.draw_buffer) == 0xFFFFFFFFu;
}

}  // namespace

MGLAPI void APIENTRY mglDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  Context* ctx = api::context();
  if (!ctx) return;
  try {
  // RGBA bytes without transfer outside a list: the rows as they are, RGBA8 texels.
  if (format == GL_RGBA && type == GL_UNSIGNED_BYTE && pixels && !ctx->lists.recording() &&
      width <= kMaxDrawPixelsSize && height <= kMaxDrawPixelsSize &&
      !pixel::rgba_transfer(ctx->pixel) && !ctx->inside_begin_end()) {
    if (ctx->batch_pending) pipeline::draw_pending_vertices(*ctx);
    if (!draw_pixels_begins(*ctx, width, height, format, type)) return;
    const pixel::PixelDesc desc = *pixel::client_desc(format, type);
    const pixel::ImageLayout layout = pixel::image_layout(ctx->unpack, desc, width, height, 2);
    // Kept between calls up to 4 MiB (1024 x 1024 texels); a larger image's is let go.
    thread_local std::vector<std::uint32_t> rgba8;
    if (rgba8.capacity() > (std::size_t(1) << 20)) std::vector<std::uint32_t>().swap(rgba8);
    rgba8.resize(std::size_t(width) * std::size_t(height));
    for (GLsizei y = 0; y < height; ++y)
      std::memcpy(rgba8.data() + std::size_t(y) * std::size_t(width),
                  static_cast<const std::uint8_t*>(pixels) + layout.offset + std::size_t(y) * layout.row_stride,
                  std::size_t(width) * 4);
    Source src;
    src.rgba8 = rgba8.data();
    draw_image(*ctx, width, height, format, type, src);
    return;
  }
  const bool decodable = width > 0 && height > 0 && pixels &&
                         pixel::check_format_and_type(format, type) == GL_NO_ERROR;
  // Mesa's clamp_size: an image wider or taller than llvmpipe's largest texture (16384)
  // is cut to it, rows keeping their length.
  PixelStoreState unpack = ctx->unpack;
  if (width > kMaxDrawPixelsSize) {
    if (unpack.row_length == 0) unpack.row_length = width;
    width = kMaxDrawPixelsSize;
  }
  height = std::min(height, kMaxDrawPixelsSize);
  std::vector<float> image;
  if (decodable) image = pixel::unpack_image(unpack, format, type, width, height, pixels);
  draw_pixels(width, height, format, type, decodable ? image.data() : nullptr);
  } catch (const std::bad_alloc&) {
    record_error(*ctx, GL_OUT_OF_MEMORY);  // § 2.5: no exception through GL
  }
}

// glCopyPixels (§ 4.3.3): the source rectangle read back as it is now (the bins are
// flushed), then drawn as glDrawPixels draws: colour through the pixel transfer and the
// fragment operations (or Mesa's blit, which writes every channel), depth coloured by
// the current colour, stencil under the write mask. Unlike Mesa, the depth scale and
// bias and the stencil index shift, offset and map apply, as § 4.3.3 says.
MGLAPI void APIENTRY mglCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  MGL_COMPILE(mglCopyPixels, x, y, width, height, type);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  try {
  if (width < 0 || height < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL) return record_error(*ctx, GL_INVALID_ENUM);
  Framebuffer& fb = ctx->framebuffer;
  if ((type == GL_DEPTH && !fb.has_depth()) || (type == GL_STENCIL && !fb.has_stencil()))
    return record_error(*ctx, GL_INVALID_OPERATION);
  if (type == GL_COLOR && ctx->read_buffer == GL_NONE) return record_error(*ctx, GL_INVALID_OPERATION);
  const RasterPosState& rp = ctx->current.raster;
  if (!rp.valid) return;
  // § 5.3: a GL_COPY_PIXEL_TOKEN vertex, for a copy of some size (Mesa).
  if (ctx->render_mode.mode == GL_FEEDBACK && width > 0 && height > 0)
    ctx->render_mode.feedback.write_pixel_token(GL_COPY_PIXEL_TOKEN, &rp.position[0], &rp.color[0], &rp.texcoord[0][0]);
  if (ctx->render_mode.mode != GL_RENDER) return;
  if (width == 0 || height == 0 || !fb.attached()) return;
  api::flush(*ctx);
  // The source cut to the buffer; the rest of the image (Mesa: an uninitialized texture) is 0.
  // Nothing of it inside: nothing drawn (st_CopyPixels returns).
  const long long sx0 = std::max<long long>(x, 0), sy0 = std::max<long long>(y, 0);
  const long long sx1 = std::min<long long>(x + (long long)width, fb.width());
  const long long sy1 = std::min<long long>(y + (long long)height, fb.height());
  if (sx1 <= sx0 || sy1 <= sy0) return;
  // glDrawPixels' largest image (16384 x 16384) and glBitmap's: beyond it, GL_OUT_OF_MEMORY.
  const std::size_t n = std::size_t(width) * std::size_t(height);
  if (n > std::size_t(kMaxDrawPixelsSize) * std::size_t(kMaxDrawPixelsSize)) return record_error(*ctx, GL_OUT_OF_MEMORY);
  Source src;
  src.copy = true;
  std::vector<std::uint32_t> rgba8;
  std::vector<float> values;
  std::vector<std::uint8_t> stencil;
  if (type == GL_COLOR) rgba8.assign(n, 0);
  if (type == GL_DEPTH) values.assign(n, 0.0f);
  if (type == GL_STENCIL) stencil.assign(n, 0);
  for (long long sy = sy0; sy < sy1; ++sy)
    for (long long sx = sx0; sx < sx1; ++sx) {
      const std::size_t i = std::size_t(sy - y) * std::size_t(width) + std::size_t(sx - x);
      if (type == GL_COLOR) rgba8[i] = fb.read_row(int(sy))[sx];
      if (type == GL_DEPTH) values[i] = pixel::sampled_depth(fb.depth_row(int(sy))[sx], fb.depth_bits());
      if (type == GL_STENCIL) stencil[i] = fb.stencil_row(int(sy))[sx];
    }
  if (type == GL_STENCIL && ctx->pixel.stencil_transfer())
    pixel::transfer_stencil(ctx->pixel, ctx->pixel_maps, stencil.data(), n);
  src.rgba8 = rgba8.empty() ? nullptr : rgba8.data();
  src.values = values.empty() ? nullptr : values.data();
  src.stencil = stencil.empty() ? nullptr : stencil.data();
  const GLenum format = type == GL_COLOR ? GL_RGBA : type == GL_DEPTH ? GL_DEPTH_COMPONENT : GL_STENCIL_INDEX;
  bool raw = false;
  raster::Rect only{};
  if (type == GL_COLOR && copy_is_blit(*ctx)) {
    // Mesa blits unless the clipped source and destination overlap; its blit writes the
    // clipped source's pixels only.
    const long dx = round_position(ctx->current.raster.position.x), dy = round_position(ctx->current.raster.position.y);
    const long long dx0 = dx + (sx0 - x), dy0 = dy + (sy0 - y);
    const long long dx1 = dx0 + (sx1 - sx0), dy1 = dy0 + (sy1 - sy0);
    raw = !(dx0 < sx1 && sx0 < dx1 && dy0 < sy1 && sy0 < dy1);
    const auto to_int = [](long long v) { return int(std::clamp<long long>(v, INT_MIN, INT_MAX)); };
    only = {to_int(dx0), to_int(dy0), to_int(dx1), to_int(dy1)};
  }
  draw_image(*ctx, width, height, format, GL_UNSIGNED_BYTE, src, raw, raw ? &only : nullptr);
  } catch (const std::bad_alloc&) {
    record_error(*ctx, GL_OUT_OF_MEMORY);  // § 2.5: no exception through GL
  }
}

MGLAPI void APIENTRY mglReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                   GLvoid* pixels) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  // Mesa's order: the size, the buffer the format reads, then the format and type.
  if (width < 0 || height < 0) return record_error(*ctx, GL_INVALID_VALUE);
  Framebuffer& fb = ctx->framebuffer;
  if (format == GL_DEPTH_COMPONENT && !fb.has_depth()) return record_error(*ctx, GL_INVALID_OPERATION);
  if (format == GL_STENCIL_INDEX && !fb.has_stencil()) return record_error(*ctx, GL_INVALID_OPERATION);
  if (const GLenum e = pixel::check_format_and_type(format, type); e != GL_NO_ERROR) return record_error(*ctx, e);
  // § 4.3.2: colour indices cannot be read from an RGBA framebuffer.
  if (format == GL_COLOR_INDEX) return record_error(*ctx, GL_INVALID_OPERATION);
  // glReadBuffer(GL_NONE): no colour to read (Mesa's "no readbuffer").
  if (format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX && ctx->read_buffer == GL_NONE)
    return record_error(*ctx, GL_INVALID_OPERATION);
  if (!pixels || !fb.attached()) return;
  PixelStoreState ps = ctx->pack;
  if (!clip_to_buffer(fb, x, y, width, height, ps)) return;
  api::flush(*ctx);

  auto* base = static_cast<std::uint8_t*>(pixels);
  const std::size_t n = std::size_t(width);
  if (type == GL_BITMAP) {
    // Stencil indices as bits, set where the transferred index is not 0 (Mesa 22.3.6
    // prints "Unsupported format/type" and loops for minutes here).
    std::vector<std::uint8_t> s(n * std::size_t(height));
    for (GLsizei j = 0; j < height; ++j)
      pixel::pack_stencil_row(ctx->pixel, ctx->pixel_maps, fb.stencil_row(y + j) + x, n, GL_UNSIGNED_BYTE,
                              s.data() + std::size_t(j) * n);
    pixel::pack_bitmap(ps, s.data(), width, height, base);
    return;
  }
  const bool index_or_depth = format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX;
  const pixel::PixelDesc desc = *pixel::client_desc(index_or_depth ? GL_DEPTH_COMPONENT : format, type);
  const pixel::ImageLayout layout = pixel::image_layout(ps, desc, width, height, 2);
  for (GLsizei j = 0; j < height; ++j) {
    std::uint8_t* row = base + layout.offset + std::size_t(j) * layout.row_stride;
    if (format == GL_DEPTH_COMPONENT)
      pixel::pack_depth_row(ctx->pixel, fb.depth_row(y + j) + x, fb.depth_bits(), n, type, ps.swap_bytes, row);
    else if (format == GL_STENCIL_INDEX)
      pixel::pack_stencil_row(ctx->pixel, ctx->pixel_maps, fb.stencil_row(y + j) + x, n, type, row);
    else
      pixel::pack_color_row(ctx->pixel, ctx->pixel_maps, reinterpret_cast<const std::uint8_t*>(fb.read_row(y + j) + x),
                            n, format, desc, row);
    if (ps.swap_bytes) pixel::swap_bytes(row, desc, n);
  }
}
