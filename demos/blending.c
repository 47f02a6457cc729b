/* Blending: overlapping translucent triangles drawn back to front with
 * glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); 't' swaps the drawing order. */
#include <GL/glut.h>

static int left_first = 1;

static void triangle(float x, float r, float g, float b) {
  glColor4f(r, g, b, 0.6f);
  glBegin(GL_TRIANGLES);
  glVertex2f(x - 0.5f, -0.6f);
  glVertex2f(x + 0.5f, -0.6f);
  glVertex2f(x, 0.7f);
  glEnd();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  if (left_first) {
    triangle(-0.25f, 1.0f, 1.0f, 0.0f);
    triangle(0.25f, 0.0f, 1.0f, 1.0f);
  } else {
    triangle(0.25f, 0.0f, 1.0f, 1.0f);
    triangle(-0.25f, 1.0f, 1.0f, 0.0f);
  }
  glFlush();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  if (key == 't') {
    left_first = !left_first;
    glutPostRedisplay();
  }
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(300, 300);
  glutCreateWindow("blending");
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glShadeModel(GL_FLAT);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
