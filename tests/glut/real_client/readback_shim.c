/*
 * LD_PRELOAD shim for the real-client check: a GLUT program built with Debian's freeglut
 * and libGL runs under Xvfb unchanged; this shim catches its first presented frame (the
 * back buffer just before glutSwapBuffers, or the front buffer after glFlush for a
 * single-buffered window), writes it to $SHIM_OUTPUT as a PNG (RGB, top row first) and
 * exits 0. With SHIM_CAPTURE=front-flush it catches instead the first glFlush or glFinish
 * of a double-buffered window that draws into its front, and writes what the X server
 * shows of the window then (XGetImage): GLX presents front-buffer drawing there.
 */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <dlfcn.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void write_png_and_exit(const char *path, int w, int h, const unsigned char *rgb, const char *what);

static int front_flush_mode(void) {
  const char *capture = getenv("SHIM_CAPTURE");
  return capture && strcmp(capture, "front-flush") == 0;
}

/* Whether the current GLX drawable is a window the X server shows (freeglut may draw
 * before the window is mapped; what it presents then is not kept). */
static int window_viewable(void) {
  Display *dpy = glXGetCurrentDisplay();
  XWindowAttributes attributes;
  return dpy && glXGetCurrentDrawable() && XGetWindowAttributes(dpy, glXGetCurrentDrawable(), &attributes) &&
         attributes.map_state == IsViewable;
}

/* What the X server shows of the current GLX drawable. */
static void write_window_and_exit(void) {
  Display *dpy = glXGetCurrentDisplay();
  GLXDrawable win = glXGetCurrentDrawable();
  XSync(dpy, False);
  const char *path = getenv("SHIM_OUTPUT");
  Window root;
  int x, y;
  unsigned w, h, border, depth;
  if (!dpy || !win || !path || !XGetGeometry(dpy, win, &root, &x, &y, &w, &h, &border, &depth)) {
    fprintf(stderr, "readback_shim: no window to read (or SHIM_OUTPUT unset)\n");
    exit(2);
  }
  XImage *image = XGetImage(dpy, win, 0, 0, w, h, AllPlanes, ZPixmap);
  if (!image) {
    fprintf(stderr, "readback_shim: XGetImage failed\n");
    exit(2);
  }
  unsigned char *rgb = malloc((size_t)w * h * 3);
  for (unsigned row = 0; row < h; ++row) /* bottom row first, as glReadPixels */
    for (unsigned col = 0; col < w; ++col) {
      const unsigned long p = XGetPixel(image, (int)col, (int)(h - 1 - row));
      unsigned char *o = rgb + ((size_t)row * w + col) * 3;
      o[0] = (unsigned char)((p & image->red_mask) >> __builtin_ctzl(image->red_mask));
      o[1] = (unsigned char)((p & image->green_mask) >> __builtin_ctzl(image->green_mask));
      o[2] = (unsigned char)((p & image->blue_mask) >> __builtin_ctzl(image->blue_mask));
    }
  write_png_and_exit(path, (int)w, (int)h, rgb, "the window after a glFlush of front-buffer drawing");
}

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
  write_png_and_exit(path, w, h, rgb, buffer == GL_BACK ? "back" : "front");
}

static void write_png_and_exit(const char *path, int w, int h, const unsigned char *rgb, const char *what) {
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
    png_write_row(png, (png_bytep)rgb + (size_t)y * w * 3);
  png_write_end(png, NULL);
  fclose(f);
  printf("readback_shim: wrote %s (%dx%d, %s: %s)\n", path, w, h, what,
         (const char *)glGetString(GL_RENDERER));
  fflush(stdout);
  _exit(0);
}

static int draws_front(void) {
  GLint draw = GL_NONE;
  glGetIntegerv(GL_DRAW_BUFFER, &draw);
  return draw == GL_FRONT || draw == GL_FRONT_LEFT || draw == GL_FRONT_AND_BACK || draw == GL_LEFT;
}

void glutSwapBuffers(void) {
  GLboolean doublebuffer = GL_FALSE;
  glGetBooleanv(GL_DOUBLEBUFFER, &doublebuffer);
  if (doublebuffer && !front_flush_mode()) {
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
  if (front_flush_mode()) {
    if (doublebuffer && draws_front() && window_viewable())
      write_window_and_exit();
    return;
  }
  if (!doublebuffer) {
    glFinish();
    write_and_exit(GL_FRONT);
  }
}
