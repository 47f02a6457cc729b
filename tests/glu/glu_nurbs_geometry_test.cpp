// NURBS geometry against Debian's libGLU, call for call: both GLUs draw the same curves
// and surfaces on the recording GL (gl_recorder.cpp) and every GL call they make is
// compared, arguments and control points bit for bit.
#include "gl_recorder.hpp"
#include "../../demos/trimmed_surface.h"

#include <GL/glu.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

struct MglNurbs;
extern "C" {
MglNurbs* mgluNewNurbsRenderer(void);
void mgluDeleteNurbsRenderer(MglNurbs*);
void mgluNurbsProperty(MglNurbs*, GLenum, GLfloat);
void mgluNurbsCallback(MglNurbs*, GLenum, _GLUfuncptr);
void mgluBeginCurve(MglNurbs*);
void mgluEndCurve(MglNurbs*);
void mgluBeginSurface(MglNurbs*);
void mgluEndSurface(MglNurbs*);
void mgluNurbsCurve(MglNurbs*, GLint, GLfloat*, GLint, GLfloat*, GLint, GLenum);
void mgluNurbsSurface(MglNurbs*, GLint, GLfloat*, GLint, GLfloat*, GLint, GLint, GLfloat*, GLint, GLint, GLenum);
void mgluLoadSamplingMatrices(MglNurbs*, const GLfloat*, const GLfloat*, const GLint*);
void mgluBeginTrim(MglNurbs*);
void mgluEndTrim(MglNurbs*);
void mgluPwlCurve(MglNurbs*, GLint, GLfloat*, GLint, GLenum);
}

namespace {

using mgl::glu_test::Recording;

// One GLU's NURBS entry points, so that a scene is written once for both.
struct Glu {
  void* (*create)();
  void (*destroy)(void*);
  void (*property)(void*, GLenum, GLfloat);
  void (*callback)(void*, GLenum, _GLUfuncptr);
  void (*begin_curve)(void*);
  void (*end_curve)(void*);
  void (*begin_surface)(void*);
  void (*end_surface)(void*);
  void (*curve)(void*, GLint, GLfloat*, GLint, GLfloat*, GLint, GLenum);
  void (*surface)(void*, GLint, GLfloat*, GLint, GLfloat*, GLint, GLint, GLfloat*, GLint, GLint, GLenum);
  void (*load)(void*, const GLfloat*, const GLfloat*, const GLint*);
  void (*begin_trim)(void*);
  void (*end_trim)(void*);
  void (*pwl)(void*, GLint, GLfloat*, GLint, GLenum);
};

template <class N>
N* as(void* p) {
  return static_cast<N*>(p);
}

const Glu kDebian = {
    [] { return static_cast<void*>(gluNewNurbsRenderer()); },
    [](void* n) { gluDeleteNurbsRenderer(as<GLUnurbs>(n)); },
    [](void* n, GLenum p, GLfloat v) { gluNurbsProperty(as<GLUnurbs>(n), p, v); },
    [](void* n, GLenum w, _GLUfuncptr f) { gluNurbsCallback(as<GLUnurbs>(n), w, f); },
    [](void* n) { gluBeginCurve(as<GLUnurbs>(n)); },
    [](void* n) { gluEndCurve(as<GLUnurbs>(n)); },
    [](void* n) { gluBeginSurface(as<GLUnurbs>(n)); },
    [](void* n) { gluEndSurface(as<GLUnurbs>(n)); },
    [](void* n, GLint kc, GLfloat* k, GLint s, GLfloat* c, GLint o, GLenum t) {
      gluNurbsCurve(as<GLUnurbs>(n), kc, k, s, c, o, t);
    },
    [](void* n, GLint sc, GLfloat* sk, GLint tc, GLfloat* tk, GLint ss, GLint ts, GLfloat* c, GLint so, GLint to,
       GLenum t) { gluNurbsSurface(as<GLUnurbs>(n), sc, sk, tc, tk, ss, ts, c, so, to, t); },
    [](void* n, const GLfloat* m, const GLfloat* p, const GLint* v) { gluLoadSamplingMatrices(as<GLUnurbs>(n), m, p, v); },
    [](void* n) { gluBeginTrim(as<GLUnurbs>(n)); },
    [](void* n) { gluEndTrim(as<GLUnurbs>(n)); },
    [](void* n, GLint c, GLfloat* p, GLint s, GLenum t) { gluPwlCurve(as<GLUnurbs>(n), c, p, s, t); },
};
const Glu kOurs = {
    [] { return static_cast<void*>(mgluNewNurbsRenderer()); },
    [](void* n) { mgluDeleteNurbsRenderer(as<MglNurbs>(n)); },
    [](void* n, GLenum p, GLfloat v) { mgluNurbsProperty(as<MglNurbs>(n), p, v); },
    [](void* n, GLenum w, _GLUfuncptr f) { mgluNurbsCallback(as<MglNurbs>(n), w, f); },
    [](void* n) { mgluBeginCurve(as<MglNurbs>(n)); },
    [](void* n) { mgluEndCurve(as<MglNurbs>(n)); },
    [](void* n) { mgluBeginSurface(as<MglNurbs>(n)); },
    [](void* n) { mgluEndSurface(as<MglNurbs>(n)); },
    [](void* n, GLint kc, GLfloat* k, GLint s, GLfloat* c, GLint o, GLenum t) {
      mgluNurbsCurve(as<MglNurbs>(n), kc, k, s, c, o, t);
    },
    [](void* n, GLint sc, GLfloat* sk, GLint tc, GLfloat* tk, GLint ss, GLint ts, GLfloat* c, GLint so, GLint to,
       GLenum t) { mgluNurbsSurface(as<MglNurbs>(n), sc, sk, tc, tk, ss, ts, c, so, to, t); },
    [](void* n, const GLfloat* m, const GLfloat* p, const GLint* v) {
      mgluLoadSamplingMatrices(as<MglNurbs>(n), m, p, v);
    },
    [](void* n) { mgluBeginTrim(as<MglNurbs>(n)); },
    [](void* n) { mgluEndTrim(as<MglNurbs>(n)); },
    [](void* n, GLint c, GLfloat* p, GLint s, GLenum t) { mgluPwlCurve(as<MglNurbs>(n), c, p, s, t); },
};

// The GL state both GLUs see: a perspective view of a 256x256 viewport.
void setup_view(Recording& r, float scale) {
  const float n = 1, f = 10, l = -0.5f, rt = 0.5f;
  float* p = r.projection;
  for (int i = 0; i < 16; ++i) p[i] = 0;
  p[0] = 2 * n / (rt - l);
  p[5] = 2 * n / (rt - l);
  p[10] = -(f + n) / (f - n);
  p[11] = -1;
  p[14] = -2 * f * n / (f - n);
  float* m = r.modelview;
  for (int i = 0; i < 16; ++i) m[i] = 0;
  m[0] = m[5] = m[10] = scale;
  m[15] = 1;
  m[12] = 0.1f, m[13] = -0.05f, m[14] = -3.0f;
  r.viewport[2] = r.viewport[3] = 256;
}

using Scene = std::function<void(const Glu&, void*)>;

std::vector<mgl::glu_test::Call> run(const Glu& glu, const Scene& scene, float scale) {
  Recording rec;
  setup_view(rec, scale);
  mgl::glu_test::record_into(&rec);
  void* n = glu.create();
  scene(glu, n);
  glu.destroy(n);
  mgl::glu_test::record_into(nullptr);
  return rec.calls;
}

std::size_t g_total_calls = 0;

void compare(const char* what, const Scene& scene, float scale = 1.0f) {
  const auto a = run(kDebian, scene, scale);
  const auto b = run(kOurs, scene, scale);
  std::string why;
  const std::size_t at = mgl::glu_test::first_difference(a, b, why);
  INFO(what << ": " << a.size() << " calls from libGLU, " << b.size() << " from miniGL's GLU; " << why);
  CHECK(a.size() > 3);  // something was drawn
  CHECK(at == a.size());
  g_total_calls += a.size();
}

// A planar cubic through six points over knots 0 0 0 0 1 2 3 3 3 3.
GLfloat kKnots[] = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
GLfloat kCtl[] = {-0.8f, -0.8f, 0, -0.4f, 0.6f, 0.2f, 0, -0.5f, 0.1f, 0.3f, 0.9f, -0.3f, 0.6f, -0.2f, 0, 0.9f, 0.7f, 0.4f};

void cubic(const Glu& g, void* n) {
  g.begin_curve(n);
  g.curve(n, 10, kKnots, 3, kCtl, 4, GL_MAP1_VERTEX_3);
  g.end_curve(n);
}

}  // namespace

TEST_CASE("nurbs curves: every GL call as libGLU's", "[glu][nurbs]") {
  g_total_calls = 0;
  compare("path length, default tolerance", cubic);
  compare("path length, tolerance 5", [](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_TOLERANCE, 5);
    cubic(g, n);
  });
  compare("path length, subdivided (tolerance 0.3, U_STEP 20)", [](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_TOLERANCE, 0.3f);
    g.property(n, GLU_U_STEP, 20);
    cubic(g, n);
  });
  compare("parametric error", [](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    g.property(n, GLU_SAMPLING_TOLERANCE, 0.5f);
    cubic(g, n);
  });
  compare("domain distance", [](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    g.property(n, GLU_U_STEP, 13);
    cubic(g, n);
  });
  compare("object path length", [](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_METHOD, GLU_OBJECT_PATH_LENGTH);
    g.property(n, GLU_U_STEP, 9);
    cubic(g, n);
  });
  compare("object parametric error", [](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_METHOD, GLU_OBJECT_PARAMETRIC_ERROR);
    cubic(g, n);
  });
  compare("close up (scale 4)", cubic, 4.0f);
  compare("sampling matrices loaded by hand", [](const Glu& g, void* n) {
    const GLfloat m[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1, 0, 0.5f, 0, -4, 1};
    const GLfloat p[16] = {1.5f, 0, 0, 0, 0, 1.5f, 0, 0, 0, 0, -1.2f, -1, 0, 0, -2.2f, 0};
    const GLint v[4] = {0, 0, 640, 480};
    g.property(n, GLU_AUTO_LOAD_MATRIX, 0);
    g.load(n, m, p, v);
    cubic(g, n);
  });
  compare("unclamped uniform quadratic and a lone gluNurbsCurve", [](const Glu& g, void* n) {
    GLfloat k[] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    g.curve(n, 9, k, 3, kCtl, 3, GL_MAP1_VERTEX_3);
  });
  compare("rational circle quarter arcs (GL_MAP1_VERTEX_4, double knots)", [](const Glu& g, void* n) {
    const float w = std::sqrt(0.5f);
    GLfloat k[] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    GLfloat c[] = {1, 0, 0, 1, w, w, 0, w, 0, 1, 0, 1, -w, w, 0, w, -1, 0, 0, 1,
                   -w, -w, 0, w, 0, -1, 0, 1, w, -w, 0, w, 1, 0, 0, 1};
    g.begin_curve(n);
    g.curve(n, 12, k, 4, c, 3, GL_MAP1_VERTEX_4);
    g.end_curve(n);
  });
  compare("colour, normal and texture curves beside the vertex curve", [](const Glu& g, void* n) {
    GLfloat col[24], nor[18];
    for (int i = 0; i < 24; ++i) col[i] = static_cast<float>(i % 5) / 4.0f;
    for (int i = 0; i < 18; ++i) nor[i] = static_cast<float>(i % 3) - 1.0f;
    GLfloat k2[] = {0, 0, 0, 1.5f, 3, 3, 3};  // other breakpoints: the segments split at 1.5 too
    GLfloat t2[] = {0, 0, 1, 0.5f, 0.2f, 1, 1, 1};
    g.begin_curve(n);
    g.curve(n, 10, kKnots, 4, col, 4, GL_MAP1_COLOR_4);
    g.curve(n, 10, kKnots, 3, kCtl, 4, GL_MAP1_VERTEX_3);
    g.curve(n, 10, kKnots, 3, nor, 4, GL_MAP1_NORMAL);
    g.curve(n, 7, k2, 2, t2, 3, GL_MAP1_TEXTURE_COORD_2);
    g.end_curve(n);
  });
  compare("culling, a curve partly outside", [](const Glu& g, void* n) {
    GLfloat c[18];
    for (int i = 0; i < 18; ++i) c[i] = kCtl[i] * (i % 3 == 0 ? 3.0f : 1.0f);
    g.property(n, GLU_CULLING, 1);
    g.begin_curve(n);
    g.curve(n, 10, kKnots, 3, c, 4, GL_MAP1_VERTEX_3);
    g.end_curve(n);
    g.begin_curve(n);  // wholly outside: maps loaded, nothing evaluated
    for (int i = 0; i < 18; i += 3) c[i] += 30;
    g.curve(n, 10, kKnots, 3, c, 4, GL_MAP1_VERTEX_3);
    g.end_curve(n);
  });
  compare("an invalid curve draws nothing, the next one does", [](const Glu& g, void* n) {
    GLfloat bad[] = {0, 0, 0, 0, 2, 1, 3, 3, 3, 3};
    g.begin_curve(n);
    g.curve(n, 10, bad, 3, kCtl, 4, GL_MAP1_VERTEX_3);
    g.end_curve(n);
    cubic(g, n);
  });
  WARN("curves: " << g_total_calls << " GL calls compared");
}

namespace {

GLfloat kSk[] = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
GLfloat kTk[] = {0, 0, 0, 0.5f, 1.5f, 1.5f, 2, 2, 2};  // quadratic in v, a double knot
GLfloat kBez[] = {0, 0, 0, 0, 1, 1, 1, 1};
GLfloat kSurf[6][6][4];

void fill_surf() {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      kSurf[i][j][0] = -0.9f + 0.35f * i;
      kSurf[i][j][1] = -0.8f + 0.3f * j;
      kSurf[i][j][2] = 0.1f * static_cast<float>((i * 3 + j * 5) % 7) - 0.3f;
      kSurf[i][j][3] = 1.0f + 0.1f * static_cast<float>((i + j) % 3);
    }
}

void surface(const Glu& g, void* n, GLenum type = GL_MAP2_VERTEX_3) {
  fill_surf();
  g.begin_surface(n);
  g.surface(n, 10, kSk, 9, kTk, 6 * 4, 4, &kSurf[0][0][0], 4, 3, type);
  g.end_surface(n);
}

void bezier_patch(const Glu& g, void* n) {
  fill_surf();
  g.begin_surface(n);
  g.surface(n, 8, kBez, 8, kBez, 6 * 4, 4, &kSurf[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  g.end_surface(n);
}

void domain_distance(const Glu& g, void* n) {
  g.property(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
  g.property(n, GLU_U_STEP, 4.5f);
  g.property(n, GLU_V_STEP, 3);
}

// The vertex map among texture-coordinate, normal and colour maps (given around it, so
// that libGLU's map order matters); `tk_tex` gives the texture map its own v knots.
void surface_with_maps(const Glu& g, void* n, bool linear_tex) {
  fill_surf();
  static GLfloat other[6][6][4];
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 4; ++k) other[i][j][k] = static_cast<float>((i * 7 + j * 3 + k) % 10) / 9.0f;
  static GLfloat tk2[] = {0, 0, 1, 2, 2};  // linear texture coordinates: other breakpoints
  g.begin_surface(n);
  if (linear_tex)
    g.surface(n, 10, kSk, 5, tk2, 6 * 4, 4, &other[0][0][0], 4, 2, GL_MAP2_TEXTURE_COORD_2);
  else
    g.surface(n, 10, kSk, 9, kTk, 6 * 4, 4, &other[0][0][0], 4, 3, GL_MAP2_TEXTURE_COORD_2);
  g.surface(n, 10, kSk, 9, kTk, 6 * 4, 4, &other[0][0][0], 4, 3, GL_MAP2_NORMAL);
  g.surface(n, 10, kSk, 9, kTk, 6 * 4, 4, &kSurf[0][0][0], 4, 3, GL_MAP2_VERTEX_3);
  g.surface(n, 10, kSk, 9, kTk, 6 * 4, 4, &other[0][0][0], 4, 3, GL_MAP2_COLOR_4);
  g.end_surface(n);
}

// The trimmed wave of demos/trimmed_surface.h (3x2 patches over [0, 3]^2): its
// border, the hole and the island in it; `hole` false leaves the border alone.
void trimmed_surface(const Glu& g, void* n, bool hole = true) {
  static MglTrimmedWave w;
  mgl_trimmed_wave(&w);
  g.begin_surface(n);
  g.surface(n, 10, w.s_knots, 9, w.t_knots, 5 * 3, 3, &w.ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  g.begin_trim(n);
  g.pwl(n, 5, &w.border[0][0], 2, GLU_MAP1_TRIM_2);
  g.end_trim(n);
  if (hole) {
    g.begin_trim(n);
    g.curve(n, 8, w.arc_knots, 2, &w.arc[0][0], 4, GLU_MAP1_TRIM_2);
    g.pwl(n, 3, &w.back[0][0], 2, GLU_MAP1_TRIM_2);
    g.end_trim(n);
    g.begin_trim(n);
    g.pwl(n, 4, &w.island[0][0], 2, GLU_MAP1_TRIM_2);
    g.end_trim(n);
  }
  g.end_surface(n);
}

}  // namespace

TEST_CASE("nurbs surfaces: every GL call as libGLU's where libGLU uses the evaluator mesh", "[glu][nurbs]") {
  g_total_calls = 0;
  const auto domain = domain_distance;
  compare("domain distance, 3x3 patches", [&](const Glu& g, void* n) {
    domain(g, n);
    surface(g, n);
  });
  compare("domain distance, rational (GL_MAP2_VERTEX_4)", [&](const Glu& g, void* n) {
    domain(g, n);
    surface(g, n, GL_MAP2_VERTEX_4);
  });
  compare("domain distance, GLU_OUTLINE_POLYGON", [&](const Glu& g, void* n) {
    domain(g, n);
    g.property(n, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON);
    surface(g, n);
  });
  compare("domain distance chosen once, then path length (libGLU keeps the shortcut)", [&](const Glu& g, void* n) {
    domain(g, n);
    g.property(n, GLU_SAMPLING_METHOD, GLU_PATH_LENGTH);
    surface(g, n);
  });
  compare("normal, colour and texture maps with the vertex map", [&](const Glu& g, void* n) {
    domain(g, n);
    surface_with_maps(g, n, true);
  });
  compare("path length, filled: libGLU's border fans and inner grid, 3x3 patches", [&](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_TOLERANCE, 20);
    surface(g, n);
  }, 2.0f);
  compare("path length, GLU_OUTLINE_POLYGON, one Bezier patch", [&](const Glu& g, void* n) {
    g.property(n, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON);
    bezier_patch(g, n);
  }, 3.0f);
  compare("parametric error, filled, one Bezier patch", [&](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    bezier_patch(g, n);
  }, 3.0f);
  compare("GLU_OUTLINE_PATCH of one Bezier patch, path length", [&](const Glu& g, void* n) {
    g.property(n, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    bezier_patch(g, n);
  }, 3.0f);
  compare("trimmed by the domain's border alone: each patch libGLU's rectangle, the trim's own side points",
          [&](const Glu& g, void* n) {
            g.property(n, GLU_SAMPLING_TOLERANCE, 20);
            trimmed_surface(g, n, false);
          });
  compare("GLU_OUTLINE_PATCH of one Bezier patch, parametric error", [&](const Glu& g, void* n) {
    g.property(n, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    g.property(n, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    g.property(n, GLU_PARAMETRIC_TOLERANCE, 0.05f);
    bezier_patch(g, n);
  }, 3.0f);
  WARN("surfaces: " << g_total_calls << " GL calls compared");
}

namespace {

// Each glMapGrid2d's arguments (their bits) that a scene makes under each GLU, and how
// many of libGLU's grids miniGL's GLU lays too.
struct Grids {
  std::vector<std::vector<std::uint64_t>> debian, ours;
  std::size_t same = 0;
  std::string note;
};
Grids map_grids(const Scene& scene) {
  Grids out;
  for (auto [glu, grids] : {std::pair{&kDebian, &out.debian}, std::pair{&kOurs, &out.ours}})
    for (const auto& c : run(*glu, scene, 1.0f))
      if (std::string(c.name) == "MapGrid2d") grids->push_back(c.args);
  for (const auto& g : out.debian) out.same += std::find(out.ours.begin(), out.ours.end(), g) != out.ours.end();
  out.note = std::to_string(out.debian.size()) + " grids from libGLU, " + std::to_string(out.ours.size()) +
             " from miniGL's GLU, " + std::to_string(out.same) + " of libGLU's among them";
  return out;
}

// Each patch's primitives (from its glMap2f on: each glBegin .. glEnd with its
// glEvalCoord2f points, each glMapGrid2d and glEvalMesh2, their arguments' bits) under
// each GLU, sorted within the patch.
using Prim = std::vector<std::uint64_t>;
struct Prims {
  std::vector<std::vector<Prim>> debian, ours;
  std::size_t count = 0;  // libGLU's primitives
  std::string note;
};
std::vector<std::vector<Prim>> primitives(const std::vector<mgl::glu_test::Call>& calls) {
  std::vector<std::vector<Prim>> out;
  Prim cur;
  bool open = false;
  for (const auto& c : calls) {
    const std::string name = c.name;
    if (name == "Map2f") out.emplace_back();
    if (out.empty()) continue;
    if (name == "Begin") open = true, cur = c.args;
    if (name == "EvalCoord2f" && open) cur.insert(cur.end(), c.args.begin(), c.args.end());
    if (name == "End") open = false, out.back().push_back(cur);
    if (name == "MapGrid2d" || name == "EvalMesh2") {
      Prim p = c.args;
      p.push_back(name.size());
      out.back().push_back(p);
    }
  }
  for (auto& p : out) std::sort(p.begin(), p.end());
  return out;
}
Prims patch_prims(const Scene& scene) {
  Prims p;
  p.debian = primitives(run(kDebian, scene, 1.0f));
  p.ours = primitives(run(kOurs, scene, 1.0f));
  std::size_t same = 0, common = 0;
  for (std::size_t i = 0; i < p.debian.size() && i < p.ours.size(); ++i) {
    p.count += p.debian[i].size();
    same += p.debian[i] == p.ours[i];
    std::vector<Prim> both;
    std::set_intersection(p.debian[i].begin(), p.debian[i].end(), p.ours[i].begin(), p.ours[i].end(),
                          std::back_inserter(both));
    common += both.size();
  }
  p.note = std::to_string(p.debian.size()) + " patches from libGLU (" + std::to_string(p.count) + " primitives), " +
           std::to_string(p.ours.size()) + " from miniGL's GLU, " + std::to_string(same) + " of them equal, " +
           std::to_string(common) + " of libGLU's primitives among miniGL's";
  return p;
}

}  // namespace

// The filled trimmed wave: libGLU splits each crossed patch in u where the region is
// not monotone in v and slices each connected piece with a grid over its own bounding
// box; every grid it lays (each glMapGrid2d, its arguments' bits) must be miniGL's
// (the triangles: the next test). Before the pieces miniGL laid 6 grids, 4 of them
// libGLU's.
TEST_CASE("nurbs trimmed surfaces filled: every grid libGLU lays", "[glu][nurbs]") {
  const Grids grids = map_grids([](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_TOLERANCE, 20);
    trimmed_surface(g, n);
  });
  INFO(grids.note);
  CHECK(grids.debian.size() == 10);
  CHECK(grids.debian == grids.ours);
}

// The filled trimmed wave's triangles: each patch's primitives (each glBegin .. glEnd with
// its glEvalCoord2f points, each glMapGrid2d and glEvalMesh2) those of libGLU, bit for
// bit: its pieces, sampleMonoPoly's fans between each grid and the piece's border, the
// inner cells row by row, and the zero-area loops its split leaves (drawn first; their
// order among themselves is not libGLU's, so each patch's primitives are compared
// sorted). At three tolerances, which lay other grids and pieces; at 10 the island's
// left side is crossed by two splits, the later one's crossing on the part the first
// left (libGLU's vertex there one ulp off the whole edge's: 101 primitives differed).
TEST_CASE("nurbs trimmed surfaces filled: every triangle libGLU draws", "[glu][nurbs]") {
  for (float tolerance : {10.0f, 20.0f, 25.0f}) {
    const Prims p = patch_prims([&](const Glu& g, void* n) {
      g.property(n, GLU_SAMPLING_TOLERANCE, tolerance);
      trimmed_surface(g, n);
    });
    INFO("tolerance " << tolerance << ": " << p.note);
    CHECK(p.debian.size() == 6);
    CHECK(p.count > 900);
    CHECK(p.debian == p.ours);
  }
}

namespace {

// The trimmed wave's domain [0, 3]^2 trimmed to a rectangle whose bottom side is a
// zigzag of m teeth from v = 0.3 to 1.2 and back (its last point 2.89999986, a float
// step left of the right side's 2.9000001: libGLU's rectangle test allows it).
Scene zigzag(int m, float tolerance) {
  return [m, tolerance](const Glu& g, void* n) {
    std::vector<GLfloat> loop;
    for (int i = 0; i <= m; ++i) loop.push_back(0.1f + 2.8f * float(i) / float(m)), loop.push_back(i % 2 ? 1.2f : 0.3f);
    for (float v : {2.9f, 2.9f, 0.1f, 2.9f, 0.1f, 0.3f}) loop.push_back(v);
    static MglTrimmedWave w;
    mgl_trimmed_wave(&w);
    g.property(n, GLU_SAMPLING_TOLERANCE, tolerance);
    g.begin_surface(n);
    g.surface(n, 10, w.s_knots, 9, w.t_knots, 5 * 3, 3, &w.ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    g.begin_trim(n);
    g.pwl(n, GLint(loop.size() / 2), loop.data(), 2, GLU_MAP1_TRIM_2);
    g.end_trim(n);
    g.end_surface(n);
  };
}

}  // namespace

// A trim of 100 teeth along the bottom patches: libGLU splits them into a piece a
// tooth, with grids where a piece is two steps wide, its split lines sampled at the
// v step, and lays the top patches' rectangles by triangulateRectGen. Every one of its
// 35 grids is miniGL's bit for bit (32 before the rectangles' arcs were libGLU's; 6
// before the pieces, none of them libGLU's).
TEST_CASE("nurbs trimmed surfaces filled: a zigzag trim's pieces and grids as libGLU's", "[glu][nurbs]") {
  const Grids grids = map_grids(zigzag(100, 20));
  INFO(grids.note);
  CHECK(grids.debian.size() == 35);
  CHECK(grids.debian == grids.ours);
}

// Zigzags of 30 and 100 teeth: every primitive of every patch libGLU's (before its
// rectangles were libGLU's and its pieces' loops met a split line's vertex once, 1,570
// of libGLU's 1,671 at 30 teeth and tolerance 20, 3,155 of 3,340 at 10, 2,560 of 2,699
// at 100 teeth and 20).
TEST_CASE("nurbs trimmed surfaces filled: a zigzag trim's triangles as libGLU's", "[glu][nurbs]") {
  for (auto [teeth, tolerance] : {std::pair{30, 10.0f}, std::pair{30, 20.0f}, std::pair{100, 20.0f}}) {
    const Prims p = patch_prims(zigzag(teeth, tolerance));
    INFO(teeth << " teeth, tolerance " << tolerance << ": " << p.note);
    CHECK(p.debian.size() == 6);
    CHECK(p.count > 1600);
    CHECK(p.debian == p.ours);
  }
}

namespace {

// bench/'s nurbs_trimmed: the trimmed wave at tolerance 10 under its view (a frustum of
// the viewport's aspect, the wave 3 units away and tilted back 55 degrees).
std::vector<mgl::glu_test::Call> bench_view_run(const Glu& glu, int w, int h) {
  Recording rec;
  const float aspect = static_cast<float>(static_cast<double>(w) / h);
  const float l = -0.5f * aspect, r = 0.5f * aspect, near = 1, far = 10;
  float* p = rec.projection;
  for (int i = 0; i < 16; ++i) p[i] = 0;
  p[0] = 2 * near / (r - l), p[5] = 2 * near, p[8] = (r + l) / (r - l);
  p[10] = -(far + near) / (far - near), p[11] = -1, p[14] = -2 * far * near / (far - near);
  float* m = rec.modelview;
  const float a = -55.0f * 3.14159265f / 180.0f;
  for (int i = 0; i < 16; ++i) m[i] = 0;
  m[0] = m[15] = 1, m[5] = m[10] = std::cos(a), m[6] = std::sin(a), m[9] = -std::sin(a), m[14] = -3;
  rec.viewport[2] = w, rec.viewport[3] = h;
  mgl::glu_test::record_into(&rec);
  void* n = glu.create();
  glu.property(n, GLU_SAMPLING_TOLERANCE, 10);
  trimmed_surface(glu, n);
  glu.destroy(n);
  mgl::glu_test::record_into(nullptr);
  return rec.calls;
}

}  // namespace

// libGLU subdivides a patch for sampling while its u step is below range / GLU_U_STEP
// and then alternately in v and u (Patchlist::needsSamplingSubdivision ORs the u flag
// into both directions); the cuts between the halves carry points at the side step of
// the half below each split, and each split leaves zero-area loops where it crosses an
// edge of the part's border. Under bench/'s view every patch of the wave is libGLU's,
// primitive for primitive, at 512x512 (every patch subdivided; before: 3,112 of
// libGLU's 5,591 primitives, 4,393 with the halving alone) and at 800x600.
TEST_CASE("nurbs trimmed surfaces filled: patches subdivided for sampling as libGLU's", "[glu][nurbs]") {
  for (auto [w, h] : {std::pair{512, 512}, std::pair{800, 600}}) {
    const auto a = primitives(bench_view_run(kDebian, w, h)), b = primitives(bench_view_run(kOurs, w, h));
    std::size_t count = 0, same = 0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) count += a[i].size(), same += a[i] == b[i];
    INFO(w << "x" << h << ": " << a.size() << " patches from libGLU (" << count << " primitives), " << b.size()
           << " from miniGL's GLU, " << same << " of them equal");
    CHECK(a.size() == 6);
    CHECK(count > 5000);
    const bool equal = a == b;  // (not expanded: tens of thousands of values)
    CHECK(equal);
  }
}

TEST_CASE("nurbs surfaces: culled wholly outside, nothing reaches GL but the matrix queries", "[glu][nurbs]") {
  auto scene = [](const Glu& g, void* n) {
    fill_surf();
    for (auto& row : kSurf)
      for (auto& pt : row) pt[0] += 50;
    g.property(n, GLU_CULLING, 1);
    g.property(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    g.begin_surface(n);
    g.surface(n, 10, kSk, 9, kTk, 6 * 4, 4, &kSurf[0][0][0], 4, 3, GL_MAP2_VERTEX_3);
    g.end_surface(n);
  };
  const auto a = run(kDebian, scene, 1.0f);
  const auto b = run(kOurs, scene, 1.0f);
  CHECK(a.empty());
  CHECK(b.empty());
}

namespace {

// GLU_NURBS_TESSELLATOR mode: what each GLU reports through the callbacks.
std::vector<double>* g_tess = nullptr;
void push(double tag, const GLfloat* v, int n) {
  g_tess->push_back(tag);
  for (int i = 0; i < n; ++i) g_tess->push_back(v[i]);
}
void GLAPIENTRY t_begin(GLenum t) { g_tess->push_back(1000 + t); }
void GLAPIENTRY t_vertex(const GLfloat* v) { push(-1, v, 3); }
void GLAPIENTRY t_normal(const GLfloat* v) { push(-2, v, 3); }
void GLAPIENTRY t_color(const GLfloat* v) { push(-3, v, 4); }
void GLAPIENTRY t_tex(const GLfloat* v) { push(-4, v, 2); }
void GLAPIENTRY t_end() { g_tess->push_back(-5); }
void GLAPIENTRY t_begin_d(GLenum t, void* d) { g_tess->push_back(2000 + t + (d == &g_tess ? 1 : 0)); }
void GLAPIENTRY t_vertex_d(const GLfloat* v, void* d) { push(d == &g_tess ? -11 : -12, v, 3); }
void GLAPIENTRY t_end_d(void* d) { g_tess->push_back(d == &g_tess ? -15 : -16); }

extern "C" void mgluNurbsCallbackData(MglNurbs*, GLvoid*);

std::vector<double> tess_run(const Glu& g, bool data_callbacks, const Scene& scene, std::size_t& gl_calls) {
  std::vector<double> log;
  g_tess = &log;
  Recording rec;
  setup_view(rec, 1.0f);
  mgl::glu_test::record_into(&rec);
  void* n = g.create();
  g.property(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
  if (data_callbacks) {
    g.callback(n, GLU_NURBS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(&t_begin_d));
    g.callback(n, GLU_NURBS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(&t_vertex_d));
    g.callback(n, GLU_NURBS_END_DATA, reinterpret_cast<_GLUfuncptr>(&t_end_d));
    g.callback(n, GLU_NURBS_VERTEX, reinterpret_cast<_GLUfuncptr>(&t_vertex));  // the _DATA form wins
    if (&g == &kDebian)
      gluNurbsCallbackData(as<GLUnurbs>(n), &g_tess);
    else
      mgluNurbsCallbackData(as<MglNurbs>(n), &g_tess);
  } else {
    g.callback(n, GLU_NURBS_BEGIN, reinterpret_cast<_GLUfuncptr>(&t_begin));
    g.callback(n, GLU_NURBS_VERTEX, reinterpret_cast<_GLUfuncptr>(&t_vertex));
    g.callback(n, GLU_NURBS_NORMAL, reinterpret_cast<_GLUfuncptr>(&t_normal));
    g.callback(n, GLU_NURBS_COLOR, reinterpret_cast<_GLUfuncptr>(&t_color));
    g.callback(n, GLU_NURBS_TEXTURE_COORD, reinterpret_cast<_GLUfuncptr>(&t_tex));
    g.callback(n, GLU_NURBS_END, reinterpret_cast<_GLUfuncptr>(&t_end));
  }
  scene(g, n);
  g.destroy(n);
  mgl::glu_test::record_into(nullptr);
  g_tess = nullptr;
  gl_calls = rec.calls.size();
  return log;
}

void compare_tess(const char* what, bool data_callbacks, const Scene& scene) {
  std::size_t ca = 0, cb = 0;
  const auto a = tess_run(kDebian, data_callbacks, scene, ca);
  const auto b = tess_run(kOurs, data_callbacks, scene, cb);
  std::size_t first = 0;
  while (first < a.size() && first < b.size() && a[first] == b[first]) ++first;
  INFO(what << ": " << a.size() << " values from libGLU, " << b.size() << " from miniGL's GLU, first difference at "
            << first);
  CHECK(a.size() > 10);
  CHECK(a == b);
  CHECK(ca == cb);  // the GL calls libGLU still makes (glEnable of each map)
}

}  // namespace

TEST_CASE("nurbs GLU_NURBS_TESSELLATOR curves: every callback value as libGLU's", "[glu][nurbs]") {
  compare_tess("cubic, plain callbacks", false, cubic);
  compare_tess("cubic, _DATA callbacks and callback data", true, cubic);
  compare_tess("with colour, normal and texture curves", false, [](const Glu& g, void* n) {
    GLfloat col[24], nor[18], tex[12];
    for (int i = 0; i < 24; ++i) col[i] = static_cast<float>(i % 5) / 4.0f;
    for (int i = 0; i < 18; ++i) nor[i] = static_cast<float>(i % 3) - 1.0f;
    for (int i = 0; i < 12; ++i) tex[i] = static_cast<float>(i) / 11.0f;
    g.property(n, GLU_SAMPLING_TOLERANCE, 4);
    g.begin_curve(n);
    g.curve(n, 10, kKnots, 2, tex, 4, GL_MAP1_TEXTURE_COORD_2);
    g.curve(n, 10, kKnots, 4, col, 4, GL_MAP1_COLOR_4);
    g.curve(n, 10, kKnots, 3, kCtl, 4, GL_MAP1_VERTEX_3);
    g.curve(n, 10, kKnots, 3, nor, 4, GL_MAP1_NORMAL);
    g.end_curve(n);
  });
}

TEST_CASE("nurbs GLU_NURBS_TESSELLATOR surfaces: every callback value as libGLU's", "[glu][nurbs]") {
  const auto domain = domain_distance;
  compare_tess("domain distance, normals from the derivatives", false, [&](const Glu& g, void* n) {
    domain(g, n);
    surface(g, n);
  });
  compare_tess("domain distance, rational, _DATA callbacks (no normal callback)", true, [&](const Glu& g, void* n) {
    domain(g, n);
    surface(g, n, GL_MAP2_VERTEX_4);
  });
  compare_tess("more v steps than u steps: strips along v", false, [&](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    g.property(n, GLU_U_STEP, 2);
    g.property(n, GLU_V_STEP, 7);
    surface(g, n, GL_MAP2_VERTEX_4);
  });
  compare_tess("normal, colour and texture maps", false, [&](const Glu& g, void* n) {
    domain(g, n);
    surface_with_maps(g, n, false);
  });
  compare_tess("path length: libGLU's border fans and inner grid, 3x3 patches", false, [&](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_TOLERANCE, 20);
    surface(g, n);
  });
  compare_tess("GLU_OUTLINE_PATCH of one Bezier patch", false, [&](const Glu& g, void* n) {
    g.property(n, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    bezier_patch(g, n);
  });
}

namespace {

// What a callback log covers: the area of its triangles (fans, strips, quad strips and
// triangle lists, in object space) and the length of its line strips; with the counts
// of vertices and of the other attributes reported with them.
struct Coverage {
  double area = 0, flat = 0, length = 0, flat_length = 0;
  std::size_t vertices = 0, normals = 0, primitives = 0;
};

Coverage coverage_of(const std::vector<double>& log) {
  Coverage c;
  std::vector<std::array<double, 3>> prim;
  GLenum type = 0;
  auto tri = [&](const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& d) {
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2], z = u[0] * v[1] - u[1] * v[0];
    c.area += 0.5 * std::sqrt(x * x + y * y + z * z);
    c.flat += 0.5 * std::fabs(z);
  };
  auto close = [&] {
    const std::size_t n = prim.size();
    if (type == GL_TRIANGLES)
      for (std::size_t i = 0; i + 2 < n; i += 3) tri(prim[i], prim[i + 1], prim[i + 2]);
    if (type == GL_TRIANGLE_FAN)
      for (std::size_t i = 1; i + 1 < n; ++i) tri(prim[0], prim[i], prim[i + 1]);
    if (type == GL_TRIANGLE_STRIP)
      for (std::size_t i = 0; i + 2 < n; ++i) tri(prim[i], prim[i + 1], prim[i + 2]);
    if (type == GL_QUAD_STRIP)
      for (std::size_t i = 0; i + 3 < n; i += 2) tri(prim[i], prim[i + 1], prim[i + 3]), tri(prim[i], prim[i + 3], prim[i + 2]);
    if (type == GL_LINE_STRIP)
      for (std::size_t i = 0; i + 1 < n; ++i)
        c.length += std::hypot(prim[i + 1][0] - prim[i][0], prim[i + 1][1] - prim[i][1], prim[i + 1][2] - prim[i][2]),
            c.flat_length += std::hypot(prim[i + 1][0] - prim[i][0], prim[i + 1][1] - prim[i][1]);
    prim.clear();
  };
  for (std::size_t i = 0; i < log.size();) {
    const double tag = log[i++];
    if (tag >= 1000) {
      // t_begin_d adds 1 for the right callback data, which tess_run always sets.
      type = static_cast<GLenum>(tag >= 2000 ? tag - 2001 : tag - 1000);
      ++c.primitives;
    } else if (tag == -1 || tag == -11 || tag == -12) {
      prim.push_back({log[i], log[i + 1], log[i + 2]});
      ++c.vertices;
      i += 3;
    } else if (tag == -2) {
      ++c.normals;
      i += 3;
    } else if (tag == -3) {
      i += 4;
    } else if (tag == -4) {
      i += 2;
    } else {
      close();
    }
  }
  return c;
}

// The line segments of a callback log's line strips (end points in space to 1e-4, in
// the strip's direction), sorted. To 1e-4: where a segment lies on the cut between two
// patches, GLUs evaluate its points with one patch's map or the other's, a bit apart.
std::vector<std::array<double, 6>> segments_of(const std::vector<double>& log) {
  std::vector<std::array<double, 6>> s;
  std::vector<std::array<double, 3>> strip;
  auto q = [](double v) { return std::round(v * 1e4); };
  GLenum type = 0;
  for (std::size_t i = 0; i < log.size();) {
    const double tag = log[i++];
    if (tag >= 1000) {
      type = static_cast<GLenum>(tag >= 2000 ? tag - 2001 : tag - 1000);
    } else if (tag == -1 || tag == -11 || tag == -12) {
      strip.push_back({log[i], log[i + 1], log[i + 2]});
      i += 3;
    } else if (tag == -2) {
      i += 3;
    } else if (tag == -3) {
      i += 4;
    } else if (tag == -4) {
      i += 2;
    } else {
      if (type == GL_LINE_STRIP)
        for (std::size_t k = 0; k + 1 < strip.size(); ++k)
          s.push_back({q(strip[k][0]), q(strip[k][1]), q(strip[k][2]), q(strip[k + 1][0]), q(strip[k + 1][1]),
                       q(strip[k + 1][2])});
      strip.clear();
    }
  }
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace

// libGLU tessellates a trimmed domain its own way (docs/glu.md), so these compare what
// the callbacks cover rather than value for value: the area of the triangles projected
// on the xy plane (the surface's x and y grow with u and v, so this is the region's
// area: 11.175 against libGLU's 11.169; in space the areas differ by the triangles),
// and the outline's length in that plane.
TEST_CASE("nurbs GLU_NURBS_TESSELLATOR trimmed surfaces: the region libGLU reports", "[glu][nurbs]") {
  auto fill = [](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_TOLERANCE, 20);
    trimmed_surface(g, n);
  };
  for (bool data : {false, true}) {
    std::size_t ca = 0, cb = 0;
    const Coverage a = coverage_of(tess_run(kDebian, data, fill, ca));
    const Coverage b = coverage_of(tess_run(kOurs, data, fill, cb));
    INFO((data ? "_DATA callbacks" : "plain callbacks") << ": region " << a.flat << " from libGLU, " << b.flat
                                                        << " from miniGL's GLU; " << a.vertices << " and " << b.vertices
                                                        << " vertices");
    CHECK(a.flat > 1);
    CHECK(std::fabs(a.flat - b.flat) <= 0.005 * a.flat);
    // The density: vertex counts within a factor of two.
    CHECK(b.vertices > a.vertices / 2);
    CHECK(b.vertices < a.vertices * 2);
    // A normal with each vertex (from the derivatives) where the callback is set.
    CHECK(a.normals == (data ? 0 : a.vertices));
    CHECK(b.normals == (data ? 0 : b.vertices));
  }
  // Without the hole the region is larger by far more than the tolerance above.
  std::size_t c0 = 0, c1 = 0;
  const Coverage holed = coverage_of(tess_run(kOurs, false, fill, c0));
  const Coverage whole = coverage_of(tess_run(kOurs, false, [](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_TOLERANCE, 20);
    trimmed_surface(g, n, false);
  }, c1));
  CHECK(whole.flat > holed.flat * 1.1);
  // GLU_OUTLINE_PATCH: the trimming curves and the cuts between patches inside the
  // region, every line segment libGLU's (its end points' values, its direction),
  // though libGLU breaks its strips at more places (where its monotone splitting cuts
  // the loops). Found here: the island's edge along the cut between two patches was
  // drawn by both patches and again as a piece of the cut (4.0 % more length).
  auto outline = [](const Glu& g, void* n) {
    g.property(n, GLU_SAMPLING_TOLERANCE, 20);
    g.property(n, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    trimmed_surface(g, n);
  };
  std::size_t ca = 0, cb = 0;
  const auto la = tess_run(kDebian, false, outline, ca), lb = tess_run(kOurs, false, outline, cb);
  const Coverage a = coverage_of(la), b = coverage_of(lb);
  const auto sa = segments_of(la), sb = segments_of(lb);
  std::size_t first = 0;
  while (first < sa.size() && first < sb.size() && sa[first] == sb[first]) ++first;
  INFO("outline " << a.flat_length << " long from libGLU, " << b.flat_length << " from miniGL's GLU; " << sa.size()
                  << " and " << sb.size() << " segments, the sorted lists equal up to " << first);
  CHECK(a.flat_length > 10);
  CHECK(sa.size() > 300);
  CHECK(sa == sb);
  CHECK(b.area == 0);
}

TEST_CASE("nurbs: NaN, infinite and huge input never crashes or hangs miniGL's GLU", "[glu][nurbs]") {
  // Not compared: libGLU's result is undefined here (it loops or reads past arrays).
  const float nan = std::nanf(""), inf = INFINITY;
  std::size_t calls = 0;
  for (int variant = 0; variant < 8; ++variant) {
    const auto rec = run(kOurs, [&](const Glu& g, void* n) {
      GLfloat k[] = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
      GLfloat c[18];
      for (int i = 0; i < 18; ++i) c[i] = kCtl[i];
      if (variant == 0) k[4] = nan;
      if (variant == 1) c[4] = nan;
      if (variant == 2) c[7] = inf;
      if (variant == 3) c[1] = 1e30f, c[2] = -1e30f;
      if (variant == 4) k[5] = inf, k[6] = inf, k[7] = inf, k[8] = inf, k[9] = inf;
      if (variant == 5) g.property(n, GLU_SAMPLING_TOLERANCE, 1e-30f);
      if (variant == 6) g.property(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
      if (variant == 7) g.property(n, GLU_CULLING, 1), c[3] = nan;
      g.begin_curve(n);
      g.curve(n, 10, k, 3, c, 4, GL_MAP1_VERTEX_3);
      g.end_curve(n);
      fill_surf();
      if (variant == 1) kSurf[2][3][1] = nan;
      if (variant == 2) kSurf[1][1][2] = inf;
      if (variant == 3) kSurf[4][4][0] = 1e30f;
      GLfloat sk[10];
      for (int i = 0; i < 10; ++i) sk[i] = kSk[i];
      if (variant == 0) sk[5] = nan;
      g.begin_surface(n);
      g.surface(n, 10, sk, 9, kTk, 6 * 4, 4, &kSurf[0][0][0], 4, 3, GL_MAP2_VERTEX_4);
      // A trimming loop with a NaN point, and one of huge coordinates.
      GLfloat loop[5][2] = {{0, 0}, {3, 0}, {3, nan}, {0, 2}, {0, 0}};
      GLfloat big[4][2] = {{-1e30f, -1e30f}, {1e30f, -1e30f}, {0, 1e30f}, {-1e30f, -1e30f}};
      mgluBeginTrim(as<MglNurbs>(n));
      mgluPwlCurve(as<MglNurbs>(n), 5, &loop[0][0], 2, GLU_MAP1_TRIM_2);
      mgluEndTrim(as<MglNurbs>(n));
      mgluBeginTrim(as<MglNurbs>(n));
      mgluPwlCurve(as<MglNurbs>(n), 4, &big[0][0], 2, GLU_MAP1_TRIM_2);
      mgluEndTrim(as<MglNurbs>(n));
      g.end_surface(n);
    }, 1.0f);
    calls += rec.size();
  }
  CHECK(calls > 0);
}

namespace {

std::vector<GLenum>* g_errors = nullptr;
void GLAPIENTRY on_error(GLenum e) { g_errors->push_back(e); }

// The NURBS errors one GLU reports for a scene (its GL calls are not compared).
std::vector<GLenum> errors_of(const Glu& glu, const Scene& scene) {
  std::vector<GLenum> errors;
  g_errors = &errors;
  Recording rec;
  setup_view(rec, 1.0f);
  mgl::glu_test::record_into(&rec);
  void* n = glu.create();
  glu.callback(n, GLU_NURBS_ERROR, reinterpret_cast<_GLUfuncptr>(&on_error));
  scene(glu, n);
  glu.destroy(n);
  mgl::glu_test::record_into(nullptr);
  g_errors = nullptr;
  return errors;
}

std::string error_list(const std::vector<GLenum>& e) {
  std::string s;
  for (GLenum v : e) s += std::to_string(v - GLU_NURBS_ERROR1 + 1) + " ";
  return s;
}

// A curve and surfaces over `knots` (the other direction order 3). The curve once
// alone and once inside gluBeginCurve/gluEndCurve, where a rejected knot vector leaves
// the curve with no map and libGLU reports error 9 at gluEndCurve as well.
void knot_scene(const Glu& g, void* n, GLfloat* knots, GLint count, GLint order) {
  GLfloat ctl[12 * 12 * 3];
  for (int i = 0; i < 12 * 12 * 3; ++i) ctl[i] = float((i * 7) % 5) * 0.3f - 0.6f;
  g.curve(n, count, knots, 3, ctl, order, GL_MAP1_VERTEX_3);
  g.begin_curve(n);
  g.curve(n, count, knots, 3, ctl, order, GL_MAP1_VERTEX_3);
  g.end_curve(n);
  GLfloat tk[6] = {0, 0, 0, 1, 1, 1};
  g.begin_surface(n);
  g.surface(n, count, knots, 6, tk, 3 * 3, 3, ctl, order, 3, GL_MAP2_VERTEX_3);
  g.end_surface(n);
  g.begin_surface(n);
  g.surface(n, 6, tk, count, knots, 3, 3 * 3, ctl, 3, order, GL_MAP2_VERTEX_3);
  g.end_surface(n);
}

}  // namespace

// Found in review: the last pair of knots was never counted towards a multiplicity and
// knots were compared with ==, where libGLU's Knotvector::validate counts every pair and
// takes knots within 1e-5 as one; the vectors it let through overran insert_knots.
TEST_CASE("nurbs: knot vectors libGLU rejects, rejected as libGLU does", "[glu][nurbs]") {
  struct Case {
    const char* what;
    std::vector<GLfloat> knots;
    GLint order;
  };
  const Case cases[] = {
      {"order 3, last knot 4 times", {0, 0, 0, 1, 2, 2, 2, 2}, 3},
      {"order 3, last knot 4 times within 1e-5", {0, 0, 0, 1, 2, 2.000002f, 2.000004f, 2.000006f}, 3},
      {"order 3, first knot 4 times", {0, 0, 0, 0, 1, 2, 2, 2}, 3},
      {"order 2, inner knot 3 times within 1e-5", {0, 0, 1, 1.000003f, 1.000006f, 2, 2}, 2},
      {"order 2, a valid range under 1e-5 wide", {0, 0, 0.000004f, 0.000004f}, 2},
      {"order 3, valid: knots 2e-5 apart", {0, 0, 0, 1, 1.00002f, 1.00004f, 2, 2, 2}, 3},
  };
  for (const Case& c : cases) {
    std::vector<GLfloat> k = c.knots;
    const Scene scene = [&](const Glu& g, void* n) { knot_scene(g, n, k.data(), GLint(k.size()), c.order); };
    const auto a = errors_of(kDebian, scene);
    const auto b = errors_of(kOurs, scene);
    INFO(c.what << ": libGLU's errors " << error_list(a) << "; miniGL's " << error_list(b));
    CHECK(a == b);
  }
}

namespace {

// One log of a scene's errors and what it draws, in the order they come: in renderer
// mode each error with the number of GL calls before it (the calls compared apart), in
// GLU_NURBS_TESSELLATOR mode the errors among the callbacks.
std::vector<double>* g_order = nullptr;
Recording* g_order_rec = nullptr;
void GLAPIENTRY o_error(GLenum e) {
  g_order->push_back(-100.0 - double(e - GLU_NURBS_ERROR1 + 1));
  g_order->push_back(g_order_rec ? double(g_order_rec->calls.size()) : 0.0);
}
void GLAPIENTRY o_begin(GLenum t) { g_order->push_back(1000 + t); }
void GLAPIENTRY o_vertex(const GLfloat* v) { g_order->insert(g_order->end(), {-1.0, v[0], v[1], v[2]}); }
void GLAPIENTRY o_end() { g_order->push_back(-5); }

std::vector<double> order_of(const Glu& glu, bool tessellator, bool domain_distance, const Scene& scene,
                             std::vector<mgl::glu_test::Call>& calls) {
  std::vector<double> log;
  g_order = &log;
  Recording rec;
  setup_view(rec, 1.0f);
  g_order_rec = tessellator ? nullptr : &rec;
  mgl::glu_test::record_into(&rec);
  void* n = glu.create();
  glu.callback(n, GLU_NURBS_ERROR, reinterpret_cast<_GLUfuncptr>(&o_error));
  if (tessellator) {
    glu.property(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    glu.callback(n, GLU_NURBS_BEGIN, reinterpret_cast<_GLUfuncptr>(&o_begin));
    glu.callback(n, GLU_NURBS_VERTEX, reinterpret_cast<_GLUfuncptr>(&o_vertex));
    glu.callback(n, GLU_NURBS_END, reinterpret_cast<_GLUfuncptr>(&o_end));
  }
  if (domain_distance) {  // once set, libGLU keeps its shortcut for surfaces
    glu.property(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    glu.property(n, GLU_U_STEP, 3);
    glu.property(n, GLU_V_STEP, 2);
  } else {
    glu.property(n, GLU_SAMPLING_TOLERANCE, 20);
  }
  scene(glu, n);
  glu.destroy(n);
  mgl::glu_test::record_into(nullptr);
  g_order = nullptr;
  g_order_rec = nullptr;
  calls = rec.calls;
  return log;
}

std::string order_list(const std::vector<double>& log) {
  std::string s;
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i] <= -100 && i + 1 < log.size()) s += "e" + std::to_string(int(-log[i] - 100)) + "@" +
                                                   std::to_string(int(log[i + 1])) + " ";
  return s;
}

}  // namespace

// The nesting and argument errors around drawing: which error, and what libGLU still
// draws before and after it (found: a curve whose knot vectors were all rejected
// reported nothing at gluEndCurve where libGLU reports error 9; one rejected knot
// vector dropped the whole curve or surface where libGLU drops that map alone).
TEST_CASE("nurbs: errors among the calls and callbacks as libGLU's", "[glu][nurbs]") {
  static GLfloat bad[] = {0, 0, 0, 0, 2, 1, 3, 3, 3, 3};  // decreasing: error 4
  static GLfloat nor[18];
  for (int i = 0; i < 18; ++i) nor[i] = float(i % 3) - 1.0f;
  // Trims on the domain's border, where libGLU's tessellation is miniGL's call for call.
  // (the trimmed cases' wave of demos/trimmed_surface.h, path length at tolerance 20).
  static GLfloat sq[5][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}, {0, 0}};
  static GLfloat hole[5][2] = {{1, 0.5f}, {1, 1.5f}, {2, 1.5f}, {2, 0.5f}, {1, 0.5f}};
  static GLfloat tk2[6] = {0, 0, 0, 1, 1, 1}, arc[3][2] = {{0.5f, 1.5f}, {0.2f, 1.0f}, {0.5f, 0.5f}};
  // Trimmed cases (marked "trim") draw GLU_OUTLINE_PATCH, libGLU's lines exactly in
  // renderer mode; in GLU_NURBS_TESSELLATOR mode their callbacks differ (docs/glu.md),
  // so there only their errors are compared.
  struct Case {
    const char* what;
    Scene scene;
    bool trim = false;  // the wave under path length, trimmed
    bool errors_only = false;
  };
  auto pwl = [](const Glu& g, void* n) { g.pwl(n, 5, &sq[0][0], 2, GLU_MAP1_TRIM_2); };
  auto surf = [](const Glu& g, void* n, GLfloat* sk) {
    fill_surf();
    g.surface(n, 10, sk, 9, kTk, 6 * 4, 4, &kSurf[0][0][0], 4, 3, GL_MAP2_VERTEX_3);
  };
  auto wave = [](const Glu& g, void* n, GLfloat*) {
    static MglTrimmedWave w;
    mgl_trimmed_wave(&w);
    g.surface(n, 10, w.s_knots, 9, w.t_knots, 5 * 3, 3, &w.ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  };
  const Case cases[] = {
      {"a curve of one rejected knot vector: 4, then 9 at gluEndCurve",
       [](const Glu& g, void* n) {
         g.begin_curve(n);
         g.curve(n, 10, bad, 3, kCtl, 4, GL_MAP1_VERTEX_3);
         g.end_curve(n);
         cubic(g, n);
       }},
      {"a rejected normal curve beside the vertex curve: the vertex curve drawn",
       [](const Glu& g, void* n) {
         g.begin_curve(n);
         g.curve(n, 10, kKnots, 3, kCtl, 4, GL_MAP1_VERTEX_3);
         g.curve(n, 10, bad, 3, nor, 4, GL_MAP1_NORMAL);
         g.end_curve(n);
       }},
      {"gluBeginCurve twice: 6 ends the first (empty: 9), the second drawn",
       [](const Glu& g, void* n) {
         g.begin_curve(n);
         g.begin_curve(n);
         g.curve(n, 10, kKnots, 3, kCtl, 4, GL_MAP1_VERTEX_3);
         g.end_curve(n);
         g.end_curve(n);
       }},
      {"bad stride and null control points: 34 and 36 in libGLU's order, the curve dropped",
       [](const Glu& g, void* n) {
         g.begin_curve(n);
         g.curve(n, 10, kKnots, -3, nullptr, 4, GL_MAP1_VERTEX_3);
         g.curve(n, 10, kKnots, -3, kCtl, 4, GL_MAP1_VERTEX_3);
         g.curve(n, 10, kKnots, 3, kCtl, 4, GL_MAP1_VERTEX_3);
         g.end_curve(n);
         cubic(g, n);
       }},
      {"gluBeginSurface twice: 27 draws the first",
       [=](const Glu& g, void* n) {
         g.begin_surface(n);
         surf(g, n, kSk);
         g.begin_surface(n);
         surf(g, n, kSk);
         g.end_surface(n);
       }},
      {"a lone gluNurbsSurface is a surface of its own", [=](const Glu& g, void* n) { surf(g, n, kSk); }},
      {"a rejected map beside the vertex map: the surface drawn",
       [=](const Glu& g, void* n) {
         g.begin_surface(n);
         surf(g, n, kSk);
         g.surface(n, 10, bad, 9, kTk, 6 * 4, 4, &kSurf[0][0][0], 4, 3, GL_MAP2_NORMAL);
         g.end_surface(n);
       }},
      {"an empty trim: 18, the surface not drawn; the next one is",
       [=](const Glu& g, void* n) {
         g.begin_surface(n);
         wave(g, n, kSk);
         g.begin_trim(n);
         g.end_trim(n);
         g.end_surface(n);
         g.begin_surface(n);
         wave(g, n, kSk);
         g.begin_trim(n);
         pwl(g, n);
         g.end_trim(n);
         g.end_surface(n);
       },
       true},
      {"nesting: gluBeginTrim twice (16), gluEndSurface in a trim (12), gluEndTrim outside (17)",
       [=](const Glu& g, void* n) {
         g.begin_surface(n);
         wave(g, n, kSk);
         g.begin_trim(n);
         pwl(g, n);
         g.begin_trim(n);
         g.pwl(n, 5, &hole[0][0], 2, GLU_MAP1_TRIM_2);
         g.end_surface(n);
         g.end_trim(n);
         g.end_surface(n);
       },
       true, true},
      {"gluBeginTrim outside a surface: 15 opens one, closed by its gluNurbsSurface",
       [=](const Glu& g, void* n) {
         g.begin_trim(n);
         pwl(g, n);
         g.end_trim(n);
         wave(g, n, kSk);
         g.end_surface(n);
       },
       true},
      {"trims: a pwl curve of a map type (22), pwl and NURBS pieces in one curve (24, 21), pwl outside a trim (19)",
       [=](const Glu& g, void* n) {
         g.begin_surface(n);
         wave(g, n, kSk);
         g.pwl(n, 5, &sq[0][0], 2, GL_MAP1_VERTEX_3);
         g.pwl(n, 5, &sq[0][0], 2, GLU_MAP1_TRIM_2);
         g.end_surface(n);
         g.begin_surface(n);
         wave(g, n, kSk);
         g.begin_trim(n);
         g.begin_curve(n);
         g.pwl(n, 3, &sq[0][0], 2, GLU_MAP1_TRIM_2);
         g.curve(n, 6, tk2, 2, &arc[0][0], 3, GLU_MAP1_TRIM_2);
         g.end_curve(n);
         g.end_trim(n);
         g.end_surface(n);
         g.begin_surface(n);
         wave(g, n, kSk);
         g.begin_trim(n);
         g.begin_curve(n);
         g.curve(n, 6, tk2, 2, &arc[0][0], 3, GLU_MAP1_TRIM_2);
         g.pwl(n, 3, &sq[0][0], 2, GLU_MAP1_TRIM_2);
         g.end_curve(n);
         g.end_trim(n);
         g.end_surface(n);
         wave(g, n, kSk);
       },
       true},
  };
  int errors = 0;
  for (bool tessellator : {false, true})
    for (const Case& c : cases) {
      std::vector<mgl::glu_test::Call> ca, cb;
      auto a = order_of(kDebian, tessellator, !c.trim, c.scene, ca);
      auto b = order_of(kOurs, tessellator, !c.trim, c.scene, cb);
      if (c.errors_only || (c.trim && tessellator)) {
        auto errors_only = [](std::vector<double>& v) {
          std::vector<double> e;
          for (std::size_t i = 0; i + 1 < v.size(); ++i)
            if (v[i] <= -100) e.push_back(v[i]), e.push_back(0);  // not where: the calls differ
          v = e;
        };
        errors_only(a), errors_only(b);
        ca.clear(), cb.clear();
      }
      std::string why;
      const std::size_t first = mgl::glu_test::first_difference(ca, cb, why);
      INFO(c.what << (tessellator ? " (GLU_NURBS_TESSELLATOR)" : " (renderer)") << ": libGLU's errors "
                  << order_list(a) << "; miniGL's " << order_list(b) << "; " << a.size() << " and " << b.size()
                  << " values; GL calls " << ca.size() << " and " << cb.size() << ", first difference at " << first
                  << " " << why);
      CHECK(a == b);
      CHECK(first == ca.size());
      for (double v : a) errors += v <= -100;
    }
  CHECK(errors >= 30);
}

// Random surfaces, some trimmed, of orders 1 to 6 under every sampling method (the
// review's fuzzer found a crash within 10 of these): the errors must be libGLU's.
// Order 1 under the parametric error methods crashes libGLU: not drawn here.
TEST_CASE("nurbs: random knot vectors and surfaces, errors as libGLU's", "[glu][nurbs]") {
  unsigned seed = 1;
  auto rnd = [&] { return (seed = seed * 1103515245u + 12345u) >> 8; };
  auto fr = [&](float a, float b) { return a + (b - a) * float(rnd() % 10000) / 10000.0f; };
  static const GLenum methods[] = {GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE,
                                   GLU_OBJECT_PATH_LENGTH, GLU_OBJECT_PARAMETRIC_ERROR};
  int rejected = 0;
  for (int it = 0; it < 60; ++it) {
    const GLenum method = methods[rnd() % 5];
    const bool parametric = method == GLU_PARAMETRIC_ERROR || method == GLU_OBJECT_PARAMETRIC_ERROR;
    const float tolerance = fr(5, 60), ptolerance = fr(0.2f, 1), step = fr(1, 12);
    const int so = (parametric ? 2 : 1) + int(rnd() % (parametric ? 5 : 6));
    const int to = (parametric ? 2 : 1) + int(rnd() % (parametric ? 5 : 6));
    const int sn = so + int(rnd() % 6), tn = to + int(rnd() % 6);
    const int skc = sn + so, tkc = tn + to;
    std::vector<GLfloat> sk(static_cast<std::size_t>(skc)), tk(static_cast<std::size_t>(tkc));
    float v = 0;
    for (auto& k : sk) k = v += rnd() % 3 ? fr(0, 1.5f) : 0.0f;
    v = 0;
    for (auto& k : tk) k = v += rnd() % 3 ? fr(0, 1.5f) : 0.0f;
    const bool rational = rnd() % 2;
    const int nc = rational ? 4 : 3;
    std::vector<GLfloat> ctl(std::size_t(sn * tn * nc));
    for (auto& c : ctl) c = fr(-1.5f, 1.5f);
    if (rational)
      for (int i = 0; i < sn * tn; ++i) ctl[std::size_t(i * 4 + 3)] = fr(0.2f, 2.0f);
    const bool trimmed = rnd() % 2;
    std::vector<GLfloat> loop;
    if (trimmed) {
      const float u0 = sk[std::size_t(so - 1)], u1 = sk[std::size_t(skc - so)];
      const float v0 = tk[std::size_t(to - 1)], v1 = tk[std::size_t(tkc - to)];
      const int m = 3 + int(rnd() % 12);
      for (int i = 0; i <= m; ++i) {
        const float a = 6.2831853f * float(i % m) / float(m), r = i == m ? 1.0f : fr(0.3f, 1.2f);
        loop.push_back((u0 + u1) / 2 + (u1 - u0) * 0.4f * std::cos(a) * r);
        loop.push_back((v0 + v1) / 2 + (v1 - v0) * 0.4f * std::sin(a) * r);
      }
      loop[loop.size() - 2] = loop[0], loop[loop.size() - 1] = loop[1];
    }
    const Scene scene = [&](const Glu& g, void* n) {
      g.property(n, GLU_SAMPLING_METHOD, float(method));
      g.property(n, GLU_SAMPLING_TOLERANCE, tolerance);
      g.property(n, GLU_PARAMETRIC_TOLERANCE, ptolerance);
      g.property(n, GLU_U_STEP, step);
      g.property(n, GLU_V_STEP, step);
      g.begin_surface(n);
      g.surface(n, skc, sk.data(), tkc, tk.data(), tn * nc, nc, ctl.data(), so, to,
                rational ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3);
      if (trimmed) {
        void* fn = n;
        if (&g == &kOurs) {
          mgluBeginTrim(as<MglNurbs>(fn));
          mgluPwlCurve(as<MglNurbs>(fn), GLint(loop.size() / 2), loop.data(), 2, GLU_MAP1_TRIM_2);
          mgluEndTrim(as<MglNurbs>(fn));
        } else {
          gluBeginTrim(as<GLUnurbs>(fn));
          gluPwlCurve(as<GLUnurbs>(fn), GLint(loop.size() / 2), loop.data(), 2, GLU_MAP1_TRIM_2);
          gluEndTrim(as<GLUnurbs>(fn));
        }
      }
      g.end_surface(n);
    };
    const auto a = errors_of(kDebian, scene);
    const auto b = errors_of(kOurs, scene);
    rejected += !a.empty();
    INFO("surface " << it << ": orders " << so << "x" << to << ", " << sn << "x" << tn << " points; libGLU's errors "
                    << error_list(a) << "; miniGL's " << error_list(b));
    CHECK(a == b);
  }
  std::printf("[nurbs] random surfaces: 60 drawn, %d rejected by both GLUs\n", rejected);
  CHECK(rejected > 0);
}

// Order-1 patches under GLU_PARAMETRIC_ERROR: libGLU's partial velocities run away
// there (it crashes), so miniGL's GLU alone, which must draw the patch as it does under
// GLU_PATH_LENGTH's sampling of the other direction: something, and no crash.
TEST_CASE("nurbs: order-1 patches and accepted odd knot vectors never crash miniGL's GLU", "[glu][nurbs]") {
  for (const GLenum method : {GLU_PARAMETRIC_ERROR, GLU_OBJECT_PARAMETRIC_ERROR, GLU_PATH_LENGTH}) {
    for (int variant = 0; variant < 3; ++variant) {
      const auto rec = run(kOurs, [&](const Glu& g, void* n) {
        g.property(n, GLU_SAMPLING_METHOD, float(method));
        GLfloat k1[2] = {0, 1}, k4[8] = {0, 0, 0, 0, 1, 1, 1, 1};
        GLfloat ctl[4 * 4 * 3];
        for (int i = 0; i < 4 * 4 * 3; ++i) ctl[i] = float((i * 7) % 5) * 0.3f - 0.6f;
        g.begin_surface(n);
        if (variant == 0) g.surface(n, 2, k1, 8, k4, 4 * 3, 3, ctl, 1, 4, GL_MAP2_VERTEX_3);
        if (variant == 1) g.surface(n, 8, k4, 2, k1, 3, 4 * 3, ctl, 4, 1, GL_MAP2_VERTEX_3);
        if (variant == 2) g.surface(n, 2, k1, 2, k1, 3, 3, ctl, 1, 1, GL_MAP2_VERTEX_3);
        g.end_surface(n);
      }, 1.0f);
      INFO("sampling method " << method << ", variant " << variant << ": " << rec.size() << " GL calls");
      CHECK(rec.size() > 3);
    }
  }
  // Knot vectors libGLU accepts that are odd: every inner knot of full multiplicity,
  // knots 1e-5 apart, a huge range.
  const std::vector<GLfloat> odd[] = {{0, 0, 0, 1, 1, 1, 2, 2, 2},
                                      {0, 0, 0, 1, 1.00001f, 1.00002f, 1.00003f, 2, 2, 2},
                                      {0, 0, 0, 1e-3f, 1e30f, 1e30f, 1e30f}};
  for (const auto& knots : odd) {
    std::vector<GLfloat> k = knots;
    const auto rec = run(kOurs, [&](const Glu& g, void* n) { knot_scene(g, n, k.data(), GLint(k.size()), 3); }, 1.0f);
    CHECK(rec.size() > 0);
  }
}
