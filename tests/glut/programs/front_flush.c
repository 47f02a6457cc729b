/*
 * Drawing into the front buffer of a GLUT_DOUBLE window shows at glFlush, not at the next
 * swap (GLX presents the front then: Mesa's st_manager_flush_frontbuffer, drisw's
 * flush_frontbuffer). A frame is drawn into the back and swapped, then a second picture is
 * drawn into the front and flushed, then more into the back, never swapped: the window
 * shows the front's picture. Compared with the same
 * program on Debian's freeglut and Mesa's GLX under Xvfb, whose window the readback shim
 * reads with XGetImage at that glFlush (SHIM_CAPTURE=front-flush) once it is mapped.
 */
#include <GL/freeglut.h>

static void display(void) {
  glViewport(0, 0, 160, 120);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 160, 0, 120, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_SMOOTH);
  glDrawBuffer(GL_BACK);
  glClearColor(0.6f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.8f, 0.1f);
  glVertex2f(10.3f, 8.6f);
  glColor3f(0.1f, 0.9f, 0.4f);
  glVertex2f(150.2f, 20.4f);
  glColor3f(0.2f, 0.3f, 1.0f);
  glVertex2f(70.7f, 111.1f);
  glEnd();
  glutSwapBuffers();
  /* In the front, cleared first: Mesa's software GLX (drisw) keeps a front renderbuffer
   * of its own that the swap does not fill, and presents all of it at glFlush (black where
   * miniGL's front holds the swapped frame; expected-differences.txt, glx-front-after-swap). */
  glDrawBuffer(GL_FRONT);
  glClearColor(0.15f, 0.3f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBegin(GL_QUADS);
  glColor4f(0.1f, 1.0f, 1.0f, 0.5f);
  glVertex2f(30.4f, 30.2f);
  glColor4f(1.0f, 1.0f, 1.0f, 0.9f);
  glVertex2f(130.6f, 40.3f);
  glColor4f(0.9f, 0.1f, 0.9f, 0.3f);
  glVertex2f(120.1f, 95.8f);
  glColor4f(0.2f, 0.2f, 0.2f, 0.7f);
  glVertex2f(40.9f, 80.5f);
  glEnd();
  glDisable(GL_BLEND);
  glFlush();
  /* Into the back, not swapped: the window does not show it. */
  glDrawBuffer(GL_BACK);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
  /* Again, until the shim has seen the frame in a mapped window (miniglut stops after
   * MINIGLUT_FRAMES frames). */
  glutPostRedisplay();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitWindowPosition(8, 8); /* wholly on the screen, as XGetImage needs */
  glutInitWindowSize(160, 120);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutCreateWindow("front_flush");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
