/*
 * GLUT's behaviour, checked from a program: glutInit's argument removal, glutGet and its
 * relatives, menus' bookkeeping, the order of the callbacks the headless loop and the
 * scripted input (MINIGLUT_EVENTS, set by the test) deliver, modifiers, timers on the
 * virtual clock, glutLeaveMainLoop returning (GLUT_ACTION_GLUTMAINLOOP_RETURNS).
 * Prints "api_check: N checks passed" or the first failure and exits 1.
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int checks = 0;
static char trace[4096];
#define CHECK(cond)                                                                 \
  do {                                                                              \
    ++checks;                                                                       \
    if (!(cond)) {                                                                  \
      fprintf(stderr, "api_check: line %d: %s failed\ntrace: %s\n", __LINE__, #cond, trace); \
      exit(1);                                                                      \
    }                                                                               \
  } while (0)

static void note(const char *text) {
  strncat(trace, text, sizeof trace - strlen(trace) - 2);
  strcat(trace, " ");
}

static int win, sub, menu_a, menu_b, frame = 0;

static void display(void) {
  char t[32];
  snprintf(t, sizeof t, "display@%d", glutGet(GLUT_ELAPSED_TIME));
  note(t);
  CHECK(glutGetWindow() == win);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
}
static void sub_display(void) { CHECK(glutGetWindow() == sub); }
static void reshape(int w, int h) {
  char t[32];
  snprintf(t, sizeof t, "reshape(%d,%d)", w, h);
  note(t);
  CHECK(glutGet(GLUT_WINDOW_WIDTH) == w && glutGet(GLUT_WINDOW_HEIGHT) == h);
  glViewport(0, 0, w, h);
}
static void visibility(int v) { note(v == GLUT_VISIBLE ? "visible" : "hidden"); }
static void keyboard(unsigned char key, int x, int y) {
  char t[48];
  snprintf(t, sizeof t, "key(%c,%d,%d,mods=%d)", key, x, y, glutGetModifiers());
  note(t);
}
static void keyboard_up(unsigned char key, int x, int y) {
  char t[32];
  (void)x; (void)y;
  snprintf(t, sizeof t, "keyup(%c)", key);
  note(t);
}
static void special(int key, int x, int y) {
  char t[32];
  (void)x; (void)y;
  snprintf(t, sizeof t, "special(%d)", key);
  note(t);
}
static void mouse(int b, int s, int x, int y) {
  char t[48];
  snprintf(t, sizeof t, "mouse(%d,%d,%d,%d)", b, s, x, y);
  note(t);
}
static void motion(int x, int y) {
  char t[32];
  snprintf(t, sizeof t, "motion(%d,%d)", x, y);
  note(t);
}
static void passive(int x, int y) {
  char t[32];
  snprintf(t, sizeof t, "passive(%d,%d)", x, y);
  note(t);
}
static void menu_cb(int value) {
  char t[48];
  snprintf(t, sizeof t, "menu(%d,cur=%d)", value, glutGetMenu());
  note(t);
}
static void status(int s, int x, int y) {
  char t[32];
  snprintf(t, sizeof t, "status(%d,%d,%d)", s, x, y);
  note(t);
}
static void timer(int v) {
  char t[32];
  snprintf(t, sizeof t, "timer%d@%d", v, glutGet(GLUT_ELAPSED_TIME));
  note(t);
}
static void idle(void) {
  ++frame;
  if (frame == 4) glutLeaveMainLoop();
}

int main(int argc, char **argv) {
  char *args[] = {argv[0], "-geometry", "200x150+7+9", "keep1", "-iconic", "keep2", "-gldebug", NULL};
  int n = 7;
  (void)argc;
  CHECK(glutGet(GLUT_INIT_STATE) == 0);
  glutInit(&n, args);
  CHECK(n == 3 && strcmp(args[1], "keep1") == 0 && strcmp(args[2], "keep2") == 0);
  CHECK(glutGet(GLUT_INIT_STATE) == 1);
  CHECK(glutGet(GLUT_INIT_WINDOW_WIDTH) == 200 && glutGet(GLUT_INIT_WINDOW_HEIGHT) == 150);
  CHECK(glutGet(GLUT_INIT_WINDOW_X) == 7 && glutGet(GLUT_INIT_WINDOW_Y) == 9);
  CHECK(glutGet(GLUT_INIT_DISPLAY_MODE) == (GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH));
  glutInitWindowSize(0, 50); /* ignored, as freeglut does */
  CHECK(glutGet(GLUT_INIT_WINDOW_WIDTH) == 200);
  glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE | GLUT_DEPTH | GLUT_STENCIL);
  CHECK(glutGetWindow() == 0);
  win = glutCreateWindow("api check");
  CHECK(win == 1 && glutGetWindow() == 1);
  CHECK(glutGet(GLUT_WINDOW_WIDTH) == 200 && glutGet(GLUT_WINDOW_X) == 7);
  CHECK(glutGet(GLUT_WINDOW_DEPTH_SIZE) == 24 && glutGet(GLUT_WINDOW_STENCIL_SIZE) == 8);
  CHECK(glutGet(GLUT_WINDOW_RED_SIZE) == 8 && glutGet(GLUT_WINDOW_DOUBLEBUFFER) == 0);
  CHECK(glutGet(GLUT_WINDOW_RGBA) == 1 && glutGet(GLUT_WINDOW_PARENT) == 0);
  CHECK(glutDeviceGet(GLUT_HAS_KEYBOARD) == 1 && glutDeviceGet(GLUT_NUM_MOUSE_BUTTONS) == 3);
  CHECK(glutDeviceGet(GLUT_HAS_SPACEBALL) == 0);
  CHECK(glutLayerGet(GLUT_OVERLAY_POSSIBLE) == 0 && glutLayerGet(GLUT_LAYER_IN_USE) == GLUT_NORMAL);
  CHECK(glutExtensionSupported("GL_EXT_compiled_vertex_array") == 1);
  CHECK(glutExtensionSupported("GL_EXT_compiled") == 0 && glutExtensionSupported("") == 0);
  glutSetCursor(GLUT_CURSOR_CROSSHAIR);
  CHECK(glutGet(GLUT_WINDOW_CURSOR) == GLUT_CURSOR_CROSSHAIR);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutVisibilityFunc(visibility);
  glutKeyboardFunc(keyboard);
  glutKeyboardUpFunc(keyboard_up);
  glutSpecialFunc(special);
  glutMouseFunc(mouse);
  glutMotionFunc(motion);
  glutPassiveMotionFunc(passive);
  glutIdleFunc(idle);
  glutMenuStatusFunc(status);
  glutTimerFunc(20, timer, 2);
  glutTimerFunc(0, timer, 1);
  glutTimerFunc(20, timer, 3);

  menu_b = glutCreateMenu(menu_cb);
  glutAddMenuEntry("b1", 11);
  glutAddMenuEntry("b2", 12);
  menu_a = glutCreateMenu(menu_cb);
  CHECK(glutGetMenu() == menu_a && menu_a == 2);
  glutAddMenuEntry("a1", 1);
  glutAddSubMenu("sub", menu_b);
  glutAddMenuEntry("gone", 99);
  CHECK(glutGet(GLUT_MENU_NUM_ITEMS) == 3);
  glutRemoveMenuItem(3);
  glutChangeToMenuEntry(1, "a1'", 5);
  CHECK(glutGet(GLUT_MENU_NUM_ITEMS) == 2);
  glutAttachMenu(GLUT_RIGHT_BUTTON);

  sub = glutCreateSubWindow(win, 10, 10, -20, 30);
  CHECK(sub == 2 && glutGet(GLUT_WINDOW_PARENT) == win && glutGet(GLUT_WINDOW_WIDTH) == 170);
  glutDisplayFunc(sub_display);
  glutSetWindow(win);
  CHECK(glutGet(GLUT_WINDOW_NUM_CHILDREN) == 1);
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);

  glutMainLoop(); /* returns: glutLeaveMainLoop in the 4th idle call */
  /* freeglut's order within a frame: input, due timers, window work (reshape, display,
   * then the mapping's visibility), idle; displays only when posted. */
  const char *expected =
      "key(a,3,4,mods=0) keyup(a) key(A,3,4,mods=1) keyup(A) timer1@0 reshape(200,150) display@0 visible "
      "special(101) mouse(0,0,5,6) motion(7,6) motion(9,6) mouse(0,1,9,6) passive(1,2) "
      "status(1,9,6) status(0,9,6) menu(12,cur=1) timer2@32 timer3@32 reshape(100,80) display@32 "
      "key(z,9,6,mods=0) keyup(z) ";
  if (strcmp(trace, expected) != 0) {
    fprintf(stderr, "api_check: callbacks\n  got      %s\n  expected %s\n", trace, expected);
    return 1;
  }
  printf("api_check: %d checks passed\n", checks + 1);
  return 0;
}
