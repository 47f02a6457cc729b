// Clipping in homogeneous coordinates against the view volume -w <= x, y, z <= w and
// the enabled user clip planes (GL 1.5 § 2.12), in that order, as Mesa's draw module
// clips. Primitives wholly inside go straight to setup; the others are cut, with every
// varying interpolated linearly in clip space at the cut.
#pragma once

#include "tnl/clip_vertex.hpp"

#include <glm/mat4x4.hpp>

#include <array>
#include <cmath>
#include <cstddef>

namespace mgl::setup {
class Setup;
class FeedbackSink;
}

namespace mgl::tnl {

// Bit i of `user_planes` enables user clip plane i. Mesa's draw module clips against user planes in
// clip coordinates (st_update_clip passes _ClipUserPlane, the eye plane times the
// inverse projection) and measures every vertex, a cut one included, by dot4 of its
// clip position with the plane; `plane` holds those clip-space planes.
struct ClipPlanes {
  unsigned user_planes = 0;
  std::array<glm::vec4, kMaxUserClipPlanes> plane{};
};

// Eye-space plane e in clip coordinates: e times the inverse of `projection` (whose
// Mesa flags are `flags`), as Mesa's _mesa_update_clip_plane computes _ClipUserPlane.
glm::vec4 clip_space_plane(const glm::vec4& e, const glm::mat4& projection, unsigned& flags);

// The signed distance of clip position c to clip-space plane q, in draw's dot4 order.
inline float user_plane_distance(const glm::vec4& q, const glm::vec4& c) {
  return c.x * q.x + c.y * q.y + c.z * q.z + c.w * q.w;
}

// The clipper's planes: the view volume's, then the user planes (clip.cpp has the order).
inline constexpr int kViewPlanes = 6;
inline constexpr int kPlaneCount = kViewPlanes + kMaxUserClipPlanes;

// The outcode of a vertex (ClipVertex::clip_mask), once its clip coordinates are known:
// bit p for plane p of plane_distance() in clip.cpp, NaN counting as outside. Inline:
// transform computes it for every vertex.
inline unsigned clip_mask(const ClipVertex& v, const ClipPlanes& planes) {
  const glm::vec4& c = v.position;
  unsigned code = (!(c.w - c.x >= 0.0f) ? 1u : 0u) | (!(c.w + c.x >= 0.0f) ? 2u : 0u) |
                  (!(c.w - c.y >= 0.0f) ? 4u : 0u) | (!(c.w + c.y >= 0.0f) ? 8u : 0u) |
                  (!(c.w + c.z >= 0.0f) ? 16u : 0u) | (!(c.w - c.z >= 0.0f) ? 32u : 0u);
  if (planes.user_planes != 0) [[unlikely]]
    for (int k = 0; k < kMaxUserClipPlanes; ++k)
      if ((planes.user_planes >> k) & 1u)
        if (!(user_plane_distance(planes.plane[static_cast<std::size_t>(k)], c) >= 0.0f)) code |= 1u << (kViewPlanes + k);
  return code;
}

// Whether clip coordinates are finite: primitives with a vertex that is not are dropped.
inline bool finite(const glm::vec4& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
}

// Whether a vertex lies outside the view volume or an enabled user clip plane.
inline bool needs_clipping(const ClipVertex& v) { return v.clip_mask != 0; }

// The clipper hands what survives to a primitive sink: setup::Setup (GL_RENDER) or
// setup::FeedbackSink (GL_SELECT, GL_FEEDBACK), both instantiated in clip.cpp.
// `edge[i]` flags the polygon edge from vertex i to vertex i + 1 (mod 3);
// `restart_stipple` is passed on to the first triangle or segment that comes out.
template <typename Sink>
void clip_triangle(Sink& sink, const ClipPlanes& planes, const ClipVertex& v0, const ClipVertex& v1,
                   const ClipVertex& v2, const bool edge[3], bool restart_stipple);
template <typename Sink>
void clip_line(Sink& sink, const ClipPlanes& planes, const ClipVertex& v0, const ClipVertex& v1,
               bool restart_stipple);
template <typename Sink>
void clip_point(Sink& sink, const ClipPlanes& planes, const ClipVertex& v);

}  // namespace mgl::tnl
