/* A stencil mirror (after the textbook's reflection examples): the floor is drawn into
 * the stencil buffer, the lit torus is drawn mirrored below it where the stencil is set,
 * the floor is blended over the reflection, and the torus is drawn above; 'r' turns it. */
#include <GL/glut.h>

static float spin = 20.0f;

static void floor_quad(void) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glVertex3f(-2.0f, 0.0f, 2.0f);
  glVertex3f(2.0f, 0.0f, 2.0f);
  glVertex3f(2.0f, 0.0f, -2.0f);
  glVertex3f(-2.0f, 0.0f, -2.0f);
  glEnd();
}

static void torus(void) {
  const GLfloat gold[] = {0.9f, 0.6f, 0.2f, 1.0f};
  glPushMatrix();
  glTranslatef(0.0f, 0.9f, 0.0f);
  glRotatef(spin, 0.0f, 1.0f, 0.0f);
  glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
  glutSolidTorus(0.25, 0.6, 16, 32);
  glPopMatrix();
}

static void display(void) {
  const GLfloat light[] = {1.0f, 3.0f, 2.0f, 0.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, -0.6f, -6.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, light);

  /* The floor into the stencil buffer only. */
  glDisable(GL_DEPTH_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  floor_quad();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_DEPTH_TEST);

  /* The reflection where the floor is. */
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glPushMatrix();
  glScalef(1.0f, -1.0f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glFrontFace(GL_CW);
  torus();
  glFrontFace(GL_CCW);
  glPopMatrix();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glDisable(GL_STENCIL_TEST);

  /* The floor, blended over the reflection. */
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_LIGHTING);
  glColor4f(0.5f, 0.6f, 0.8f, 0.6f);
  floor_quad();
  glEnable(GL_LIGHTING);
  glDisable(GL_BLEND);

  torus();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 2.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  if (key == 'r') {
    spin += 30.0f;
    glutPostRedisplay();
  }
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
  glutInitWindowSize(400, 300);
  glutCreateWindow("stencil mirror");
  glClearColor(0.1f, 0.1f, 0.12f, 0.0f);
  glClearStencil(0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
