/* A program that leaves GL_INVALID_VALUE pending: a negative line width. */
#include <GL/glut.h>

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glLineWidth(-1.0f);
  glFlush();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitWindowSize(32, 32);
  glutCreateWindow("gl error");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
