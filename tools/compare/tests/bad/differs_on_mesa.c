/* A program whose picture depends on its renderer: a square, moved on llvmpipe. It
   prints the renderer's name, so its stdout differs too. */
#include <GL/glut.h>
#include <stdio.h>
#include <string.h>

static void display(void) {
  const char *renderer = (const char *)glGetString(GL_RENDERER);
  float shift = strstr(renderer, "llvmpipe") ? 0.25f : 0.0f;
  printf("renderer %s\n", strstr(renderer, "llvmpipe") ? "llvmpipe" : "miniGL");
  glClear(GL_COLOR_BUFFER_BIT);
  glRectf(-0.5f + shift, -0.5f, 0.5f + shift, 0.5f);
  glFlush();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitWindowSize(64, 64);
  glutCreateWindow("differs");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
