/* Texture mapping (after the textbook's checker.c): a 64x64 checkerboard made by the
 * program, GL_NEAREST and GL_REPEAT, on a square facing the viewer and one turned away
 * in perspective; 'f' switches to GL_LINEAR and the mipmapped minification built with
 * gluBuild2DMipmaps, 'e' cycles the environment (DECAL, MODULATE, REPLACE). */
#include <GL/glut.h>
#include <GL/glu.h>

#define CHECK_SIZE 64
static GLubyte checker[CHECK_SIZE][CHECK_SIZE][4];
static GLuint names[2];
static int filtered = 0, env = 0;
static const GLenum envs[] = {GL_DECAL, GL_MODULATE, GL_REPLACE};

static void make_checker(void) {
  for (int i = 0; i < CHECK_SIZE; i++)
    for (int j = 0; j < CHECK_SIZE; j++) {
      const GLubyte c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255;
      checker[i][j][0] = c;
      checker[i][j][1] = (GLubyte)(c / 2 + j * 2);
      checker[i][j][2] = (GLubyte)(255 - c / 2);
      checker[i][j][3] = 255;
    }
}

static void init(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  make_checker();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, CHECK_SIZE, CHECK_SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, CHECK_SIZE, CHECK_SIZE, GL_RGBA, GL_UNSIGNED_BYTE, checker);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLfloat)envs[env]);
  glBindTexture(GL_TEXTURE_2D, names[filtered]);
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.6f, 0.3f);
  glTexCoord2f(0.0f, 0.0f); glVertex3f(-2.0f, -1.0f, 0.0f);
  glTexCoord2f(0.0f, 1.0f); glVertex3f(-2.0f, 1.0f, 0.0f);
  glColor3f(0.3f, 0.8f, 1.0f);
  glTexCoord2f(1.0f, 1.0f); glVertex3f(0.0f, 1.0f, 0.0f);
  glTexCoord2f(1.0f, 0.0f); glVertex3f(0.0f, -1.0f, 0.0f);

  glColor3f(1.0f, 1.0f, 1.0f);
  glTexCoord2f(0.0f, 0.0f); glVertex3f(1.0f, -1.0f, 0.0f);
  glTexCoord2f(0.0f, 4.0f); glVertex3f(1.0f, 1.0f, 0.0f);
  glTexCoord2f(4.0f, 4.0f); glVertex3f(2.41421f, 1.0f, -1.41421f);
  glTexCoord2f(4.0f, 0.0f); glVertex3f(2.41421f, -1.0f, -1.41421f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, (GLsizei)w, (GLsizei)h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.6f);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  if (key == 'f') filtered = !filtered;
  if (key == 'e') env = (env + 1) % 3;
  glutPostRedisplay();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 250);
  glutCreateWindow("checker");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
