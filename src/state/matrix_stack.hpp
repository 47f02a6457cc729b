// A GL matrix stack (GL 1.5 § 2.11.2): a fixed maximum depth, the top is the current
// matrix. Push/pop report overflow and underflow to the caller, which records the error.
// Each matrix carries Mesa's flags (state/matrix_inverse.hpp), which decide its inverse.
#pragma once

#include "state/matrix_inverse.hpp"

#include <glm/mat4x4.hpp>

#include <vector>

namespace mgl {

class MatrixStack {
 public:
  explicit MatrixStack(int max_depth)
      : entries_(static_cast<std::size_t>(max_depth), glm::mat4(1.0f)),
        flags_(static_cast<std::size_t>(max_depth), matrix_flag::kIdentityType) {}

  glm::mat4& top() { return entries_[depth_ - 1]; }
  const glm::mat4& top() const { return entries_[depth_ - 1]; }
  // The top's flags: every command that changes top() updates them (api/matrix.cpp).
  unsigned& top_flags() { return flags_[depth_ - 1]; }
  unsigned top_flags() const { return flags_[depth_ - 1]; }
  int depth() const { return static_cast<int>(depth_); }
  int max_depth() const { return static_cast<int>(entries_.size()); }

  bool push() {
    if (depth_ == entries_.size()) return false;
    analyse(entries_[depth_ - 1], flags_[depth_ - 1]);  // as Mesa's _math_matrix_push_copy
    entries_[depth_] = entries_[depth_ - 1];
    flags_[depth_] = flags_[depth_ - 1];
    ++depth_;
    return true;
  }
  bool pop() {
    if (depth_ == 1) return false;
    --depth_;
    return true;
  }

 private:
  std::vector<glm::mat4> entries_;
  std::vector<unsigned> flags_;
  std::size_t depth_ = 1;
};

}  // namespace mgl
