// Evaluators (GL 1.5 § 5.1): glMap1/glMap2, glGetMap, glMapGrid, glEvalCoord,
// glEvalPoint and glEvalMesh. An evaluated vertex goes down the vertex path like a
// glVertex with the evaluated colour, normal and texture coordinates, which stay that
// vertex's alone (the current values are restored after it, as Mesa's vbo module
// restores them). The arithmetic is Mesa's (vertex/evaluator.cpp), the grids stepped
// as Mesa steps them (u += du).
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "vertex/evaluator.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

using namespace mgl;

namespace {

// The map of a target and its components (table 5.1); -1 for a target that is none.
int map_index(GLenum target, bool two_d) {
  const GLenum base = two_d ? GL_MAP2_COLOR_4 : GL_MAP1_COLOR_4;
  switch (target - base) {
    case GL_MAP1_COLOR_4 - GL_MAP1_COLOR_4: return static_cast<int>(MapTarget::color4);
    case GL_MAP1_INDEX - GL_MAP1_COLOR_4: return static_cast<int>(MapTarget::index);
    case GL_MAP1_NORMAL - GL_MAP1_COLOR_4: return static_cast<int>(MapTarget::normal);
    case GL_MAP1_TEXTURE_COORD_1 - GL_MAP1_COLOR_4: return static_cast<int>(MapTarget::texcoord1);
    case GL_MAP1_TEXTURE_COORD_2 - GL_MAP1_COLOR_4: return static_cast<int>(MapTarget::texcoord2);
    case GL_MAP1_TEXTURE_COORD_3 - GL_MAP1_COLOR_4: return static_cast<int>(MapTarget::texcoord3);
    case GL_MAP1_TEXTURE_COORD_4 - GL_MAP1_COLOR_4: return static_cast<int>(MapTarget::texcoord4);
    case GL_MAP1_VERTEX_3 - GL_MAP1_COLOR_4: return static_cast<int>(MapTarget::vertex3);
    case GL_MAP1_VERTEX_4 - GL_MAP1_COLOR_4: return static_cast<int>(MapTarget::vertex4);
    default: return -1;
  }
}

constexpr int kComponents[kMapTargets] = {3, 4, 1, 4, 3, 1, 2, 3, 4};

// The capability of map `index` (GL_MAP1_x or GL_MAP2_x).
GLenum map_cap(int index, bool two_d) {
  static constexpr GLenum kOffset[kMapTargets] = {
      GL_MAP1_VERTEX_3 - GL_MAP1_COLOR_4,         GL_MAP1_VERTEX_4 - GL_MAP1_COLOR_4,
      GL_MAP1_INDEX - GL_MAP1_COLOR_4,            0,
      GL_MAP1_NORMAL - GL_MAP1_COLOR_4,           GL_MAP1_TEXTURE_COORD_1 - GL_MAP1_COLOR_4,
      GL_MAP1_TEXTURE_COORD_2 - GL_MAP1_COLOR_4, GL_MAP1_TEXTURE_COORD_3 - GL_MAP1_COLOR_4,
      GL_MAP1_TEXTURE_COORD_4 - GL_MAP1_COLOR_4};
  return (two_d ? GL_MAP2_COLOR_4 : GL_MAP1_COLOR_4) + kOffset[index];
}

bool enabled(const Context& ctx, MapTarget t, bool two_d) { return ctx.enabled[map_cap(static_cast<int>(t), two_d)]; }

// § 5.1's priorities among enabled maps of one attribute (as Mesa's vbo_exec_eval_update).
int texcoord_map(const Context& ctx, bool two_d) {
  for (MapTarget t : {MapTarget::texcoord4, MapTarget::texcoord3, MapTarget::texcoord2, MapTarget::texcoord1})
    if (enabled(ctx, t, two_d)) return static_cast<int>(t);
  return -1;
}
int vertex_map(const Context& ctx, bool two_d) {
  if (enabled(ctx, MapTarget::vertex4, two_d)) return static_cast<int>(MapTarget::vertex4);
  if (enabled(ctx, MapTarget::vertex3, two_d)) return static_cast<int>(MapTarget::vertex3);
  return -1;
}

// The attributes one evaluation produced, each flagged when its map is enabled.
struct Evaluated {
  bool has_color = false, has_texcoord = false, has_normal = false;
  glm::vec4 color{}, texcoord{};
  glm::vec3 normal{};
};

// A vertex at `position` with the evaluated attributes (their current values while it
// is issued), then the current values as they were. Only the evaluated attributes are
// touched: the others stay constant over the batch.
void emit_evaluated(Context& ctx, const glm::vec4& position, const Evaluated& e) {
  if (!ctx.inside_begin_end()) return;  // as glVertex outside glBegin/glEnd: ignored
  CurrentState& c = ctx.current;
  VertexBatch& b = ctx.batch;
  const glm::vec4 color = c.color, texcoord = c.texcoord[0];
  const glm::vec3 normal = c.normal;
  // Mesa adds the attributes of the enabled maps to its vertex format.
  if (e.has_color && !ctx.immediate_format.color) api::add_to_immediate_format(ctx, false);
  std::size_t n = b.size();
  if (e.has_color) b.color.set_next(n, c.color = e.color);
  if (e.has_texcoord) b.texcoord[0].set_next(n, c.texcoord[0] = e.texcoord);
  if (e.has_normal) b.normal.set_next(n, c.normal = e.normal);
  api::emit_vertex(ctx, position);
  n = b.size();
  if (e.has_color) b.color.set_next(n, c.color = color);
  if (e.has_texcoord) b.texcoord[0].set_next(n, c.texcoord[0] = texcoord);
  if (e.has_normal) b.normal.set_next(n, c.normal = normal);
}

glm::vec4 as_vec4(const float (&v)[4]) { return glm::vec4(v[0], v[1], v[2], v[3]); }

void eval_coord1(Context& ctx, float u) {
  const int vm = vertex_map(ctx, false);
  if (vm < 0) return;  // no vertex: nothing at all
  const EvalState& e = ctx.eval;
  Evaluated a;
  auto evaluate = [&](int index, float (&out)[4]) {
    const Map1& m = e.map1[static_cast<std::size_t>(index)];
    out[0] = out[1] = out[2] = 0.0f;
    out[3] = 1.0f;
    eval::horner_curve(m.points.data(), out, (u - m.u1) * m.du, kComponents[index], m.order);
  };
  float v[4];
  if (enabled(ctx, MapTarget::color4, false)) {
    evaluate(static_cast<int>(MapTarget::color4), v);
    a.color = as_vec4(v);
    a.has_color = true;
  }
  if (const int t = texcoord_map(ctx, false); t >= 0) {
    evaluate(t, v);
    a.texcoord = as_vec4(v);
    a.has_texcoord = true;
  }
  if (enabled(ctx, MapTarget::normal, false)) {
    evaluate(static_cast<int>(MapTarget::normal), v);
    a.normal = glm::vec3(v[0], v[1], v[2]);
    a.has_normal = true;
  }
  evaluate(vm, v);
  if (vm == static_cast<int>(MapTarget::vertex3)) v[3] = 1.0f;
  emit_evaluated(ctx, as_vec4(v), a);
}

// An evaluated vertex: its position and attributes.
struct EvalVertex {
  glm::vec4 position{};
  Evaluated attributes;
};

// Which two-dimensional maps an evaluation uses: looked up once a glEvalMesh2, not a point.
struct Plan2 {
  int vm = -1, texcoord = -1;
  bool color = false, normal = false, auto_normal = false;
};
Plan2 plan2(const Context& ctx) {
  Plan2 p;
  p.vm = vertex_map(ctx, true);
  p.texcoord = texcoord_map(ctx, true);
  p.color = enabled(ctx, MapTarget::color4, true);
  p.normal = enabled(ctx, MapTarget::normal, true);
  p.auto_normal = ctx.enabled[GL_AUTO_NORMAL];
  return p;
}

// The vertex of the two-dimensional maps at (u, w); false without a vertex map.
bool evaluate2(const Context& ctx, const Plan2& plan, float u, float w, EvalVertex& out) {
  const int vm = plan.vm;
  if (vm < 0) return false;
  const EvalState& e = ctx.eval;
  Evaluated& a = out.attributes;
  a = Evaluated{};
  auto evaluate = [&](int index, float (&out)[4]) {
    const Map2& m = e.map2[static_cast<std::size_t>(index)];
    out[0] = out[1] = out[2] = 0.0f;
    out[3] = 1.0f;
    eval::horner_surface(m.points.data(), out, (u - m.u1) * m.du, (w - m.v1) * m.dv, kComponents[index], m.uorder,
                         m.vorder);
  };
  float v[4];
  if (plan.color) {
    evaluate(static_cast<int>(MapTarget::color4), v);
    a.color = as_vec4(v);
    a.has_color = true;
  }
  if (const int t = plan.texcoord; t >= 0) {
    evaluate(t, v);
    a.texcoord = as_vec4(v);
    a.has_texcoord = true;
  }
  if (plan.normal) {
    evaluate(static_cast<int>(MapTarget::normal), v);
    a.normal = glm::vec3(v[0], v[1], v[2]);
    a.has_normal = true;
  }
  if (plan.auto_normal) {
    // § 5.1: the normal is the cross product of the partial derivatives, normalized;
    // Mesa takes the position from the same de Casteljau construction.
    const Map2& m = e.map2[static_cast<std::size_t>(vm)];
    const int dim = kComponents[vm];
    float du[4] = {0, 0, 0, 0}, dv[4] = {0, 0, 0, 0};
    v[0] = v[1] = v[2] = 0.0f;
    v[3] = 1.0f;
    eval::de_casteljau_surface(m.points.data(), v, du, dv, (u - m.u1) * m.du, (w - m.v1) * m.dv, dim, m.uorder,
                               m.vorder);
    if (dim == 4) {
      // Derivatives of the projected point, up to the factor 1/w^2.
      for (int k = 0; k < 3; ++k) {
        du[k] = du[k] * v[3] - du[3] * v[k];
        dv[k] = dv[k] * v[3] - dv[3] * v[k];
      }
    }
    float n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
    const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (len2 != 0.0f) {
      const float inv = 1.0f / std::sqrt(len2);
      for (float& x : n) x *= inv;
    }
    a.normal = glm::vec3(n[0], n[1], n[2]);
    a.has_normal = true;
  } else {
    evaluate(vm, v);
  }
  if (vm == static_cast<int>(MapTarget::vertex3)) v[3] = 1.0f;
  out.position = as_vec4(v);
  return true;
}

bool evaluate2(const Context& ctx, float u, float w, EvalVertex& out) { return evaluate2(ctx, plan2(ctx), u, w, out); }

void eval_coord2(Context& ctx, float u, float w) {
  EvalVertex e;
  if (evaluate2(ctx, u, w, e)) emit_evaluated(ctx, e.position, e.attributes);
}

template <typename T>
void map1(GLenum target, T u1, T u2, GLint stride, GLint order, const T* points) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const float fu1 = static_cast<float>(u1), fu2 = static_cast<float>(u2);
  if (fu1 == fu2) return record_error(*ctx, GL_INVALID_VALUE);
  if (order < 1 || order > eval::kMaxOrder) return record_error(*ctx, GL_INVALID_VALUE);
  if (!points) return record_error(*ctx, GL_INVALID_VALUE);
  // Mesa checks the stride against the components of a target of either dimension
  // before it finds the target is not a one-dimensional map.
  const int any = map_index(target, target >= GL_MAP2_COLOR_4);
  if (any < 0) return record_error(*ctx, GL_INVALID_ENUM);
  const int k = kComponents[any];
  if (stride < k) return record_error(*ctx, GL_INVALID_VALUE);
  if (ctx->texture.active != 0) return record_error(*ctx, GL_INVALID_OPERATION);  // § 2.7 (F.2.13)
  const int index = map_index(target, false);
  if (index < 0) return record_error(*ctx, GL_INVALID_ENUM);
  Map1& m = ctx->eval.map1[static_cast<std::size_t>(index)];
  m.order = order;
  m.u1 = fu1;
  m.u2 = fu2;
  m.du = 1.0f / (fu2 - fu1);
  m.points.assign(static_cast<std::size_t>((order + 2) * k), 0.0f);
  for (int i = 0; i < order; ++i)
    for (int c = 0; c < k; ++c)
      m.points[static_cast<std::size_t>(i * k + c)] =
          static_cast<float>(points[static_cast<std::size_t>(i) * static_cast<std::size_t>(stride) + c]);
}

template <typename T>
void map2(GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2, GLint vstride, GLint vorder,
          const T* points) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const float fu1 = static_cast<float>(u1), fu2 = static_cast<float>(u2);
  const float fv1 = static_cast<float>(v1), fv2 = static_cast<float>(v2);
  if (fu1 == fu2 || fv1 == fv2) return record_error(*ctx, GL_INVALID_VALUE);
  if (uorder < 1 || uorder > eval::kMaxOrder || vorder < 1 || vorder > eval::kMaxOrder)
    return record_error(*ctx, GL_INVALID_VALUE);
  const int any = map_index(target, target >= GL_MAP2_COLOR_4);
  if (any < 0) return record_error(*ctx, GL_INVALID_ENUM);
  const int k = kComponents[any];
  if (ustride < k || vstride < k) return record_error(*ctx, GL_INVALID_VALUE);
  if (ctx->texture.active != 0) return record_error(*ctx, GL_INVALID_OPERATION);
  const int index = map_index(target, true);
  if (index < 0) return record_error(*ctx, GL_INVALID_ENUM);
  if (!points) return record_error(*ctx, GL_INVALID_VALUE);
  Map2& m = ctx->eval.map2[static_cast<std::size_t>(index)];
  m.uorder = uorder;
  m.vorder = vorder;
  m.u1 = fu1;
  m.u2 = fu2;
  m.v1 = fv1;
  m.v2 = fv2;
  m.du = 1.0f / (fu2 - fu1);
  m.dv = 1.0f / (fv2 - fv1);
  m.points.assign(static_cast<std::size_t>((uorder + 1) * (vorder + 1) * k + k), 0.0f);
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j)
      for (int c = 0; c < k; ++c)
        m.points[static_cast<std::size_t>((i * vorder + j) * k + c)] = static_cast<float>(
            points[static_cast<std::ptrdiff_t>(i) * ustride + static_cast<std::ptrdiff_t>(j) * vstride + c]);
}

// glGetMap: COEFF, ORDER or DOMAIN of one map, each value converted by `put`.
template <typename T>
void get_map(GLenum target, GLenum query, T* v) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || !v) return;
  const bool two_d = target >= GL_MAP2_COLOR_4;
  const int index = map_index(target, two_d);
  if (index < 0) return record_error(*ctx, GL_INVALID_ENUM);
  auto put = [&](int i, float x) {
    if constexpr (std::is_same_v<T, GLint>)
      v[i] = static_cast<GLint>(std::lround(x));
    else
      v[i] = static_cast<T>(x);
  };
  const int k = kComponents[index];
  const Map1& m1 = ctx->eval.map1[static_cast<std::size_t>(index)];
  const Map2& m2 = ctx->eval.map2[static_cast<std::size_t>(index)];
  switch (query) {
    case GL_COEFF: {
      const int n = (two_d ? m2.uorder * m2.vorder : m1.order) * k;
      const std::vector<float>& p = two_d ? m2.points : m1.points;
      for (int i = 0; i < n; ++i) put(i, p[static_cast<std::size_t>(i)]);
      return;
    }
    case GL_ORDER:
      if (two_d) {
        v[0] = static_cast<T>(m2.uorder);
        v[1] = static_cast<T>(m2.vorder);
      } else {
        v[0] = static_cast<T>(m1.order);
      }
      return;
    case GL_DOMAIN:
      if (two_d) {
        put(0, m2.u1);
        put(1, m2.u2);
        put(2, m2.v1);
        put(3, m2.v2);
      } else {
        put(0, m1.u1);
        put(1, m1.u2);
      }
      return;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
}

void map_grid1(GLint un, GLfloat u1, GLfloat u2) {
  MGL_COMPILE(map_grid1, un, u1, u2);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (un < 1) return record_error(*ctx, GL_INVALID_VALUE);
  MapGrids& g = ctx->eval.grids;
  g.un1 = un;
  g.u1_1 = u1;
  g.u2_1 = u2;
  g.du1 = (u2 - u1) / static_cast<float>(un);
}

void map_grid2(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  MGL_COMPILE(map_grid2, un, u1, u2, vn, v1, v2);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (un < 1 || vn < 1) return record_error(*ctx, GL_INVALID_VALUE);
  MapGrids& g = ctx->eval.grids;
  g.un2 = un;
  g.u1_2 = u1;
  g.u2_2 = u2;
  g.du2 = (u2 - u1) / static_cast<float>(un);
  g.vn2 = vn;
  g.v1_2 = v1;
  g.v2_2 = v2;
  g.dv2 = (v2 - v1) / static_cast<float>(vn);
}

void eval_coord1_command(GLfloat u) {
  MGL_COMPILE(eval_coord1_command, u);
  if (Context* ctx = api::context()) eval_coord1(*ctx, u);
}

void eval_coord2_command(GLfloat u, GLfloat v) {
  MGL_COMPILE(eval_coord2_command, u, v);
  if (Context* ctx = api::context()) eval_coord2(*ctx, u, v);
}

}  // namespace

// glMap is compiled with its control points copied (§ 5.4): every float the strides
// reach, so the replay reads the copy with the same strides. Arguments glMap rejects
// (INVALID_VALUE) copy nothing: an order or stride out of range must not size a read.
namespace {
std::size_t map1_extent(GLenum target, GLint stride, GLint order, const void* points) {
  const int index = map_index(target, false);
  if (index < 0 || order < 1 || order > eval::kMaxOrder || stride < kComponents[index] || !points) return 0;
  return static_cast<std::size_t>(order - 1) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(kComponents[index]);
}
}  // namespace

MGLAPI void APIENTRY mglMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  const std::size_t n = map1_extent(target, stride, order, points);
  MGL_COMPILE(mglMap1f, target, u1, u2, stride, order, lists::copy(points, n));
  map1(target, u1, u2, stride, order, points);
}
MGLAPI void APIENTRY mglMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
                              const GLdouble* points) {
  const std::size_t n = map1_extent(target, stride, order, points);
  MGL_COMPILE(mglMap1d, target, u1, u2, stride, order, lists::copy(points, n));
  map1(target, u1, u2, stride, order, points);
}

namespace {
std::size_t map2_extent(GLenum target, GLint ustride, GLint uorder, GLint vstride, GLint vorder, const void* points) {
  const int index = map_index(target, true);
  if (index < 0 || uorder < 1 || uorder > eval::kMaxOrder || vorder < 1 || vorder > eval::kMaxOrder ||
      ustride < kComponents[index] || vstride < kComponents[index] || !points)
    return 0;
  return static_cast<std::size_t>(uorder - 1) * static_cast<std::size_t>(ustride) +
         static_cast<std::size_t>(vorder - 1) * static_cast<std::size_t>(vstride) + static_cast<std::size_t>(kComponents[index]);
}
}  // namespace

MGLAPI void APIENTRY mglMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1,
                              GLfloat v2, GLint vstride, GLint vorder, const GLfloat* points) {
  MGL_COMPILE(mglMap2f, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder,
              lists::copy(points, map2_extent(target, ustride, uorder, vstride, vorder, points)));
  map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
MGLAPI void APIENTRY mglMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
                              GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points) {
  MGL_COMPILE(mglMap2d, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder,
              lists::copy(points, map2_extent(target, ustride, uorder, vstride, vorder, points)));
  map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

MGLAPI void APIENTRY mglGetMapfv(GLenum target, GLenum query, GLfloat* v) { get_map(target, query, v); }
MGLAPI void APIENTRY mglGetMapdv(GLenum target, GLenum query, GLdouble* v) { get_map(target, query, v); }
MGLAPI void APIENTRY mglGetMapiv(GLenum target, GLenum query, GLint* v) { get_map(target, query, v); }

MGLAPI void APIENTRY mglMapGrid1f(GLint un, GLfloat u1, GLfloat u2) { map_grid1(un, u1, u2); }
MGLAPI void APIENTRY mglMapGrid1d(GLint un, GLdouble u1, GLdouble u2) {
  map_grid1(un, static_cast<GLfloat>(u1), static_cast<GLfloat>(u2));
}
MGLAPI void APIENTRY mglMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  map_grid2(un, u1, u2, vn, v1, v2);
}
MGLAPI void APIENTRY mglMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  map_grid2(un, static_cast<GLfloat>(u1), static_cast<GLfloat>(u2), vn, static_cast<GLfloat>(v1),
            static_cast<GLfloat>(v2));
}

MGLAPI void APIENTRY mglEvalCoord1f(GLfloat u) { eval_coord1_command(u); }
MGLAPI void APIENTRY mglEvalCoord1d(GLdouble u) { eval_coord1_command(static_cast<GLfloat>(u)); }
MGLAPI void APIENTRY mglEvalCoord1fv(const GLfloat* u) {
  if (u) eval_coord1_command(u[0]);
}
MGLAPI void APIENTRY mglEvalCoord1dv(const GLdouble* u) {
  if (u) eval_coord1_command(static_cast<GLfloat>(u[0]));
}
MGLAPI void APIENTRY mglEvalCoord2f(GLfloat u, GLfloat v) { eval_coord2_command(u, v); }
MGLAPI void APIENTRY mglEvalCoord2d(GLdouble u, GLdouble v) {
  eval_coord2_command(static_cast<GLfloat>(u), static_cast<GLfloat>(v));
}
MGLAPI void APIENTRY mglEvalCoord2fv(const GLfloat* u) {
  if (u) eval_coord2_command(u[0], u[1]);
}
MGLAPI void APIENTRY mglEvalCoord2dv(const GLdouble* u) {
  if (u) eval_coord2_command(static_cast<GLfloat>(u[0]), static_cast<GLfloat>(u[1]));
}

// glEvalPoint: u = i * du + u1 with du = (u2 - u1) / n recomputed, as Mesa's vbo does.
MGLAPI void APIENTRY mglEvalPoint1(GLint i) {
  MGL_COMPILE(mglEvalPoint1, i);
  Context* ctx = api::context();
  if (!ctx) return;
  const MapGrids& g = ctx->eval.grids;
  const float du = (g.u2_1 - g.u1_1) / static_cast<float>(g.un1);
  eval_coord1(*ctx, static_cast<float>(i) * du + g.u1_1);
}
MGLAPI void APIENTRY mglEvalPoint2(GLint i, GLint j) {
  MGL_COMPILE(mglEvalPoint2, i, j);
  Context* ctx = api::context();
  if (!ctx) return;
  const MapGrids& g = ctx->eval.grids;
  const float du = (g.u2_2 - g.u1_2) / static_cast<float>(g.un2);
  const float dv = (g.v2_2 - g.v1_2) / static_cast<float>(g.vn2);
  eval_coord2(*ctx, static_cast<float>(i) * du + g.u1_2, static_cast<float>(j) * dv + g.v1_2);
}

// glEvalMesh (§ 5.1): the grid's points as glBegin/glEnd primitives, u stepped by
// adding du (Mesa's draw.c), which rounds differently from i * du. The indices count in
// 64 bits (i2 = INT_MAX must end), and a mesh of more than kMaxMeshPoints points is
// GL_OUT_OF_MEMORY rather than minutes of evaluation (Mesa would run it; no program
// means it).
namespace {
constexpr std::int64_t kMaxMeshPoints = std::int64_t{1} << 22;
std::int64_t span(GLint a, GLint b) { return b >= a ? std::int64_t{b} - a + 1 : 0; }
}  // namespace

MGLAPI void APIENTRY mglEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  MGL_COMPILE(mglEvalMesh1, mode, i1, i2);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  GLenum prim;
  switch (mode) {
    case GL_POINT: prim = GL_POINTS; break;
    case GL_LINE: prim = GL_LINE_STRIP; break;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
  if (vertex_map(*ctx, false) < 0) return;
  const MapGrids& g = ctx->eval.grids;
  if (span(i1, i2) > kMaxMeshPoints) return record_error(*ctx, GL_OUT_OF_MEMORY);
  const float du = g.du1;
  float u = g.u1_1 + static_cast<float>(i1) * du;
  mglBegin(prim);
  for (std::int64_t i = i1; i <= i2; ++i, u += du) eval_coord1(*ctx, u);
  mglEnd();
}

namespace {

// The last row glEvalMesh2 evaluated (GL_FILL), kept for the next call: GLU's trimmed
// surfaces mesh one grid row a call (as libGLU does), so each inner grid line would be
// evaluated twice. Reused only when the next call's lower row is this one bit for bit:
// the same u start, step and count, the same v, the same enabled maps with the same
// contents and GL_AUTO_NORMAL; the vertices are then the ones evaluation would give.
struct RowCache {
  const Context* ctx = nullptr;
  float u1 = 0, du = 0, v = 0;
  std::size_t columns = 0;
  bool auto_normal = false;
  std::array<bool, kMapTargets> on{};
  std::array<Map2, kMapTargets> maps;
  std::vector<EvalVertex> row;
};

bool same_map(const Map2& a, const Map2& b) {
  return a.uorder == b.uorder && a.vorder == b.vorder && a.u1 == b.u1 && a.v1 == b.v1 && a.du == b.du &&
         a.dv == b.dv && a.points == b.points;
}

bool row_cache_matches(const RowCache& c, const Context& ctx, float u1, float du, float v, std::size_t columns) {
  if (c.ctx != &ctx || c.columns != columns || c.row.size() != columns) return false;
  if (!(c.u1 == u1 && c.du == du && c.v == v)) return false;
  if (c.auto_normal != ctx.enabled[GL_AUTO_NORMAL]) return false;
  for (int t = 0; t < kMapTargets; ++t) {
    const bool on = enabled(ctx, static_cast<MapTarget>(t), true);
    if (on != c.on[static_cast<std::size_t>(t)]) return false;
    if (on && !same_map(c.maps[static_cast<std::size_t>(t)], ctx.eval.map2[static_cast<std::size_t>(t)])) return false;
  }
  return true;
}

void keep_row(RowCache& c, const Context& ctx, float u1, float du, float v, const std::vector<EvalVertex>& row) {
  c.ctx = &ctx;
  c.u1 = u1, c.du = du, c.v = v;
  c.columns = row.size();
  c.auto_normal = ctx.enabled[GL_AUTO_NORMAL];
  for (int t = 0; t < kMapTargets; ++t) {
    const bool on = enabled(ctx, static_cast<MapTarget>(t), true);
    c.on[static_cast<std::size_t>(t)] = on;
    if (on && !same_map(c.maps[static_cast<std::size_t>(t)], ctx.eval.map2[static_cast<std::size_t>(t)]))
      c.maps[static_cast<std::size_t>(t)] = ctx.eval.map2[static_cast<std::size_t>(t)];
  }
  c.row = row;
}

}  // namespace

MGLAPI void APIENTRY mglEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  MGL_COMPILE(mglEvalMesh2, mode, i1, i2, j1, j2);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return record_error(*ctx, GL_INVALID_ENUM);
  if (vertex_map(*ctx, true) < 0) return;
  if (span(i1, i2) > kMaxMeshPoints || span(j1, j2) > kMaxMeshPoints || span(i1, i2) * span(j1, j2) > kMaxMeshPoints)
    return record_error(*ctx, GL_OUT_OF_MEMORY);
  const MapGrids& g = ctx->eval.grids;
  const float du = g.du2, dv = g.dv2;
  const float v1 = g.v1_2 + static_cast<float>(j1) * dv;
  const float u1 = g.u1_2 + static_cast<float>(i1) * du;
  float u, v;
  std::int64_t i, j;
  switch (mode) {
    case GL_POINT:
      mglBegin(GL_POINTS);
      for (v = v1, j = j1; j <= j2; ++j, v += dv)
        for (u = u1, i = i1; i <= i2; ++i, u += du) eval_coord2(*ctx, u, v);
      mglEnd();
      return;
    case GL_LINE:
      for (v = v1, j = j1; j <= j2; ++j, v += dv) {
        mglBegin(GL_LINE_STRIP);
        for (u = u1, i = i1; i <= i2; ++i, u += du) eval_coord2(*ctx, u, v);
        mglEnd();
      }
      for (u = u1, i = i1; i <= i2; ++i, u += du) {
        mglBegin(GL_LINE_STRIP);
        for (v = v1, j = j1; j <= j2; ++j, v += dv) eval_coord2(*ctx, u, v);
        mglEnd();
      }
      return;
    default: {
      // A strip per row of (u, v) and (u, v + dv). The next row's v is this row's v + dv
      // (v += dv), the same float, so its lower vertices are this row's upper ones,
      // evaluated once.
      static thread_local std::vector<EvalVertex> lower, upper;
      static thread_local RowCache cache;
      const auto columns = static_cast<std::size_t>(span(i1, i2));
      bool have_lower = false;
      if (j1 < j2 && row_cache_matches(cache, *ctx, u1, du, v1, columns)) {
        lower = cache.row;
        have_lower = true;
      }
      const Plan2 plan = plan2(*ctx);
      for (v = v1, j = j1; j < j2; ++j, v += dv) {
        lower.resize(columns);
        upper.resize(columns);
        mglBegin(GL_TRIANGLE_STRIP);
        std::size_t k = 0;
        for (u = u1, i = i1; i <= i2; ++i, u += du, ++k) {
          if (!have_lower) evaluate2(*ctx, plan, u, v, lower[k]);
          evaluate2(*ctx, plan, u, v + dv, upper[k]);
          emit_evaluated(*ctx, lower[k].position, lower[k].attributes);
          emit_evaluated(*ctx, upper[k].position, upper[k].attributes);
        }
        mglEnd();
        std::swap(lower, upper);
        have_lower = true;
      }
      if (have_lower && j1 < j2) keep_row(cache, *ctx, u1, du, v, lower);
      return;
    }
  }
}
