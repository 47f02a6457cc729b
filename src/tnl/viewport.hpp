// Perspective division and the viewport transform (GL 1.5 § 2.11.1), in the y-down
// form Mesa's state tracker gives gallium: the one place both primitive sinks (setup
// for GL_RENDER, the selection and feedback sink) get window coordinates from.
#pragma once

#include "setup/window_vertex.hpp"
#include "tnl/clip_vertex.hpp"

namespace mgl {
struct Context;
}

namespace mgl::tnl {

struct ViewportTransform {
  ViewportTransform() = default;
  explicit ViewportTransform(const Context& ctx);

  // A vertex from the vertex pipeline: x·(1/w), then one fused multiply-add with the
  // scale and translate, as Mesa's generated draw code does on CPUs with FMA. Vertices
  // on pixel centres land on the same side of the centre as Mesa's, which decides
  // diamond-exit and fill-rule ties.
  WindowVertex to_window(const ClipVertex& v) const;
  // A vertex made by clipping: separate multiply and add, as Mesa's clipper in C.
  WindowVertex to_window_unfused(const ClipVertex& v) const;

  float scale[3] = {}, translate[3] = {};
  // Which varyings a window vertex takes beyond the colours: the back colours (two-sided
  // lighting) and the texture and fog coordinates. Setup leaves out those its draw never
  // reads; the selection and feedback sink takes them all.
  bool back_colors = true, coordinates = true;

 private:
  void copy_varyings(const ClipVertex& v, WindowVertex& w) const;
};

}  // namespace mgl::tnl
