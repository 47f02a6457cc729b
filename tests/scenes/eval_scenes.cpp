// Scenes for the evaluators (GL 1.5 § 5.1): Bezier curves and surfaces of every mesh
// mode, colour and normal maps, GL_AUTO_NORMAL on polynomial and rational surfaces,
// glEvalCoord and glEvalPoint inside glBegin/glEnd, and all of it in a display list.
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <cmath>

namespace {

void eval_view(const mgl::harness::SceneParams& p) {
  const double aspect = static_cast<double>(p.width) / static_cast<double>(p.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
  clear_to(0.05f, 0.05f, 0.1f);
  glEnable(GL_DEPTH_TEST);
}

// A 4 x 4 bicubic patch over [-1, 1]^2 with a bump and a dip.
void patch_points(GLfloat (&cp)[4][4][3]) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      cp[i][j][0] = -1.0f + 2.0f * static_cast<float>(j) / 3.0f;
      cp[i][j][1] = -1.0f + 2.0f * static_cast<float>(i) / 3.0f;
      const bool inner = (i == 1 || i == 2) && (j == 1 || j == 2);
      cp[i][j][2] = inner ? ((i == j) ? 1.2f : -0.8f) : 0.15f * static_cast<float>(i - j);
    }
}

void patch_colors(GLfloat (&c)[2][2][4]) {
  const GLfloat corner[4][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 4; ++k) c[i][j][k] = corner[i * 2 + j][k];
}

void lights() {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  const GLfloat diffuse[4] = {0.8f, 0.7f, 0.3f, 1.0f}, specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
}

}  // namespace

MGL_SCENE(eval_curves, "Bezier curves: vertex 3 and 4 maps, a colour map, EvalMesh1 LINE and POINT, EvalCoord1") {
  eval_view(p);
  glDisable(GL_DEPTH_TEST);
  const GLfloat cubic[4][3] = {{-1.2f, -0.8f, 0.0f}, {-0.4f, 1.4f, 0.3f}, {0.5f, -1.3f, -0.2f}, {1.2f, 0.9f, 0.1f}};
  const GLfloat colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0.2f, 0.4f, 1, 1}};
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &cubic[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 3, &colors[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glMapGrid1f(40, 0.0f, 1.0f);
  glEvalMesh1(GL_LINE, 0, 40);
  glPointSize(3.0f);
  glMapGrid1d(9, 0.1, 0.9);
  glEvalMesh1(GL_POINT, 0, 9);
  // A rational quadratic (a quarter circle) over a domain other than [0, 1], by EvalCoord.
  const GLdouble arc[3][4] = {{0.9, 0.0, 0.0, 1.0}, {0.6364, 0.6364, 0.0, 0.7071}, {0.0, 0.9, 0.0, 1.0}};
  glMap1d(GL_MAP1_VERTEX_4, 2.0, 5.0, 4, 3, &arc[0][0]);
  glEnable(GL_MAP1_VERTEX_4);
  glDisable(GL_MAP1_COLOR_4);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= 30; ++i) glEvalCoord1f(2.0f + 3.0f * static_cast<float>(i) / 30.0f);
  glEnd();
  glBegin(GL_POINTS);
  for (int i = 0; i <= 6; ++i) glEvalPoint1(i);
  glEnd();
}

MGL_SCENE(eval_surface_fill, "Bicubic Bezier surface, EvalMesh2 FILL with a bilinear colour map, depth tested") {
  eval_view(p);
  GLfloat cp[4][4][3];
  patch_points(cp);
  GLfloat colors[2][2][4];
  patch_colors(colors);
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &cp[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 4, 2, 0.0f, 1.0f, 8, 2, &colors[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glMapGrid2f(20, 0.0f, 1.0f, 16, 0.0f, 1.0f);
  glEvalMesh2(GL_FILL, 0, 20, 0, 16);
}

MGL_SCENE(eval_surface_modes, "Bezier surface: EvalMesh2 LINE and POINT over part of the grid, EvalPoint2") {
  eval_view(p);
  GLfloat cp[4][4][3];
  patch_points(cp);
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &cp[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glMapGrid2f(12, 0.0f, 1.0f, 10, 0.0f, 1.0f);
  glColor3f(0.9f, 0.8f, 0.2f);
  glEvalMesh2(GL_LINE, 0, 12, 0, 10);
  glColor3f(0.2f, 0.9f, 0.9f);
  glPointSize(2.0f);
  glEvalMesh2(GL_POINT, 2, 9, 1, 8);
  glColor3f(1.0f, 0.2f, 0.2f);
  glPointSize(4.0f);
  glBegin(GL_POINTS);
  for (int i = 0; i <= 12; i += 3) glEvalPoint2(i, i % 10);
  glEnd();
}

MGL_SCENE(eval_auto_normal, "Lit bicubic surface with GL_AUTO_NORMAL (de Casteljau), two-sided") {
  eval_view(p);
  lights();
  GLfloat cp[4][4][3];
  patch_points(cp);
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &cp[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(24, 0.0f, 1.0f, 24, 0.0f, 1.0f);
  glEvalMesh2(GL_FILL, 0, 24, 0, 24);
}

MGL_SCENE(eval_rational_orders, "Lit rational surfaces with GL_AUTO_NORMAL: orders 3x5, 5x3, 2x4, 2x2 and a normal map") {
  eval_view(p);
  lights();
  glEnable(GL_AUTO_NORMAL);
  // Order 3 in u, 5 in v, then 5 x 3 and 2 x 4: every branch of de Casteljau's construction.
  const int orders[4][2] = {{3, 5}, {5, 3}, {2, 4}, {2, 2}};
  for (int s = 0; s < 4; ++s) {
    const int uo = orders[s][0], vo = orders[s][1];
    GLfloat cp[5 * 5 * 4];
    for (int i = 0; i < uo; ++i)
      for (int j = 0; j < vo; ++j) {
        GLfloat* q = &cp[(i * vo + j) * 4];
        const float w = 1.0f + 0.3f * static_cast<float>((i + 2 * j) % 3);
        q[0] = w * (-0.45f + 0.9f * static_cast<float>(j) / static_cast<float>(vo - 1));
        q[1] = w * (-0.45f + 0.9f * static_cast<float>(i) / static_cast<float>(uo - 1));
        q[2] = w * 0.4f * std::sin(static_cast<float>(i * 3 + j));
        q[3] = w;
      }
    glPushMatrix();
    glTranslatef(s % 2 ? 0.5f : -0.5f, s / 2 ? 0.5f : -0.5f, 0.0f);
    glMap2f(GL_MAP2_VERTEX_4, 0.0f, 1.0f, 4 * vo, uo, 0.0f, 1.0f, 4, vo, cp);
    glEnable(GL_MAP2_VERTEX_4);
    glMapGrid2f(10, 0.0f, 1.0f, 10, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 10, 0, 10);
    glPopMatrix();
  }
  // A polynomial surface with its own normal map and no GL_AUTO_NORMAL.
  glDisable(GL_AUTO_NORMAL);
  glDisable(GL_MAP2_VERTEX_4);
  const GLfloat flat[2][2][3] = {{{-0.3f, -0.3f, 0.5f}, {0.3f, -0.3f, 0.5f}}, {{-0.3f, 0.3f, 0.5f}, {0.3f, 0.3f, 0.5f}}};
  const GLfloat normals[2][2][3] = {{{-0.6f, -0.6f, 0.5f}, {0.6f, -0.6f, 0.5f}}, {{-0.6f, 0.6f, 0.5f}, {0.6f, 0.6f, 0.5f}}};
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &flat[0][0][0]);
  glMap2f(GL_MAP2_NORMAL, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &normals[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_NORMAL);
  glEnable(GL_NORMALIZE);
  glMapGrid2f(8, 0.0f, 1.0f, 8, 0.0f, 1.0f);
  glEvalMesh2(GL_FILL, 0, 8, 0, 8);
}

MGL_SCENE(eval_in_list, "Evaluators compiled into a display list: glMap2, glMapGrid2, glEvalMesh2, glEvalCoord2") {
  eval_view(p);
  GLfloat cp[4][4][3];
  patch_points(cp);
  GLfloat colors[2][2][4];
  patch_colors(colors);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMap2f(GL_MAP2_VERTEX_3, -1.0f, 1.0f, 3, 4, -1.0f, 1.0f, 12, 4, &cp[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, -1.0f, 1.0f, 4, 2, -1.0f, 1.0f, 8, 2, &colors[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glMapGrid2f(10, -1.0f, 0.2f, 10, -1.0f, 1.0f);
  glEvalMesh2(GL_FILL, 0, 10, 0, 10);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 10; ++i) {
    const float u = 0.3f + 0.07f * static_cast<float>(i);
    glEvalCoord2f(u, -0.6f);
    glEvalCoord2f(u, 0.6f);
  }
  glEnd();
  glEndList();
  // Changing the maps after compiling changes nothing: the list holds its own copy.
  cp[1][1][2] = 5.0f;
  glCallList(list);
  glDeleteLists(list, 1);
}
