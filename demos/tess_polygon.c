/* Tessellation (after the textbook's tess.c): a concave outline with a hole, and a
 * self-intersecting star under the ODD and POSITIVE winding rules, through the GLU
 * polygon tessellator with begin, vertex, end, combine and error callbacks; 'w' cycles
 * the star's winding rule (ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO). */
#include <GL/glut.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>

#ifndef CALLBACK
#define CALLBACK
#endif

static GLuint outline_list, star_list;
static int winding = 0;
static const GLenum windings[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                  GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
static GLdouble combined[64][6];
static int combined_count;

static void CALLBACK on_begin(GLenum type) { glBegin(type); }
static void CALLBACK on_end(void) { glEnd(); }
static void CALLBACK on_error(GLenum error) {
  fprintf(stderr, "tessellation error: %s\n", (const char *)gluErrorString(error));
  exit(1);
}
static void CALLBACK on_vertex(void *data) {
  const GLdouble *v = (const GLdouble *)data;
  glColor3dv(v + 3);
  glVertex3dv(v);
}
/* A new vertex where edges cross: its colour is the weighted sum of its neighbours'. */
static void CALLBACK on_combine(GLdouble coords[3], void *data[4], GLfloat weight[4], void **out) {
  GLdouble *v = combined[combined_count++ % 64];
  v[0] = coords[0];
  v[1] = coords[1];
  v[2] = coords[2];
  for (int i = 3; i < 6; ++i) {
    v[i] = 0.0;
    for (int k = 0; k < 4; ++k)
      if (data[k])
        v[i] += weight[k] * ((const GLdouble *)data[k])[i];
  }
  *out = v;
}

static GLUtesselator *new_tess(void) {
  GLUtesselator *t = gluNewTess();
  gluTessCallback(t, GLU_TESS_BEGIN, (void (CALLBACK *)(void))on_begin);
  gluTessCallback(t, GLU_TESS_VERTEX, (void (CALLBACK *)(void))on_vertex);
  gluTessCallback(t, GLU_TESS_END, (void (CALLBACK *)(void))on_end);
  gluTessCallback(t, GLU_TESS_ERROR, (void (CALLBACK *)(void))on_error);
  gluTessCallback(t, GLU_TESS_COMBINE, (void (CALLBACK *)(void))on_combine);
  return t;
}

static void build_star(void) {
  static GLdouble star[5][6] = {{250, 50, 0, 1, 0, 1}, {325, 200, 0, 1, 1, 0}, {400, 50, 0, 0, 1, 1},
                                {250, 150, 0, 1, 0, 0}, {400, 150, 0, 0, 1, 0}};
  GLUtesselator *t = new_tess();
  gluTessProperty(t, GLU_TESS_WINDING_RULE, windings[winding]);
  glNewList(star_list, GL_COMPILE);
  gluTessBeginPolygon(t, NULL);
  gluTessBeginContour(t);
  for (int i = 0; i < 5; ++i)
    gluTessVertex(t, star[i], star[i]);
  gluTessEndContour(t);
  gluTessEndPolygon(t);
  glEndList();
  gluDeleteTess(t);
}

static void build_outline(void) {
  static GLdouble outer[8][6] = {{20, 20, 0, 0.9, 0.3, 0.2}, {200, 20, 0, 0.9, 0.6, 0.2}, {200, 230, 0, 0.9, 0.9, 0.2},
                                 {140, 230, 0, 0.3, 0.9, 0.2}, {140, 120, 0, 0.2, 0.9, 0.6}, {80, 120, 0, 0.2, 0.6, 0.9},
                                 {80, 230, 0, 0.2, 0.3, 0.9}, {20, 230, 0, 0.6, 0.2, 0.9}};
  static GLdouble hole[4][6] = {{60, 50, 0, 1, 1, 1}, {60, 90, 0, 1, 1, 1}, {160, 90, 0, 1, 1, 1}, {160, 50, 0, 1, 1, 1}};
  GLUtesselator *t = new_tess();
  glNewList(outline_list, GL_COMPILE);
  gluTessBeginPolygon(t, NULL);
  gluTessBeginContour(t);
  for (int i = 0; i < 8; ++i)
    gluTessVertex(t, outer[i], outer[i]);
  gluTessEndContour(t);
  gluTessBeginContour(t);
  for (int i = 0; i < 4; ++i)
    gluTessVertex(t, hole[i], hole[i]);
  gluTessEndContour(t);
  gluTessEndPolygon(t);
  glEndList();
  gluDeleteTess(t);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(outline_list);
  glCallList(star_list);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 420.0, 0.0, 250.0);
  glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  if (key == 'w') {
    winding = (winding + 1) % 5;
    build_star();
    glutPostRedisplay();
  }
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(420, 250);
  glutCreateWindow("tessellated polygons");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_SMOOTH);
  outline_list = glGenLists(2);
  star_list = outline_list + 1;
  build_outline();
  build_star();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
