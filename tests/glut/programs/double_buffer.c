/*
 * A GLUT_DOUBLE window has a back buffer (GL 1.5 § 4.2.1, GLX's double-buffered
 * visuals): drawing and reading go to GL_BACK by default, glutSwapBuffers presents the
 * back, and GL_FRONT then reads what was last swapped while drawing goes on in the back;
 * GL_FRONT and GL_FRONT_AND_BACK draw into the front. A GLUT_SINGLE window has its front
 * alone. Self-checking, on miniglut and on Debian's freeglut under Xvfb (Mesa's GLX):
 * prints "double_buffer: N checks passed" or the first failure and exits 1.
 *
 * With the argument "mesa-glx" (the freeglut run) the front's contents after a swap are
 * not checked: Mesa 22.3's software GLX (drisw) reads GL_FRONT from a renderbuffer of its
 * own, which a swap does not fill (it reads black), not from the window the swap drew.
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int checks = 0;
#define CHECK(cond)                                                       \
  do {                                                                    \
    ++checks;                                                             \
    if (!(cond)) {                                                        \
      fprintf(stderr, "double_buffer: line %d: %s failed\n", __LINE__, #cond); \
      exit(1);                                                            \
    }                                                                     \
  } while (0)

/* A pixel check that names the colour found. */
#define CHECK_PIXEL(buffer, x, y, want)                                                       \
  do {                                                                                        \
    const unsigned got_ = pixel(buffer, x, y);                                                \
    if (got_ != (unsigned)(want))                                                             \
      fprintf(stderr, "double_buffer: line %d: %s at (%d, %d) is 0x%06X, not 0x%06X\n", __LINE__, \
              #buffer, x, y, got_, (unsigned)(want));                                         \
    CHECK(got_ == (unsigned)(want));                                                          \
  } while (0)

static GLint get(GLenum pname) {
  GLint v = -1;
  glGetIntegerv(pname, &v);
  return v;
}

static void clear_to(float r, float g, float b) {
  glClearColor(r, g, b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

/* The red, green and blue bytes of pixel (x, y) of `buffer`, as 0xRRGGBB. */
static unsigned pixel(GLenum buffer, int x, int y) {
  GLubyte p[4] = {0, 0, 0, 0};
  glReadBuffer(buffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  return (unsigned)p[0] << 16 | (unsigned)p[1] << 8 | p[2];
}

enum { kRed = 0xFF0000, kGreen = 0x00FF00, kBlue = 0x0000FF, kWhite = 0xFFFFFF };

static int single_window;
static int front_after_swap = 1; /* 0: "mesa-glx" */

static void display_double(void) {
  CHECK(get(GL_DOUBLEBUFFER) == GL_TRUE);
  CHECK(get(GL_DRAW_BUFFER) == GL_BACK);
  CHECK(get(GL_READ_BUFFER) == GL_BACK);
  clear_to(1, 0, 0);
  glutSwapBuffers();
  clear_to(0, 1, 0); /* the next frame, in the back */
  glFinish();
  if (front_after_swap)
    CHECK_PIXEL(GL_FRONT, 5, 5, kRed);
  CHECK_PIXEL(GL_BACK, 5, 5, kGreen);
  /* A triangle drawn into the back alone. */
  glColor3f(0, 0, 1);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(-1, 1);
  glEnd();
  glFinish();
  CHECK_PIXEL(GL_BACK, 2, 2, kBlue);
  if (front_after_swap)
    CHECK_PIXEL(GL_FRONT, 2, 2, kRed);
  /* Into the front, then both. */
  glDrawBuffer(GL_FRONT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 4, 4);
  clear_to(1, 1, 1);
  glDisable(GL_SCISSOR_TEST);
  glFinish();
  CHECK_PIXEL(GL_FRONT, 1, 1, kWhite);
  CHECK_PIXEL(GL_BACK, 1, 1, kBlue);
  glDrawBuffer(GL_FRONT_AND_BACK);
  clear_to(0, 0, 1);
  glFinish();
  CHECK_PIXEL(GL_FRONT, 20, 20, kBlue);
  CHECK_PIXEL(GL_BACK, 20, 20, kBlue);
  glDrawBuffer(GL_BACK);
  glReadBuffer(GL_BACK);
  CHECK(glGetError() == GL_NO_ERROR);

  glutSetWindow(single_window);
  CHECK(get(GL_DOUBLEBUFFER) == GL_FALSE);
  CHECK(get(GL_DRAW_BUFFER) == GL_FRONT);
  clear_to(0, 1, 0);
  glFlush();
  CHECK_PIXEL(GL_FRONT, 3, 3, kGreen);
  CHECK(glGetError() == GL_NO_ERROR);
  printf("double_buffer: %d checks passed\n", checks);
  exit(0);
}

static void display_single(void) {}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  if (argc > 1 && strcmp(argv[1], "mesa-glx") == 0)
    front_after_swap = 0;
  glutInitWindowSize(64, 48);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  single_window = glutCreateWindow("single");
  glutDisplayFunc(display_single);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutCreateWindow("double");
  glutDisplayFunc(display_double);
  glutMainLoop();
  return 1;
}
