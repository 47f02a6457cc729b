// Antialiased points, lines and polygons (GL_POINT_SMOOTH, GL_LINE_SMOOTH,
// GL_POLYGON_SMOOTH). Coverage goes into alpha; the "_alpha" scenes read it back with
// blending off (the colour written is the fragment's, alpha its coverage times its
// alpha), the "_blended" ones blend with GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA over a
// patterned background so that coverage shows in RGB too.
// Mesa's gl.h declares GL 1.4 commands (glPointParameter) only with GL_GLEXT_PROTOTYPES.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

namespace {

void setup(const mgl::harness::SceneParams& p, bool blended) {
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  if (!blended) return;
  // A background with colour in every channel, so that blending shows on each.
  glBegin(GL_QUADS);
  glColor4f(0.2f, 0.3f, 0.8f, 1.0f);
  glVertex2f(0.0f, 0.0f);
  glColor4f(0.9f, 0.1f, 0.3f, 1.0f);
  glVertex2f(static_cast<float>(p.width), 0.0f);
  glColor4f(0.1f, 0.8f, 0.2f, 1.0f);
  glVertex2f(static_cast<float>(p.width), static_cast<float>(p.height));
  glColor4f(0.7f, 0.7f, 0.1f, 1.0f);
  glVertex2f(0.0f, static_cast<float>(p.height));
  glEnd();
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void finish() {
  glDisable(GL_BLEND);
  glDisable(GL_POINT_SMOOTH);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_POLYGON_SMOOTH);
  glDisable(GL_LINE_STIPPLE);
  glLineWidth(1.0f);
  glPointSize(1.0f);
}

// A position anywhere, sometimes on a pixel centre or corner.
void position(Rng& rng, const mgl::harness::SceneParams& p, float& x, float& y) {
  x = rng.range(4.0f, static_cast<float>(p.width) - 4.0f);
  y = rng.range(4.0f, static_cast<float>(p.height) - 4.0f);
  switch (rng.below(4)) {
    case 0: x = std::floor(x) + 0.5f, y = std::floor(y) + 0.5f; break;
    case 1: x = std::floor(x), y = std::floor(y); break;
    default: break;
  }
}

void color(Rng& rng, float alpha) { glColor4f(rng.range(0.2f, 1.0f), rng.range(0.2f, 1.0f), rng.range(0.2f, 1.0f), alpha); }

// Points of sizes 0.5 to 24, some whole, some fractional.
void smooth_points(const mgl::harness::SceneParams& p, bool blended, float alpha) {
  setup(p, blended);
  glEnable(GL_POINT_SMOOTH);
  Rng rng(p.seed);
  for (int i = 0; i < 120; ++i) {
    const float size = rng.below(3) == 0 ? static_cast<float>(1 + rng.below(24)) : rng.range(0.5f, 24.0f);
    glPointSize(size);
    glBegin(GL_POINTS);
    color(rng, alpha);
    float x, y;
    position(rng, p, x, y);
    glVertex2f(x, y);
    glEnd();
  }
  finish();
}

// Lines of widths 0.5 to 8 with smooth colour, in every direction and length.
void smooth_lines(const mgl::harness::SceneParams& p, bool blended, bool stipple) {
  setup(p, blended);
  glEnable(GL_LINE_SMOOTH);
  Rng rng(p.seed);
  for (int s = 0; s < 40; ++s) {
    const float widths[] = {0.5f, 1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 4.25f, 5.0f, 8.0f};
    glLineWidth(widths[rng.below(9)]);
    if (stipple) {
      glEnable(GL_LINE_STIPPLE);
      glLineStipple(1 + rng.below(3), static_cast<GLushort>(rng.below(65536)));
    }
    glBegin(rng.below(3) == 0 ? GL_LINE_STRIP : GL_LINES);
    for (int v = 0; v < 4; ++v) {
      float x, y;
      position(rng, p, x, y);
      color(rng, 1.0f);
      glVertex2f(x, y);
    }
    glEnd();
  }
  finish();
}

// Mesa's fixed-function vertex program attenuates by the eye-space |z| where § 3.3 asks
// for the distance to the eye (expected-differences.txt, point-attenuation-distance), so
// these points lie on the eye's z axis, where the two agree; an off-axis frustum per
// point places each one elsewhere in the window.
void attenuated_points(const mgl::harness::SceneParams& p, bool smooth) {
  setup(p, false);
  if (smooth) glEnable(GL_POINT_SMOOTH);
  const GLfloat attenuation[3] = {0.0f, 0.15f, 0.01f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
  glPointParameterf(GL_POINT_SIZE_MAX, 40.0f);
  glPointSize(30.0f);
  Rng rng(p.seed);
  for (int i = 0; i < 80; ++i) {
    const double ax = rng.range(-0.9f, 0.9f), ay = rng.range(-0.9f, 0.9f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(ax - 1.0, ax + 1.0, ay - 1.0, ay + 1.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_POINTS);
    color(rng, 1.0f);
    glVertex3f(0.0f, 0.0f, -rng.range(1.5f, 28.0f));
    glEnd();
  }
  const GLfloat none[3] = {1.0f, 0.0f, 0.0f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
  glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);
  finish();
}

}  // namespace

MGL_SCENE(smooth_points_alpha, "120 smooth points, sizes 0.5-24, coverage read back as alpha") {
  smooth_points(p, false, 1.0f);
}
MGL_SCENE(smooth_points_translucent_alpha, "120 smooth points of alpha 0.6, coverage times alpha read back") {
  smooth_points(p, false, 0.6f);
}
MGL_SCENE(smooth_points_blended, "120 smooth points blended over a gradient") { smooth_points(p, true, 1.0f); }
// Inside the inner disc llvmpipe's coverage exceeds 1 (raster/coverage.hpp): the alpha
// that reaches the blender must be clamped first.
MGL_SCENE(smooth_points_translucent_blended, "120 smooth points of alpha 0.6 blended over a gradient") {
  smooth_points(p, true, 0.6f);
}

MGL_SCENE(smooth_points_attenuated_alpha, "Smooth points with distance attenuation, coverage read back as alpha") {
  attenuated_points(p, true);
}
MGL_SCENE(points_attenuated, "Aliased points with distance attenuation (the smooth scene's reference)") {
  attenuated_points(p, false);
}

MGL_SCENE(smooth_lines_alpha, "40 smooth line batches, widths 0.5-8, coverage read back as alpha") {
  smooth_lines(p, false, false);
}
MGL_SCENE(smooth_lines_blended, "40 smooth line batches blended over a gradient") { smooth_lines(p, true, false); }
MGL_SCENE(smooth_lines_stippled_alpha, "Stippled smooth lines, coverage read back as alpha") {
  smooth_lines(p, false, true);
}

MGL_SCENE(smooth_lines_polygon_mode_alpha, "Triangles and quads in polygon mode GL_LINE with smooth lines") {
  setup(p, false);
  glEnable(GL_LINE_SMOOTH);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  Rng rng(p.seed);
  for (int i = 0; i < 12; ++i) {
    glLineWidth(i % 3 == 0 ? 1.0f : 1.0f + static_cast<float>(i % 4));
    glBegin(i % 2 ? GL_TRIANGLES : GL_QUADS);
    for (int v = 0; v < (i % 2 ? 3 : 4); ++v) {
      float x, y;
      position(rng, p, x, y);
      color(rng, 1.0f);
      glVertex2f(x, y);
    }
    glEnd();
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  finish();
}

MGL_SCENE(smooth_lines_perspective_alpha, "Smooth lines through a perspective projection (coverage interpolated with 1/w)") {
  setup(p, false);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_LINE_SMOOTH);
  glLineWidth(2.5f);
  Rng rng(p.seed);
  glBegin(GL_LINES);
  for (int i = 0; i < 40; ++i) {
    color(rng, 1.0f);
    glVertex3f(rng.range(-3.0f, 3.0f), rng.range(-3.0f, 3.0f), -rng.range(1.5f, 6.0f));
    glVertex3f(rng.range(-8.0f, 8.0f), rng.range(-8.0f, 8.0f), -rng.range(6.0f, 18.0f));
  }
  glEnd();
  finish();
}

// Triangles of every shape under GL_POLYGON_SMOOTH, one per cell of a grid (so that no
// pixel square is shared), read back as alpha. llvmpipe draws them aliased; miniGL gives
// each pixel the area of its square inside the triangle (§ 3.5.6). The scene records the
// exact total area for tests/render/smooth_test.cpp to compare with the summed alpha.
MGL_SCENE(smooth_polygons_alpha, "Smooth-shaded triangles with GL_POLYGON_SMOOTH, coverage read back as alpha") {
  setup(p, false);
  glEnable(GL_POLYGON_SMOOTH);
  Rng rng(p.seed);
  constexpr int kCols = 5, kRows = 4;
  const float cw = static_cast<float>(p.width) / kCols, ch = static_cast<float>(p.height) / kRows;
  double area = 0.0;
  glBegin(GL_TRIANGLES);
  for (int row = 0; row < kRows; ++row)
    for (int col = 0; col < kCols; ++col) {
      float x[3], y[3];
      for (int v = 0; v < 3; ++v) {
        // Two pixels of margin: the squares the triangle touches stay inside its cell.
        x[v] = std::floor(static_cast<float>(col) * cw) + 2.0f + rng.range(0.0f, cw - 5.0f);
        y[v] = std::floor(static_cast<float>(row) * ch) + 2.0f + rng.range(0.0f, ch - 5.0f);
        if (rng.below(4) == 0) x[v] = std::floor(x[v]) + 0.5f, y[v] = std::floor(y[v]);
      }
      area += std::fabs((static_cast<double>(x[1]) - x[0]) * (static_cast<double>(y[2]) - y[0]) -
                        (static_cast<double>(x[2]) - x[0]) * (static_cast<double>(y[1]) - y[0])) / 2.0;
      for (int v = 0; v < 3; ++v) {
        color(rng, 1.0f);
        glVertex2f(x[v], y[v]);
      }
    }
  glEnd();
  record(p, area);
  finish();
}

// Polygon antialiasing through blending (GL 1.5 section 4.1.7, the red book's technique):
// GL_POLYGON_SMOOTH, glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE), overlapping opaque
// triangles drawn front to back over black of alpha 0, so that each pixel takes what is
// left of its coverage from the nearer ones. The scene records every triangle's
// vertices (x, y, in window coordinates) for tests/render/smooth_test.cpp.
MGL_SCENE(polygon_smooth_saturate, "GL_POLYGON_SMOOTH triangles front to back under GL_SRC_ALPHA_SATURATE / GL_ONE over black of alpha 0") {
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  pixel_projection(p.width, p.height);
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
  Rng rng(p.seed);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 24; ++i) {
    const float cx = rng.range(0.15f, 0.85f) * w, cy = rng.range(0.15f, 0.85f) * h;
    const float size = rng.range(0.08f, 0.3f) * (w < h ? w : h);
    for (int v = 0; v < 3; ++v) {
      float x = cx + rng.range(-size, size), y = cy + rng.range(-size, size);
      if (rng.below(4) == 0) x = std::floor(x) + 0.5f, y = std::floor(y);
      record(p, x);
      record(p, y);
      color(rng, 1.0f);
      glVertex2f(x, y);
    }
  }
  glEnd();
  finish();
}

// Lines from 0.02 to 1.6 pixels long in every direction: below one pixel llvmpipe scales
// coverage by the length (raster/coverage.hpp).
MGL_SCENE(smooth_lines_short_alpha, "200 smooth lines 0.02-1.6 px long, coverage read back as alpha") {
  setup(p, false);
  glEnable(GL_LINE_SMOOTH);
  Rng rng(p.seed);
  const float widths[] = {0.5f, 1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 4.25f, 5.0f, 8.0f};
  for (int i = 0; i < 200; ++i) {
    glLineWidth(widths[rng.below(9)]);
    glBegin(GL_LINES);
    float x, y;
    position(rng, p, x, y);
    const float len = rng.range(0.02f, 1.6f), ang = rng.range(0.0f, 6.2831853f);
    color(rng, 1.0f);
    glVertex2f(x, y);
    glVertex2f(x + len * std::cos(ang), y + len * std::sin(ang));
    glEnd();
  }
  finish();
}

// Smooth lines and points reaching past the window's edges, flat and smooth shaded:
// Mesa cuts smooth lines at the viewport (tnl/clip.hpp) and drops points whose centre
// is outside.
MGL_SCENE(smooth_edges_alpha, "Smooth lines and points across the window's edges, coverage read back as alpha") {
  setup(p, false);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_POINT_SMOOTH);
  Rng rng(p.seed);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  for (int i = 0; i < 60; ++i) {
    glShadeModel(i % 3 == 0 ? GL_FLAT : GL_SMOOTH);
    glLineWidth(1.0f + static_cast<float>(rng.below(6)));
    glPointSize(rng.range(2.0f, 20.0f));
    glBegin(i % 2 ? GL_LINES : GL_POINTS);
    for (int v = 0; v < 2; ++v) {
      color(rng, 1.0f);
      glVertex2f(rng.range(-0.2f * w, 1.2f * w), rng.range(-0.2f * h, 1.2f * h));
    }
    glEnd();
  }
  finish();
}
