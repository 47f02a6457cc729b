/*
 * LD_PRELOAD shim for the real-client check: a GLUT program built with Debian's freeglut
 * and libGL runs under Xvfb unchanged; this shim catches its first presented frame (the
 * back buffer just before glutSwapBuffers, or the front buffer after glFlush for a
 * single-buffered window), writes it to $SHIM_OUTPUT as a PNG (RGB, top row first) and
 * exits 0.
 */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <dlfcn.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static void write_and_exit(GLenum buffer) {
  GLint viewport[4] = {0, 0, 0, 0};
  GLint saved_read, saved_align;
  const char *path = getenv("SHIM_OUTPUT");
  if (!path) {
    fprintf(stderr, "readback_shim: SHIM_OUTPUT is not set\n");
    exit(2);
  }
  /* The window's size: GLUT's default reshape (or the program's) set the viewport to it
   * for every program this check runs. */
  int w = 0, h = 0;
  const char *size = getenv("SHIM_SIZE");
  if (!size || sscanf(size, "%dx%d", &w, &h) != 2) {
    glGetIntegerv(GL_VIEWPORT, viewport);
    w = viewport[2];
    h = viewport[3];
  }
  unsigned char *rgb = malloc((size_t)w * h * 3);
  glGetIntegerv(GL_READ_BUFFER, &saved_read);
  glGetIntegerv(GL_PACK_ALIGNMENT, &saved_align);
  glReadBuffer(buffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  FILE *f = fopen(path, "wb");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png_create_info_struct(png);
  if (!f || !png || !info || setjmp(png_jmpbuf(png))) {
    fprintf(stderr, "readback_shim: cannot write %s\n", path);
    exit(2);
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  for (int y = h - 1; y >= 0; --y)
    png_write_row(png, rgb + (size_t)y * w * 3);
  png_write_end(png, NULL);
  fclose(f);
  printf("readback_shim: wrote %s (%dx%d, %s: %s)\n", path, w, h, buffer == GL_BACK ? "back" : "front",
         (const char *)glGetString(GL_RENDERER));
  fflush(stdout);
  _exit(0);
}

void glutSwapBuffers(void) {
  GLboolean doublebuffer = GL_FALSE;
  glGetBooleanv(GL_DOUBLEBUFFER, &doublebuffer);
  if (doublebuffer) {
    glFinish();
    write_and_exit(GL_BACK);
  }
  void (*real)(void) = (void (*)(void))dlsym(RTLD_NEXT, "glutSwapBuffers");
  real();
}

void glFlush(void) {
  void (*real)(void) = (void (*)(void))dlsym(RTLD_NEXT, "glFlush");
  real();
  GLboolean doublebuffer = GL_TRUE;
  glGetBooleanv(GL_DOUBLEBUFFER, &doublebuffer);
  if (!doublebuffer) {
    glFinish();
    write_and_exit(GL_FRONT);
  }
}
