// The per-fragment tests and the colour-index state of an RGBA context (GL 1.5 § 4.1.4,
// § 4.1.5, § 4.1.10, § 4.2.2; tables 6.17-6.18): the state as the application set it.
// The back end receives raster::FragmentTestSnapshot (fragment/raster_state.hpp), built
// from it when a draw's state is validated.
#pragma once

#include <GL/gl.h>
#include <glm/vec4.hpp>

namespace mgl {

// glAlphaFunc. Mesa keeps the reference as given too: glGet reports it clamped on a
// fixed-point colour buffer, and llvmpipe compares the clamped one in 8 bits.
struct AlphaTestState {
  GLenum func = GL_ALWAYS;
  GLfloat ref = 0.0f;  // clamped to [0, 1]
};

// glStencilFunc, glStencilOp, glStencilMask, glClearStencil (GL 1.5 is one-sided).
// The reference is kept as given, glGet and the test clamp it to [0, 2^s - 1]; the masks
// start as 2^8 - 1, Mesa's deepest stencil buffer.
struct StencilState {
  GLenum func = GL_ALWAYS;
  GLint ref = 0;
  GLuint value_mask = 0xFF;
  GLenum fail = GL_KEEP, zfail = GL_KEEP, zpass = GL_KEEP;
  GLuint write_mask = 0xFF;
  GLint clear = 0;
};

// glLogicOp (§ 4.1.10). GL_COLOR_LOGIC_OP enables it for RGBA fragments, in place of
// blending; GL_INDEX_LOGIC_OP (GL_LOGIC_OP) is accepted and has no effect in RGBA.
struct LogicOpState {
  GLenum op = GL_COPY;
};

// The colour-index commands of an RGBA context change only this state (Mesa's
// behaviour; the current index is CurrentState::index).
struct ColorIndexState {
  GLuint write_mask = 0xFFFFFFFFu;  // glIndexMask
  GLuint clear = 0;                 // glClearIndex, truncated as Mesa converts it
};

// glClearAccum's value, clamped to [-1, 1] (§ 4.2.3; the GL_ACCUM_BUFFER_BIT group).
struct AccumBufferState {
  glm::vec4 clear{0.0f};
};

}  // namespace mgl
