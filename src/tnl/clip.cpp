#include "tnl/clip.hpp"

#include "setup/feedback.hpp"
#include "setup/setup.hpp"
#include "state/matrix_inverse.hpp"

#include <cmath>

namespace mgl::tnl {

namespace {

// A triangle cut by every plane has at most 3 + kPlaneCount vertices.
constexpr int kMaxPolygon = 3 + kPlaneCount;

// Signed distance to plane p (inside when >= 0), in Mesa's plane order: w - x, w + x,
// w - y, w + y, w + z, w - z, then the user planes. The order decides which cut
// comes first where a triangle crosses several planes. A user plane's distance is
// measured again from the clip position, for a vertex made by an earlier cut too, as
// draw's getclipdist does (interpolating it would round differently).
float plane_distance(const ClipVertex& v, int p, const ClipPlanes& planes) {
  if (p >= kViewPlanes) return user_plane_distance(planes.plane[static_cast<std::size_t>(p - kViewPlanes)], v.position);
  const glm::vec4& c = v.position;
  const float coord = c[p >> 1];
  if (p >= 4) return (p & 1) ? c.w - coord : c.w + coord;
  return (p & 1) ? c.w + coord : c.w - coord;
}

// Mesa's LINTERP: the vertex at parameter t from `from` towards `to`, every
// attribute included (its clip distances are not: plane_distance measures them).
ClipVertex interpolate(const ClipVertex& from, const ClipVertex& to, float t) {
  ClipVertex r;
  r.position = from.position + t * (to.position - from.position);
  for (int k = 0; k < kClipVaryingCount; ++k) r.varying[k] = from.varying[k] + t * (to.varying[k] - from.varying[k]);
  r.point_size = from.point_size + t * (to.point_size - from.point_size);
  return r;
}

// The point where edge (prev -> next) crosses a plane, computed as Mesa's draw module
// does: from whichever end is nearer the plane, so that the same edge is cut the same
// way whichever polygon it belongs to.
ClipVertex cut(const ClipVertex& prev, float dp_prev, const ClipVertex& next, float dp) {
  const float denom = dp - dp_prev;
  if (dp < 0.0f) {  // going out
    return -dp < dp_prev ? interpolate(next, prev, dp / denom) : interpolate(prev, next, -dp_prev / denom);
  }
  return -dp_prev < dp ? interpolate(prev, next, -dp_prev / denom) : interpolate(next, prev, dp / denom);
}

}  // namespace

glm::vec4 clip_space_plane(const glm::vec4& e, const glm::mat4& projection, unsigned& flags) {
  return row_times(e, gl_inverse(projection, flags));
}

template <typename Sink>
void clip_triangle(Sink& setup, const ClipPlanes& planes, const ClipVertex& v0, const ClipVertex& v1,
                   const ClipVertex& v2, const bool edge[3], bool restart_stipple) {
  if (!finite(v0.position) || !finite(v1.position) || !finite(v2.position)) return;
  const unsigned c0 = v0.clip_mask, c1 = v1.clip_mask, c2 = v2.clip_mask;
  if ((c0 | c1 | c2) == 0) {
    setup.triangle(setup.to_window(v0), setup.to_window(v1), setup.to_window(v2), edge, restart_stipple);
    return;
  }
  if (c0 & c1 & c2) return;  // wholly outside one plane

  // Sutherland-Hodgman against each plane the triangle crosses. Edges made by the
  // view-volume planes are not boundary edges and carry no edge flag; edges made by a
  // user plane do (Mesa follows NVIDIA in both).
  ClipVertex buf_a[kMaxPolygon], buf_b[kMaxPolygon];
  bool edge_a[kMaxPolygon], edge_b[kMaxPolygon];
  bool cut_a[kMaxPolygon] = {}, cut_b[kMaxPolygon] = {};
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
      const float da = plane_distance(a, p, planes), db = plane_distance(b, p, planes);
      const bool a_in = da >= 0.0f, b_in = db >= 0.0f;
      if (a_in) {
        out[m] = a;
        out_is_cut[m] = in_is_cut[i];
        out_edge[m] = in_edge[i];
        ++m;
      }
      if (a_in != b_in) {
        out[m] = cut(a, da, b, db);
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
  WindowVertex w[kMaxPolygon];
  for (int i = 0; i < n; ++i) w[i] = in_is_cut[i] ? setup.to_window_unfused(in[i]) : setup.to_window(in[i]);
  // Emit as a fan around vertex 0, flagging only the polygon's own edges. A cut triangle
  // is a polygon of its own to Mesa's clipper, which starts the line stipple of its
  // outline again whatever the primitive it came from (the second triangle of a quad).
  for (int i = 1; i + 1 < n; ++i) {
    const bool fan_edge[3] = {in_edge[i], i + 2 == n ? in_edge[n - 1] : false, i == 1 ? in_edge[0] : false};
    setup.triangle(w[i], w[i + 1], w[0], fan_edge, i == 1);
  }
}

template <typename Sink>
void clip_line(Sink& setup, const ClipPlanes& planes, const ClipVertex& v0, const ClipVertex& v1,
               bool restart_stipple) {
  if (!finite(v0.position) || !finite(v1.position)) return;
  const unsigned c0 = v0.clip_mask, c1 = v1.clip_mask;
  if ((c0 | c1) == 0) {
    setup.line(setup.to_window(v0), setup.to_window(v1), restart_stipple);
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
    const float d0 = plane_distance(v0, p, planes), d1 = plane_distance(v1, p, planes);
    if (d1 < 0.0f) t1 = std::max(t1, d1 / (d1 - d0));
    if (d0 < 0.0f) t0 = std::max(t0, d0 / (d0 - d1));
    meet = t0 + t1 >= 1.0f;
  }
  if (!meet) {
    setup.line(c0 ? setup.to_window_unfused(interpolate(v0, v1, t0)) : setup.to_window(v0),
               c1 ? setup.to_window_unfused(interpolate(v1, v0, t1)) : setup.to_window(v1), restart_stipple);
    return;
  }
  // Mesa also drops a line whose far end is so far out (1e30) that its parameter rounds
  // to 1; § 2.12 still asks for the visible part, so such a line is measured again with
  // both parameters taken from v0, which does not round away.
  float enter = 0.0f, leave = 1.0f;
  for (int p = 0; p < kPlaneCount; ++p) {
    if (!(((c0 | c1) >> p) & 1u)) continue;
    const float d0 = plane_distance(v0, p, planes), d1 = plane_distance(v1, p, planes);
    if (d0 < 0.0f) enter = std::max(enter, d0 / (d0 - d1));
    else if (d1 < 0.0f) leave = std::min(leave, d0 / (d0 - d1));
  }
  if (!(enter <= leave)) return;
  setup.line(c0 ? setup.to_window_unfused(interpolate(v0, v1, enter)) : setup.to_window(v0),
             c1 ? setup.to_window_unfused(interpolate(v0, v1, leave)) : setup.to_window(v1), restart_stipple);
}

template <typename Sink>
void clip_point(Sink& setup, const ClipPlanes& planes, const ClipVertex& v) {
  (void)planes;
  if (!finite(v.position) || v.clip_mask != 0) return;
  setup.point(setup.to_window(v));
}

// The two primitive sinks: setup for GL_RENDER, the selection and feedback sink.
#define MGL_CLIP_INSTANCES(Sink)                                                                                 \
  template void clip_triangle(Sink&, const ClipPlanes&, const ClipVertex&, const ClipVertex&, const ClipVertex&, \
                              const bool[3], bool);                                                              \
  template void clip_line(Sink&, const ClipPlanes&, const ClipVertex&, const ClipVertex&, bool);                 \
  template void clip_point(Sink&, const ClipPlanes&, const ClipVertex&);
MGL_CLIP_INSTANCES(setup::Setup)
MGL_CLIP_INSTANCES(setup::FeedbackSink)
#undef MGL_CLIP_INSTANCES

}  // namespace mgl::tnl
