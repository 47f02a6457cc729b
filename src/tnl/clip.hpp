// Clipping in homogeneous coordinates against the view volume -w <= x, y, z <= w and
// the enabled user clip planes (GL 1.5 § 2.12), in that order, as Mesa's draw module
// clips. Primitives wholly inside go straight to setup; the others are cut, with every
// varying interpolated linearly in clip space at the cut.
#pragma once

#include "state/capabilities.hpp"
#include "tnl/clip_vertex.hpp"
#include "tnl/viewport.hpp"

#include <glm/mat4x4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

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

// The clipper's planes: the view volume's, then the user planes (plane_distance below).
inline constexpr int kViewPlanes = 6;
inline constexpr int kPlaneCount = kViewPlanes + kMaxUserClipPlanes;

// The outcode of a vertex (ClipVertex::clip_mask), once its clip coordinates are known:
// bit p for plane p of detail::plane_distance() below, NaN counting as outside. Inline:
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

// The clipper hands what survives to a primitive sink (setup::Setup for GL_RENDER,
// setup::FeedbackSink for GL_SELECT and GL_FEEDBACK: tnl/assemble.hpp) in window
// coordinates, from `viewport`.
// `edge[i]` flags the polygon edge from vertex i to vertex i + 1 (mod 3);
// `restart_stipple` is passed on to the first triangle or segment that comes out.
struct Clipping {
  const ClipPlanes& planes;
  const ViewportTransform& viewport;
};

namespace detail {

// A triangle cut by every plane has at most 3 + kPlaneCount vertices.
inline constexpr int kMaxPolygon = 3 + kPlaneCount;

// Signed distance to plane p (inside when >= 0), in Mesa's plane order: w - x, w + x,
// w - y, w + y, w + z, w - z, then the user planes. The order decides which cut
// comes first where a triangle crosses several planes. A user plane's distance is
// measured again from the clip position, for a vertex made by an earlier cut too, as
// draw's getclipdist does (interpolating it would round differently).
inline float plane_distance(const ClipVertex& v, int p, const ClipPlanes& planes) {
  if (p >= kViewPlanes) return user_plane_distance(planes.plane[static_cast<std::size_t>(p - kViewPlanes)], v.position);
  const glm::vec4& c = v.position;
  const float coord = c[p >> 1];
  if (p >= 4) return (p & 1) ? c.w - coord : c.w + coord;
  return (p & 1) ? c.w + coord : c.w - coord;
}

// Mesa's LINTERP: the vertex at parameter t from `from` towards `to`, every
// attribute included (its clip distances are not: plane_distance measures them).
inline ClipVertex interpolate(const ClipVertex& from, const ClipVertex& to, float t) {
  ClipVertex r;
  r.position = from.position + t * (to.position - from.position);
  for (int k = 0; k < kClipVaryingCount; ++k) r.varying[k] = from.varying[k] + t * (to.varying[k] - from.varying[k]);
  r.point_size = from.point_size + t * (to.point_size - from.point_size);
  return r;
}

// The point where edge (prev -> next) crosses a plane, computed as Mesa's draw module
// does: from whichever end is nearer the plane, so that the same edge is cut the same
// way whichever polygon it belongs to.
inline ClipVertex cut(const ClipVertex& prev, float dp_prev, const ClipVertex& next, float dp) {
  const float denom = dp - dp_prev;
  if (dp < 0.0f) {  // going out
    return -dp < dp_prev ? interpolate(next, prev, dp / denom) : interpolate(prev, next, -dp_prev / denom);
  }
  return -dp_prev < dp ? interpolate(prev, next, -dp_prev / denom) : interpolate(next, prev, dp / denom);
}

}  // namespace detail

template <typename Sink>
void clip_triangle(Sink& setup, const Clipping& clip, const ClipVertex& v0, const ClipVertex& v1,
                   const ClipVertex& v2, const bool edge[3], bool restart_stipple) {
  if (!finite(v0.position) || !finite(v1.position) || !finite(v2.position)) return;
  const unsigned c0 = v0.clip_mask, c1 = v1.clip_mask, c2 = v2.clip_mask;
  if ((c0 | c1 | c2) == 0) {
    setup.triangle(clip.viewport.to_window(v0), clip.viewport.to_window(v1), clip.viewport.to_window(v2), edge, restart_stipple);
    return;
  }
  if (c0 & c1 & c2) return;  // wholly outside one plane

  // Sutherland-Hodgman against each plane the triangle crosses. Edges made by the
  // view-volume planes are not boundary edges and carry no edge flag; edges made by a
  // user plane do (Mesa follows NVIDIA in both).
  ClipVertex buf_a[detail::kMaxPolygon], buf_b[detail::kMaxPolygon];
  bool edge_a[detail::kMaxPolygon], edge_b[detail::kMaxPolygon];
  bool cut_a[detail::kMaxPolygon] = {}, cut_b[detail::kMaxPolygon] = {};
  bool* in_is_cut = cut_a;
  bool* out_is_cut = cut_b;
  ClipVertex* in = buf_a;
  ClipVertex* out = buf_b;
  bool* in_edge = edge_a;
  bool* out_edge = edge_b;
  in[0] = v0, in[1] = v1, in[2] = v2;
  in_edge[0] = edge[0], in_edge[1] = edge[1], in_edge[2] = edge[2];
  int n = 3;
  const unsigned crossed = c0 | c1 | c2;
  for (int p = 0; p < kPlaneCount && n >= 3; ++p) {
    if (!(crossed & (1u << p))) continue;
    const bool cut_edge_visible = p >= kViewPlanes;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const ClipVertex& a = in[i];
      const ClipVertex& b = in[(i + 1) % n];
      const float da = detail::plane_distance(a, p, clip.planes), db = detail::plane_distance(b, p, clip.planes);
      const bool a_in = da >= 0.0f, b_in = db >= 0.0f;
      if (a_in) {
        out[m] = a;
        out_is_cut[m] = in_is_cut[i];
        out_edge[m] = in_edge[i];
        ++m;
      }
      if (a_in != b_in) {
        out[m] = detail::cut(a, da, b, db);
        out_is_cut[m] = true;
        out_edge[m] = a_in ? cut_edge_visible : in_edge[i];
        ++m;
      }
    }
    std::swap(in, out);
    std::swap(in_edge, out_edge);
    std::swap(in_is_cut, out_is_cut);
    n = m;
  }
  if (n < 3) return;

  // New vertices get their window coordinates from the clipper's own (unfused)
  // arithmetic in Mesa, the original ones from the vertex pipeline's.
  WindowVertex w[detail::kMaxPolygon];
  for (int i = 0; i < n; ++i) w[i] = in_is_cut[i] ? clip.viewport.to_window_unfused(in[i]) : clip.viewport.to_window(in[i]);
  // Emit as a fan around vertex 0, flagging only the polygon's own edges. A cut triangle
  // is a polygon of its own to Mesa's clipper, which starts the line stipple of its
  // outline again whatever the primitive it came from (the second triangle of a quad).
  for (int i = 1; i + 1 < n; ++i) {
    const bool fan_edge[3] = {in_edge[i], i + 2 == n ? in_edge[n - 1] : false, i == 1 ? in_edge[0] : false};
    setup.triangle(w[i], w[i + 1], w[0], fan_edge, i == 1);
  }
}

template <typename Sink>
void clip_line(Sink& setup, const Clipping& clip, const ClipVertex& v0, const ClipVertex& v1,
               bool restart_stipple) {
  if (!finite(v0.position) || !finite(v1.position)) return;
  const unsigned c0 = v0.clip_mask, c1 = v1.clip_mask;
  if ((c0 | c1) == 0) {
    setup.line(clip.viewport.to_window(v0), clip.viewport.to_window(v1), restart_stipple);
    return;
  }
  if (c0 & c1) return;
  // Mesa 22.3's do_clip_line, against every plane, x and y included (its draw module
  // gives llvmpipe no guard band for lines): each end's parameter is measured from that
  // end, the line is dropped once the two meet, and a cut end is interpolated from its
  // own vertex. Which vertex a cut starts from decides the last bits of the new end, and
  // at 45 degrees those bits decide between llvmpipe's x-major and y-major quads.
  float t0 = 0.0f, t1 = 0.0f;
  bool meet = false;
  for (int p = 0; p < kPlaneCount && !meet; ++p) {
    if (!(((c0 | c1) >> p) & 1u)) continue;
    const float d0 = detail::plane_distance(v0, p, clip.planes), d1 = detail::plane_distance(v1, p, clip.planes);
    if (d1 < 0.0f) t1 = std::max(t1, d1 / (d1 - d0));
    if (d0 < 0.0f) t0 = std::max(t0, d0 / (d0 - d1));
    meet = t0 + t1 >= 1.0f;
  }
  if (!meet) {
    setup.line(c0 ? clip.viewport.to_window_unfused(detail::interpolate(v0, v1, t0)) : clip.viewport.to_window(v0),
               c1 ? clip.viewport.to_window_unfused(detail::interpolate(v1, v0, t1)) : clip.viewport.to_window(v1), restart_stipple);
    return;
  }
  // Mesa also drops a line whose far end is so far out (1e30) that its parameter rounds
  // to 1; § 2.12 still asks for the visible part, so such a line is measured again with
  // both parameters taken from v0, which does not round away.
  float enter = 0.0f, leave = 1.0f;
  for (int p = 0; p < kPlaneCount; ++p) {
    if (!(((c0 | c1) >> p) & 1u)) continue;
    const float d0 = detail::plane_distance(v0, p, clip.planes), d1 = detail::plane_distance(v1, p, clip.planes);
    if (d0 < 0.0f) enter = std::max(enter, d0 / (d0 - d1));
    else if (d1 < 0.0f) leave = std::min(leave, d0 / (d0 - d1));
  }
  if (!(enter <= leave)) return;
  setup.line(c0 ? clip.viewport.to_window_unfused(detail::interpolate(v0, v1, enter)) : clip.viewport.to_window(v0),
             c1 ? clip.viewport.to_window_unfused(detail::interpolate(v0, v1, leave)) : clip.viewport.to_window(v1), restart_stipple);
}

template <typename Sink>
void clip_point(Sink& setup, const Clipping& clip, const ClipVertex& v) {
  if (!finite(v.position) || v.clip_mask != 0) return;
  setup.point(clip.viewport.to_window(v));
}

}  // namespace mgl::tnl
