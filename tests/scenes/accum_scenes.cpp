// The accumulation buffer (GL 1.5 § 4.2.4) against Mesa's (accum.c: RGBA16_SNORM,
// truncating conversions, 16-bit wrap-around). Drawn with an accumulation buffer
// (RenderConfig::accum_bits).
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

namespace {

void smooth_triangles(const mgl::harness::SceneParams& p, Rng& rng, int n) {
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 3 * n; ++i) {
    glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
    glVertex2f(rng.range(0.0f, float(p.width)), rng.range(0.0f, float(p.height)));
  }
  glEnd();
}

}  // namespace

MGL_SCENE(accum_motion_blur, "Accumulation-buffer motion blur: 8 passes of a moving smooth scene, glAccum(GL_ACCUM, 1/8), GL_RETURN") {
  glViewport(0, 0, p.width, p.height);
  pixel_projection(p.width, p.height);
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_ACCUM_BUFFER_BIT);
  for (int pass = 0; pass < 8; ++pass) {
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    Rng rng(p.seed);  // the same scene each pass, moved
    glPushMatrix();
    glTranslatef(3.0f * float(pass), 1.5f * float(pass), 0.0f);
    smooth_triangles(p, rng, 6);
    glPopMatrix();
    glAccum(GL_ACCUM, 1.0f / 8.0f);
  }
  glAccum(GL_RETURN, 1.0f);
}

MGL_SCENE(accum_ops, "glAccum LOAD, ACCUM, ADD, MULT and RETURN with odd values, wrap-around, the scissor and the colour mask") {
  glViewport(0, 0, p.width, p.height);
  pixel_projection(p.width, p.height);
  Rng rng(p.seed);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  smooth_triangles(p, rng, 10);
  glClearAccum(rng.range(-1.5f, 1.5f), rng.range(-1.0f, 1.0f), 0.5f, -0.25f);
  glClear(GL_ACCUM_BUFFER_BIT);
  glAccum(GL_ACCUM, 0.7f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(p.width / 5, p.height / 6, p.width / 2, p.height / 2);
  glAccum(GL_LOAD, rng.range(0.2f, 1.0f));
  glAccum(GL_ADD, 0.3f);
  glAccum(GL_MULT, 1.7f);  // past 1: values wrap in 16 bits, as Mesa stores them
  glScissor(0, 0, p.width / 2, p.height);
  glAccum(GL_ACCUM, -0.4f);
  glAccum(GL_ADD, 0.0f);
  glAccum(GL_MULT, 1.0f);
  glDisable(GL_SCISSOR_TEST);
  smooth_triangles(p, rng, 4);
  glAccum(GL_ACCUM, 0.25f);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glAccum(GL_RETURN, 1.25f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(p.width / 2, 0, p.width / 2, p.height / 3);
  glAccum(GL_RETURN, 0.6f);
  glDisable(GL_SCISSOR_TEST);
}

MGL_SCENE(accum_load_return, "glAccum(GL_LOAD, 1) then GL_RETURN 1 gives back every byte: all 256 values in each channel") {
  glViewport(0, 0, p.width, p.height);
  pixel_projection(p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  for (int v = 0; v < 256; ++v) {
    glColor4ub(static_cast<GLubyte>(v), static_cast<GLubyte>(255 - v), static_cast<GLubyte>(v * 7), static_cast<GLubyte>(v * 13));
    glRecti(v % 16 * (p.width / 16), v / 16 * (p.height / 16), (v % 16 + 1) * (p.width / 16), (v / 16 + 1) * (p.height / 16));
  }
  glAccum(GL_LOAD, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_RETURN, 1.0f);
}

MGL_SCENE(accum_depth_of_field, "Accumulation-buffer depth of field (the textbook's jittered frustum about a focal plane): 8 passes of depth-tested smooth quads at several depths") {
  glViewport(0, 0, p.width, p.height);
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_ACCUM_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  // The eye moves over a small aperture; each pass's frustum is sheared so that the plane
  // at the focal distance stays put, and nearer and farther planes blur.
  const float jitter[8][2] = {{-0.33f, 0.17f}, {0.29f, -0.41f}, {0.12f, 0.38f},  {-0.44f, -0.23f},
                              {0.41f, 0.09f},  {-0.07f, -0.47f}, {-0.21f, 0.45f}, {0.36f, -0.12f}};
  const double near_plane = 1.0, far_plane = 20.0, focus = 6.0, aperture = 0.15;
  const double aspect = double(p.width) / double(p.height);
  for (const auto& j : jitter) {
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const double dx = aperture * j[0], dy = aperture * j[1];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double sx = dx * near_plane / focus, sy = dy * near_plane / focus;
    glFrustum(-0.5 * aspect - sx, 0.5 * aspect - sx, -0.5 - sy, 0.5 - sy, near_plane, far_plane);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(-dx, -dy, 0.0);
    Rng rng(p.seed);  // the same scene each pass
    for (int k = 0; k < 5; ++k) {
      const float z = -3.0f - 2.0f * float(k), x = rng.range(-1.5f, 1.5f), y = rng.range(-1.0f, 1.0f);
      glBegin(GL_QUADS);
      for (int v = 0; v < 4; ++v) {
        glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), 1.0f);
        glVertex3f(x + (v == 1 || v == 2 ? 1.2f : -1.2f), y + (v >= 2 ? 0.9f : -0.9f), z);
      }
      glEnd();
    }
    glAccum(GL_ACCUM, 1.0f / 8.0f);
  }
  glAccum(GL_RETURN, 1.0f);
  glDisable(GL_DEPTH_TEST);
}
