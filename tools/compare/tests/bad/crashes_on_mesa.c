/* A program that crashes on one side only: it dereferences a null pointer when its
   renderer is llvmpipe (a user's bug that depends on the GL_RENDERER string). */
#include <GL/glut.h>
#include <stdio.h>
#include <string.h>

static void display(void) {
  const char *renderer = (const char *)glGetString(GL_RENDERER);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
  if (strstr(renderer, "llvmpipe")) {
    volatile int *nowhere = NULL;
    fprintf(stderr, "about to crash on %s\n", renderer);
    *nowhere = 1;
  }
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitWindowSize(32, 32);
  glutCreateWindow("crash");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
