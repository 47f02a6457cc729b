#include <GL/glut.h>

void draw_scene(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_QUADS);
  glColor3f(1, 1, 0); glVertex2f(-0.5f, -0.5f);
  glColor3f(0, 1, 1); glVertex2f(0.5f, -0.5f);
  glColor3f(1, 0, 1); glVertex2f(0.5f, 0.5f);
  glColor3f(1, 1, 1); glVertex2f(-0.5f, 0.5f);
  glEnd();
  glFlush();
}
