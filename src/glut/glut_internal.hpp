// miniGL's GLUT: the state behind GL/freeglut_std.h. One translation of this layer runs on
// miniGL's context API, a second one (the same sources compiled against Mesa's headers,
// MINIGLUT_ON_MESA) on OSMesa, so a GLUT program renders through either and compares.
#pragma once

#include <GL/freeglut.h>

#include <cstdarg>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace miniglut {

// A window's drawable: a context with its own colour buffers. On miniGL a GLUT_DOUBLE
// window's context is double-buffered (drawing goes to GL_BACK, glutSwapBuffers presents
// it, GL_FRONT reads what was swapped); OSMesa's contexts are single-buffered, so there
// the swap presents the one buffer. Window::presented keeps what the last swap (or a
// glFlush of front-buffer drawing since) showed.
class Surface {
public:
  virtual ~Surface() = default;
  virtual bool make_current() = 0;
  // Reallocates the buffers at the new size (contents are undefined after, as a window's).
  virtual bool resize(int width, int height) = 0;
  // Completes rendering and copies width*height RGBA8 pixels of the read buffer, bottom
  // row first.
  virtual void read(std::vector<std::uint8_t> &rgba) = 0;
  // glutSwapBuffers of a double-buffered window: presents the back buffer and copies
  // what is now shown into `rgba` as read() does.
  virtual void swap(std::vector<std::uint8_t> &rgba) { read(rgba); }
  // What a glFlush or glFinish since the last call or swap showed of the front buffer
  // (drawn into with glDrawBuffer(GL_FRONT) or GL_FRONT_AND_BACK), as read() lays it out:
  // true and `rgba` filled if there was one. A window shows front-buffer drawing at
  // glFlush, not only at the next swap.
  virtual bool take_front(std::vector<std::uint8_t> &) { return false; }
};
std::unique_ptr<Surface> create_surface(unsigned display_mode, int width, int height, std::string &error);
void release_current();
const char *backend_name();

struct MenuEntry {
  std::string label;
  int value = 0;      // the callback's value, or the submenu's id
  bool submenu = false;
};

struct Menu {
  int id = 0;
  void (*callback)(int) = nullptr;
  void (*destroy)() = nullptr;
  std::vector<MenuEntry> entries;
  void *data = nullptr;
  bool destroying = false; // in its destroy callback, which may destroy it again
};

struct Window {
  int id = 0;
  int parent = 0; // 0 for a top-level window
  std::vector<int> children;
  std::string title;
  int x = 0, y = 0, width = 0, height = 0;
  unsigned display_mode = 0;
  std::unique_ptr<Surface> surface;
  bool visible = true, mapped = false;
  bool redisplay = true, size_changed = false, position_changed = false;
  bool fullscreen = false;
  int saved_x = 0, saved_y = 0, saved_width = 0, saved_height = 0;
  int cursor = GLUT_CURSOR_INHERIT;
  int menu[3] = {0, 0, 0};
  bool damaged = false;    // displayed since last presented (windowed)
  bool destroying = false; // in its close callback, which may destroy it again
  void *native = nullptr;  // the windowed backend's window
  int buttons_down = 0; // bit per button
  void *data = nullptr;
  std::vector<std::uint8_t> presented; // bottom row first, presented_width x presented_height
  int presented_width = 0, presented_height = 0;

  void (*display)() = nullptr;
  void (*reshape)(int, int) = nullptr;
  void (*keyboard)(unsigned char, int, int) = nullptr;
  void (*keyboard_up)(unsigned char, int, int) = nullptr;
  void (*special)(int, int, int) = nullptr;
  void (*special_up)(int, int, int) = nullptr;
  void (*mouse)(int, int, int, int) = nullptr;
  void (*motion)(int, int) = nullptr;
  void (*passive_motion)(int, int) = nullptr;
  void (*entry)(int) = nullptr;
  void (*visibility)(int) = nullptr;
  void (*window_status)(int) = nullptr;
  void (*mouse_wheel)(int, int, int, int) = nullptr;
  void (*close)() = nullptr;
  void (*position)(int, int) = nullptr;
  void (*overlay_display)() = nullptr;
  void (*joystick)(unsigned int, int, int, int) = nullptr;
  void (*spaceball_motion)(int, int, int) = nullptr;
  void (*spaceball_rotate)(int, int, int) = nullptr;
  void (*spaceball_button)(int, int) = nullptr;
  void (*button_box)(int, int) = nullptr;
  void (*dials)(int, int) = nullptr;
  void (*tablet_motion)(int, int) = nullptr;
  void (*tablet_button)(int, int, int, int) = nullptr;
};

struct Timer {
  long long due = 0;
  long long order = 0; // registration order breaks ties, as freeglut's sorted list does
  void (*callback)(int) = nullptr;
  int value = 0;
};

struct State {
  bool initialised = false;
  std::string program = "miniglut";
  int init_x = -1, init_y = -1, init_width = 300, init_height = 300;
  unsigned init_mode = GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH;
  std::vector<std::unique_ptr<Window>> windows; // index id - 1; null once destroyed
  std::vector<std::unique_ptr<Menu>> menus;     // index id - 1
  int current_window = 0, current_menu = 0;
  void (*idle)() = nullptr;
  void (*menu_status)(int, int, int) = nullptr;
  void (*menu_state)(int) = nullptr;
  std::vector<Timer> timers;
  long long timer_order = 0;
  long long clock_ms = 0; // the virtual clock behind GLUT_ELAPSED_TIME
  int modifiers = -1;     // -1 outside input callbacks
  int key_repeat = GLUT_KEY_REPEAT_ON;
  bool ignore_key_repeat = false;
  int action_on_close = GLUT_ACTION_EXIT;
  bool stroke_join_dots = false; // GLUT_STROKE_FONT_DRAW_JOIN_DOTS
  bool leave_loop = false, in_loop = false;
  bool windowed = false; // chosen at glutInit
  // glutInitErrorFunc, glutInitWarningFunc: kept through glutExit, as freeglut keeps them.
  void (*error_func)(const char *, va_list) = nullptr;
  void (*warning_func)(const char *, va_list) = nullptr;
};
State &state();

[[noreturn]] void fatal(const char *format, ...) __attribute__((format(printf, 1, 2)));
void warning(const char *format, ...) __attribute__((format(printf, 1, 2)));
void require_init(const char *function);
Window *window(int id);          // null if no such window
Window *current_window(const char *function); // fatal without one, as freeglut
void make_current(Window *w);
// Makes w current, then reports a GL error the callback left pending (fatal unless
// MINIGLUT_IGNORE_GL_ERRORS=1).
void check_gl_errors(Window *w, const char *after);
void destroy_window(int id);

// Shapes are drawn as freeglut draws them on GL 1.1 (geometry.cpp): client arrays, then
// glDrawArrays per part (no indices) or glDrawElements; the wire form's second index
// set as line loops; the solid form as triangles (one part) or one strip per part.
using Floats = std::vector<GLfloat>;
using Indices = std::vector<GLushort>;
void draw_wire(const Floats &v, const Floats &n, const Indices *idx, int parts, int per_part, GLenum mode,
               const Indices *idx2 = nullptr, int parts2 = 0, int per_part2 = 0);
void draw_solid(const Floats &v, const Floats &n, int vertex_count, const Indices *idx, int parts, int per_part,
                const Floats *texcoords = nullptr);

// The main loop (main_loop.cpp).
void run_frame();
void write_outputs();
bool any_redisplay_pending();
// What the window shows: the last presented image of a double-buffered window, else its
// buffer, with the subwindows composited; bottom row first.
void window_image(Window *w, std::vector<std::uint8_t> &rgba);
// Input delivery shared with the windowed backend: calls an input callback of w with w
// current and the modifiers valid, then checks for GL errors.
void deliver_keyboard(Window *w, unsigned char key, bool down, int x, int y, int modifiers);
void deliver_special(Window *w, int key, bool down, int x, int y, int modifiers);
void deliver_mouse(Window *w, int button, int state, int x, int y, int modifiers);
void deliver_motion(Window *w, int x, int y);
void deliver_wheel(Window *w, int direction, int x, int y, int modifiers);
void deliver_entry(Window *w, int state);
void deliver_close(Window *w);

// The windowed backend (window_glfw.cpp; window_none.cpp where GLFW is not built in).
bool windowed_start();                     // true if a window system can be used
long long windowed_elapsed_ms();           // real time since windowed_start
void windowed_poll(double timeout_seconds); // delivers input; < 0 waits for it
void windowed_present(Window &w, const std::vector<std::uint8_t> &rgba);
bool windowed_screenshot(Window &w, std::vector<std::uint8_t> &rgba, int &width, int &height);
void windowed_destroy(Window &w);
bool write_png(const std::string &path, int width, int height, const std::vector<std::uint8_t> &rgba_bottom_up,
               bool alpha);

} // namespace miniglut
