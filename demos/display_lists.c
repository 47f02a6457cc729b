/* A display-list scene: a ring of lit tori compiled once into a list, replayed under
 * different transformations. */
#include <GL/glut.h>

static GLuint ring;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (int i = 0; i < 3; ++i) {
    glLoadIdentity();
    glTranslatef(-2.2f + 2.2f * i, 0.0f, -8.0f);
    glRotatef(30.0f * i + 20.0f, 1.0f, 1.0f, 0.0f);
    glCallList(ring);
  }
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, 2.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv) {
  GLfloat red[] = {0.9f, 0.3f, 0.2f, 1.0f}, gold[] = {0.9f, 0.7f, 0.2f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(480, 240);
  glutCreateWindow("display lists");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  ring = glGenLists(1);
  glNewList(ring, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glutSolidTorus(0.2, 0.8, 12, 24);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
  glutSolidOctahedron();
  glEndList();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
