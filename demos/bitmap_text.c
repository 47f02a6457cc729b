/* Bitmap text: every GLUT bitmap font, a line each, placed with glRasterPos2i and drawn
 * with glutBitmapCharacter (and glutBitmapString for the last), centred with
 * glutBitmapLength. */
#include <GL/freeglut.h>
#include <string.h>

static void *fonts[] = {GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10,
                        GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
                        GLUT_BITMAP_HELVETICA_18};

static void display(void) {
  const char *text = "The quick brown fox jumps over the lazy dog";
  int w = glutGet(GLUT_WINDOW_WIDTH), y = glutGet(GLUT_WINDOW_HEIGHT) - 30;
  glClear(GL_COLOR_BUFFER_BIT);
  for (int i = 0; i < 7; ++i, y -= 34) {
    int length = glutBitmapLength(fonts[i], (const unsigned char *)text);
    glColor3f(1.0f - 0.1f * i, 0.6f + 0.05f * i, 0.3f + 0.1f * i);
    glRasterPos2i((w - length) / 2, y);
    if (i < 6)
      for (const char *c = text; *c; ++c) glutBitmapCharacter(fonts[i], *c);
    else
      glutBitmapString(fonts[i], (const unsigned char *)"GLUT bitmap text\nsecond line");
  }
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(520, 280);
  glutCreateWindow("bitmap text");
  glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
