/* A solar system (after the textbook's planet.c, glFrustum for the projection): a sun,
 * a planet on its year and day, a moon; the idle callback advances time on GLUT's clock,
 * so headless frames are reproducible. */
#include <GL/glut.h>

static float year = 0.0f, day = 0.0f;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(1.0f, 0.9f, 0.2f);
  glutWireSphere(1.0, 20, 16);
  glRotatef(year, 0.0f, 1.0f, 0.0f);
  glTranslatef(2.2f, 0.0f, 0.0f);
  glPushMatrix();
  glRotatef(day, 0.0f, 1.0f, 0.0f);
  glColor3f(0.3f, 0.6f, 1.0f);
  glutWireSphere(0.3, 10, 8);
  glPopMatrix();
  glRotatef(day * 0.5f, 0.0f, 1.0f, 0.0f);
  glTranslatef(0.6f, 0.0f, 0.0f);
  glColor3f(0.8f, 0.8f, 0.8f);
  glutWireSphere(0.1, 8, 6);
  glutSwapBuffers();
}

static void idle(void) {
  int t = glutGet(GLUT_ELAPSED_TIME);
  year = (t % 36000) * 0.01f * 3.0f;
  day = (t % 3600) * 0.1f;
  glutPostRedisplay();
}

static void reshape(int w, int h) {
  glViewport(0, 0, (GLsizei)w, (GLsizei)h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, 2.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(480, 360);
  glutCreateWindow("solar system");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
