/* Quadrics (after the textbook's quadric.c): gluSphere, gluCylinder, gluDisk and
 * gluPartialDisk in the four draw styles, lit, with smooth and flat normals and the
 * inside orientation; 'r' turns them. */
#include <GL/glut.h>
#include <GL/glu.h>

static GLUquadricObj *quadric;
static float spin = 30.0f;

static void place(float x, float y) {
  glLoadIdentity();
  glTranslatef(x, y, 0.0f);
  glRotatef(spin, 1.0f, 0.4f, 0.0f);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);

  glEnable(GL_LIGHTING);
  gluQuadricDrawStyle(quadric, GLU_FILL);
  gluQuadricNormals(quadric, GLU_SMOOTH);
  place(-2.5f, 1.2f);
  gluSphere(quadric, 0.8, 20, 14);

  gluQuadricNormals(quadric, GLU_FLAT);
  place(0.0f, 1.2f);
  glTranslatef(0.0f, 0.0f, -0.6f);
  gluCylinder(quadric, 0.6, 0.3, 1.2, 16, 4);

  gluQuadricNormals(quadric, GLU_SMOOTH);
  gluQuadricOrientation(quadric, GLU_INSIDE);
  place(2.5f, 1.2f);
  gluDisk(quadric, 0.3, 0.8, 18, 3);
  gluQuadricOrientation(quadric, GLU_OUTSIDE);

  glDisable(GL_LIGHTING);
  glColor3f(0.9f, 0.8f, 0.3f);
  gluQuadricDrawStyle(quadric, GLU_LINE);
  place(-2.5f, -1.2f);
  gluSphere(quadric, 0.8, 12, 8);

  gluQuadricDrawStyle(quadric, GLU_SILHOUETTE);
  place(0.0f, -1.2f);
  gluPartialDisk(quadric, 0.2, 0.8, 16, 3, 30.0, 250.0);

  gluQuadricDrawStyle(quadric, GLU_POINT);
  glPointSize(2.0f);
  place(2.5f, -1.2f);
  glTranslatef(0.0f, 0.0f, -0.5f);
  gluCylinder(quadric, 0.5, 0.5, 1.0, 12, 5);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-4.0, 4.0, -2.5, 2.5, -10.0, 10.0);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  if (key == 'r') {
    spin += 25.0f;
    glutPostRedisplay();
  }
}

int main(int argc, char **argv) {
  const GLfloat diffuse[] = {0.3f, 0.6f, 1.0f, 1.0f}, specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat light[] = {1.0f, 1.0f, 2.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(480, 300);
  glutCreateWindow("quadrics");
  quadric = gluNewQuadric();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  gluDeleteQuadric(quadric);
  return 0;
}
