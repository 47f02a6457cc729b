// Recording entry points into the display list being compiled (GL 1.5 § 5.4).
//
// Every list-compilable entry point starts with one line:
//
//   MGL_COMPILE(mglLineWidth, width);                    // state and drawing commands
//   MGL_COMPILE_VERTEX(vertex, x, y, z, w);              // per-vertex commands (§ 2.7)
//   MGL_COMPILE(mglPolygonStipple, lists::copy(mask, 128));  // pointer arguments
//
// While a list is being compiled, the line stores the call with its arguments and
// returns from the entry point (under GL_COMPILE_AND_EXECUTE the stored call is also
// run at once); otherwise it does nothing. Pointer arguments must be wrapped in
// lists::copy(pointer, count), which copies the data by value (a raw pointer does not
// compile). A stored call replays by calling the same function again, so validation
// and errors happen at execution, as § 5.4 says.
//
// MGL_COMPILE_VERTEX marks commands that only set current per-vertex attributes or
// issue a vertex (glVertex, glColor, glNormal, glTexCoord, glArrayElement, …): between
// a compiled glBegin and glEnd they are not stored as calls but run once, at compile
// time, into a ready-made vertex batch (src/lists/compiler.cpp).
//
// Commands that § 5.4 executes immediately (glGen*, glIs*, glGet*, client state,
// pixel store, glReadPixels, glFlush, glFinish, glNewList, …) simply have no such line.
#pragma once

#include "state/context.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace mgl::lists {

// Pointer data copied into a list; replays as a pointer to the copy (or null).
template <typename T>
struct Copied {
  std::vector<T> data;
  bool null = true;
  const T* get() const { return null ? nullptr : data.data(); }
};

template <typename T>
Copied<std::remove_cv_t<T>> copy(T* p, std::size_t count) {
  Copied<std::remove_cv_t<T>> c;
  if (p) {
    c.null = false;
    c.data.assign(p, p + count);
    // A non-null pointer replays as non-null even when nothing was copied.
    if (c.data.empty()) c.data.resize(1);
  }
  return c;
}
// Untyped data (glCallLists): `bytes` bytes.
inline Copied<unsigned char> copy_bytes(const void* p, std::size_t bytes) {
  return copy(static_cast<const unsigned char*>(p), bytes);
}

enum class Role { command, vertex };

// Stores `call` in the list being compiled (or folds it into the open primitive) and
// runs it under GL_COMPILE_AND_EXECUTE.
void store(Context& ctx, std::function<void()> call, Role role);

// glBegin and glEnd open and close the compiler's primitive; true when recorded.
bool record_begin(GLenum mode);
bool record_end();

// An array draw while a list is being compiled: § 5.4 dereferences the arrays now, so
// it is compiled as glBegin(mode), glArrayElement(index(k)) for k < count, glEnd: the
// vertices it reads become a ready-made batch. True when recorded. The caller records
// calls with invalid arguments itself (MGL_COMPILE), so that they fail when executed;
// so too between glBegin and glEnd, where nothing is read (false).
bool record_array_draw(GLenum mode, std::size_t count, const std::function<std::int64_t(std::size_t)>& index);

// True while a list is compiled between a glBegin and its glEnd, compiled or executed
// (under GL_COMPILE_AND_EXECUTE a called list may leave one open). An array draw there
// is an error where it runs (§ 2.8), so it compiles as a call and reads nothing: its
// pointer may be anything (an element-array-buffer offset whose glBindBuffer failed).
bool inside_begin_end_while_compiling(const Context& ctx);

// glArrayElement outside a compiled glBegin/glEnd: the arrays are read now too, and it
// compiles as the glColor, glNormal, … and glVertex calls it makes (the vertex is ignored
// unless the list runs inside glBegin/glEnd). True when recorded.
bool record_array_element(GLint i);

namespace detail {
template <typename T>
struct is_copied : std::false_type {};
template <typename T>
struct is_copied<Copied<T>> : std::true_type {};

template <typename P, typename A>
using stored_t = std::conditional_t<is_copied<std::decay_t<A>>::value, std::decay_t<A>, std::decay_t<P>>;

template <typename T>
const T& unwrap(const T& v) {
  return v;
}
template <typename T>
const T* unwrap(const Copied<T>& c) {
  return c.get();
}
}  // namespace detail

// The recording itself, out of line: every entry point inlines record() below, and the
// closure it builds would otherwise cost each call a full register save.
template <typename... P, typename... A>
[[gnu::noinline]] void record_call(Context* ctx, Role role, void (*fn)(P...), A&&... args) {
  static_assert(sizeof...(P) == sizeof...(A), "record every argument");
  static_assert(((!std::is_pointer_v<P> || detail::is_copied<std::decay_t<A>>::value) && ...),
                "pointer arguments are copied into the list: wrap them in lists::copy(p, count)");
  std::tuple<detail::stored_t<P, A>...> stored(std::forward<A>(args)...);
  store(*ctx,
        [fn, stored = std::move(stored)]() {
          std::apply([fn](const auto&... a) { fn(detail::unwrap(a)...); }, stored);
        },
        role);
}

template <typename... P, typename... A>
bool record(Role role, void (*fn)(P...), A&&... args) {
  Context* ctx = current_context();
  if (!ctx || !ctx->lists.recording()) [[likely]]
    return false;
  record_call(ctx, role, fn, std::forward<A>(args)...);
  return true;
}

}  // namespace mgl::lists

#define MGL_COMPILE(fn, ...)                                                                  \
  do {                                                                                        \
    if (::mgl::lists::record(::mgl::lists::Role::command, fn __VA_OPT__(, ) __VA_ARGS__)) return; \
  } while (0)
#define MGL_COMPILE_VERTEX(fn, ...)                                                          \
  do {                                                                                       \
    if (::mgl::lists::record(::mgl::lists::Role::vertex, fn __VA_OPT__(, ) __VA_ARGS__)) return; \
  } while (0)
