/* A lit scene: two lights, materials with specular highlights, smooth shading, a
 * torus, a sphere and a cone on a ground quad. Headless or in a window. */
#include <GL/glut.h>

static void material(float r, float g, float b, float shininess) {
  GLfloat diffuse[] = {r, g, b, 1.0f};
  GLfloat specular[] = {0.8f, 0.8f, 0.8f, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, -0.5f, -8.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  material(0.3f, 0.5f, 0.3f, 10.0f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  glVertex3f(-4.0f, -1.0f, 3.0f);
  glVertex3f(4.0f, -1.0f, 3.0f);
  glVertex3f(4.0f, -1.0f, -3.0f);
  glVertex3f(-4.0f, -1.0f, -3.0f);
  glEnd();
  glPushMatrix();
  glTranslatef(-2.0f, 0.0f, 0.0f);
  glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
  material(0.8f, 0.2f, 0.2f, 60.0f);
  glutSolidTorus(0.3, 0.7, 16, 32);
  glPopMatrix();
  glPushMatrix();
  material(0.2f, 0.3f, 0.9f, 100.0f);
  glutSolidSphere(0.9, 32, 24);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(2.0f, -1.0f, 0.0f);
  glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
  material(0.9f, 0.8f, 0.2f, 30.0f);
  glutSolidCone(0.8, 1.8, 24, 6);
  glPopMatrix();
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
  GLfloat light0[] = {-3.0f, 4.0f, 5.0f, 1.0f};
  GLfloat light1[] = {1.0f, 0.5f, 1.0f, 0.0f};
  GLfloat dim[] = {0.3f, 0.3f, 0.4f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(480, 320);
  glutCreateWindow("lit scene");
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT0, GL_POSITION, light0);
  glLightfv(GL_LIGHT1, GL_POSITION, light1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, dim);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
