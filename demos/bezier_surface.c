/* A lit bicubic Bezier surface from one glMap2f and glEvalMesh2, normals by
 * GL_AUTO_NORMAL; the control polygon is drawn over it. 'w' toggles the mesh between
 * GL_FILL and GL_LINE, '+' and '-' change the grid. */
#include <GL/glut.h>

static GLfloat control[4][4][3];
static int grid = 16;
static GLenum mesh = GL_FILL;

static void init_control(void) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      control[i][j][0] = -1.5f + (float)j;
      control[i][j][1] = -1.5f + (float)i;
      const int inner = (i == 1 || i == 2) && (j == 1 || j == 2);
      control[i][j][2] = inner ? (i == j ? 2.0f : -1.2f) : 0.0f;
    }
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glEnable(GL_LIGHTING);
  glMapGrid2f(grid, 0.0f, 1.0f, grid, 0.0f, 1.0f);
  glEvalMesh2(mesh, 0, grid, 0, grid);
  glDisable(GL_LIGHTING);
  glColor3f(1.0f, 1.0f, 0.3f);
  glPointSize(4.0f);
  glBegin(GL_POINTS);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) glVertex3fv(control[i][j]);
  glEnd();
  glPopMatrix();
  glFlush();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'w') mesh = mesh == GL_FILL ? GL_LINE : GL_FILL;
  if (key == '+' && grid < 64) grid *= 2;
  if (key == '-' && grid > 2) grid /= 2;
  glutPostRedisplay();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = (double)w / (double)(h > 0 ? h : 1);
  glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("bezier surface");
  init_control();
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &control[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  const GLfloat diffuse[4] = {0.8f, 0.5f, 0.2f, 1.0f}, specular[4] = {0.7f, 0.7f, 0.7f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
