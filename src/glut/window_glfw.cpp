// The windowed backend through GLFW: each top-level GLUT window is a GLFW window whose
// own (system) GL context only presents miniGL's image of it (glDrawPixels, then a
// swap with vsync); GLFW's input is delivered to the GLUT callbacks as freeglut delivers
// X11's. The presenting GL calls go to the system's libGL through glfwGetProcAddress,
// never to miniGL's names.
#include "glut_internal.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <map>

namespace miniglut {

bool x11_window_pixels(GLFWwindow *window, int width, int height, std::vector<std::uint8_t> &rgba);

namespace {

// System GL entry points, GL 1.1 only.
constexpr unsigned kGL_RGBA = 0x1908, kGL_UNSIGNED_BYTE = 0x1401, kGL_UNPACK_ALIGNMENT = 0x0CF5,
                   kGL_COLOR_BUFFER_BIT = 0x4000;
struct SystemGL {
  void (*Viewport)(int, int, int, int) = nullptr;
  void (*RasterPos2f)(float, float) = nullptr;
  void (*PixelZoom)(float, float) = nullptr;
  void (*PixelStorei)(unsigned, int) = nullptr;
  void (*DrawPixels)(int, int, unsigned, unsigned, const void *) = nullptr;
  void (*ClearColor)(float, float, float, float) = nullptr;
  void (*Clear)(unsigned) = nullptr;
  void (*Finish)() = nullptr;
  bool loaded = false;
};
SystemGL sys;

template <class F> void load(F &f, const char *name) { f = reinterpret_cast<F>(glfwGetProcAddress(name)); }

std::chrono::steady_clock::time_point start_time;
GLFWwindow *shared_context = nullptr;

Window *owner(GLFWwindow *native) {
  int id = static_cast<int>(reinterpret_cast<intptr_t>(glfwGetWindowUserPointer(native)));
  return window(id);
}

int modifiers_of(int mods) {
  int m = 0;
  if (mods & GLFW_MOD_SHIFT) m |= GLUT_ACTIVE_SHIFT;
  if (mods & GLFW_MOD_CONTROL) m |= GLUT_ACTIVE_CTRL;
  if (mods & GLFW_MOD_ALT) m |= GLUT_ACTIVE_ALT;
  return m;
}

int current_mods = 0;
int last_key = -1;
std::map<int, unsigned char> key_chars; // the character each held key typed, for key up

void pointer(GLFWwindow *native, int &x, int &y) {
  double fx, fy;
  glfwGetCursorPos(native, &fx, &fy);
  x = static_cast<int>(fx);
  y = static_cast<int>(fy);
}

int special_of(int key) {
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return GLUT_KEY_F1 + (key - GLFW_KEY_F1);
  switch (key) {
  case GLFW_KEY_LEFT: return GLUT_KEY_LEFT;
  case GLFW_KEY_UP: return GLUT_KEY_UP;
  case GLFW_KEY_RIGHT: return GLUT_KEY_RIGHT;
  case GLFW_KEY_DOWN: return GLUT_KEY_DOWN;
  case GLFW_KEY_PAGE_UP: return GLUT_KEY_PAGE_UP;
  case GLFW_KEY_PAGE_DOWN: return GLUT_KEY_PAGE_DOWN;
  case GLFW_KEY_HOME: return GLUT_KEY_HOME;
  case GLFW_KEY_END: return GLUT_KEY_END;
  case GLFW_KEY_INSERT: return GLUT_KEY_INSERT;
  case GLFW_KEY_NUM_LOCK: return GLUT_KEY_NUM_LOCK;
  case GLFW_KEY_LEFT_SHIFT: return GLUT_KEY_SHIFT_L;
  case GLFW_KEY_RIGHT_SHIFT: return GLUT_KEY_SHIFT_R;
  case GLFW_KEY_LEFT_CONTROL: return GLUT_KEY_CTRL_L;
  case GLFW_KEY_RIGHT_CONTROL: return GLUT_KEY_CTRL_R;
  case GLFW_KEY_LEFT_ALT: return GLUT_KEY_ALT_L;
  case GLFW_KEY_RIGHT_ALT: return GLUT_KEY_ALT_R;
  default: return -1;
  }
}

// Keys whose characters GLFW's character callback does not report.
int control_char_of(int key, int mods) {
  switch (key) {
  case GLFW_KEY_ESCAPE: return 27;
  case GLFW_KEY_ENTER:
  case GLFW_KEY_KP_ENTER: return 13;
  case GLFW_KEY_TAB: return 9;
  case GLFW_KEY_BACKSPACE: return 8;
  case GLFW_KEY_DELETE: return 127;
  }
  if ((mods & GLFW_MOD_CONTROL) && key >= GLFW_KEY_A && key <= GLFW_KEY_Z)
    return key - GLFW_KEY_A + 1; // as X11 delivers Ctrl+letter
  return -1;
}

void on_key(GLFWwindow *native, int key, int, int action, int mods) {
  Window *w = owner(native);
  if (!w) return;
  current_mods = modifiers_of(mods);
  int x, y;
  pointer(native, x, y);
  bool down = action != GLFW_RELEASE;
  if (action == GLFW_REPEAT && state().ignore_key_repeat) return;
  if (int special = special_of(key); special >= 0) {
    deliver_special(w, special, down, x, y, current_mods);
    return;
  }
  if (int c = control_char_of(key, mods); c >= 0) {
    deliver_keyboard(w, static_cast<unsigned char>(c), down, x, y, current_mods);
    return;
  }
  if (down) {
    last_key = key; // the character callback that follows names its character
  } else if (auto it = key_chars.find(key); it != key_chars.end()) {
    unsigned char c = it->second;
    key_chars.erase(it);
    deliver_keyboard(w, c, false, x, y, current_mods);
  }
}

void on_char(GLFWwindow *native, unsigned int codepoint) {
  Window *w = owner(native);
  if (!w || codepoint > 255) return;
  int x, y;
  pointer(native, x, y);
  if (last_key >= 0)
    key_chars[last_key] = static_cast<unsigned char>(codepoint);
  deliver_keyboard(w, static_cast<unsigned char>(codepoint), true, x, y, current_mods);
}

void on_button(GLFWwindow *native, int button, int action, int mods) {
  Window *w = owner(native);
  if (!w) return;
  int glut_button = button == GLFW_MOUSE_BUTTON_LEFT ? GLUT_LEFT_BUTTON
                    : button == GLFW_MOUSE_BUTTON_RIGHT ? GLUT_RIGHT_BUTTON
                    : button == GLFW_MOUSE_BUTTON_MIDDLE ? GLUT_MIDDLE_BUTTON
                                                         : button;
  int x, y;
  pointer(native, x, y);
  deliver_mouse(w, glut_button, action == GLFW_PRESS ? GLUT_DOWN : GLUT_UP, x, y, modifiers_of(mods));
}

void on_cursor(GLFWwindow *native, double x, double y) {
  if (Window *w = owner(native))
    deliver_motion(w, static_cast<int>(x), static_cast<int>(y));
}

void on_scroll(GLFWwindow *native, double, double dy) {
  Window *w = owner(native);
  if (!w || dy == 0.0) return;
  int x, y;
  pointer(native, x, y);
  deliver_wheel(w, dy > 0 ? 1 : -1, x, y, current_mods);
}

void on_enter(GLFWwindow *native, int entered) {
  if (Window *w = owner(native))
    deliver_entry(w, entered ? GLUT_ENTERED : GLUT_LEFT);
}

void on_size(GLFWwindow *native, int width, int height) {
  Window *w = owner(native);
  if (!w || width <= 0 || height <= 0) return;
  if (width != w->width || height != w->height) {
    w->width = width;
    w->height = height;
    w->size_changed = true;
  }
}

void on_position(GLFWwindow *native, int x, int y) {
  if (Window *w = owner(native)) {
    w->x = x;
    w->y = y;
    w->position_changed = true;
  }
}

void on_iconify(GLFWwindow *native, int iconified) {
  Window *w = owner(native);
  if (!w) return;
  w->visible = !iconified;
  if (!iconified) w->redisplay = true;
  int id = w->id;
  make_current(w);
  if (w->window_status) w->window_status(iconified ? GLUT_HIDDEN : GLUT_FULLY_RETAINED);
  if ((w = window(id)) && w->visibility) w->visibility(iconified ? GLUT_NOT_VISIBLE : GLUT_VISIBLE);
}

void on_refresh(GLFWwindow *native) {
  if (Window *w = owner(native))
    w->damaged = true; // presented again after the next iteration
}

void on_close(GLFWwindow *native) {
  glfwSetWindowShouldClose(native, GLFW_FALSE);
  if (Window *w = owner(native))
    deliver_close(w);
}

GLFWwindow *open(Window &w) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  GLFWwindow *native = glfwCreateWindow(w.width, w.height, w.title.c_str(), nullptr, shared_context);
  if (!native)
    fatal("glfwCreateWindow failed for a %dx%d window", w.width, w.height);
  if (!shared_context)
    shared_context = native;
  glfwSetWindowUserPointer(native, reinterpret_cast<void *>(static_cast<intptr_t>(w.id)));
  if (w.x > 0 || w.y > 0)
    glfwSetWindowPos(native, w.x, w.y);
  glfwSetKeyCallback(native, on_key);
  glfwSetCharCallback(native, on_char);
  glfwSetMouseButtonCallback(native, on_button);
  glfwSetCursorPosCallback(native, on_cursor);
  glfwSetScrollCallback(native, on_scroll);
  glfwSetCursorEnterCallback(native, on_enter);
  glfwSetWindowSizeCallback(native, on_size);
  glfwSetWindowPosCallback(native, on_position);
  glfwSetWindowIconifyCallback(native, on_iconify);
  glfwSetWindowRefreshCallback(native, on_refresh);
  glfwSetWindowCloseCallback(native, on_close);
  glfwMakeContextCurrent(native);
  glfwSwapInterval(1); // vsync'd presentation
  if (!sys.loaded) {
    load(sys.Viewport, "glViewport");
    load(sys.RasterPos2f, "glRasterPos2f");
    load(sys.PixelZoom, "glPixelZoom");
    load(sys.PixelStorei, "glPixelStorei");
    load(sys.DrawPixels, "glDrawPixels");
    load(sys.ClearColor, "glClearColor");
    load(sys.Clear, "glClear");
    load(sys.Finish, "glFinish");
    sys.loaded = sys.Viewport && sys.RasterPos2f && sys.PixelZoom && sys.PixelStorei && sys.DrawPixels &&
                 sys.ClearColor && sys.Clear && sys.Finish;
    if (!sys.loaded)
      fatal("the window system's GL lacks glDrawPixels and friends");
  }
  return native;
}

void on_error(int code, const char *text) { warning("GLFW error 0x%x: %s", code, text); }

} // namespace

bool windowed_start() {
  glfwSetErrorCallback(nullptr);
  if (!glfwInit())
    return false;
  glfwSetErrorCallback(on_error);
  start_time = std::chrono::steady_clock::now();
  return true;
}

long long windowed_elapsed_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start_time).count();
}

void windowed_poll(double timeout) {
  if (timeout < 0)
    glfwWaitEvents();
  else if (timeout > 0)
    glfwWaitEventsTimeout(timeout);
  else
    glfwPollEvents();
}

void windowed_present(Window &w, const std::vector<std::uint8_t> &rgba) {
  auto *native = static_cast<GLFWwindow *>(w.native);
  if (!native) {
    native = open(w);
    w.native = native;
  }
  int ww, wh;
  glfwGetWindowSize(native, &ww, &wh);
  if (ww != w.width || wh != w.height)
    glfwSetWindowSize(native, w.width, w.height);
  std::string title = w.title;
  glfwSetWindowTitle(native, title.c_str());
  glfwMakeContextCurrent(native);
  int fw, fh;
  glfwGetFramebufferSize(native, &fw, &fh);
  sys.Viewport(0, 0, fw, fh);
  sys.ClearColor(0, 0, 0, 1);
  sys.Clear(kGL_COLOR_BUFFER_BIT);
  sys.RasterPos2f(-1.0f, -1.0f);
  // One image pixel per window pixel; scaled only where the framebuffer is denser (HiDPI).
  sys.PixelZoom(static_cast<float>(fw) / static_cast<float>(w.width), static_cast<float>(fh) / static_cast<float>(w.height));
  sys.PixelStorei(kGL_UNPACK_ALIGNMENT, 1);
  sys.DrawPixels(w.width, w.height, kGL_RGBA, kGL_UNSIGNED_BYTE, rgba.data());
  glfwSwapBuffers(native);
}

bool windowed_screenshot(Window &w, std::vector<std::uint8_t> &rgba, int &width, int &height) {
  auto *native = static_cast<GLFWwindow *>(w.native);
  if (!native)
    return false;
  glfwMakeContextCurrent(native);
  sys.Finish();
  glfwGetWindowSize(native, &width, &height);
  return x11_window_pixels(native, width, height, rgba);
}

void windowed_destroy(Window &w) {
  auto *native = static_cast<GLFWwindow *>(w.native);
  w.native = nullptr;
  if (native == shared_context)
    return; // kept: later windows share its objects; hidden instead
  if (native)
    glfwDestroyWindow(native);
}

} // namespace miniglut
