/* A robot arm on the matrix stack (after the textbook's robot.c, with glFrustum for the
 * projection): shoulder and elbow rotate with the s/S and e/E keys. */
#include <GL/glut.h>
#include <stdlib.h>

static int shoulder = 30, elbow = 45;

static void segment(void) {
  glPushMatrix();
  glScalef(2.0f, 0.4f, 1.0f);
  glutWireCube(1.0);
  glPopMatrix();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(-1.0f, 0.0f, 0.0f);
  glRotatef((GLfloat)shoulder, 0.0f, 0.0f, 1.0f);
  glTranslatef(1.0f, 0.0f, 0.0f);
  glColor3f(1.0f, 0.8f, 0.3f);
  segment();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glRotatef((GLfloat)elbow, 0.0f, 0.0f, 1.0f);
  glTranslatef(1.0f, 0.0f, 0.0f);
  glColor3f(0.3f, 0.8f, 1.0f);
  segment();
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, (GLsizei)w, (GLsizei)h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6 * w / h, 0.6 * w / h, -0.6, 0.6, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  switch (key) {
  case 's': shoulder = (shoulder + 5) % 360; break;
  case 'S': shoulder = (shoulder - 5) % 360; break;
  case 'e': elbow = (elbow + 5) % 360; break;
  case 'E': elbow = (elbow - 5) % 360; break;
  case 27: exit(0);
  default: return;
  }
  glutPostRedisplay();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(400, 400);
  glutCreateWindow("robot arm");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_FLAT);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
