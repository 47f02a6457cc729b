// Blending and the colour write mask (GL 1.5 § 4.1.7, § 4.2.2): glBlendFunc,
// glBlendFuncSeparate (GL 1.4), glBlendEquation and glBlendColor (GL 1.4, from the
// imaging subset), glBlendEquationSeparateEXT (EXT_blend_equation_separate, core in
// GL 2.0), glColorMask. The fragment stage applies them (fragment/blend.hpp).
#include "api/entry.hpp"
#include "lists/record.hpp"
#include "api/unimplemented.hpp"
#include "util/clamp.hpp"

using namespace mgl;

namespace {

// Table 4.1 lists the source and destination factors; SRC_ALPHA_SATURATE is a source
// factor only in GL 1.5 (Mesa also accepts it as a destination factor because it
// exposes ARB_blend_func_extended; miniGL follows the GL 1.5 specification).
bool is_blend_factor(GLenum f, bool source) {
  switch (f) {
    case GL_ZERO: case GL_ONE:
    case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR: case GL_DST_COLOR: case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA: case GL_ONE_MINUS_DST_ALPHA:
    case GL_CONSTANT_COLOR: case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA: case GL_ONE_MINUS_CONSTANT_ALPHA:
      return true;
    case GL_SRC_ALPHA_SATURATE: return source;
    default: return false;
  }
}

bool is_blend_equation(GLenum mode) {
  switch (mode) {
    case GL_FUNC_ADD: case GL_FUNC_SUBTRACT: case GL_FUNC_REVERSE_SUBTRACT: case GL_MIN: case GL_MAX: return true;
    default: return false;
  }
}

}  // namespace

MGLAPI void APIENTRY mglBlendFuncSeparate(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha) {
  MGL_COMPILE(mglBlendFuncSeparate, src_rgb, dst_rgb, src_alpha, dst_alpha);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (!is_blend_factor(src_rgb, true) || !is_blend_factor(dst_rgb, false) || !is_blend_factor(src_alpha, true) ||
      !is_blend_factor(dst_alpha, false))
    return record_error(*ctx, GL_INVALID_ENUM);
  BlendState& b = ctx->blend;
  b.src_rgb = src_rgb;
  b.dst_rgb = dst_rgb;
  b.src_alpha = src_alpha;
  b.dst_alpha = dst_alpha;
}

MGLAPI void APIENTRY mglBlendFunc(GLenum src, GLenum dst) { mglBlendFuncSeparate(src, dst, src, dst); }

MGLAPI void APIENTRY mglBlendEquationSeparateEXT(GLenum mode_rgb, GLenum mode_alpha) {
  MGL_COMPILE(mglBlendEquationSeparateEXT, mode_rgb, mode_alpha);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (!is_blend_equation(mode_rgb) || !is_blend_equation(mode_alpha)) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->blend.equation_rgb = mode_rgb;
  ctx->blend.equation_alpha = mode_alpha;
}

MGLAPI void APIENTRY mglBlendEquation(GLenum mode) { mglBlendEquationSeparateEXT(mode, mode); }

MGLAPI void APIENTRY mglBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  MGL_COMPILE(mglBlendColor, r, g, b, a);
  if (Context* ctx = api::context_changing(dirty::kRaster))
    ctx->blend.color = glm::vec4(clamp_unit(r), clamp_unit(g), clamp_unit(b), clamp_unit(a));
}

MGLAPI void APIENTRY mglColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  MGL_COMPILE(mglColorMask, r, g, b, a);
  if (Context* ctx = api::context_changing(dirty::kRaster))
    ctx->blend.color_mask = {r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE};
}
