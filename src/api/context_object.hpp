// What an MGLcontext handle is: the GL context plus the drawable binding the context
// API and OSMesa describe (the caller's buffer, its size and pixel-store settings).
#pragma once

#include <minigl/minigl.h>

#include "state/context.hpp"

struct MGLcontext {
  explicit MGLcontext(const mgl::SurfaceConfig& config) : gl(config) { gl.handle = this; }

  mgl::Context gl;
  void* front = nullptr;  // the caller's buffer, or null for an internal one
  int width = 0, height = 0;
  int row_length = 0;
  bool y_up = true;

  static MGLcontext* from(mgl::Context* ctx) { return static_cast<MGLcontext*>(ctx->handle); }
};

namespace mgl {
// (Re)binds the drawable of `c` after a size, buffer or pixel-store change.
bool bind_drawable(MGLcontext* c, void* buffer, int width, int height);
}  // namespace mgl
