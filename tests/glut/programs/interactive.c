/*
 * An interactive GLUT program driven by MINIGLUT_EVENTS in the test: keys pick the
 * colour, special keys rotate, a drag moves the square, the right-button menu (with a
 * submenu) picks the shape, a timer and the idle callback animate on GLUT's clock, a
 * subwindow shows a second context. Double buffered with depth.
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

static float angle = 0.0f, spin = 0.0f, px = 0.0f, py = 0.0f;
static float colour[3] = {1.0f, 1.0f, 1.0f};
static int shape = 0, drag_x = -1, drag_y = -1, ticks = 0, main_window, sub_window;

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(px, py, -6.0f);
  glRotatef(angle, 0.0f, 0.0f, 1.0f);
  glRotatef(spin, 0.0f, 1.0f, 0.0f);
  glColor3fv(colour);
  glBegin(shape == 0 ? GL_QUADS : shape == 1 ? GL_TRIANGLES : GL_LINE_LOOP);
  glVertex3f(-1.0f, -1.0f, 0.0f);
  glColor3f(colour[1], colour[2], colour[0]);
  glVertex3f(1.0f, -1.0f, 0.0f);
  glVertex3f(1.0f, 1.0f, 0.0f);
  if (shape != 1) {
    glColor3f(colour[2], colour[0], colour[1]);
    glVertex3f(-1.0f, 1.0f, 0.0f);
  }
  glEnd();
  /* Ticks of the timer, as a row of points. */
  glPointSize(3.0f);
  glBegin(GL_POINTS);
  for (int i = 0; i < ticks; ++i) glVertex3f(-2.0f + 0.2f * i, -2.0f, 0.0f);
  glEnd();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, 2.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_DEPTH_TEST);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x; (void)y;
  switch (key) {
  case 'r': colour[0] = 1.0f; colour[1] = 0.2f; colour[2] = 0.2f; break;
  case 'g': colour[0] = 0.2f; colour[1] = 1.0f; colour[2] = 0.3f; break;
  case 'b': colour[0] = 0.3f; colour[1] = 0.3f; colour[2] = 1.0f; break;
  case 27: exit(0);
  }
  if (glutGetModifiers() & GLUT_ACTIVE_SHIFT) colour[2] *= 0.5f;
  glutPostRedisplay();
}

static void special(int key, int x, int y) {
  (void)x; (void)y;
  if (key == GLUT_KEY_LEFT) angle += 15.0f;
  if (key == GLUT_KEY_RIGHT) angle -= 15.0f;
  glutPostRedisplay();
}

static void mouse(int button, int state, int x, int y) {
  if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) { drag_x = x; drag_y = y; }
  if (button == GLUT_LEFT_BUTTON && state == GLUT_UP) drag_x = -1;
}

static void motion(int x, int y) {
  if (drag_x < 0) return;
  px += (x - drag_x) * 0.02f;
  py -= (y - drag_y) * 0.02f;
  drag_x = x; drag_y = y;
  glutPostRedisplay();
}

static void menu(int value) {
  shape = value;
  glutPostRedisplay();
}

static void timer(int value) {
  ticks = value;
  if (value < 10) glutTimerFunc(100, timer, value + 1);
  glutPostWindowRedisplay(main_window);
}

static void idle(void) {
  /* Animation on GLUT's clock: reproducible, since headless time is virtual. */
  spin = glutGet(GLUT_ELAPSED_TIME) * 0.05f;
  glutPostWindowRedisplay(main_window);
}

static void sub_display(void) {
  glClearColor(0.8f, 0.6f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.0f, 0.0f, 0.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.8f, -0.8f);
  glVertex2f(0.8f, -0.8f);
  glVertex2f(0.0f, 0.8f * (shape + 1) / 3.0f);
  glEnd();
  glutSwapBuffers();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(240, 180);
  main_window = glutCreateWindow("interactive");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutSpecialFunc(special);
  glutMouseFunc(mouse);
  glutMotionFunc(motion);
  glutIdleFunc(idle);
  glutTimerFunc(100, timer, 1);
  int sub = glutCreateMenu(menu);
  glutAddMenuEntry("Triangle", 1);
  glutAddMenuEntry("Outline", 2);
  glutCreateMenu(menu);
  glutAddMenuEntry("Square", 0);
  glutAddSubMenu("More", sub);
  glutAttachMenu(GLUT_RIGHT_BUTTON);
  sub_window = glutCreateSubWindow(main_window, 10, 10, 60, 40);
  glutDisplayFunc(sub_display);
  glutSetWindow(main_window);
  glutMainLoop();
  return 0;
}
