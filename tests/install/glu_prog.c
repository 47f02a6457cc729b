/*
 * An OSMesa program on Debian's libGLU (gluPerspective, gluLookAt, a quadric sphere),
 * built against Mesa's headers and libraries: the drop-in test runs the same binary
 * on Mesa and on miniGL's drop-in libOSMesa.so.8 and compares the pixels.
 * Usage: glu_prog OUT.rgba  -- prints GL_RENDERER; the image is 160x120 RGBA8.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <stdio.h>
#include <stdlib.h>

#define W 160
#define H 120

int main(int argc, char **argv) {
  if (argc != 2) return 2;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  unsigned char *buffer = malloc(W * H * 4);
  if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) return 1;
  glViewport(0, 0, W, H);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)W / H, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.5, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  GLUquadric *q = gluNewQuadric();
  gluQuadricDrawStyle(q, GLU_FILL);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUADS); /* a floor behind the sphere, smooth colours */
  glColor3f(0.2f, 0.2f, 0.8f); glVertex3f(-3, -1.2f, -3);
  glColor3f(0.2f, 0.8f, 0.2f); glVertex3f(3, -1.2f, -3);
  glColor3f(0.8f, 0.2f, 0.2f); glVertex3f(3, -1.2f, 3);
  glColor3f(0.8f, 0.8f, 0.2f); glVertex3f(-3, -1.2f, 3);
  glEnd();
  glColor3f(0.9f, 0.6f, 0.3f);
  gluSphere(q, 1.0, 24, 16);
  glTranslatef(1.6f, 0.0f, 0.5f);
  glColor3f(0.3f, 0.9f, 0.9f);
  gluQuadricDrawStyle(q, GLU_LINE);
  gluCylinder(q, 0.4, 0.2, 1.0, 12, 3);
  gluDeleteQuadric(q);
  glFinish();
  if (glGetError() != GL_NO_ERROR) return 1;
  printf("%s\n", (const char *)glGetString(GL_RENDERER));
  FILE *out = fopen(argv[1], "wb");
  if (!out || fwrite(buffer, 4, W * H, out) != W * H || fclose(out) != 0) return 1;
  OSMesaDestroyContext(ctx);
  free(buffer);
  return 0;
}
