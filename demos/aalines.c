/* Antialiased lines (after the textbook's aargb.c, without GLU): GL_LINE_SMOOTH with
 * blending, a fan of lines at many slopes; 'r' rotates them. */
#include <GL/glut.h>

static float rotation = 0.0f;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glLoadIdentity();
  glRotatef(rotation, 0.0f, 0.0f, 1.0f);
  for (int i = 0; i < 12; ++i) {
    glColor3f(0.4f + 0.05f * i, 1.0f - 0.06f * i, 0.3f);
    glPushMatrix();
    glRotatef(15.0f * i, 0.0f, 0.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(-0.1f, -0.9f);
    glVertex2f(0.1f, 0.9f);
    glEnd();
    glPopMatrix();
  }
  glFlush();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  if (key == 'r') {
    rotation += 20.0f;
    glutPostRedisplay();
  }
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(300, 300);
  glutCreateWindow("antialiased lines");
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
  glLineWidth(1.5f);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
