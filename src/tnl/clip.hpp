// Clipping in homogeneous coordinates against the view volume -w <= x, y, z <= w
// (GL 1.5 § 2.12). Primitives wholly inside go straight to setup; the others are cut,
// with every varying interpolated linearly in clip space at the cut.
#pragma once

#include "tnl/clip_vertex.hpp"

namespace mgl::setup {
class Setup;
}

namespace mgl::tnl {

// `edge[i]` flags the polygon edge from vertex i to vertex i + 1 (mod 3).
void clip_triangle(setup::Setup& setup, const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                   const bool edge[3]);
void clip_line(setup::Setup& setup, const ClipVertex& v0, const ClipVertex& v1);
void clip_point(setup::Setup& setup, const ClipVertex& v);

}  // namespace mgl::tnl
