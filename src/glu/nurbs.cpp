// NURBS objects (GLU 1.3 § 7): every property with libGLU's defaults, validation and
// queries; the callbacks and callback data; gluLoadSamplingMatrices; the begin/end
// nesting of curves, surfaces and trims and the checks of curve and surface arguments,
// reported through GLU_NURBS_ERROR with libGLU's numbered errors (GLU_NURBS_ERROR1 +
// n - 1, texts in gluErrorString). Geometry: nurbs/bezier.* converts each map to
// libGLU's Bezier segments, nurbs/render.* samples and draws them through GL's
// evaluators as libGLU's renderer does (docs/glu.md: what is exact and what is not).
// partial: gluNurbsSurface: a patch libGLU subdivides for sampling (or covers with bare fans) is an evaluator grid of libGLU's density, not libGLU's own tessellation; trimmed surfaces report nothing in GLU_NURBS_TESSELLATOR mode
// partial: gluBeginTrim, gluEndTrim, gluPwlCurve, gluNurbsCurve: trimmed surfaces keep libGLU's region but not its tessellation of the domain (docs/glu.md)
#include <GL/gl.h>
#include <GL/glu.h>

#include <new>
#include <vector>

#include "nurbs/bezier.hpp"
#include "nurbs/render.hpp"

namespace nurbs = mgl::glu::nurbs;

struct GLUnurbs {
  // Properties, as libGLU initializes them.
  bool auto_load_matrix = true;
  bool culling = false;
  GLenum sampling_method = GLU_PATH_LENGTH;
  GLfloat sampling_tolerance = 50.0f;
  GLfloat parametric_tolerance = 0.5f;
  GLfloat u_step = 100.0f, v_step = 100.0f;
  GLenum display_mode = GLU_FILL;
  GLenum nurbs_mode = GLU_NURBS_RENDERER;
  GLfloat model[16] = {}, projection[16] = {};
  GLint viewport[4] = {};

  void(GLAPIENTRY* error)(GLenum) = nullptr;
  _GLUfuncptr callbacks[12] = {};  // GLU_NURBS_BEGIN .. GLU_NURBS_END_DATA
  void* callback_data = nullptr;

  // libGLU's nesting (NurbsTessellator's inCurve, inSurface, inTrim): 2 marks the
  // curve or surface a lone gluNurbsCurve, gluPwlCurve, gluNurbsSurface or gluBeginTrim
  // opened itself, closed again by the call that opened it (a surface: by its
  // gluNurbsSurface or gluEndSurface).
  int in_curve = 0, in_surface = 0;
  bool in_trim = false;
  enum class CurveType { None, Nurbs, Pwl } curve_type = CurveType::None;  // the open curve's pieces
  bool trim_has_curve = false;  // the open trim holds a curve (else error 18 at gluEndTrim)
  // libGLU's isDataValid: set at each gluBeginCurve outside a trim and gluBeginSurface,
  // cleared by a bad map type, stride or control array or by mixed curve kinds. A knot
  // vector libGLU rejects only drops its own map.
  bool data_valid = true;
  std::vector<nurbs::Quilt> curve_maps, surface_maps;
  std::vector<nurbs::Trim> trims;  // the surface's trims, as given
  nurbs::Sampling sampling;

  void post(GLenum e) const {
    if (error) error(e);
  }
  // libGLU's numbered errors.
  void nurbs_error(int n) const { post(static_cast<GLenum>(GLU_NURBS_ERROR1 + n - 1)); }
};

namespace {

constexpr int kMaxOrder = 24;  // libGLU's MAXORDER

bool known_map_type(GLenum type) {
  switch (type) {
    case GL_MAP1_VERTEX_3: case GL_MAP1_VERTEX_4: case GL_MAP1_INDEX: case GL_MAP1_COLOR_4:
    case GL_MAP1_NORMAL: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP1_TEXTURE_COORD_2:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP1_TEXTURE_COORD_4:
    case GL_MAP2_VERTEX_3: case GL_MAP2_VERTEX_4: case GL_MAP2_INDEX: case GL_MAP2_COLOR_4:
    case GL_MAP2_NORMAL: case GL_MAP2_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_2:
    case GL_MAP2_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_4: return true;
    default: return false;
  }
}

// libGLU's knot vector checks: 0 if valid, else the NURBS error number.
int validate_knots(GLint count, const GLfloat* knots, GLint order) {
  if (order < 1 || order > kMaxOrder) return 1;  // spline order un-supported
  if (count < 2 * order) return 2;               // too few knots
  if (!knots) return 36;                         // null reference
  if (nurbs::identical(knots[count - 1 - (order - 1)], knots[order - 1])) return 3;  // valid knot range is empty
  for (GLint i = 0; i + 1 < count; ++i)
    if (knots[i] > knots[i + 1]) return 4;  // decreasing knot sequence
  // Multiplicity above the order: runs of knots each within the tolerance of the one
  // before, every pair counted, the ends too (Knotvector::validate's comment says it
  // ignores them; its loop does not).
  for (GLint i = 1, run = 1; i < count; ++i) {
    run = nurbs::identical(knots[i], knots[i - 1]) ? run + 1 : 1;
    if (run > order) return 5;
  }
  return 0;
}

nurbs::Method method_of(GLenum m) {
  switch (m) {
    case GLU_PARAMETRIC_ERROR: return nurbs::Method::ParametricError;
    case GLU_DOMAIN_DISTANCE: return nurbs::Method::DomainDistance;
    case GLU_OBJECT_PATH_LENGTH: return nurbs::Method::ObjectPathLength;
    case GLU_OBJECT_PARAMETRIC_ERROR: return nurbs::Method::ObjectParametricError;
    default: return nurbs::Method::PathLength;
  }
}

// The ncoords and rationality libGLU's maps are defined with (glrenderer.cc).
bool map_layout(GLenum type, int& ncoords, bool& rational) {
  rational = false;
  switch (type) {
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: ncoords = 3; return true;
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4:
      ncoords = 4, rational = true; return true;
    case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4: ncoords = 4; return true;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: ncoords = 2; return true;
    case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: case GL_MAP1_INDEX: case GL_MAP2_INDEX:
      ncoords = 1; return true;
    default: return false;
  }
}

bool is_map1(GLenum type) { return type >= GL_MAP1_COLOR_4 && type <= GL_MAP1_VERTEX_4; }

// libGLU's bgnrender: with GLU_AUTO_LOAD_MATRIX the sampling and culling matrices come
// from GL's at each gluBeginCurve / gluBeginSurface.
void begin_render(GLUnurbs* n) {
  n->data_valid = true;
  if (!n->auto_load_matrix) return;
  GLfloat model[16], projection[16];
  GLint viewport[4];
  glGetFloatv(GL_MODELVIEW_MATRIX, model);
  glGetFloatv(GL_PROJECTION_MATRIX, projection);
  glGetIntegerv(GL_VIEWPORT, viewport);
  nurbs::load_matrices(n->sampling, model, projection, viewport);
}

nurbs::Callbacks callbacks_of(const GLUnurbs* n) {
  nurbs::Callbacks cb;
  for (int i = 0; i < 12; ++i) cb.fn[i] = n->callbacks[i];
  cb.data = n->callback_data;
  return cb;
}

}  // namespace

extern "C" {

void GLAPIENTRY gluBeginCurve(GLUnurbs* n);
void GLAPIENTRY gluEndCurve(GLUnurbs* n);
void GLAPIENTRY gluEndSurface(GLUnurbs* n);
void GLAPIENTRY gluEndTrim(GLUnurbs* n);

GLUnurbs* GLAPIENTRY gluNewNurbsRenderer(void) { return new (std::nothrow) GLUnurbs; }

void GLAPIENTRY gluDeleteNurbsRenderer(GLUnurbs* nurb) { delete nurb; }

void GLAPIENTRY gluNurbsProperty(GLUnurbs* n, GLenum property, GLfloat value) {
  if (!n) return;
  switch (property) {
    case GLU_AUTO_LOAD_MATRIX: n->auto_load_matrix = value != 0.0f; return;
    case GLU_CULLING:
      n->culling = value != 0.0f;
      n->sampling.culling = n->culling;
      return;
    case GLU_SAMPLING_METHOD:
      if (value == GLU_PATH_LENGTH || value == GLU_PARAMETRIC_ERROR || value == GLU_DOMAIN_DISTANCE) {
        n->sampling_method = static_cast<GLenum>(value);
        if (value == GLU_DOMAIN_DISTANCE) n->sampling.domain_shortcut = true;
      } else if (value == GLU_OBJECT_PARAMETRIC_ERROR || value == GLU_OBJECT_PATH_LENGTH) {
        n->sampling_method = static_cast<GLenum>(value);
        n->auto_load_matrix = false;  // object-space sampling needs no matrices
        const nurbs::Sampling identity;
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) n->sampling.smat[r][c] = identity.smat[r][c];
      } else {
        return n->post(GLU_INVALID_VALUE);
      }
      n->sampling.method = method_of(n->sampling_method);
      return;
    case GLU_SAMPLING_TOLERANCE:
      if (!(value > 0.0f)) return n->nurbs_error(26);  // invalid property
      n->sampling_tolerance = value;
      n->sampling.pixel_tolerance = value;
      return;
    case GLU_PARAMETRIC_TOLERANCE:
      if (!(value > 0.0f)) return n->nurbs_error(26);
      n->parametric_tolerance = value;
      n->sampling.error_tolerance = value;
      return;
    case GLU_DISPLAY_MODE:
      if (value == GLU_FILL || value == GLU_OUTLINE_POLYGON || value == GLU_OUTLINE_PATCH)
        n->display_mode = static_cast<GLenum>(value);
      else
        n->post(GLU_INVALID_VALUE);
      return;
    case GLU_U_STEP:
      if (!(value >= 1.0f)) return n->nurbs_error(26);
      n->u_step = value;
      n->sampling.s_steps = n->sampling.u_rate = value;
      return;
    case GLU_V_STEP:
      if (!(value >= 1.0f)) return n->nurbs_error(26);
      n->v_step = value;
      n->sampling.t_steps = n->sampling.v_rate = value;
      return;
    case GLU_NURBS_MODE:
      if (value == GLU_NURBS_RENDERER || value == GLU_NURBS_TESSELLATOR)
        n->nurbs_mode = static_cast<GLenum>(value);
      else
        n->post(GLU_INVALID_ENUM);
      return;
    default: n->post(GLU_INVALID_ENUM); return;
  }
}

void GLAPIENTRY gluGetNurbsProperty(GLUnurbs* n, GLenum property, GLfloat* data) {
  if (!n || !data) return;
  switch (property) {
    case GLU_AUTO_LOAD_MATRIX: *data = n->auto_load_matrix ? 1.0f : 0.0f; return;
    case GLU_CULLING: *data = n->culling ? 1.0f : 0.0f; return;
    case GLU_SAMPLING_METHOD: *data = static_cast<GLfloat>(n->sampling_method); return;
    case GLU_SAMPLING_TOLERANCE: *data = n->sampling_tolerance; return;
    case GLU_PARAMETRIC_TOLERANCE: *data = n->parametric_tolerance; return;
    case GLU_U_STEP: *data = n->u_step; return;
    case GLU_V_STEP: *data = n->v_step; return;
    case GLU_DISPLAY_MODE: *data = static_cast<GLfloat>(n->display_mode); return;
    case GLU_NURBS_MODE: *data = static_cast<GLfloat>(n->nurbs_mode); return;
    default: n->post(GLU_INVALID_ENUM); return;
  }
}

void GLAPIENTRY gluNurbsCallback(GLUnurbs* n, GLenum which, _GLUfuncptr fn) {
  if (!n) return;
  if (which == GLU_NURBS_ERROR) {
    n->error = reinterpret_cast<void(GLAPIENTRY*)(GLenum)>(fn);
    return;
  }
  if (which < GLU_NURBS_BEGIN || which > GLU_NURBS_END_DATA) return n->post(GLU_INVALID_ENUM);
  n->callbacks[which - GLU_NURBS_BEGIN] = fn;
}

void GLAPIENTRY gluNurbsCallbackDataEXT(GLUnurbs* n, GLvoid* userData) {
  if (n) n->callback_data = userData;
}

void GLAPIENTRY gluNurbsCallbackData(GLUnurbs* n, GLvoid* userData) { gluNurbsCallbackDataEXT(n, userData); }

void GLAPIENTRY gluLoadSamplingMatrices(GLUnurbs* n, const GLfloat* model, const GLfloat* perspective,
                                        const GLint* view) {
  if (!n || !model || !perspective || !view) return;
  for (int i = 0; i < 16; ++i) n->model[i] = model[i], n->projection[i] = perspective[i];
  for (int i = 0; i < 4; ++i) n->viewport[i] = view[i];
  nurbs::load_matrices(n->sampling, model, perspective, view);
}

void GLAPIENTRY gluBeginCurve(GLUnurbs* n) {
  if (!n) return;
  if (n->in_curve) {
    n->nurbs_error(6);  // gluEndCurve() must follow gluBeginCurve(): libGLU ends the open one
    gluEndCurve(n);
  }
  n->in_curve = 1;
  n->curve_type = GLUnurbs::CurveType::None;
  if (n->in_trim) {
    n->trim_has_curve = true;
  } else {
    n->curve_maps.clear();
    begin_render(n);
  }
}

void GLAPIENTRY gluEndCurve(GLUnurbs* n) {
  if (!n) return;
  if (!n->in_curve) return n->nurbs_error(7);  // gluBeginCurve() must precede gluEndCurve()
  n->in_curve = 0;
  if (n->in_trim) return;
  if (n->data_valid) {
    if (n->curve_type == GLUnurbs::CurveType::Nurbs) {
      if (n->nurbs_mode == GLU_NURBS_RENDERER) {
        nurbs::draw_curve(n->sampling, n->curve_maps);
      } else {
        const nurbs::Callbacks cb = callbacks_of(n);
        nurbs::draw_curve(n->sampling, n->curve_maps, &cb);
      }
    } else {
      // No map accepted (every knot vector rejected), or piecewise linear pieces:
      // libGLU draws nothing and reports that it cannot draw pwl curves.
      n->nurbs_error(9);
    }
  }
  n->curve_maps.clear();
}

void GLAPIENTRY gluBeginSurface(GLUnurbs* n) {
  if (!n) return;
  if (n->in_surface) {
    n->nurbs_error(27);  // gluEndSurface() must follow gluBeginSurface(): libGLU ends the open one
    gluEndSurface(n);
  }
  n->in_surface = 1;
  n->surface_maps.clear();
  n->trims.clear();
  begin_render(n);
}

void GLAPIENTRY gluEndSurface(GLUnurbs* n) {
  if (!n) return;
  if (n->in_trim) {
    n->nurbs_error(12);  // gluEndTrim() must precede gluEndSurface()
    gluEndTrim(n);
  }
  if (!n->in_surface) return n->nurbs_error(13);  // gluBeginSurface() must precede gluEndSurface()
  n->in_surface = 0;
  if (n->data_valid) {
    const nurbs::Display d = n->display_mode == GLU_OUTLINE_POLYGON ? nurbs::Display::OutlinePolygon
                             : n->display_mode == GLU_OUTLINE_PATCH ? nurbs::Display::OutlinePatch
                                                                     : nurbs::Display::Fill;
    if (n->nurbs_mode == GLU_NURBS_RENDERER) {
      nurbs::draw_surface(n->sampling, d, n->surface_maps, n->trims);
    } else {
      const nurbs::Callbacks cb = callbacks_of(n);
      nurbs::draw_surface(n->sampling, d, n->surface_maps, n->trims, &cb);
    }
  }
  n->surface_maps.clear();
  n->trims.clear();
}

void GLAPIENTRY gluBeginTrim(GLUnurbs* n) {
  if (!n) return;
  if (!n->in_surface) {
    n->nurbs_error(15);  // gluBeginSurface() must precede gluBeginTrim(): libGLU opens one
    gluBeginSurface(n);
    n->in_surface = 2;
  }
  if (n->in_trim) {
    n->nurbs_error(16);  // gluEndTrim() must follow gluBeginTrim()
    gluEndTrim(n);
  }
  n->in_trim = true;
  n->trim_has_curve = false;
  n->trims.emplace_back();
}

void GLAPIENTRY gluEndTrim(GLUnurbs* n) {
  if (!n) return;
  if (!n->in_trim) return n->nurbs_error(17);  // gluBeginTrim() must precede gluEndTrim()
  n->in_trim = false;
  if (!n->trim_has_curve) {
    n->nurbs_error(18);  // a trim with no curve: the surface is not drawn
    n->data_valid = false;
  }
}

}  // extern "C"

namespace {

// libGLU's do_nurbscurve and do_pwlcurve: a piece outside gluBeginCurve is a curve of
// its own; the pieces of one curve are all NURBS or all piecewise linear. False when
// the piece is refused (the error reported); `opened` says to close the curve after.
bool begin_piece(GLUnurbs* n, GLUnurbs::CurveType type, bool& opened) {
  opened = !n->in_curve;
  if (opened) {
    gluBeginCurve(n);
    n->in_curve = 2;
  }
  if (n->curve_type == GLUnurbs::CurveType::None) {
    n->curve_type = type;
  } else if (n->curve_type != type) {
    n->nurbs_error(type == GLUnurbs::CurveType::Nurbs ? 24 : 21);  // mixed NURBS and pwl pieces
    n->data_valid = false;
    return false;
  }
  return true;
}

}  // namespace

extern "C" {

void GLAPIENTRY gluNurbsCurve(GLUnurbs* n, GLint knotCount, GLfloat* knots, GLint stride, GLfloat* control,
                              GLint order, GLenum type) {
  if (!n) return;
  // libGLU's order of checks; a bad type, control array or stride invalidates the
  // curve or surface, a rejected knot vector drops this map alone.
  int e = 0;
  if (!known_map_type(type) && type != GLU_MAP1_TRIM_2 && type != GLU_MAP1_TRIM_3) e = 35;
  else if (!control) e = 36;
  else if (stride < 0) e = 34;
  if (e) {
    n->data_valid = false;
    return n->nurbs_error(e);
  }
  if ((e = knotCount < 0 ? 33 : validate_knots(knotCount, knots, order))) return n->nurbs_error(e);
  bool opened = false;
  if (begin_piece(n, GLUnurbs::CurveType::Nurbs, opened)) {
    if ((type == GLU_MAP1_TRIM_2 || type == GLU_MAP1_TRIM_3) && n->in_trim && !n->trims.empty()) {
      nurbs::Quilt q;
      q.type = type;
      q.ncoords = type == GLU_MAP1_TRIM_3 ? 3 : 2;
      q.rational = type == GLU_MAP1_TRIM_3;
      if (nurbs::make_curve_quilt(q, knots, knotCount, control, stride, order))
        n->trims.back().push_back({true, std::move(q), {}});
    } else if (is_map1(type) && !n->in_trim) {
      nurbs::Quilt q;
      q.type = type;
      map_layout(type, q.ncoords, q.rational);
      if (nurbs::make_curve_quilt(q, knots, knotCount, control, stride, order)) n->curve_maps.push_back(std::move(q));
    }
  }
  if (opened) gluEndCurve(n);
}

void GLAPIENTRY gluNurbsSurface(GLUnurbs* n, GLint sKnotCount, GLfloat* sKnots, GLint tKnotCount, GLfloat* tKnots,
                                GLint sStride, GLint tStride, GLfloat* control, GLint sOrder, GLint tOrder,
                                GLenum type) {
  if (!n) return;
  int e = 0;
  if (!known_map_type(type)) e = 35;
  else if (sStride < 0 || tStride < 0) e = 34;
  else if (!control) e = 36;
  if (e) {
    n->data_valid = false;
    return n->nurbs_error(e);
  }
  if (sKnotCount < 0 || tKnotCount < 0) return n->nurbs_error(33);
  if ((e = validate_knots(sKnotCount, sKnots, sOrder)) || (e = validate_knots(tKnotCount, tKnots, tOrder)))
    return n->nurbs_error(e);
  // A lone gluNurbsSurface is a surface of its own (libGLU's do_nurbssurface).
  const bool opened = !n->in_surface;
  if (opened) {
    gluBeginSurface(n);
    n->in_surface = 2;
  }
  nurbs::Quilt q;
  q.type = type;
  map_layout(type, q.ncoords, q.rational);
  if (!is_map1(type) &&
      nurbs::make_surface_quilt(q, sKnots, sKnotCount, tKnots, tKnotCount, control, sStride, tStride, sOrder, tOrder))
    n->surface_maps.push_back(std::move(q));
  if (n->in_surface == 2) gluEndSurface(n);
}

void GLAPIENTRY gluPwlCurve(GLUnurbs* n, GLint count, GLfloat* data, GLint stride, GLenum type) {
  if (!n) return;
  // libGLU's checks, each invalidating the surface; a map type other than the trims'
  // is "pwl curve must be GLU_MAP1_TRIM_2 or GLU_MAP1_TRIM_3".
  int e = 0;
  if (!known_map_type(type) && type != GLU_MAP1_TRIM_2 && type != GLU_MAP1_TRIM_3) e = 35;
  else if (type != GLU_MAP1_TRIM_2 && type != GLU_MAP1_TRIM_3) e = 22;
  else if (count < 0) e = 33;
  else if (stride < 0) e = 34;
  else if (!data) e = 36;
  if (e) {
    n->data_valid = false;
    return n->nurbs_error(e);
  }
  if (!n->in_trim) return n->nurbs_error(19);  // gluBeginTrim() must precede gluPwlCurve()
  bool opened = false;
  if (begin_piece(n, GLUnurbs::CurveType::Pwl, opened) && !n->trims.empty()) {
    nurbs::TrimCurve c;
    nurbs::append_pwl(c.pwl, data, count, stride, type == GLU_MAP1_TRIM_3);
    n->trims.back().push_back(std::move(c));
  }
  if (opened) gluEndCurve(n);
}

}  // extern "C"
