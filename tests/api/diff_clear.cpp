// Differential sequence for glClear under the write masks and the scissor test (GL 1.5
// § 4.2.3: the pixel ownership and scissor tests, dithering and the write masks of
// § 4.2.2 apply to a clear; alpha, blending, logic op, stencil and depth tests do not):
// every colour mask with both depth masks, under no scissor, a box inside the window, a
// box across its corner and an empty box, each read back as colour, depth and stencil;
// then masked clears between primitives, which must keep what was drawn before them.
// Compiled twice like the other diff_*.cpp files.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

// Colour (0.2, 0.4, 0.6, 0.8) and depth 0.25 everywhere, with every mask open and no scissor.
void reset() {
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClearDepth(0.25);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

struct Box {
  const char* name;
  bool enabled;
  GLint x, y;
  GLsizei w, h;
};

}  // namespace

void clear_masks_scissor(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const Box boxes[] = {{"no scissor", false, 0, 0, 0, 0},
                       {"scissor inside", true, 5, 3, 17, 9},
                       {"scissor across the corner", true, 20, -4, 40, 14},
                       {"empty scissor", true, 8, 8, 0, 5}};
  for (const Box& box : boxes) {
    for (int m = 0; m < 32; ++m) {
      reset();
      const GLboolean r = (m & 1) != 0, g = (m & 2) != 0, b = (m & 4) != 0, a = (m & 8) != 0, d = (m & 16) != 0;
      glColorMask(r, g, b, a);
      glDepthMask(d);
      if (box.enabled) {
        glScissor(box.x, box.y, box.w, box.h);
        glEnable(GL_SCISSOR_TEST);
      }
      glClearColor(1, 1, 1, 1);
      glClearDepth(0.75);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
      const std::string label = std::string(box.name) + ", colour mask " + std::to_string(m & 15) +
                                ", depth mask " + std::to_string(m >> 4);
      err(log, label);
      glFinish();
      log_pixels(log, env, label);
      log_depth_stencil(log, env, label);
    }
  }

  // Colour alone and depth alone, under a mask, leave the other buffer as it was.
  reset();
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glFinish();
  log_pixels(log, env, "colour then depth, colour mask (F, T, F, T)");
  log_depth_stencil(log, env, "colour then depth, colour mask (F, T, F, T)");

  // A masked clear over the whole window after a primitive keeps the primitive's
  // unmasked channels: it is one more command of the tiles, not a restart of them.
  reset();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, env.width, 0, env.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor4f(0.0f, 1.0f, 0.0f, 0.5f);
  glRecti(4, 4, 20, 28);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glClearColor(0.6f, 0.0f, 1.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
  glRecti(10, 10, 14, 30);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  glScissor(0, 0, 12, 32);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(0, 0, 0, 0.25f);
  glClear(GL_COLOR_BUFFER_BIT);
  err(log, "masked clears between primitives");
  glFinish();
  log_pixels(log, env, "masked clears between primitives");
  reset();
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
