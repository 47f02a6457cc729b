/* A user's GLUT program, as a textbook would write it: a lit torus and a smooth
   triangle in a 240x180 window, turned by the 'r' key; it prints what it does. */
#include <GL/glut.h>
#include <stdio.h>

#ifndef SPIN
#define SPIN 10
#endif

static int angle = 20, frames = 0;

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.0 * w / h, 2.0 * w / h, -2, 2, -10, 10);
  glMatrixMode(GL_MODELVIEW);
}

static void display(void) {
  static const GLfloat light[] = {1, 2, 3, 0};
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glLoadIdentity();
  glDisable(GL_LIGHTING);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex3f(-2.5f, -1.5f, -1);
  glColor3f(0, 1, 0); glVertex3f(-0.5f, -1.5f, -1);
  glColor3f(0, 0, 1); glVertex3f(-1.5f, 1.5f, -1);
  glEnd();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glTranslatef(1, 0, 0);
  glRotatef((GLfloat)angle, 1, 1, 0);
  glutSolidTorus(0.35, 0.9, 16, 24);
  glutSwapBuffers();
  printf("frame %d, angle %d\n", ++frames, angle);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x, (void)y;
  if (key == 'r') angle += SPIN;
  printf("key %c\n", key);
  glutPostRedisplay();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(240, 180);
  glutCreateWindow("user program");
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
