#include "render.hpp"

#include "mono_poly.hpp"
#include "surface_tess.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>

namespace mgl::glu::nurbs {
namespace {

constexpr int kMaxOrder = 24;

enum Cull { kReject, kTrivialAccept, kAccept };

bool is_vertex_map(unsigned type) {
  return type == GL_MAP1_VERTEX_3 || type == GL_MAP1_VERTEX_4 || type == GL_MAP2_VERTEX_3 ||
         type == GL_MAP2_VERTEX_4;
}

// C's conversion of a float to long as x86-64 performs it (out of range: LONG_MIN),
// which is what libGLU's sample counts go through.
long to_long(float x) {
  if (!(x >= -9.2233715e18f && x < 9.2233715e18f)) return LONG_MIN;
  return static_cast<long>(x);
}
int to_int(float x) {
  if (!(x >= -2147483648.0f && x < 2147483648.0f)) return INT_MIN;
  return static_cast<int>(x);
}

// A control point into sampling or culling space: libGLU's xformNonrational (w = 1
// implied) or xformRational, in float, terms left to right.
void transform(const float m[4][4], const float* s, bool rational, float d[4]) {
  const float x = s[0], y = s[1], z = s[2];
  if (rational) {
    const float w = s[3];
    for (int i = 0; i < 4; ++i) d[i] = x * m[0][i] + y * m[1][i] + z * m[2][i] + w * m[3][i];
  } else {
    for (int i = 0; i < 4; ++i) d[i] = x * m[0][i] + y * m[1][i] + z * m[2][i] + m[3][i];
  }
}

int sign(float x) { return x > 0 ? 1 : (x < 0.0f ? -1 : 0); }

// Mapdesc::clipbits for three inhomogeneous coordinates.
unsigned clipbits(const float* p) {
  const float pw = p[3], nw = -pw;
  unsigned bits = 0;
  if (pw == 0.0f) return 63;
  for (int k = 2; k >= 0; --k) {
    if (pw > 0.0f) {
      if (p[k] <= pw) bits |= 1u << (2 * k + 1);
      if (p[k] >= nw) bits |= 1u << (2 * k);
    } else {
      if (p[k] <= nw) bits |= 1u << (2 * k + 1);
      if (p[k] >= pw) bits |= 1u << (2 * k);
    }
  }
  return bits;
}

// Mapdesc::cullCheck over points given by index.
template <class Points>
int cull_check(int count, const Points& point) {
  unsigned in = 63, out = 0;
  for (int i = 0; i < count; ++i) {
    const unsigned b = clipbits(point(i));
    out |= b;
    in &= b;
    if (out == 63 && in != 63) return kAccept;
  }
  if (out != 63) return kReject;
  return in == 63 ? kTrivialAccept : kAccept;
}

// GLU_NURBS_TESSELLATOR mode for curves: libGLU's own evaluator (incurveeval.cc), one
// machine per kind of map, the last map of a kind loaded winning.
struct CurveMachine {
  bool on = false;
  int k = 0, order = 0;
  float u1 = 0, u2 = 0;
  float pts[kMaxOrder * 4] = {};
  float uprime = -1.0f;
  float coeff[kMaxOrder] = {};
};

struct CurveTess {
  const Callbacks* cb = nullptr;
  CurveMachine m[4];  // vertex, normal, colour, texture
  int grid_n = 0;
  float grid_u0 = 0, grid_u1 = 0;
};

bool eval_machine(CurveMachine& m, float u, float* out) {
  if (m.u2 == m.u1) return false;  // libGLU leaves the point unset and still reports it
  const float up = (u - m.u1) / (m.u2 - m.u1);
  if (m.uprime != up) {
    bernstein(m.order, up, m.coeff);
    m.uprime = up;
  }
  for (int j = 0; j < m.k; ++j) {
    out[j] = 0.0f;
    for (int r = 0; r < m.order; ++r) out[j] += m.coeff[r] * m.pts[r * m.k + j];
  }
  return true;
}

void tess_mesh1(CurveTess& t, int from, int to) {
  if (t.grid_n == 0) return;
  const float du = (t.grid_u1 - t.grid_u0) / static_cast<float>(t.grid_n);
  t.cb->begin(GL_LINE_STRIP);
  // libGLU reports every point of U_STEP; past four million a segment this stops.
  if (to - from > (1 << 22)) to = from + (1 << 22);
  for (int i = from; i <= to; ++i) {
    const float u = i == t.grid_n ? t.grid_u1 : t.grid_u0 + i * du;
    float v[4] = {0, 0, 0, 0};
    // Texture coordinates, colour, normal, then the vertex, as libGLU reports them.
    if (t.m[3].on) eval_machine(t.m[3], u, v), t.cb->texcoord(v);
    if (t.m[2].on) eval_machine(t.m[2], u, v), t.cb->color(v);
    if (t.m[1].on) eval_machine(t.m[1], u, v), t.cb->normal(v);
    if (t.m[0].on) eval_machine(t.m[0], u, v), t.cb->vertex(v);
  }
  t.cb->end();
}

// ---- curves ---------------------------------------------------------------------

// libGLU's Curve: one map's Bezier segment over the current range, its control points
// in sampling space (spts) and culling space (cpts), and its step size.
struct Curve {
  bool vertex = false;  // sampled and culled
  int order = 0;
  int cull = kTrivialAccept;
  float spts[kMaxOrder][4] = {};
  float cpts[kMaxOrder][4] = {};
  float range[3] = {};
  float stepsize = 0, minstepsize = 0;
};

// Mapdesc::subdivide: de Casteljau at v, the lower part into dst, the upper in place.
void subdivide(float (*src)[4], float (*dst)[4], float v, int order) {
  const float mv = 1.0f - v;
  for (int end = order, di = 0; end > 0; --end, ++di) {
    for (int c = 0; c < 4; ++c) dst[di][c] = src[0][c];
    for (int q = 0; q + 1 < end; ++q)
      for (int c = 0; c < 4; ++c) src[q][c] = src[q][c] * mv + src[q + 1][c] * v;
  }
}

// Curve(upper, value): `upper` keeps [value, end], the result is [start, value].
Curve split(Curve& upper, float value) {
  Curve lower;
  lower.vertex = upper.vertex;
  lower.order = upper.order;
  lower.cull = upper.cull;
  const float d = (value - upper.range[0]) / upper.range[2];
  if (upper.vertex) subdivide(upper.spts, lower.spts, d, upper.order);
  if (upper.cull == kAccept) subdivide(upper.cpts, lower.cpts, d, upper.order);
  lower.range[0] = upper.range[0];
  lower.range[1] = value;
  lower.range[2] = value - upper.range[0];
  upper.range[0] = value;
  upper.range[2] = upper.range[1] - value;
  return lower;
}

// Mapdesc::calcPartialVelocity of one row of points (projected, three coordinates).
float partial_velocity(const float (*p)[3], int n, int partial, float range) {
  float tmp[kMaxOrder][3];
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < 3; ++k) tmp[j][k] = p[j][k];
  for (int t = 0; t < partial; ++t)
    for (int j = 0; j < n - t - 1; ++j)
      for (int k = 0; k < 3; ++k) tmp[j][k] = tmp[j + 1][k] - tmp[j][k];
  float max = 0.0f;
  for (int j = 0; j < n - partial; ++j) {
    float mag = 0.0f;
    for (int k = 0; k < 3; ++k) mag += tmp[j][k] * tmp[j][k];
    if (mag > max) max = mag;
  }
  float fac = 1;
  const float invt = static_cast<float>(1.0 / range);
  for (int t = n - 1; t != n - 1 - partial; --t) fac *= t * invt;
  return fac * std::sqrt(max);
}

void set_stepsize(Curve& c, float max) {
  c.stepsize = max >= 1.0f ? c.range[2] / max : c.range[2];
  c.minstepsize = c.stepsize;
}

// Curve::getstepsize.
void curve_stepsize(Curve& c, const Sampling& s) {
  c.minstepsize = 0;
  const float maxrate = c.vertex ? s.s_steps : 0.0f;
  if (c.vertex && s.method == Method::DomainDistance) return set_stepsize(c, maxrate * c.range[2]);
  // The other maps are not sampled: their points are zeros, whose projection is
  // valid, and no method applies, so their step is the whole range.
  float proj[kMaxOrder][3];
  const int sg = sign(c.spts[0][3]);
  for (int j = 0; j < c.order; ++j) {
    if (sign(c.spts[j][3]) != sg) return set_stepsize(c, maxrate);
    for (int k = 0; k < 3; ++k) proj[j][k] = c.spts[j][k] / c.spts[j][3];
  }
  if (!c.vertex) return set_stepsize(c, maxrate);
  const float t = s.pixel_tolerance;
  if (s.method == Method::ParametricError) {
    const float d = partial_velocity(proj, c.order, 2, c.range[2]);
    c.stepsize = d > 0.0f ? std::sqrt(static_cast<float>(8.0 * t / d)) : c.range[2];
    c.minstepsize = maxrate > 0.0f ? c.range[2] / maxrate : 0.0f;
  } else if (s.method == Method::PathLength) {
    const float d = partial_velocity(proj, c.order, 1, c.range[2]);
    c.stepsize = d > 0.0f ? t / d : c.range[2];
    c.minstepsize = maxrate > 0.0f ? c.range[2] / maxrate : 0.0f;
  } else {
    set_stepsize(c, maxrate);  // object-space methods: curves take U_STEP per segment
  }
}

struct Curvelist {
  std::vector<Curve> curves;
  float range[3];
  float stepsize = 0;
  bool needs_subdivision = false;
};

void curvelist_stepsize(Curvelist& l, const Sampling& s) {
  l.stepsize = l.range[2];
  std::size_t i = 0;
  for (; i < l.curves.size(); ++i) {
    Curve& c = l.curves[i];
    curve_stepsize(c, s);
    if (c.stepsize < c.minstepsize) c.stepsize = 0.0f * c.minstepsize;  // libGLU's clamp, factor 0
    l.stepsize = c.stepsize < l.stepsize ? c.stepsize : l.stepsize;
    if (c.stepsize < c.minstepsize) break;
  }
  l.needs_subdivision = i < l.curves.size();
}

bool curvelist_rejected(Curvelist& l) {
  for (Curve& c : l.curves) {
    if (c.cull == kAccept) c.cull = cull_check(c.order, [&](int i) { return c.cpts[i]; });
    if (c.cull == kReject) return true;
  }
  return false;
}

void sampling_split(Curvelist& l, const Sampling& s, int subdivisions, CurveTess* tess) {
  if (curvelist_rejected(l)) return;
  curvelist_stepsize(l, s);
  if (l.needs_subdivision && subdivisions > 0) {
    const float mid = static_cast<float>((l.range[0] + l.range[1]) * 0.5);
    Curvelist lower;
    for (Curve& c : l.curves) lower.curves.push_back(split(c, mid));
    // libGLU builds the lower list by prepending.
    std::reverse(lower.curves.begin(), lower.curves.end());
    lower.range[0] = l.range[0];
    lower.range[1] = mid;
    lower.range[2] = mid - l.range[0];
    l.range[0] = mid;
    l.range[2] = l.range[1] - mid;
    sampling_split(lower, s, subdivisions - 1, tess);
    sampling_split(l, s, subdivisions - 1, tess);
  } else {
    const long nu = 1 + to_long(l.range[2] / l.stepsize);
    if (CurveTess* t = tess) {
      t->grid_n = static_cast<int>(nu);
      t->grid_u0 = l.range[0];
      t->grid_u1 = l.range[1];
      return tess_mesh1(*t, 0, static_cast<int>(nu));
    }
    glMapGrid1f(static_cast<GLint>(nu), l.range[0], l.range[1]);
    glEvalMesh1(GL_LINE, 0, static_cast<GLint>(nu));
  }
}

// Quilt::getRange: the breakpoints of every map within the range they all cover.
std::vector<float> breakpoints(const std::vector<Quilt>& quilts, int dir, float& from, float& to) {
  const auto& b0 = quilts.back().dir[dir].breaks;  // libGLU's list starts with the last map given
  from = b0.front().value;
  to = b0.back().value;
  std::vector<float> all;
  for (auto it = quilts.rbegin(); it != quilts.rend(); ++it) {
    const auto& b = it->dir[dir].breaks;
    from = std::max(from, b.front().value);
    to = std::min(to, b.back().value);
  }
  for (auto it = quilts.rbegin(); it != quilts.rend(); ++it)
    for (const auto& b : it->dir[dir].breaks) all.push_back(b.value);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  const auto first = std::find(all.begin(), all.end(), from);
  auto last = std::find(all.begin(), all.end(), to);
  if (first == all.end() || last == all.end() || last < first) return {};
  return std::vector<float>(first, last + 1);
}

// Quilt::select: the segment holding [a, b].
int select_segment(const KnotDirection& d, float a, float b) {
  for (int j = d.segments() - 1; j >= 0; --j)
    if (d.breaks[j].value <= a && b <= d.breaks[j + 1].value) return j;
  return 0;
}

}  // namespace

int map_kind(unsigned type, int& k) {
  // GL_MAP2_* are GL_MAP1_* + 0x20, in the same order.
  const unsigned i = type >= GL_MAP2_COLOR_4 ? type - GL_MAP2_COLOR_4 : type - GL_MAP1_COLOR_4;
  static constexpr int kKind[9] = {2, 2, 1, 3, 3, 3, 3, 0, 0};  // COLOR_4 .. VERTEX_4
  static constexpr int kCount[9] = {4, 1, 3, 1, 2, 3, 4, 3, 4};
  if (i > 8) return k = 4, 3;
  k = kCount[i];
  return kKind[i];
}

void load_matrices(Sampling& s, const float model[16], const float projection[16], const int viewport[4]) {
  // GLUnurbs::multmatrix4d: each row of modelview (as GL stores it) times projection.
  float v[4][4];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      v[r][c] = model[r * 4 + 0] * projection[0 * 4 + c] + model[r * 4 + 1] * projection[1 * 4 + c] +
                model[r * 4 + 2] * projection[2 * 4 + c] + model[r * 4 + 3] * projection[3 * 4 + c];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) s.cmat[r][c] = v[r][c];
  const float xsize = static_cast<float>(0.5 * static_cast<float>(viewport[2]));
  const float ysize = static_cast<float>(0.5 * static_cast<float>(viewport[3]));
  for (int r = 0; r < 4; ++r) {
    s.smat[r][0] = v[r][0] * xsize;
    s.smat[r][1] = v[r][1] * ysize;
    s.smat[r][2] = 0.0f;
    s.smat[r][3] = v[r][3];
  }
}

void Callbacks::begin(unsigned type) const {
  if (fn[6]) return reinterpret_cast<void(GLAPIENTRY*)(GLenum, void*)>(fn[6])(type, data);
  if (fn[0]) reinterpret_cast<void(GLAPIENTRY*)(GLenum)>(fn[0])(type);
}
void Callbacks::end() const {
  if (fn[11]) return reinterpret_cast<void(GLAPIENTRY*)(void*)>(fn[11])(data);
  if (fn[5]) reinterpret_cast<void(GLAPIENTRY*)()>(fn[5])();
}
void Callbacks::emit(int which, const float* v) const {
  if (fn[which + 6]) return reinterpret_cast<void(GLAPIENTRY*)(const GLfloat*, void*)>(fn[which + 6])(v, data);
  if (fn[which]) reinterpret_cast<void(GLAPIENTRY*)(const GLfloat*)>(fn[which])(v);
}

void draw_curve(const Sampling& s, const std::vector<Quilt>& quilts, const Callbacks* cb) {
  if (quilts.empty()) return;
  float from, to;
  const std::vector<float> bpts = breakpoints(quilts, 0, from, to);
  CurveTess tess;
  tess.cb = cb;
  if (!cb) glPushAttrib(GL_EVAL_BIT);
  for (std::size_t i = 0; i + 1 < bpts.size(); ++i) {
    const float pta = bpts[i], ptb = bpts[i + 1];
    for (auto it = quilts.rbegin(); it != quilts.rend(); ++it) {
      const KnotDirection& d = it->dir[0];
      const int j = select_segment(d, pta, ptb);
      if (cb) {
        int k;
        CurveMachine& m = tess.m[map_kind(it->type, k)];
        m.on = true;
        m.k = k;
        m.order = d.order;
        m.u1 = d.breaks[j].value;
        m.u2 = d.breaks[j + 1].value;
        m.uprime = -1;
        for (int r = 0; r < d.order; ++r)
          for (int c = 0; c < k; ++c) m.pts[r * k + c] = it->segment(j)[r * it->ncoords + c];
      } else {
        glMap1f(it->type, d.breaks[j].value, d.breaks[j + 1].value, it->ncoords, d.order, it->segment(j));
      }
      glEnable(it->type);
    }
    Curvelist list;
    for (const Quilt& q : quilts) {  // libGLU's Curvelist: the maps in the order given
      Curve c;
      c.vertex = is_vertex_map(q.type);
      c.order = q.dir[0].order;
      c.cull = c.vertex && s.culling ? kAccept : kTrivialAccept;
      const int j = select_segment(q.dir[0], pta, ptb);
      const float* p = q.segment(j);
      for (int k = 0; k < c.order; ++k) {
        if (c.vertex) transform(s.smat, p + k * q.ncoords, q.rational, c.spts[k]);
        if (c.cull == kAccept) transform(s.cmat, p + k * q.ncoords, q.rational, c.cpts[k]);
      }
      c.range[0] = q.dir[0].breaks[j].value;
      c.range[1] = q.dir[0].breaks[j + 1].value;
      c.range[2] = c.range[1] - c.range[0];
      // Where this map's segment is wider than [pta, ptb], libGLU keeps the part
      // below pta, then the part above ptb (its Curve constructor), as here.
      if (c.range[0] != pta) c = split(c, pta);
      if (c.range[1] != ptb) split(c, ptb);
      list.curves.push_back(c);
    }
    list.range[0] = pta;
    list.range[1] = ptb;
    list.range[2] = ptb - pta;
    sampling_split(list, s, 6, cb ? &tess : nullptr);
  }
  if (!cb) glPopAttrib();
}

namespace {

// ---- surfaces --------------------------------------------------------------------

// One direction of libGLU's Patchspec: the step inside and along each side.
struct PatchStep {
  float range = 0, stepsize = 0, sidestep[2] = {0, 0};
  void single() { stepsize = sidestep[0] = sidestep[1] = std::fabs(range); }
  void fixed(float max) {
    stepsize = max >= 1.0f ? range / max : range;
    if (stepsize < 0.0f) stepsize = -stepsize;
    sidestep[0] = sidestep[1] = stepsize;
  }
};

// Mapdesc::calcPartialVelocity of a patch (projected points p[i][j], i along u):
// the largest magnitude of the (sp, tp) partial's control points, and in side[] the
// largest along the first and last column (side 0) or row (side 1).
float patch_velocity(const float (*p)[kMaxOrder][3], int rows, int cols, int sp, int tp, float srange, float trange,
                     int which_side, float side[2]) {
  // A partial of an order above the patch's is 0 (libGLU's loops run away there: an
  // order-1 patch under GLU_PARAMETRIC_ERROR crashes it).
  if (sp > rows || tp > cols) {
    if (side) side[0] = side[1] = 0.0f;
    return 0.0f;
  }
  float t[kMaxOrder][kMaxOrder][3];
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      for (int k = 0; k < 3; ++k) t[i][j][k] = p[i][j][k];
  for (int last = rows - 1; last != rows - 1 - sp; --last)
    for (int i = 0; i < last; ++i)
      for (int j = 0; j < cols; ++j)
        for (int k = 0; k < 3; ++k) t[i][j][k] = t[i + 1][j][k] - t[i][j][k];
  for (int last = cols - 1; last != cols - 1 - tp; --last)
    for (int j = 0; j < last; ++j)
      for (int i = 0; i < rows - sp; ++i)
        for (int k = 0; k < 3; ++k) t[i][j][k] = t[i][j + 1][k] - t[i][j][k];
  float mag[kMaxOrder][kMaxOrder] = {};
  float max = 0.0f;
  for (int i = 0; i < rows - sp; ++i)
    for (int j = 0; j < cols - tp; ++j) {
      for (int k = 0; k < 3; ++k) mag[i][j] += t[i][j][k] * t[i][j][k];
      if (mag[i][j] > max) max = mag[i][j];
    }
  float fac = 1.0f;
  const float invs = static_cast<float>(1.0 / srange), invt = static_cast<float>(1.0 / trange);
  for (int a = rows - 1, e = a - sp; a != e; --a) fac *= a * invs;
  for (int a = cols - 1, e = a - tp; a != e; --a) fac *= a * invt;
  if (side && which_side == 0) {
    side[0] = side[1] = 0.0f;
    for (int i = 0; i != rows - sp; ++i) {
      if (mag[i][0] > side[0]) side[0] = mag[i][0];
      if (mag[i][cols - tp - 1] > side[1]) side[1] = mag[i][cols - tp - 1];
    }
  } else if (side && which_side == 1) {
    side[0] = side[1] = 0.0f;
    for (int j = 0; j != cols - tp; ++j) {
      if (mag[0][j] > side[0]) side[0] = mag[0][j];
      if (mag[rows - sp - 1][j] > side[1]) side[1] = mag[rows - sp - 1][j];
    }
  }
  if (side) side[0] = fac * std::sqrt(side[0]), side[1] = fac * std::sqrt(side[1]);
  return fac * std::sqrt(max);
}

// A Bezier patch of the vertex map in sampling space (libGLU's Patch): its control points
// through the sampling matrix, and the part of the domain it covers.
struct SampledPatch {
  int uo = 0, vo = 0;
  float spts[kMaxOrder][kMaxOrder][4];
  float lo[2] = {0, 0}, hi[2] = {0, 0};
};

void make_sampled_patch(const Sampling& s, const Quilt& q, int a, int b, SampledPatch& p) {
  p.uo = q.dir[0].order;
  p.vo = q.dir[1].order;
  p.lo[0] = q.dir[0].breaks[a].value, p.hi[0] = q.dir[0].breaks[a + 1].value;
  p.lo[1] = q.dir[1].breaks[b].value, p.hi[1] = q.dir[1].breaks[b + 1].value;
  const float* base = q.segment(a, b);
  for (int i = 0; i < p.uo; ++i)
    for (int j = 0; j < p.vo; ++j) transform(s.smat, base + i * q.ustride() + j * q.vstride(), q.rational, p.spts[i][j]);
}

// Patch(upper, param, value): the part below `value` along `param` into the result, the
// part above kept in `upper` (Mapdesc::subdivide on each row of the other direction).
SampledPatch split_patch(SampledPatch& upper, int param, float value) {
  SampledPatch lower = upper;
  const float d = (value - upper.lo[param]) / (upper.hi[param] - upper.lo[param]);
  const float md = 1.0f - d;
  const int n = param == 0 ? upper.uo : upper.vo, rows = param == 0 ? upper.vo : upper.uo;
  for (int r = 0; r < rows; ++r) {
    auto at = [&](SampledPatch& p, int k) -> float* { return param == 0 ? p.spts[k][r] : p.spts[r][k]; };
    for (int end = n, di = 0; end > 0; --end, ++di) {
      for (int c = 0; c < 4; ++c) at(lower, di)[c] = at(upper, 0)[c];
      for (int q = 0; q + 1 < end; ++q)
        for (int c = 0; c < 4; ++c) at(upper, q)[c] = at(upper, q)[c] * md + at(upper, q + 1)[c] * d;
    }
  }
  lower.hi[param] = value;
  upper.lo[param] = value;
  return lower;
}

// Patch::getstepsize: the steps inside and along the sides, and in minstep the steps
// below which libGLU subdivides (range / U_STEP; for fixed rates the step itself).
void patch_steps(const Sampling& s, const SampledPatch& p, PatchStep st[2], float minstep[2]) {
  st[0].range = p.hi[0] - p.lo[0];
  st[1].range = p.hi[1] - p.lo[1];
  minstep[0] = minstep[1] = 0;
  if (s.method == Method::DomainDistance) {
    st[0].fixed(s.s_steps * st[0].range);
    st[1].fixed(s.t_steps * st[1].range);
    minstep[0] = st[0].stepsize, minstep[1] = st[1].stepsize;
    return;
  }
  static thread_local float proj[kMaxOrder][kMaxOrder][3];
  const int sg = sign(p.spts[0][0][3]);
  for (int i = 0; i < p.uo; ++i)
    for (int j = 0; j < p.vo; ++j) {
      const float* h = p.spts[i][j];
      if (sign(h[3]) != sg) {
        st[0].fixed(s.s_steps);
        st[1].fixed(s.t_steps);
        minstep[0] = st[0].stepsize, minstep[1] = st[1].stepsize;
        return;
      }
      for (int k = 0; k < 3; ++k) proj[i][j][k] = h[k] / h[3];
    }
  minstep[0] = s.s_steps > 0.0f ? st[0].range / s.s_steps : 0.0f;
  minstep[1] = s.t_steps > 0.0f ? st[1].range / s.t_steps : 0.0f;
  const float r0 = st[0].range, r1 = st[1].range;
  if (s.method == Method::ParametricError || s.method == Method::ObjectParametricError) {
    const float t2 = s.error_tolerance;
    float ssv[2], ttv[2];
    float ss = patch_velocity(proj, p.uo, p.vo, 2, 0, r0, r1, 0, ssv);
    float stv = patch_velocity(proj, p.uo, p.vo, 1, 1, r0, r1, -1, nullptr);
    float tt = patch_velocity(proj, p.uo, p.vo, 0, 2, r0, r1, 1, ttv);
    ss = std::fabs(ss), stv = std::fabs(stv), tt = std::fabs(tt);
    auto side = [&](PatchStep& p, const float vel[2]) {
      const float cutoff = static_cast<float>(2.0 * t2 / (p.range * p.range));
      for (int k = 0; k < 2; ++k)
        p.sidestep[k] = vel[k] > cutoff ? std::sqrt(static_cast<float>(2.0 * t2 / vel[k])) : p.range;
    };
    if (ss != 0.0f && tt != 0.0f) {
      const float ttq = std::sqrt(ss), ssq = std::sqrt(tt);
      const float ds = std::sqrt(4 * t2 * ttq / (ss * ttq + stv * ssq));
      const float dt = std::sqrt(4 * t2 * ssq / (tt * ssq + stv * ttq));
      st[0].stepsize = ds < r0 ? ds : r0;
      side(st[0], ssv);
      st[1].stepsize = dt < r1 ? dt : r1;
      side(st[1], ttv);
    } else if (ss != 0.0f) {
      const float x = r1 * stv;
      const float ds = static_cast<float>((std::sqrt(static_cast<float>(x * x + 8.0 * t2 * ss)) - x) / ss);
      st[0].stepsize = ds < r0 ? ds : r0;
      side(st[0], ssv);
      st[1].single();
    } else if (tt != 0.0f) {
      const float x = r0 * stv;
      const float dt = static_cast<float>((std::sqrt(static_cast<float>(x * x + 8.0 * t2 * tt)) - x) / tt);
      st[0].single();
      st[1].stepsize = dt < r1 ? dt : r1;
      side(st[1], ttv);
    } else if (4.0 * t2 > stv * r0 * r1) {
      st[0].single();
      st[1].single();
    } else {
      const float area = static_cast<float>(4.0 * t2 / stv);
      const float ds = std::sqrt(area * r0 / r1), dt = std::sqrt(area * r1 / r0);
      st[0].stepsize = ds < r0 ? ds : r0;
      st[0].sidestep[0] = st[0].sidestep[1] = r0;
      st[1].stepsize = dt < r1 ? dt : r1;
      st[1].sidestep[0] = st[1].sidestep[1] = r1;
    }
    return;
  }
  // Path length, in window pixels or (object-space methods) in object units.
  const float t1 = s.pixel_tolerance;
  float msv[2], mtv[2];
  const float ms = patch_velocity(proj, p.uo, p.vo, 1, 0, r0, r1, 0, msv);
  const float mt = patch_velocity(proj, p.uo, p.vo, 0, 1, r0, r1, 1, mtv);
  auto side = [&](PatchStep& p, const float vel[2]) {
    for (int k = 0; k < 2; ++k) p.sidestep[k] = vel[k] * p.range > t1 ? t1 / vel[k] : p.range;
  };
  if (ms != 0.0f && mt != 0.0f) {
    const float ds = static_cast<float>(t1 / (2.0 * ms)), dt = static_cast<float>(t1 / (2.0 * mt));
    st[0].stepsize = ds < r0 ? ds : r0;
    side(st[0], msv);
    st[1].stepsize = dt < r1 ? dt : r1;
    side(st[1], mtv);
  } else if (ms != 0.0f) {
    st[0].stepsize = t1 < ms * r0 ? t1 / ms : r0;
    side(st[0], msv);
    st[1].single();
  } else if (mt != 0.0f) {
    st[0].single();
    st[1].stepsize = t1 < mt * r1 ? t1 / mt : r1;
    side(st[1], mtv);
  } else {
    st[0].single();
    st[1].single();
  }
}

void patch_stepsize(const Sampling& s, const SampledPatch& p, PatchStep st[2], bool needs[2] = nullptr) {
  float minstep[2];
  patch_steps(s, p, st, minstep);
  // Patchlist::needsSamplingSubdivision ORs each patch's u flag into both directions'
  // (pspec[1].needsSubdivision |= p->pspec[0].needsSubdivision): libGLU subdivides a
  // patch when its u step is too small, then alternately in v and u, and never for its
  // v step alone.
  if (needs) needs[0] = needs[1] = st[0].stepsize < minstep[0];
}

// A part's sides that a sampling split made (left, right, bottom, top: u = lo, u = hi,
// v = lo, v = hi): libGLU samples such a cut when it first tessellates the part below
// the split (Subdivider::tessellation), at that part's side step, over the extent it
// had then.
struct CutSides {
  bool cut[4] = {false, false, false, false};
  float rate[4] = {0, 0, 0, 0}, a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0};
};

// Subdivider::samplingSplit for one Bezier patch: halve it (alternating directions,
// as libGLU chooses them) while a step is below range / U_STEP, at most `depth` times,
// and hand each part, its steps and its cut sides to `emit`; `split` sees each part
// before it is halved at `mid` in `param`.
template <class Emit, class Split>
void sampling_split(const Sampling& s, SampledPatch& p, int depth, int param, CutSides sides, const Emit& emit,
                    const Split& split) {
  PatchStep st[2];
  bool needs[2];
  patch_stepsize(s, p, st, needs);
  for (int k = 0; k < 4; ++k)
    if (sides.cut[k] && !(sides.rate[k] > 0.0f)) sides.rate[k] = st[k < 2 ? 1 : 0].sidestep[k % 2];
  if ((needs[0] || needs[1]) && depth > 0) {
    param = !needs[0] ? 1 : !needs[1] ? 0 : 1 - param;
    const float mid = static_cast<float>((p.lo[param] + p.hi[param]) * 0.5);
    split(p, sides, param, mid);
    // The new cut: the lower part's high side and the upper part's low side in param.
    const int hi_side = param == 0 ? 1 : 3, lo_side = param == 0 ? 0 : 2;
    CutSides lower_sides = sides, upper_sides = sides;
    for (CutSides* c : {&lower_sides, &upper_sides}) {
      const int k = c == &lower_sides ? hi_side : lo_side;
      c->cut[k] = true, c->rate[k] = 0.0f, c->a[k] = p.lo[1 - param], c->b[k] = p.hi[1 - param];
    }
    SampledPatch lower = split_patch(p, param, mid);
    sampling_split(s, lower, depth - 1, param, lower_sides, emit, split);
    sampling_split(s, p, depth - 1, param, upper_sides, emit, split);
    return;
  }
  emit(p, st, sides);
}

// The sample count for a step: libGLU subdivides a patch whose step is below
// range / U_STEP up to 6 times, so its density is kept down to 1/64 of that.
int grid_steps(float range, float step, float max_rate) {
  const float floor_step = max_rate > 0.0f ? range / (max_rate * 64.0f) : 0.0f;
  if (!(step > floor_step)) step = floor_step;
  if (!(step > 0.0f)) return 1;
  const float n = std::ceil(range / step);
  // At most 1024 steps a patch side (libGLU's own limit depends on U_STEP; this keeps
  // an extreme zoom from asking for billions of quads).
  return n >= 1.0f && n < 1024.0f ? static_cast<int>(n) : (n >= 1024.0f ? 1024 : 1);
}

void fit_budget(long& budget, int& nu, int& nv) {
  const long cells = static_cast<long>(nu) * nv;
  const long avail = budget > 1 ? budget : 1;
  if (cells > avail) {
    const double f = std::sqrt(static_cast<double>(avail) / static_cast<double>(cells));
    nu = std::max(1, static_cast<int>(nu * f));
    nv = std::max(1, static_cast<int>(nv * f));
  }
  budget -= static_cast<long>(nu) * nv;
}

// ArcTessellator's pwl sides: `n` steps of (to - from) / n, the end exact. pwl_right
// and pwl_bottom build from `from` upwards, pwl_left and pwl_top (reverse) from `to`
// upwards; either way t[0] is `from` and t[n] is `to`.
std::vector<float> side_points(float from, float to, float rate, bool reverse) {
  const float len = reverse ? from - to : to - from;
  int n = 1 + to_int(len / rate);
  if (n < 1) n = 1;
  if (n > 65536) n = 65536;
  const float step = len / static_cast<float>(n);
  std::vector<float> t(static_cast<std::size_t>(n) + 1);
  if (!reverse) {
    float x = from;
    for (int i = 0; i < n; ++i, x += step) t[i] = x;
    t[n] = to;
  } else {
    float x = to;
    for (int i = n; i > 0; --i, x += step) t[i] = x;
    t[0] = from;
  }
  return t;
}

// A patch side as libGLU outlines it: a line strip from its last vertex.
void outline_side(float fixed, bool along_u, float from, float to, float rate, bool reverse, const DomainSink& e) {
  const std::vector<float> t = side_points(from, to, rate, reverse);
  e.begin(GL_LINE_STRIP);
  for (int i = static_cast<int>(t.size()) - 1; i >= 0; --i) along_u ? e.coord(t[i], fixed) : e.coord(fixed, t[i]);
  e.end();
}

// libGLU's tessellation of an untrimmed, unsubdivided patch (Slicer::slice_new on its
// rectangular border loop, triangulateRectGen): the border sides cut at the side steps,
// interior lines at even spacing, fans between each side and the nearest interior line,
// a grid between the interior lines. False where libGLU takes another path (fewer than
// three lines in a direction: triangulateRect), left to the grid approximation. A patch
// the trim region covers wholly is such a loop too, its sides on the trimming curves
// keeping their own points: `trim_sides` (top, bottom, left, right, each from its first
// to its last point as below) where given.
struct Sides {
  std::vector<float> side[4];
  bool given[4] = {false, false, false, false};
};
bool rect_tessellation(const PatchStep st[2], const float pta[2], const float ptb[2], bool wire, const DomainSink& e,
                       const Sides* trim_sides = nullptr) {
  const float du = std::fabs(st[0].stepsize), dv = std::fabs(st[1].stepsize);
  const float ru = ptb[0] - pta[0], rv = ptb[1] - pta[1];
  if (!(ru > 0.0f) || !(rv > 0.0f)) return false;
  const int num_u = du > ru ? 2 : 3 + to_int(ru / du);
  const int num_v = dv >= rv ? 2 : 2 + to_int(rv / dv);
  if (num_u <= 2 || num_v <= 2 || num_u > 4098 || num_v > 4098) return false;
  const int nu = num_u - 2, nv = num_v - 2;
  // The border loop's sides (Subdivider::tessellate's rates: bottom and top from the u
  // side steps, left and right from the v ones).
  auto pick = [&](int k, std::vector<float>&& cut) { return trim_sides && trim_sides->given[k] ? trim_sides->side[k] : cut; };
  const std::vector<float> top = pick(0, side_points(ptb[0], pta[0], st[0].sidestep[1], true));     // u from max to min
  const std::vector<float> bottom = pick(1, side_points(pta[0], ptb[0], st[0].sidestep[0], false));  // u from min to max
  const std::vector<float> left = pick(2, side_points(ptb[1], pta[1], st[1].sidestep[0], true));     // v from max to min
  const std::vector<float> right = pick(3, side_points(pta[1], ptb[1], st[1].sidestep[1], false));  // v from min to max
  rect_gen(pta, ptb, top, bottom, left, right, nu, nv, wire ? GL_LINE : GL_FILL, e);
  return true;
}

}  // namespace

// libGLU's geo_stepsize for trimming curves (Quilt::findRates, findSampleRates): per
// direction 0.4 x the map's range, lowered to each patch's step over its side (the side
// taken as at most 1); the smaller of the two.
float trim_rate(const Sampling& s, const std::vector<Quilt>& quilts) {
  float from[2], to[2];
  const std::vector<float> sb = breakpoints(quilts, 0, from[0], to[0]);
  const std::vector<float> tb = breakpoints(quilts, 1, from[1], to[1]);
  float rate[2] = {INFINITY, INFINITY};
  for (const Quilt& q : quilts)
    for (int d = 0; d < 2; ++d) {
      const auto& b = q.dir[d].breaks;
      if (!b.empty()) rate[d] = std::fmin(rate[d], 0.4f * (b.back().value - b.front().value));
    }
  for (const Quilt& q : quilts) {
    if (!is_vertex_map(q.type)) continue;
    for (std::size_t i = 0; i + 1 < sb.size(); ++i)
      for (std::size_t j = 0; j + 1 < tb.size(); ++j) {
        SampledPatch p;
        make_sampled_patch(s, q, select_segment(q.dir[0], sb[i], sb[i + 1]), select_segment(q.dir[1], tb[j], tb[j + 1]),
                           p);
        p.lo[0] = sb[i], p.hi[0] = sb[i + 1], p.lo[1] = tb[j], p.hi[1] = tb[j + 1];
        PatchStep st[2];
        patch_stepsize(s, p, st);
        const float edge[2] = {std::fmin(std::fabs(sb[i + 1] - sb[i]), 1.0f), std::fmin(std::fabs(tb[j + 1] - tb[j]), 1.0f)};
        for (int d = 0; d < 2; ++d)
          if (st[d].stepsize / edge[d] < rate[d]) rate[d] = st[d].stepsize / edge[d];
      }
  }
  return std::fmin(rate[0], rate[1]);
}

void draw_surface(const Sampling& s, Display display, const std::vector<Quilt>& quilts,
                  const std::vector<Trim>& trims, const Callbacks* cb) {
  if (quilts.empty()) return;
  const float rate = trims.empty() ? 0.0f : trim_rate(s, quilts);
  std::vector<TrimLoop> loops = trims.empty() ? std::vector<TrimLoop>{} : trim_loops(trims, rate);
  // The outline draws libGLU's points; the filled surface, whose triangles near the
  // loops are miniGL's own, takes about one a geo_stepsize.
  // The grids' bounding boxes come from libGLU's points.
  std::vector<TrimLoop> full_loops;
  if (display != Display::OutlinePatch && rate > 0.0f) full_loops = loops, loops = thin_loops(loops, rate);
  const std::vector<TrimLoop>& trim_exact = full_loops.empty() ? loops : full_loops;
  for (const Quilt& q : quilts) {
    if (!is_vertex_map(q.type) || !s.culling) continue;
    // Quilt::isCulled: every control point of every patch.
    const int nu = q.dir[0].segments() * q.dir[0].order, nv = q.dir[1].segments() * q.dir[1].order;
    const float* base = q.segment(0, 0);
    float h[4];
    const int c = cull_check(nu * nv, [&](int k) {
      transform(s.cmat, base + (k / nv) * q.ustride() + (k % nv) * q.vstride(), q.rational, h);
      return h;
    });
    if (c == kReject) return;
  }
  float from[2], to[2];
  const std::vector<float> sb = breakpoints(quilts, 0, from[0], to[0]);
  const std::vector<float> tb = breakpoints(quilts, 1, from[1], to[1]);
  const bool wire = display != Display::Fill;
  const bool trimmed = !loops.empty();
  const bool shortcut = s.domain_shortcut && display != Display::OutlinePatch && !trimmed;
  const Quilt* vertex = nullptr;
  for (const Quilt& q : quilts)
    if (is_vertex_map(q.type)) vertex = &q;

  // GLU_NURBS_TESSELLATOR mode: the same walk, recorded instead of drawn; libGLU
  // leaves the polygon mode alone then but still pushes GL_EVAL_BIT and enables maps.
  SurfaceTess* tess = nullptr;
  std::optional<SurfaceTess> recorder;
  if (cb) tess = &recorder.emplace(*cb, cb->fn[2] || cb->fn[8]);
  const DomainSink sink{tess};
  // At most about a million grid cells a surface, however extreme the sampling (huge
  // coordinates, a tiny tolerance): later parts get coarser grids once it is spent.
  long budget = 1L << 20;
  glPushAttrib(GL_EVAL_BIT);
  GLint saved[2] = {GL_FILL, GL_FILL};
  if (!tess) {
    glGetIntegerv(GL_POLYGON_MODE, saved);
    glPolygonMode(GL_FRONT_AND_BACK, wire ? GL_LINE : GL_FILL);
  }
  for (std::size_t i = 0; i + 1 < sb.size(); ++i)
    for (std::size_t j = 0; j + 1 < tb.size(); ++j) {
      const float pta[2] = {sb[i], tb[j]}, ptb[2] = {sb[i + 1], tb[j + 1]};
      for (auto it = quilts.rbegin(); it != quilts.rend(); ++it) {
        const KnotDirection& u = it->dir[0];
        const KnotDirection& v = it->dir[1];
        const int a = select_segment(u, pta[0], ptb[0]), b = select_segment(v, pta[1], ptb[1]);
        if (tess)
          tess->put(*it, a, b);
        else
          glMap2f(it->type, u.breaks[a].value, u.breaks[a + 1].value, it->ustride(), u.order, v.breaks[b].value,
                  v.breaks[b + 1].value, it->vstride(), v.order, it->segment(a, b));
        glEnable(it->type);
      }
      if (shortcut) {
        // libGLU's untrimmed shortcut under GLU_DOMAIN_DISTANCE: one grid per patch,
        // v from the top.
        int nu = to_int(s.u_rate * (ptb[0] - pta[0]));
        int nv = to_int(s.v_rate * (ptb[1] - pta[1]));
        if (nu <= 0) nu = 1;
        if (nv <= 0) nv = 1;
        sink.grid(nu, pta[0], ptb[0], nv, ptb[1], pta[1]);
        sink.mesh(wire ? GL_LINE : GL_FILL, 0, nu, 0, nv);
        continue;
      }
      if (!vertex) continue;
      SampledPatch whole;
      make_sampled_patch(s, *vertex, select_segment(vertex->dir[0], pta[0], ptb[0]),
                         select_segment(vertex->dir[1], pta[1], ptb[1]), whole);
      PatchStep st[2];
      patch_stepsize(s, whole, st);
      if (display == Display::OutlinePatch) {
        if (trimmed) {
          outline_trimmed_patch(pta[0], ptb[0], pta[1], ptb[1], loops, sink);
          // The cuts between patches, where the region crosses them.
          if (pta[0] != from[0]) outline_side_inside(pta[0], false, pta[1], ptb[1], st[1].sidestep[0], false, loops, sink);
          if (ptb[0] != to[0]) outline_side_inside(ptb[0], false, pta[1], ptb[1], st[1].sidestep[1], true, loops, sink);
          if (pta[1] != from[1]) outline_side_inside(pta[1], true, pta[0], ptb[0], st[0].sidestep[0], true, loops, sink);
          if (ptb[1] != to[1]) outline_side_inside(ptb[1], true, pta[0], ptb[0], st[0].sidestep[1], false, loops, sink);
          continue;
        }
        // The patch's border loop as libGLU outlines it: left, top, right, bottom.
        outline_side(pta[0], false, ptb[1], pta[1], st[1].sidestep[0], true, sink);
        outline_side(ptb[1], true, ptb[0], pta[0], st[0].sidestep[1], true, sink);
        outline_side(ptb[0], false, pta[1], ptb[1], st[1].sidestep[1], false, sink);
        outline_side(pta[1], true, pta[0], ptb[0], st[0].sidestep[0], false, sink);
        continue;
      }
      bool needs[2];
      patch_stepsize(s, whole, st, needs);
      if (!trimmed && !needs[0] && !needs[1] && rect_tessellation(st, pta, ptb, wire, sink)) continue;
      if (trimmed && !needs[0] && !needs[1] && covers_patch(loops, pta[0], ptb[0], pta[1], ptb[1])) {
        // libGLU's loop for this patch is its rectangle: the sides on the domain's cuts
        // tessellated at the side steps, those on a trimming curve with its points.
        Sides sides;
        const float fixed[4] = {ptb[1], pta[1], pta[0], ptb[0]};
        for (int k = 0; k < 4; ++k) {
          const bool along_u = k < 2;
          const float a = along_u ? pta[0] : pta[1], b = along_u ? ptb[0] : ptb[1];
          sides.given[k] = trim_side_points(loops, fixed[k], along_u, a, b, sides.side[k]);
          if (sides.given[k] && (k == 0 || k == 2)) std::reverse(sides.side[k].begin(), sides.side[k].end());
        }
        if (rect_tessellation(st, pta, ptb, wire, sink, &sides)) continue;
      }
      // Elsewhere libGLU tessellates the patch's domain its own way (after halving the
      // patch where the step is below range / U_STEP: samplingSplit; with its own
      // triangulation where trimmed); this draws a grid of the same density on each
      // part, cut by the trimming loops.
      // The sides of a part: the patch's cuts at the whole patch's side steps, the
      // sampling splits' cuts at theirs.
      struct Side {
        float fixed;
        bool along_u, cut;
        float a, b, rate;
      };
      auto part_sides = [&](const SampledPatch& part, const CutSides& cs, Side out[4]) {
        const float fixed[4] = {part.lo[0], part.hi[0], part.lo[1], part.hi[1]};
        const bool patch_cut[4] = {pta[0] != from[0], ptb[0] != to[0], pta[1] != from[1], ptb[1] != to[1]};
        const float patch_rate[4] = {st[1].sidestep[0], st[1].sidestep[1], st[0].sidestep[0], st[0].sidestep[1]};
        for (int k = 0; k < 4; ++k) {
          const bool along_u = k >= 2;
          if (cs.cut[k])
            out[k] = {fixed[k], along_u, true, cs.a[k], cs.b[k], cs.rate[k]};
          else
            out[k] = {fixed[k], along_u, patch_cut[k], along_u ? pta[0] : pta[1], along_u ? ptb[0] : ptb[1],
                      patch_rate[k]};
        }
      };
      auto add_sides = [&](const Side sd[4], std::vector<std::vector<TrimLoop>>& regions) {
        for (int k = 0; k < 4; ++k) {
          if (!sd[k].cut || !(sd[k].rate > 0.0f)) continue;
          // The side's points share the surface's budget: past it (a sampling tolerance
          // near 0) a side is one step, where 64 sampling parts of 65,536 points a side
          // took 49 s to draw.
          const float steps = std::fabs(sd[k].b - sd[k].a) / sd[k].rate;
          budget -= steps < 65536.0f ? static_cast<long>(steps) : 65536L;
          const float rate = budget >= 0 ? sd[k].rate : std::fmax(sd[k].rate, std::fabs(sd[k].b - sd[k].a));
          std::vector<float> points;
          for (const auto& run : side_runs(sd[k].fixed, sd[k].along_u, sd[k].a, sd[k].b, rate, trim_exact))
            points.insert(points.end(), run.begin(), run.end());
          std::sort(points.begin(), points.end());
          for (auto& piece : regions) add_side_points(piece, sd[k].fixed, sd[k].along_u, points);
        }
      };
      // A sampling split crossing an edge of the part's border leaves a zero-area loop
      // there too (Subdivider::arc_split under setDegenerate), drawn at the split.
      auto on_split = [&](const SampledPatch& part, const CutSides& cs, int param, float mid) {
        if (!trimmed) return;
        auto region = region_pieces(trim_exact, part.lo[0], part.hi[0], part.lo[1], part.hi[1], 0.0f, nullptr, true);
        Side sd[4];
        part_sides(part, cs, sd);
        add_sides(sd, region);
        for (const auto& f : split_crossings(region, {mid}, param)) {
          sink.begin(GL_TRIANGLE_FAN);
          for (const auto& q : f) sink.coord(q[0], q[1]);
          sink.end();
        }
      };
      sampling_split(s, whole, 6, 0, CutSides{}, [&](const SampledPatch& part, const PatchStep* ps, const CutSides& cs) {
        int nu = grid_steps(ps[0].range, ps[0].stepsize, s.s_steps);
        int nv = grid_steps(ps[1].range, ps[1].stepsize, s.t_steps);
        if (trimmed) {
          // Slicer::slice_new's grid: over the bounding box of each of libGLU's pieces
          // of the region's part, with 3 + (int)(width / du) u lines and
          // 2 + (int)(height / dv) v lines (libGLU's points, not the thinned ones).
          const float du = std::fabs(ps[0].stepsize), dv = std::fabs(ps[1].stepsize);
          bool split = false;  // the part is in libGLU's pieces
          auto slice = [&](const float box[4], const std::vector<TrimLoop>& piece) {
            const float ru = box[1] - box[0], rv = box[3] - box[2];
            const float lines_u = du > ru ? 2.0f : 3.0f + std::floor(ru / du);
            const float lines_v = dv >= rv ? 2.0f : 2.0f + std::floor(rv / dv);
            nu = lines_u < 1025.0f ? static_cast<int>(lines_u) - 1 : 1024;
            nv = lines_v < 1025.0f ? static_cast<int>(lines_v) - 1 : 1024;
            if (split && (nu == 1 || nv == 1)) return draw_trimmed_polygon(piece, sink);
            fit_budget(budget, nu, nv);
            draw_trimmed_patch(box[0], box[1], box[2], box[3], nu, nv, piece, sink);
          };
          const std::vector<TrimLoop>& exact = trim_exact;
          std::vector<float> cuts;
          auto pieces = region_pieces(exact, part.lo[0], part.hi[0], part.lo[1], part.hi[1], dv, &cuts);
          split = pieces.size() > 1;
          std::vector<std::vector<TrimLoop>> whole;
          if (!cuts.empty()) whole = region_pieces(exact, part.lo[0], part.hi[0], part.lo[1], part.hi[1], dv, nullptr, true);
          // The cuts between patches and between sampling parts carry the side steps
          // (Subdivider::tessellation), before libGLU's monotone split adds its points.
          Side sd[4];
          part_sides(part, cs, sd);
          add_sides(sd, pieces);
          add_sides(sd, whole);
          for (const auto& f : split_crossings(whole, cuts)) {
            sink.begin(GL_TRIANGLE_FAN);
            for (const auto& q : f) sink.coord(q[0], q[1]);
            sink.end();
          }
          const bool ulinear = vertex->dir[0].order == 2, vlinear = vertex->dir[1].order == 2;
          for (const auto& piece : pieces) {
            // One loop: libGLU's own triangulation of it (Slicer::slice_new).
            if (piece.size() == 1) {
              float box[4];
              if (!region_box(piece, part.lo[0], part.hi[0], part.lo[1], part.hi[1], box) || !(box[1] > box[0]))
                continue;
              const float cells = std::fmin(box[1] - box[0], 1024 * du) / du * std::fmin(box[3] - box[2], 1024 * dv) / dv;
              budget -= cells < 1e9f ? static_cast<long>(cells) : 1L << 30;
              slice_loop(piece[0], budget >= 0 ? du : 1024 * du, budget >= 0 ? dv : 1024 * dv, ulinear, vlinear, sink);
              continue;
            }
            float box[4];
            if (region_box(piece, part.lo[0], part.hi[0], part.lo[1], part.hi[1], box) && box[1] > box[0])
              slice(box, piece);
          }
          return;
        }
        fit_budget(budget, nu, nv);
        sink.grid(nu, part.lo[0], part.hi[0], nv, part.hi[1], part.lo[1]);
        sink.mesh(wire ? GL_LINE : GL_FILL, 0, nu, 0, nv);
      }, on_split);
    }
  if (tess) {
    tess->finish();
    return glPopAttrib();
  }
  glPopAttrib();
  glPolygonMode(GL_FRONT, static_cast<GLenum>(saved[0]));
  glPolygonMode(GL_BACK, static_cast<GLenum>(saved[1]));
}

}  // namespace mgl::glu::nurbs
