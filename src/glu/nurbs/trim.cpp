#include "trim.hpp"

#include <GL/gl.h>
#include <GL/glu.h>

#include <cmath>
#include <algorithm>
#include <deque>

namespace mgl::glu::nurbs {
namespace {

void add_point(TrimLoop& loop, float u, float v) {
  if (!std::isfinite(u) || !std::isfinite(v)) return;
  if (!loop.empty() && loop.back()[0] == u && loop.back()[1] == v) return;
  loop.push_back({u, v});
}

// Winding number of a loop around (u, v).
int winding_of(const TrimLoop& l, float u, float v) {
  int w = 0;
  for (std::size_t i = 0; i + 1 < l.size(); ++i) {
    const float* a = l[i].data();
    const float* b = l[i + 1].data();
    const float cross = (b[0] - a[0]) * (v - a[1]) - (u - a[0]) * (b[1] - a[1]);
    if (a[1] <= v) {
      if (b[1] > v && cross > 0) ++w;
    } else if (b[1] <= v && cross < 0) {
      --w;
    }
  }
  return w;
}

bool clip(std::array<float, 2>& a, std::array<float, 2>& b, float u0, float u1, float v0, float v1);

// The crossing of the edge p-q with the line x[c] = value strictly between them, as
// libGLU's vert_interp computes it: from the end with the lower coordinate, in float.
std::array<float, 2> vert_interp(const std::array<float, 2>& p, const std::array<float, 2>& q, int c, float value) {
  const auto& lo = p[c] < q[c] ? p : q;
  const auto& hi = p[c] < q[c] ? q : p;
  const int o = 1 - c;
  std::array<float, 2> x;
  x[c] = value;
  x[o] = lo[o] == hi[o] ? lo[o] : lo[o] + (value - lo[c]) / (hi[c] - lo[c]) * (hi[o] - lo[o]);
  return x;
}

// Whether the loop passes through the cell's interior (a loop along the cell's edges,
// as the domain border along the border cells, does not cut it).
bool segment_crosses(std::array<float, 2> a, std::array<float, 2> b, float u0, float u1, float v0, float v1) {
  if (std::fmax(a[0], b[0]) < u0 || std::fmin(a[0], b[0]) > u1) return false;
  if (std::fmax(a[1], b[1]) < v0 || std::fmin(a[1], b[1]) > v1) return false;
  if (!clip(a, b, u0, u1, v0, v1)) return false;
  const float mu = 0.5f * (a[0] + b[0]), mv = 0.5f * (a[1] + b[1]);
  return mu > u0 && mu < u1 && mv > v0 && mv < v1;
}

bool crossed_by(const TrimLoop& l, float u0, float u1, float v0, float v1) {
  for (std::size_t i = 0; i + 1 < l.size(); ++i)
    if (segment_crosses(l[i], l[i + 1], u0, u1, v0, v1)) return true;
  return false;
}

// A loop's part in a row of cells: the loop clipped to the row, whose winding numbers
// there are the loop's.
struct RowLoop {
  const TrimLoop* loop;
  std::vector<std::array<float, 2>> band;  // closed, the first point not repeated
  bool crosses(float u0, float u1, float v0, float v1) const {
    const std::size_t n = band.size();
    for (std::size_t i = 0; i < n; ++i)
      if (segment_crosses(band[i], band[(i + 1) % n], u0, u1, v0, v1)) return true;
    return false;
  }
  int winding(float u, float v) const {
    int w = 0;
    const std::size_t n = band.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = band[i];
      const auto& b = band[(i + 1) % n];
      const float cross = (b[0] - a[0]) * (v - a[1]) - (u - a[0]) * (b[1] - a[1]);
      if (a[1] <= v) {
        if (b[1] > v && cross > 0) ++w;
      } else if (b[1] <= v && cross < 0) {
        --w;
      }
    }
    return w;
  }
};

// Sutherland-Hodgman: the closed polygon `in` (last point not repeated) on the side of
// coordinate c where (x[c] - value) * sign >= 0. Inside a convex clip region the winding
// numbers stay those of the whole polygon.
void clip_polygon(const std::vector<std::array<float, 2>>& in, int c, float value, float sign,
                  std::vector<std::array<float, 2>>& out) {
  out.clear();
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = in[i];
    const auto& q = in[(i + 1) % n];
    const bool pin = (p[c] - value) * sign >= 0.0f, qin = (q[c] - value) * sign >= 0.0f;
    if (pin) out.push_back(p);
    // An end on the line is the crossing itself (its own point, once).
    if (pin != qin && p[c] != value && q[c] != value) out.push_back(vert_interp(p, q, c, value));
  }
}

// The polygon's parts in the rows [j0, j1) between the lines vs: halved and clipped
// recursively, so that each point is clipped about log(rows) times, not once a row.
void split_bands(const std::vector<std::array<float, 2>>& poly, const std::vector<float>& vs, int j0, int j1,
                 std::vector<std::vector<std::array<float, 2>>>& bands) {
  if (poly.size() < 3) return;
  if (j1 - j0 == 1) {
    bands[static_cast<std::size_t>(j0)] = poly;
    return;
  }
  const int jm = j0 + (j1 - j0) / 2;
  std::vector<std::array<float, 2>> part;
  clip_polygon(poly, 1, vs[jm], -1.0f, part);
  split_bands(part, vs, j0, jm, bands);
  clip_polygon(poly, 1, vs[jm], 1.0f, part);
  split_bands(part, vs, jm, j1, bands);
}

// Winding number of the loops around (u, v).
int winding(const std::vector<TrimLoop>& loops, float u, float v) {
  int w = 0;
  for (const TrimLoop& l : loops) w += winding_of(l, u, v);
  return w;
}

struct Tess {
  GLUtesselator* t = nullptr;
  const DomainSink* out = nullptr;
  std::deque<std::array<GLdouble, 3>> points;  // stable addresses for the tessellator
};

void GLAPIENTRY on_begin(GLenum type, void* data) { static_cast<Tess*>(data)->out->begin(type); }
void GLAPIENTRY on_vertex(void* p, void* data) {
  const GLdouble* d = static_cast<const GLdouble*>(p);
  static_cast<Tess*>(data)->out->coord(static_cast<GLfloat>(d[0]), static_cast<GLfloat>(d[1]));
}
void GLAPIENTRY on_end(void* data) { static_cast<Tess*>(data)->out->end(); }
void GLAPIENTRY on_combine(GLdouble c[3], void*[4], GLfloat[4], void** out, void* data) {
  Tess* t = static_cast<Tess*>(data);
  t->points.push_back({c[0], c[1], 0});
  *out = t->points.back().data();
}

void contour(Tess& t, const std::array<float, 2>* pts, std::size_t n) {
  gluTessBeginContour(t.t);
  for (std::size_t i = 0; i < n; ++i) {
    t.points.push_back({pts[i][0], pts[i][1], 0});
    gluTessVertex(t.t, t.points.back().data(), t.points.back().data());
  }
  gluTessEndContour(t.t);
}

// The part of segment a-b inside the rectangle (Liang-Barsky); false if none.
bool clip(std::array<float, 2>& a, std::array<float, 2>& b, float u0, float u1, float v0, float v1) {
  float t0 = 0, t1 = 1;
  const float du = b[0] - a[0], dv = b[1] - a[1];
  const float p[4] = {-du, du, -dv, dv}, q[4] = {a[0] - u0, u1 - a[0], a[1] - v0, v1 - a[1]};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const float r = q[k] / p[k];
    if (p[k] < 0) t0 = std::fmax(t0, r);
    else t1 = std::fmin(t1, r);
    if (t0 > t1) return false;
  }
  const std::array<float, 2> s = a;
  if (t1 < 1) b = {s[0] + t1 * du, s[1] + t1 * dv};
  if (t0 > 0) a = {s[0] + t0 * du, s[1] + t0 * dv};
  return true;
}

}  // namespace

void append_pwl(TrimLoop& loop, const float* data, int count, int stride, bool rational) {
  for (int i = 0; i < count; ++i) {
    const float* p = data + static_cast<std::ptrdiff_t>(i) * stride;
    if (rational) add_point(loop, p[0] / p[2], p[1] / p[2]);
    else add_point(loop, p[0], p[1]);
  }
}

namespace {

// ArcTessellator::tessellateNonlinear for one Bezier segment of order `order` (p: its
// control points, k floats each; rational: (u w, v w, w)).
void sample_arc(TrimLoop& loop, const float* p, int k, int order, bool rational, float rate, int max_steps) {
  // Mapdesc::calcVelocityNonrational/Rational: (order - 1) x the largest step between
  // the (projected) control points.
  float q[24][2];
  for (int j = 0; j < order; ++j) {
    q[j][0] = rational ? p[j * k] / p[j * k + 2] : p[j * k];
    q[j][1] = rational ? p[j * k + 1] / p[j * k + 2] : p[j * k + 1];
  }
  float max = 0.0f;
  for (int j = 0; j + 1 < order; ++j) {
    const float du = q[j + 1][0] - q[j][0], dv = q[j + 1][1] - q[j][1];
    const float mag = du * du + dv * dv;
    if (mag > max) max = mag;
  }
  const float velocity = static_cast<float>(order - 1) * std::sqrt(max);
  const float arc_step = velocity > 1.0f ? static_cast<float>(1.0 / velocity) : 1.0f;
  const float step = rate * arc_step;
  // The steps come from the control points' bounding box, homogeneous as given.
  float lo[2] = {p[0], p[1]}, hi[2] = {p[0], p[1]};
  for (int j = 1; j < order; ++j)
    for (int c = 0; c < 2; ++c) lo[c] = std::fmin(lo[c], p[j * k + c]), hi[c] = std::fmax(hi[c], p[j * k + c]);
  const float size = std::fmax(hi[0] - lo[0], hi[1] - lo[1]);
  const float ratio = size / step;
  // (int) of a ratio past INT_MAX is INT_MIN on x86, which libGLU takes as 1 step;
  // miniGL stops at max_steps (about 65,536 points for all of a surface's trims).
  int nsteps = ratio >= 1.0f && ratio < 2147483648.0f ? static_cast<int>(std::fmin(ratio, static_cast<float>(max_steps))) : 1;
  // The power basis (trim_power_coeffs): coefficient of t^(n - r) in the Bernstein form.
  const int n = order - 1;
  float pw[3][24];
  const int comps = rational ? 3 : 2;
  auto binom = [](int a, int b) {
    float r = 1.0f;
    for (int i = 1; i <= b; ++i) r = r * static_cast<float>(a - b + i) / static_cast<float>(i);
    return r;
  };
  for (int c = 0; c < comps; ++c)
    for (int r = 0; r <= n; ++r) {
      const int e = n - r;
      float sum = 0.0f;
      for (int j = 0; j <= n; ++j) {
        const float m = j > e ? 0.0f : binom(n, j) * binom(n - j, e - j) * ((e - j) % 2 ? -1.0f : 1.0f);
        sum += m * p[j * k + c];
      }
      pw[c][r] = sum;
    }
  const float dp = static_cast<float>(1.0 / nsteps);
  std::vector<std::array<float, 2>> pts;
  pts.reserve(static_cast<std::size_t>(nsteps) + 1);
  pts.push_back({q[0][0], q[0][1]});
  for (int i = 1; i < nsteps; ++i) {
    const float t = dp * static_cast<float>(i);
    float x[3];
    for (int c = 0; c < comps; ++c) {
      x[c] = pw[c][0];
      for (int r = 1; r <= n; ++r) x[c] = x[c] * t + pw[c][r];
    }
    const std::array<float, 2> pt = rational ? std::array<float, 2>{x[0] / x[2], x[1] / x[2]}
                                             : std::array<float, 2>{x[0], x[1]};
    pts.push_back(pt);
  }
  pts.push_back({q[n][0], q[n][1]});
  for (const auto& pt : pts) add_point(loop, pt[0], pt[1]);
}

// ArcTessellator::tessellateLinear's general case (pwl): an order 2 segment in equal
// steps of at most `rate` in u and v. (libGLU's axis-parallel segments take pwl_left
// and its kin, whose step counts differ slightly.)
void linear_arc(TrimLoop& loop, const float* p, int k, bool rational, float rate, int max_steps) {
  float s1 = rational ? p[0] / p[2] : p[0], t1 = rational ? p[1] / p[2] : p[1];
  const float s2 = rational ? p[k] / p[k + 2] : p[k], t2 = rational ? p[k + 1] / p[k + 2] : p[k + 1];
  auto steps = [&](float d) {
    const float r = std::fabs(d) / rate;
    return r >= 0.0f && r < 2147483647.0f ? 1 + static_cast<int>(std::fmin(r, static_cast<float>(max_steps - 1))) : 1;
  };
  const int n = std::max(steps(s2 - s1), steps(t2 - t1));
  const float ds = (s2 - s1) / static_cast<float>(n), dt = (t2 - t1) / static_cast<float>(n);
  for (int i = 0; i < n; ++i, s1 += ds, t1 += dt) add_point(loop, s1, t1);
  add_point(loop, s2, t2);
}

}  // namespace

std::vector<TrimLoop> trim_loops(const std::vector<Trim>& trims, float rate) {
  // A tiny rate (huge coordinates, a tiny tolerance) asks for millions of points: the
  // surface's NURBS trim segments share about 65,536.
  long segments = 0;
  for (const Trim& trim : trims)
    for (const TrimCurve& c : trim)
      if (c.is_nurbs) segments += c.nurbs.dir[0].segments();
  const int max_steps = static_cast<int>(std::max(1L, 65536L / std::max(1L, segments)));
  std::vector<TrimLoop> loops;
  for (const Trim& trim : trims) {
    TrimLoop l;
    for (const TrimCurve& c : trim) {
      if (!c.is_nurbs) {
        for (const auto& pt : c.pwl) add_point(l, pt[0], pt[1]);
        continue;
      }
      const KnotDirection& d = c.nurbs.dir[0];
      if (d.order < 2 || d.order > 24) continue;
      for (int seg = 0; seg < d.segments(); ++seg) {
        const float* p = c.nurbs.segment(seg);
        if (d.order == 2) linear_arc(l, p, c.nurbs.ncoords, c.nurbs.rational, rate, max_steps);
        else sample_arc(l, p, c.nurbs.ncoords, d.order, c.nurbs.rational, rate, max_steps);
      }
    }
    if (l.size() < 3) continue;
    if (l.front() != l.back()) l.push_back(l.front());  // libGLU wants it closed; close it
    loops.push_back(std::move(l));
  }
  return loops;
}

std::vector<TrimLoop> thin_loops(const std::vector<TrimLoop>& loops, float eps) {
  std::vector<TrimLoop> out;
  for (const TrimLoop& l : loops) {
    TrimLoop t;
    for (std::size_t i = 0; i < l.size(); ++i) {
      const bool last = i + 1 == l.size();
      if (!t.empty() && !last && std::fabs(l[i][0] - t.back()[0]) < eps && std::fabs(l[i][1] - t.back()[1]) < eps)
        continue;
      t.push_back(l[i]);
    }
    if (t.size() > 3) out.push_back(std::move(t));
    else out.push_back(l);
  }
  return out;
}

// Whether a loop's piece a-b (clipped to the patch) is no part of the region's border
// in the patch: a piece on one of the patch's sides belongs to the patch on its left,
// where the region is (libGLU splits such arcs to that side), and a piece that only
// touches the patch at a point is not in it.
static bool outside_patch(const std::array<float, 2>& a, const std::array<float, 2>& b, float u0, float u1, float v0,
                   float v1) {
  if (a[1] == b[1] && a[0] != b[0]) return (a[1] == v0 && b[0] < a[0]) || (a[1] == v1 && b[0] > a[0]);
  if (a[0] == b[0] && a[1] != b[1]) return (a[0] == u0 && b[1] > a[1]) || (a[0] == u1 && b[1] < a[1]);
  return false;
}

bool covers_patch(const std::vector<TrimLoop>& loops, float u0, float u1, float v0, float v1) {
  for (const TrimLoop& l : loops)
    if (crossed_by(l, u0, u1, v0, v1)) return false;
  return winding(loops, 0.5f * (u0 + u1), 0.5f * (v0 + v1)) >= 1;
}

bool region_box(const std::vector<TrimLoop>& loops, float u0, float u1, float v0, float v1, float box[4]) {
  bool any = false;
  auto add = [&](float u, float v) {
    if (!any) box[0] = box[1] = u, box[2] = box[3] = v, any = true;
    box[0] = std::fmin(box[0], u), box[1] = std::fmax(box[1], u);
    box[2] = std::fmin(box[2], v), box[3] = std::fmax(box[3], v);
  };
  for (const TrimLoop& l : loops)
    for (std::size_t i = 0; i + 1 < l.size(); ++i) {
      std::array<float, 2> a = l[i], b = l[i + 1];
      if (!clip(a, b, u0, u1, v0, v1) || outside_patch(a, b, u0, u1, v0, v1) || (a == b && l[i] != l[i + 1]))
        continue;
      add(a[0], a[1]);
      add(b[0], b[1]);
    }
  const float corner[4][2] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
  // A corner on a loop is in the box already; one inside the region by its winding.
  for (const auto& c : corner)
    if (winding(loops, c[0] + (c[0] == u0 ? 1e-6f : -1e-6f) * (u1 - u0), c[1] + (c[1] == v0 ? 1e-6f : -1e-6f) * (v1 - v0)) >= 1)
      add(c[0], c[1]);
  return any;
}

bool trim_side_points(const std::vector<TrimLoop>& loops, float fixed, bool along_u, float a, float b,
                      std::vector<float>& out) {
  const int f = along_u ? 1 : 0, t = 1 - f;  // the fixed coordinate, the one along the side
  bool along = false;
  out.clear();
  for (const TrimLoop& l : loops)
    for (std::size_t i = 0; i + 1 < l.size(); ++i) {
      const auto& p = l[i];
      const auto& q = l[i + 1];
      if (p[f] != fixed || q[f] != fixed) continue;
      if (std::fmax(p[t], q[t]) <= a || std::fmin(p[t], q[t]) >= b) continue;
      along = true;
      if (p[t] > a && p[t] < b) out.push_back(p[t]);
    }
  if (!along) return false;
  out.push_back(a);
  out.push_back(b);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return true;
}

namespace {

// The region's border contours in a rectangle, from the tessellator's boundary output.
struct Boundary {
  std::deque<std::array<GLdouble, 3>> points;
  std::vector<TrimLoop> contours;
};
void GLAPIENTRY b_begin(GLenum, void* data) { static_cast<Boundary*>(data)->contours.emplace_back(); }
void GLAPIENTRY b_vertex(void* p, void* data) {
  const GLdouble* d = static_cast<const GLdouble*>(p);
  static_cast<Boundary*>(data)->contours.back().push_back({static_cast<float>(d[0]), static_cast<float>(d[1])});
}
void GLAPIENTRY b_end(void* data) {
  TrimLoop& l = static_cast<Boundary*>(data)->contours.back();
  if (!l.empty()) l.push_back(l.front());
}
void GLAPIENTRY b_combine(GLdouble c[3], void*[4], GLfloat[4], void** out, void* data) {
  Boundary* b = static_cast<Boundary*>(data);
  b->points.push_back({c[0], c[1], 0});
  *out = b->points.back().data();
}

// The order in which monosplitInS(start, end) splits at `cuts`: the break point
// start + (end - start) / 2, then each half.
std::vector<float> split_order(const std::vector<float>& cuts) {
  std::vector<float> order;
  auto pre = [&](auto&& self, std::size_t a, std::size_t b) -> void {
    if (a >= b) return;
    const std::size_t m = a + (b - a) / 2;
    if (m < cuts.size()) order.push_back(cuts[m]);
    self(self, a, m);
    self(self, m + 1, b);
  };
  pre(pre, 0, cuts.size());
  return order;
}

// Each edge of the loops crossing x[c] = value strictly inside gets the crossing as a
// vertex (Subdivider::arc_split).
void insert_crossings(std::vector<TrimLoop>& loops, int c, float value) {
  for (TrimLoop& l : loops) {
    TrimLoop next;
    next.reserve(l.size() + 2);
    for (std::size_t i = 0; i + 1 < l.size(); ++i) {
      const auto& p = l[i];
      const auto& q = l[i + 1];
      next.push_back(p);
      if ((p[c] < value && value < q[c]) || (q[c] < value && value < p[c])) next.push_back(vert_interp(p, q, c, value));
    }
    if (!l.empty()) next.push_back(l.back());
    l = std::move(next);
  }
}

double signed_area(const TrimLoop& l) {
  double a = 0;
  for (std::size_t i = 0; i + 1 < l.size(); ++i) a += double(l[i][0]) * l[i + 1][1] - double(l[i + 1][0]) * l[i][1];
  return 0.5 * a;
}

}  // namespace

std::vector<std::vector<TrimLoop>> region_pieces(const std::vector<TrimLoop>& loops, float u0, float u1, float v0,
                                                 float v1, float v_rate, std::vector<float>* split_at, bool whole) {
  // Subdivider::findIrregularS: the region's border points that are extremes in v and
  // turn clockwise (the region on the loops' left) split the patch in u there.
  std::vector<float> cuts;
  for (const TrimLoop& l : loops) {
    const std::size_t n = l.size() - 1;  // closed: l[n] == l[0]
    if (l.size() < 4) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = l[(i + n - 1) % n];
      const auto& b = l[i];
      const auto& c = l[i + 1];
      if (!(b[0] > u0 && b[0] < u1 && b[1] > v0 && b[1] < v1)) continue;
      if (b[1] == a[1] && b[1] == c[1]) continue;
      if (!((b[1] <= a[1] && b[1] <= c[1]) || (b[1] >= a[1] && b[1] >= c[1]))) continue;
      const float area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
      if (area < 0) cuts.push_back(b[0]);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  // Each slab clips every loop: a loop of thousands of extremes (a zigzag) is drawn as
  // one piece instead, in bounded time.
  if (cuts.size() > 256) cuts.clear();
  if (split_at) *split_at = cuts;
  if (whole) cuts.clear();
  std::vector<float> xs = {u0};
  xs.insert(xs.end(), cuts.begin(), cuts.end());
  xs.push_back(u1);
  // libGLU splits the region one line at a time (monosplitInS: the middle break point
  // first), each split's crossings vertices of the region for the later ones, whose
  // crossings on the same edge interpolate between them.
  std::vector<TrimLoop> split_loops;
  if (!cuts.empty()) {
    split_loops = loops;
    for (float c : split_order(cuts)) insert_crossings(split_loops, 0, c);
  }
  const std::vector<TrimLoop>& src = cuts.empty() ? loops : split_loops;
  std::vector<std::vector<TrimLoop>> pieces;
  std::vector<std::array<float, 2>> ca, cb;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    // The region's connected parts in the slab: the tessellator's boundary contours
    // of the loops clipped to it, each counter-clockwise one with the holes in it.
    Boundary bd;
    GLUtesselator* t = gluNewTess();
    if (!t) return {};
    gluTessCallback(t, GLU_TESS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(&b_begin));
    gluTessCallback(t, GLU_TESS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(&b_vertex));
    gluTessCallback(t, GLU_TESS_END_DATA, reinterpret_cast<_GLUfuncptr>(&b_end));
    gluTessCallback(t, GLU_TESS_COMBINE_DATA, reinterpret_cast<_GLUfuncptr>(&b_combine));
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    gluTessNormal(t, 0, 0, 1);
    gluTessBeginPolygon(t, &bd);
    for (const TrimLoop& l : src) {
      if (l.size() < 4) continue;
      ca.assign(l.begin(), l.end() - 1);
      clip_polygon(ca, 0, xs[k], 1.0f, cb);
      clip_polygon(cb, 0, xs[k + 1], -1.0f, ca);
      clip_polygon(ca, 1, v0, 1.0f, cb);
      clip_polygon(cb, 1, v1, -1.0f, ca);
      if (ca.size() < 3) continue;
      gluTessBeginContour(t);
      for (const auto& q : ca) {
        bd.points.push_back({q[0], q[1], 0});
        gluTessVertex(t, bd.points.back().data(), bd.points.back().data());
      }
      gluTessEndContour(t);
    }
    gluTessEndPolygon(t);
    gluDeleteTess(t);
    // The split lines carry points at the interior v step from the low end
    // (Subdivider::join_s: ArcTessellator::pwl_left, pwl_right).
    for (TrimLoop& c : bd.contours) {
      if (!(v_rate > 0.0f) || c.size() < 2) continue;
      TrimLoop out;
      for (std::size_t i = 0; i + 1 < c.size(); ++i) {
        const auto& p = c[i];
        const auto& q = c[i + 1];
        out.push_back(p);
        const bool on_split = p[0] == q[0] && ((k > 0 && p[0] == xs[k]) || (k + 2 < xs.size() && p[0] == xs[k + 1]));
        if (!on_split || p[1] == q[1]) continue;
        const float lo = std::min(p[1], q[1]), hi = std::max(p[1], q[1]);
        const float r = (hi - lo) / v_rate;
        const int n = r >= 0.0f && r < 4096.0f ? 1 + static_cast<int>(r) : 1;
        const float step = (hi - lo) / static_cast<float>(n);
        std::vector<float> ts(static_cast<std::size_t>(n) > 0 ? static_cast<std::size_t>(n) - 1 : 0);
        float acc = lo;
        for (int j = 1; j < n; ++j) ts[static_cast<std::size_t>(j - 1)] = (acc += step);
        if (p[1] < q[1])
          for (float t : ts) out.push_back({p[0], t});
        else
          for (auto it = ts.rbegin(); it != ts.rend(); ++it) out.push_back({p[0], *it});
      }
      out.push_back(c.back());
      c = std::move(out);
    }
    // A loop vertex on a split line comes out of the clipping twice; libGLU's arcs
    // meet there once.
    for (TrimLoop& c : bd.contours) c.erase(std::unique(c.begin(), c.end()), c.end());
    const std::size_t first = pieces.size();
    std::vector<const TrimLoop*> holes;
    for (const TrimLoop& c : bd.contours) {
      if (c.size() < 4) continue;
      if (signed_area(c) > 0)
        pieces.push_back({c});
      else
        holes.push_back(&c);
    }
    for (const TrimLoop* h : holes)
      for (std::size_t p = first; p < pieces.size(); ++p)
        if (winding_of(pieces[p][0], (*h)[0][0], (*h)[0][1]) != 0) {
          pieces[p].push_back(*h);
          break;
        }
  }
  return pieces;
}

namespace {

// A tessellator of domain polygons into `out` under `winding`; false when GLU has no memory.
bool begin_tess(Tess& t, const DomainSink& out, GLenum winding) {
  t.out = &out;
  t.t = gluNewTess();
  if (!t.t) return false;
  gluTessCallback(t.t, GLU_TESS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(&on_begin));
  gluTessCallback(t.t, GLU_TESS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(&on_vertex));
  gluTessCallback(t.t, GLU_TESS_END_DATA, reinterpret_cast<_GLUfuncptr>(&on_end));
  gluTessCallback(t.t, GLU_TESS_COMBINE_DATA, reinterpret_cast<_GLUfuncptr>(&on_combine));
  gluTessProperty(t.t, GLU_TESS_WINDING_RULE, winding);
  gluTessNormal(t.t, 0, 0, 1);
  return true;
}

}  // namespace

void draw_trimmed_polygon(const std::vector<TrimLoop>& loops, const DomainSink& out) {
  Tess t;
  if (!begin_tess(t, out, GLU_TESS_WINDING_POSITIVE)) return;
  gluTessBeginPolygon(t.t, &t);
  for (const TrimLoop& l : loops)
    if (l.size() >= 4) contour(t, l.data(), l.size() - 1);
  gluTessEndPolygon(t.t);
  gluDeleteTess(t.t);
}

void draw_trimmed_patch(float u0, float u1, float v0, float v1, int nu, int nv, const std::vector<TrimLoop>& loops,
                        const DomainSink& out) {
  Tess t;
  if (!begin_tess(t, out, GLU_TESS_WINDING_ABS_GEQ_TWO)) return;
  // The grid lines as libGLU's gridWrap places them: the step added up in float, the
  // last line exact.
  auto lines = [](float a, float b, int n) {
    std::vector<float> x(static_cast<std::size_t>(n) + 1);
    const float step = (b - a) / static_cast<float>(n);
    float t = a;
    x[0] = a;
    for (int i = 1; i < n; ++i) x[i] = (t += step);
    x[n] = b;
    return x;
  };
  const std::vector<float> us = lines(u0, u1, nu), vs = lines(v0, v1, nv);
  // One evaluator grid for the patch, v from the top as libGLU's Slicer::evalRBArray
  // lays it; the cells wholly inside go through it row by row.
  out.grid(nu, u0, u1, nv, v1, v0);
  std::vector<const RowLoop*> near;
  // Each loop's part in each row, clipped to the patch first.
  std::vector<std::vector<std::vector<std::array<float, 2>>>> bands(loops.size());
  std::vector<std::array<float, 2>> clip_a, clip_b;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    const TrimLoop& l = loops[k];
    if (l.size() <= 3) continue;
    bands[k].resize(static_cast<std::size_t>(nv));
    clip_a.assign(l.begin(), l.end() - 1);
    clip_polygon(clip_a, 0, u0, 1.0f, clip_b);
    clip_polygon(clip_b, 0, u1, -1.0f, clip_a);
    clip_polygon(clip_a, 1, v0, 1.0f, clip_b);
    clip_polygon(clip_b, 1, v1, -1.0f, clip_a);
    split_bands(clip_a, vs, 0, nv, bands[k]);
  }
  std::vector<RowLoop> row_loops;
  std::vector<std::pair<float, int>> crossings;  // where the row's centre line crosses the loops
  int block = -1;                                // the first row of the pending block
  auto flush = [&](int end) {
    if (block < 0) return;
    out.mesh(GL_FILL, 0, nu, nv - end, nv - block);
    block = -1;
  };
  for (int j = 0; j < nv; ++j) {
    const float c0 = vs[j], c1 = vs[j + 1];
    const float vc = 0.5f * (c0 + c1);
    // The loops that reach into this row (most rows meet few of them).
    row_loops.clear();
    for (std::size_t k = 0; k < loops.size(); ++k)
      if (!bands[k].empty() && bands[k][static_cast<std::size_t>(j)].size() >= 3)
        row_loops.push_back({&loops[k], std::move(bands[k][static_cast<std::size_t>(j)])});
    crossings.clear();
    for (const RowLoop& r : row_loops)
      for (std::size_t k = 0, n = r.band.size(); k < n; ++k) {
        const float* p = r.band[k].data();
        const float* q = r.band[(k + 1) % n].data();
        const int dir = p[1] <= vc ? (q[1] > vc ? 1 : 0) : (q[1] <= vc ? -1 : 0);
        if (dir) crossings.push_back({p[0] + (vc - p[1]) * (q[0] - p[0]) / (q[1] - p[1]), dir});
      }
    std::sort(crossings.begin(), crossings.end());
    // The winding number at (u, vc): the loops' crossings to the right of u.
    std::size_t next = 0;
    int right = 0;
    for (const auto& c : crossings) right += c.second;
    auto winding_at = [&](float u) {
      while (next < crossings.size() && crossings[next].first <= u) right -= crossings[next++].second;
      return right;
    };
    // A row wholly inside joins the block of such rows above it, drawn by one evaluator
    // mesh (each grid point evaluated once; v from the top, as libGLU orients its meshes).
    bool full = true;
    for (int i = 0; i < nu && full; ++i) {
      const float a0 = us[i], a1 = us[i + 1];
      for (const RowLoop& l : row_loops)
        if (l.crosses(a0, a1, c0, c1)) full = false;
      if (full && winding_at(0.5f * (a0 + a1)) < 1) full = false;
    }
    next = 0;
    right = 0;
    for (const auto& c : crossings) right += c.second;
    if (full) {
      if (block < 0) block = j;
      continue;
    }
    flush(j);
    int run = -1;  // first cell of the current run of cells wholly inside: one mesh row
    auto close_run = [&](int end) {
      if (run < 0) return;
      out.mesh(GL_FILL, run, end, nv - 1 - j, nv - j);
      run = -1;
    };
    for (int i = 0; i < nu; ++i) {
      const float a0 = us[i], a1 = us[i + 1];
      near.clear();
      for (const RowLoop& l : row_loops)
        if (l.crosses(a0, a1, c0, c1)) near.push_back(&l);
      if (near.empty()) {
        if (winding_at(0.5f * (a0 + a1)) >= 1) {
          if (run < 0) run = i;
        } else {
          close_run(i);
        }
        continue;
      }
      close_run(i);
      // The loops that miss the cell wind a constant w0 around it: the cell is counted
      // 1 + w0 times, so that ABS_GEQ_TWO keeps where all loops wind once or more.
      int w0 = 0;
      for (const RowLoop& l : row_loops)
        if (std::find(near.begin(), near.end(), &l) == near.end()) w0 += l.winding(0.5f * (a0 + a1), 0.5f * (c0 + c1));
      if (w0 < 0) continue;
      gluTessBeginPolygon(t.t, &t);
      const std::array<float, 2> cell[4] = {{a0, c0}, {a1, c0}, {a1, c1}, {a0, c1}};
      for (int k = 0; k <= w0 && k < 4; ++k) contour(t, cell, 4);
      // Each loop through the cell clipped to it (its winding inside unchanged), so
      // that the tessellator sees the cell's few points, not the whole loop.
      for (const RowLoop* l : near) {
        clip_polygon(l->band, 0, a0, 1.0f, clip_b);
        clip_polygon(clip_b, 0, a1, -1.0f, clip_a);
        if (clip_a.size() >= 3) contour(t, clip_a.data(), clip_a.size());
      }
      gluTessEndPolygon(t.t);
      t.points.clear();
    }
    close_run(nu);
  }
  flush(nv);
  gluDeleteTess(t.t);
}

void outline_trimmed_patch(float u0, float u1, float v0, float v1, const std::vector<TrimLoop>& loops,
                           const DomainSink& out) {
  // Each run of a loop inside the patch, drawn against the loop's direction as libGLU
  // outlines its arcs (Subdivider::outline walks them backwards).
  std::vector<std::array<float, 2>> run;
  auto flush = [&] {
    if (run.size() >= 2) {
      out.begin(GL_LINE_STRIP);
      for (auto it = run.rbegin(); it != run.rend(); ++it) out.coord((*it)[0], (*it)[1]);
      out.end();
    }
    run.clear();
  };
  auto outside_side = [&](const std::array<float, 2>& a, const std::array<float, 2>& b) {
    return outside_patch(a, b, u0, u1, v0, v1);
  };
  for (const TrimLoop& l : loops) {
    for (std::size_t i = 0; i + 1 < l.size(); ++i) {
      std::array<float, 2> a = l[i], b = l[i + 1];
      // (An edge that only touches the patch at a point is not in it either.)
      if (!clip(a, b, u0, u1, v0, v1) || outside_side(a, b) || (a == b && l[i] != l[i + 1])) {
        flush();
        continue;
      }
      if (run.empty() || a != l[i]) {
        flush();
        run.push_back(a);
      }
      run.push_back(b);
      if (b != l[i + 1]) flush();
    }
    flush();
  }
}

std::vector<std::vector<float>> side_runs(float fixed, bool along_u, float a, float b, float rate,
                                          const std::vector<TrimLoop>& loops) {
  // Where the loops cross the side: the cut's pieces inside the region run between them.
  const int f = along_u ? 1 : 0, t = 1 - f;
  std::vector<float> cuts = {a, b};
  for (const TrimLoop& l : loops)
    for (std::size_t i = 0; i + 1 < l.size(); ++i) {
      const auto& p = l[i];
      const auto& q = l[i + 1];
      if ((p[f] < fixed && q[f] < fixed) || (p[f] > fixed && q[f] > fixed) || p[f] == q[f]) continue;
      // libGLU's vert_interp, as the bin split computes the crossing.
      const auto& lo = p[f] < q[f] ? p : q;
      const auto& hi = p[f] < q[f] ? q : p;
      const float x = p[f] == fixed   ? p[t]
                      : q[f] == fixed ? q[t]
                      : lo[t] == hi[t] ? lo[t]
                                       : lo[t] + (fixed - lo[f]) / (hi[f] - lo[f]) * (hi[t] - lo[t]);
      if (x > a && x < b) cuts.push_back(x);
    }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  // A loop's own edge along the side is the region's border there, drawn with the loop.
  auto on_loop = [&](float m) {
    for (const TrimLoop& l : loops)
      for (std::size_t i = 0; i + 1 < l.size(); ++i)
        if (l[i][f] == fixed && l[i + 1][f] == fixed && std::min(l[i][t], l[i + 1][t]) < m &&
            m < std::max(l[i][t], l[i + 1][t]))
          return true;
    return false;
  };
  std::vector<std::vector<float>> runs;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const float lo = cuts[k], hi = cuts[k + 1], m = 0.5f * (lo + hi);
    if ((along_u ? winding(loops, m, fixed) : winding(loops, fixed, m)) < 1 || on_loop(m)) continue;
    // ArcTessellator::pwl_left and its kin: steps_function's count, from the low end.
    const float r = (hi - lo) / rate;
    const int n = r >= 0.0f && r < 65535.0f ? 1 + static_cast<int>(r) : (r >= 65535.0f ? 65536 : 1);
    const float step = (hi - lo) / static_cast<float>(n);
    std::vector<float> x(static_cast<std::size_t>(n) + 1);
    float acc = lo;
    for (int i = 0; i < n; ++i, acc += step) x[i] = acc;
    x[n] = hi;
    runs.push_back(std::move(x));
  }
  return runs;
}

void outline_side_inside(float fixed, bool along_u, float a, float b, float rate, bool downwards,
                         const std::vector<TrimLoop>& loops, const DomainSink& out) {
  auto eval = [&](float x) { along_u ? out.coord(x, fixed) : out.coord(fixed, x); };
  for (const std::vector<float>& x : side_runs(fixed, along_u, a, b, rate, loops)) {
    out.begin(GL_LINE_STRIP);
    if (downwards)
      for (auto it = x.rbegin(); it != x.rend(); ++it) eval(*it);
    else
      for (float v : x) eval(v);
    out.end();
  }
}

void add_side_points(std::vector<TrimLoop>& piece, float fixed, bool along_u, const std::vector<float>& points) {
  const int f = along_u ? 1 : 0, t = 1 - f;
  for (TrimLoop& l : piece) {
    TrimLoop out;
    out.reserve(l.size());
    for (std::size_t i = 0; i + 1 < l.size(); ++i) {
      const auto& p = l[i];
      const auto& q = l[i + 1];
      out.push_back(p);
      if (p[f] != fixed || q[f] != fixed || p[t] == q[t]) continue;
      const float lo = std::min(p[t], q[t]), hi = std::max(p[t], q[t]);
      auto first = std::upper_bound(points.begin(), points.end(), lo);
      auto last = std::lower_bound(points.begin(), points.end(), hi);
      std::array<float, 2> x;
      x[f] = fixed;
      if (p[t] < q[t])
        for (auto it = first; it < last; ++it) x[t] = *it, out.push_back(x);
      else
        for (auto it = last; it > first;) x[t] = *--it, out.push_back(x);
    }
    out.push_back(l.back());
    l = std::move(out);
  }
}

std::vector<std::array<std::array<float, 2>, 3>> split_crossings(const std::vector<std::vector<TrimLoop>>& region,
                                                                 const std::vector<float>& cuts, int param) {
  std::vector<TrimLoop> loops;
  for (const auto& piece : region) loops.insert(loops.end(), piece.begin(), piece.end());
  std::vector<std::array<std::array<float, 2>, 3>> out;
  for (float c : split_order(cuts))
    for (TrimLoop& l : loops) {
      TrimLoop next;
      next.reserve(l.size());
      for (std::size_t i = 0; i + 1 < l.size(); ++i) {
        const auto& p = l[i];
        const auto& q = l[i + 1];
        next.push_back(p);
        if (!((p[param] < c && c < q[param]) || (q[param] < c && c < p[param]))) continue;
        const std::array<float, 2> x = vert_interp(p, q, param, c);
        out.push_back({q, x, p});
        next.push_back(x);
      }
      if (!l.empty()) next.push_back(l.back());
      l = std::move(next);
    }
  return out;
}

}  // namespace mgl::glu::nurbs
