// NURBS objects against Debian's libGLU: property defaults, setting and querying,
// callbacks, and the errors of bad properties, bad nesting and bad curve arguments.
// The geometry is compared by glu_nurbs_geometry_test.cpp.
#include "gl_recorder.hpp"

#include <GL/glu.h>

#include <catch2/catch.hpp>

#include <vector>

struct MglNurbs;
extern "C" {
MglNurbs* mgluNewNurbsRenderer(void);
void mgluDeleteNurbsRenderer(MglNurbs*);
void mgluNurbsProperty(MglNurbs*, GLenum, GLfloat);
void mgluGetNurbsProperty(MglNurbs*, GLenum, GLfloat*);
void mgluNurbsCallback(MglNurbs*, GLenum, _GLUfuncptr);
void mgluBeginCurve(MglNurbs*);
void mgluEndCurve(MglNurbs*);
void mgluBeginSurface(MglNurbs*);
void mgluEndSurface(MglNurbs*);
void mgluBeginTrim(MglNurbs*);
void mgluEndTrim(MglNurbs*);
void mgluNurbsCurve(MglNurbs*, GLint, GLfloat*, GLint, GLfloat*, GLint, GLenum);
}

namespace {

std::vector<double>* g_log = nullptr;
void GLAPIENTRY on_nurbs_error(GLenum e) { g_log->push_back(-static_cast<double>(e)); }

template <class N, class Api>
std::vector<double> session(const Api& api) {
  std::vector<double> log;
  g_log = &log;
  mgl::glu_test::Recording rec;  // libGLU's NURBS queries GL matrices: answered with zeros
  mgl::glu_test::record_into(&rec);
  N* n = api.create();
  api.callback(n, GLU_NURBS_ERROR, reinterpret_cast<_GLUfuncptr>(&on_nurbs_error));
  const GLenum props[] = {GLU_AUTO_LOAD_MATRIX, GLU_CULLING,      GLU_SAMPLING_METHOD, GLU_SAMPLING_TOLERANCE,
                          GLU_PARAMETRIC_TOLERANCE, GLU_U_STEP, GLU_V_STEP,          GLU_DISPLAY_MODE,
                          GLU_NURBS_MODE};
  auto dump = [&] {
    for (GLenum p : props) {
      GLfloat v = -1;
      api.get(n, p, &v);
      log.push_back(v);
    }
  };
  dump();
  api.set(n, GLU_CULLING, 1);
  api.set(n, GLU_SAMPLING_TOLERANCE, 25);
  api.set(n, GLU_PARAMETRIC_TOLERANCE, 0.25f);
  api.set(n, GLU_U_STEP, 20);
  api.set(n, GLU_V_STEP, 30);
  api.set(n, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
  api.set(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
  api.set(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
  dump();
  api.set(n, GLU_SAMPLING_METHOD, GLU_OBJECT_PATH_LENGTH);  // turns matrix loading off
  dump();
  api.set(n, GLU_DISPLAY_MODE, 12345);      // invalid value
  api.set(n, GLU_SAMPLING_METHOD, 12345);   // invalid value
  api.set(n, GLU_NURBS_MODE, 12345);        // invalid enum
  api.set(n, 12345, 1);                     // invalid enum
  GLfloat v = -1;
  api.get(n, 12345, &v);
  log.push_back(v);
  api.callback(n, 12345, nullptr);
  dump();
  // Nesting.
  api.end_curve(n);
  api.end_surface(n);
  api.end_trim(n);
  // Curve arguments with no curve begun are checked first for the type.
  GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1}, ctl[12] = {};
  api.curve(n, 8, knots, 3, ctl, 4, 12345);
  api.destroy(n);
  mgl::glu_test::record_into(nullptr);
  g_log = nullptr;
  return log;
}

struct DebianNurbs {
  GLUnurbs* create() const { return gluNewNurbsRenderer(); }
  void destroy(GLUnurbs* n) const { gluDeleteNurbsRenderer(n); }
  void callback(GLUnurbs* n, GLenum w, _GLUfuncptr f) const { gluNurbsCallback(n, w, f); }
  void set(GLUnurbs* n, GLenum p, GLfloat v) const { gluNurbsProperty(n, p, v); }
  void get(GLUnurbs* n, GLenum p, GLfloat* v) const { gluGetNurbsProperty(n, p, v); }
  void end_curve(GLUnurbs* n) const { gluEndCurve(n); }
  void end_surface(GLUnurbs* n) const { gluEndSurface(n); }
  void end_trim(GLUnurbs* n) const { gluEndTrim(n); }
  void curve(GLUnurbs* n, GLint kc, GLfloat* k, GLint s, GLfloat* c, GLint o, GLenum t) const {
    gluNurbsCurve(n, kc, k, s, c, o, t);
  }
};
struct OurNurbs {
  MglNurbs* create() const { return mgluNewNurbsRenderer(); }
  void destroy(MglNurbs* n) const { mgluDeleteNurbsRenderer(n); }
  void callback(MglNurbs* n, GLenum w, _GLUfuncptr f) const { mgluNurbsCallback(n, w, f); }
  void set(MglNurbs* n, GLenum p, GLfloat v) const { mgluNurbsProperty(n, p, v); }
  void get(MglNurbs* n, GLenum p, GLfloat* v) const { mgluGetNurbsProperty(n, p, v); }
  void end_curve(MglNurbs* n) const { mgluEndCurve(n); }
  void end_surface(MglNurbs* n) const { mgluEndSurface(n); }
  void end_trim(MglNurbs* n) const { mgluEndTrim(n); }
  void curve(MglNurbs* n, GLint kc, GLfloat* k, GLint s, GLfloat* c, GLint o, GLenum t) const {
    mgluNurbsCurve(n, kc, k, s, c, o, t);
  }
};

}  // namespace

TEST_CASE("nurbs: properties, callbacks and errors as libGLU's", "[glu][nurbs]") {
  const auto a = session<GLUnurbs>(DebianNurbs{});
  const auto b = session<MglNurbs>(OurNurbs{});
  INFO("values and errors: " << a.size() << " vs " << b.size());
  std::size_t first = 0;
  while (first < a.size() && first < b.size() && a[first] == b[first]) ++first;
  INFO("first difference at " << first << (first < a.size() ? ": libGLU " + std::to_string(a[first]) : "")
                              << (first < b.size() ? ", ours " + std::to_string(b[first]) : ""));
  CHECK(a == b);
  // 4 x 9 property values, the untouched value of an invalid query (-1), and 10
  // errors: 2 GLU_INVALID_VALUE, 4 GLU_INVALID_ENUM, GLU_NURBS_ERROR7, 13, 17, 35.
  int errors = 0;
  for (double v : a) errors += v < -1;
  CHECK(a.size() == 47);
  CHECK(errors == 10);
}
