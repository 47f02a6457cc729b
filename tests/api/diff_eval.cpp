// Differential sequences of the evaluators (GL 1.5 § 5.1): glMap errors and glGetMap,
// the grids and GL_EVAL_BIT, and the evaluated vertices themselves read back through
// feedback (every target that feedback shows, every mesh mode, GL_AUTO_NORMAL through
// lighting), compared value for value with Mesa. Compiled twice (diff_util.hpp).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "diff_util.hpp"

#include <cmath>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

void log_map(Log& log, const std::string& label, GLenum target, int coeffs) {
  GLfloat f[128];
  GLdouble d[128];
  GLint i[128];
  for (int k = 0; k < 128; ++k) {
    f[k] = kFloatSentinel;
    d[k] = kFloatSentinel;
    i[k] = kIntSentinel;
  }
  glGetMapfv(target, GL_ORDER, f);
  glGetMapiv(target, GL_DOMAIN, i);
  glGetMapdv(target, GL_DOMAIN, d + 4);
  log.floats(label + " order", f, 2);
  log.integers(label + " domain (i)", i, 4);
  log.doubles(label + " domain (d)", d + 4, 4);
  glGetMapfv(target, GL_COEFF, f);
  glGetMapiv(target, GL_COEFF, i);
  log.floats(label + " coefficients", f, coeffs + 1);
  log.integers(label + " coefficients (i)", i, coeffs + 1);
  err(log, label + " queries");
}

// Feedback of `draw` in GL_3D_COLOR (positions and colours of the evaluated vertices).
template <typename Draw>
void feedback_of(Log& log, const std::string& label, int size, Draw draw) {
  std::vector<GLfloat> buf(static_cast<std::size_t>(size) + 4, -7777.0f);
  glFeedbackBuffer(size, GL_3D_COLOR, buf.data());
  glRenderMode(GL_FEEDBACK);
  draw();
  const GLint n = glRenderMode(GL_RENDER);
  err(log, label + ": errors");
  log.integer(label + ": values", n);
  log.floats(label + ": buffer", buf.data(), static_cast<int>(buf.size())).within(1e-4);
}

void view() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
}

}  // namespace

void eval_errors_and_queries(Env& env) {
  Log& log = env.log;
  const GLenum targets1[] = {GL_MAP1_VERTEX_3,         GL_MAP1_VERTEX_4,         GL_MAP1_INDEX,
                             GL_MAP1_COLOR_4,          GL_MAP1_NORMAL,           GL_MAP1_TEXTURE_COORD_1,
                             GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4};
  const GLenum targets2[] = {GL_MAP2_VERTEX_3,         GL_MAP2_VERTEX_4,         GL_MAP2_INDEX,
                             GL_MAP2_COLOR_4,          GL_MAP2_NORMAL,           GL_MAP2_TEXTURE_COORD_1,
                             GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4};
  const int comps[] = {3, 4, 1, 4, 3, 1, 2, 3, 4};
  for (int t = 0; t < 9; ++t) {
    log_map(log, "default map1 " + hex(targets1[t]), targets1[t], comps[t]);
    log_map(log, "default map2 " + hex(targets2[t]), targets2[t], comps[t]);
  }
  GLfloat pts[200];
  for (int k = 0; k < 200; ++k) pts[k] = 0.25f * static_cast<float>(k % 17) - 1.3f;
  MGL_CALL(log, glMap1f(GL_MAP1_VERTEX_3, 1.0f, 1.0f, 3, 4, pts));
  MGL_CALL(log, glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 0, pts));
  MGL_CALL(log, glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 31, pts));
  MGL_CALL(log, glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 2, 4, pts));
  MGL_CALL(log, glMap1f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, pts));
  MGL_CALL(log, glMap1f(GL_TEXTURE_2D, 0.0f, 1.0f, 3, 4, pts));
  MGL_CALL(log, glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 2.0f, 2.0f, 12, 4, pts));
  MGL_CALL(log, glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 0, pts));
  MGL_CALL(log, glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 2, 4, 0.0f, 1.0f, 12, 4, pts));
  MGL_CALL(log, glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 1, 4, pts));
  MGL_CALL(log, glMap2f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, 0.0f, 1.0f, 8, 2, pts));
  glActiveTexture(GL_TEXTURE1);
  MGL_CALL(log, glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, pts));
  MGL_CALL(log, glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 2, 0.0f, 1.0f, 6, 2, pts));
  glActiveTexture(GL_TEXTURE0);
  MGL_CALL(log, glMap1f(GL_MAP1_TEXTURE_COORD_2, -2.0f, 3.5f, 5, 7, pts));
  log_map(log, "map1 texcoord 2, stride 5", GL_MAP1_TEXTURE_COORD_2, 14);
  const GLdouble dpts[] = {0.5, 1.5, -2.5, 3.49, 4.51, 5.5, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0};
  MGL_CALL(log, glMap2d(GL_MAP2_COLOR_4, 0.25, 1.75, 8, 2, -1.5, 2.5, 4, 2, dpts));
  log_map(log, "map2 colour from doubles", GL_MAP2_COLOR_4, 16);
  MGL_CALL(log, glMap2f(GL_MAP2_VERTEX_4, 0.0f, 2.0f, 4, 3, 0.0f, 1.0f, 12, 5, pts));
  log_map(log, "map2 vertex 4, 5 x 3", GL_MAP2_VERTEX_4, 60);
  GLfloat f[4];
  MGL_CALL(log, glGetMapfv(GL_TEXTURE_2D, GL_ORDER, f));
  MGL_CALL(log, glGetMapfv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, f));
  // Grids.
  query_float(log, "GL_MAP1_GRID_DOMAIN default", GL_MAP1_GRID_DOMAIN, 2);
  query_int(log, "GL_MAP1_GRID_SEGMENTS default", GL_MAP1_GRID_SEGMENTS, 1);
  query_float(log, "GL_MAP2_GRID_DOMAIN default", GL_MAP2_GRID_DOMAIN, 4);
  query_int(log, "GL_MAP2_GRID_SEGMENTS default", GL_MAP2_GRID_SEGMENTS, 2);
  MGL_CALL(log, glMapGrid1f(0, 0.0f, 1.0f));
  MGL_CALL(log, glMapGrid2f(3, 0.0f, 1.0f, 0, 0.0f, 1.0f));
  MGL_CALL(log, glMapGrid2f(-1, 0.0f, 1.0f, 3, 0.0f, 1.0f));
  MGL_CALL(log, glMapGrid1d(7, -0.5, 2.5));
  MGL_CALL(log, glMapGrid2d(5, 0.1, 0.9, 6, -1.0, 3.0));
  query_float(log, "GL_MAP1_GRID_DOMAIN", GL_MAP1_GRID_DOMAIN, 2);
  query_int(log, "GL_MAP1_GRID_SEGMENTS", GL_MAP1_GRID_SEGMENTS, 1);
  query_float(log, "GL_MAP2_GRID_DOMAIN", GL_MAP2_GRID_DOMAIN, 4);
  query_int(log, "GL_MAP2_GRID_SEGMENTS", GL_MAP2_GRID_SEGMENTS, 2);
  query_int(log, "GL_MAX_EVAL_ORDER", GL_MAX_EVAL_ORDER, 1);
  MGL_CALL(log, glEvalMesh1(GL_FILL, 0, 3));
  MGL_CALL(log, glEvalMesh2(GL_LINE_STRIP, 0, 3, 0, 3));
  glBegin(GL_POINTS);
  MGL_CALL(log, glEvalMesh1(GL_POINT, 0, 3));
  MGL_CALL(log, glMapGrid1f(3, 0.0f, 1.0f));
  MGL_CALL(log, glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, pts));
  glEnd();
  err(log, "glEnd");
  // GL_EVAL_BIT: the enables, GL_AUTO_NORMAL and the grids; not the maps.
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glPushAttrib(GL_EVAL_BIT);
  glDisable(GL_MAP2_VERTEX_3);
  glDisable(GL_AUTO_NORMAL);
  glEnable(GL_MAP1_NORMAL);
  glMapGrid1f(2, 5.0f, 6.0f);
  glMapGrid2f(2, 5.0f, 6.0f, 3, 7.0f, 8.0f);
  glMap1f(GL_MAP1_TEXTURE_COORD_2, 7.0f, 9.0f, 2, 3, pts);
  glPopAttrib();
  err(log, "push/pop GL_EVAL_BIT");
  log.flag("GL_MAP2_VERTEX_3 restored", glIsEnabled(GL_MAP2_VERTEX_3));
  log.flag("GL_AUTO_NORMAL restored", glIsEnabled(GL_AUTO_NORMAL));
  log.flag("GL_MAP1_NORMAL restored", glIsEnabled(GL_MAP1_NORMAL));
  query_float(log, "GL_MAP1_GRID_DOMAIN restored", GL_MAP1_GRID_DOMAIN, 2);
  query_float(log, "GL_MAP2_GRID_DOMAIN restored", GL_MAP2_GRID_DOMAIN, 4);
  query_int(log, "GL_MAP2_GRID_SEGMENTS restored", GL_MAP2_GRID_SEGMENTS, 2);
  log_map(log, "map1 texcoord 2 kept", GL_MAP1_TEXTURE_COORD_2, 6);
  // The current values are not changed by evaluation.
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, pts);
  glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, pts);
  glMap1f(GL_MAP1_NORMAL, 0.0f, 1.0f, 3, 2, pts);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glEnable(GL_MAP1_NORMAL);
  glBegin(GL_POINTS);
  glEvalCoord1f(0.3f);
  glEnd();
  glEvalCoord1f(0.6f);  // outside glBegin/glEnd
  query_float(log, "GL_CURRENT_COLOR after evaluation", GL_CURRENT_COLOR, 4);
  query_float(log, "GL_CURRENT_NORMAL after evaluation", GL_CURRENT_NORMAL, 3);
  err(log, "end");
}

void eval_feedback_values(Env& env) {
  Log& log = env.log;
  view();
  GLfloat cubic[5][4] = {{-1.2f, -0.8f, 0.0f, 1.0f},
                         {-0.4f, 1.4f, 0.3f, 0.8f},
                         {0.5f, -1.3f, -0.2f, 1.3f},
                         {1.2f, 0.9f, 0.1f, 1.0f},
                         {0.9f, 0.2f, 0.6f, 0.7f}};
  const GLfloat colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0.2f, 0.4f, 1, 1}};
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 4, 5, &cubic[0][0]);
  glMap1f(GL_MAP1_COLOR_4, -1.0f, 2.0f, 4, 3, &colors[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glMapGrid1f(17, 0.05f, 0.95f);
  feedback_of(log, "EvalMesh1 LINE and POINT", 2000, [] {
    glEvalMesh1(GL_LINE, 0, 17);
    glEvalMesh1(GL_POINT, 3, 11);
  });
  glMap1f(GL_MAP1_VERTEX_4, 0.5f, 1.5f, 4, 5, &cubic[0][0]);
  glEnable(GL_MAP1_VERTEX_4);
  feedback_of(log, "rational curve by EvalCoord1 and EvalPoint1", 2000, [] {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 13; ++i) glEvalCoord1f(0.5f + static_cast<float>(i) / 13.0f);
    glEnd();
    glBegin(GL_POINTS);
    for (int i = 0; i <= 17; ++i) glEvalPoint1(i);
    glEnd();
  });
  glDisable(GL_MAP1_VERTEX_4);
  glDisable(GL_MAP1_VERTEX_3);
  glDisable(GL_MAP1_COLOR_4);
  // Surfaces of every order pair branch, with a colour map; mesh modes.
  const int orders[5][2] = {{4, 4}, {3, 5}, {5, 3}, {2, 4}, {1, 3}};
  for (const auto& o : orders) {
    const int uo = o[0], vo = o[1];
    std::vector<GLfloat> cp(static_cast<std::size_t>(uo * vo * 4));
    for (int i = 0; i < uo; ++i)
      for (int j = 0; j < vo; ++j) {
        GLfloat* q = &cp[static_cast<std::size_t>((i * vo + j) * 4)];
        const float w = 1.0f + 0.25f * static_cast<float>((i + 2 * j) % 3);
        q[0] = w * (-1.0f + 2.0f * static_cast<float>(j) / static_cast<float>(vo > 1 ? vo - 1 : 1));
        q[1] = w * (-1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(uo > 1 ? uo - 1 : 1));
        q[2] = w * 0.5f * std::sin(static_cast<float>(i * 3 + j));
        q[3] = w;
      }
    const std::string name = std::to_string(uo) + "x" + std::to_string(vo);
    const GLfloat corner_colors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 0.5f}}};
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &corner_colors[0][0][0]);
    glEnable(GL_MAP2_COLOR_4);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 4 * vo, uo, 0.0f, 1.0f, 4, vo, cp.data());
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(5, 0.0f, 1.0f, 4, 0.0f, 1.0f);
    feedback_of(log, "surface " + name + " FILL, LINE, POINT", 6000, [] {
      glEvalMesh2(GL_FILL, 0, 5, 0, 4);
      glEvalMesh2(GL_LINE, 1, 4, 0, 3);
      glEvalMesh2(GL_POINT, 0, 2, 1, 3);
    });
    glMap2f(GL_MAP2_VERTEX_4, -1.0f, 1.0f, 4 * vo, uo, 2.0f, 3.0f, 4, vo, cp.data());
    glEnable(GL_MAP2_VERTEX_4);
    glMapGrid2f(6, -1.0f, 1.0f, 3, 2.0f, 3.0f);
    feedback_of(log, "rational surface " + name, 6000, [] { glEvalMesh2(GL_FILL, 0, 6, 0, 3); });
    glDisable(GL_MAP2_VERTEX_4);
    // GL_AUTO_NORMAL: the normals show through lighting, the positions through de
    // Casteljau. Not for order 1: Mesa's construction then reads past the control
    // points (m_eval.c indexes a second row), so its results are whatever lies there.
    if (uo == 1) continue;
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    feedback_of(log, "rational surface " + name + ", auto normal, lit", 6000, [] {
      glEvalMesh2(GL_FILL, 0, 6, 0, 3);
      glBegin(GL_POINTS);
      glEvalPoint2(2, 1);
      glEvalCoord2f(0.3f, 2.7f);
      glEnd();
    });
    glDisable(GL_MAP2_VERTEX_4);
    feedback_of(log, "surface " + name + ", auto normal, lit", 6000, [] { glEvalMesh2(GL_FILL, 0, 6, 0, 3); });
    glDisable(GL_LIGHTING);
    glDisable(GL_AUTO_NORMAL);
  }
  // In a display list.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMapGrid2f(3, 0.0f, 1.0f, 3, 0.0f, 1.0f);
  glEvalMesh2(GL_FILL, 0, 3, 0, 3);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.5f, 0.5f);
  glEvalPoint2(1, 2);
  glEnd();
  glEndList();
  feedback_of(log, "in a display list", 4000, [list] { glCallList(list); });
  glDeleteLists(list, 1);
  err(log, "end");
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
