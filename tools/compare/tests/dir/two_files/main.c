/* A program of two source files: main.c sets up GLUT, draw.c draws. */
#include <GL/glut.h>

void draw_scene(void);

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitWindowSize(96, 64);
  glutCreateWindow("two files");
  glutDisplayFunc(draw_scene);
  glutMainLoop();
  return 0;
}
