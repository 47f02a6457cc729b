/* Fog (after the textbook's fog.c): five lit red spheres receding from the viewer in
 * GL_EXP fog; 'f' cycles the mode (EXP, EXP2, LINEAR), 'c' switches to fog
 * coordinates given per vertex on a floor (GL_FOG_COORDINATE_SOURCE). */
#define GL_GLEXT_PROTOTYPES 1 /* glFogCoordf (GL 1.4) is in glext.h */
#include <GL/glut.h>
#include <GL/glext.h>

static GLint fog_mode = GL_EXP;
static int coordinates = 0;

static void render_sphere(GLfloat x, GLfloat y, GLfloat z) {
  glPushMatrix();
  glTranslatef(x, y, z);
  glutSolidSphere(0.4, 24, 16);
  glPopMatrix();
}

static void init(void) {
  const GLfloat position[] = {0.5f, 0.5f, 3.0f, 0.0f};
  const GLfloat mat[3] = {0.1745f, 0.01175f, 0.01175f};
  const GLfloat diffuse[3] = {0.61424f, 0.04136f, 0.04136f};
  const GLfloat specular[3] = {0.727811f, 0.626959f, 0.626959f};
  const GLfloat fog_color[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_AMBIENT, mat);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 0.6f * 128.0f);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, fog_mode);
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogf(GL_FOG_DENSITY, 0.35f);
  glHint(GL_FOG_HINT, GL_DONT_CARE);
  glFogf(GL_FOG_START, 1.0f);
  glFogf(GL_FOG_END, 5.0f);
  glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glFogi(GL_FOG_MODE, fog_mode);
  if (coordinates) {
    /* A floor whose fog coordinate grows along it, whatever its eye distance. */
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.6f, 0.3f);
    glFogCoordf(0.0f); glVertex3f(-2.5f, -2.0f, -1.0f);
    glFogCoordf(0.0f); glVertex3f(2.5f, -2.0f, -1.0f);
    glFogCoordf(6.0f); glVertex3f(2.5f, 2.0f, -1.0f);
    glFogCoordf(6.0f); glVertex3f(-2.5f, 2.0f, -1.0f);
    glEnd();
    glEnable(GL_LIGHTING);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
  } else {
    render_sphere(-2.0f, -0.5f, -1.0f);
    render_sphere(-1.0f, -0.5f, -2.0f);
    render_sphere(0.0f, -0.5f, -3.0f);
    render_sphere(1.0f, -0.5f, -4.0f);
    render_sphere(2.0f, -0.5f, -5.0f);
  }
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, (GLsizei)w, (GLsizei)h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (w <= h)
    glOrtho(-2.5, 2.5, -2.5 * (GLfloat)h / (GLfloat)w, 2.5 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
  else
    glOrtho(-2.5 * (GLfloat)w / (GLfloat)h, 2.5 * (GLfloat)w / (GLfloat)h, -2.5, 2.5, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  if (key == 'f') fog_mode = fog_mode == GL_EXP ? GL_EXP2 : fog_mode == GL_EXP2 ? GL_LINEAR : GL_EXP;
  if (key == 'c') coordinates = !coordinates;
  glutPostRedisplay();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 300);
  glutCreateWindow("fog");
  init();
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
