// What every textbook entry point shares: the caller's buffer as an output list that
// counts past its capacity (so a NULL buffer sizes the list), argument checks, and the
// guard that keeps C++ exceptions from crossing the C boundary.
#pragma once

#include <minigl/textbook.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace mgl::textbook {

template <class T>
class Sink {
 public:
  Sink(T* out, int capacity) : out_(out), capacity_(out ? capacity : 0) {}
  void push(const T& value) {
    if (count_ < capacity_) out_[count_] = value;
    ++count_;
  }
  std::int64_t count() const { return count_; }
  // The list length as the C API returns it; lists are bounded well below INT_MAX by
  // MGLTB_COORD_LIMIT, so -1 here would mean a broken bound.
  int result() const { return count_ <= INT_MAX ? static_cast<int>(count_) : -1; }

 private:
  T* out_;
  std::int64_t capacity_;
  std::int64_t count_ = 0;
};

inline bool valid_buffer(const void* out, int capacity) { return capacity >= 0 || out == nullptr; }
inline bool in_limit(int v) { return std::abs(static_cast<std::int64_t>(v)) <= MGLTB_COORD_LIMIT; }
inline bool in_limit(double v) { return std::isfinite(v) && std::fabs(v) <= MGLTB_COORD_LIMIT; }

// The C entry points return -1 rather than let an exception (std::bad_alloc from a
// polygon's edge table) unwind into C code.
template <class F>
int guarded(F&& body) noexcept {
  try {
    return body();
  } catch (...) {
    return -1;
  }
}

}  // namespace mgl::textbook
