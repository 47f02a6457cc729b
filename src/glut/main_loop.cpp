// The headless main loop: each iteration (a frame) delivers the scripted input of
// MINIGLUT_EVENTS, advances the virtual clock, fires due timers, does each window's
// pending work (reshape, display) and calls the idle callback, in freeglut's order
// (fg_main.c: events, timers, window work, idle). After MINIGLUT_FRAMES frames the last
// frame goes to MINIGLUT_OUTPUT as a PNG and the program exits 0.
#include "glut_internal.hpp"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>

namespace miniglut {
namespace {

enum class Kind { Key, KeyDown, KeyUp, Special, SpecialDown, SpecialUp, Mouse, Click, Drag, Motion, Passive, Wheel,
                  Menu, Reshape, Position, Mods, Target, Entry, Close };

struct Event {
  int frame = 1;
  Kind kind = Kind::Key;
  std::string text; // the item as written, for messages
  int code = 0;     // key, special key, button, wheel direction, modifiers, window, entry state
  int state = 0;    // GLUT_DOWN / GLUT_UP
  int x = -1, y = -1, x1 = 0, y1 = 0, steps = 4;
  bool has_position = false;
  std::vector<int> path; // menu items, 1-based
};

struct Script {
  std::vector<Event> events;
  int last_frame = 0;
  int frames = 1, frame_ms = 16;
  bool frames_limited = true; // windowed without MINIGLUT_FRAMES: until the program ends
  int frame = 0; // iterations run
  int target = 0;
  int pointer_x = 0, pointer_y = 0;
  int modifiers = 0;
  bool parsed = false;
};

Script &script() {
  static Script s;
  return s;
}

[[noreturn]] void bad_event(const std::string &item, const char *why) {
  fatal("MINIGLUT_EVENTS: cannot read \"%s\": %s", item.c_str(), why);
}

int parse_int(const std::string &item, const std::string &word) {
  char *end = nullptr;
  long v = std::strtol(word.c_str(), &end, 0);
  if (word.empty() || *end)
    bad_event(item, "a number was expected");
  return static_cast<int>(v);
}

int parse_button(const std::string &item, const std::string &word) {
  if (word == "left") return GLUT_LEFT_BUTTON;
  if (word == "middle") return GLUT_MIDDLE_BUTTON;
  if (word == "right") return GLUT_RIGHT_BUTTON;
  bad_event(item, "the button is left, middle or right");
}

int parse_key(const std::string &item, const std::string &word) {
  static const std::map<std::string, int> names = {
      {"space", ' '}, {"esc", 27}, {"escape", 27}, {"enter", 13}, {"return", 13}, {"tab", 9},
      {"backspace", 8}, {"delete", 127}, {"semicolon", ';'}};
  if (word.size() == 1)
    return static_cast<unsigned char>(word[0]);
  if (auto it = names.find(word); it != names.end())
    return it->second;
  if (word.size() > 2 && word[0] == '0' && word[1] == 'x')
    return parse_int(item, word) & 0xff;
  bad_event(item, "a key is one character, a name (space, esc, enter, tab, backspace, delete) or 0xNN");
}

int parse_special(const std::string &item, std::string word) {
  for (char &c : word)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  static const std::map<std::string, int> names = {
      {"LEFT", GLUT_KEY_LEFT}, {"UP", GLUT_KEY_UP}, {"RIGHT", GLUT_KEY_RIGHT}, {"DOWN", GLUT_KEY_DOWN},
      {"PAGE_UP", GLUT_KEY_PAGE_UP}, {"PAGE_DOWN", GLUT_KEY_PAGE_DOWN}, {"HOME", GLUT_KEY_HOME},
      {"END", GLUT_KEY_END}, {"INSERT", GLUT_KEY_INSERT}, {"DELETE", GLUT_KEY_DELETE},
      {"NUM_LOCK", GLUT_KEY_NUM_LOCK}, {"BEGIN", GLUT_KEY_BEGIN}, {"SHIFT_L", GLUT_KEY_SHIFT_L},
      {"SHIFT_R", GLUT_KEY_SHIFT_R}, {"CTRL_L", GLUT_KEY_CTRL_L}, {"CTRL_R", GLUT_KEY_CTRL_R},
      {"ALT_L", GLUT_KEY_ALT_L}, {"ALT_R", GLUT_KEY_ALT_R}};
  if (auto it = names.find(word); it != names.end())
    return it->second;
  if (word.size() >= 2 && word[0] == 'F') {
    int n = std::atoi(word.c_str() + 1);
    if (n >= 1 && n <= 12)
      return GLUT_KEY_F1 + n - 1;
  }
  bad_event(item, "a special key is F1-F12, LEFT, UP, RIGHT, DOWN, PAGE_UP, PAGE_DOWN, HOME, END, INSERT, ...");
}

// One item: "[@FRAME] WORD ARGS...".
Event parse_item(const std::string &item, int frame) {
  std::istringstream in(item);
  std::vector<std::string> w;
  for (std::string word; in >> word;)
    w.push_back(word);
  Event e;
  e.text = item;
  e.frame = frame;
  size_t i = 0;
  if (!w.empty() && w[0][0] == '@') {
    e.frame = parse_int(item, w[0].substr(1));
    if (e.frame < 1)
      bad_event(item, "frames count from 1");
    ++i;
  }
  if (i >= w.size())
    bad_event(item, "no event");
  const std::string verb = w[i++];
  auto need = [&](size_t n) {
    if (w.size() - i < n)
      bad_event(item, "too few arguments");
  };
  auto optional_position = [&]() {
    if (w.size() - i >= 2) {
      e.x = parse_int(item, w[i]);
      e.y = parse_int(item, w[i + 1]);
      e.has_position = true;
      i += 2;
    }
  };
  if (verb == "key" || verb == "keydown" || verb == "keyup") {
    need(1);
    e.kind = verb == "key" ? Kind::Key : verb == "keydown" ? Kind::KeyDown : Kind::KeyUp;
    e.code = parse_key(item, w[i++]);
    optional_position();
  } else if (verb == "special" || verb == "specialdown" || verb == "specialup") {
    need(1);
    e.kind = verb == "special" ? Kind::Special : verb == "specialdown" ? Kind::SpecialDown : Kind::SpecialUp;
    e.code = parse_special(item, w[i++]);
    optional_position();
  } else if (verb == "mouse") {
    need(4);
    e.kind = Kind::Mouse;
    e.code = parse_button(item, w[i++]);
    const std::string &s = w[i++];
    if (s != "down" && s != "up")
      bad_event(item, "the state is down or up");
    e.state = s == "down" ? GLUT_DOWN : GLUT_UP;
    optional_position();
  } else if (verb == "click") {
    need(3);
    e.kind = Kind::Click;
    e.code = parse_button(item, w[i++]);
    optional_position();
  } else if (verb == "drag") {
    need(5);
    e.kind = Kind::Drag;
    e.code = parse_button(item, w[i++]);
    e.x = parse_int(item, w[i++]);
    e.y = parse_int(item, w[i++]);
    e.x1 = parse_int(item, w[i++]);
    e.y1 = parse_int(item, w[i++]);
    e.has_position = true;
    if (i < w.size())
      e.steps = std::max(1, parse_int(item, w[i++]));
  } else if (verb == "motion" || verb == "passive") {
    need(2);
    e.kind = verb == "motion" ? Kind::Motion : Kind::Passive;
    optional_position();
  } else if (verb == "wheel") {
    need(3);
    e.kind = Kind::Wheel;
    const std::string &d = w[i++];
    if (d != "up" && d != "down")
      bad_event(item, "the wheel turns up or down");
    e.code = d == "up" ? 1 : -1;
    optional_position();
  } else if (verb == "menu") {
    need(2);
    e.kind = Kind::Menu;
    e.code = parse_button(item, w[i++]);
    while (i < w.size() && w[i] != "at")
      e.path.push_back(parse_int(item, w[i++]));
    if (i < w.size()) {
      ++i;
      need(2);
      optional_position();
    }
    if (e.path.empty())
      bad_event(item, "a menu choice names the item (1-based), through submenus: menu right 2 1");
  } else if (verb == "reshape" || verb == "position") {
    need(2);
    e.kind = verb == "reshape" ? Kind::Reshape : Kind::Position;
    e.x = parse_int(item, w[i++]);
    e.y = parse_int(item, w[i++]);
  } else if (verb == "mods") {
    need(1);
    e.kind = Kind::Mods;
    std::string list = w[i++] + "+";
    for (size_t p = 0, q; (q = list.find('+', p)) != std::string::npos; p = q + 1) {
      std::string m = list.substr(p, q - p);
      if (m == "shift") e.code |= GLUT_ACTIVE_SHIFT;
      else if (m == "ctrl") e.code |= GLUT_ACTIVE_CTRL;
      else if (m == "alt") e.code |= GLUT_ACTIVE_ALT;
      else if (m != "none") bad_event(item, "modifiers are shift, ctrl, alt or none, joined by +");
    }
  } else if (verb == "window") {
    need(1);
    e.kind = Kind::Target;
    e.code = parse_int(item, w[i++]);
  } else if (verb == "entry") {
    need(1);
    e.kind = Kind::Entry;
    if (w[i] != "left" && w[i] != "entered")
      bad_event(item, "entry left or entry entered");
    e.code = w[i++] == "left" ? GLUT_LEFT : GLUT_ENTERED;
  } else if (verb == "close") {
    e.kind = Kind::Close;
  } else {
    bad_event(item, "unknown event (key, keydown, keyup, special, specialdown, specialup, mouse, click, drag, "
                    "motion, passive, wheel, menu, reshape, position, mods, window, entry, close)");
  }
  if (i != w.size())
    bad_event(item, "too many arguments");
  return e;
}

void parse_environment() {
  Script &s = script();
  if (s.parsed)
    return;
  s.parsed = true;
  if (const char *text = std::getenv("MINIGLUT_EVENTS")) {
    std::string all = text;
    int frame = 1;
    for (size_t p = 0; p <= all.size();) {
      size_t q = all.find_first_of(";|\n", p);
      if (q == std::string::npos)
        q = all.size();
      std::string item = all.substr(p, q - p);
      p = q + 1;
      if (item.find_first_not_of(" \t\r") == std::string::npos)
        continue;
      Event e = parse_item(item, frame);
      frame = e.frame;
      s.last_frame = std::max(s.last_frame, frame);
      s.events.push_back(e);
    }
    std::stable_sort(s.events.begin(), s.events.end(), [](const Event &a, const Event &b) { return a.frame < b.frame; });
  }
  s.frames = std::max(1, s.last_frame);
  if (state().windowed && !std::getenv("MINIGLUT_FRAMES") && !s.last_frame)
    s.frames_limited = false;
  if (const char *text = std::getenv("MINIGLUT_FRAMES")) {
    s.frames = std::atoi(text);
    if (s.frames < 1)
      fatal("MINIGLUT_FRAMES must be a positive number, not \"%s\"", text);
    if (s.frames < s.last_frame)
      fatal("MINIGLUT_EVENTS has events for frame %d, beyond MINIGLUT_FRAMES=%d", s.last_frame, s.frames);
  }
  if (const char *text = std::getenv("MINIGLUT_FRAME_MS")) {
    s.frame_ms = std::atoi(text);
    if (s.frame_ms < 0)
      fatal("MINIGLUT_FRAME_MS must not be negative, not \"%s\"", text);
  }
}

// Input goes to the window named by "window N", else to the first top-level window
// (the pointer is over it, as far as the script is concerned).
Window *target_window(const Event &e) {
  Script &s = script();
  Window *w = window(s.target);
  for (size_t i = 0; !w && i < state().windows.size(); ++i)
    if (state().windows[i] && !state().windows[i]->parent)
      w = state().windows[i].get();
  if (!w)
    fatal("MINIGLUT_EVENTS: \"%s\" at frame %d: no window to deliver it to", e.text.c_str(), e.frame);
  return w;
}

// Calls an input callback in w as freeglut does: w current, the modifiers valid during the call.
template <class F> void input(Window *w, const char *name, F &&call, int modifiers = -1) {
  State &st = state();
  make_current(w);
  st.modifiers = modifiers >= 0 ? modifiers : script().modifiers;
  call();
  st.modifiers = -1;
  check_gl_errors(window(w->id), name);
}

void pointer(const Event &e, int &x, int &y) {
  Script &s = script();
  if (e.has_position) {
    s.pointer_x = e.x;
    s.pointer_y = e.y;
  }
  x = s.pointer_x;
  y = s.pointer_y;
}

void mouse_button(Window *w, int button, int down, int x, int y, int modifiers = -1) {
  if (button < 3 && w->menu[button]) {
    // The button opens a menu: freeglut passes no mouse callback for it.
    return;
  }
  if (down == GLUT_DOWN)
    w->buttons_down |= 1 << button;
  else
    w->buttons_down &= ~(1 << button);
  if (w->mouse)
    input(w, "mouse", [&] { w->mouse(button, down, x, y); }, modifiers);
}

void motion(Window *w, int x, int y) {
  if (w->buttons_down) {
    if (w->motion)
      input(w, "motion", [&] { w->motion(x, y); });
  } else if (w->passive_motion) {
    input(w, "passive motion", [&] { w->passive_motion(x, y); });
  }
}

void choose_menu(Window *w, const Event &e, int x, int y) {
  State &st = state();
  int id = w->menu[e.code];
  if (!id)
    fatal("MINIGLUT_EVENTS: \"%s\": window %d has no menu attached to that button", e.text.c_str(), w->id);
  Menu *m = nullptr;
  const MenuEntry *entry = nullptr;
  for (size_t k = 0; k < e.path.size(); ++k) {
    m = id >= 1 && id <= static_cast<int>(st.menus.size()) ? st.menus[id - 1].get() : nullptr;
    if (!m)
      fatal("MINIGLUT_EVENTS: \"%s\": menu %d no longer exists", e.text.c_str(), id);
    int item = e.path[k];
    if (item < 1 || item > static_cast<int>(m->entries.size()))
      fatal("MINIGLUT_EVENTS: \"%s\": menu %d has %zu items, not %d", e.text.c_str(), id, m->entries.size(), item);
    entry = &m->entries[item - 1];
    bool last = k + 1 == e.path.size();
    if (entry->submenu == last)
      fatal("MINIGLUT_EVENTS: \"%s\": item %d of menu %d is %s", e.text.c_str(), item, id,
            entry->submenu ? "a submenu: name one of its items too" : "not a submenu");
    id = entry->value;
  }
  // freeglut's order (fg_menu.c): the status callbacks on opening and closing, then the
  // chosen entry's callback with the window and the entry's menu current.
  int saved_window = st.current_window, saved_menu = st.current_menu;
  make_current(w);
  if (st.menu_state) st.menu_state(GLUT_MENU_IN_USE);
  if (st.menu_status) st.menu_status(GLUT_MENU_IN_USE, x, y);
  if (st.menu_state) st.menu_state(GLUT_MENU_NOT_IN_USE);
  if (st.menu_status) st.menu_status(GLUT_MENU_NOT_IN_USE, x, y);
  int value = entry->value;
  st.current_menu = m->id;
  if (m->callback)
    m->callback(value);
  check_gl_errors(window(w->id), "menu");
  if (window(saved_window))
    make_current(window(saved_window));
  st.current_menu = saved_menu;
}

void deliver(const Event &e) {
  Script &s = script();
  if (e.kind == Kind::Mods) {
    s.modifiers = e.code;
    return;
  }
  if (e.kind == Kind::Target) {
    if (!window(e.code))
      fatal("MINIGLUT_EVENTS: \"%s\": there is no window %d", e.text.c_str(), e.code);
    s.target = e.code;
    return;
  }
  Window *w = target_window(e);
  int x, y;
  pointer(e, x, y);
  switch (e.kind) {
  case Kind::Key:
  case Kind::KeyDown:
  case Kind::KeyUp: {
    unsigned char key = static_cast<unsigned char>(e.code);
    if (e.kind != Kind::KeyUp && w->keyboard)
      input(w, "keyboard", [&] { w->keyboard(key, x, y); });
    if (e.kind != Kind::KeyDown && (w = window(w->id)) && w->keyboard_up)
      input(w, "keyboard up", [&] { w->keyboard_up(key, x, y); });
    break;
  }
  case Kind::Special:
  case Kind::SpecialDown:
  case Kind::SpecialUp:
    if (e.kind != Kind::SpecialUp && w->special)
      input(w, "special", [&] { w->special(e.code, x, y); });
    if (e.kind != Kind::SpecialDown && (w = window(w->id)) && w->special_up)
      input(w, "special up", [&] { w->special_up(e.code, x, y); });
    break;
  case Kind::Mouse: mouse_button(w, e.code, e.state, x, y); break;
  case Kind::Click:
    mouse_button(w, e.code, GLUT_DOWN, x, y);
    if ((w = window(w->id)))
      mouse_button(w, e.code, GLUT_UP, x, y);
    break;
  case Kind::Drag:
    mouse_button(w, e.code, GLUT_DOWN, e.x, e.y);
    for (int k = 1; k <= e.steps && (w = window(w->id)); ++k) {
      int mx = e.x + (e.x1 - e.x) * k / e.steps, my = e.y + (e.y1 - e.y) * k / e.steps;
      motion(w, mx, my);
    }
    s.pointer_x = e.x1;
    s.pointer_y = e.y1;
    if ((w = window(w->id)))
      mouse_button(w, e.code, GLUT_UP, e.x1, e.y1);
    break;
  case Kind::Motion: motion(w, x, y); break;
  case Kind::Passive:
    if (w->passive_motion)
      input(w, "passive motion", [&] { w->passive_motion(x, y); });
    break;
  case Kind::Wheel:
    if (w->mouse_wheel) {
      input(w, "mouse wheel", [&] { w->mouse_wheel(0, e.code, x, y); });
    } else if (w->mouse) {
      // freeglut without a wheel callback: buttons 3 (up) and 4 (down), pressed and released.
      int button = e.code > 0 ? 3 : 4;
      input(w, "mouse", [&] { w->mouse(button, GLUT_DOWN, x, y); });
      if ((w = window(w->id)) && w->mouse)
        input(w, "mouse", [&] { w->mouse(button, GLUT_UP, x, y); });
    }
    break;
  case Kind::Menu: choose_menu(w, e, x, y); break;
  case Kind::Reshape: {
    int saved = state().current_window;
    make_current(w);
    glutReshapeWindow(e.x, e.y);
    if (window(saved)) make_current(window(saved));
    break;
  }
  case Kind::Position:
    w->x = e.x;
    w->y = e.y;
    w->position_changed = true;
    break;
  case Kind::Entry:
    if (w->entry)
      input(w, "entry", [&] { w->entry(e.code); });
    break;
  case Kind::Close: deliver_close(w); break;
  case Kind::Mods:
  case Kind::Target: break;
  }
}

// A window's pending work, as fgProcessWork: first the initial (or changed) size and
// visibility, then the display if one is pending.
void process_work(Window *w) {
  int id = w->id;
  if (!w->mapped) {
    if (!w->display)
      fatal(" ERROR:  No display callback registered for window %d\n", id);
    w->mapped = true;
    w->size_changed = true;
  }
  if (w->position_changed) {
    w->position_changed = false;
    if (w->position) {
      make_current(w);
      w->position(w->x, w->y);
      check_gl_errors(window(id), "position");
      if (!(w = window(id))) return;
    }
  }
  if (w->size_changed) {
    w->size_changed = false;
    if (!w->surface->resize(w->width, w->height))
      fatal("cannot resize window %d to %dx%d", id, w->width, w->height);
    make_current(w);
    if (w->reshape)
      w->reshape(w->width, w->height);
    else
      glViewport(0, 0, w->width, w->height);
    check_gl_errors(window(id), "reshape");
    if (!(w = window(id))) return;
    w->redisplay = true;
  }
  if (w->redisplay && w->visible) {
    w->redisplay = false;
    make_current(w);
    w->display();
    check_gl_errors(window(id), "display");
    if ((w = window(id)))
      for (Window *top = w; top; top = window(top->parent))
        top->damaged = true;
  }
}

void announce_visibility(Window *w) {
  int id = w->id;
  make_current(w);
  if (w->window_status)
    w->window_status(GLUT_FULLY_RETAINED);
  if ((w = window(id)) && w->visibility)
    w->visibility(GLUT_VISIBLE);
  check_gl_errors(window(id), "visibility");
}

std::string output_name(const Window &w) {
  const char *env = std::getenv("MINIGLUT_OUTPUT");
  std::string base;
  if (env && *env) {
    base = env;
  } else {
    std::string title = w.title;
    if (size_t slash = title.find_last_of('/'); slash != std::string::npos)
      title = title.substr(slash + 1);
    for (char c : title)
      base += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
    if (base.empty())
      base = "miniglut";
    if (base.size() < 4 || base.compare(base.size() - 4, 4, ".png") != 0)
      base += ".png";
  }
  if (w.id == 1)
    return base;
  std::string stem = base, ext;
  if (size_t dot = base.find_last_of('.'); dot != std::string::npos && dot > base.find_last_of('/') + 1) {
    stem = base.substr(0, dot);
    ext = base.substr(dot);
  }
  return stem + "-" + std::to_string(w.id) + ext;
}

} // namespace

void deliver_keyboard(Window *w, unsigned char key, bool down, int x, int y, int modifiers) {
  if (down && w->keyboard)
    input(w, "keyboard", [&] { w->keyboard(key, x, y); }, modifiers);
  else if (!down && w->keyboard_up)
    input(w, "keyboard up", [&] { w->keyboard_up(key, x, y); }, modifiers);
}

void deliver_special(Window *w, int key, bool down, int x, int y, int modifiers) {
  if (down && w->special)
    input(w, "special", [&] { w->special(key, x, y); }, modifiers);
  else if (!down && w->special_up)
    input(w, "special up", [&] { w->special_up(key, x, y); }, modifiers);
}

void deliver_mouse(Window *w, int button, int down, int x, int y, int modifiers) {
  mouse_button(w, button, down, x, y, modifiers);
}

void deliver_motion(Window *w, int x, int y) { motion(w, x, y); }

void deliver_wheel(Window *w, int direction, int x, int y, int modifiers) {
  if (w->mouse_wheel) {
    input(w, "mouse wheel", [&] { w->mouse_wheel(0, direction, x, y); }, modifiers);
  } else if (w->mouse) {
    int button = direction > 0 ? 3 : 4;
    int id = w->id;
    input(w, "mouse", [&] { w->mouse(button, GLUT_DOWN, x, y); }, modifiers);
    if ((w = window(id)) && w->mouse)
      input(w, "mouse", [&] { w->mouse(button, GLUT_UP, x, y); }, modifiers);
  }
}

void deliver_entry(Window *w, int entry) {
  if (w->entry)
    input(w, "entry", [&] { w->entry(entry); });
}

void deliver_close(Window *w) {
  if (state().action_on_close == GLUT_ACTION_EXIT) {
    destroy_window(w->id);
    if (script().frames_limited)
      write_outputs();
    std::exit(0);
  }
  destroy_window(w->id);
}

// A double-buffered window's front drawn into and flushed since its last swap: the
// window shows it (GLX presents the front at glFlush). True if there was such a flush.
static bool take_front(Window *w) {
  if (!(w->display_mode & GLUT_DOUBLE) || !w->surface || !w->surface->take_front(w->presented))
    return false;
  w->presented_width = w->width;
  w->presented_height = w->height;
  return true;
}

// What the window shows: the last presented image for a double-buffered window that
// swapped (or flushed its front since), else its buffer; subwindows composited over it
// at their positions.
void window_image(Window *w, std::vector<std::uint8_t> &rgba) {
  take_front(w);
  if ((w->display_mode & GLUT_DOUBLE) && w->presented_width == w->width && w->presented_height == w->height &&
      !w->presented.empty()) {
    rgba = w->presented;
  } else {
    make_current(w);
    w->surface->read(rgba);
  }
  for (int child_id : w->children) {
    Window *c = window(child_id);
    if (!c || !c->visible)
      continue;
    std::vector<std::uint8_t> sub;
    window_image(c, sub);
    for (int row = 0; row < c->height; ++row) {
      int top = c->y + (c->height - 1 - row); // GLUT's y runs down from the parent's top
      int dst_row = w->height - 1 - top;
      if (dst_row < 0 || dst_row >= w->height)
        continue;
      for (int col = 0; col < c->width; ++col) {
        int dst_col = c->x + col;
        if (dst_col < 0 || dst_col >= w->width)
          continue;
        std::memcpy(&rgba[(static_cast<size_t>(dst_row) * w->width + dst_col) * 4],
                    &sub[(static_cast<size_t>(row) * c->width + col) * 4], 4);
      }
    }
  }
}

bool write_png(const std::string &path, int width, int height, const std::vector<std::uint8_t> &rgba, bool alpha) {
  FILE *file = std::fopen(path.c_str(), "wb");
  if (!file)
    return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  // Unfiltered rows: readers as small as tests/glut/compare_png.py decode them quickly.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  std::vector<std::uint8_t> row(static_cast<size_t>(width) * 4);
  for (int y = height - 1; y >= 0; --y) { // top row first
    const std::uint8_t *src = &rgba[static_cast<size_t>(y) * width * 4];
    size_t n = 0;
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < (alpha ? 4 : 3); ++c)
        row[n++] = src[x * 4 + c];
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(file) == 0;
}

void write_outputs() {
  bool any = false;
  for (auto &slot : state().windows) {
    Window *w = slot.get();
    if (!w || w->parent)
      continue;
    std::vector<std::uint8_t> rgba;
    window_image(w, rgba);
    std::string path = output_name(*w);
    if (!write_png(path, w->width, w->height, rgba, (w->display_mode & GLUT_ALPHA) != 0))
      fatal("cannot write %s", path.c_str());
    std::printf("miniglut: wrote %s (%dx%d, window %d, %d frames, %s)\n", path.c_str(), w->width, w->height, w->id,
                script().frame, backend_name());
    std::fflush(stdout);
    // Windowed, also what the window system shows of the window, for comparison.
    if (const char *shot = std::getenv("MINIGLUT_SCREENSHOT"); shot && state().windowed) {
      std::vector<std::uint8_t> screen;
      int sw = 0, sh = 0;
      std::string shot_path = w->id == 1 ? std::string(shot) : std::string(shot) + "-" + std::to_string(w->id);
      if (!windowed_screenshot(*w, screen, sw, sh) || !write_png(shot_path, sw, sh, screen, false))
        fatal("cannot take or write the screenshot %s", shot_path.c_str());
      std::printf("miniglut: wrote %s (%dx%d, the window as the window system shows it)\n", shot_path.c_str(), sw, sh);
      std::fflush(stdout);
    }
    any = true;
  }
  if (!any)
    warning("no window is left to write an image of");
}

bool any_redisplay_pending() {
  for (auto &w : state().windows)
    if (w && (w->redisplay || w->size_changed || !w->mapped))
      return true;
  return false;
}

// Timers, window work and idle: the part of an iteration after the input, shared by both
// backends.
void run_iteration() {
  State &st = state();
  // Timers due by now, earliest first; those they register wait for the next frame.
  std::vector<Timer> due;
  for (auto it = st.timers.begin(); it != st.timers.end();) {
    if (it->due <= st.clock_ms) {
      due.push_back(*it);
      it = st.timers.erase(it);
    } else {
      ++it;
    }
  }
  std::stable_sort(due.begin(), due.end(),
                   [](const Timer &a, const Timer &b) { return a.due != b.due ? a.due < b.due : a.order < b.order; });
  for (const Timer &t : due) {
    t.callback(t.value);
    check_gl_errors(window(st.current_window), "timer");
  }
  for (size_t i = 0; i < st.windows.size(); ++i) {
    Window *w = st.windows[i].get();
    if (!w)
      continue;
    bool first = !w->mapped;
    process_work(w);
    // A callback may have destroyed windows, or all of them (glutExit).
    if (first && i < st.windows.size() && (w = st.windows[i].get()))
      announce_visibility(w);
  }
  if (st.idle) {
    st.idle();
    check_gl_errors(window(st.current_window), "idle");
  }
}

void run_frame() {
  State &st = state();
  Script &s = script();
  parse_environment();
  ++s.frame;
  if (st.windowed)
    st.clock_ms = windowed_elapsed_ms();
  else
    st.clock_ms = static_cast<long long>(s.frame - 1) * s.frame_ms;
  // Input first, as freeglut processes the event queue first.
  if (st.windowed) {
    // Poll while there is work; otherwise sleep until input or the next timer.
    double timeout = 0.0;
    if (!st.idle && !any_redisplay_pending() && !s.frames_limited) {
      timeout = -1.0;
      for (const Timer &t : st.timers)
        timeout = std::max(0.0, timeout < 0 ? (t.due - st.clock_ms) / 1000.0 : std::min(timeout, (t.due - st.clock_ms) / 1000.0));
    }
    windowed_poll(timeout);
    st.clock_ms = windowed_elapsed_ms();
  }
  for (const Event &e : s.events)
    if (e.frame == s.frame)
      deliver(e);
  run_iteration();
  if (st.windowed)
    for (auto &slot : st.windows)
      if (Window *w = slot.get(); w && !w->parent && (take_front(w) || w->damaged)) {
        w->damaged = false;
        std::vector<std::uint8_t> rgba;
        window_image(w, rgba);
        windowed_present(*w, rgba);
      }
}

bool frames_done() { return script().frames_limited && script().frame >= script().frames; }

} // namespace miniglut

using namespace miniglut;

extern "C" {

void glutMainLoopEvent(void) {
  require_init("glutMainLoopEvent");
  parse_environment();
  if (frames_done()) {
    // A program driving its own loop: the frames are done, as at the end of glutMainLoop.
    write_outputs();
    std::exit(0);
  }
  run_frame();
}

void glutMainLoop(void) {
  require_init("glutMainLoop");
  State &st = state();
  parse_environment();
  bool any = false;
  for (auto &w : st.windows)
    any = any || w;
  if (!any)
    fatal(" ERROR:  glutMainLoop called with no windows created.");
  st.in_loop = true;
  st.leave_loop = false;
  while (!st.leave_loop && !frames_done()) {
    run_frame();
    bool open = false;
    for (auto &w : st.windows)
      open = open || w;
    if (!open)
      break;
  }
  st.in_loop = false;
  if (script().frames_limited)
    write_outputs();
  // freeglut returns from glutMainLoop only when the program asked for it.
  if (st.action_on_close == GLUT_ACTION_EXIT)
    std::exit(0);
}

void glutLeaveMainLoop(void) {
  require_init("glutLeaveMainLoop");
  state().leave_loop = true;
}

// As freeglut's fgDeinitialize: windows, menus and timers go, the settings return to their
// defaults and window and menu ids start again at 1, so glutInit may be called again.
void glutExit(void) {
  State &st = state();
  if (!st.initialised)
    return;
  for (size_t i = st.windows.size(); i > 0; --i)
    destroy_window(static_cast<int>(i));
  State fresh;
  fresh.error_func = st.error_func;
  fresh.warning_func = st.warning_func;
  fresh.stroke_join_dots = st.stroke_join_dots;
  st = std::move(fresh);
}

} // extern "C"
