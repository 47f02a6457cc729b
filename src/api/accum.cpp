// The accumulation buffer (GL 1.5 § 4.2.4): glAccum and glClearAccum, and its part of
// glClear. Like Mesa (accum.c), on the application thread after a flush, over the
// drawable cut by the scissor box, in Mesa's storage: RGBA16_SNORM, a channel v meaning
// v / 32767, every conversion a truncation and every sum wrapping in 16 bits (Mesa adds
// into GLshort without saturating). RETURN converts as a colour write does and honours
// the colour mask only; no per-fragment operation applies.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "fragment/blend.hpp"
#include "setup/setup.hpp"

#include <algorithm>
#include <cstdint>

using namespace mgl;

namespace {

// (GLshort) f, as C converts on x86-64: truncation through a 32-bit integer, then the
// low 16 bits (out-of-range values are Mesa's undefined behaviour; this is what it does).
std::int32_t to_int(float f) {
  if (!(f > -2147483648.0f && f < 2147483648.0f)) return INT32_MIN;  // cvttss2si's indefinite value
  return static_cast<std::int32_t>(f);
}
std::int16_t to_short(float f) { return static_cast<std::int16_t>(to_int(f)); }

// Mesa's FLOAT_TO_SHORT, ((GLint) (65535 * f) - 1) / 2, with the subtraction wrapping as
// it does on x86-64 (a NaN clear value, which glClearAccum keeps, reaches it).
std::int16_t float_to_short(float f) {
  const auto i = static_cast<std::int32_t>(static_cast<std::uint32_t>(to_int(65535.0f * f)) - 1u);
  return static_cast<std::int16_t>(i / 2);
}

std::int16_t wrap_add(std::int16_t a, std::int16_t b) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(static_cast<std::uint16_t>(a) + static_cast<std::uint16_t>(b)));
}

float unorm8_to_float(std::uint32_t byte) { return static_cast<float>(byte) * (1.0f / 255.0f); }

}  // namespace

namespace mgl::api {

// glClear's accumulation part: FLOAT_TO_SHORT of the clamped clear value over the
// scissored drawable (the colour mask does not apply). Draws never touch this buffer
// and glAccum flushes first, so it is cleared at once rather than binned.
void clear_accum(Context& ctx, const raster::Rect& r) {
  Framebuffer& fb = ctx.framebuffer;
  if (!fb.has_accum()) return;
  std::int16_t v[4];
  for (int c = 0; c < 4; ++c)
    v[c] = float_to_short(ctx.accum.clear[c]);
  for (int y = r.y0; y < r.y1; ++y) {
    std::int16_t* row = fb.accum_row(y);
    for (int x = r.x0; x < r.x1; ++x) std::copy_n(v, 4, row + 4 * x);
  }
}

}  // namespace mgl::api

MGLAPI void APIENTRY mglClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  MGL_COMPILE(mglClearAccum, r, g, b, a);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const auto c = [](float v) { return v < -1.0f ? -1.0f : v > 1.0f ? 1.0f : v; };  // Mesa's CLAMP: NaN stays
  ctx->accum.clear = glm::vec4(c(r), c(g), c(b), c(a));
}

MGLAPI void APIENTRY mglAccum(GLenum op, GLfloat value) {
  MGL_COMPILE(mglAccum, op, value);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD)
    return record_error(*ctx, GL_INVALID_ENUM);
  Framebuffer& fb = ctx->framebuffer;
  if (!fb.has_accum()) return record_error(*ctx, GL_INVALID_OPERATION);
  if (ctx->render_mode.mode != GL_RENDER) return;  // as glClear (Mesa's accum.c)
  if (!fb.attached()) return;
  const raster::Rect r = setup::window_rect(*ctx, false);
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  api::flush(*ctx);
  switch (op) {
    case GL_ADD:
    case GL_MULT: {
      // Mesa skips the identities: ADD 0 and MULT 1.
      if (op == GL_ADD ? value == 0.0f : value == 1.0f) return;
      const std::int16_t incr = to_short(value * 32767.0f);
      for (int y = r.y0; y < r.y1; ++y) {
        std::int16_t* acc = fb.accum_row(y) + 4 * r.x0;
        for (int i = 0; i < 4 * (r.x1 - r.x0); ++i)
          acc[i] = op == GL_ADD ? wrap_add(acc[i], incr) : to_short(static_cast<float>(acc[i]) * value);
      }
      return;
    }
    case GL_ACCUM:
    case GL_LOAD: {
      if (op == GL_ACCUM && value == 0.0f) return;
      if (ctx->read_buffer == GL_NONE) return;  // no colour to read: Mesa does nothing
      const float scale = value * 32767.0f;
      for (int y = r.y0; y < r.y1; ++y) {
        std::int16_t* acc = fb.accum_row(y);
        const std::uint32_t* color = fb.read_row(y);
        for (int x = r.x0; x < r.x1; ++x)
          for (int c = 0; c < 4; ++c) {
            const std::int16_t v = to_short(unorm8_to_float((color[x] >> (8 * c)) & 0xFFu) * scale);
            std::int16_t& a = acc[4 * x + c];
            a = op == GL_LOAD ? v : wrap_add(a, v);
          }
      }
      return;
    }
    default: {  // GL_RETURN
      const float scale = value / 32767.0f;
      const std::uint32_t mask = fragment::color_write_mask(ctx->blend, ctx->color_buffer.draw_buffer);
      // Into each colour buffer drawing writes (accum.c's loop over _NumColorDrawBuffers).
      for (int i = 0; i < fb.draw_color_count(); ++i) {
        fb.draw_color(i);
        for (int y = r.y0; y < r.y1; ++y) {
          const std::int16_t* acc = fb.accum_row(y);
          std::uint32_t* color = fb.color_row(y);
          for (int x = r.x0; x < r.x1; ++x) {
            const std::int16_t* a = acc + 4 * x;
            const std::uint32_t v = pack_rgba8(a[0] * scale, a[1] * scale, a[2] * scale, a[3] * scale);
            color[x] = (v & mask) | (color[x] & ~mask);
          }
        }
      }
      fb.draw_color(0);
      return;
    }
  }
}
