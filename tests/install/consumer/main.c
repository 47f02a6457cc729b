/*
 * The install test's find_package(minigl) consumer: uses the context API of
 * <minigl/minigl.h> (no OSMesa) to draw one flat triangle into a buffer of its own and
 * checks a pixel inside it and one outside. Exit status 0 means it worked.
 */
#include <minigl/minigl.h>
#include <GL/gl.h>

#include <stdio.h>
#include <string.h>

enum { W = 32, H = 32 };

int main(void) {
  MGLconfig config;
  mglDefaultConfig(&config);
  MGLcontext *ctx = mglCreateContext(&config);
  if (!ctx || !mglMakeCurrent(ctx, NULL, W, H)) {
    fprintf(stderr, "cannot create a miniGL context\n");
    return 1;
  }
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 0.0f, 0.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();

  static unsigned char rgba[W * H * 4];
  if (!mglReadColor(ctx, rgba) || glGetError() != GL_NO_ERROR) {
    fprintf(stderr, "reading the colour buffer failed\n");
    return 1;
  }
  const unsigned char red[4] = {255, 0, 0, 255}, blue[4] = {0, 0, 255, 255};
  const unsigned char *inside = rgba + 4 * (4 * W + 4);        /* (4,4): below the diagonal */
  const unsigned char *outside = rgba + 4 * (28 * W + 28);     /* (28,28): above it */
  int ok = memcmp(inside, red, 4) == 0 && memcmp(outside, blue, 4) == 0;
  printf("%s: inside %d,%d,%d,%d outside %d,%d,%d,%d\n", ok ? "ok" : "FAILED", inside[0], inside[1],
         inside[2], inside[3], outside[0], outside[1], outside[2], outside[3]);
  mglDestroyContext(ctx);
  return ok ? 0 : 1;
}
