// NURBS objects (GLU 1.3 § 7) without geometry: evaluating and drawing curves and
// surfaces awaits GL evaluators (issue #16). What exists: the objects, every property
// with libGLU's defaults, validation and queries; the callbacks and callback data;
// gluLoadSamplingMatrices; the begin/end nesting of curves, surfaces and trims and the
// checks of curve and surface arguments, reported through GLU_NURBS_ERROR with
// libGLU's numbered errors (GLU_NURBS_ERROR1 + n - 1, texts in gluErrorString).
// A valid curve or surface draws nothing; this is not a finished NURBS renderer.
// partial: gluNurbsCurve, gluNurbsSurface, gluPwlCurve: the geometry is checked but not evaluated or drawn
#include <GL/gl.h>
#include <GL/glu.h>

#include <new>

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

  bool in_curve = false, in_surface = false, in_trim = false;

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
  if (knots[count - 1 - (order - 1)] == knots[order - 1]) return 3;  // valid knot range is empty
  for (GLint i = 0; i + 1 < count; ++i)
    if (knots[i] > knots[i + 1]) return 4;  // decreasing knot sequence
  // Multiplicity above the order, ignoring the ends.
  for (GLint i = 1, run = 1; i < count - 1; ++i) {
    run = knots[i] == knots[i - 1] ? run + 1 : 1;
    if (run > order) return 5;
  }
  return 0;
}

}  // namespace

extern "C" {

GLUnurbs* GLAPIENTRY gluNewNurbsRenderer(void) { return new (std::nothrow) GLUnurbs; }

void GLAPIENTRY gluDeleteNurbsRenderer(GLUnurbs* nurb) { delete nurb; }

void GLAPIENTRY gluNurbsProperty(GLUnurbs* n, GLenum property, GLfloat value) {
  if (!n) return;
  switch (property) {
    case GLU_AUTO_LOAD_MATRIX: n->auto_load_matrix = value != 0.0f; return;
    case GLU_CULLING: n->culling = value != 0.0f; return;
    case GLU_SAMPLING_METHOD:
      if (value == GLU_PATH_LENGTH || value == GLU_PARAMETRIC_ERROR || value == GLU_DOMAIN_DISTANCE) {
        n->sampling_method = static_cast<GLenum>(value);
      } else if (value == GLU_OBJECT_PARAMETRIC_ERROR || value == GLU_OBJECT_PATH_LENGTH) {
        n->sampling_method = static_cast<GLenum>(value);
        n->auto_load_matrix = false;  // object-space sampling needs no matrices
      } else {
        n->post(GLU_INVALID_VALUE);
      }
      return;
    case GLU_SAMPLING_TOLERANCE:
      if (!(value > 0.0f)) return n->nurbs_error(26);  // invalid property
      n->sampling_tolerance = value;
      return;
    case GLU_PARAMETRIC_TOLERANCE:
      if (!(value > 0.0f)) return n->nurbs_error(26);
      n->parametric_tolerance = value;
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
      return;
    case GLU_V_STEP:
      if (!(value >= 1.0f)) return n->nurbs_error(26);
      n->v_step = value;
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
}

void GLAPIENTRY gluBeginCurve(GLUnurbs* n) {
  if (!n) return;
  if (n->in_curve) return n->nurbs_error(6);  // gluEndCurve() must follow gluBeginCurve()
  n->in_curve = true;
}

void GLAPIENTRY gluEndCurve(GLUnurbs* n) {
  if (!n) return;
  if (!n->in_curve) return n->nurbs_error(7);  // gluBeginCurve() must precede gluEndCurve()
  n->in_curve = false;
}

void GLAPIENTRY gluBeginSurface(GLUnurbs* n) {
  if (!n) return;
  if (n->in_surface) return n->nurbs_error(27);  // gluEndSurface() must follow gluBeginSurface()
  n->in_surface = true;
}

void GLAPIENTRY gluEndSurface(GLUnurbs* n) {
  if (!n) return;
  if (n->in_trim) {
    n->nurbs_error(12);  // gluEndTrim() must precede gluEndSurface()
    n->in_trim = false;
  }
  if (!n->in_surface) return n->nurbs_error(13);  // gluBeginSurface() must precede gluEndSurface()
  n->in_surface = false;
}

void GLAPIENTRY gluBeginTrim(GLUnurbs* n) {
  if (!n) return;
  if (n->in_trim) return n->nurbs_error(16);  // gluEndTrim() must follow gluBeginTrim()
  if (!n->in_surface) return n->nurbs_error(15);  // gluBeginSurface() must precede gluBeginTrim()
  n->in_trim = true;
}

void GLAPIENTRY gluEndTrim(GLUnurbs* n) {
  if (!n) return;
  if (!n->in_trim) return n->nurbs_error(17);  // gluBeginTrim() must precede gluEndTrim()
  n->in_trim = false;
}

void GLAPIENTRY gluNurbsCurve(GLUnurbs* n, GLint knotCount, GLfloat* knots, GLint stride, GLfloat* control,
                              GLint order, GLenum type) {
  if (!n) return;
  if (!known_map_type(type) && type != GLU_MAP1_TRIM_2 && type != GLU_MAP1_TRIM_3) return n->nurbs_error(35);
  if (knotCount < 0) return n->nurbs_error(33);
  if (stride < 0) return n->nurbs_error(34);
  if (!control) return n->nurbs_error(36);
  if (const int e = validate_knots(knotCount, knots, order)) return n->nurbs_error(e);
  // Evaluation and drawing await GL evaluators (issue #16).
}

void GLAPIENTRY gluNurbsSurface(GLUnurbs* n, GLint sKnotCount, GLfloat* sKnots, GLint tKnotCount, GLfloat* tKnots,
                                GLint sStride, GLint tStride, GLfloat* control, GLint sOrder, GLint tOrder,
                                GLenum type) {
  if (!n) return;
  if (!known_map_type(type)) return n->nurbs_error(35);
  if (sKnotCount < 0 || tKnotCount < 0) return n->nurbs_error(33);
  if (sStride < 0 || tStride < 0) return n->nurbs_error(34);
  if (!control) return n->nurbs_error(36);
  if (const int e = validate_knots(sKnotCount, sKnots, sOrder)) return n->nurbs_error(e);
  if (const int e = validate_knots(tKnotCount, tKnots, tOrder)) return n->nurbs_error(e);
  // Evaluation and drawing await GL evaluators (issue #16).
}

void GLAPIENTRY gluPwlCurve(GLUnurbs* n, GLint count, GLfloat* data, GLint stride, GLenum type) {
  if (!n) return;
  if (type != GLU_MAP1_TRIM_2 && type != GLU_MAP1_TRIM_3) return n->nurbs_error(35);
  if (count < 0) return n->nurbs_error(33);
  if (stride < 0) return n->nurbs_error(34);
  if (!data) return n->nurbs_error(36);
  if (!n->in_trim) return n->nurbs_error(19);  // gluBeginTrim() must precede gluPwlCurve()
}

}  // extern "C"
