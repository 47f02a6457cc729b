// What an MGLcontext handle is: the GL context plus the drawable binding the context
// API and OSMesa describe (the caller's buffer, its size and pixel-store settings).
#pragma once

#include <minigl/minigl.h>

#include "state/context.hpp"

#include <cstdint>
#include <vector>

struct MGLcontext {
  explicit MGLcontext(const mgl::SurfaceConfig& config) : gl(config) { gl.handle = this; }

  mgl::Context gl;
  void* front = nullptr;  // the caller's buffer, or null for an internal one
  int width = 0, height = 0;
  int row_length = 0;
  bool y_up = true;
  // Set by OSMesa for a colour buffer other than RGBA8 (OSMESA_BGRA, GL_FLOAT, ...):
  // rendering then goes to the framebuffer's own buffer, and glFlush, glFinish and
  // OSMesaGetColorBuffer convert it into the caller's, when Mesa's OSMesa writes it.
  void (*present)(MGLcontext*) = nullptr;
  unsigned osmesa_format = 0x1908;  // OSMESA_RGBA
  unsigned osmesa_type = 0x1401;    // GL_UNSIGNED_BYTE
  // OSMesaGetDepthBuffer's copy of a 16-bit depth buffer, one uint16 a pixel as Mesa
  // gives it (miniGL stores every depth in a uint32).
  std::vector<std::uint16_t> depth16;
  // mglFrontBufferFunc: called at glFlush and glFinish while the front is drawn into, or
  // when it was since the last call (front_drawn).
  void (*front_flushed)(MGLcontext*, void*) = nullptr;
  void* front_flushed_data = nullptr;
  bool front_drawn = false;

  static MGLcontext* from(mgl::Context* ctx) { return static_cast<MGLcontext*>(ctx->handle); }
};

namespace mgl {
// (Re)binds the drawable of `c` after a size, buffer or pixel-store change.
bool bind_drawable(MGLcontext* c, void* buffer, int width, int height);
// glFlush and glFinish: the caller's buffer receives a converted copy if it needs one.
// A double-buffered context's front-buffer callback runs too when the front was drawn.
inline void present(Context& ctx) {
  MGLcontext* c = MGLcontext::from(&ctx);
  if (!c) return;
  if (c->present && c->front) c->present(c);
  if (c->front_flushed && ctx.framebuffer.has_front() && (ctx.framebuffer.draws_front() || c->front_drawn)) {
    c->front_drawn = false;
    c->front_flushed(c, c->front_flushed_data);
  }
}
}  // namespace mgl
