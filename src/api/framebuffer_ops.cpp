// Whole-framebuffer operations: glClear (GL 1.5 § 4.2.3) and the pixel-store parameters
// that lay out client memory (§ 3.6.1, § 4.3.2; glReadPixels is api/pixel_rectangles.cpp).
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "fragment/blend.hpp"
#include "lists/record.hpp"
#include "fragment/raster_state.hpp"
#include "setup/setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace mgl;

namespace mgl::api {
void clear_accum(Context& ctx, const raster::Rect& r);  // api/accum.cpp
}


MGLAPI void APIENTRY mglClear(GLbitfield mask) {
  MGL_COMPILE(mglClear, mask);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  constexpr GLbitfield kValid = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if (mask & ~kValid) return record_error(*ctx, GL_INVALID_VALUE);
  // § 5.2, 5.3: in selection and feedback no fragments are produced (Mesa clears only
  // under GL_RENDER).
  if (ctx->render_mode.mode != GL_RENDER) return;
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
  // Deferred like drawing: a tile command, run in order with the primitives binned (and
  // like them once per colour buffer glDrawBuffer selects).
  if (clear.color || clear.depth || clear.stencil) ctx->bins.add_clear(clear);
  if (mask & GL_ACCUM_BUFFER_BIT) api::clear_accum(*ctx, r);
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
