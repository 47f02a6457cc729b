// GLUT's misuse paths with an error handler that throws (glutInitErrorFunc), as the fuzzers
// drive them (tests/fuzz/fuzz_glut.cpp): each fatal error reaches the handler with
// freeglut's message, and GLUT goes on from the state before the failing call. Also
// glutExit (everything gone, ids from 1 again) and callbacks that destroy their own
// window or menu. Each case here was a crash or an exit before.
#include <GL/freeglut.h>

#include <climits>
#include <cstdarg>
#include <cstdio>
#include <string>

namespace {

struct Fatal {
  std::string message;
};
void on_error(const char *format, va_list args) {
  char text[256];
  std::vsnprintf(text, sizeof text, format, args);
  throw Fatal{text};
}
int warnings = 0;
void on_warning(const char *, va_list) { ++warnings; }

int checks = 0, failures = 0;
void check(bool ok, const char *what) {
  ++checks;
  if (!ok) {
    ++failures;
    std::fprintf(stderr, "errors: FAILED: %s\n", what);
  }
}
template <class F> bool fails_with(F call, const char *message) {
  try {
    call();
  } catch (const Fatal &e) {
    if (e.message.find(message) != std::string::npos)
      return true;
    std::fprintf(stderr, "errors: unexpected message \"%s\"\n", e.message.c_str());
    return false;
  }
  return false;
}

int displays = 0;
void display() { ++displays; }
void close_destroying_itself() { glutDestroyWindow(glutGetWindow()); }
int menu_destroys = 0;
void menu_destroying_itself() {
  ++menu_destroys;
  glutDestroyMenu(glutGetMenu());
}
void menu(int) {}

} // namespace

int main(int argc, char **argv) {
  glutInitErrorFunc(on_error);
  glutInitWarningFunc(on_warning);
  check(fails_with([] { glutCreateWindow("early"); }, "without first calling 'glutInit'"), "GLUT before glutInit");
  glutInit(&argc, argv);
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
  const int first = glutCreateWindow("errors");
  check(first == 1, "the first window is 1");
  check(fails_with([] { glutSetWindow(7); }, "window ID 7 not found"), "glutSetWindow(7)");
  check(glutGetWindow() == first, "a failed glutSetWindow keeps the current window");
  check(glutGet(0x7777) == -1 && warnings == 1, "an unknown glutGet query warns through the handler");
  check(fails_with([] { glutReshapeWindow(0, 5); }, "width and height must be"), "glutReshapeWindow(0, 5)");
  check(glutGet(GLUT_WINDOW_WIDTH) == 300, "a failed glutReshapeWindow keeps the size");

  // A window without a display callback fails on its first event, and maps once it has one.
  for (int i = 0; i < 2; ++i)
    check(fails_with([] { glutMainLoopEvent(); }, "No display callback registered for window 1"),
          "an event for a window without a display callback, and another one");
  glutDisplayFunc(display);
  glutMainLoopEvent();
  check(displays == 1, "the window maps and displays once it has a display callback");

  // Shapes past any allocation take freeglut's allocation failure, before allocating.
  check(fails_with([] { glutSolidSphere(1.0, INT_MAX, 3); }, "Failed to allocate memory in fghGenerateSphere"),
        "glutSolidSphere(1, INT_MAX, 3)");
  check(fails_with([] { glutWireCone(1.0, 1.0, -5, 4); }, "Failed to allocate memory in fghGenerateCone"),
        "glutWireCone(1, 1, -5, 4)");
  check(fails_with([] { glutSolidCone(1.0, 1.0, 3, INT_MAX); }, "Failed to allocate memory in fghGenerateCone"),
        "glutSolidCone(1, 1, 3, INT_MAX)");
  check(fails_with([] { glutSolidTorus(0.2, 1.0, 1 << 16, 1 << 16); }, "Failed to allocate memory in fghGenerateTorus"),
        "glutSolidTorus(0.2, 1, 65536, 65536)");
  glutSolidSphere(1.0, 8, 4);

  // Callbacks destroying what is being destroyed.
  const int second = glutCreateWindow("closing");
  glutDisplayFunc(display);
  glutCloseFunc(close_destroying_itself);
  glutDestroyWindow(second);
  check(glutGetWindow() == 0, "a window whose close callback destroys it again is gone");
  const int m = glutCreateMenu(menu);
  glutMenuDestroyFunc(menu_destroying_itself);
  glutDestroyMenu(m);
  check(menu_destroys == 1 && glutGetMenu() == 0, "a menu whose destroy callback destroys it again is gone");

  // glutExit: GLUT as before glutInit; ids start again at 1.
  glutInitWindowSize(40, 30);
  glutExit();
  check(!glutGet(GLUT_INIT_STATE), "glutExit ends GLUT");
  check(fails_with([] { glutSetWindow(1); }, "without first calling 'glutInit'"), "GLUT after glutExit");
  glutInit(&argc, argv);
  check(glutGet(GLUT_INIT_WINDOW_WIDTH) == 300, "glutExit resets the initial window size");
  check(glutCreateWindow("again") == 1, "window ids start at 1 after glutExit");
  check(glutCreateMenu(menu) == 1, "menu ids start at 1 after glutExit");
  glutExit();

  if (failures)
    return 1;
  std::printf("errors: %d checks passed\n", checks);
  return 0;
}
