/* A program with a bug: its display callback leaves GL_INVALID_ENUM pending. */
#include <GL/glut.h>

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(0x1234);
  glFlush();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutCreateWindow("gl error");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
