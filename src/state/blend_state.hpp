// Blending and the colour write mask (GL 1.5 § 4.1.7, § 4.2.2; table 6.21): the GL
// state as the application set it. The back end receives a snapshot of it
// (fragment::BlendSnapshot, built by fragment::blend_snapshot) with the constant colour
// already in 8 bits.
#pragma once

#include <GL/gl.h>
#include <glm/vec4.hpp>

#include <array>

namespace mgl {

struct BlendState {
  GLenum src_rgb = GL_ONE, dst_rgb = GL_ZERO;
  GLenum src_alpha = GL_ONE, dst_alpha = GL_ZERO;
  GLenum equation_rgb = GL_FUNC_ADD, equation_alpha = GL_FUNC_ADD;  // glBlendEquationSeparateEXT
  glm::vec4 color{0.0f};  // clamped to [0, 1] when specified
  std::array<bool, 4> color_mask{true, true, true, true};
};

}  // namespace mgl
