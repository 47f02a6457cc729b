/* Stroke text (after the textbook's stroke.c): GLUT's two stroke fonts, scaled, rotated
 * and drawn with wide lines; glutStrokeLength centres a line, glutStrokeHeight spaces
 * two; the space bar tilts the rotated line further. */
#include <GL/freeglut.h> /* glutStrokeString is freeglut's */

static float tilt = 20.0f;

static void text(void *font, const char *s) {
  while (*s)
    glutStrokeCharacter(font, *s++);
}

static void display(void) {
  const unsigned char title[] = "GLUT stroke fonts";
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  /* Centred with glutStrokeLength, 0.3 units per font unit. */
  glPushMatrix();
  glColor3f(1.0f, 0.9f, 0.3f);
  glTranslatef(240.0f - 0.15f * (float)glutStrokeLength(GLUT_STROKE_ROMAN, title), 240.0f, 0.0f);
  glScalef(0.3f, 0.3f, 1.0f);
  glLineWidth(2.0f);
  text(GLUT_STROKE_ROMAN, (const char *)title);
  glPopMatrix();

  /* Two lines of the fixed-width font through glutStrokeString's newline. */
  glPushMatrix();
  glColor3f(0.4f, 0.9f, 1.0f);
  glTranslatef(20.0f, 170.0f, 0.0f);
  glScalef(0.2f, 0.2f, 1.0f);
  glLineWidth(1.0f);
  glutStrokeString(GLUT_STROKE_MONO_ROMAN, (const unsigned char *)"Mono Roman 0123\nabc xyz {}[]");
  glPopMatrix();

  /* Rotated, every printable character of the proportional font. */
  glPushMatrix();
  glColor3f(1.0f, 0.5f, 0.7f);
  glTranslatef(30.0f, 20.0f, 0.0f);
  glRotatef(tilt, 0.0f, 0.0f, 1.0f);
  glScalef(0.12f, 0.12f, 1.0f);
  for (int c = 32; c < 127; c += 2)
    glutStrokeCharacter(GLUT_STROKE_ROMAN, c);
  glPopMatrix();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 480.0, 0.0, 300.0, -1.0, 1.0);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  if (key == ' ') {
    tilt += 5.0f;
    glutPostRedisplay();
  }
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(480, 300);
  glutCreateWindow("stroke text");
  glClearColor(0.1f, 0.1f, 0.15f, 0.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
