// The fuzzers' GLUT operations (the stream's "glut"), on miniGL's side alone: miniGL's GLUT
// (miniglut_static, headless), whose windows' contexts are the same miniGL the rest of the
// stream calls, so the GL calls that follow a GLUT operation go to the current window's
// context and GLUT's shapes and text draw with whatever state the stream left. There is no
// Mesa side: freeglut needs an X display. Compiled against miniGL's headers only.
//
// GLUT has no error channel: a misuse (a bad window id, a NULL display callback, a call
// before glutInit) is fatal, as in freeglut. The stream's error handler
// (glutInitErrorFunc) throws and the operation ends there: every such path is taken, and
// GLUT must be in a state that goes on (no crash later, nothing leaked). Warnings are
// dropped. Each run starts GLUT afresh and ends it with glutExit, so ids restart at 1.
#include <GL/freeglut.h>

#include "fuzz_stream.hpp"

#include <climits>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <vector>

namespace mgl::fuzz {
namespace {

struct GlutFatal {};
void on_error(const char *, va_list) { throw GlutFatal{}; }
void on_warning(const char *, va_list) {}

// This run's windows and menus, in creation order (destroyed ones stay: stale ids).
struct Run {
  std::vector<int> windows, menus;
  int idle_left = 0;
};
Run g_run;

// GLUT's shapes draw from client arrays, as freeglut's do: any other array the stream left
// enabled is read for as many vertices as the shape has, past the client block the
// stream sized for its own draws (a program's short arrays would be read past by freeglut
// too). So they are disabled in the current context before GLUT draws.
void client_arrays_off() {
  GLint unit = GL_TEXTURE0;
  glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &unit);
  for (GLenum u = GL_TEXTURE0; u < GL_TEXTURE0 + 8; ++u) {
    glClientActiveTexture(u);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  glClientActiveTexture(static_cast<GLenum>(unit));
  for (GLenum a : {GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY, GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY})
    glDisableClientState(a);
}

// And after, the arrays GLUT pointed at its own vertices (freed when the shape is drawn)
// point at the client block again, as the stream's pointers do.
void client_pointers_back() {
  glVertexPointer(4, GL_FLOAT, 0, scratch_block());
  glNormalPointer(GL_FLOAT, 0, scratch_block());
  glTexCoordPointer(4, GL_FLOAT, 0, scratch_block());
}

const unsigned char *text(const char *s) { return reinterpret_cast<const unsigned char *>(s); }

// Callbacks. The display callbacks are where GLUT calls back into GLUT, the paths a
// program's own mistakes take inside the main loop.
void display_clear() {
  glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}
void display_shapes() {
  display_clear();
  client_arrays_off();
  glutSolidTeapot(0.5);
  glutWireTorus(0.1, 0.4, 6, 8);
  client_pointers_back();
  glutSwapBuffers();
}
void display_text() {
  glRasterPos2f(-0.9f, 0.0f);
  glutBitmapString(GLUT_BITMAP_HELVETICA_12, text("miniGL\nGLUT"));
  glutStrokeCharacter(GLUT_STROKE_ROMAN, 'A');
}
void display_redisplay() {
  glutPostRedisplay();
  glutSwapBuffers();
}
void display_destroy() { glutDestroyWindow(glutGetWindow()); }
void display_bad_window() { glutSetWindow(-7); }
void display_reshape() {
  glutReshapeWindow(5, 7);
  glutPositionWindow(-3, 2);
}
void reshape(int w, int h) { glViewport(0, 0, w, h); }
void keyboard(unsigned char, int, int) {}
void special(int, int, int) {}
void mouse(int, int, int, int) {}
void motion(int, int) {}
void entry(int) {}
void visibility(int) { glutPostRedisplay(); }
void close_destroy() { glutDestroyWindow(glutGetWindow()); }
void close_plain() {}
void idle_redisplay() { glutPostRedisplay(); }
void idle_leave() {
  if (--g_run.idle_left <= 0) glutLeaveMainLoop();
}
void timer(int v) {
  if (v > 0) glutTimerFunc(static_cast<unsigned>(v), timer, v - 1);
  glutPostRedisplay();
}
void menu(int) {}
void menu_destroy_self() { glutDestroyMenu(glutGetMenu()); }
void menu_status(int, int, int) {}
void menu_state(int) {}

template <typename T, std::size_t N>
T pick(Input &in, const T (&pool)[N]) {
  return pool[in.u8() % N];
}

// A window id: mostly one of this run's (perhaps destroyed), else one never created.
int window_id(Input &in) {
  const std::uint8_t b = in.u8();
  if (b % 4 && !g_run.windows.empty()) return g_run.windows[b / 4 % g_run.windows.size()];
  static const int bad[] = {0, -1, 1, 2, 3, 9, INT_MAX, INT_MIN};
  return bad[b / 4 % std::size(bad)];
}
int menu_id(Input &in) {
  const std::uint8_t b = in.u8();
  if (b % 4 && !g_run.menus.empty()) return g_run.menus[b / 4 % g_run.menus.size()];
  static const int bad[] = {0, -1, 1, 2, 5, INT_MAX};
  return bad[b / 4 % std::size(bad)];
}
// Counts: small, negative, past GLUT's 16-bit indices, or absurd.
int count(Input &in) {
  static const int pool[] = {-3, -1, 0, 1, 2, 3, 4, 8, 17, 40, 300, 70000, INT_MAX, INT_MIN};
  return pool[in.u8() % std::size(pool)];
}
void *font(Input &in) {
  void *const pool[] = {GLUT_BITMAP_8_BY_13,      GLUT_BITMAP_9_BY_15,  GLUT_BITMAP_TIMES_ROMAN_10,
                        GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
                        GLUT_BITMAP_HELVETICA_18, GLUT_STROKE_ROMAN,    GLUT_STROKE_MONO_ROMAN,
                        nullptr,                  reinterpret_cast<void *>(1), scratch_block()};
  return pool[in.u8() % std::size(pool)];
}
// Up to 15 bytes of the input, NUL-terminated; or NULL.
const unsigned char *string(Input &in, unsigned char (&buf)[16]) {
  const int n = in.u8() % 17;
  if (n == 16) return nullptr;
  for (int i = 0; i < n; ++i) buf[i] = in.u8();
  buf[n] = 0;
  return buf;
}
const char *name(Input &in) {
  static const char *const pool[] = {"fuzz", "", "GL_ARB_multitexture", "GL_EXT_bgra GL_ARB_imaging",
                                     "rgba double depth", "rgb stencil acc alpha", "index", "bogus<=3",
                                     nullptr};
  return pool[in.u8() % std::size(pool)];
}

// Once per process, before the first GLUT call.
void prepare() {
  static const bool done = [] {
    // Headless, without the test programs' scripting; frames never run out (the main loop
    // would end the process); a GL error a callback leaves is reported as a warning.
    setenv("MINIGLUT_HEADLESS", "1", 1);
    setenv("MINIGLUT_FRAMES", "2000000000", 1);
    setenv("MINIGLUT_IGNORE_GL_ERRORS", "1", 1);
    unsetenv("MINIGLUT_EVENTS");
    unsetenv("MINIGLUT_OUTPUT");
    unsetenv("MINIGLUT_SCREENSHOT");
    glutInitErrorFunc(on_error);
    glutInitWarningFunc(on_warning);
    return true;
  }();
  (void)done;
}

void init(Input &in) {
  char program[] = "minigl_fuzz", geometry[] = "-geometry", size[] = "33x17-5+7", gldebug[] = "-gldebug";
  char *argv[5] = {program, nullptr, nullptr, nullptr, nullptr};
  int argc = 1;
  switch (in.u8() % 4) {
    case 1: argv[1] = geometry, argv[2] = size, argc = 3; break;
    case 2: argv[1] = gldebug, argv[2] = geometry, argc = 3; break;  // -geometry without its value: fatal
    case 3: argc = 0; break;
    default: break;
  }
  try {
    glutInit(&argc, argv);
  } catch (const GlutFatal &) {
  }
  // glutMainLoop ends the process when it returns under GLUT_ACTION_EXIT.
  if (glutGet(GLUT_INIT_STATE)) glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
}

void create(Input &in) {
  static const unsigned modes[] = {GLUT_RGBA | GLUT_DEPTH,     GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH,
                                   GLUT_RGB | GLUT_DOUBLE,     GLUT_RGBA | GLUT_STENCIL | GLUT_ACCUM | GLUT_ALPHA,
                                   GLUT_INDEX,                 GLUT_RGBA | GLUT_MULTISAMPLE | GLUT_STEREO,
                                   0xFFFFFFFFu & ~GLUT_INDEX};
  static const int sizes[] = {0, -1, 1, 2, 16, 33, 64, 16385};
  if (g_run.windows.size() >= 6) return;  // bounds a run's memory
  glutInitDisplayMode(pick(in, modes));
  glutInitWindowSize(pick(in, sizes), pick(in, sizes));
  glutInitWindowPosition(static_cast<int>(in.integer()), static_cast<int>(in.integer()));
  if (in.u8() & 1) {
    g_run.windows.push_back(glutCreateWindow(name(in)));
  } else {
    const int parent = window_id(in);
    const int x = count(in) % 70, y = count(in) % 70;
    const int w = pick(in, sizes), h = pick(in, sizes);
    g_run.windows.push_back(glutCreateSubWindow(parent, x, y, w, h));
  }
}

void callback(Input &in) {
  static void (*const displays[])() = {display_clear,      display_shapes,     display_text,   display_redisplay,
                                       display_destroy,    display_bad_window, display_reshape, nullptr};
  const bool null = in.u8() % 8 == 0;
  switch (in.u8() % 18) {
    case 0: glutDisplayFunc(pick(in, displays)); break;
    case 1: glutReshapeFunc(null ? nullptr : reshape); break;
    case 2: glutKeyboardFunc(null ? nullptr : keyboard); break;
    case 3: glutKeyboardUpFunc(null ? nullptr : keyboard); break;
    case 4: glutSpecialFunc(null ? nullptr : special); break;
    case 5: glutMouseFunc(null ? nullptr : mouse); break;
    case 6: glutMotionFunc(null ? nullptr : motion); break;
    case 7: glutPassiveMotionFunc(null ? nullptr : motion); break;
    case 8: glutEntryFunc(null ? nullptr : entry); break;
    case 9: glutVisibilityFunc(null ? nullptr : visibility); break;
    case 10: glutWindowStatusFunc(null ? nullptr : entry); break;
    case 11: glutCloseFunc(null ? nullptr : (in.u8() & 1) ? close_destroy : close_plain); break;
    case 12: glutPositionFunc(null ? nullptr : motion); break;
    case 13: glutMouseWheelFunc(null ? nullptr : mouse); break;
    case 14: glutIdleFunc(null ? nullptr : (in.u8() & 1) ? idle_leave : idle_redisplay); break;
    case 15: {
      static const unsigned delays[] = {0, 1, 16, 1000, UINT_MAX};
      glutTimerFunc(pick(in, delays), timer, in.u8() % 4);
      break;
    }
    case 16: glutMenuStatusFunc(null ? nullptr : menu_status); break;
    default: glutMenuStateFunc(null ? nullptr : menu_state); break;
  }
}

void menus(Input &in) {
  unsigned char buf[16];
  switch (in.u8() % 12) {
    case 0: g_run.menus.push_back(glutCreateMenu((in.u8() & 1) ? menu : nullptr)); break;
    case 1: glutAddMenuEntry(reinterpret_cast<const char *>(string(in, buf)), static_cast<int>(in.integer())); break;
    case 2: glutAddSubMenu(name(in), menu_id(in)); break;
    case 3: glutChangeToMenuEntry(count(in), name(in), static_cast<int>(in.integer())); break;
    case 4: glutChangeToSubMenu(count(in), name(in), menu_id(in)); break;
    case 5: glutRemoveMenuItem(count(in)); break;
    case 6: glutAttachMenu(count(in) % 5); break;
    case 7: glutDetachMenu(count(in) % 5); break;
    case 8: glutSetMenu(menu_id(in)); break;
    case 9: glutDestroyMenu(menu_id(in)); break;
    case 10: glutMenuDestroyFunc((in.u8() & 1) ? menu_destroy_self : nullptr); break;
    default:
      glutSetMenuData(scratch_block());
      (void)glutGetMenuData();
      (void)glutGetMenu();
  }
}

void queries(Input &in) {
  static const GLenum gets[] = {
      GLUT_INIT_STATE, GLUT_ELAPSED_TIME, GLUT_SCREEN_WIDTH, GLUT_SCREEN_HEIGHT_MM, GLUT_INIT_WINDOW_X,
      GLUT_INIT_WINDOW_WIDTH, GLUT_INIT_DISPLAY_MODE, GLUT_DISPLAY_MODE_POSSIBLE, GLUT_MENU_NUM_ITEMS,
      GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_VERSION, GLUT_RENDERING_CONTEXT, GLUT_WINDOW_X, GLUT_WINDOW_WIDTH,
      GLUT_WINDOW_HEIGHT, GLUT_WINDOW_BUFFER_SIZE, GLUT_WINDOW_STENCIL_SIZE, GLUT_WINDOW_DEPTH_SIZE,
      GLUT_WINDOW_ACCUM_RED_SIZE, GLUT_WINDOW_DOUBLEBUFFER, GLUT_WINDOW_PARENT, GLUT_WINDOW_NUM_CHILDREN,
      GLUT_WINDOW_CURSOR, GLUT_WINDOW_FORMAT_ID, GLUT_FULL_SCREEN, GLUT_WINDOW_BORDER_WIDTH, GLUT_WINDOW_SRGB};
  static const GLenum devices[] = {GLUT_HAS_KEYBOARD,      GLUT_HAS_MOUSE,          GLUT_NUM_MOUSE_BUTTONS,
                                   GLUT_DEVICE_KEY_REPEAT, GLUT_HAS_JOYSTICK,       GLUT_JOYSTICK_POLL_RATE,
                                   GLUT_DEVICE_IGNORE_KEY_REPEAT};
  static const GLenum layers[] = {GLUT_OVERLAY_POSSIBLE, GLUT_LAYER_IN_USE,    GLUT_HAS_OVERLAY,
                                  GLUT_TRANSPARENT_INDEX, GLUT_NORMAL_DAMAGED, GLUT_OVERLAY_DAMAGED};
  const std::uint8_t b = in.u8();
  const bool any = b & 0x80;  // any value at all
  switch (b % 8) {
    case 0: (void)glutGet(any ? static_cast<GLenum>(in.integer()) : pick(in, gets)); break;
    case 1: (void)glutDeviceGet(any ? static_cast<GLenum>(in.integer()) : pick(in, devices)); break;
    case 2: (void)glutLayerGet(any ? static_cast<GLenum>(in.integer()) : pick(in, layers)); break;
    case 3: (void)glutGetModifiers(); break;
    case 4: (void)glutVideoResizeGet(static_cast<GLenum>(in.integer())); break;
    case 5: (void)glutExtensionSupported(name(in)); break;
    case 6: (void)glutGetWindow(); break;
    default: (void)glutGetColor(static_cast<int>(in.integer()), static_cast<int>(in.integer())); break;
  }
}

void window_ops(Input &in) {
  static const int sizes[] = {0, -1, 1, 7, 64, 300, 16385};
  switch (in.u8() % 14) {
    case 0: glutReshapeWindow(pick(in, sizes), pick(in, sizes)); break;
    case 1: glutPositionWindow(static_cast<int>(in.integer()), static_cast<int>(in.integer())); break;
    case 2: glutShowWindow(); break;
    case 3: glutHideWindow(); break;
    case 4: glutIconifyWindow(); break;
    case 5: glutFullScreen(); break;
    case 6: glutLeaveFullScreen(); break;
    case 7: glutFullScreenToggle(); break;
    case 8: glutSetWindowTitle(name(in)); break;
    case 9: glutSetIconTitle(name(in)); break;
    case 10: glutSetCursor(static_cast<int>(in.integer())); break;
    case 11: glutWarpPointer(static_cast<int>(in.integer()), static_cast<int>(in.integer())); break;
    case 12:
      glutSetWindowData(scratch_block());
      (void)glutGetWindowData();
      break;
    default: glutSetColor(static_cast<int>(in.integer()), 1.0f, 0.5f, 0.0f); break;
  }
}

void settings(Input &in) {
  switch (in.u8() % 8) {
    case 0: {
      // Every option but the action on close (glutMainLoop would end the process).
      static const GLenum options[] = {GLUT_INIT_WINDOW_X,     GLUT_INIT_WINDOW_WIDTH, GLUT_INIT_WINDOW_HEIGHT,
                                       GLUT_INIT_DISPLAY_MODE, GLUT_STROKE_FONT_DRAW_JOIN_DOTS, GLUT_RENDERING_CONTEXT};
      const GLenum option = pick(in, options);
      const int value = option == GLUT_INIT_DISPLAY_MODE ? GLUT_RGBA | GLUT_DOUBLE : static_cast<int>(in.integer());
      glutSetOption(option, value);
      break;
    }
    case 1: glutIgnoreKeyRepeat(static_cast<int>(in.integer())); break;
    case 2: glutSetKeyRepeat(count(in)); break;
    case 3: glutReportErrors(); break;
    case 4: glutInitDisplayString(name(in)); break;
    case 5: glutInitWindowSize(count(in), count(in)); break;
    case 6: glutInitWindowPosition(static_cast<int>(in.integer()), static_cast<int>(in.integer())); break;
    default:
      glutEstablishOverlay();
      glutUseLayer(static_cast<GLenum>(in.integer()));
      glutPostOverlayRedisplay();
      glutRemoveOverlay();
      break;
  }
}

void glyphs(Input &in) {
  unsigned char buf[16];
  void *f = font(in);
  const int c = static_cast<int>(in.integer());
  switch (in.u8() % 10) {
    case 0: glutBitmapCharacter(f, c); break;
    case 1: glutBitmapString(f, string(in, buf)); break;
    case 2: (void)glutBitmapWidth(f, c); break;
    case 3: (void)glutBitmapLength(f, string(in, buf)); break;
    case 4: (void)glutBitmapHeight(f); break;
    case 5: glutStrokeCharacter(f, c); break;
    case 6: glutStrokeString(f, string(in, buf)); break;
    case 7: (void)glutStrokeWidthf(f, c), (void)glutStrokeWidth(f, c); break;
    case 8: (void)glutStrokeLengthf(f, string(in, buf)), (void)glutStrokeLength(f, string(in, buf)); break;
    default: (void)glutStrokeHeight(f); break;
  }
}

void draw_shape(Input &in);
void shapes(Input &in) {
  client_arrays_off();
  try {
    draw_shape(in);
  } catch (const GlutFatal &) {
    client_pointers_back();
    throw;
  }
  client_pointers_back();
}
void draw_shape(Input &in) {
  const bool wire = in.u8() & 1;
  const double a = in.real(), b = in.real();
  switch (in.u8() % 10) {
    case 0: wire ? glutWireCube(a) : glutSolidCube(a); break;
    case 1: {
      const int slices = count(in), stacks = count(in);
      wire ? glutWireSphere(a, slices, stacks) : glutSolidSphere(a, slices, stacks);
      break;
    }
    case 2: {
      const int slices = count(in), stacks = count(in);
      wire ? glutWireCone(a, b, slices, stacks) : glutSolidCone(a, b, slices, stacks);
      break;
    }
    case 3: {
      const int sides = count(in), rings = count(in);
      wire ? glutWireTorus(a, b, sides, rings) : glutSolidTorus(a, b, sides, rings);
      break;
    }
    case 4: wire ? glutWireTeapot(a) : glutSolidTeapot(a); break;
    case 5: wire ? glutWireDodecahedron() : glutSolidDodecahedron(); break;
    case 6: wire ? glutWireOctahedron() : glutSolidOctahedron(); break;
    case 7: wire ? glutWireTetrahedron() : glutSolidTetrahedron(); break;
    case 8: wire ? glutWireIcosahedron() : glutSolidIcosahedron(); break;
    default: wire ? glutWireRhombicDodecahedron() : glutSolidRhombicDodecahedron(); break;
  }
}

}  // namespace

void glut_operation(Input &in) {
  prepare();
  if (!glutGet(GLUT_INIT_STATE) && in.u8() % 16 != 0) init(in);
  const int op = in.u8() % 16;
  if (g_trace) std::fprintf(stderr, "glut operation %d\n", op);
  try {
    switch (op) {
      case 0: init(in); break;  // again: fatal when GLUT is running
      case 1: create(in); break;
      case 2: glutSetWindow(window_id(in)); break;
      case 3: glutDestroyWindow(window_id(in)); break;
      case 4:
      case 5: callback(in); break;
      case 6: menus(in); break;
      case 7: queries(in); break;
      case 8: glutSwapBuffers(); break;
      case 9: (in.u8() & 1) ? glutPostRedisplay() : glutPostWindowRedisplay(window_id(in)); break;
      case 10:
        for (int i = in.u8() % 3; i >= 0; --i) glutMainLoopEvent();
        break;
      case 11:
        // The loop ends when its idle callback has run a few times (or no window is left).
        g_run.idle_left = 1 + in.u8() % 3;
        glutIdleFunc(idle_leave);
        glutMainLoop();
        break;
      case 12: window_ops(in); break;
      case 13: settings(in); break;
      case 14: (in.u8() & 1) ? glyphs(in) : shapes(in); break;
      default:
        if (in.u8() % 4 == 0) {
          glutExit();
          g_run = {};
        } else {
          shapes(in);
        }
        break;
    }
  } catch (const GlutFatal &) {
  }
}

void glut_end() {
  // A close callback may fail inside glutExit; the windows left are destroyed by the next try.
  for (int i = 0; i < 4 && glutGet(GLUT_INIT_STATE); ++i) try {
      glutExit();
    } catch (const GlutFatal &) {
    }
  g_run = {};
}

}  // namespace mgl::fuzz
