// Primitive setup: from clipped vertices to back-end primitives (GL 1.5 § 2.11 and
// § 3.5). Perspective division and the viewport transform, facing and culling, polygon
// mode, fixed-point snapping with the fill rule, and plane equations for interpolation.
//
// One Setup is made per batch from the context's state; it owns the RasterState
// snapshot that the primitives it emits are drawn with.
#pragma once

#include "raster/primitives.hpp"
#include "setup/window_vertex.hpp"
#include "tnl/clip_vertex.hpp"

#include <GL/gl.h>

namespace mgl {
struct Context;
}

namespace mgl::setup {

class Setup {
 public:
  explicit Setup(Context& ctx);

  WindowVertex to_window(const ClipVertex& v) const;

  // Vertices are in the order the application gave them. `edge` flags the edge that
  // starts at each vertex (for GL_LINE and GL_POINT polygon modes). Under flat shading
  // assembly has already given every vertex the provoking vertex's varyings.
  void triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2,
                const bool edge[3]);
  void line(const WindowVertex& v0, const WindowVertex& v1);
  void point(const WindowVertex& v);

  const raster::RasterState& state() const { return state_; }

 private:
  void fill_triangle(const WindowVertex* v[3]);

  Framebuffer& fb_;
  raster::RasterState state_;
  raster::Rect clip_;
  // Viewport transform, in the y-down form Mesa's state tracker gives gallium.
  float scale_[3], translate_[3];
  bool cull_front_ = false, cull_back_ = false;
  bool front_is_ccw_ = true;
  GLenum front_mode_ = GL_FILL, back_mode_ = GL_FILL;
};

}  // namespace mgl::setup
