/* Picking: six coloured boxes; a left click selects the nearest box under the cursor
 * with glRenderMode(GL_SELECT) and gluPickMatrix (a 5x5-pixel pick region), prints
 * every hit (names and depths) and draws the picked box white. 'c' clears the pick. */
#include <GL/glut.h>
#include <GL/glu.h>

#include <stdio.h>

static int picked = -1;
static int width = 400, height = 300;

static void box(float x, float y, float z, float s) {
  glPushMatrix();
  glTranslatef(x, y, z);
  glScalef(s, s, s);
  glutSolidCube(1.0);
  glPopMatrix();
}

static void objects(GLenum mode) {
  static const float place[6][4] = {{-1.6f, 0.7f, 0.0f, 0.8f}, {0.0f, 0.7f, -0.5f, 0.9f}, {1.6f, 0.7f, 0.3f, 0.7f},
                                    {-1.6f, -0.8f, 0.4f, 0.9f}, {0.0f, -0.8f, 0.0f, 0.6f}, {1.6f, -0.8f, -0.6f, 1.0f}};
  static const float colour[6][3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.3f}, {0.2f, 0.4f, 0.9f},
                                     {0.9f, 0.8f, 0.2f}, {0.8f, 0.3f, 0.8f}, {0.3f, 0.8f, 0.8f}};
  for (int i = 0; i < 6; ++i) {
    if (mode == GL_SELECT) glLoadName((GLuint)(i + 1));
    if (i == picked)
      glColor3f(1.0f, 1.0f, 1.0f);
    else
      glColor3fv(colour[i]);
    box(place[i][0], place[i][1], place[i][2], place[i][3]);
  }
}

static void projection(void) {
  gluPerspective(40.0, (double)width / (double)height, 1.0, 20.0);
}

static void view(void) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -7.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  projection();
  view();
  objects(GL_RENDER);
  glFlush();
}

static void pick(int x, int y) {
  GLuint buffer[256];
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glSelectBuffer(256, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 5.0, 5.0, viewport);
  projection();
  view();
  objects(GL_SELECT);
  GLint hits = glRenderMode(GL_RENDER);
  printf("click at (%d, %d): %d hit%s\n", x, y, hits, hits == 1 ? "" : "s");
  GLuint nearest = 0, nearest_z = 0xFFFFFFFFu;
  const GLuint* p = buffer;
  for (GLint h = 0; h < hits; ++h) {
    const GLuint names = p[0], zmin = p[1], zmax = p[2];
    printf("  hit %d: depth %.6f .. %.6f, names", (int)h, zmin / 4294967295.0, zmax / 4294967295.0);
    for (GLuint k = 0; k < names; ++k) printf(" %u", p[3 + k]);
    printf("\n");
    if (names > 0 && zmin < nearest_z) {
      nearest_z = zmin;
      nearest = p[3 + names - 1];
    }
    p += 3 + names;
  }
  picked = nearest ? (int)nearest - 1 : -1;
  if (picked >= 0) printf("picked box %d\n", picked + 1);
  fflush(stdout);
  glutPostRedisplay();
}

static void mouse(int button, int state, int x, int y) {
  if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) pick(x, y);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'c') {
    picked = -1;
    glutPostRedisplay();
  }
}

static void reshape(int w, int h) {
  width = w;
  height = h > 0 ? h : 1;
  glViewport(0, 0, width, height);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(width, height);
  glutCreateWindow("picking");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMouseFunc(mouse);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
