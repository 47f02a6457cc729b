// libGLU's slicer for one trimmed loop (mono_poly.hpp). Each function names the SGI
// function whose decisions it takes; the arithmetic is libGLU's, in float.
#include "mono_poly.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace mgl::glu::nurbs {
namespace {

using Pt = std::array<float, 2>;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr Pt kNone = {kNaN, kNaN};  // what libGLU reads outside an array: compares false
constexpr double kZero = 0.00001;   // sampleMonoPoly.cc's ZERO

float area(const Pt& a, const Pt& b, const Pt& c) {
  const float bx = b[0] - a[0], by = b[1] - a[1], cx = c[0] - a[0], cy = c[1] - a[1];
  return bx * cy - cx * by;
}

// compV2InY / compV2InX: v then u, u then v.
int comp_y(const Pt& a, const Pt& b) {
  if (a[1] < b[1]) return -1;
  if (a[1] == b[1] && a[0] < b[0]) return -1;
  if (a[1] == b[1] && a[0] == b[0]) return 0;
  return 1;
}
int comp_x(const Pt& a, const Pt& b) {
  if (a[0] < b[0]) return -1;
  if (a[0] == b[0] && a[1] < b[1]) return -1;
  if (a[0] == b[0] && a[1] == b[1]) return 0;
  return 1;
}
using Comp = int (*)(const Pt&, const Pt&);

// Which of a monotone polygon's chains a mirrored step works on.
enum class Side { Left, Right };

// primStream: triangle fans, evaluated in order after the triangulation.
struct Prims {
  std::vector<Pt> pts;
  std::vector<int> lengths;
  int counter = 0;
  void begin() { counter = 0; }
  void insert(const Pt& p) {
    pts.push_back(p);
    ++counter;
  }
  void insert(float u, float v) { insert(Pt{u, v}); }
  void end() {
    if (counter) lengths.push_back(counter);
  }
  void triangle(const Pt& a, const Pt& b, const Pt& c) {
    begin();
    insert(a);
    insert(b);
    insert(c);
    end();
  }
};

// vertexArray, with libGLU's searches.
struct Chain {
  std::vector<Pt> a;
  int size() const { return static_cast<int>(a.size()); }
  const Pt& at(int i) const { return i >= 0 && i < size() ? a[static_cast<std::size_t>(i)] : kNone; }
  void add(const Pt& p) { a.push_back(p); }
  int index_below(float v, int start, int end) const {  // findIndexBelowGen
    if (start > end) return end + 1;
    if (at(end)[1] > v) return end + 1;
    int i = end - 1;
    for (; i >= start; --i)
      if (at(i)[1] > v) break;
    return i + 1;
  }
  int index_strict_below(float v, int start, int end) const {  // findIndexStrictBelowGen
    if (start > end) return end + 1;
    if (at(end)[1] >= v) return end + 1;
    int i = end - 1;
    for (; i >= start; --i)
      if (at(i)[1] >= v) break;
    return i + 1;
  }
  int index_first_above_equal(float v, int start, int end) const {  // findIndexFirstAboveEqualGen
    if (start > end) return start - 1;
    if (at(start)[1] < v) return start - 1;
    int i = start;
    for (; i <= end; ++i)
      if (at(i)[1] <= v) break;
    if (i > end) return end;
    if (at(i)[1] == v) return i;
    return i - 1;
  }
  int index_above(float v, int start, int end) const {  // findIndexAboveGen
    if (start > end) return start - 1;
    if (at(start)[1] < v) return start - 1;
    int i = start + 1;
    for (; i <= end; ++i)
      if (at(i)[1] < v) break;
    return i - 1;
  }
  int skip_equality(float v, int start, int end) const {  // skipEqualityFromStart
    if (at(start)[1] != v) return start;
    int i = start + 1;
    for (; i <= end; ++i)
      if (at(i)[1] != v) break;
    return i - 1;
  }
};

// reflexChain: the pending reflex vertices of a monotone chain.
struct Reflex {
  std::vector<Pt> q;
  bool increasing;
  explicit Reflex(bool inc) : increasing(inc) {}
  void output_fan(const Pt& v, Prims& ps) const {
    ps.begin();
    ps.insert(v);
    if (increasing)
      for (const Pt& p : q) ps.insert(p);
    else
      for (auto it = q.rbegin(); it != q.rend(); ++it) ps.insert(*it);
    ps.end();
  }
  void process(const Pt& v, Prims& ps) {
    if (q.size() <= 1) return q.push_back(v);
    const int j = static_cast<int>(q.size()) - 1;
    int i = j;
    for (; i >= 1; --i) {
      const auto& a = q[static_cast<std::size_t>(i - 1)];
      const auto& b = q[static_cast<std::size_t>(i)];
      const bool reflex = increasing ? area(a, b, v) <= 0.0f : area(v, b, a) <= 0.0f;
      if (reflex) break;
    }
    if (i < j) {
      ps.begin();
      ps.insert(v);
      if (increasing)
        for (int k = i; k <= j; ++k) ps.insert(q[static_cast<std::size_t>(k)]);
      else
        for (int k = j; k >= i; --k) ps.insert(q[static_cast<std::size_t>(k)]);
      ps.end();
    }
    q.resize(static_cast<std::size_t>(i) + 1);
    q.push_back(v);
  }
};

// monoTriangulationRecFunGen (and monoTriangulationRec, monoTriangulationRecGen,
// monoTriangulationRecFun, which are it with compV2InY or whole chains): a monotone
// polygon from top to bottom between an increasing and a decreasing chain.
void mono_rec(Pt top, const Pt& bot, const Chain* inc, int ic, int ie, const Chain* dec, int dc, int de, Comp comp,
              Prims& ps) {
  for (;;) {
    if (!inc || ic > ie) {
      if (!dec || dc > de) return;
      Reflex r(false);
      r.process(top, ps);
      for (int i = dc; i <= de; ++i) r.process(dec->at(i), ps);
      r.process(bot, ps);
      return;
    }
    if (!dec || dc > de) {
      Reflex r(true);
      r.process(top, ps);
      for (int i = ic; i <= ie; ++i) r.process(inc->at(i), ps);
      r.process(bot, ps);
      return;
    }
    if (comp(inc->at(ic), dec->at(dc)) <= 0) {
      Reflex r(false);
      r.process(top, ps);
      int i = dc;
      for (; i <= de; ++i) {
        if (comp(inc->at(ic), dec->at(i)) <= 0)
          r.process(dec->at(i), ps);
        else
          break;
      }
      r.output_fan(inc->at(ic), ps);
      top = dec->at(i - 1);
      dc = i;
    } else {
      Reflex r(true);
      r.process(top, ps);
      int i = ic;
      for (; i <= ie; ++i) {
        if (comp(inc->at(i), dec->at(dc)) > 0)
          r.process(inc->at(i), ps);
        else
          break;
      }
      r.output_fan(dec->at(dc), ps);
      top = inc->at(i - 1);
      ic = i;
    }
  }
}

// monoTriangulation2: a monotone polygon of one chain and the edge top-bot.
void mono2(const Pt& top, const Pt& bot, const Chain& c, int small, int large, bool is_inc, Prims& ps) {
  for (;;) {
    if (small > large) return;
    if (small == large) {
      if (is_inc)
        ps.triangle(c.at(small), bot, top);
      else
        ps.triangle(c.at(small), top, bot);
      return;
    }
    if (is_inc && bot[1] == c.at(large)[1]) {
      ps.triangle(bot, c.at(large - 1), c.at(large));
      --large;
      continue;
    }
    if (!is_inc && top[1] == c.at(small)[1]) {
      ps.triangle(top, c.at(small + 1), c.at(small));
      ++small;
      continue;
    }
    break;
  }
  Reflex r(is_inc);
  r.process(top, ps);
  for (int i = small; i <= large; ++i) r.process(c.at(i), ps);
  r.process(bot, ps);
}

// A polygon as libGLU's directedLine ring: lines of two or more points, each line's
// first point its head.
using Line = std::vector<Pt>;
using Ring = std::vector<Line>;

std::size_t next_of(const Ring& r, std::size_t i) { return i + 1 == r.size() ? 0 : i + 1; }
std::size_t prev_of(const Ring& r, std::size_t i) { return i == 0 ? r.size() - 1 : i - 1; }
const Pt& head(const Line& l) { return l.front(); }
const Pt& tail(const Line& l) { return l.back(); }

// monoTriangulationFun: the ring's extremes under `comp`, its two chains.
void mono_fun(const Ring& ring, Comp comp, Prims& ps) {
  if (ring.empty()) return;
  std::size_t top = 0, bot = 0;
  for (std::size_t t = 1; t < ring.size(); ++t) {
    if (comp(head(ring[top]), head(ring[t])) < 0) top = t;
    if (comp(head(ring[bot]), head(ring[t])) > 0) bot = t;
  }
  Chain inc, dec;
  for (std::size_t i = 1; i + 1 < ring[top].size(); ++i) inc.add(ring[top][i]);
  for (std::size_t t = next_of(ring, top); t != bot; t = next_of(ring, t))
    for (std::size_t i = 0; i + 1 < ring[t].size(); ++i) inc.add(ring[t][i]);
  for (std::size_t t = prev_of(ring, top); t != bot; t = prev_of(ring, t))
    for (std::size_t i = ring[t].size() - 1; i-- > 0;) dec.add(ring[t][i]);
  for (std::size_t i = ring[bot].size() - 1; i-- > 1;) dec.add(ring[bot][i]);
  if (inc.size() == 0 && dec.size() == 0) return;
  mono_rec(head(ring[top]), head(ring[bot]), &inc, 0, inc.size() - 1, &dec, 0, dec.size() - 1, comp, ps);
}

// partitionX.cc: a line's head is an interior cusp in u when it is extreme in u
// against both neighbours and the turn is reflex.
bool interior_cusp_x(const Ring& r, std::size_t i) {
  const Pt& t = head(r[i]);
  const Pt& p = head(r[prev_of(r, i)]);
  const Pt& n = head(r[next_of(r, i)]);
  const bool cusp = (comp_x(t, p) != -1 && comp_x(t, n) != -1) || (comp_x(t, p) != 1 && comp_x(t, n) != 1);
  if (!cusp) return false;
  const Pt& a = p;
  const Pt& b = t;
  const Pt& c = tail(r[i]);
  const float bx = 10 * (b[0] - a[0]), by = 10 * (b[1] - a[1]);
  const float cx = 10 * (c[0] - a[0]), cy = 10 * (c[1] - a[1]);
  return bx * cy - cx * by < -1.0e-6;
}

std::vector<std::size_t> interior_cusps_x(const Ring& r) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (interior_cusp_x(r, i)) out.push_back(i);
  return out;
}

// polygonConvert: the ring from line `from` on, in lines of two points.
Ring two_point_lines(const Ring& r, std::size_t from) {
  Ring out;
  std::size_t t = from;
  do {
    for (std::size_t i = 0; i + 1 < r[t].size(); ++i) out.push_back({r[t][i], r[t][i + 1]});
    t = next_of(r, t);
  } while (t != from);
  return out;
}

// findDiagonal_singleCuspX on a converted ring (its first line the cusp's).
std::ptrdiff_t diagonal_single_cusp_x(const Ring& r) {
  const bool minimal = comp_x(head(r[0]), tail(r[0])) == -1;
  for (std::size_t t = 1; t < r.size(); ++t)
    if (comp_x(head(r[0]), head(r[t])) == (minimal ? 1 : -1)) return static_cast<std::ptrdiff_t>(t);
  return -1;
}

// connectDiagonal_2slines between the heads of lines 0 and `o`, and the two halves
// through monoTriangulationFun in u.
void split_at_diagonal(const Ring& r, std::size_t o, Prims& ps) {
  Ring p1, p2;
  p1.push_back({head(r[o]), head(r[0])});
  for (std::size_t t = 0; t < o; ++t) p1.push_back(r[t]);
  p2.push_back({head(r[0]), head(r[o])});
  for (std::size_t t = o; t < r.size(); ++t) p2.push_back(r[t]);
  mono_fun(p1, comp_x, ps);
  mono_fun(p2, comp_x, ps);
}

// The part of monoTriangulationOpt and monoTriangulationRecGenOpt they share: a ring
// monotone in u, or with one interior cusp in u split there; `many` for the others.
template <class Many>
void mono_opt(const Ring& ring, Prims& ps, Many many) {
  const auto cusps = interior_cusps_x(ring);
  if (cusps.empty()) return mono_fun(ring, comp_x, ps);
  if (cusps.size() == 1) {
    const Ring conv = two_point_lines(ring, cusps[0]);
    const std::ptrdiff_t other = diagonal_single_cusp_x(conv);
    if (other < 0) return mono_fun(ring, comp_x, ps);
    return split_at_diagonal(conv, static_cast<std::size_t>(other), ps);
  }
  many();
}

// monoTriangulationOpt.
void mono_triangulation_opt(const Ring& ring, Prims& ps) {
  mono_opt(ring, ps, [&] { mono_fun(ring, comp_y, ps); });
}

// monoTriangulationRecGenOpt: the polygon top, inc chain, bot, dec chain (reversed).
void mono_rec_gen_opt(const Pt& top, const Pt& bot, const Chain* inc, int ic, int ie, const Chain* dec, int dc,
                      int de, Prims& ps) {
  std::vector<Pt> pts;
  pts.push_back(top);
  if (inc)
    for (int i = ic; i <= ie; ++i) pts.push_back(inc->at(i));
  pts.push_back(bot);
  if (dec)
    for (int i = de; i >= dc; --i) pts.push_back(dec->at(i));
  Ring ring;
  for (std::size_t i = 0; i < pts.size(); ++i) ring.push_back({pts[i], pts[(i + 1) % pts.size()]});
  // Several cusps: libGLU partitions the polygon into u-monotone parts (monoPolyPart);
  // miniGL triangulates it as monotone in v instead (its other triangles stay inside
  // the same polygon).
  mono_opt(ring, ps, [&] { mono_fun(ring, comp_y, ps); });
}

// gridWrap: the u and v lines, the step added up in float, the last line exact.
struct Grid {
  int nu = 0, nv = 0;
  float umin = 0, umax = 0, vmin = 0, vmax = 0;
  std::vector<float> u, v;
  Grid(int nul, int nvl, float u0, float u1, float v0, float v1)
      : nu(nul), nv(nvl), umin(u0), umax(u1), vmin(v0), vmax(v1) {
    auto lines = [](std::vector<float>& x, int n, float a, float b) {
      x.resize(static_cast<std::size_t>(n));
      const float d = (b - a) / static_cast<float>(n - 1);
      float t = a;
      x[0] = t;
      for (int i = 1; i < n; ++i) x[static_cast<std::size_t>(i)] = (t += d);
      x[static_cast<std::size_t>(n - 1)] = b;
    };
    lines(u, nu, u0, u1);
    lines(v, nv, v0, v1);
  }
  float uval(int i) const { return u[static_cast<std::size_t>(std::clamp(i, 0, nu - 1))]; }
  float vval(int j) const { return v[static_cast<std::size_t>(std::clamp(j, 0, nv - 1))]; }
  // outputFanWithPoint
  void fan_with_point(int vl, int ul, int ur, const Pt& p, Prims& ps) const {
    if (ul >= ur) return;
    ps.begin();
    ps.insert(p);
    if (p[1] > vval(vl))
      for (int i = ul; i <= ur; ++i) ps.insert(uval(i), vval(vl));
    else
      for (int i = ur; i >= ul; --i) ps.insert(uval(i), vval(vl));
    ps.end();
  }
};

// gridBoundaryChain: one grid point a v line (the ith line is the grid's first - i),
// with the inner index of the cells below it.
struct GridChain {
  const Grid* g;
  int first, n;
  std::vector<int> uline, inner;
  std::vector<Pt> vert;
  GridChain(const Grid& gr, int f, std::vector<int> ul, std::vector<int> in)
      : g(&gr), first(f), n(static_cast<int>(ul.size())), uline(std::move(ul)), inner(std::move(in)) {
    for (int i = 0; i < n; ++i) vert.push_back({g->uval(uline[static_cast<std::size_t>(i)]), g->vval(first - i)});
  }
  int ci(int i) const { return std::clamp(i, 0, n - 1); }
  int vline(int i) const { return first - i; }
  int ul(int i) const { return uline[static_cast<std::size_t>(ci(i))]; }
  int in(int i) const { return inner[static_cast<std::size_t>(ci(i))]; }
  const Pt& vtx(int i) const { return vert[static_cast<std::size_t>(ci(i))]; }
  float u(int i) const { return vtx(i)[0]; }
  float v(int i) const { return vtx(i)[1]; }
  float inner_u(int i) const { return g->uval(in(i)); }
  int lookfor(float vv, int i1, int i2) const {
    while (i1 < i2 - 1) {
      const int mid = (i1 + i2) / 2;
      if (vv > v(mid))
        i2 = mid;
      else
        i1 = mid;
    }
    return i1;
  }
  // leftEndFan / rightEndFan: the fan between grid lines i - 1 and i where the chain's
  // grid points step outwards (to the apex on line i - 1) or inwards (to line i's).
  void end_fan(Side side, int i, Prims& ps) const {
    const int a = side == Side::Left ? ul(i) : ul(i - 1), b = side == Side::Left ? ul(i - 1) : ul(i);
    if (a < b) {
      ps.begin();
      ps.insert(vtx(i - 1));
      for (int j = a; j <= b; ++j) ps.insert(g->uval(j), v(i));
      ps.end();
    } else if (a > b) {
      ps.begin();
      ps.insert(vtx(i));
      for (int j = a; j >= b; --j) ps.insert(g->uval(j), v(i - 1));
      ps.end();
    }
  }
};

// rectBlock: the inner cells between two grid lines of a chain pair, row by row.
struct Block {
  int up, low;
  std::vector<int> left, right;
};

// triangulateXYMono: between an upper and a lower row of points, left to right.
void xy_mono(const std::vector<Pt>& upper, const std::vector<Pt>& lower, Prims& ps) {
  const int nup = static_cast<int>(upper.size()), nlo = static_cast<int>(lower.size());
  if (nup < 1 || nlo < 1) return;
  auto U = [&](int k) { return upper[static_cast<std::size_t>(k)]; };
  auto L = [&](int k) { return lower[static_cast<std::size_t>(k)]; };
  int i, j;
  Pt left_most;
  if (U(0)[0] <= L(0)[0])
    i = 1, j = 0, left_most = U(0);
  else
    i = 0, j = 1, left_most = L(0);
  for (;;) {
    if (i >= nup) {
      if (j < nlo - 1) {
        ps.begin();
        ps.insert(left_most);
        for (; j < nlo; ++j) ps.insert(L(j));
        ps.end();
      }
      return;
    }
    if (j >= nlo) {
      if (i < nup - 1) {
        ps.begin();
        ps.insert(left_most);
        for (int k = nup - 1; k >= i; --k) ps.insert(U(k));
        ps.end();
      }
      return;
    }
    if (U(i)[0] <= L(j)[0]) {
      ps.begin();
      ps.insert(L(j));
      int k = i;
      while (k < nup && !(U(k)[0] > L(j)[0])) ++k;
      --k;
      for (int l = k; l >= i; --l) ps.insert(U(l));
      ps.insert(left_most);
      ps.end();
      i = k + 1;
      left_most = U(k);
    } else {
      ps.begin();
      ps.insert(U(i));
      ps.insert(left_most);
      int k = j;
      while (k < nlo && !(L(k)[0] >= U(i)[0])) ps.insert(L(k++));
      ps.end();
      j = k;
      left_most = L(j - 1);
    }
  }
}

// triangulateXYMonoTB: between a left and a right column of points, top to bottom
// (libGLU's fan where the left column runs out repeats one point; kept).
void xy_mono_tb(const std::vector<Pt>& lv, const std::vector<Pt>& rv, Prims& ps) {
  const int nl = static_cast<int>(lv.size()), nr = static_cast<int>(rv.size());
  if (nl < 1 || nr < 1) return;
  auto Lf = [&](int k) { return lv[static_cast<std::size_t>(k)]; };
  auto R = [&](int k) { return rv[static_cast<std::size_t>(k)]; };
  int i, j;
  Pt top_most;
  if (Lf(0)[1] >= R(0)[1])
    i = 1, j = 0, top_most = Lf(0);
  else
    i = 0, j = 1, top_most = R(0);
  for (;;) {
    if (i >= nl) {
      if (j < nr - 1) {
        ps.begin();
        ps.insert(top_most);
        for (int k = nr - 1; k >= j; --k) ps.insert(R(j));
        ps.end();
      }
      return;
    }
    if (j >= nr) {
      if (i < nl - 1) {
        ps.begin();
        ps.insert(top_most);
        for (int k = i; k < nl; ++k) ps.insert(Lf(k));
        ps.end();
      }
      return;
    }
    if (Lf(i)[1] >= R(j)[1]) {
      ps.begin();
      ps.insert(R(j));
      ps.insert(top_most);
      int k = i;
      while (k < nl && !(Lf(k)[1] < R(j)[1])) ++k;
      --k;
      for (int l = i; l <= k; ++l) ps.insert(Lf(l));
      ps.end();
      i = k + 1;
      top_most = Lf(k);
    } else {
      ps.begin();
      ps.insert(Lf(i));
      int k = j;
      while (k < nr && !(R(k)[1] <= Lf(i)[1])) ++k;
      --k;
      for (int l = k; l >= j; --l) ps.insert(R(l));
      ps.insert(top_most);
      ps.end();
      j = k + 1;
      top_most = R(j - 1);
    }
  }
}

// stripOfFanLeft / stripOfFanRight: the trim points from small to large index against
// the grid points of one v line from ulSmall to ulLarge.
void strip_of_fan(const Chain& c, int large, int small, const Grid& g, int vl, int ul_small, int ul_large, Prims& ps,
                  bool grid_up, bool left) {
  if (large < small) return;
  const float gv = g.vval(vl);
  std::vector<Pt> trim, grid;
  const bool ascending = left ? grid_up : !grid_up;
  if (ascending)
    for (int i = small; i <= large; ++i) trim.push_back(c.at(i));
  else
    for (int i = large; i >= small; --i) trim.push_back(c.at(i));
  for (int i = ul_small; i <= ul_large; ++i) grid.push_back({g.uval(i), gv});
  if (grid_up)
    xy_mono(grid, trim, ps);
  else
    xy_mono(trim, grid, ps);
}

// The polygons sampleLeftOneGridStep and sampleRightOneGridStep build between two grid
// lines (their other code is unreachable in libGLU), through monoTriangulationOpt.
void ring_from_points(const std::vector<Pt>& pts, Ring& ring) {
  ring.clear();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) ring.push_back({pts[i], pts[i + 1]});
}

int check_middle(const Chain& c, int begin, int end, float vup, float vbelow) {
  for (int i = begin; i <= end; ++i)
    if (c.at(i)[1] < vup && c.at(i)[1] > vbelow) return i;
  return -1;
}

// sampleLeftOneGridStep / sampleRightOneGridStep: between grid lines s and s + 1, the
// chain's points b..e and the grid's boundary points of the side.
void one_grid_step(Side side, const Chain& c, int b, int e, const GridChain& gc, int s, Prims& ps) {
  if (check_middle(c, b, e, gc.v(s), gc.v(s + 1)) < 0) {
    gc.end_fan(side, s + 1, ps);
    mono2(gc.vtx(s), gc.vtx(s + 1), c, b, e, side == Side::Left, ps);
    return;
  }
  const Grid& g = *gc.g;
  const int inner = gc.in(s + 1), upper = gc.ul(s), lower = gc.ul(s + 1);
  const float uv = gc.v(s), lv = gc.v(s + 1);
  std::vector<Pt> pts;
  // The lines counter-clockwise, from where libGLU starts them: on the left the upper
  // grid line from the inner index outwards, down the trim chain, the lower line to the
  // inner index, up the inner u line; on the right the upper line from the outer end
  // inwards, down the inner u line, the lower line outwards, up the trim chain.
  if (side == Side::Left) {
    for (int i = inner; i > upper; --i) pts.push_back({g.uval(i), uv});
    pts.push_back({g.uval(upper), uv});
    for (int i = b; i <= e; ++i) pts.push_back(c.at(i));
    pts.push_back({g.uval(lower), lv});
    for (int i = lower; i < inner; ++i) pts.push_back({g.uval(i + 1), lv});
    pts.push_back({g.uval(inner), uv});
  } else {
    for (int i = upper; i > inner; --i) pts.push_back({g.uval(i), uv});
    pts.push_back({g.uval(inner), uv});
    pts.push_back({g.uval(inner), lv});
    for (int i = inner; i < lower; ++i) pts.push_back({g.uval(i + 1), lv});
    for (int i = e; i >= b; --i) pts.push_back(c.at(i));
    pts.push_back({g.uval(upper), uv});
  }
  Ring ring;
  ring_from_points(pts, ring);
  mono_triangulation_opt(ring, ps);
}

// The staircase of grid points between two grid lines and one trim edge
// (sampleLeftSingleTrimEdgeRegion / sampleRightSingleTrimEdgeRegion).
void single_edge(Side side, const Pt& up, const Pt& lo, const GridChain& gc, int bi, int ei, Prims& ps) {
  Chain va;
  va.add(gc.vtx(bi));
  for (int i = bi + 1; i <= ei; ++i) {
    va.add(gc.vtx(i));
    gc.end_fan(side, i, ps);
  }
  mono2(up, lo, va, 0, ei - bi, side == Side::Right, ps);
}

// sampleLeftStripRecF / sampleRightStripRecF: the strip between the chain and the
// grid's boundary points, a grid step at a time.
void strip_rec(Side side, const Chain& c, int top, int bot, const GridChain& gc, int gs, int ge, Prims& ps) {
  const bool left = side == Side::Left;
  while (top <= bot && gs < ge) {
    const float second = gc.v(gs + 1);
    // The chain's part down to the next grid line: on the left to its first point on
    // the line, on the right to its last (they differ where the chain runs along it).
    int i1 = top;
    while (left ? c.at(i1)[1] > second : c.at(i1)[1] >= second) {
      ++i1;
      if (i1 > bot) break;
    }
    if (!left || i1 > bot || c.at(i1)[1] < second) --i1;
    one_grid_step(side, c, top, i1, gc, gs, ps);
    if (c.at(i1)[1] == second) {
      top = i1;
      gs = gs + 1;
    } else if (i1 < bot) {
      const Pt upper = c.at(i1), lower = c.at(i1 + 1);
      int i2 = gs + 1;
      while (left ? gc.v(i2) >= lower[1] : gc.v(i2) > lower[1]) {
        ++i2;
        if (i2 > ge) break;
      }
      --i2;
      single_edge(side, upper, lower, gc, gs + 1, i2, ps);
      top = i1 + 1;
      gs = i2;
    } else {
      return;
    }
  }
}

// sampleLeftSingleTrimEdgeRegionGen / sampleRightSingleTrimEdgeRegionGen: the region
// between the side's own chain `own` (from os to oe) and the grid chain with the
// other chain's points above (oub..oue) and below (odb..ode) it.
void edge_region_gen(Side side, const Pt& top, const Pt& bot, const Chain& own, int os, int oe, const GridChain& gc,
                     int gb, int ge, const Chain& other, int oub, int oue, int odb, int ode, Prims& ps) {
  Chain va;
  for (int i = oub; i <= oue; ++i) va.add(other.at(i));
  va.add(gc.vtx(gb));
  for (int i = gb + 1; i <= ge; ++i) {
    va.add(gc.vtx(i));
    gc.end_fan(side, i, ps);
  }
  for (int i = odb; i <= ode; ++i) va.add(other.at(i));
  if (side == Side::Left)
    mono_rec(top, bot, &own, os, oe, &va, 0, va.size() - 1, comp_y, ps);
  else
    mono_rec(top, bot, &va, 0, va.size() - 1, &own, os, oe, comp_y, ps);
}

// A connected component's four corners (findUpCorners / findDownCorners): where 0 is
// the left chain, 1 the top (bottom) vertex, 2 the right chain.
struct Corner {
  int where = 1, index = 0;
};

bool intersect_chain(const Chain& c, int start, int end, const Pt& a, const Pt& b) {  // DBG_intersectChain
  for (int i = start; i <= end - 2; ++i) {
    const Pt& p = c.at(i);
    const Pt& q = c.at(i + 1);
    if (area(p, q, a) * area(p, q, b) < 0 && area(a, b, p) * area(a, b, q) < 0) return true;
  }
  return false;
}

void find_up_corners(const Pt& top, const Chain& lc, int ls, int le, const Chain& rc, int rs, int re, float v,
                     float uleft, float uright, Corner& lcor, Corner& rcor) {
  const Pt lg = {uleft, v}, rg = {uright, v};
  const int i1 = lc.index_first_above_equal(v, ls, le);
  int i2 = rc.index_first_above_equal(v, rs, re);
  if (i2 >= ls) i2 = rc.skip_equality(v, i2, re);  // libGLU compares with the left start
  if (i1 < ls && i2 < rs) {
    lcor.where = 1;
    rcor.where = 1;
  } else if (i1 < ls) {
    rcor = {2, i2};
    float mn = rc.at(i2)[0];
    int ti = i2;
    for (int i = i2 - 1; i >= rs; --i)
      if (rc.at(i)[0] < mn) mn = rc.at(i)[0], ti = i;
    if (intersect_chain(rc, rs, re, lg, top))
      lcor = {2, i2};
    else if (top[0] < mn)
      lcor.where = 1;
    else
      lcor = {2, ti};
  } else if (i2 < rs) {
    lcor = {0, i1};
    float mx = lc.at(i1)[0];
    int ti = i1;
    for (int i = i1 - 1; i >= ls; --i)
      if (lc.at(i)[0] > mx) mx = lc.at(i)[0], ti = i;
    if (intersect_chain(lc, ls, le, rg, top))
      rcor = {0, i1};
    else if (top[0] > mx)
      rcor.where = 1;
    else
      rcor = {0, ti};
  } else if (lc.at(i1)[1] <= rc.at(i2)[1]) {
    lcor = {0, i1};
    int ti = i1;
    float mx = lc.at(i1)[0];
    for (int i = i1 - 1; i >= ls; --i) {
      if (lc.at(i)[1] > rc.at(i2)[1]) break;
      if (lc.at(i)[0] > mx) ti = i, mx = lc.at(i)[0];
    }
    if (intersect_chain(lc, ls, le, rg, rc.at(i2)))
      rcor = {0, i1};
    else if (mx >= rc.at(i2)[0] || mx >= uright)
      rcor = {0, ti};
    else
      rcor = {2, i2};
  } else {
    rcor = {2, i2};
    int ti = i2;
    float mn = rc.at(i2)[0];
    for (int i = i2 - 1; i >= rs; --i) {
      if (rc.at(i)[1] > lc.at(i1)[1]) break;
      if (rc.at(i)[0] < mn) ti = i, mn = rc.at(i)[0];
    }
    if (intersect_chain(rc, rs, re, lg, lc.at(i1)))
      lcor = {2, i2};
    else if (mn <= lc.at(i1)[0] || mn <= uleft)
      lcor = {2, ti};
    else
      lcor = {0, i1};
  }
}

void find_down_corners(const Pt& bot, const Chain& lc, int ls, int le, const Chain& rc, int rs, int re, float v,
                       float uleft, float uright, Corner& lcor, Corner& rcor) {
  const Pt lg = {uleft, v}, rg = {uright, v};
  const int i1 = lc.index_below(v, ls, le);
  int i2 = rc.index_below(v, rs, re);
  if (i2 <= re) i2 = rc.skip_equality(v, i2, re);
  if (i1 > le && i2 > re) {
    lcor.where = 1;
    rcor.where = 1;
  } else if (i1 > le) {
    rcor = {2, i2};
    float mn = rc.at(i2)[0];
    int ti = i2;
    for (int i = i2 + 1; i <= re; ++i)
      if (rc.at(i)[0] < mn) ti = i, mn = rc.at(i)[0];
    if (intersect_chain(rc, rs, re, lg, bot))
      lcor = {2, i2};
    else if (bot[0] < mn)
      lcor.where = 1;
    else
      lcor = {2, ti};
  } else if (i2 > re) {
    lcor = {0, i1};
    int ti = i1;
    for (; ti <= le; ++ti)
      if (lc.at(ti)[1] < v) break;
    if (ti > le) {
      rcor.where = 1;
    } else {
      float mx = lc.at(ti)[0];
      for (int i = ti; i <= le; ++i)
        if (lc.at(i)[0] > mx) ti = i, mx = lc.at(i)[0];
      if (intersect_chain(lc, ls, le, rg, bot))
        rcor = {0, i1};
      else if (bot[0] > mx)
        rcor.where = 1;
      else
        rcor = {0, ti};
    }
  } else if (lc.at(i1)[1] >= rc.at(i2)[1]) {
    lcor = {0, i1};
    int ti = i1;
    float mx = lc.at(i1)[0];
    for (int i = i1 + 1; i <= le; ++i) {
      if (lc.at(i)[1] < rc.at(i2)[1]) break;
      if (lc.at(i)[0] > mx) ti = i, mx = lc.at(i)[0];
    }
    if (intersect_chain(lc, ls, le, rg, rc.at(i2)))
      rcor = {0, i1};
    else if (mx >= rc.at(i2)[0] || mx >= uright)
      rcor = {0, ti};
    else
      rcor = {2, i2};
  } else {
    rcor = {2, i2};
    int ti = i2;
    float mn = rc.at(i2)[0];
    for (int i = i2 + 1; i <= re; ++i) {
      if (rc.at(i)[1] < lc.at(i1)[1]) break;
      if (rc.at(i)[0] < mn) ti = i, mn = rc.at(i)[0];
    }
    if (intersect_chain(rc, rs, re, lg, lc.at(i1)))
      lcor = {2, i2};
    else if (mn <= lc.at(i1)[0] || mn <= uleft)
      lcor = {2, ti};
    else
      lcor = {0, i1};
  }
}

// findNeckF: where the component ends, the two chain points of the narrowest place
// below grid line gs.
bool find_neck(const Chain& lc, int bl, const Chain& rc, int br, const GridChain& lg, const GridChain& rg, int gs,
               int& nl, int& nr) {
  if (bl >= lc.size() || br >= rc.size()) return false;
  const float v = std::min(lc.at(bl)[1], rc.at(br)[1]);
  int i = gs;
  for (; i < lg.n; ++i)
    if (lg.v(i) <= v && lg.ul(i) <= rg.ul(i)) break;
  if (i == lg.n) return false;
  int bl2 = lc.index_first_above_equal(lg.v(i), bl, lc.size() - 1) - 1;
  int br2 = rc.index_first_above_equal(lg.v(i), br, rc.size() - 1) - 1;
  if (br2 < br) br2 = br;
  if (bl2 < bl) bl2 = bl;
  int ti = bl;
  float t = lc.at(ti)[0];
  for (int k = bl + 1; k <= bl2; ++k)
    if (lc.at(k)[0] > t) t = lc.at(k)[0], ti = k;
  nl = ti;
  ti = br;
  t = rc.at(ti)[0];
  for (int k = br + 1; k <= br2; ++k)
    if (rc.at(k)[0] < t) t = rc.at(k)[0], ti = k;
  nr = ti;
  return true;
}

// sampleCompLeft / sampleCompRight: the part of a connected component between the
// side's chain and its grid chain, from the up corner to the down corner (a corner
// on the side's own chain is where 0 (left) or 2 (right) says).
void comp_side(Side side, const Pt& top, const Pt& bot, const Chain& lc, int ls, int le, const Chain& rc, int rs,
               int re, const GridChain& gc, int g1, int g2, Corner up, Corner down, Prims& ps) {
  const bool left = side == Side::Left;
  const Chain& own = left ? lc : rc;
  const Chain& other = left ? rc : lc;
  const int os = left ? ls : rs, oe = left ? le : re, ostart = left ? rs : ls, oend = left ? re : le;
  const int mine = left ? 0 : 2;
  const int mid1 = own.index_below(gc.v(g1), os, oe);
  int mid2 = -1, gmid1 = 0, gmid2 = 0;
  if (mid1 <= oe && g1 < g2 && own.at(mid1)[1] >= gc.v(g2)) {
    mid2 = own.index_above(gc.v(g2), mid1, oe);
    if (left) {
      // sampleCompLeft bisects (gridBoundaryChain::lookfor); sampleCompRight walks the
      // lines, which differ where lines and chain points share a v.
      gmid1 = gc.lookfor(own.at(mid1)[1], g1, g2);
      gmid2 = 1 + gc.lookfor(own.at(mid2)[1], gmid1, g2);
    } else {
      const float t1 = own.at(mid1)[1];
      gmid1 = g1;
      if (gc.v(g1) != t1) {
        while (gmid1 < gc.n && gc.v(gmid1) > t1) ++gmid1;
        --gmid1;
      }
      const float t2 = own.at(mid2)[1];
      for (gmid2 = gmid1 + 1; gmid2 <= g2; ++gmid2)
        if (gc.v(gmid2) <= t2) break;
    }
  }
  Pt ctop, cbot;
  int cos, coe, coue, cods;  // the own chain's run, the other chain's ends above and below
  if (up.where == mine)
    ctop = own.at(up.index), cos = up.index + 1, coue = -1;
  else if (up.where == 1)
    ctop = top, cos = os, coue = -1;
  else
    ctop = top, cos = os, coue = up.index;
  if (down.where == mine)
    cbot = own.at(down.index), coe = down.index - 1, cods = oend + 1;
  else if (down.where == 1)
    cbot = bot, coe = oe, cods = oend + 1;
  else
    cbot = bot, coe = oe, cods = down.index;
  if (mid2 >= 0) {
    edge_region_gen(side, ctop, own.at(mid1), own, cos, mid1 - 1, gc, g1, gmid1, other, ostart, coue, 0, -1, ps);
    edge_region_gen(side, own.at(mid2), cbot, own, mid2 + 1, coe, gc, gmid2, g2, other, 0, -1, cods, oend, ps);
    strip_rec(side, own, mid1, mid2, gc, gmid1, gmid2, ps);
  } else {
    edge_region_gen(side, ctop, cbot, own, cos, coe, gc, g1, g2, other, ostart, coue, cods, oend, ps);
  }
}

// sampleTopRightWithGridLine(Post).
void top_right_with_grid_line(const Pt& top, const Chain& rc, int rs, int re, const Grid& g, int gv, int lu, int ru,
                              Prims& ps) {
  if (re < rs) return g.fan_with_point(gv, lu, ru, top, ps);
  // findTopRightSegment
  const float u = g.uval(ru);
  int large = re;
  for (; large >= rs; --large)
    if (rc.at(large)[0] <= u) break;
  int small = 0;
  if (large >= rs) {
    int i = large;
    for (; i > rs; --i)
      if (rc.at(i - 1)[0] >= rc.at(i)[0]) break;
    small = i;
  }
  if (large < re) {
    const Pt ttop = large >= rs ? rc.at(large) : top;
    const Pt tbot = {g.uval(ru), g.vval(gv)};
    mono_rec_gen_opt(ttop, tbot, nullptr, 1, 0, &rc, large + 1, re, ps);
  }
  if (large >= rs) {
    strip_of_fan(rc, large, small, g, gv, lu, ru, ps, false, false);
    mono2(top, {g.uval(lu), g.vval(gv)}, rc, rs, small, false, ps);
  } else {
    g.fan_with_point(gv, lu, ru, top, ps);
  }
}

// sampleCompTopSimpleOpt.
void comp_top_simple_opt(const Grid& g, int gv, Pt top, Pt bot, const Chain* inc, int ic, int ie, const Chain* dec,
                         int dc, int de, Prims& ps) {
  for (;;) {
    if (gv <= 0 || de < dc || ie < ic || !inc || !dec) return mono_rec_gen_opt(top, bot, inc, ic, ie, dec, dc, de, ps);
    if (gv + 1 >= g.nv || g.vval(gv + 1) >= top[1]) return mono_rec_gen_opt(top, bot, inc, ic, ie, dec, dc, de, ps);
    const float cur = g.vval(gv + 1);
    if (inc->at(ie)[1] <= cur && dec->at(de)[1] < cur) {
      int i = ie;
      for (; i >= ic; --i)
        if (inc->at(i)[1] > cur) break;
      ++i;
      int j = de;
      for (; j >= dc; --j)
        if (dec->at(j)[1] >= cur) break;
      ++j;
      if (inc->at(i)[1] <= dec->at(j)[1]) {
        int k = j;
        for (; k <= de; ++k)
          if (dec->at(k)[1] < inc->at(i)[1]) break;
        float ti = static_cast<float>(j);
        float mn = std::fabs(inc->at(i)[0] - dec->at(j)[0]);
        for (int l = j + 1; l <= k - 1; ++l)
          if (std::fabs(inc->at(i)[0] - dec->at(l)[0]) <= mn)
            mn = std::fabs(inc->at(i)[0] - dec->at(l)[0]), ti = static_cast<float>(l);
        const int t = static_cast<int>(ti);
        mono_rec_gen_opt(dec->at(t), bot, inc, i, ie, dec, t + 1, de, ps);
        bot = inc->at(i);
        ie = i - 1;
        de = t;
      } else {
        int k = i;
        for (; k <= ie; ++k)
          if (inc->at(k)[1] <= dec->at(j)[1]) break;
        int ti = i;
        float mn = std::fabs(inc->at(i)[0] - dec->at(j)[0]);
        for (int l = i + 1; l <= k - 1; ++l)
          if (std::fabs(inc->at(l)[0] - dec->at(j)[0]) <= mn) mn = std::fabs(inc->at(l)[0] - dec->at(j)[0]), ti = l;
        mono_rec_gen_opt(inc->at(ti), bot, inc, ti + 1, ie, dec, j, de, ps);
        bot = dec->at(j);
        ie = ti;
        de = j - 1;
      }
    }
    ++gv;
  }
}

// sampleCompTopSimple.
void comp_top_simple(const Pt& top, const Chain& lc, int ls, const Chain& rc, int rs, const GridChain& lg,
                     const GridChain& rg, int g1, Corner lcor, Corner rcor, Prims& ps) {
  const Grid& g = *lg.g;
  const int gv = lg.vline(g1), glu = lg.ul(g1), gru = rg.ul(g1);
  std::vector<Pt> gp;
  for (int i = gru; i >= glu; --i) gp.push_back({g.uval(i), g.vval(gv)});
  const int ars = lcor.where != 2 ? rs : lcor.index + 1;
  const int are = rcor.where != 2 ? rs - 1 : rcor.index;
  Chain arc;
  for (int i = ars; i <= are; ++i) arc.add(rc.at(i));
  for (const Pt& p : gp) arc.add(p);
  const int ale = lcor.where != 0 ? ls - 1 : lcor.index;
  const int als = rcor.where != 0 ? ls : rcor.index + 1;
  Pt atop;
  if (lcor.where == 0)
    atop = rcor.where == 0 ? lc.at(rcor.index) : top;
  else if (lcor.where == 1)
    atop = top;
  else
    atop = rc.at(lcor.index);
  if (gp.empty()) return;
  const Pt abot = gp.back();
  if (lc.at(ale)[1] == abot[1])
    comp_top_simple_opt(g, gv, atop, lc.at(ale), &lc, als, ale - 1, &arc, 0, arc.size() - 1, ps);
  else
    comp_top_simple_opt(g, gv, atop, abot, &lc, als, ale, &arc, 0, arc.size() - 2, ps);
}

void comp_top(const Pt& top, const Chain& lc, int ls, const Chain& rc, int rs, const GridChain& lg, const GridChain& rg,
              int g1, Corner lcor, Corner rcor, Prims& ps) {
  if (lcor.where == 1 && rcor.where == 1)
    return lg.g->fan_with_point(lg.vline(g1), lg.ul(g1), rg.ul(g1), top, ps);
  if (lcor.where != 0) {
    Pt ttop = top;
    int trs = rs;
    if (lcor.where != 1) trs = lcor.index + 1, ttop = rc.at(lcor.index);
    return top_right_with_grid_line(ttop, rc, trs, rcor.index, *rg.g, lg.vline(g1), lg.ul(g1), rg.ul(g1), ps);
  }
  comp_top_simple(top, lc, ls, rc, rs, lg, rg, g1, lcor, rcor, ps);
}

// sampleBotRightWithGridLine(Post) / sampleBotLeftWithGridLine(Post).
void bot_right_with_grid_line(const Pt& bot, const Chain& rc, int re, int rcorner, const Grid& g, int gv, int lu, int ru,
                              Prims& ps) {
  if (re < rcorner) return g.fan_with_point(gv, lu, ru, bot, ps);
  const float u = g.uval(ru);
  int pass = rcorner;
  for (; pass <= re; ++pass)
    if (rc.at(pass)[0] <= u) break;
  int mono = 0;
  if (pass <= re) {
    int i = pass;
    for (; i < re; ++i)
      if (rc.at(i + 1)[0] >= rc.at(i)[0]) break;
    mono = i;
  }
  if (pass > rcorner) {
    const Pt tbot = pass <= re ? rc.at(pass) : bot;
    mono2({g.uval(ru), g.vval(gv)}, tbot, rc, rcorner, pass - 1, false, ps);
  }
  if (pass <= re) {
    bool opt = true;
    if (bot[0] <= g.uval(lu)) {
      opt = false;
    } else {
      for (int i = mono; i <= re; ++i)
        if (rc.at(i)[0] <= bot[0]) {
          opt = false;
          break;
        }
    }
    if (opt) {
      int mid = lu;
      while (g.uval(mid) <= bot[0]) {
        ++mid;
        if (mid > ru) break;
      }
      --mid;
      g.fan_with_point(gv, lu, mid, bot, ps);
      strip_of_fan(rc, mono, pass, g, gv, mid, ru, ps, true, false);
      mono2({g.uval(mid), g.vval(gv)}, bot, rc, mono, re, false, ps);
    } else {
      strip_of_fan(rc, mono, pass, g, gv, lu, ru, ps, true, false);
      mono2({g.uval(lu), g.vval(gv)}, bot, rc, mono, re, false, ps);
    }
  } else {
    g.fan_with_point(gv, lu, ru, bot, ps);
  }
}

void bot_left_with_grid_line(const Pt& bot, const Chain& lc, int le, int lcorner, const Grid& g, int gv, int lu, int ru,
                             Prims& ps) {
  if (le < lcorner) return g.fan_with_point(gv, lu, ru, bot, ps);
  const float u = g.uval(lu);
  int pass = lcorner;
  for (; pass <= le; ++pass)
    if (lc.at(pass)[0] >= u) break;
  int mono = 0;
  if (pass <= le) {
    int i = pass;
    for (; i < le; ++i)
      if (lc.at(i + 1)[0] <= lc.at(i)[0]) break;
    mono = i;
  }
  if (pass > lcorner) {
    const Pt tbot = pass <= le ? lc.at(pass) : bot;
    mono2({g.uval(lu), g.vval(gv)}, tbot, lc, lcorner, pass - 1, true, ps);
  }
  if (pass <= le) {
    strip_of_fan(lc, mono, pass, g, gv, lu, ru, ps, true, true);
    mono2({g.uval(ru), g.vval(gv)}, bot, lc, mono, le, true, ps);
  } else {
    g.fan_with_point(gv, lu, ru, bot, ps);
  }
}

// sampleCompBotSimple.
void comp_bot_simple(const Pt& bot, const Chain& lc, int le, const Chain& rc, int re, const GridChain& lg,
                     const GridChain& rg, int gi, Corner lcor, Corner rcor, Prims& ps) {
  const Grid& g = *lg.g;
  const int gv = lg.vline(gi), glu = lg.ul(gi), gru = rg.ul(gi);
  std::vector<Pt> gp;
  for (int i = gru; i >= glu; --i) gp.push_back({g.uval(i), g.vval(gv)});
  const int ale = rcor.where != 0 ? le : rcor.index - 1;
  const int als = lcor.where != 0 ? le + 1 : lcor.index;
  Chain alc;
  for (const Pt& p : gp) alc.add(p);
  for (int i = als; i <= ale; ++i) alc.add(lc.at(i));
  const int ars = rcor.where != 2 ? re + 1 : rcor.index;
  const int are = lcor.where != 2 ? re : lcor.index - 1;
  Pt abot;
  if (rcor.where == 2)
    abot = lcor.where == 2 ? rc.at(lcor.index) : bot;
  else if (rcor.where == 1)
    abot = bot;
  else
    abot = lc.at(rcor.index);
  if (gp.empty()) return;
  const Pt atop = gp.front();
  if (rc.at(ars)[1] == atop[1])
    mono_rec_gen_opt(rc.at(ars), abot, &alc, 0, alc.size() - 1, &rc, ars + 1, are, ps);
  else
    mono_rec_gen_opt(atop, abot, &alc, 1, alc.size() - 1, &rc, ars, are, ps);
}

void comp_bot(const Pt& bot, const Chain& lc, int le, const Chain& rc, int re, const GridChain& lg, const GridChain& rg,
              int gi, Corner lcor, Corner rcor, Prims& ps) {
  if (lcor.where == 1 && rcor.where == 1)
    return lg.g->fan_with_point(lg.vline(gi), lg.ul(gi), rg.ul(gi), bot, ps);
  if (lcor.where != 0) {
    Pt tbot = bot;
    int tre = re;
    if (lcor.where != 1) tre = lcor.index - 1, tbot = rc.at(lcor.index);
    return bot_right_with_grid_line(tbot, rc, tre, rcor.index, *rg.g, lg.vline(gi), lg.ul(gi), rg.ul(gi), ps);
  }
  if (rcor.where != 2) {
    Pt tbot = bot;
    int tle = le;
    if (rcor.where != 1) tle = rcor.index - 1, tbot = lc.at(rcor.index);
    return bot_left_with_grid_line(tbot, lc, tle, lcor.index, *lg.g, lg.vline(gi), lg.ul(gi), rg.ul(gi), ps);
  }
  comp_bot_simple(bot, lc, le, rc, re, lg, rg, gi, lcor, rcor, ps);
}

// findLeftGridIndices / findRightGridIndices: for each grid line from `first` down to
// `last`, the first grid point right of the left chain (left to right of the right
// chain) and the inner index of the cells above it.
void left_grid_indices(const Ring& r, std::size_t top, int first, int last, const Grid& g, std::vector<int>& idx,
                       std::vector<int>& inner) {
  const float umin = g.umin, umax = g.umax;
  std::size_t d = top;
  float vtail = g.vval(first) + 1.0f;
  float tmax = umin, slop = 0.0f;
  bool horiz = false;
  for (int i = first; i >= last; --i) {
    const float gv = g.vval(i);
    if (vtail > gv) {
      std::size_t guard = 0;
      while ((vtail = tail(r[d])[1]) > gv && guard++ <= r.size()) {
        tmax = std::max(tmax, tail(r[d])[0]);
        d = next_of(r, d);
      }
      if (std::fabs(head(r[d])[1] - vtail) < kZero) {
        horiz = true;
      } else {
        horiz = false;
        slop = (head(r[d])[0] - tail(r[d])[0]) / (head(r[d])[1] - vtail);
      }
    }
    float uin = horiz ? std::max(head(r[d])[0], tail(r[d])[0]) : slop * (gv - vtail) + tail(r[d])[0];
    tmax = std::max(tmax, uin);
    if (uin < umin && uin >= umin - kZero) uin = umin;
    if (uin > umax && uin <= umax + kZero) uin = umax;
    int k = uin == umax ? g.nu - 1 : static_cast<int>(((uin - umin) / (umax - umin)) * static_cast<float>(g.nu - 1)) + 1;
    if (k >= g.nu) k = g.nu - 1;
    idx.push_back(k);
    inner.push_back(static_cast<int>(((tmax - umin) / (umax - umin)) * static_cast<float>(g.nu - 1)) + 1);
    tmax = uin;
  }
}

void right_grid_indices(const Ring& r, std::size_t top, int first, int last, const Grid& g, std::vector<int>& idx,
                        std::vector<int>& inner) {
  const float umin = g.umin, umax = g.umax;
  std::size_t d = prev_of(r, top);
  float vhead = tail(r[d])[1];
  float tmin = umax, slop = 0.0f;
  for (int i = first; i >= last; --i) {
    const float gv = g.vval(i);
    if (vhead >= gv) {
      std::size_t guard = 0;
      while ((vhead = head(r[d])[1]) > gv && guard++ <= r.size()) {
        tmin = std::min(tmin, head(r[d])[0]);
        d = prev_of(r, d);
      }
      guard = 0;
      while (head(r[d])[1] == gv && guard++ <= r.size()) d = prev_of(r, d);
      slop = (tail(r[d])[0] - head(r[d])[0]) / (tail(r[d])[1] - head(r[d])[1]);
    }
    float uin = slop * (gv - head(r[d])[1]) + head(r[d])[0];
    if (uin < umin)
      uin = umin;
    else if (uin > umax)
      uin = umax;
    tmin = std::min(tmin, uin);
    const float n1 = static_cast<float>(g.nu - 1);
    idx.push_back(uin == umin ? 0 : static_cast<int>(std::ceil(((uin - umin) / (umax - umin)) * n1)) - 1);
    inner.push_back(static_cast<int>(std::ceil(((tmin - umin) / (umax - umin)) * n1)) - 1);
    tmin = uin;
  }
}

// sampleMonoPolyRec: the connected components of grid lines with inner points, top
// down, each its left, right, top and bottom bands and its inner block.
void sample_mono_rec(Pt top, const Pt& bot, const Chain& lc, int ls, const Chain& rc, int rs, const GridChain& lg,
                     const GridChain& rg, int gs, Prims& ps, std::vector<Block>& blocks) {
  for (;;) {
    if (top[1] <= bot[1]) return;
    int i = gs;
    while (i < lg.n) {
      if (lg.v(i) < top[1]) break;
      ++i;
    }
    int i1 = i, skipped = 0;
    while (i1 < lg.n) {
      if (lg.ul(i1) <= rg.ul(i1)) break;
      ++skipped;
      ++i1;
    }
    if (i1 >= lg.n) {
      // No grid line left with inner points: monoTriangulationRecGenOpt, or for a
      // long narrow polygon monoTriangulationRec, top down.
      if (skipped < 2)
        mono_rec_gen_opt(top, bot, &lc, ls, lc.size() - 1, &rc, rs, rc.size() - 1, ps);
      else
        mono_rec(top, bot, &lc, ls, lc.size() - 1, &rc, rs, rc.size() - 1, comp_y, ps);
      return;
    }
    int i2 = i1 + 1;
    if (i2 < lg.n)
      while (lg.in(i2) <= rg.in(i2)) {
        ++i2;
        if (i2 >= lg.n) break;
      }
    --i2;
    Pt tbot, next_top{};
    int nls = 0, nrs = 0;
    int bl = lc.index_strict_below(lg.v(i2), ls, lc.size() - 1);
    int br = rc.index_strict_below(rg.v(i2), rs, rc.size() - 1);
    int nl = 0, nr = 0;
    if (!find_neck(lc, bl, rc, br, lg, rg, i2, nl, nr)) {
      tbot = bot;
      next_top = bot;
      bl = lc.size() - 1;
      br = rc.size() - 1;
    } else if (lc.at(nl)[1] <= rc.at(nr)[1]) {
      tbot = lc.at(nl);
      bl = nl - 1;
      br = nr;
      next_top = rc.at(nr);
      nls = nl;
      nrs = nr + 1;
    } else {
      tbot = rc.at(nr);
      bl = nl;
      br = nr - 1;
      next_top = lc.at(nl);
      nls = nl + 1;
      nrs = nr;
    }
    Corner ul, ur, dl, dr;
    find_up_corners(top, lc, ls, bl, rc, rs, br, lg.v(i1), lg.u(i1), rg.u(i1), ul, ur);
    find_down_corners(tbot, lc, ls, bl, rc, rs, br, lg.v(i2), lg.u(i2), rg.u(i2), dl, dr);
    // sampleConnectedComp
    comp_side(Side::Left, top, tbot, lc, ls, bl, rc, rs, br, lg, i1, i2, ul, dl, ps);
    comp_side(Side::Right, top, tbot, lc, ls, bl, rc, rs, br, rg, i1, i2, ur, dr, ps);
    comp_top(top, lc, ls, rc, rs, lg, rg, i1, ul, ur, ps);
    comp_bot(tbot, lc, bl, rc, br, lg, rg, i2, dl, dr, ps);
    Block b;
    b.up = lg.vline(i1);
    b.low = lg.vline(i2);
    for (int k = 0; k <= b.up - b.low; ++k) b.left.push_back(lg.in(i1 + k)), b.right.push_back(rg.in(i1 + k));
    blocks.push_back(std::move(b));
    top = next_top;
    ls = nls;
    rs = nrs;
    gs = i2 + 1;
  }
}

bool is_convex(const Ring& r) {  // DBG_isConvex
  for (std::size_t i = 0; i < r.size(); ++i)
    if (area(head(r[i]), tail(r[i]), tail(r[next_of(r, i)])) < 0.0f) return false;
  return true;
}

bool is_u_direction(const Ring& r) {  // DBG_is_U_direction
  std::size_t vc = 0, uc = 0;
  for (const Line& l : r) {
    if (std::fabs(head(l)[0] - tail(l)[0]) <= std::fabs(head(l)[1] - tail(l)[1]))
      vc += l.size();
    else
      uc += l.size();
  }
  return uc > vc;
}

// triangulateConvexPoly: a convex polygon between its left and right (top and bottom)
// extremes.
void convex_poly(const Ring& r, bool ulinear, bool vlinear, Prims& ps) {
  std::size_t top = 0, bot = 0;
  for (std::size_t t = 1; t < r.size(); ++t) {
    if (comp_y(head(r[top]), head(r[t])) < 0) top = t;
    if (comp_y(head(r[bot]), head(r[t])) > 0) bot = t;
  }
  std::size_t left = top;
  for (; left != bot; left = next_of(r, left))
    if (tail(r[left])[0] >= head(r[left])[0]) break;
  std::size_t right = bot;
  for (; right != top; right = next_of(r, right))
    if (tail(r[right])[0] <= head(r[right])[0]) break;
  auto horiz = [&] {
    std::vector<Pt> lower, upper;
    for (std::size_t t = left; t != right; t = next_of(r, t))
      for (const Pt& p : r[t]) lower.push_back(p);
    for (std::size_t t = prev_of(r, left); t != prev_of(r, right); t = prev_of(r, t))
      for (std::size_t j = r[t].size(); j-- > 0;) upper.push_back(r[t][j]);
    xy_mono(upper, lower, ps);
  };
  auto vert = [&] {
    std::vector<Pt> lv, rv;
    for (std::size_t t = top; t != bot; t = next_of(r, t))
      for (std::size_t j = 1; j < r[t].size(); ++j) lv.push_back(r[t][j]);
    for (std::size_t t = prev_of(r, top); t != prev_of(r, bot); t = prev_of(r, t))
      for (std::size_t j = r[t].size() - 1; j >= 1; --j) rv.push_back(r[t][j]);
    xy_mono_tb(lv, rv, ps);
  };
  if (vlinear)
    horiz();
  else if (ulinear)
    vert();
  else if (is_u_direction(r))
    horiz();
  else
    vert();
}

// sampleMonoPoly.
void sample_mono_poly(const Ring& ring, const Grid& g, bool ulinear, bool vlinear, Prims& ps,
                      std::vector<Block>& blocks) {
  if (g.nu == 2 || g.nv == 2) {
    if (ulinear && g.nu == 2) return mono_fun(ring, comp_y, ps);
    if (is_convex(ring) && ring.size() >= 4) return convex_poly(ring, ulinear, vlinear, ps);
    if (vlinear || is_u_direction(ring)) {
      const auto cusps = interior_cusps_x(ring);
      if (cusps.empty()) return mono_fun(ring, comp_x, ps);
      if (cusps.size() == 1) {
        const Ring conv = two_point_lines(ring, cusps[0]);
        const std::ptrdiff_t other = diagonal_single_cusp_x(conv);
        if (other < 0) return mono_fun(ring, comp_x, ps);
        return split_at_diagonal(conv, static_cast<std::size_t>(other), ps);
      }
    }
  }
  std::size_t top = 0, bot = 0;
  for (std::size_t t = 1; t < ring.size(); ++t) {
    if (comp_y(head(ring[top]), head(ring[t])) < 0) top = t;
    if (comp_y(head(ring[bot]), head(ring[t])) > 0) bot = t;
  }
  const float span = g.vmax - g.vmin, n1 = static_cast<float>(g.nv - 1);
  const int first = static_cast<int>((head(ring[top])[1] - g.vmin) / span * n1);
  const int last = static_cast<int>((head(ring[bot])[1] - g.vmin) / span * n1) + 1;
  if (first < last) return mono_fun(ring, comp_y, ps);
  std::vector<int> li, lin, ri, rin;
  left_grid_indices(ring, top, first, last, g, li, lin);
  right_grid_indices(ring, top, first, last, g, ri, rin);
  const GridChain lg(g, first, li, lin), rg(g, first, ri, rin);
  Chain lc, rc;
  for (std::size_t i = 1; i + 1 < ring[top].size(); ++i) lc.add(ring[top][i]);
  for (std::size_t t = next_of(ring, top); t != bot; t = next_of(ring, t))
    for (std::size_t i = 0; i + 1 < ring[t].size(); ++i) lc.add(ring[t][i]);
  for (std::size_t t = prev_of(ring, top); t != bot; t = prev_of(ring, t))
    for (std::size_t i = ring[t].size() - 1; i-- > 0;) rc.add(ring[t][i]);
  for (std::size_t i = ring[bot].size() - 1; i-- > 1;) rc.add(ring[bot][i]);
  sample_mono_rec(head(ring[top]), head(ring[bot]), lc, 0, rc, 0, lg, rg, 0, ps, blocks);
}

void emit(const Prims& ps, const DomainSink& out) {
  std::size_t k = 0;
  for (int n : ps.lengths) {
    out.begin(GL_TRIANGLE_FAN);
    for (int j = 0; j < n; ++j, ++k) out.coord(ps.pts[k][0], ps.pts[k][1]);
    out.end();
  }
}

// is_rect: a loop of four arcs whose ends lie on lines parallel to u and v within
// slicer.cc's ZERO (1e-5); the arcs, as Subdivider::monotonize leaves them, the runs
// of segments in one direction (the sign of their steps in u and in v). The arcs
// (top, left, bottom, right, each from its counter-clockwise start to the next's) as
// triangulateRectGen picks the top; false otherwise.
bool rect_arcs(const TrimLoop& loop, std::array<Line, 4>& arcs) {
  Line pts;  // monotonize drops zero-length segments
  for (std::size_t i = 0; i + 1 < loop.size(); ++i)
    if (pts.empty() || loop[i] != pts.back()) pts.push_back(loop[i]);
  while (pts.size() > 1 && pts.back() == pts.front()) pts.pop_back();
  const std::size_t n = pts.size();
  if (n < 4) return false;
  auto sgn = [](float d) { return (d > 0.0f) - (d < 0.0f); };
  auto dir = [&](std::size_t i) {
    const Pt& p = pts[i % n];
    const Pt& q = pts[(i + 1) % n];
    return 3 * sgn(q[0] - p[0]) + sgn(q[1] - p[1]);
  };
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < n && starts.size() <= 4; ++i)
    if (dir(i + n - 1) != dir(i)) starts.push_back(i);
  if (starts.size() != 4) return false;
  std::array<Line, 4> a;  // the arcs from the first run's start
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t end = k + 1 < 4 ? starts[k + 1] : starts[0] + n;
    for (std::size_t i = starts[k]; i <= end; ++i) a[k].push_back(pts[i % n]);
  }
  auto flat = [](const Line& l, int c) { return std::fabs(l.front()[c] - l.back()[c]) <= kZero; };
  if (!((flat(a[0], 0) && flat(a[1], 1) && flat(a[3], 1) && flat(a[2], 0)) ||
        (flat(a[0], 1) && flat(a[1], 0) && flat(a[3], 0) && flat(a[2], 1))))
    return false;
  std::size_t top;
  if (flat(a[0], 1))
    top = a[0].front()[1] > a[2].front()[1] ? 0 : 2;
  else
    top = a[0].front()[0] > a[2].front()[0] ? 1 : 3;
  for (std::size_t k = 0; k < 4; ++k) arcs[k] = std::move(a[(top + k) % 4]);
  return true;
}

// triangulateRectAux: fans from the ends of `top` and `bot` to the sides, the middle as
// one quad strip.
void rect_aux(const Line& top, const Line& bot, const Line& left, const Line& right, const DomainSink& out) {
  auto fan = [&](auto&& body) {
    out.begin(GL_TRIANGLE_FAN);
    body();
    out.end();
  };
  auto v = [&](const Pt& p) { out.coord(p[0], p[1]); };
  const int tn = static_cast<int>(top.size()), bn = static_cast<int>(bot.size());
  const int ln = static_cast<int>(left.size()), rn = static_cast<int>(right.size());
  auto T = [&](int i) { return top[static_cast<std::size_t>(i)]; };
  auto B = [&](int i) { return bot[static_cast<std::size_t>(i)]; };
  auto L = [&](int i) { return left[static_cast<std::size_t>(i)]; };
  auto R = [&](int i) { return right[static_cast<std::size_t>(i)]; };
  int d = ln / 2;
  if (tn == 2) {
    fan([&] {
      for (int i = 0; i < ln; ++i) v(L(i));
      for (int i = 1; i <= bn - 2; ++i) v(B(i));
    });
    fan([&] {
      v(B(bn - 2));
      for (int i = 0; i < rn; ++i) v(R(i));
    });
    return;
  }
  if (bn == 2) {
    fan([&] {
      v(B(0));
      for (int i = 0; i < rn; ++i) v(R(i));
      for (int i = 1; i <= tn - 2; ++i) v(T(i));
    });
    fan([&] {
      v(T(tn - 2));
      for (int i = 0; i < ln; ++i) v(L(i));
    });
    return;
  }
  fan([&] {
    v(T(tn - 2));
    for (int i = 0; i <= d; ++i) v(L(i));
  });
  fan([&] {
    v(B(1));
    v(T(tn - 2));
    for (int i = d; i < ln; ++i) v(L(i));
  });
  d = rn / 2;
  if (d < rn - 1)
    fan([&] {
      v(T(1));
      for (int i = d; i < rn; ++i) v(R(i));
    });
  fan([&] {
    v(B(bn - 2));
    for (int i = 0; i <= d; ++i) v(R(i));
    v(T(1));
  });
  int tdl = tn - 2, tdr = 1, bdl = 1, bdr = bn - 2;
  if (tn < bn) {
    const int delta = bn - tn, u = delta / 2;
    bdl = 1 + u;
    bdr = bn - 2 - (delta - u);
    if (bdl > 1)
      fan([&] {
        v(T(tn - 2));
        for (int i = 1; i <= bdl; ++i) v(B(i));
      });
    if (bdr < bn - 2)
      fan([&] {
        v(T(1));
        for (int i = bdr; i <= bn - 2; ++i) v(B(i));
      });
  } else if (tn > bn) {
    const int delta = tn - bn, u = delta / 2;
    tdl = tn - 2 - u;
    tdr = 1 + delta - u;
    if (tdl < tn - 2)
      fan([&] {
        v(B(1));
        for (int i = tdl; i <= tn - 2; ++i) v(T(i));
      });
    if (tdr > 1)
      fan([&] {
        v(B(bn - 2));
        for (int i = 1; i <= tdr; ++i) v(T(i));
      });
  }
  if (tdl <= tdr) return;
  out.begin(GL_QUAD_STRIP);
  for (int j = bdl, i = tdl; i >= tdr; --i, ++j) v(T(i)), v(B(j));
  out.end();
}

// triangulateRect: a rectangle less than two steps across.
void triangulate_rect(const std::array<Line, 4>& a, bool ulinear, bool vlinear, const DomainSink& out) {
  const Line &top = a[0], &left = a[1], &bot = a[2], &right = a[3];
  if (vlinear)
    rect_aux(top, bot, left, right, out);
  else if (ulinear || top.size() + bot.size() < left.size() + right.size())
    rect_aux(left, right, bot, top, out);
  else
    rect_aux(top, bot, left, right, out);
}

}  // namespace

namespace {

// OpenGLSurfaceEvaluator::evalUStrip (evalVStrip with `vertical`): triangle fans between
// two rows of domain points, `upper` at `v_upper`, `lower` at `v_lower`, scanned from
// the left (the fans' vertex order is libGLU's, reversed in places for two-sided lighting).
void strip_fans(int n_upper, float v_upper, const float* upper, int n_lower, float v_lower, const float* lower,
                bool vertical, const DomainSink& e) {
  auto at = [&](float x, float line) { vertical ? e.coord(line, x) : e.coord(x, line); };
  int i, j;
  float left[2];  // the leftmost remaining point: (x, line)
  if (upper[0] <= lower[0]) {
    i = 1, j = 0, left[0] = upper[0], left[1] = v_upper;
  } else {
    i = 0, j = 1, left[0] = lower[0], left[1] = v_lower;
  }
  for (;;) {
    if (i >= n_upper) {
      if (j < n_lower - 1) {
        e.begin(GL_TRIANGLE_FAN);
        at(left[0], left[1]);
        for (; j < n_lower; ++j) at(lower[j], v_lower);
        e.end();
      }
      return;
    }
    if (j >= n_lower) {
      if (i < n_upper - 1) {
        e.begin(GL_TRIANGLE_FAN);
        at(left[0], left[1]);
        for (int k = n_upper - 1; k >= i; --k) at(upper[k], v_upper);
        e.end();
      }
      return;
    }
    if (upper[i] <= lower[j]) {
      e.begin(GL_TRIANGLE_FAN);
      at(lower[j], v_lower);
      int k = i;
      while (k < n_upper && !(upper[k] > lower[j])) ++k;
      --k;
      for (int l = k; l >= i; --l) at(upper[l], v_upper);
      at(left[0], left[1]);
      e.end();
      i = k + 1;
      left[0] = upper[k], left[1] = v_upper;
    } else {
      e.begin(GL_TRIANGLE_FAN);
      at(upper[i], v_upper);
      at(left[0], left[1]);
      int k = j;
      for (; k < n_lower && !(lower[k] >= upper[i]); ++k) at(lower[k], v_lower);
      e.end();
      j = k;
      left[0] = lower[j - 1], left[1] = v_lower;
    }
  }
}

}  // namespace

void rect_gen(const float lo[2], const float hi[2], const std::vector<float>& top, const std::vector<float>& bottom,
              const std::vector<float>& left, const std::vector<float>& right, int nu, int nv, GLenum mode,
              const DomainSink& e) {
  std::vector<float> uv(static_cast<std::size_t>(nu)), vv(static_cast<std::size_t>(nv));
  const float ustep = (hi[0] - lo[0]) / (static_cast<float>(nu) + 1);
  const float vstep = (hi[1] - lo[1]) / (static_cast<float>(nv) + 1);
  float x = lo[0] + ustep;
  for (int i = 0; i < nu; ++i, x += ustep) uv[i] = x;
  x = lo[1] + vstep;
  for (int i = 0; i < nv; ++i, x += vstep) vv[i] = x;
  const std::vector<float> top_lr(top.rbegin(), top.rend()), left_bt(left.rbegin(), left.rend());
  strip_fans(static_cast<int>(top_lr.size()), hi[1], top_lr.data(), nu, vv[nv - 1], uv.data(), false, e);
  strip_fans(nu, vv[0], uv.data(), static_cast<int>(bottom.size()), lo[1], bottom.data(), false, e);
  strip_fans(static_cast<int>(left_bt.size()), lo[0], left_bt.data(), nv, uv[0], vv.data(), true, e);
  strip_fans(nv, uv[nu - 1], vv.data(), static_cast<int>(right.size()), hi[0], right.data(), true, e);
  if (nu > 1 && nv > 1) {
    e.grid(nu - 1, uv[0], uv[nu - 1], nv - 1, vv[nv - 1], vv[0]);
    e.mesh(mode, 0, nu - 1, 0, nv - 1);
  }
}

void slice_loop(const TrimLoop& loop, float du, float dv, bool ulinear, bool vlinear, const DomainSink& out) {
  if (loop.size() < 4) return;
  // The loop's lines (arcLoopToDLineLoop: each segment its own line, as libGLU cuts a
  // curved arc; its straight arcs' inner points change no decision here).
  Ring ring;
  for (std::size_t i = 0; i + 1 < loop.size(); ++i) ring.push_back({loop[i], loop[i + 1]});
  float umin = loop[0][0], umax = umin, vmin = loop[0][1], vmax = vmin;
  for (const auto& p : loop) {
    umin = std::min(umin, p[0]), umax = std::max(umax, p[0]);
    vmin = std::min(vmin, p[1]), vmax = std::max(vmax, p[1]);
  }
  if (umax == umin) return;
  const float mdu = std::fabs(du), mdv = std::fabs(dv);
  // At most 1,024 grid steps a side, whatever the sampling.
  const float fu = mdu > umax - umin ? 2.0f : 3.0f + std::floor((umax - umin) / mdu);
  const float fv = mdv >= vmax - vmin ? 2.0f : 2.0f + std::floor((vmax - vmin) / mdv);
  const int nul = fu < 1025.0f ? static_cast<int>(fu) : 1025;
  const int nvl = fv < 1025.0f ? static_cast<int>(fv) : 1025;
  std::array<Line, 4> arcs;
  if (rect_arcs(loop, arcs)) {
    if (nul <= 2 || nvl <= 2) return triangulate_rect(arcs, ulinear, vlinear, out);
    // triangulateRectGen: the arcs' own points on the border, nul - 2 by nvl - 2 inner lines.
    std::vector<float> side[4];
    for (int k = 0; k < 4; ++k)
      for (const Pt& p : arcs[static_cast<std::size_t>(k)]) side[k].push_back(p[k % 2 == 0 ? 0 : 1]);
    const float lo[2] = {arcs[1][0][0], arcs[2][0][1]}, hi[2] = {arcs[3][0][0], arcs[0][0][1]};
    return rect_gen(lo, hi, side[0], side[2], side[1], side[3], nul - 2, nvl - 2, GL_FILL, out);
  }
  Prims ps;
  if (((nul <= 2 || nvl <= 2) && ulinear) || (!ulinear && !vlinear && nul == 2 && nvl > 2)) {
    mono_fun(ring, comp_y, ps);  // monoTriangulationFunBackend
    return emit(ps, out);
  }
  const Grid g(nul, nvl, umin, umax, vmin, vmax);
  std::vector<Block> blocks;
  sample_mono_poly(ring, g, ulinear, vlinear, ps, blocks);
  emit(ps, out);
  // evalRBArray: v from the top, each block's rows.
  out.grid(g.nu - 1, g.umin, g.umax, g.nv - 1, g.vmax, g.vmin);
  for (const Block& b : blocks)
    for (int k = 0, i = b.up; i > b.low; --i, ++k) {
      const int l = b.left[static_cast<std::size_t>(k + 1)], r = b.right[static_cast<std::size_t>(k + 1)];
      out.mesh(GL_FILL, l, r, g.nv - 1 - i, g.nv - i);
    }
}

}  // namespace mgl::glu::nurbs
