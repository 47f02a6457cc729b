// Scenes for the harness self-tests: outputs known in advance, and one scene that draws
// differently on the two sides on purpose, to prove the comparison can fail.
#include <GL/gl.h>

#include "scene.hpp"

namespace {
constexpr bool kMesaSide = ::mgl::harness::Side::MGL_SCENE_SIDE == ::mgl::harness::Side::mesa;
}

MGL_SCENE(selftest_clear, "Clears colour to (1, 0.5, 0.25, 1) and depth to 0.5") {
  glClearColor(1.0f, 0.5f, 0.25f, 1.0f);
  glClearDepth(0.5);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

MGL_SCENE(selftest_side_dependent, "A white square, one pixel further right on the Mesa side") {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, p.width, 0, p.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const float x = kMesaSide ? 11.0f : 10.0f;
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_QUADS);
  glVertex2f(x, 10.0f);
  glVertex2f(x + 8.0f, 10.0f);
  glVertex2f(x + 8.0f, 18.0f);
  glVertex2f(x, 18.0f);
  glEnd();
}

MGL_SCENE(selftest_error, "Leaves GL_INVALID_ENUM from glBegin(0x0F0F)") {
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(0x0F0F);  // not GL_POLYGON + 1: Mesa's context is GL 4 and accepts GL_LINES_ADJACENCY
}
