// The per-fragment tests and operations that have state of their own: glAlphaFunc
// (GL 1.5 § 4.1.4), glStencilFunc, glStencilOp, glStencilMask, glClearStencil
// (§ 4.1.5, § 4.2.2, § 4.2.3), glLogicOp (§ 4.1.10), and the colour-index commands an
// RGBA context accepts (glIndex*, glIndexMask, glClearIndex), which change their state
// and nothing else, as in Mesa. The fragment stages apply them (fragment/stages.hpp).
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "util/clamp.hpp"

#include <cmath>

using namespace mgl;

namespace {

bool is_comparison_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

bool is_stencil_op(GLenum op) {
  switch (op) {
    case GL_KEEP: case GL_ZERO: case GL_REPLACE: case GL_INCR: case GL_DECR: case GL_INVERT:
    case GL_INCR_WRAP: case GL_DECR_WRAP:
      return true;
    default: return false;
  }
}

void set_index(GLfloat c) {
  MGL_COMPILE(set_index, c);
  if (Context* ctx = api::context()) ctx->current.index = c;
}

template <typename T>
GLfloat f(T v) {
  return static_cast<GLfloat>(v);
}

}  // namespace

MGLAPI void APIENTRY mglAlphaFunc(GLenum func, GLclampf ref) {
  MGL_COMPILE(mglAlphaFunc, func, ref);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (!is_comparison_func(func)) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->alpha_test.func = func;
  ctx->alpha_test.ref = clamp_unit(ref);
}

MGLAPI void APIENTRY mglStencilFunc(GLenum func, GLint ref, GLuint mask) {
  MGL_COMPILE(mglStencilFunc, func, ref, mask);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (!is_comparison_func(func)) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->stencil.func = func;
  ctx->stencil.ref = ref;
  ctx->stencil.value_mask = mask;
}

MGLAPI void APIENTRY mglStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  MGL_COMPILE(mglStencilOp, fail, zfail, zpass);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (!is_stencil_op(fail) || !is_stencil_op(zfail) || !is_stencil_op(zpass))
    return record_error(*ctx, GL_INVALID_ENUM);
  ctx->stencil.fail = fail;
  ctx->stencil.zfail = zfail;
  ctx->stencil.zpass = zpass;
}

MGLAPI void APIENTRY mglStencilMask(GLuint mask) {
  MGL_COMPILE(mglStencilMask, mask);
  if (Context* ctx = api::context_changing(dirty::kRaster)) ctx->stencil.write_mask = mask;
}

MGLAPI void APIENTRY mglClearStencil(GLint s) {
  MGL_COMPILE(mglClearStencil, s);
  if (Context* ctx = api::context_changing(dirty::kRaster)) ctx->stencil.clear = s;
}

MGLAPI void APIENTRY mglLogicOp(GLenum opcode) {
  MGL_COMPILE(mglLogicOp, opcode);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  // The 16 operations are GL_CLEAR (0x1500) .. GL_SET (0x150F).
  if (opcode < GL_CLEAR || opcode > GL_SET) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->logic_op.op = opcode;
}

MGLAPI void APIENTRY mglIndexMask(GLuint mask) {
  MGL_COMPILE(mglIndexMask, mask);
  if (Context* ctx = api::context_changing(dirty::kRaster)) ctx->color_index.write_mask = mask;
}

MGLAPI void APIENTRY mglClearIndex(GLfloat c) {
  MGL_COMPILE(mglClearIndex, c);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  // Mesa stores (GLuint) c: on x86-64 a truncation through a 64-bit integer, so small
  // negative values wrap; out of range (and NaN) it is the indefinite integer's low bits.
  const float t = std::trunc(c);
  ctx->color_index.clear = (t > -9.2e18f && t < 9.2e18f) ? static_cast<GLuint>(static_cast<long long>(t)) : 0u;
}

MGLAPI void APIENTRY mglIndexf(GLfloat c) { set_index(c); }
MGLAPI void APIENTRY mglIndexd(GLdouble c) { set_index(f(c)); }
MGLAPI void APIENTRY mglIndexi(GLint c) { set_index(f(c)); }
MGLAPI void APIENTRY mglIndexs(GLshort c) { set_index(f(c)); }
MGLAPI void APIENTRY mglIndexub(GLubyte c) { set_index(f(c)); }
MGLAPI void APIENTRY mglIndexfv(const GLfloat* c) {
  if (c) set_index(*c);
}
MGLAPI void APIENTRY mglIndexdv(const GLdouble* c) {
  if (c) set_index(f(*c));
}
MGLAPI void APIENTRY mglIndexiv(const GLint* c) {
  if (c) set_index(f(*c));
}
MGLAPI void APIENTRY mglIndexsv(const GLshort* c) {
  if (c) set_index(f(*c));
}
MGLAPI void APIENTRY mglIndexubv(const GLubyte* c) {
  if (c) set_index(f(*c));
}
