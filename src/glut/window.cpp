// GLUT's bookkeeping: initialization, windows, callbacks, menus and state queries, with
// freeglut 3.4's behaviour (its defaults, argument parsing, error messages and exits).
#include "glut_internal.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace miniglut {

// Never destroyed: windows outlive exit(), which is how GLUT programs end, and tearing
// their contexts down after the GL library's own static destructors would crash.
State &state() {
  static State *s = new State;
  return *s;
}

// With a handler (glutInitErrorFunc) the message goes to it instead. freeglut returns to the
// failing function when the handler returns; miniglut's callers rely on fatal() not
// returning, so it exits then, and a handler that leaves by throwing finds GLUT's state as
// it was before the failing call (every check comes before the change it guards). The
// va_end is skipped on that path: a no-op on the ABIs miniGL supports.
void fatal(const char *format, ...) {
  va_list args;
  va_start(args, format);
  if (auto *handler = state().error_func) {
    handler(format, args);
  } else {
    std::fprintf(stderr, "miniglut (%s): ", state().program.c_str());
    std::vfprintf(stderr, format, args);
    std::fputc('\n', stderr);
  }
  va_end(args);
  std::exit(1);
}

void warning(const char *format, ...) {
  va_list args;
  va_start(args, format);
  if (auto *handler = state().warning_func) {
    handler(format, args);
  } else {
    std::fprintf(stderr, "miniglut (%s): ", state().program.c_str());
    std::vfprintf(stderr, format, args);
    std::fputc('\n', stderr);
  }
  va_end(args);
}

void require_init(const char *function) {
  if (!state().initialised)
    fatal(" ERROR:  Function <%s> called without first calling 'glutInit'.", function);
}

Window *window(int id) {
  auto &windows = state().windows;
  if (id < 1 || id > static_cast<int>(windows.size()))
    return nullptr;
  return windows[id - 1].get();
}

Window *current_window(const char *function) {
  require_init(function);
  Window *w = window(state().current_window);
  if (!w)
    fatal(" ERROR:  Function <%s> called with no current window defined.", function);
  return w;
}

void make_current(Window *w) {
  state().current_window = w ? w->id : 0;
  if (w && !w->surface->make_current())
    fatal("cannot make the context of window %d current", w->id);
}

static const char *error_name(GLenum e) {
  switch (e) {
  case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
  case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
  case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
  case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
  case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
  case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
  default: return "unknown GL error";
  }
}

void check_gl_errors(Window *w, const char *after) {
  if (!w)
    return;
  Window *now = window(state().current_window);
  if (now != w)
    make_current(w);
  GLenum e = glGetError();
  if (e == GL_NO_ERROR) {
    if (now && now != w)
      make_current(now);
    return;
  }
  std::string all;
  for (int i = 0; e != GL_NO_ERROR && i < 8; ++i, e = glGetError()) {
    char text[64];
    std::snprintf(text, sizeof text, "%s%s (0x%04x)", all.empty() ? "" : ", ", error_name(e), e);
    all += text;
  }
  const char *ignore = std::getenv("MINIGLUT_IGNORE_GL_ERRORS");
  if (ignore && std::strcmp(ignore, "1") == 0) {
    warning("%s left pending after the %s callback of window %d", all.c_str(), after, w->id);
  } else {
    fatal("%s left pending after the %s callback of window %d (frame time %lld ms); "
          "MINIGLUT_IGNORE_GL_ERRORS=1 reports it and goes on",
          all.c_str(), after, w->id, state().clock_ms);
  }
  if (now && now != w)
    make_current(now);
}

// A close callback that destroys its own window again (or its parent) finds the window
// already going: freeglut defers destruction to a list for the same reason.
void destroy_window(int id) {
  Window *w = window(id);
  if (!w || w->destroying)
    return;
  w->destroying = true;
  // A callback that fails (a fatal error its handler throws from) leaves the window alive.
  struct Unwound {
    int id;
    ~Unwound() {
      if (Window *w = window(id))
        w->destroying = false;
    }
  } unwound{id};
  auto children = w->children;
  for (int child : children)
    destroy_window(child);
  // The callbacks may have ended GLUT (glutExit): re-fetched after each.
  if (!(w = window(id)))
    return;
  if (w->close) {
    make_current(w);
    w->close();
    if (!(w = window(id)))
      return;
  }
  if (Window *parent = window(w->parent))
    std::erase(parent->children, id);
  if (w->native)
    windowed_destroy(*w);
  if (state().current_window == id) {
    release_current();
    state().current_window = 0;
  }
  state().windows[id - 1].reset();
}

} // namespace miniglut

using namespace miniglut;

namespace {

// "-geometry WxH+X+Y", X11's syntax (any part may be left out).
void parse_geometry(const char *text) {
  State &s = state();
  int w = 0, h = 0, x = 0, y = 0;
  char sx = '+', sy = '+';
  const char *p = text;
  bool has_size = false, has_pos = false;
  if (*p != '+' && *p != '-') {
    char *end;
    w = static_cast<int>(std::strtol(p, &end, 10));
    if (*end == 'x' || *end == 'X') {
      h = static_cast<int>(std::strtol(end + 1, &end, 10));
      has_size = true;
    }
    p = end;
  }
  if (*p == '+' || *p == '-') {
    sx = *p;
    char *end;
    x = static_cast<int>(std::strtol(p + 1, &end, 10));
    if (*end == '+' || *end == '-') {
      sy = *end;
      y = static_cast<int>(std::strtol(end + 1, &end, 10));
      has_pos = true;
    }
  }
  if (has_size && w > 0 && h > 0) {
    s.init_width = w;
    s.init_height = h;
  }
  if (has_pos) {
    s.init_x = sx == '-' ? glutGet(GLUT_SCREEN_WIDTH) - s.init_width - x : x;
    s.init_y = sy == '-' ? glutGet(GLUT_SCREEN_HEIGHT) - s.init_height - y : y;
  }
}

constexpr int kScreenWidth = 1920, kScreenHeight = 1080; // the headless screen
constexpr int kMaxWindowSize = 16384;                     // keeps a window's buffers allocatable

int create_window(const char *title, int parent, int x, int y, int width, int height) {
  State &s = state();
  auto w = std::make_unique<Window>();
  w->id = static_cast<int>(s.windows.size()) + 1;
  w->parent = parent;
  w->title = title ? title : "";
  w->x = x;
  w->y = y;
  w->width = width > 0 ? width : 300;
  w->height = height > 0 ? height : 300;
  w->display_mode = s.init_mode;
  if (w->width > kMaxWindowSize || w->height > kMaxWindowSize)
    fatal("cannot create a %dx%d window: at most %d pixels a side", w->width, w->height, kMaxWindowSize);
  // partial: glutInitDisplayMode, glutInitDisplayString: colour index (GLUT_INDEX) windows are refused
  if (w->display_mode & GLUT_INDEX)
    fatal("colour index windows (GLUT_INDEX) are not supported: miniGL renders RGBA only");
  std::string error;
  w->surface = create_surface(w->display_mode, w->width, w->height, error);
  if (!w->surface)
    fatal("cannot create a %dx%d window: %s", w->width, w->height, error.c_str());
  int id = w->id;
  s.windows.push_back(std::move(w));
  if (Window *p = window(parent))
    p->children.push_back(id);
  make_current(window(id));
  s.current_menu = 0;
  return id;
}

template <class F> void set_window_callback(const char *name, F Window::*member, F callback) {
  Window *w = current_window(name);
  w->*member = callback;
}

Menu *current_menu(const char *function) {
  require_init(function);
  State &s = state();
  if (s.current_menu < 1 || s.current_menu > static_cast<int>(s.menus.size()) || !s.menus[s.current_menu - 1])
    fatal(" ERROR:  Function <%s> called with no current menu defined.", function);
  return s.menus[s.current_menu - 1].get();
}

Menu *menu_by_id(int id) {
  auto &menus = state().menus;
  if (id < 1 || id > static_cast<int>(menus.size()))
    return nullptr;
  return menus[id - 1].get();
}

int gl_integer(GLenum pname) {
  GLint v = 0;
  glGetIntegerv(pname, &v);
  return v;
}

} // namespace

extern "C" {

void glutInit(int *pargc, char **argv) {
  State &s = state();
  if (s.initialised)
    fatal("illegal glutInit() reinitialization attempt");
  if (pargc && *pargc > 0 && argv && argv[0] && argv[0][0])
    s.program = argv[0];
  s.initialised = true;
  s.clock_ms = 0;
  // The backend: headless when asked or without a display, else a window if one opens.
  const char *headless = std::getenv("MINIGLUT_HEADLESS");
  const char *display = std::getenv("DISPLAY");
  const char *wayland = std::getenv("WAYLAND_DISPLAY");
  bool want_window = !(headless && std::strcmp(headless, "1") == 0) && ((display && *display) || (wayland && *wayland));
  s.windowed = want_window && windowed_start();
  if (want_window && !s.windowed)
    warning("no window can be opened (the windowed backend is not built in, or GLFW cannot reach the display): "
            "rendering headless");
  // freeglut's arguments, removed from argv (the X ones are accepted and have no effect
  // headless: -display, -direct, -indirect, -iconic, -sync; -gldebug reports GL errors).
  if (pargc && argv) {
    int argc = *pargc;
    std::vector<char *> kept;
    for (int i = 0; i < argc; ++i) {
      const char *a = argv[i];
      if (i == 0 || !a) {
        kept.push_back(argv[i]);
      } else if (!std::strcmp(a, "-display") || !std::strcmp(a, "-geometry")) {
        if (i + 1 >= argc)
          fatal(!std::strcmp(a, "-display") ? "-display parameter must be followed by display name"
                                            : "-geometry parameter must be followed by window geometry settings");
        if (!std::strcmp(a, "-geometry"))
          parse_geometry(argv[i + 1]);
        ++i;
      } else if (!std::strcmp(a, "-direct") || !std::strcmp(a, "-indirect") || !std::strcmp(a, "-iconic") ||
                 !std::strcmp(a, "-gldebug") || !std::strcmp(a, "-sync")) {
      } else {
        kept.push_back(argv[i]);
      }
    }
    for (size_t i = 0; i < kept.size(); ++i)
      argv[i] = kept[i];
    if (static_cast<int>(kept.size()) < argc)
      argv[kept.size()] = nullptr;
    *pargc = static_cast<int>(kept.size());
  }
}

void glutInitWindowPosition(int x, int y) {
  state().init_x = x;
  state().init_y = y;
}

void glutInitWindowSize(int width, int height) {
  // freeglut keeps the default when either is not positive.
  if (width > 0 && height > 0) {
    state().init_width = width;
    state().init_height = height;
  }
}

void glutInitDisplayMode(unsigned int mode) { state().init_mode = mode; }

// The display string's capabilities, mapped onto the mode bits they select.
void glutInitDisplayString(const char *text) {
  unsigned mode = 0;
  std::istringstream in(text ? text : "");
  std::string word;
  while (in >> word) {
    std::string name = word.substr(0, word.find_first_of("=<>!~"));
    if (name == "rgba" || name == "rgb" || name == "red" || name == "green" || name == "blue") mode |= GLUT_RGBA;
    else if (name == "alpha") mode |= GLUT_ALPHA;
    else if (name == "acca" || name == "acc") mode |= GLUT_ACCUM;
    else if (name == "depth") mode |= GLUT_DEPTH;
    else if (name == "stencil") mode |= GLUT_STENCIL;
    else if (name == "double") mode |= GLUT_DOUBLE;
    else if (name == "single") mode &= ~GLUT_DOUBLE;
    else if (name == "samples") mode |= GLUT_MULTISAMPLE;
    else if (name == "stereo") mode |= GLUT_STEREO;
    else if (name == "index" || name == "buffer") mode |= GLUT_INDEX;
    else if (name == "luminance") mode |= GLUT_LUMINANCE;
    else warning("WARNING - Display string token not recognized:  %s", name.c_str());
  }
  state().init_mode = mode;
}

int glutCreateWindow(const char *title) {
  require_init("glutCreateWindow");
  State &s = state();
  return create_window(title, 0, s.init_x >= 0 ? s.init_x : 0, s.init_y >= 0 ? s.init_y : 0, s.init_width,
                       s.init_height);
}

int glutCreateSubWindow(int parent, int x, int y, int width, int height) {
  require_init("glutCreateSubWindow");
  Window *p = window(parent);
  if (!p)
    fatal(" ERROR:  Function <%s> called with invalid window %d.", "glutCreateSubWindow", parent);
  // freeglut: negative positions and sizes count from the parent's far edge.
  if (x < 0) x = p->width + x;
  if (y < 0) y = p->height + y;
  if (width < 0) width = p->width - x + width;
  if (height < 0) height = p->height - y + height;
  return create_window("", parent, x, y, width, height);
}

void glutDestroyWindow(int id) {
  require_init("glutDestroyWindow");
  if (!window(id)) {
    warning("glutDestroyWindow: window %d does not exist", id);
    return;
  }
  destroy_window(id);
}

void glutSetWindow(int id) {
  require_init("glutSetWindow");
  Window *w = window(id);
  if (!w)
    fatal("glutSetWindow(): window ID %d not found!", id);
  make_current(w);
}

int glutGetWindow(void) {
  require_init("glutGetWindow");
  return window(state().current_window) ? state().current_window : 0;
}

void glutSetWindowTitle(const char *title) {
  Window *w = current_window("glutSetWindowTitle");
  if (!w->parent)
    w->title = title ? title : "";
}
void glutSetIconTitle(const char *) { current_window("glutSetIconTitle"); }

void glutReshapeWindow(int width, int height) {
  Window *w = current_window("glutReshapeWindow");
  if (width <= 0 || height <= 0 || width > kMaxWindowSize || height > kMaxWindowSize)
    fatal("glutReshapeWindow(): %d x %d: width and height must be 1 to %d", width, height, kMaxWindowSize);
  w->fullscreen = false;
  if (width != w->width || height != w->height) {
    w->width = width;
    w->height = height;
    w->size_changed = true;
  }
}

void glutPositionWindow(int x, int y) {
  Window *w = current_window("glutPositionWindow");
  w->fullscreen = false;
  w->x = x;
  w->y = y;
  w->position_changed = true;
}

void glutShowWindow(void) {
  Window *w = current_window("glutShowWindow");
  w->visible = true;
  w->redisplay = true;
}
void glutHideWindow(void) { current_window("glutHideWindow")->visible = false; }
void glutIconifyWindow(void) { current_window("glutIconifyWindow")->visible = false; }
void glutPushWindow(void) { current_window("glutPushWindow"); }
void glutPopWindow(void) { current_window("glutPopWindow"); }

void glutFullScreen(void) {
  Window *w = current_window("glutFullScreen");
  if (w->parent) {
    warning("glutFullScreen called on a subwindow, ignoring...");
    return;
  }
  if (w->fullscreen)
    return;
  w->saved_x = w->x;
  w->saved_y = w->y;
  w->saved_width = w->width;
  w->saved_height = w->height;
  w->fullscreen = true;
  w->x = w->y = 0;
  if (w->width != kScreenWidth || w->height != kScreenHeight) {
    w->width = kScreenWidth;
    w->height = kScreenHeight;
    w->size_changed = true;
  }
}

void glutLeaveFullScreen(void) {
  Window *w = current_window("glutLeaveFullScreen");
  if (!w->fullscreen)
    return;
  w->fullscreen = false;
  w->x = w->saved_x;
  w->y = w->saved_y;
  if (w->width != w->saved_width || w->height != w->saved_height) {
    w->width = w->saved_width;
    w->height = w->saved_height;
    w->size_changed = true;
  }
}

void glutFullScreenToggle(void) {
  if (current_window("glutFullScreenToggle")->fullscreen)
    glutLeaveFullScreen();
  else
    glutFullScreen();
}

void glutPostWindowRedisplay(int id) {
  require_init("glutPostWindowRedisplay");
  Window *w = window(id);
  if (!w)
    fatal(" ERROR:  Function <%s> called with invalid window %d.", "glutPostWindowRedisplay", id);
  w->redisplay = true;
}
void glutPostRedisplay(void) { current_window("glutPostRedisplay")->redisplay = true; }

void glutSwapBuffers(void) {
  Window *w = current_window("glutSwapBuffers");
  glFlush();
  if (!(w->display_mode & GLUT_DOUBLE))
    return; // freeglut: a flush for single-buffered windows
  w->surface->read(w->presented);
  w->presented_width = w->width;
  w->presented_height = w->height;
}

void glutWarpPointer(int, int) { current_window("glutWarpPointer"); }
void glutSetCursor(int cursor) { current_window("glutSetCursor")->cursor = cursor; }

void glutEstablishOverlay(void) {}
void glutRemoveOverlay(void) {}
void glutUseLayer(GLenum) {}
void glutPostOverlayRedisplay(void) {}
void glutPostWindowOverlayRedisplay(int) {}
void glutShowOverlay(void) {}
void glutHideOverlay(void) {}

// --- Callbacks ---
void glutDisplayFunc(void (*f)(void)) {
  if (!f)
    fatal("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut 2.0.1+");
  set_window_callback("glutDisplayFunc", &Window::display, f);
}
void glutReshapeFunc(void (*f)(int, int)) { set_window_callback("glutReshapeFunc", &Window::reshape, f); }
void glutKeyboardFunc(void (*f)(unsigned char, int, int)) {
  set_window_callback("glutKeyboardFunc", &Window::keyboard, f);
}
void glutKeyboardUpFunc(void (*f)(unsigned char, int, int)) {
  set_window_callback("glutKeyboardUpFunc", &Window::keyboard_up, f);
}
void glutSpecialFunc(void (*f)(int, int, int)) { set_window_callback("glutSpecialFunc", &Window::special, f); }
void glutSpecialUpFunc(void (*f)(int, int, int)) {
  set_window_callback("glutSpecialUpFunc", &Window::special_up, f);
}
void glutMouseFunc(void (*f)(int, int, int, int)) { set_window_callback("glutMouseFunc", &Window::mouse, f); }
void glutMotionFunc(void (*f)(int, int)) { set_window_callback("glutMotionFunc", &Window::motion, f); }
void glutPassiveMotionFunc(void (*f)(int, int)) {
  set_window_callback("glutPassiveMotionFunc", &Window::passive_motion, f);
}
void glutEntryFunc(void (*f)(int)) { set_window_callback("glutEntryFunc", &Window::entry, f); }
void glutVisibilityFunc(void (*f)(int)) { set_window_callback("glutVisibilityFunc", &Window::visibility, f); }
void glutWindowStatusFunc(void (*f)(int)) {
  set_window_callback("glutWindowStatusFunc", &Window::window_status, f);
}
void glutMouseWheelFunc(void (*f)(int, int, int, int)) {
  set_window_callback("glutMouseWheelFunc", &Window::mouse_wheel, f);
}
void glutCloseFunc(void (*f)(void)) { set_window_callback("glutCloseFunc", &Window::close, f); }
void glutWMCloseFunc(void (*f)(void)) { set_window_callback("glutWMCloseFunc", &Window::close, f); }
void glutPositionFunc(void (*f)(int, int)) { set_window_callback("glutPositionFunc", &Window::position, f); }
void glutOverlayDisplayFunc(void (*f)(void)) {
  set_window_callback("glutOverlayDisplayFunc", &Window::overlay_display, f);
}
void glutJoystickFunc(void (*f)(unsigned int, int, int, int), int) {
  set_window_callback("glutJoystickFunc", &Window::joystick, f);
}
void glutSpaceballMotionFunc(void (*f)(int, int, int)) {
  set_window_callback("glutSpaceballMotionFunc", &Window::spaceball_motion, f);
}
void glutSpaceballRotateFunc(void (*f)(int, int, int)) {
  set_window_callback("glutSpaceballRotateFunc", &Window::spaceball_rotate, f);
}
void glutSpaceballButtonFunc(void (*f)(int, int)) {
  set_window_callback("glutSpaceballButtonFunc", &Window::spaceball_button, f);
}
void glutButtonBoxFunc(void (*f)(int, int)) { set_window_callback("glutButtonBoxFunc", &Window::button_box, f); }
void glutDialsFunc(void (*f)(int, int)) { set_window_callback("glutDialsFunc", &Window::dials, f); }
void glutTabletMotionFunc(void (*f)(int, int)) {
  set_window_callback("glutTabletMotionFunc", &Window::tablet_motion, f);
}
void glutTabletButtonFunc(void (*f)(int, int, int, int)) {
  set_window_callback("glutTabletButtonFunc", &Window::tablet_button, f);
}
void glutIdleFunc(void (*f)(void)) {
  require_init("glutIdleFunc");
  state().idle = f;
}
void glutTimerFunc(unsigned int ms, void (*f)(int), int value) {
  require_init("glutTimerFunc");
  State &s = state();
  s.timers.push_back(Timer{s.clock_ms + static_cast<long long>(ms), s.timer_order++, f, value});
}
void glutMenuStatusFunc(void (*f)(int, int, int)) {
  require_init("glutMenuStatusFunc");
  state().menu_status = f;
}
void glutMenuStateFunc(void (*f)(int)) {
  require_init("glutMenuStateFunc");
  state().menu_state = f;
}
void glutForceJoystickFunc(void) {}

// --- Menus ---
int glutCreateMenu(void (*callback)(int)) {
  require_init("glutCreateMenu");
  State &s = state();
  auto m = std::make_unique<Menu>();
  m->id = static_cast<int>(s.menus.size()) + 1;
  m->callback = callback;
  s.menus.push_back(std::move(m));
  s.current_menu = static_cast<int>(s.menus.size());
  return s.current_menu;
}

void glutDestroyMenu(int id) {
  require_init("glutDestroyMenu");
  Menu *m = menu_by_id(id);
  if (!m)
    fatal(" ERROR:  Function <%s> called with invalid menu %d.", "glutDestroyMenu", id);
  if (m->destroying)
    return; // its destroy callback destroying it again
  State &s = state();
  if (m->destroy) {
    // As for windows: a failing callback leaves the menu, and the current menu, as they were.
    struct Unwound {
      int id, saved;
      bool done = false;
      ~Unwound() {
        if (done)
          return;
        state().current_menu = saved;
        if (Menu *m = menu_by_id(id))
          m->destroying = false;
      }
    } unwound{id, s.current_menu};
    m->destroying = true;
    s.current_menu = id;
    m->destroy();
    unwound.done = true;
    if (!(m = menu_by_id(id)))
      return; // the callback ended GLUT (glutExit)
    s.current_menu = unwound.saved;
  }
  for (auto &w : s.windows)
    if (w)
      for (int &b : w->menu)
        if (b == id)
          b = 0;
  for (auto &other : s.menus)
    if (other)
      std::erase_if(other->entries, [id](const MenuEntry &e) { return e.submenu && e.value == id; });
  s.menus[id - 1].reset();
  if (s.current_menu == id)
    s.current_menu = 0;
}

int glutGetMenu(void) {
  require_init("glutGetMenu");
  return menu_by_id(state().current_menu) ? state().current_menu : 0;
}

void glutSetMenu(int id) {
  require_init("glutSetMenu");
  if (!menu_by_id(id))
    fatal(" ERROR:  Function <%s> called with invalid menu %d.", "glutSetMenu", id);
  state().current_menu = id;
}

void glutAddMenuEntry(const char *label, int value) {
  current_menu("glutAddMenuEntry")->entries.push_back(MenuEntry{label ? label : "", value, false});
}

void glutAddSubMenu(const char *label, int sub) {
  Menu *m = current_menu("glutAddSubMenu");
  if (!menu_by_id(sub))
    fatal(" ERROR:  Function <%s> called with invalid menu %d.", "glutAddSubMenu", sub);
  m->entries.push_back(MenuEntry{label ? label : "", sub, true});
}

static MenuEntry &menu_item(const char *function, int item) {
  Menu *m = current_menu(function);
  if (item < 1 || item > static_cast<int>(m->entries.size()))
    fatal(" ERROR:  Function <%s> called with invalid menu item %d (the menu has %zu).", function, item,
          m->entries.size());
  return m->entries[item - 1];
}

void glutChangeToMenuEntry(int item, const char *label, int value) {
  menu_item("glutChangeToMenuEntry", item) = MenuEntry{label ? label : "", value, false};
}

void glutChangeToSubMenu(int item, const char *label, int sub) {
  MenuEntry &e = menu_item("glutChangeToSubMenu", item);
  if (!menu_by_id(sub))
    fatal(" ERROR:  Function <%s> called with invalid menu %d.", "glutChangeToSubMenu", sub);
  e = MenuEntry{label ? label : "", sub, true};
}

void glutRemoveMenuItem(int item) {
  menu_item("glutRemoveMenuItem", item);
  auto &entries = current_menu("glutRemoveMenuItem")->entries;
  entries.erase(entries.begin() + (item - 1));
}

void glutAttachMenu(int button) {
  Window *w = current_window("glutAttachMenu");
  Menu *m = current_menu("glutAttachMenu");
  if (button >= 0 && button < 3)
    w->menu[button] = m->id;
}

void glutDetachMenu(int button) {
  Window *w = current_window("glutDetachMenu");
  current_menu("glutDetachMenu");
  if (button >= 0 && button < 3)
    w->menu[button] = 0;
}

void *glutGetMenuData(void) { return current_menu("glutGetMenuData")->data; }
void glutSetMenuData(void *data) { current_menu("glutSetMenuData")->data = data; }
void glutMenuDestroyFunc(void (*f)(void)) { current_menu("glutMenuDestroyFunc")->destroy = f; }
void *glutGetWindowData(void) { return current_window("glutGetWindowData")->data; }
void glutSetWindowData(void *data) { current_window("glutSetWindowData")->data = data; }

// --- State ---
int glutGet(GLenum query) {
  State &s = state();
  switch (query) {
  case GLUT_INIT_STATE: return s.initialised;
  case GLUT_ELAPSED_TIME: return static_cast<int>(s.clock_ms);
  }
  require_init("glutGet");
  Window *w = window(s.current_window);
  switch (query) {
  case GLUT_SCREEN_WIDTH: return kScreenWidth;
  case GLUT_SCREEN_HEIGHT: return kScreenHeight;
  case GLUT_SCREEN_WIDTH_MM: return kScreenWidth * 254 / 960;   // 96 dots per inch
  case GLUT_SCREEN_HEIGHT_MM: return kScreenHeight * 254 / 960;
  case GLUT_INIT_WINDOW_X: return s.init_x;
  case GLUT_INIT_WINDOW_Y: return s.init_y;
  case GLUT_INIT_WINDOW_WIDTH: return s.init_width;
  case GLUT_INIT_WINDOW_HEIGHT: return s.init_height;
  case GLUT_INIT_DISPLAY_MODE: return static_cast<int>(s.init_mode);
  case GLUT_DISPLAY_MODE_POSSIBLE: return !(s.init_mode & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE));
  case GLUT_MENU_NUM_ITEMS: {
    Menu *m = menu_by_id(s.current_menu);
    return m ? static_cast<int>(m->entries.size()) : 0;
  }
  case GLUT_ACTION_ON_WINDOW_CLOSE: return s.action_on_close;
  case GLUT_STROKE_FONT_DRAW_JOIN_DOTS: return s.stroke_join_dots;
  case GLUT_VERSION: return 30400;
  case GLUT_RENDERING_CONTEXT: return GLUT_CREATE_NEW_CONTEXT;
  case GLUT_DIRECT_RENDERING: return GLUT_FORCE_DIRECT_CONTEXT;
  case GLUT_INIT_MAJOR_VERSION: return 1;
  case GLUT_INIT_MINOR_VERSION: return 0;
  case GLUT_INIT_FLAGS: return 0;
  case GLUT_INIT_PROFILE: return 0;
  }
  if (!w)
    return 0; // freeglut answers window queries without a window with 0
  switch (query) {
  case GLUT_WINDOW_X: return w->x;
  case GLUT_WINDOW_Y: return w->y;
  case GLUT_WINDOW_WIDTH: return w->width;
  case GLUT_WINDOW_HEIGHT: return w->height;
  case GLUT_WINDOW_BORDER_WIDTH: return 0;
  case GLUT_WINDOW_HEADER_HEIGHT: return 0;
  case GLUT_WINDOW_BUFFER_SIZE:
    return gl_integer(GL_RED_BITS) + gl_integer(GL_GREEN_BITS) + gl_integer(GL_BLUE_BITS) + gl_integer(GL_ALPHA_BITS);
  case GLUT_WINDOW_STENCIL_SIZE: return gl_integer(GL_STENCIL_BITS);
  case GLUT_WINDOW_DEPTH_SIZE: return gl_integer(GL_DEPTH_BITS);
  case GLUT_WINDOW_RED_SIZE: return gl_integer(GL_RED_BITS);
  case GLUT_WINDOW_GREEN_SIZE: return gl_integer(GL_GREEN_BITS);
  case GLUT_WINDOW_BLUE_SIZE: return gl_integer(GL_BLUE_BITS);
  case GLUT_WINDOW_ALPHA_SIZE: return gl_integer(GL_ALPHA_BITS);
  case GLUT_WINDOW_ACCUM_RED_SIZE: return gl_integer(GL_ACCUM_RED_BITS);
  case GLUT_WINDOW_ACCUM_GREEN_SIZE: return gl_integer(GL_ACCUM_GREEN_BITS);
  case GLUT_WINDOW_ACCUM_BLUE_SIZE: return gl_integer(GL_ACCUM_BLUE_BITS);
  case GLUT_WINDOW_ACCUM_ALPHA_SIZE: return gl_integer(GL_ACCUM_ALPHA_BITS);
  case GLUT_WINDOW_DOUBLEBUFFER: return (w->display_mode & GLUT_DOUBLE) ? 1 : 0;
  case GLUT_WINDOW_RGBA: return 1;
  case GLUT_WINDOW_PARENT: return w->parent;
  case GLUT_WINDOW_NUM_CHILDREN: return static_cast<int>(w->children.size());
  case GLUT_WINDOW_COLORMAP_SIZE: return 0;
  case GLUT_WINDOW_NUM_SAMPLES: return 0;
  case GLUT_WINDOW_STEREO: return 0;
  case GLUT_WINDOW_CURSOR: return w->cursor;
  case GLUT_WINDOW_FORMAT_ID: return 1;
  case GLUT_WINDOW_SRGB: return 0;
  case GLUT_FULL_SCREEN: return w->fullscreen;
  }
  warning("glutGet(): missing enum handle %d", query);
  return -1;
}

int glutDeviceGet(GLenum query) {
  require_init("glutDeviceGet");
  switch (query) {
  case GLUT_HAS_KEYBOARD: return 1;
  case GLUT_HAS_MOUSE: return 1;
  case GLUT_NUM_MOUSE_BUTTONS: return 3;
  case GLUT_DEVICE_IGNORE_KEY_REPEAT: return state().ignore_key_repeat;
  case GLUT_DEVICE_KEY_REPEAT: return state().key_repeat;
  case GLUT_HAS_SPACEBALL:
  case GLUT_HAS_DIAL_AND_BUTTON_BOX:
  case GLUT_HAS_TABLET:
  case GLUT_NUM_SPACEBALL_BUTTONS:
  case GLUT_NUM_BUTTON_BOX_BUTTONS:
  case GLUT_NUM_DIALS:
  case GLUT_NUM_TABLET_BUTTONS:
  case GLUT_HAS_JOYSTICK:
  case GLUT_OWNS_JOYSTICK:
  case GLUT_JOYSTICK_BUTTONS:
  case GLUT_JOYSTICK_AXES:
  case GLUT_JOYSTICK_POLL_RATE: return 0;
  }
  warning("glutDeviceGet(): missing enum handle %d", query);
  return -1;
}

int glutGetModifiers(void) {
  require_init("glutGetModifiers");
  if (state().modifiers < 0) {
    warning("glutGetModifiers() called outside an input callback");
    return 0;
  }
  return state().modifiers;
}

int glutLayerGet(GLenum query) {
  require_init("glutLayerGet");
  switch (query) {
  case GLUT_OVERLAY_POSSIBLE: return 0;
  case GLUT_LAYER_IN_USE: return GLUT_NORMAL;
  case GLUT_HAS_OVERLAY: return 0;
  case GLUT_TRANSPARENT_INDEX: return -1;
  case GLUT_NORMAL_DAMAGED: return 0;
  case GLUT_OVERLAY_DAMAGED: return -1;
  }
  warning("glutLayerGet(): missing enum handle %d", query);
  return -1;
}

int glutVideoResizeGet(GLenum query) {
  require_init("glutVideoResizeGet");
  return query == GLUT_VIDEO_RESIZE_POSSIBLE || query == GLUT_VIDEO_RESIZE_IN_USE ? 0 : -1;
}
void glutSetupVideoResizing(void) {}
void glutStopVideoResizing(void) {}
void glutVideoResize(int, int, int, int) {}
void glutVideoPan(int, int, int, int) {}

void glutSetColor(int, GLfloat, GLfloat, GLfloat) { current_window("glutSetColor"); }
GLfloat glutGetColor(int, int) {
  current_window("glutGetColor");
  return -1.0f; // as for any RGBA window
}
void glutCopyColormap(int) { current_window("glutCopyColormap"); }

void glutIgnoreKeyRepeat(int ignore) { state().ignore_key_repeat = ignore != 0; }
void glutSetKeyRepeat(int mode) {
  if (mode == GLUT_KEY_REPEAT_OFF || mode == GLUT_KEY_REPEAT_ON || mode == GLUT_KEY_REPEAT_DEFAULT)
    state().key_repeat = mode;
  else
    fatal("Invalid glutSetKeyRepeat mode: %d", mode);
}

int glutExtensionSupported(const char *name) {
  require_init("glutExtensionSupported");
  if (!name || !*name || std::strchr(name, ' ') || !window(state().current_window))
    return 0;
  const char *all = reinterpret_cast<const char *>(glGetString(GL_EXTENSIONS));
  if (!all)
    return 0;
  size_t n = std::strlen(name);
  for (const char *p = all; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
      return 1;
  return 0;
}

void glutReportErrors(void) {
  Window *w = window(state().current_window);
  if (!w)
    return;
  for (GLenum e; (e = glGetError()) != GL_NO_ERROR;)
    warning("GL error: %s (0x%04x)", error_name(e), e);
}

void glutSetOption(GLenum option, int value) {
  require_init("glutSetOption");
  switch (option) {
  case GLUT_ACTION_ON_WINDOW_CLOSE: state().action_on_close = value; break;
  case GLUT_INIT_WINDOW_X: state().init_x = value; break;
  case GLUT_INIT_WINDOW_Y: state().init_y = value; break;
  case GLUT_INIT_WINDOW_WIDTH: state().init_width = value; break;
  case GLUT_INIT_WINDOW_HEIGHT: state().init_height = value; break;
  case GLUT_INIT_DISPLAY_MODE: state().init_mode = static_cast<unsigned>(value); break;
  case GLUT_STROKE_FONT_DRAW_JOIN_DOTS: state().stroke_join_dots = value != 0; break;
  default: break; // freeglut ignores options that have no meaning here
  }
}

void glutInitErrorFunc(void (*callback)(const char *, va_list)) { state().error_func = callback; }
void glutInitWarningFunc(void (*callback)(const char *, va_list)) { state().warning_func = callback; }

void glutInitContextVersion(int, int) {}
void glutInitContextFlags(int) {}
void glutInitContextProfile(int) {}

} // extern "C"
