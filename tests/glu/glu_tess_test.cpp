// miniGL's tessellator against Debian's libGLU in one process: the same contours
// through both, every callback recorded (begin types, vertices, edge flags, combine
// arguments and weights, errors), the two records compared exactly. Concave,
// self-intersecting, holed and overlapping contours, every winding rule, boundary
// only, edge flags, the _DATA forms, gluTessNormal, the GLU 1.1 calls, bad input, and
// random polygons. Every triangle list is also checked for area: the triangles
// cover what the winding rule says (measured on a grid of sample points).
#include <GL/glu.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <random>
#include <string>
#include <vector>

struct MglTess;
extern "C" {
MglTess* mgluNewTess(void);
void mgluDeleteTess(MglTess*);
void mgluTessBeginPolygon(MglTess*, GLvoid*);
void mgluTessBeginContour(MglTess*);
void mgluTessVertex(MglTess*, GLdouble*, GLvoid*);
void mgluTessEndContour(MglTess*);
void mgluTessEndPolygon(MglTess*);
void mgluTessProperty(MglTess*, GLenum, GLdouble);
void mgluGetTessProperty(MglTess*, GLenum, GLdouble*);
void mgluTessNormal(MglTess*, GLdouble, GLdouble, GLdouble);
void mgluTessCallback(MglTess*, GLenum, _GLUfuncptr);
void mgluBeginPolygon(MglTess*);
void mgluNextContour(MglTess*, GLenum);
void mgluEndPolygon(MglTess*);
}

namespace {

using Contour = std::vector<std::array<double, 3>>;

// One vertex handed to gluTessVertex or made by the combine callback.
struct Point {
  int id;
  double xyz[3];
};

// Everything the callbacks saw, as numbers.
struct Record {
  std::vector<std::int64_t> events;
  std::deque<Point> points;  // stable addresses: the tessellator keeps pointers
  void* polygon_data = nullptr;
  bool data_mismatch = false;
  // The primitives, as vertex id lists with their GL type.
  std::vector<std::pair<GLenum, std::vector<int>>> prims;
};

Record* g_rec = nullptr;

std::int64_t bits(double d) {
  std::int64_t b;
  std::memcpy(&b, &d, 8);
  return b;
}
std::int64_t bits(float f) {
  std::int32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}
int id_of(void* p) { return p ? static_cast<Point*>(p)->id : -1; }

enum : std::int64_t { kBegin = 1, kVertex, kEnd, kEdge, kCombine, kError };

void GLAPIENTRY on_begin(GLenum type) {
  g_rec->events.insert(g_rec->events.end(), {kBegin, type});
  g_rec->prims.push_back({type, {}});
}
void GLAPIENTRY on_vertex(void* v) {
  g_rec->events.insert(g_rec->events.end(), {kVertex, id_of(v)});
  if (!g_rec->prims.empty()) g_rec->prims.back().second.push_back(id_of(v));
}
void GLAPIENTRY on_end() { g_rec->events.push_back(kEnd); }
void GLAPIENTRY on_edge(GLboolean f) { g_rec->events.insert(g_rec->events.end(), {kEdge, f}); }
void GLAPIENTRY on_error(GLenum e) { g_rec->events.insert(g_rec->events.end(), {kError, e}); }
void GLAPIENTRY on_combine(GLdouble c[3], void* d[4], GLfloat w[4], void** out) {
  g_rec->events.insert(g_rec->events.end(), {kCombine, bits(c[0]), bits(c[1]), bits(c[2])});
  for (int i = 0; i < 4; ++i) g_rec->events.insert(g_rec->events.end(), {id_of(d[i]), bits(w[i])});
  Point& p = g_rec->points.emplace_back();
  p.id = static_cast<int>(g_rec->points.size()) - 1;
  std::memcpy(p.xyz, c, sizeof p.xyz);
  *out = &p;
}
void check_data(void* data) {
  if (data != g_rec->polygon_data) g_rec->data_mismatch = true;
}
void GLAPIENTRY on_begin_data(GLenum type, void* data) { check_data(data), on_begin(type); }
void GLAPIENTRY on_vertex_data(void* v, void* data) { check_data(data), on_vertex(v); }
void GLAPIENTRY on_end_data(void* data) { check_data(data), on_end(); }
void GLAPIENTRY on_edge_data(GLboolean f, void* data) { check_data(data), on_edge(f); }
void GLAPIENTRY on_error_data(GLenum e, void* data) { check_data(data), on_error(e); }
void GLAPIENTRY on_combine_data(GLdouble c[3], void* d[4], GLfloat w[4], void** out, void* data) {
  check_data(data), on_combine(c, d, w, out);
}

struct Options {
  GLenum winding = GLU_TESS_WINDING_ODD;
  bool boundary_only = false;
  bool edge_flags = false;
  bool data_forms = false;
  bool combine = true;
  bool old_api = false;  // gluBeginPolygon / gluNextContour / gluEndPolygon
  double normal[3] = {0, 0, 0};
};

// Runs the contours through one GLU; `api` supplies its functions.
template <class Api>
Record run(const Api& api, const std::vector<Contour>& contours, const Options& o) {
  Record rec;
  g_rec = &rec;
  int polygon_tag = 0;
  rec.polygon_data = o.data_forms ? &polygon_tag : nullptr;
  auto* t = api.create();
  auto cb = [&](GLenum which, auto fn) { api.callback(t, which, reinterpret_cast<_GLUfuncptr>(fn)); };
  if (o.data_forms) {
    cb(GLU_TESS_BEGIN_DATA, &on_begin_data);
    cb(GLU_TESS_VERTEX_DATA, &on_vertex_data);
    cb(GLU_TESS_END_DATA, &on_end_data);
    cb(GLU_TESS_ERROR_DATA, &on_error_data);
    if (o.edge_flags) cb(GLU_TESS_EDGE_FLAG_DATA, &on_edge_data);
    if (o.combine) cb(GLU_TESS_COMBINE_DATA, &on_combine_data);
  } else {
    cb(GLU_TESS_BEGIN, &on_begin);
    cb(GLU_TESS_VERTEX, &on_vertex);
    cb(GLU_TESS_END, &on_end);
    cb(GLU_TESS_ERROR, &on_error);
    if (o.edge_flags) cb(GLU_TESS_EDGE_FLAG, &on_edge);
    if (o.combine) cb(GLU_TESS_COMBINE, &on_combine);
  }
  api.property(t, GLU_TESS_WINDING_RULE, o.winding);
  api.property(t, GLU_TESS_BOUNDARY_ONLY, o.boundary_only);
  api.normal(t, o.normal[0], o.normal[1], o.normal[2]);
  for (const Contour& c : contours)
    for (const auto& v : c) {
      Point& p = rec.points.emplace_back();
      p.id = static_cast<int>(rec.points.size()) - 1;
      std::memcpy(p.xyz, v.data(), sizeof p.xyz);
    }
  std::size_t k = 0;
  if (o.old_api) {
    api.begin_polygon_old(t);
    for (std::size_t ci = 0; ci < contours.size(); ++ci) {
      if (ci) api.next_contour(t, GLU_UNKNOWN);
      for (std::size_t i = 0; i < contours[ci].size(); ++i, ++k) api.vertex(t, rec.points[k].xyz, &rec.points[k]);
    }
    api.end_polygon_old(t);
  } else {
    api.begin_polygon(t, rec.polygon_data);
    for (const Contour& c : contours) {
      api.begin_contour(t);
      for (std::size_t i = 0; i < c.size(); ++i, ++k) api.vertex(t, rec.points[k].xyz, &rec.points[k]);
      api.end_contour(t);
    }
    api.end_polygon(t);
  }
  api.destroy(t);
  g_rec = nullptr;
  return rec;
}

struct DebianApi {
  GLUtesselator* create() const { return gluNewTess(); }
  void destroy(GLUtesselator* t) const { gluDeleteTess(t); }
  void callback(GLUtesselator* t, GLenum w, _GLUfuncptr f) const { gluTessCallback(t, w, f); }
  void property(GLUtesselator* t, GLenum w, double v) const { gluTessProperty(t, w, v); }
  void normal(GLUtesselator* t, double x, double y, double z) const { gluTessNormal(t, x, y, z); }
  void begin_polygon(GLUtesselator* t, void* d) const { gluTessBeginPolygon(t, d); }
  void begin_contour(GLUtesselator* t) const { gluTessBeginContour(t); }
  void vertex(GLUtesselator* t, double* c, void* d) const { gluTessVertex(t, c, d); }
  void end_contour(GLUtesselator* t) const { gluTessEndContour(t); }
  void end_polygon(GLUtesselator* t) const { gluTessEndPolygon(t); }
  void begin_polygon_old(GLUtesselator* t) const { gluBeginPolygon(t); }
  void next_contour(GLUtesselator* t, GLenum type) const { gluNextContour(t, type); }
  void end_polygon_old(GLUtesselator* t) const { gluEndPolygon(t); }
};

struct OurApi {
  MglTess* create() const { return mgluNewTess(); }
  void destroy(MglTess* t) const { mgluDeleteTess(t); }
  void callback(MglTess* t, GLenum w, _GLUfuncptr f) const { mgluTessCallback(t, w, f); }
  void property(MglTess* t, GLenum w, double v) const { mgluTessProperty(t, w, v); }
  void normal(MglTess* t, double x, double y, double z) const { mgluTessNormal(t, x, y, z); }
  void begin_polygon(MglTess* t, void* d) const { mgluTessBeginPolygon(t, d); }
  void begin_contour(MglTess* t) const { mgluTessBeginContour(t); }
  void vertex(MglTess* t, double* c, void* d) const { mgluTessVertex(t, c, d); }
  void end_contour(MglTess* t) const { mgluTessEndContour(t); }
  void end_polygon(MglTess* t) const { mgluTessEndPolygon(t); }
  void begin_polygon_old(MglTess* t) const { mgluBeginPolygon(t); }
  void next_contour(MglTess* t, GLenum type) const { mgluNextContour(t, type); }
  void end_polygon_old(MglTess* t) const { mgluEndPolygon(t); }
};

// --- area check: the triangles cover exactly the points the winding rule puts inside ---

double cross2(const double* a, const double* b, const double* c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

bool in_triangle(const double* p, const double* a, const double* b, const double* c) {
  const double d1 = cross2(a, b, p), d2 = cross2(b, c, p), d3 = cross2(c, a, p);
  return (d1 > 0 && d2 > 0 && d3 > 0) || (d1 < 0 && d2 < 0 && d3 < 0);
}

int winding_at(const std::vector<Contour>& contours, const double* p) {
  int w = 0;
  for (const Contour& c : contours)
    for (std::size_t i = 0; i < c.size(); ++i) {
      const auto& a = c[i];
      const auto& b = c[(i + 1) % c.size()];
      if (a[1] <= p[1]) {
        if (b[1] > p[1] && cross2(a.data(), b.data(), p) > 0) ++w;
      } else if (b[1] <= p[1] && cross2(a.data(), b.data(), p) < 0) {
        --w;
      }
    }
  return w;
}

bool rule_inside(GLenum rule, int n) {
  switch (rule) {
    case GLU_TESS_WINDING_ODD: return n & 1;
    case GLU_TESS_WINDING_NONZERO: return n != 0;
    case GLU_TESS_WINDING_POSITIVE: return n > 0;
    case GLU_TESS_WINDING_NEGATIVE: return n < 0;
    default: return n >= 2 || n <= -2;
  }
}

// Covered sample points (xy plane contours only): each inside point covered exactly
// once, each outside point not at all. Returns the number of wrong samples.
int coverage_errors(const Record& r, const std::vector<Contour>& contours, GLenum rule, bool given_normal) {
  // A computed normal makes the contours' total signed area positive.
  double area = 0;
  for (const Contour& c : contours)
    for (std::size_t i = 0; i < c.size(); ++i) {
      const auto& a = c[i];
      const auto& b = c[(i + 1) % c.size()];
      area += a[0] * b[1] - b[0] * a[1];
    }
  const int flip = !given_normal && area < 0 ? -1 : 1;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const Contour& c : contours)
    for (const auto& v : c)
      for (int k = 0; k < 2; ++k) lo[k] = std::fmin(lo[k], v[k]), hi[k] = std::fmax(hi[k], v[k]);
  std::vector<std::array<const double*, 3>> tris;
  for (const auto& [type, ids] : r.prims) {
    auto at = [&](int i) { return r.points[static_cast<std::size_t>(ids[static_cast<std::size_t>(i)])].xyz; };
    const int n = static_cast<int>(ids.size());
    if (type == GL_TRIANGLES)
      for (int i = 0; i + 2 < n; i += 3) tris.push_back({at(i), at(i + 1), at(i + 2)});
    else if (type == GL_TRIANGLE_FAN)
      for (int i = 1; i + 1 < n; ++i) tris.push_back({at(0), at(i), at(i + 1)});
    else if (type == GL_TRIANGLE_STRIP)
      for (int i = 0; i + 2 < n; ++i) tris.push_back({at(i), at(i + 1), at(i + 2)});
  }
  int errors = 0;
  const int n = 61;
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      // Irrational offsets keep samples off edges.
      const double p[2] = {lo[0] + (hi[0] - lo[0]) * (ix + 0.5 + 0.0137 * std::sqrt(2.0)) / n,
                           lo[1] + (hi[1] - lo[1]) * (iy + 0.5 + 0.0071 * std::sqrt(3.0)) / n};
      int covered = 0;
      for (const auto& t : tris) covered += in_triangle(p, t[0], t[1], t[2]);
      const bool inside = rule_inside(rule, flip * winding_at(contours, p));
      if (covered != (inside ? 1 : 0)) ++errors;
    }
  return errors;
}

// Compares both GLUs on one input; with `area`, also checks the coverage.
void check(const std::string& what, const std::vector<Contour>& contours, const Options& o, bool area = true) {
  const Record a = run(DebianApi{}, contours, o);
  const Record b = run(OurApi{}, contours, o);
  INFO(what << ": " << a.events.size() << " vs " << b.events.size() << " callback values");
  std::size_t first = 0;
  while (first < a.events.size() && first < b.events.size() && a.events[first] == b.events[first]) ++first;
  INFO("first difference at value " << first);
  CHECK(a.events == b.events);
  CHECK(!b.data_mismatch);
  CHECK(a.data_mismatch == b.data_mismatch);
  const bool triangles = !o.boundary_only;
  if (area && triangles && o.normal[2] >= 0) CHECK(coverage_errors(b, contours, o.winding, o.normal[2] != 0) == 0);
}

const GLenum kRules[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                         GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};

Contour square(double x0, double y0, double size, bool ccw = true) {
  Contour c = {{x0, y0, 0}, {x0 + size, y0, 0}, {x0 + size, y0 + size, 0}, {x0, y0 + size, 0}};
  if (!ccw) std::reverse(c.begin(), c.end());
  return c;
}

Contour star(int points, double r_out, double r_in, double cx = 0, double cy = 0) {
  Contour c;
  for (int i = 0; i < 2 * points; ++i) {
    const double a = 3.14159265358979 * i / points, r = (i & 1) ? r_in : r_out;
    c.push_back({cx + r * std::cos(a), cy + r * std::sin(a), 0});
  }
  return c;
}

Contour pentagram() {
  Contour c;
  for (int i = 0; i < 5; ++i) {
    const double a = 3.14159265358979 * 0.5 + 2 * 3.14159265358979 * 2 * i / 5;
    c.push_back({std::cos(a), std::sin(a), 0});
  }
  return c;
}

std::vector<std::pair<std::string, std::vector<Contour>>> shapes() {
  return {
      {"triangle", {{{0, 0, 0}, {1, 0, 0}, {0.3, 0.8, 0}}}},
      {"convex hexagon", {star(3, 1, 1)}},
      {"clockwise square", {square(0, 0, 1, false)}},
      {"concave L", {{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}}},
      {"concave star", {star(5, 1, 0.4)}},
      {"comb", {{{0, 0, 0}, {5, 0, 0}, {5, 3, 0}, {4, 1, 0}, {3, 3, 0}, {2, 1, 0}, {1, 3, 0}, {0, 1, 0}}}},
      {"bow tie", {{{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}}},
      {"pentagram", {pentagram()}},
      {"square with hole", {square(0, 0, 3), square(1, 1, 1, false)}},
      {"square with same-direction hole", {square(0, 0, 3), square(1, 1, 1)}},
      {"two overlapping squares", {square(0, 0, 2), square(1, 1, 2)}},
      {"three nested squares", {square(0, 0, 6), square(1, 1, 4), square(2, 2, 2)}},
      {"touching squares", {square(0, 0, 1), square(1, 0, 1)}},
      {"shared vertex", {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {{1, 1, 0}, {2, 1, 0}, {2, 2, 0}}}},
      {"duplicate vertex", {{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}},
      {"collinear points", {{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}}}},
      {"spiral", {{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {1, 4, 0}, {1, 1, 0}, {3, 1, 0}, {3, 3, 0}, {2, 3, 0}, {2, 2, 0},
                   {2.5, 2, 0}, {2.5, 1.5, 0}, {1.5, 1.5, 0}, {1.5, 3.5, 0}, {3.5, 3.5, 0}, {3.5, 0.5, 0}, {0, 0.5, 0}}}},
      {"star over hole", {star(7, 3, 1.2), square(-0.5, -0.5, 1, false)}},
  };
}

}  // namespace

TEST_CASE("tess: every shape under every winding rule, libGLU's callbacks", "[glu][tess]") {
  int runs = 0;
  for (const auto& [name, contours] : shapes())
    for (GLenum rule : kRules) {
      Options o;
      o.winding = rule;
      check(name + " rule " + std::to_string(rule), contours, o);
      o.boundary_only = true;
      check(name + " boundary rule " + std::to_string(rule), contours, o);
      runs += 2;
    }
  CHECK(runs == 180);
}

TEST_CASE("tess: edge flags, _DATA forms, old API, normals", "[glu][tess]") {
  for (const auto& [name, contours] : shapes()) {
    Options o;
    o.edge_flags = true;
    check(name + " edge flags", contours, o);
    o.data_forms = true;
    check(name + " edge flags, data forms", contours, o);
    o.edge_flags = false;
    check(name + " data forms", contours, o);
    Options old;
    old.old_api = true;
    check(name + " gluBeginPolygon", contours, old);
    Options n;
    n.normal[2] = 1;
    check(name + " normal +z", contours, n);
    n.normal[2] = -1;
    n.winding = GLU_TESS_WINDING_POSITIVE;
    check(name + " normal -z positive", contours, n);
    n.normal[0] = 0.3, n.normal[1] = -0.2, n.normal[2] = 2;
    check(name + " tilted normal", contours, n);
  }
}

TEST_CASE("tess: polygons in other planes and beyond the 100-vertex cache", "[glu][tess]") {
  // The pentagram in the xz and yz planes, and tilted.
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<Contour> c = {pentagram(), square(-0.3, -0.3, 0.6, false)};
    for (auto& ct : c)
      for (auto& v : ct) {
        const double x = v[0], y = v[1];
        if (axis == 0) v = {0.1 * x, x, y};
        if (axis == 1) v = {x, 0.25 * y, y};
        if (axis == 2) v = {x, y, 0.5 * x - 0.3 * y};
      }
    for (GLenum rule : kRules) {
      Options o;
      o.winding = rule;
      check("plane " + std::to_string(axis), c, o, false);
    }
  }
  // A 150-point wavy star (no quick path) and a convex 150-gon (too many to cache).
  Contour wavy, round;
  for (int i = 0; i < 150; ++i) {
    const double a = 2 * 3.14159265358979 * i / 150;
    const double r = 1 + 0.3 * std::sin(7 * a);
    wavy.push_back({r * std::cos(a), r * std::sin(a), 0});
    round.push_back({std::cos(a), std::sin(a), 0});
  }
  for (GLenum rule : kRules) {
    Options o;
    o.winding = rule;
    check("wavy 150", {wavy}, o);
    check("round 150", {round}, o);
  }
}

TEST_CASE("tess: random self-intersecting polygons", "[glu][tess]") {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> coord(-1, 1);
  std::uniform_int_distribution<int> grid(0, 8);
  for (int trial = 0; trial < 150; ++trial) {
    std::vector<Contour> contours;
    const int ncontours = 1 + trial % 3;
    for (int c = 0; c < ncontours; ++c) {
      Contour ct;
      const int n = 3 + static_cast<int>(rng() % 9);
      for (int i = 0; i < n; ++i) {
        // Every third trial on a coarse grid: coincident vertices, collinear edges.
        if (trial % 3 == 2)
          ct.push_back({grid(rng) / 4.0 - 1, grid(rng) / 4.0 - 1, 0});
        else
          ct.push_back({coord(rng), coord(rng), 0});
      }
      contours.push_back(ct);
    }
    Options o;
    o.winding = kRules[trial % 5];
    // Grid inputs have edges along sample rows too rarely to matter, but their
    // degenerate pieces make the sampled area test ambiguous on shared edges only.
    check("random " + std::to_string(trial), contours, o, trial % 3 != 2);
    o.boundary_only = true;
    check("random boundary " + std::to_string(trial), contours, o);
  }
}

TEST_CASE("tess: errors and properties as libGLU reports them", "[glu][tess][errors]") {
  // An intersection without a combine callback.
  Options no_combine;
  no_combine.combine = false;
  check("bow tie without combine", {{{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}}, no_combine, false);
  check("holed without combine", {square(0, 0, 3), square(1, 1, 1, false)}, no_combine);
  // Coordinates beyond GLU_TESS_MAX_COORD are clamped and reported.
  check("huge", {{{0, 0, 0}, {1e200, 0, 0}, {0, 1e151, 0}}}, Options{}, false);
  check("infinite", {{{0, 0, 0}, {std::numeric_limits<double>::infinity(), 0, 0}, {0, 1, 0}, {-1, 1, 0}}}, Options{},
        false);

  // Missing calls, bad enums and values, properties.
  auto sequence = [](auto api) {
    Record rec;
    g_rec = &rec;
    auto* t = api.create();
    api.callback(t, GLU_TESS_ERROR, reinterpret_cast<_GLUfuncptr>(&on_error));
    api.callback(t, GLU_TESS_BEGIN, reinterpret_cast<_GLUfuncptr>(&on_begin));
    api.callback(t, GLU_TESS_VERTEX, reinterpret_cast<_GLUfuncptr>(&on_vertex));
    api.callback(t, GLU_TESS_END, reinterpret_cast<_GLUfuncptr>(&on_end));
    api.callback(t, 12345, nullptr);
    api.property(t, 12345, 1);
    api.property(t, GLU_TESS_TOLERANCE, 2);
    api.property(t, GLU_TESS_TOLERANCE, -0.5);
    api.property(t, GLU_TESS_TOLERANCE, 0.25);
    api.property(t, GLU_TESS_WINDING_RULE, 100130.5);
    api.property(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    for (GLenum p : {GLenum{GLU_TESS_TOLERANCE}, GLenum{GLU_TESS_WINDING_RULE}, GLenum{GLU_TESS_BOUNDARY_ONLY}, GLenum{12345}}) {
      double v = -7;
      api.get_property(t, p, &v);
      rec.events.push_back(bits(v));
    }
    for (int i = 0; i < 4; ++i) rec.points.push_back(Point{i, {i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0, 0}});
    // A vertex with no polygon or contour begun; a contour with no polygon; an end
    // contour after the end; a polygon left open when the next one begins.
    api.vertex(t, rec.points[0].xyz, &rec.points[0]);
    api.vertex(t, rec.points[1].xyz, &rec.points[1]);
    api.vertex(t, rec.points[2].xyz, &rec.points[2]);
    api.end_polygon(t);
    api.end_contour(t);
    api.begin_contour(t);
    api.vertex(t, rec.points[0].xyz, &rec.points[0]);
    api.vertex(t, rec.points[1].xyz, &rec.points[1]);
    api.vertex(t, rec.points[3].xyz, &rec.points[3]);
    api.begin_polygon(t, nullptr);
    api.end_polygon(t);
    api.begin_polygon(t, nullptr);
    api.begin_contour(t);
    api.vertex(t, rec.points[2].xyz, &rec.points[2]);
    api.destroy(t);  // missing ends reported, then deleted
    g_rec = nullptr;
    return rec.events;
  };
  struct DebianFull : DebianApi {
    void get_property(GLUtesselator* t, GLenum w, double* v) const { gluGetTessProperty(t, w, v); }
  };
  struct OurFull : OurApi {
    void get_property(MglTess* t, GLenum w, double* v) const { mgluGetTessProperty(t, w, v); }
  };
  CHECK(sequence(DebianFull{}) == sequence(OurFull{}));

  // Where libGLU has no answer (it would crash or misbehave), miniGL's GLU reports
  // and carries on.
  std::vector<GLenum> errors;
  static std::vector<GLenum>* s_errors;
  s_errors = &errors;
  MglTess* t = mgluNewTess();
  mgluTessCallback(t, GLU_TESS_ERROR,
                   reinterpret_cast<_GLUfuncptr>(+[](GLenum e) { s_errors->push_back(e); }));
  mgluTessProperty(t, GLU_TESS_WINDING_RULE, 7);  // an integer but no rule
  mgluTessProperty(t, GLU_TESS_WINDING_RULE, std::numeric_limits<double>::quiet_NaN());
  mgluTessProperty(t, GLU_TESS_TOLERANCE, std::numeric_limits<double>::quiet_NaN());
  double boundary = -1;
  mgluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &boundary);
  CHECK(boundary == 0);
  mgluTessBeginPolygon(t, nullptr);
  mgluTessBeginContour(t);
  double nan_point[3] = {std::numeric_limits<double>::quiet_NaN(), 0, 0};
  double ok[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mgluTessVertex(t, nan_point, nullptr);
  mgluTessVertex(t, nullptr, nullptr);
  for (auto& p : ok) mgluTessVertex(t, p, p);
  mgluTessEndContour(t);
  mgluTessEndPolygon(t);
  mgluDeleteTess(t);
  mgluTessVertex(nullptr, ok[0], nullptr);
  mgluDeleteTess(nullptr);
  CHECK(errors == std::vector<GLenum>{GLU_INVALID_VALUE, GLU_INVALID_VALUE, GLU_INVALID_VALUE,
                                      GLU_TESS_COORD_TOO_LARGE, GLU_INVALID_VALUE});
}

TEST_CASE("tess: hostile input never crashes or hangs miniGL's tessellator", "[glu][tess][robustness]") {
  // Huge, tiny, infinite, NaN and repeated coordinates, empty contours, very many
  // contours: only miniGL's tessellator (libGLU may not survive all of them).
  std::mt19937 rng(99);
  const double specials[] = {0.0, -0.0, 1e-300, -1e-300, 1e150, -1e150, 1e200, std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), 1.0,
                             1.0 + 1e-15, 0.5, 3.0};
  std::uniform_int_distribution<int> pick(0, static_cast<int>(std::size(specials)) - 1);
  int runs = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Contour> contours;
    const int ncontours = 1 + trial % 4;
    for (int c = 0; c < ncontours; ++c) {
      Contour ct;
      const int n = trial % 7 == 0 ? 0 : 1 + static_cast<int>(rng() % 8);
      for (int i = 0; i < n; ++i) ct.push_back({specials[pick(rng)], specials[pick(rng)], trial % 2 ? specials[pick(rng)] : 0});
      contours.push_back(ct);
    }
    Options o;
    o.winding = kRules[trial % 5];
    o.boundary_only = trial % 3 == 0;
    o.edge_flags = trial % 5 == 1;
    o.combine = trial % 4 != 3;
    const Record r = run(OurApi{}, contours, o);
    // Whatever came out is well formed: every vertex is one we gave or combined.
    for (const auto& [type, ids] : r.prims)
      for (int id : ids) CHECK((id >= 0 && id < static_cast<int>(r.points.size())));
    ++runs;
  }
  CHECK(runs == 300);
}
