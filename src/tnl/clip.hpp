// Clipping in homogeneous coordinates against the view volume -w <= x, y, z <= w and
// the enabled user clip planes (GL 1.5 § 2.12), in that order, as Mesa's draw module
// clips. Primitives wholly inside go straight to setup; the others are cut, with every
// varying interpolated linearly in clip space at the cut.
#pragma once

#include "tnl/clip_vertex.hpp"

namespace mgl::setup {
class Setup;
}

namespace mgl::tnl {

// Bit i of `user_planes` enables user clip plane i, whose signed distances the
// vertices carry in clip_distance[i].
struct ClipPlanes {
  unsigned user_planes = 0;
};

// The outcode of a vertex (ClipVertex::clip_mask), once its clip coordinates and clip
// distances are known.
unsigned clip_mask(const ClipVertex& v, const ClipPlanes& planes);

// Whether a vertex lies outside the view volume or an enabled user clip plane.
inline bool needs_clipping(const ClipVertex& v) { return v.clip_mask != 0; }

// `edge[i]` flags the polygon edge from vertex i to vertex i + 1 (mod 3);
// `restart_stipple` is passed on to the first triangle or segment that comes out.
void clip_triangle(setup::Setup& setup, const ClipPlanes& planes, const ClipVertex& v0, const ClipVertex& v1,
                   const ClipVertex& v2, const bool edge[3], bool restart_stipple);
void clip_line(setup::Setup& setup, const ClipPlanes& planes, const ClipVertex& v0, const ClipVertex& v1,
               bool restart_stipple);
void clip_point(setup::Setup& setup, const ClipPlanes& planes, const ClipVertex& v);

}  // namespace mgl::tnl
