// The per-fragment tests and the logic op (GL 1.5 § 4.1.4, § 4.1.5, § 4.1.10), against
// llvmpipe's 8-bit arithmetic (fragment/stages.hpp). Colours are whole bytes or smooth
// gradients that both sides interpolate alike, so the scenes agree bit for bit. The
// stencil scenes end by copying the stencil buffer into the alpha channel, one bit per
// pass (stencil test EQUAL on that bit, additive blending of 2^b / 255 into alpha), so
// that the compared image holds the stencil values exactly.
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <iterator>

namespace {

constexpr GLenum kFunctions[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
constexpr GLenum kStencilOps[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
constexpr GLenum kLogicOps[] = {GL_CLEAR, GL_AND, GL_AND_REVERSE, GL_COPY, GL_AND_INVERTED, GL_NOOP, GL_XOR, GL_OR,
                                GL_NOR, GL_EQUIV, GL_INVERT, GL_OR_REVERSE, GL_COPY_INVERTED, GL_OR_INVERTED,
                                GL_NAND, GL_SET};

GLubyte byte(Rng& rng) {
  switch (rng.below(8)) {
    case 0: return 0;
    case 1: return 255;
    default: return static_cast<GLubyte>(rng.below(256));
  }
}

void pixel_setup(const mgl::harness::SceneParams& p) {
  glViewport(0, 0, p.width, p.height);
  pixel_projection(p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepth(1.0);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

constexpr int kCell = 4;

// A cell at depth z (window z = (1 - z) / 2 under pixel_projection's glOrtho).
void cell(int x, int y, float z) {
  glBegin(GL_QUADS);
  glVertex3f(float(x), float(y), z);
  glVertex3f(float(x + kCell), float(y), z);
  glVertex3f(float(x + kCell), float(y + kCell), z);
  glVertex3f(float(x), float(y + kCell), z);
  glEnd();
}

// Copies the stencil buffer into the alpha channel (see the file comment).
void stencil_to_alpha(const mgl::harness::SceneParams& p) {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_ALPHA_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  for (int b = 0; b < 8; ++b) {
    glStencilFunc(GL_EQUAL, 1 << b, 1u << b);
    glColor4ub(0, 0, 0, static_cast<GLubyte>(1 << b));
    glRecti(0, 0, p.width, p.height);
  }
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

// Random stencil values in every cell, drawn with REPLACE.
void random_stencil(const mgl::harness::SceneParams& p, Rng& rng) {
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  glStencilMask(0xFF);
  for (int y = 0; y + kCell <= p.height; y += kCell)
    for (int x = 0; x + kCell <= p.width; x += kCell) {
      glStencilFunc(GL_ALWAYS, byte(rng), 0xFF);
      glColor4ub(byte(rng), byte(rng), byte(rng), 255);
      cell(x, y, rng.range(-1.0f, 1.0f));
    }
}

}  // namespace

MGL_SCENE(alpha_test_functions, "Every glAlphaFunc function with references at and between byte steps, over alpha ramps") {
  pixel_setup(p);
  // Reference values: byte steps, the notes' 0.5 / 0.5035 / 0.505, out of range, random.
  Rng rng(p.seed);
  const float refs[] = {0.0f, 0.5f, 0.5035f, 0.505f, 1.0f, -0.25f, 1.5f, rng.uniform(), rng.uniform(), 128.0f / 255.0f};
  constexpr int kRefs = static_cast<int>(std::size(refs));
  const int rw = p.width / 8, rh = p.height / kRefs;
  glShadeModel(GL_SMOOTH);
  glEnable(GL_ALPHA_TEST);
  // Dithering on and off alternate by row: llvmpipe never dithers, and neither does miniGL.
  for (int j = 0; j < kRefs; ++j)
    for (int i = 0; i < 8; ++i) {
      if (j % 2) glDisable(GL_DITHER); else glEnable(GL_DITHER);
      glAlphaFunc(kFunctions[i], refs[j]);
      const float x0 = float(i * rw), x1 = float((i + 1) * rw), y0 = float(j * rh), y1 = float((j + 1) * rh);
      // Alpha runs 0 .. 1 across the region (and a second ramp near the reference).
      glBegin(GL_QUADS);
      glColor4f(1.0f, 0.2f, 0.1f, 0.0f);
      glVertex2f(x0, y0);
      glColor4f(0.1f, 0.9f, 0.3f, 1.0f);
      glVertex2f(x1, y0);
      glColor4f(0.1f, 0.2f, 0.9f, 1.0f);
      glVertex2f(x1, (y0 + y1) * 0.5f);
      glColor4f(0.8f, 0.8f, 0.1f, 0.0f);
      glVertex2f(x0, (y0 + y1) * 0.5f);
      const float r = refs[j] < 0 ? 0.0f : refs[j] > 1 ? 1.0f : refs[j];
      glColor4f(0.5f, 0.5f, 0.5f, r - 0.02f);
      glVertex2f(x0, (y0 + y1) * 0.5f);
      glColor4f(0.9f, 0.5f, 0.2f, r + 0.02f);
      glVertex2f(x1, (y0 + y1) * 0.5f);
      glColor4f(0.2f, 0.5f, 0.9f, r + 0.02f);
      glVertex2f(x1, y1);
      glColor4f(0.4f, 0.1f, 0.6f, r - 0.02f);
      glVertex2f(x0, y1);
      glEnd();
    }
  glDisable(GL_ALPHA_TEST);
  glEnable(GL_DITHER);
}

MGL_SCENE(alpha_test_depth, "Alpha-tested, blended smooth triangles over depth: killed fragments write no depth") {
  pixel_setup(p);
  Rng rng(p.seed);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_ALPHA_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glShadeModel(GL_SMOOTH);
  for (int t = 0; t < 60; ++t) {
    glAlphaFunc(kFunctions[1 + rng.below(6)], rng.uniform());
    glBegin(GL_TRIANGLES);
    for (int v = 0; v < 3; ++v) {
      glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
      glVertex3f(rng.range(-10.0f, float(p.width) + 10), rng.range(-10.0f, float(p.height) + 10), rng.range(-1, 1));
    }
    glEnd();
  }
  glDisable(GL_BLEND);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_DEPTH_TEST);
}

// Each region has its own stencil function, reference, value and write masks, and
// sfail / zfail / zpass operations; the seed rotates the operations so that every
// function meets every operation in every role over seeds 0-3. Odd seeds leave the
// depth test off (zpass then applies to every fragment passing the stencil test).
MGL_SCENE(stencil_functions_ops, "Every glStencilFunc function and glStencilOp operation, masks, over random stencil and depth") {
  pixel_setup(p);
  Rng rng(p.seed);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  random_stencil(p, rng);
  glDepthFunc(GL_LESS);
  if (p.seed % 2) glDisable(GL_DEPTH_TEST);
  constexpr int kCols = 8, kRows = 2;
  const int rw = p.width / kCols / kCell * kCell, rh = p.height / kRows / kCell * kCell;
  const int s = static_cast<int>(p.seed);
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kCols; ++i) {
      glStencilFunc(kFunctions[i], rng.below(3) == 0 ? 300 - rng.below(400) : byte(rng),
                    rng.below(2) ? 0xFFu : byte(rng) | (rng.below(2) ? 0xFF00u : 0u));
      const int o = i + 4 * j + s;  // over rows and seeds 0-3, every operation for function i
      glStencilOp(kStencilOps[o % 8], kStencilOps[(o + 3) % 8], kStencilOps[(o + 6) % 8]);
      glStencilMask(rng.below(2) ? 0xFFu : byte(rng));
      for (int y = j * rh; y < (j + 1) * rh; y += kCell)
        for (int x = i * rw; x < (i + 1) * rw; x += kCell) {
          glColor4ub(byte(rng), byte(rng), byte(rng), 255);
          cell(x, y, rng.range(-1.0f, 1.0f));
        }
    }
  glDisable(GL_DEPTH_TEST);
  glStencilMask(0xFF);
  stencil_to_alpha(p);
}

MGL_SCENE(stencil_clear_masks, "glClearStencil under glStencilMask and the scissor, then INCR / DECR passes of smooth triangles") {
  pixel_setup(p);
  Rng rng(p.seed);
  glClearStencil(0x5A);
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  for (int k = 0; k < 6; ++k) {
    glScissor(rng.below(p.width), rng.below(p.height), rng.below(p.width), rng.below(p.height));
    glStencilMask(byte(rng));
    glClearStencil(rng.below(2) ? byte(rng) : 0x1234 + rng.below(999));
    glClear(GL_STENCIL_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  glStencilMask(0xFF);
  glEnable(GL_STENCIL_TEST);
  glShadeModel(GL_SMOOTH);
  for (int t = 0; t < 40; ++t) {
    glStencilFunc(kFunctions[rng.below(8)], byte(rng), 0xFF);
    glStencilOp(kStencilOps[rng.below(8)], GL_KEEP, kStencilOps[3 + rng.below(5)]);
    glBegin(GL_TRIANGLES);
    for (int v = 0; v < 3; ++v) {
      glColor4ub(byte(rng), byte(rng), byte(rng), 255);
      glVertex2f(rng.range(0.0f, float(p.width)), rng.range(0.0f, float(p.height)));
    }
    glEnd();
  }
  stencil_to_alpha(p);
}

// The textbook's stencil mirror: the floor's pixels marked in the stencil buffer, the
// reflected scene drawn only there, the floor blended over it, the scene itself above.
MGL_SCENE(stencil_mirror, "A stencil-masked reflection under a blended floor, depth-tested smooth geometry") {
  glViewport(0, 0, p.width, p.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 1.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -1.0f, -6.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glShadeModel(GL_SMOOTH);
  auto floor = [] {
    glBegin(GL_QUADS);
    glVertex3f(-2.0f, 0.0f, 2.0f);
    glVertex3f(2.0f, 0.0f, 2.0f);
    glVertex3f(2.0f, 0.0f, -2.0f);
    glVertex3f(-2.0f, 0.0f, -2.0f);
    glEnd();
  };
  Rng rng(p.seed);
  float tri[12][3][6];
  for (auto& t : tri)
    for (auto& v : t) {
      v[0] = rng.range(-1.5f, 1.5f);
      v[1] = rng.range(0.1f, 1.8f);
      v[2] = rng.range(-1.5f, 1.5f);
      v[3] = rng.uniform();
      v[4] = rng.uniform();
      v[5] = rng.uniform();
    }
  auto scene = [&] {
    glBegin(GL_TRIANGLES);
    for (auto& t : tri)
      for (auto& v : t) {
        glColor3f(v[3], v[4], v[5]);
        glVertex3f(v[0], v[1], v[2]);
      }
    glEnd();
  };
  // Mark the floor in the stencil buffer, writing no colour or depth.
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  floor();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  // The reflection where the floor is.
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glEnable(GL_DEPTH_TEST);
  glPushMatrix();
  glScalef(1.0f, -1.0f, 1.0f);
  glFrontFace(GL_CW);
  scene();
  glFrontFace(GL_CCW);
  glPopMatrix();
  glDisable(GL_STENCIL_TEST);
  // The floor blended over the reflection, then the scene.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0.7f, 0.7f, 0.8f, 0.6f);
  floor();
  glDisable(GL_BLEND);
  scene();
  glDisable(GL_DEPTH_TEST);
}

MGL_SCENE(logic_ops, "All 16 glLogicOp operations over random bytes, under colour masks, blending enabled and ignored") {
  pixel_setup(p);
  Rng rng(p.seed);
  for (int y = 0; y + kCell <= p.height; y += kCell)
    for (int x = 0; x + kCell <= p.width; x += kCell) {
      glColor4ub(byte(rng), byte(rng), byte(rng), byte(rng));
      glRecti(x, y, x + kCell, y + kCell);
    }
  glEnable(GL_COLOR_LOGIC_OP);
  // Blending is on but ignored while the logic op is (§ 4.1.10).
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  constexpr int kCols = 8, kRows = 2;
  const int rw = p.width / kCols / kCell * kCell, rh = p.height / kRows / kCell * kCell;
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kCols; ++i) {
      glLogicOp(kLogicOps[i + kCols * j]);
      const bool masked = p.seed % 2 && (i + j) % 3 == 0;
      glColorMask(GL_TRUE, masked ? GL_FALSE : GL_TRUE, GL_TRUE, masked ? GL_FALSE : GL_TRUE);
      for (int y = j * rh; y < (j + 1) * rh; y += kCell)
        for (int x = i * rw; x < (i + 1) * rw; x += kCell) {
          glColor4ub(byte(rng), byte(rng), byte(rng), byte(rng));
          glRecti(x, y, x + kCell, y + kCell);
        }
    }
  // The index logic op is a different capability and changes nothing in RGBA.
  glDisable(GL_COLOR_LOGIC_OP);
  glEnable(GL_INDEX_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor4ub(200, 100, 50, 255);
  glRecti(0, 0, p.width / 4, p.height / 4);
  glDisable(GL_INDEX_LOGIC_OP);
  glDisable(GL_BLEND);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glLogicOp(GL_COPY);
}

MGL_SCENE(logic_ops_smooth, "Logic ops on smooth, depth-tested triangles of many sizes (the span walks' rows, small and thin triangles)") {
  pixel_setup(p);
  Rng rng(p.seed);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_COLOR_LOGIC_OP);
  for (int t = 0; t < 120; ++t) {
    if (t % 10 == 0) glLogicOp(kLogicOps[rng.below(16)]);
    const float size = rng.log_range(2.0f, float(p.width));
    const float cx = rng.range(0.0f, float(p.width)), cy = rng.range(0.0f, float(p.height));
    glBegin(GL_TRIANGLES);
    for (int v = 0; v < 3; ++v) {
      glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
      glVertex3f(cx + rng.range(-size, size), cy + rng.range(-size, size), rng.range(-1, 1));
    }
    glEnd();
  }
  glDisable(GL_COLOR_LOGIC_OP);
  glDisable(GL_DEPTH_TEST);
}
