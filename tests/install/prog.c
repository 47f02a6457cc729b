/*
 * An ordinary OSMesa program, used by the install test to show that code written for
 * Mesa builds unchanged against the installed miniGL. The test compiles this same file
 * twice: with `cc prog.c $(pkg-config --cflags --libs minigl)` and with
 * `cc prog.c -lOSMesa`, runs both and compares the pixels they write.
 *
 * Usage: prog OUT.rgba  -- writes W*H RGBA8 pixels, bottom row first, and prints
 * GL_RENDERER on stdout so the test can tell which implementation ran.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>

#include <stdio.h>
#include <stdlib.h>

#define W 160
#define H 120

static void smooth_triangle(float x0, float y0, float x1, float y1, float x2, float y2, float z) {
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.1f, 0.1f);
  glVertex3f(x0, y0, z);
  glColor3f(0.1f, 1.0f, 0.2f);
  glVertex3f(x1, y1, z);
  glColor3f(0.2f, 0.3f, 1.0f);
  glVertex3f(x2, y2, z);
  glEnd();
}

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s OUT.rgba\n", argv[0]);
    return 2;
  }
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  if (!ctx) {
    fprintf(stderr, "OSMesaCreateContextExt failed\n");
    return 1;
  }
  unsigned char *buffer = malloc(W * H * 4);
  unsigned char *pixels = malloc(W * H * 4);
  if (!buffer || !pixels || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "OSMesaMakeCurrent failed\n");
    return 1;
  }

  glViewport(0, 0, W, H);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);

  /* Two overlapping triangles at different depths, then a rotated fan. */
  smooth_triangle(10.3f, 8.7f, 150.1f, 20.4f, 60.6f, 110.2f, 0.2f);
  smooth_triangle(30.0f, 100.5f, 140.8f, 90.25f, 90.4f, 5.1f, -0.3f);
  glPushMatrix();
  glTranslatef(120.0f, 80.0f, 0.0f);
  glRotatef(17.0f, 0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(0.0f, 0.0f);
  for (int i = 0; i <= 6; ++i) {
    glColor3f(i / 6.0f, 1.0f - i / 6.0f, 0.5f);
    glVertex2f(-30.0f + 10.0f * i, (i % 2) ? 30.0f : 24.0f);
  }
  glEnd();
  glPopMatrix();
  glFinish();

  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    fprintf(stderr, "GL error 0x%04x\n", error);
    return 1;
  }
  printf("%s\n", (const char *)glGetString(GL_RENDERER));

  FILE *out = fopen(argv[1], "wb");
  if (!out || fwrite(pixels, 4, W * H, out) != W * H || fclose(out) != 0) {
    fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  free(pixels);
  free(buffer);
  return 0;
}
