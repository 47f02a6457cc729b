/* A trimmed NURBS surface (after the Red Book's surface.c and trim.c): a bicubic hill
 * over [0,1]x[0,1], lit, with GL_AUTO_NORMAL, trimmed by the domain's border
 * (counter-clockwise, a piecewise-linear curve) and a hole (clockwise: a cubic NURBS
 * arc closed by a polyline). Keys: 't' toggles the trim, 'm' cycles the display mode
 * (GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH), 'r' turns the surface. */
#include <GL/glut.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>

#include "trimmed_surface.h"

#ifndef CALLBACK
#define CALLBACK
#endif

static MglTrimmedHill hill;
static GLUnurbs *nurbs;
static int trimmed = 1, mode = 0, turn = 0;
static const GLenum modes[] = {GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH};

static void CALLBACK on_error(GLenum error) {
  fprintf(stderr, "NURBS error: %s\n", (const char *)gluErrorString(error));
  exit(1);
}

static void init(void) {
  const GLfloat diffuse[] = {0.7f, 0.7f, 0.7f, 1.0f}, specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 100.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  mgl_trimmed_hill(&hill);
  nurbs = gluNewNurbsRenderer();
  gluNurbsProperty(nurbs, GLU_SAMPLING_TOLERANCE, 25.0f);
  gluNurbsCallback(nurbs, GLU_ERROR, (void (CALLBACK *)(void))on_error);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(330.0f, 1.0f, 0.0f, 0.0f);
  glRotatef((GLfloat)(turn * 30), 0.0f, 0.0f, 1.0f);
  glScalef(0.5f, 0.5f, 0.5f);
  if (modes[mode] == GLU_FILL) glEnable(GL_LIGHTING);
  else glDisable(GL_LIGHTING);
  gluNurbsProperty(nurbs, GLU_DISPLAY_MODE, (GLfloat)modes[mode]);
  gluBeginSurface(nurbs);
  gluNurbsSurface(nurbs, 8, hill.knots, 8, hill.knots, 4 * 3, 3, &hill.ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  if (trimmed) {
    gluBeginTrim(nurbs);
    gluPwlCurve(nurbs, 5, &hill.border[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurbs);
    gluBeginTrim(nurbs);
    gluNurbsCurve(nurbs, 8, hill.knots, 2, &hill.arc[0][0], 4, GLU_MAP1_TRIM_2);
    gluPwlCurve(nurbs, 3, &hill.back[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurbs);
  }
  gluEndSurface(nurbs);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (GLdouble)w / (GLdouble)(h ? h : 1), 3.0, 8.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x, (void)y;
  switch (key) {
    case 't': trimmed = !trimmed; break;
    case 'm': mode = (mode + 1) % 3; break;
    case 'r': turn = (turn + 1) % 12; break;
    case 27: exit(0);
    default: return;
  }
  glutPostRedisplay();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("trimmed NURBS surface");
  init();
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
