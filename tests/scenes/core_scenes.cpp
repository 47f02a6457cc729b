// Scenes for the core pipeline (GL 1.5 chapters 2 to 4 without lighting, texturing or
// blending): primitives and their shading, clears, viewport and depth range, every
// matrix command, clipping, depth testing, culling and polygon modes, and the vertex
// and colour command variants. They double as the gallery, so each is a picture.
// Most scenes lay out cells of a grid in window coordinates; `cell` makes the modelview
// map the unit square onto one cell.
#include <GL/gl.h>

#include "scene.hpp"
#include "matrix_steps.hpp"
#include "scene_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string_view>

namespace {

constexpr float kPi = 3.14159265f;

// Modelview mapping [0, 1]^2 onto cell (i, j) of a cols x rows grid, with a margin.
void cell(const mgl::harness::SceneParams& p, int cols, int rows, int i, int j, float margin = 0.08f) {
  const float cw = static_cast<float>(p.width) / static_cast<float>(cols);
  const float ch = static_cast<float>(p.height) / static_cast<float>(rows);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef((static_cast<float>(i) + margin) * cw, (static_cast<float>(j) + margin) * ch, 0.0f);
  glScalef((1.0f - 2.0f * margin) * cw, (1.0f - 2.0f * margin) * ch, 1.0f);
}

// n points on a circle of radius r around (cx, cy), counter-clockwise from angle a0.
void ring_vertex(int k, int n, float cx, float cy, float r, float a0 = 0.0f) {
  const float a = a0 + 2.0f * kPi * static_cast<float>(k) / static_cast<float>(n);
  glVertex2f(cx + r * std::cos(a), cy + r * std::sin(a));
}

// Draws one primitive mode in the unit square with per-vertex hues.
void draw_mode(GLenum mode) {
  glBegin(mode);
  switch (mode) {
    case GL_POINTS:
      for (int k = 0; k < 16; ++k) {
        hue_color(static_cast<float>(k) / 16.0f);
        glVertex2f(0.1f + 0.8f * static_cast<float>(k % 4) / 3.0f, 0.1f + 0.8f * static_cast<float>(k / 4) / 3.0f);
      }
      break;
    case GL_LINES:
      for (int k = 0; k < 8; ++k) {
        hue_color(static_cast<float>(k) / 8.0f);
        ring_vertex(k, 8, 0.5f, 0.5f, 0.1f);
        hue_color(static_cast<float>(k) / 8.0f + 0.5f);
        ring_vertex(k, 8, 0.5f, 0.5f, 0.48f);
      }
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      for (int k = 0; k < 9; ++k) {
        hue_color(static_cast<float>(k) / 9.0f);
        ring_vertex(k * 4, 9, 0.5f, 0.5f, 0.45f, 0.3f);  // a nine-pointed star
      }
      break;
    case GL_TRIANGLES:
      for (int k = 0; k < 3; ++k) {
        const float cx = 0.25f + 0.5f * static_cast<float>(k % 2), cy = 0.27f + 0.45f * static_cast<float>(k / 2);
        for (int v = 0; v < 3; ++v) {
          hue_color(static_cast<float>(k * 3 + v) / 9.0f);
          ring_vertex(v, 3, cx, cy, 0.24f, 0.5f * static_cast<float>(k));
        }
      }
      break;
    case GL_TRIANGLE_STRIP:
    case GL_QUAD_STRIP:
      for (int k = 0; k < 10; ++k) {
        hue_color(static_cast<float>(k) / 10.0f);
        const float x = 0.05f + 0.9f * static_cast<float>(k / 2) / 4.0f;
        glVertex2f(x, (k % 2) ? 0.85f - 0.2f * std::sin(3.0f * x) : 0.1f + 0.15f * std::sin(5.0f * x));
      }
      break;
    case GL_TRIANGLE_FAN:
      hue_color(0.0f);
      glVertex2f(0.5f, 0.5f);
      for (int k = 0; k <= 7; ++k) {
        hue_color(static_cast<float>(k + 1) / 9.0f);
        ring_vertex(k, 10, 0.5f, 0.5f, 0.47f, 0.2f);
      }
      break;
    case GL_QUADS:
      for (int q = 0; q < 2; ++q)
        for (int v = 0; v < 4; ++v) {
          hue_color(static_cast<float>(q * 4 + v) / 8.0f);
          const float cx = q ? 0.68f : 0.3f, cy = q ? 0.68f : 0.32f;
          ring_vertex(v, 4, cx, cy, q ? 0.3f : 0.28f, q ? 0.2f : 0.9f);
        }
      break;
    default:  // GL_POLYGON: a convex heptagon
      for (int k = 0; k < 7; ++k) {
        hue_color(static_cast<float>(k) / 7.0f);
        ring_vertex(k, 7, 0.5f, 0.5f, 0.46f, 0.1f);
      }
      break;
  }
  glEnd();
}

constexpr GLenum kAllModes[10] = {GL_POINTS,         GL_LINES,        GL_LINE_STRIP, GL_LINE_LOOP,  GL_TRIANGLES,
                                  GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,      GL_QUAD_STRIP, GL_POLYGON};

// Flat shading (bottom row) against smooth shading (top row) of one filled mode, each
// also mirrored (right column) so both windings are drawn.
void flat_vs_smooth(const mgl::harness::SceneParams& p, GLenum mode) {
  clear_to(0.1f, 0.1f, 0.12f);
  pixel_projection(p.width, p.height);
  for (int row = 0; row < 2; ++row) {
    glShadeModel(row == 0 ? GL_FLAT : GL_SMOOTH);
    for (int col = 0; col < 2; ++col) {
      cell(p, 2, 2, col, row);
      if (col == 1) {
        // The same mode, mirrored: the other winding.
        glTranslatef(1.0f, 0.0f, 0.0f);
        glScalef(-1.0f, 1.0f, 1.0f);
      }
      draw_mode(mode);
    }
  }
}

// The unit cube's six faces as quads, each vertex its own colour.
void cube() {
  static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  static const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  glBegin(GL_QUADS);
  for (const auto& f : faces)
    for (int k : f) {
      glColor3f(0.5f + 0.5f * v[k][0], 0.5f + 0.5f * v[k][1], 0.5f + 0.5f * v[k][2]);
      glVertex3fv(v[k]);
    }
  glEnd();
}

void perspective(double fovy_degrees, double aspect, double n, double f) {
  const double t = n * std::tan(fovy_degrees * 3.14159265358979 / 360.0);
  glFrustum(-t * aspect, t * aspect, -t, t, n, f);
}

double aspect(const mgl::harness::SceneParams& p) { return static_cast<double>(p.width) / p.height; }

}  // namespace

// --- Basics -----------------------------------------------------------------------------

MGL_SCENE(smooth_triangle, "One smooth-shaded triangle, red, green and blue corners") {
  clear_to(0.0f, 0.0f, 0.0f);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(-0.8f, -0.7f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(0.85f, -0.6f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(-0.1f, 0.8f);
  glEnd();
}

MGL_SCENE(depth_interpenetrating, "Two smooth triangles piercing each other, depth-tested") {
  clear_to(0.05f, 0.05f, 0.1f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.2f, 0.2f);
  glVertex3f(-0.9f, -0.8f, -0.8f);
  glColor3f(1.0f, 0.8f, 0.2f);
  glVertex3f(0.9f, -0.5f, 0.8f);
  glColor3f(0.8f, 0.2f, 1.0f);
  glVertex3f(-0.2f, 0.9f, 0.0f);
  glColor3f(0.2f, 1.0f, 0.4f);
  glVertex3f(-0.9f, 0.5f, 0.7f);
  glColor3f(0.2f, 0.6f, 1.0f);
  glVertex3f(0.8f, -0.9f, 0.1f);
  glColor3f(0.2f, 1.0f, 1.0f);
  glVertex3f(0.6f, 0.9f, -0.7f);
  glEnd();
}

MGL_SCENE(primitive_modes, "All ten primitive modes, points to polygon, in a 5x2 grid") {
  clear_to(0.08f, 0.08f, 0.1f);
  pixel_projection(p.width, p.height);
  for (int k = 0; k < 10; ++k) {
    cell(p, 5, 2, k % 5, 1 - k / 5);
    draw_mode(kAllModes[k]);
  }
}

MGL_SCENE(filled_modes, "The six filled primitive modes, smooth-shaded, in a 3x2 grid") {
  clear_to(0.08f, 0.08f, 0.1f);
  pixel_projection(p.width, p.height);
  for (int k = 0; k < 6; ++k) {
    cell(p, 3, 2, k % 3, 1 - k / 3);
    draw_mode(kAllModes[4 + k]);
  }
}

MGL_SCENE(shade_triangles, "GL_TRIANGLES flat (bottom) and smooth (top); the last vertex provokes") {
  flat_vs_smooth(p, GL_TRIANGLES);
}
MGL_SCENE(shade_triangle_strip, "GL_TRIANGLE_STRIP flat (bottom) and smooth (top)") { flat_vs_smooth(p, GL_TRIANGLE_STRIP); }
MGL_SCENE(shade_triangle_fan, "GL_TRIANGLE_FAN flat (bottom) and smooth (top)") { flat_vs_smooth(p, GL_TRIANGLE_FAN); }
MGL_SCENE(shade_quads, "GL_QUADS flat (bottom) and smooth (top); the fourth vertex provokes") {
  flat_vs_smooth(p, GL_QUADS);
}
MGL_SCENE(shade_quad_strip, "GL_QUAD_STRIP flat (bottom) and smooth (top)") { flat_vs_smooth(p, GL_QUAD_STRIP); }
MGL_SCENE(shade_polygon, "GL_POLYGON flat (bottom) and smooth (top); the first vertex provokes") {
  flat_vs_smooth(p, GL_POLYGON);
}

MGL_SCENE(rect_variants, "glRect{s,i,f,d}[v], including reversed corners and fractional edges") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glScalef(static_cast<float>(p.width) / 256.0f, static_cast<float>(p.height) / 256.0f, 1.0f);
  glColor3f(0.9f, 0.3f, 0.3f);
  glRects(10, 10, 60, 60);
  const GLshort s1[2] = {70, 10}, s2[2] = {120, 60};
  glColor3f(0.3f, 0.9f, 0.3f);
  glRectsv(s1, s2);
  glColor3f(0.3f, 0.3f, 0.9f);
  glRecti(180, 60, 130, 10);  // corners reversed: clockwise
  const GLint i1[2] = {190, 10}, i2[2] = {246, 60};
  glColor3f(0.9f, 0.9f, 0.3f);
  glRectiv(i1, i2);
  glColor3f(0.3f, 0.9f, 0.9f);
  glRectf(10.25f, 80.5f, 60.75f, 130.5f);
  const GLfloat f1[2] = {120.5f, 140.0f}, f2[2] = {70.5f, 80.25f};
  glColor3f(0.9f, 0.3f, 0.9f);
  glRectfv(f1, f2);
  glColor3f(0.8f, 0.8f, 0.8f);
  glRectd(130.1, 80.9, 246.6, 130.4);
  const GLdouble d1[2] = {10.0, 150.0}, d2[2] = {246.0, 246.0};
  glColor3f(0.5f, 0.6f, 0.7f);
  glRectdv(d1, d2);
  // Smooth shading has no effect: glRect takes the current colour at every corner.
  glColor3f(1.0f, 0.5f, 0.0f);
  glRectf(100.0f, 170.0f, 156.0f, 226.0f);
}

// --- Clears -----------------------------------------------------------------------------

MGL_SCENE(clear_color, "glClear with a colour from the seed (awkward fractions and clamping)") {
  Rng rng(p.seed);
  float c[4];
  for (float& x : c) x = rng.range(-0.2f, 1.2f);  // out-of-range values clamp
  glClearColor(c[0], c[1], c[2], c[3]);
  glClear(GL_COLOR_BUFFER_BIT);
}

MGL_SCENE(clear_color_rounding, "Clears to k/255 +- a hair and (k + 0.5)/255, then draws nothing") {
  // Each seed picks a value close to a rounding boundary of the 8-bit conversion.
  const float k = static_cast<float>(p.seed % 255);
  const float c = (k + 0.5f) / 255.0f;
  glClearColor(c, k / 255.0f + 1e-4f, (k + 0.4999f) / 255.0f, (k + 0.5001f) / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

MGL_SCENE(clear_color_scissored, "All 255 levels near their rounding boundaries, one scissored clear per 4x4 box") {
  // The same values as clear_color_rounding, for every level at once; needs glScissor.
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  const int box = std::max(1, std::min(p.width, p.height) / 16);
  for (int k = 0; k < 255; ++k) {
    const float f = static_cast<float>(k);
    glScissor((k % 16) * box, (k / 16) * box, box, box);
    glClearColor((f + 0.5f) / 255.0f, f / 255.0f + 1e-4f, (f + 0.4999f) / 255.0f, (f + 0.5001f) / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

MGL_SCENE(clear_depth, "glClearDepth(0.4): only the parts of sloped quads nearer than 0.4 show") {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(0.4);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.6f, 0.2f);
  glVertex3f(-0.9f, -0.9f, -1.0f);
  glVertex3f(0.9f, -0.9f, 1.0f);
  glColor3f(0.2f, 0.6f, 1.0f);
  glVertex3f(0.9f, 0.0f, 1.0f);
  glVertex3f(-0.9f, 0.0f, -1.0f);
  glColor3f(0.4f, 1.0f, 0.4f);
  glVertex3f(-0.9f, 0.1f, 0.5f);
  glVertex3f(0.9f, 0.1f, -0.5f);
  glVertex3f(0.9f, 0.9f, -0.9f);
  glVertex3f(-0.9f, 0.9f, 0.9f);
  glEnd();
}

MGL_SCENE(clear_depth_clamped, "glClearDepth(-3) clamps to 0 and glClearDepth(7) to 1") {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(-3.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glColor3f(1.0f, 0.0f, 0.0f);
  glRectf(-0.9f, -0.9f, 0.9f, 0.9f);  // z = 0.5 in window space: fails against 0
  glClearDepth(7.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glColor3f(0.0f, 1.0f, 0.0f);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);  // passes against 1
}

MGL_SCENE(clear_depth_masked, "glClear honours glDepthMask(GL_FALSE): the depth buffer keeps 1.0") {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDepthMask(GL_FALSE);
  glClearDepth(0.0);
  glClear(GL_DEPTH_BUFFER_BIT);  // must not touch depth
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor3f(0.2f, 0.8f, 1.0f);
  glRectf(-0.8f, -0.8f, 0.8f, 0.8f);
}

// --- Viewport and depth range -------------------------------------------------------------

MGL_SCENE(viewport_variations, "The same picture in viewports of odd sizes, offsets and off-screen positions") {
  clear_to(0.1f, 0.1f, 0.1f);
  const int w = p.width, h = p.height;
  const int vps[][4] = {{0, 0, w / 2, h / 2},        {w / 2 + 3, 5, w / 3 + 1, h / 4 - 1}, {-w / 6, h / 2, w / 3, h / 3},
                        {w - w / 5, h - h / 6, w / 3, h / 3}, {w / 3, h / 3, 1, 1},      {w / 2, h / 2, 7, 3},
                        {w / 4, 2 * h / 3, w / 2, 0},    {w * 2 / 3, h / 3, w / 5, h / 2}};
  int k = 0;
  for (const auto& vp : vps) {
    glViewport(vp[0], vp[1], vp[2], vp[3]);
    glBegin(GL_TRIANGLES);
    hue_color(static_cast<float>(k) / 8.0f);
    glVertex2f(-1.0f, -1.0f);
    hue_color(static_cast<float>(k) / 8.0f + 0.3f);
    glVertex2f(1.0f, -1.0f);
    hue_color(static_cast<float>(k) / 8.0f + 0.6f);
    glVertex2f(0.0f, 1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(-1.0f, 1.0f);
    glVertex2f(-0.6f, 1.0f);
    glVertex2f(-1.0f, 0.6f);
    glEnd();
    ++k;
  }
  glViewport(0, 0, w, h);
}

MGL_SCENE(viewport_large, "A viewport four times the window, offset, so only a corner of the picture shows") {
  clear_to(0.0f, 0.0f, 0.0f);
  glViewport(-p.width, -2 * p.height, 4 * p.width, 4 * p.height);
  glBegin(GL_QUADS);
  for (int k = 0; k < 4; ++k) {
    hue_color(static_cast<float>(k) / 4.0f);
    ring_vertex(k, 4, 0.0f, 0.0f, 0.9f, 0.3f);
  }
  glEnd();
}

MGL_SCENE(depth_range, "glDepthRange variations: [0.25, 0.75], reversed [1, 0], and [0.5, 0.5]") {
  clear_to(0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const double ranges[4][2] = {{0.0, 1.0}, {0.25, 0.75}, {1.0, 0.0}, {0.5, 0.5}};
  for (int k = 0; k < 4; ++k) {
    glViewport((k % 2) * p.width / 2, (k / 2) * p.height / 2, p.width / 2, p.height / 2);
    glDepthRange(ranges[k][0], ranges[k][1]);
    // Two quads crossing in depth: which one wins flips when the range is reversed.
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.4f, 0.2f);
    glVertex3f(-0.9f, -0.9f, -0.9f);
    glVertex3f(0.9f, -0.9f, 0.9f);
    glVertex3f(0.9f, 0.5f, 0.9f);
    glVertex3f(-0.9f, 0.5f, -0.9f);
    glColor3f(0.2f, 0.5f, 1.0f);
    glVertex3f(-0.9f, -0.5f, 0.6f);
    glVertex3f(0.9f, -0.5f, -0.6f);
    glVertex3f(0.9f, 0.9f, -0.6f);
    glVertex3f(-0.9f, 0.9f, 0.6f);
    glEnd();
  }
  glDepthRange(0.0, 1.0);
  glViewport(0, 0, p.width, p.height);
}

// --- Matrices ---------------------------------------------------------------------------

MGL_SCENE(matrix_translate_rotate_scale, "glTranslate/glRotate/glScale in f and d, including a mirror and odd axes") {
  clear_to(0.05f, 0.05f, 0.05f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-4.0, 4.0, -3.0, 3.0, -5.0, 5.0);
  glMatrixMode(GL_MODELVIEW);
  for (int k = 0; k < 12; ++k) {
    glLoadIdentity();
    const float x = -3.0f + static_cast<float>(k % 4) * 2.0f, y = 2.0f - static_cast<float>(k / 4) * 2.0f;
    if (k % 2) glTranslated(x, y, 0.0); else glTranslatef(x, y, 0.0f);
    switch (k % 6) {
      case 0: glRotatef(30.0f * static_cast<float>(k), 0.0f, 0.0f, 1.0f); break;
      case 1: glRotated(-47.5, 0.0, 0.0, 2.0); break;   // unnormalized axis
      case 2: glRotatef(60.0f, 1.0f, 1.0f, 1.0f); break;  // oblique axis
      case 3: glScaled(-1.0, 1.0, 1.0); break;            // mirror
      case 4: glScalef(1.3f, 0.6f, 1.0f); glRotatef(15.0f, 0.0f, 0.0f, -1.0f); break;
      default: glRotatef(400.0f, 0.0f, 1.0f, 0.0f); glScalef(0.7f, 0.7f, 0.7f); break;
    }
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.3f, 0.3f);
    glVertex3f(-0.8f, -0.7f, 0.2f);
    glColor3f(0.3f, 1.0f, 0.3f);
    glVertex3f(0.8f, -0.5f, -0.2f);
    glColor3f(0.3f, 0.3f, 1.0f);
    glVertex3f(-0.3f, 0.8f, 0.0f);
    glEnd();
  }
}

MGL_SCENE(matrix_frustum, "glFrustum: symmetric, off-centre and very narrow views of a tilted grid") {
  clear_to(0.0f, 0.0f, 0.0f);
  const double frusta[4][6] = {{-1, 1, -1, 1, 1.5, 20},
                               {-0.2, 1.4, -1.1, 0.6, 1.0, 8},
                               {-0.05, 0.05, -0.05, 0.05, 1.0, 100},
                               {-2, 1, -0.5, 0.5, 0.5, 4}};
  for (int k = 0; k < 4; ++k) {
    glViewport((k % 2) * p.width / 2, (k / 2) * p.height / 2, p.width / 2, p.height / 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(frusta[k][0], frusta[k][1], frusta[k][2], frusta[k][3], frusta[k][4], frusta[k][5]);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, k == 2 ? -30.0f : -3.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glBegin(GL_QUADS);
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        hue_color(static_cast<float>(i + j) / 12.0f);
        const float x = -1.5f + 0.5f * static_cast<float>(i), y = -1.5f + 0.5f * static_cast<float>(j);
        glVertex2f(x, y);
        glVertex2f(x + 0.45f, y);
        glVertex2f(x + 0.45f, y + 0.45f);
        glVertex2f(x, y + 0.45f);
      }
    glEnd();
  }
  glViewport(0, 0, p.width, p.height);
}

MGL_SCENE(matrix_ortho, "glOrtho: off-centre, flipped axes and a depth range that clips") {
  clear_to(0.0f, 0.0f, 0.0f);
  const double ortho[4][6] = {{-1, 1, -1, 1, -1, 1}, {-0.5, 2.5, -0.3, 1.2, -2, 2}, {1, -1, -1, 1, -1, 1},
                              {-1.5, 1.5, 1.5, -1.5, 0.1, 0.6}};
  for (int k = 0; k < 4; ++k) {
    glViewport((k % 2) * p.width / 2, (k / 2) * p.height / 2, p.width / 2, p.height / 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(ortho[k][0], ortho[k][1], ortho[k][2], ortho[k][3], ortho[k][4], ortho[k][5]);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.8f, 0.1f);
    glVertex3f(-0.9f, -0.9f, 0.0f);
    glColor3f(0.1f, 0.8f, 1.0f);
    glVertex3f(0.9f, -0.6f, -0.5f);
    glColor3f(1.0f, 0.1f, 0.6f);
    glVertex3f(0.1f, 0.9f, -1.0f);
    glEnd();
  }
  glViewport(0, 0, p.width, p.height);
}

MGL_SCENE(matrix_load_mult, "glLoadMatrix{f,d} and glMultMatrix{f,d}: a sheared, projected fan") {
  clear_to(0.0f, 0.0f, 0.0f);
  glMatrixMode(GL_PROJECTION);
  const GLdouble proj[16] = {1.2, 0, 0, 0, 0, 1.2, 0, 0, 0.1, -0.05, -1.1, -1, 0, 0, -0.4, 0};  // column-major
  glLoadMatrixd(proj);
  glMatrixMode(GL_MODELVIEW);
  const GLfloat view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -2.5f, 1};
  glLoadMatrixf(view);
  const GLfloat shear[16] = {1, 0.2f, 0, 0, 0.35f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glMultMatrixf(shear);
  const GLdouble spin[16] = {0.8, 0.6, 0, 0, -0.6, 0.8, 0, 0, 0, 0, 1, 0, 0.1, -0.1, 0, 1};
  glMultMatrixd(spin);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex3f(0.0f, 0.0f, 0.3f);
  for (int k = 0; k <= 12; ++k) {
    hue_color(static_cast<float>(k) / 12.0f);
    ring_vertex(k, 12, 0.0f, 0.0f, 1.0f);
  }
  glEnd();
}

MGL_SCENE(matrix_transpose, "glLoadTransposeMatrix{f,d} and glMultTransposeMatrix{f,d}: the same fan, row-major") {
  clear_to(0.0f, 0.0f, 0.0f);
  glMatrixMode(GL_PROJECTION);
  const GLdouble proj[16] = {1.2, 0, 0.1, 0, 0, 1.2, -0.05, 0, 0, 0, -1.1, -0.4, 0, 0, -1, 0};  // row-major
  glLoadTransposeMatrixd(proj);
  glMatrixMode(GL_MODELVIEW);
  const GLfloat view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -2.5f, 0, 0, 0, 1};
  glLoadTransposeMatrixf(view);
  const GLfloat shear[16] = {1, 0.35f, 0, 0, 0.2f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glMultTransposeMatrixf(shear);
  const GLdouble spin[16] = {0.8, -0.6, 0, 0.1, 0.6, 0.8, 0, -0.1, 0, 0, 1, 0, 0, 0, 0, 1};
  glMultTransposeMatrixd(spin);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex3f(0.0f, 0.0f, 0.3f);
  for (int k = 0; k <= 12; ++k) {
    hue_color(static_cast<float>(k) / 12.0f);
    ring_vertex(k, 12, 0.0f, 0.0f, 1.0f);
  }
  glEnd();
}

MGL_SCENE(matrix_push_pop, "glPushMatrix/glPopMatrix on both stacks: a hierarchy of rotating arms") {
  clear_to(0.02f, 0.02f, 0.06f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glPushMatrix();
  glOrtho(-1, 1, -1, 1, -1, 1);  // replaced below: pop restores the identity
  glPopMatrix();
  glOrtho(-1.2 * aspect(p), 1.2 * aspect(p), -1.2, 1.2, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (int arm = 0; arm < 5; ++arm) {
    glPushMatrix();
    glRotatef(72.0f * static_cast<float>(arm) + 10.0f, 0.0f, 0.0f, 1.0f);
    for (int seg = 0; seg < 4; ++seg) {
      glTranslatef(0.25f, 0.0f, 0.0f);
      glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
      glPushMatrix();
      glScalef(0.12f, 0.05f, 1.0f);
      hue_color(0.2f * static_cast<float>(arm) + 0.05f * static_cast<float>(seg));
      glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
      glPopMatrix();
    }
    glPopMatrix();
  }
  glColor3f(1.0f, 1.0f, 1.0f);
  glRectf(-0.06f, -0.06f, 0.06f, 0.06f);  // the stack is back at the identity
}

MGL_SCENE(perspective_cube, "A smooth-coloured cube in perspective, depth-tested, back faces culled") {
  clear_to(0.1f, 0.1f, 0.15f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  perspective(50.0, aspect(p), 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -4.5f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-35.0f + 10.0f * static_cast<float>(p.seed % 7), 0.0f, 1.0f, 0.0f);
  cube();
}

MGL_SCENE(perspective_cube_noculling, "The cube again without culling: depth alone hides the back faces") {
  clear_to(0.1f, 0.1f, 0.15f);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  perspective(50.0, aspect(p), 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -4.5f);
  glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(50.0f, 0.0f, 1.0f, 0.0f);
  glRotatef(10.0f, 0.0f, 0.0f, 1.0f);
  cube();
}

// --- Clipping ---------------------------------------------------------------------------

MGL_SCENE(clip_near_far, "A perspective ribbon and slabs cut by the near and far planes, smooth colours") {
  clear_to(0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  perspective(60.0, aspect(p), 1.0, 12.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLE_STRIP);  // a ribbon from in front of the near plane to past the far plane
  for (int k = 0; k <= 10; ++k) {
    const float z = 0.5f - 1.6f * static_cast<float>(k);
    hue_color(static_cast<float>(k) / 10.0f);
    glVertex3f(-1.2f + 0.05f * static_cast<float>(k), -0.6f, z);
    hue_color(static_cast<float>(k) / 10.0f + 0.5f);
    glVertex3f(-0.6f, -0.3f + 0.03f * static_cast<float>(k), z);
  }
  glEnd();
  glBegin(GL_TRIANGLES);  // slabs cutting through the near plane at an angle
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex3f(0.2f, 0.2f, 0.5f);
  glColor3f(0.0f, 1.0f, 1.0f);
  glVertex3f(1.5f, 0.0f, -3.0f);
  glColor3f(1.0f, 0.0f, 1.0f);
  glVertex3f(0.3f, 1.2f, -2.0f);
  glColor3f(1.0f, 1.0f, 1.0f);  // through the far plane
  glVertex3f(0.0f, -1.0f, -6.0f);
  glColor3f(0.2f, 0.2f, 1.0f);
  glVertex3f(6.0f, -5.0f, -20.0f);
  glColor3f(1.0f, 0.3f, 0.3f);
  glVertex3f(2.0f, 3.0f, -16.0f);
  glEnd();
}

MGL_SCENE(clip_behind_eye, "A floor running under and behind the eye (w < 0 vertices), clipped at w = near") {
  clear_to(0.2f, 0.3f, 0.5f);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  perspective(70.0, aspect(p), 0.5, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(8.0f, 0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  for (int j = -2; j < 8; ++j)
    for (int i = -4; i < 4; ++i) {
      const bool dark = ((i + j) & 1) != 0;
      const float x = 2.0f * static_cast<float>(i), z = -4.0f * static_cast<float>(j);
      glColor3f(dark ? 0.2f : 0.9f, dark ? 0.25f : 0.85f, dark ? 0.2f : 0.7f);
      glVertex3f(x, -1.0f, z);
      glVertex3f(x + 2.0f, -1.0f, z);
      glColor3f(dark ? 0.1f : 0.6f, dark ? 0.4f : 0.6f, dark ? 0.1f : 0.5f);
      glVertex3f(x + 2.0f, -1.0f, z - 4.0f);
      glVertex3f(x, -1.0f, z - 4.0f);
    }
  glEnd();
  glBegin(GL_TRIANGLES);  // a triangle with one vertex behind the eye
  glColor3f(1.0f, 0.2f, 0.2f);
  glVertex3f(-0.5f, 0.2f, -3.0f);
  glColor3f(0.2f, 1.0f, 0.2f);
  glVertex3f(0.8f, 0.5f, -2.0f);
  glColor3f(0.2f, 0.2f, 1.0f);
  glVertex3f(0.2f, 0.8f, 3.0f);
  glEnd();
}

MGL_SCENE(clip_w_zero, "Vertices with w = 0 and w < 0 under identity matrices (points at infinity)") {
  clear_to(0.0f, 0.0f, 0.0f);
  glBegin(GL_TRIANGLES);
  // One vertex at infinity in +x: the triangle becomes an infinite wedge.
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex4f(-0.8f, -0.6f, 0.0f, 1.0f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex4f(1.0f, 0.1f, 0.0f, 0.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex4f(-0.7f, -0.2f, 0.0f, 1.0f);
  // Two vertices with negative w: only the part with w > 0 survives clipping.
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex4f(-0.5f, 0.3f, 0.0f, 1.0f);
  glColor3f(0.0f, 1.0f, 1.0f);
  glVertex4f(0.5f, 0.4f, 0.0f, -1.0f);
  glColor3f(1.0f, 0.0f, 1.0f);
  glVertex4f(0.1f, -0.5f, 0.0f, -0.5f);
  // All three with w < 0: nothing is drawn, although x/w and y/w are inside.
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex4f(0.5f, 0.5f, 0.0f, -1.0f);
  glVertex4f(-0.5f, 0.5f, 0.0f, -1.0f);
  glVertex4f(0.0f, -0.5f, 0.0f, -1.0f);
  // w scaled: (x, y, z, w) and (2x, 2y, 2z, 2w) are the same point.
  glColor3f(1.0f, 0.5f, 0.0f);
  glVertex4f(0.4f, 0.6f, 0.0f, 1.0f);
  glColor3f(0.5f, 1.0f, 0.0f);
  glVertex4f(1.8f, 1.2f, 0.0f, 2.0f);
  glColor3f(0.0f, 0.5f, 1.0f);
  glVertex4f(2.4f, 3.6f, 0.0f, 4.0f);
  glEnd();
}

MGL_SCENE(clip_huge_1e6, "Triangles with coordinates near 1e6 pixels crossing the window") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  glBegin(GL_TRIANGLES);
  // First a huge triangle whose inside covers the whole window: a background gradient.
  glColor3f(0.1f, 0.1f, 0.3f);
  glVertex2f(-2.0e6f, -2.0e6f);
  glColor3f(0.3f, 0.1f, 0.1f);
  glVertex2f(4.0e6f, -2.0e6f);
  glColor3f(0.1f, 0.3f, 0.1f);
  glVertex2f(0.5f * w, 4.0e6f);
  glColor3f(1.0f, 0.2f, 0.2f);
  glVertex2f(-1.0e6f, -3.0e5f);
  glColor3f(0.2f, 1.0f, 0.2f);
  glVertex2f(1.0e6f, 0.35f * h);
  glColor3f(0.2f, 0.2f, 1.0f);
  glVertex2f(0.3f * w, 0.6f * h);
  glColor3f(1.0f, 1.0f, 0.2f);
  glVertex2f(0.5f * w, 1.2e6f);
  glColor3f(0.2f, 1.0f, 1.0f);
  glVertex2f(0.55f * w, -0.9e6f);
  glColor3f(1.0f, 0.2f, 1.0f);
  glVertex2f(0.9f * w, 0.5f * h);
  glEnd();
}

MGL_SCENE(clip_huge_1e30, "Triangles with coordinates near 1e30 crossing the window") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.5f, 0.0f);
  glVertex2f(-1.0e30f, 0.2f * h);
  glColor3f(0.0f, 0.5f, 1.0f);
  glVertex2f(0.6f * w, 0.7f * h);
  glColor3f(0.5f, 1.0f, 0.0f);
  glVertex2f(0.7f * w, 0.1f * h);
  glColor3f(1.0f, 0.0f, 0.5f);
  glVertex2f(0.2f * w, 0.9f * h);
  glColor3f(0.0f, 1.0f, 0.5f);
  glVertex2f(1.0e30f, 1.0e30f);
  glColor3f(0.5f, 0.0f, 1.0f);
  glVertex2f(0.1f * w, -1.0e30f);
  glEnd();
}

MGL_SCENE(degenerate_triangles, "Zero-area, collinear and repeated-vertex triangles between normal ones: only the normal ones draw") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  glBegin(GL_TRIANGLES);
  for (int k = 0; k < 8; ++k) {
    const float x = w * (0.1f + 0.1f * static_cast<float>(k)), y = h * 0.5f;
    hue_color(static_cast<float>(k) / 8.0f);
    // Degenerate: a point, a horizontal line, a diagonal line through pixel centres.
    glVertex2f(x, y); glVertex2f(x, y); glVertex2f(x, y);
    glVertex2f(x, y + 10.5f); glVertex2f(x + 20.0f, y + 10.5f); glVertex2f(x + 10.0f, y + 10.5f);
    glVertex2f(x + 0.5f, y - 19.5f); glVertex2f(x + 10.5f, y - 9.5f); glVertex2f(x + 5.5f, y - 14.5f);
    // A normal one.
    glVertex2f(x, y + 30.0f); glVertex2f(x + 0.08f * w, y + 30.0f); glVertex2f(x + 0.04f * w, y + 60.0f);
  }
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);  // a strip that repeats vertices to start a new row (degenerate joins)
  glColor3f(1.0f, 1.0f, 1.0f);
  for (int k = 0; k < 6; ++k) {
    glVertex2f(w * 0.1f + 20.0f * static_cast<float>(k), h * 0.15f);
    glVertex2f(w * 0.1f + 20.0f * static_cast<float>(k), h * 0.25f);
  }
  glVertex2f(w * 0.1f + 100.0f, h * 0.25f);
  glVertex2f(w * 0.1f, h * 0.3f);
  glVertex2f(w * 0.1f, h * 0.3f);
  glVertex2f(w * 0.1f, h * 0.4f);
  glVertex2f(w * 0.1f + 100.0f, h * 0.3f);
  glVertex2f(w * 0.1f + 100.0f, h * 0.4f);
  glEnd();
}

// --- Depth test -------------------------------------------------------------------------

MGL_SCENE(depth_funcs, "The eight depth functions, one per column, on crossing sloped quads") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glEnable(GL_DEPTH_TEST);
  const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  for (int k = 0; k < 8; ++k) {
    cell(p, 8, 1, k, 0, 0.04f);
    // Reference surface, written with GL_ALWAYS: depth from -0.5 at the bottom to 0.5 at the top.
    glDepthFunc(GL_ALWAYS);
    glBegin(GL_QUADS);
    glColor3f(0.3f, 0.3f, 0.3f);
    glVertex3f(0.0f, 0.0f, 0.5f);
    glVertex3f(1.0f, 0.0f, 0.5f);
    glVertex3f(1.0f, 1.0f, -0.5f);
    glVertex3f(0.0f, 1.0f, -0.5f);
    glEnd();
    glDepthFunc(funcs[k]);
    glBegin(GL_QUADS);
    // Sloped the other way: crosses the reference halfway up.
    glColor3f(1.0f, 0.5f, 0.1f);
    glVertex3f(0.0f, 0.0f, -0.5f);
    glVertex3f(1.0f, 0.0f, -0.5f);
    glColor3f(0.1f, 0.5f, 1.0f);
    glVertex3f(1.0f, 1.0f, 0.5f);
    glVertex3f(0.0f, 1.0f, 0.5f);
    // The reference quad again, the very same vertices: EQUAL, LEQUAL and GEQUAL pass,
    // the rest as their comparison of equal values says. GL guarantees identical depth
    // only for identical primitives (multipass invariance, appendix A); a different quad
    // in the same plane would compare rounding noise.
    glColor3f(0.9f, 0.9f, 0.2f);
    glVertex3f(0.0f, 0.0f, 0.5f);
    glVertex3f(1.0f, 0.0f, 0.5f);
    glVertex3f(1.0f, 1.0f, -0.5f);
    glVertex3f(0.0f, 1.0f, -0.5f);
    glEnd();
  }
}

MGL_SCENE(depth_funcs_invariance, "The same triangles drawn twice with GL_EQUAL: the second pass covers the first") {
  clear_to(0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  perspective(55.0, aspect(p), 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -4.0f);
  glRotatef(35.0f, 1.0f, 0.3f, 0.0f);
  float pos[40][3][3];
  Rng rng(p.seed);
  for (auto& tri : pos)
    for (auto& v : tri)
      for (float& c : v) c = rng.range(-1.5f, 1.5f);
  for (int pass = 0; pass < 2; ++pass) {
    glDepthFunc(pass == 0 ? GL_LESS : GL_EQUAL);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 40; ++i)
      for (int v = 0; v < 3; ++v) {
        if (pass == 0) glColor3f(0.3f, 0.0f, 0.0f); else hue_color(static_cast<float>(i * 3 + v) / 120.0f);
        glVertex3fv(pos[i][v]);
      }
    glEnd();
  }
}

MGL_SCENE(depth_mask, "glDepthMask: quads drawn without depth writes do not hide later ones") {
  clear_to(0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_FALSE);
  glColor3f(0.9f, 0.2f, 0.2f);
  glBegin(GL_QUADS);
  glVertex3f(-0.9f, -0.9f, -0.5f); glVertex3f(0.3f, -0.9f, -0.5f); glVertex3f(0.3f, 0.3f, -0.5f); glVertex3f(-0.9f, 0.3f, -0.5f);
  glEnd();
  glDepthMask(GL_TRUE);
  glColor3f(0.2f, 0.9f, 0.2f);
  glBegin(GL_QUADS);  // farther, drawn over the red one because red wrote no depth
  glVertex3f(-0.5f, -0.5f, 0.2f); glVertex3f(0.6f, -0.5f, 0.2f); glVertex3f(0.6f, 0.6f, 0.2f); glVertex3f(-0.5f, 0.6f, 0.2f);
  glEnd();
  glColor3f(0.2f, 0.2f, 0.9f);
  glBegin(GL_QUADS);  // farther still: hidden where green wrote depth
  glVertex3f(-0.2f, -0.2f, 0.5f); glVertex3f(0.9f, -0.2f, 0.5f); glVertex3f(0.9f, 0.9f, 0.5f); glVertex3f(-0.2f, 0.9f, 0.5f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
  glColor3f(1.0f, 1.0f, 1.0f);  // with the test disabled nothing is written to depth either
  glRectf(0.7f, -0.9f, 0.9f, -0.7f);
}

// --- Culling and polygon modes -----------------------------------------------------------

MGL_SCENE(cull_modes, "Culling: rows none/FRONT/BACK/FRONT_AND_BACK, columns CCW/CW front face x CCW/CW triangle") {
  clear_to(0.05f, 0.05f, 0.05f);
  pixel_projection(p.width, p.height);
  const GLenum cull[4] = {0, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      if (cull[row]) {
        glEnable(GL_CULL_FACE);
        glCullFace(cull[row]);
      } else {
        glDisable(GL_CULL_FACE);
      }
      glFrontFace(col < 2 ? GL_CCW : GL_CW);
      cell(p, 4, 4, col, 3 - row);
      const bool ccw = (col % 2) == 0;
      glBegin(GL_TRIANGLES);
      glColor3f(ccw ? 1.0f : 0.2f, 0.6f, ccw ? 0.2f : 1.0f);
      glVertex2f(0.0f, 0.0f);
      glVertex2f(ccw ? 1.0f : 0.0f, ccw ? 0.0f : 1.0f);
      glColor3f(1.0f, 1.0f, 1.0f);
      glVertex2f(1.0f, 1.0f);
      glEnd();
    }
}

MGL_SCENE(cull_strip_winding, "Back faces culled: strips, quad strips and fans face one way throughout (top as drawn, bottom mirrored)") {
  // Every second strip triangle has its first two vertices swapped, so a strip never
  // alternates facing: each shape is either wholly drawn or wholly culled.
  clear_to(0.05f, 0.05f, 0.05f);
  pixel_projection(p.width, p.height);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  const GLenum modes[3] = {GL_TRIANGLE_STRIP, GL_QUAD_STRIP, GL_TRIANGLE_FAN};
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 3; ++col) {
      cell(p, 3, 2, col, row);
      if (row == 0) {  // mirrored: the other winding
        glTranslatef(1.0f, 0.0f, 0.0f);
        glScalef(-1.0f, 1.0f, 1.0f);
      }
      draw_mode(modes[col]);
    }
  glDisable(GL_CULL_FACE);
  glColor3f(0.4f, 0.4f, 0.4f);  // a frame for each cell, so an empty one still shows where it is
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 3; ++col) {
      cell(p, 3, 2, col, row, 0.04f);
      glRectf(0.0f, 0.0f, 1.0f, 1.0f);
    }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

namespace {
// A row of shapes for the polygon-mode scenes: a CCW triangle, a CW triangle, a quad and
// a pentagon with one edge flagged off.
void polygon_mode_shapes(const mgl::harness::SceneParams& p) {
  cell(p, 4, 2, 0, 1);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.3f, 0.3f); glVertex2f(0.0f, 0.0f);
  glColor3f(0.3f, 1.0f, 0.3f); glVertex2f(1.0f, 0.1f);
  glColor3f(0.3f, 0.3f, 1.0f); glVertex2f(0.4f, 1.0f);
  glEnd();
  cell(p, 4, 2, 1, 1);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 1.0f, 0.3f); glVertex2f(0.0f, 0.0f);
  glColor3f(0.3f, 1.0f, 1.0f); glVertex2f(0.4f, 1.0f);
  glColor3f(1.0f, 0.3f, 1.0f); glVertex2f(1.0f, 0.1f);
  glEnd();
  cell(p, 4, 2, 2, 1);
  draw_mode(GL_QUADS);
  cell(p, 4, 2, 3, 1);
  glBegin(GL_POLYGON);
  for (int k = 0; k < 5; ++k) {
    glEdgeFlag(k == 2 ? GL_FALSE : GL_TRUE);
    hue_color(static_cast<float>(k) / 5.0f);
    ring_vertex(k, 5, 0.5f, 0.5f, 0.48f, 0.3f);
  }
  glEnd();
  glEdgeFlag(GL_TRUE);
  cell(p, 2, 2, 0, 0);
  draw_mode(GL_TRIANGLE_STRIP);
  cell(p, 2, 2, 1, 0);
  draw_mode(GL_TRIANGLE_FAN);
}
}  // namespace

MGL_SCENE(polygon_mode_line, "glPolygonMode(GL_FRONT_AND_BACK, GL_LINE): outlines, edge flags respected") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  polygon_mode_shapes(p);
}

MGL_SCENE(polygon_mode_point, "glPolygonMode(GL_FRONT_AND_BACK, GL_POINT): vertices only") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  polygon_mode_shapes(p);
}

MGL_SCENE(polygon_mode_mixed, "Front faces filled, back faces outlined (GL_FRONT FILL, GL_BACK LINE)") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_LINE);
  polygon_mode_shapes(p);
}

MGL_SCENE(polygon_mode_point_line, "Front faces as points, back faces as lines, with GL_CW front faces") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glFrontFace(GL_CW);
  glPolygonMode(GL_FRONT, GL_POINT);
  glPolygonMode(GL_BACK, GL_LINE);
  polygon_mode_shapes(p);
}

MGL_SCENE(polygon_mode_culled, "Polygon mode LINE with back faces culled: culling happens before the mode") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  polygon_mode_shapes(p);
}

// Stippled outlines of quads whose second triangle (q1, q2, q3) crosses the window's
// right edge, so the clipper cuts it: Mesa's clipper starts the stipple pattern again at
// every polygon it cuts (a clipped triangle is a polygon of its own), the first
// triangle's edges (q3-q0, q0-q1) are drawn before it. Random state seed 48's finding.
MGL_SCENE(polygon_mode_line_stipple_clipped, "Stippled GL_LINE quads whose second triangle is clipped") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x0F3F);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  glBegin(GL_QUADS);
  for (int i = 0; i < 12; ++i) {
    const float y = h * (0.04f + 0.08f * static_cast<float>(i)), x = w * (0.2f + 0.05f * static_cast<float>(i % 5));
    const float side = h * 0.06f + static_cast<float>(i) * 1.7f;
    glColor3f(0.3f + 0.05f * static_cast<float>(i), 1.0f - 0.06f * static_cast<float>(i), 0.6f);
    glVertex2f(x, y);
    glVertex2f(x + side * 1.3f, y + 0.3f);
    glVertex2f(w * 1.1f, y + side * 0.9f);
    glVertex2f(x - 0.4f, y + side);
  }
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

// Stippled outlines of self-intersecting quads and polygons whose triangles face opposite
// ways, front faces GL_FILL or GL_POINT (seed even or odd), back faces GL_LINE: Mesa's
// line stipple stage starts its pattern again at every filled triangle and every point
// that passes it, so the edges of a polygon after its other-facing triangle start the
// pattern afresh. (A polygon that is not convex is the implementation's to draw, GL 1.5
// section 2.6.1.) Random state seeds 48 and 256's finding.
MGL_SCENE(polygon_mode_line_stipple_mixed_faces, "Stippled GL_LINE back faces of self-intersecting quads, fronts filled or as points") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glPolygonMode(GL_FRONT, p.seed % 2 ? GL_POINT : GL_FILL);
  glPolygonMode(GL_BACK, GL_LINE);
  glPointSize(3.0f);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x33F7);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  // Bow ties: (q0, q1, q3) counter-clockwise, (q1, q2, q3) clockwise.
  glBegin(GL_QUADS);
  for (int i = 0; i < 10; ++i) {
    const float x = w * (0.05f + 0.09f * static_cast<float>(i)), y = h * (0.05f + 0.03f * static_cast<float>(i % 4));
    const float s = h * (0.2f + 0.015f * static_cast<float>(i));
    glColor3f(0.3f + 0.07f * static_cast<float>(i), 0.9f - 0.05f * static_cast<float>(i), 0.5f);
    glVertex2f(x, y);
    glVertex2f(x + 0.8f * s, y + 0.1f * s);
    glVertex2f(x + 0.1f * s, y + 1.2f * s);
    glVertex2f(x + 0.9f * s, y + 0.9f * s);
  }
  glEnd();
  // A star polygon: its fan's triangles face both ways.
  glBegin(GL_POLYGON);
  for (int k = 0; k < 7; ++k) {
    const float a = 6.2831853f * static_cast<float>(k * 3) / 7.0f;
    glColor3f(0.5f + 0.5f * std::cos(a), 0.6f, 0.5f + 0.5f * std::sin(a));
    glVertex2f(w * (0.5f + 0.3f * std::cos(a)), h * (0.65f + 0.3f * std::sin(a)));
  }
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glPointSize(1.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

// Self-intersecting quads of quad strips, smooth, blended (seed 1) or depth-tested with
// GL_NOTEQUAL (seed 2), unclipped (seed 3: some vertices outside the window, so the draw
// pipeline runs): llvmpipe draws a strip's quad as (a, a+1, a+3), then (a+2, a, a+3),
// its draw pipeline the other way round, and where the two triangles overlap the second
// decides. Random state seeds 634, 793, 1281 and 1349's finding.
MGL_SCENE(quad_strip_twisted, "Self-intersecting GL_QUAD_STRIP quads, blended or depth-tested, unclipped and clipped") {
  clear_to(0.0f, 0.0f, 0.0f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (p.seed % 2) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NOTEQUAL);
  }
  Rng rng(p.seed + 17);
  const float reach = p.seed >= 3 ? 1.3f : 0.9f;
  for (int s = 0; s < 4; ++s) {
    glBegin(GL_QUAD_STRIP);
    for (int k = 0; k < 10; ++k) {
      glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
      glVertex3f(rng.range(-reach, reach), rng.range(-reach, reach), rng.range(-1.0f, 1.0f));
    }
    glEnd();
  }
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
}

// Flat-shaded concave quads from glDrawArrays: llvmpipe splits a non-indexed quad along
// q0-q2 only when no input is interpolated as a constant, so under GL_FLAT the two
// triangles are (q0, q1, q3), (q1, q2, q3) and a quad whose q1-q3 diagonal lies outside
// it covers other pixels. Random state seed 189's finding.
MGL_SCENE(quads_flat_concave_arrays, "Flat-shaded concave GL_QUADS through glDrawArrays") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glShadeModel(GL_FLAT);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  GLfloat xy[16 * 8], rgb[16 * 12];
  for (int i = 0; i < 16; ++i) {
    const float cx = w * (0.125f + 0.25f * static_cast<float>(i % 4)), cy = h * (0.125f + 0.25f * static_cast<float>(i / 4));
    const float r = 0.11f * std::min(w, h);
    // Darts: concave at q1 (even i) or at q3 (odd i), the dent inside the triangle of the
    // other three corners.
    const float d = 0.1f * static_cast<float>(1 + i % 3);
    const GLfloat q[8] = {cx - r, cy - r, i % 2 ? cx + r : cx - d * r, i % 2 ? cy - r : cy + d * r, cx + r, cy + r,
                          i % 2 ? cx + d * r : cx - r, i % 2 ? cy - d * r : cy + r};
    for (int k = 0; k < 8; ++k) xy[i * 8 + k] = q[k];
    for (int k = 0; k < 4; ++k) {
      rgb[i * 12 + k * 3 + 0] = 0.2f + 0.2f * static_cast<float>(k);
      rgb[i * 12 + k * 3 + 1] = 0.05f * static_cast<float>(i);
      rgb[i * 12 + k * 3 + 2] = 1.0f - 0.2f * static_cast<float>(k);
    }
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, xy);
  glColorPointer(3, GL_FLOAT, 0, rgb);
  glDrawArrays(GL_QUADS, 0, 64);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glShadeModel(GL_SMOOTH);
}

// --- Command variants -------------------------------------------------------------------

MGL_SCENE(vertex_variants, "glVertex{2,3,4}{s,i,f,d}[v]: 24 triangles in a 6x4 grid, one per command") {
  clear_to(0.0f, 0.0f, 0.0f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 240.0, 0.0, 160.0, -100.0, 100.0);  // integer coordinates suit s and i
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  int k = 0;
  auto next = [&](int& x, int& y) {
    x = 40 * (k % 6) + 4;
    y = 40 * (k / 6) + 4;
    hue_color(static_cast<float>(k) / 24.0f);
    ++k;
  };
  int x, y;
  // Each triangle (x, y), (x + 32, y + 4), (x + 10, y + 30); the 4-component forms use w = 2.
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex2s(static_cast<GLshort>(x), static_cast<GLshort>(y)); glVertex2s(static_cast<GLshort>(x + 32), static_cast<GLshort>(y + 4)); glVertex2s(static_cast<GLshort>(x + 10), static_cast<GLshort>(y + 30)); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex2i(x, y); glVertex2i(x + 32, y + 4); glVertex2i(x + 10, y + 30); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex2f(static_cast<float>(x), static_cast<float>(y)); glVertex2f(static_cast<float>(x) + 32.5f, static_cast<float>(y) + 4.25f); glVertex2f(static_cast<float>(x) + 10.75f, static_cast<float>(y) + 30.5f); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex2d(x, y); glVertex2d(x + 32.5, y + 4.25); glVertex2d(x + 10.75, y + 30.5); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex3s(static_cast<GLshort>(x), static_cast<GLshort>(y), 5); glVertex3s(static_cast<GLshort>(x + 32), static_cast<GLshort>(y + 4), -50); glVertex3s(static_cast<GLshort>(x + 10), static_cast<GLshort>(y + 30), 99); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex3i(x, y, 5); glVertex3i(x + 32, y + 4, -50); glVertex3i(x + 10, y + 30, 99); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex3f(static_cast<float>(x), static_cast<float>(y), 0.5f); glVertex3f(static_cast<float>(x) + 32.0f, static_cast<float>(y) + 4.0f, -50.0f); glVertex3f(static_cast<float>(x) + 10.0f, static_cast<float>(y) + 30.0f, 99.0f); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex3d(x, y, 0.5); glVertex3d(x + 32, y + 4, -50); glVertex3d(x + 10, y + 30, 99); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex4s(static_cast<GLshort>(2 * x), static_cast<GLshort>(2 * y), 0, 2); glVertex4s(static_cast<GLshort>(2 * x + 64), static_cast<GLshort>(2 * y + 8), 0, 2); glVertex4s(static_cast<GLshort>(2 * x + 20), static_cast<GLshort>(2 * y + 60), 0, 2); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex4i(2 * x, 2 * y, 0, 2); glVertex4i(2 * x + 64, 2 * y + 8, 0, 2); glVertex4i(2 * x + 20, 2 * y + 60, 0, 2); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex4f(2.0f * static_cast<float>(x), 2.0f * static_cast<float>(y), 0.0f, 2.0f); glVertex4f(2.0f * static_cast<float>(x) + 65.0f, 2.0f * static_cast<float>(y) + 8.5f, 0.0f, 2.0f); glVertex4f(0.5f * static_cast<float>(x) + 5.0f, 0.5f * static_cast<float>(y) + 15.0f, 0.0f, 0.5f); glEnd();
  next(x, y); glBegin(GL_TRIANGLES);
  glVertex4d(2.0 * x, 2.0 * y, 0, 2); glVertex4d(2.0 * x + 65, 2.0 * y + 8.5, 0, 2); glVertex4d(0.5 * x + 5, 0.5 * y + 15, 0, 0.5); glEnd();
  // The vector forms, with the same layout.
  {
    next(x, y);
    const GLshort a[2] = {static_cast<GLshort>(x), static_cast<GLshort>(y)}, b[2] = {static_cast<GLshort>(x + 32), static_cast<GLshort>(y + 4)}, c[2] = {static_cast<GLshort>(x + 10), static_cast<GLshort>(y + 30)};
    glBegin(GL_TRIANGLES); glVertex2sv(a); glVertex2sv(b); glVertex2sv(c); glEnd();
  }
  {
    next(x, y);
    const GLint a[2] = {x, y}, b[2] = {x + 32, y + 4}, c[2] = {x + 10, y + 30};
    glBegin(GL_TRIANGLES); glVertex2iv(a); glVertex2iv(b); glVertex2iv(c); glEnd();
  }
  {
    next(x, y);
    const GLfloat a[2] = {static_cast<float>(x), static_cast<float>(y)}, b[2] = {static_cast<float>(x) + 32.5f, static_cast<float>(y) + 4.25f}, c[2] = {static_cast<float>(x) + 10.75f, static_cast<float>(y) + 30.5f};
    glBegin(GL_TRIANGLES); glVertex2fv(a); glVertex2fv(b); glVertex2fv(c); glEnd();
  }
  {
    next(x, y);
    const GLdouble a[2] = {static_cast<double>(x), static_cast<double>(y)}, b[2] = {x + 32.5, y + 4.25}, c[2] = {x + 10.75, y + 30.5};
    glBegin(GL_TRIANGLES); glVertex2dv(a); glVertex2dv(b); glVertex2dv(c); glEnd();
  }
  {
    next(x, y);
    const GLshort a[3] = {static_cast<GLshort>(x), static_cast<GLshort>(y), 5}, b[3] = {static_cast<GLshort>(x + 32), static_cast<GLshort>(y + 4), -50}, c[3] = {static_cast<GLshort>(x + 10), static_cast<GLshort>(y + 30), 99};
    glBegin(GL_TRIANGLES); glVertex3sv(a); glVertex3sv(b); glVertex3sv(c); glEnd();
  }
  {
    next(x, y);
    const GLint a[3] = {x, y, 5}, b[3] = {x + 32, y + 4, -50}, c[3] = {x + 10, y + 30, 99};
    glBegin(GL_TRIANGLES); glVertex3iv(a); glVertex3iv(b); glVertex3iv(c); glEnd();
  }
  {
    next(x, y);
    const GLfloat a[3] = {static_cast<float>(x), static_cast<float>(y), 0.5f}, b[3] = {static_cast<float>(x) + 32, static_cast<float>(y) + 4, -50}, c[3] = {static_cast<float>(x) + 10, static_cast<float>(y) + 30, 99};
    glBegin(GL_TRIANGLES); glVertex3fv(a); glVertex3fv(b); glVertex3fv(c); glEnd();
  }
  {
    next(x, y);
    const GLdouble a[3] = {static_cast<double>(x), static_cast<double>(y), 0.5}, b[3] = {x + 32.0, y + 4.0, -50}, c[3] = {x + 10.0, y + 30.0, 99};
    glBegin(GL_TRIANGLES); glVertex3dv(a); glVertex3dv(b); glVertex3dv(c); glEnd();
  }
  {
    next(x, y);
    const GLshort a[4] = {static_cast<GLshort>(2 * x), static_cast<GLshort>(2 * y), 0, 2}, b[4] = {static_cast<GLshort>(2 * x + 64), static_cast<GLshort>(2 * y + 8), 0, 2}, c[4] = {static_cast<GLshort>(2 * x + 20), static_cast<GLshort>(2 * y + 60), 0, 2};
    glBegin(GL_TRIANGLES); glVertex4sv(a); glVertex4sv(b); glVertex4sv(c); glEnd();
  }
  {
    next(x, y);
    const GLint a[4] = {2 * x, 2 * y, 0, 2}, b[4] = {2 * x + 64, 2 * y + 8, 0, 2}, c[4] = {2 * x + 20, 2 * y + 60, 0, 2};
    glBegin(GL_TRIANGLES); glVertex4iv(a); glVertex4iv(b); glVertex4iv(c); glEnd();
  }
  {
    next(x, y);
    const GLfloat a[4] = {2.0f * static_cast<float>(x), 2.0f * static_cast<float>(y), 0, 2}, b[4] = {2.0f * static_cast<float>(x) + 65, 2.0f * static_cast<float>(y) + 8.5f, 0, 2}, c[4] = {0.5f * static_cast<float>(x) + 5, 0.5f * static_cast<float>(y) + 15, 0, 0.5f};
    glBegin(GL_TRIANGLES); glVertex4fv(a); glVertex4fv(b); glVertex4fv(c); glEnd();
  }
  {
    next(x, y);
    const GLdouble a[4] = {2.0 * x, 2.0 * y, 0, 2}, b[4] = {2.0 * x + 65, 2.0 * y + 8.5, 0, 2}, c[4] = {0.5 * x + 5, 0.5 * y + 15, 0, 0.5};
    glBegin(GL_TRIANGLES); glVertex4dv(a); glVertex4dv(b); glVertex4dv(c); glEnd();
  }
}

namespace {
// One cell of the colour-variant grid: a quad whose four corners get colours from the
// given command, smooth-shaded (alpha is stored in the colour buffer and compared too).
template <typename F>
void color_cell(const mgl::harness::SceneParams& p, int k, F&& corner_color) {
  cell(p, 8, 4, k % 8, k / 8, 0.06f);
  glBegin(GL_QUADS);
  const float xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int c = 0; c < 4; ++c) {
    corner_color(c);
    glVertex2fv(xy[c]);
  }
  glEnd();
}
}  // namespace

MGL_SCENE(color_variants, "glColor{3,4}{b,s,i,f,d,ub,us,ui}[v]: 32 smooth quads, extreme and middle values") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  using L = std::numeric_limits<GLint>;
  const GLbyte b[4][4] = {{127, 0, -128, 127}, {64, 127, 1, 100}, {-1, 32, 127, 0}, {100, 50, 25, -50}};
  const GLshort s[4][4] = {{32767, 0, -32768, 32767}, {16384, 32767, 1, 20000}, {-1, 8192, 32767, 0}, {20000, 10000, 5000, -9}};
  const GLint i[4][4] = {{L::max(), 0, L::min(), L::max()}, {L::max() / 2, L::max(), 1, 1500000000}, {-1, L::max() / 4, L::max(), 0}, {1000000000, 500000000, 250000000, -7}};
  const GLfloat f[4][4] = {{1.0f, 0.0f, -0.5f, 1.0f}, {0.5f, 1.5f, 0.002f, 0.75f}, {0.25f, 0.3333f, 1.0f, 0.0f}, {0.8f, 0.6f, 0.4f, 0.2f}};
  const GLdouble d[4][4] = {{1.0, 0.0, -0.5, 1.0}, {0.5, 1.5, 0.002, 0.75}, {0.25, 0.3333, 1.0, 0.0}, {0.8, 0.6, 0.4, 0.2}};
  const GLubyte ub[4][4] = {{255, 0, 0, 255}, {128, 255, 1, 200}, {127, 64, 255, 0}, {200, 100, 50, 25}};
  const GLushort us[4][4] = {{65535, 0, 0, 65535}, {32768, 65535, 1, 40000}, {32767, 16384, 65535, 0}, {40000, 20000, 10000, 300}};
  const GLuint ui[4][4] = {{0xFFFFFFFFu, 0, 0, 0xFFFFFFFFu}, {0x80000000u, 0xFFFFFFFFu, 1, 3000000000u}, {0x7FFFFFFFu, 0x40000000u, 0xFFFFFFFFu, 0}, {3000000000u, 1500000000u, 750000000u, 77}};
  int k = 0;
  color_cell(p, k++, [&](int c) { glColor3b(b[c][0], b[c][1], b[c][2]); });
  color_cell(p, k++, [&](int c) { glColor3bv(b[c]); });
  color_cell(p, k++, [&](int c) { glColor4b(b[c][0], b[c][1], b[c][2], b[c][3]); });
  color_cell(p, k++, [&](int c) { glColor4bv(b[c]); });
  color_cell(p, k++, [&](int c) { glColor3s(s[c][0], s[c][1], s[c][2]); });
  color_cell(p, k++, [&](int c) { glColor3sv(s[c]); });
  color_cell(p, k++, [&](int c) { glColor4s(s[c][0], s[c][1], s[c][2], s[c][3]); });
  color_cell(p, k++, [&](int c) { glColor4sv(s[c]); });
  color_cell(p, k++, [&](int c) { glColor3i(i[c][0], i[c][1], i[c][2]); });
  color_cell(p, k++, [&](int c) { glColor3iv(i[c]); });
  color_cell(p, k++, [&](int c) { glColor4i(i[c][0], i[c][1], i[c][2], i[c][3]); });
  color_cell(p, k++, [&](int c) { glColor4iv(i[c]); });
  color_cell(p, k++, [&](int c) { glColor3f(f[c][0], f[c][1], f[c][2]); });
  color_cell(p, k++, [&](int c) { glColor3fv(f[c]); });
  color_cell(p, k++, [&](int c) { glColor4f(f[c][0], f[c][1], f[c][2], f[c][3]); });
  color_cell(p, k++, [&](int c) { glColor4fv(f[c]); });
  color_cell(p, k++, [&](int c) { glColor3d(d[c][0], d[c][1], d[c][2]); });
  color_cell(p, k++, [&](int c) { glColor3dv(d[c]); });
  color_cell(p, k++, [&](int c) { glColor4d(d[c][0], d[c][1], d[c][2], d[c][3]); });
  color_cell(p, k++, [&](int c) { glColor4dv(d[c]); });
  color_cell(p, k++, [&](int c) { glColor3ub(ub[c][0], ub[c][1], ub[c][2]); });
  color_cell(p, k++, [&](int c) { glColor3ubv(ub[c]); });
  color_cell(p, k++, [&](int c) { glColor4ub(ub[c][0], ub[c][1], ub[c][2], ub[c][3]); });
  color_cell(p, k++, [&](int c) { glColor4ubv(ub[c]); });
  color_cell(p, k++, [&](int c) { glColor3us(us[c][0], us[c][1], us[c][2]); });
  color_cell(p, k++, [&](int c) { glColor3usv(us[c]); });
  color_cell(p, k++, [&](int c) { glColor4us(us[c][0], us[c][1], us[c][2], us[c][3]); });
  color_cell(p, k++, [&](int c) { glColor4usv(us[c]); });
  color_cell(p, k++, [&](int c) { glColor3ui(ui[c][0], ui[c][1], ui[c][2]); });
  color_cell(p, k++, [&](int c) { glColor3uiv(ui[c]); });
  color_cell(p, k++, [&](int c) { glColor4ui(ui[c][0], ui[c][1], ui[c][2], ui[c][3]); });
  color_cell(p, k++, [&](int c) { glColor4uiv(ui[c]); });
}

MGL_SCENE(color_flat_variants, "The colour variants again, flat-shaded: each quad shows its fourth corner's colour exactly") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glShadeModel(GL_FLAT);
  // Flat colour conversions are exact tests of each type's conversion to float and back.
  Rng rng(p.seed);
  for (int k = 0; k < 32; ++k) {
    cell(p, 8, 4, k % 8, k / 8, 0.06f);
    const std::uint32_t r = static_cast<std::uint32_t>(rng.next());
    const std::uint32_t g = static_cast<std::uint32_t>(rng.next()), bl = static_cast<std::uint32_t>(rng.next());
    const std::uint32_t a = static_cast<std::uint32_t>(rng.next());
    switch (k % 8) {
      case 0: glColor4b(static_cast<GLbyte>(r), static_cast<GLbyte>(g), static_cast<GLbyte>(bl), static_cast<GLbyte>(a)); break;
      case 1: glColor4s(static_cast<GLshort>(r), static_cast<GLshort>(g), static_cast<GLshort>(bl), static_cast<GLshort>(a)); break;
      case 2: glColor4i(static_cast<GLint>(r), static_cast<GLint>(g), static_cast<GLint>(bl), static_cast<GLint>(a)); break;
      case 3: glColor4f(static_cast<float>(r % 1000) / 999.0f, static_cast<float>(g % 1000) / 999.0f, static_cast<float>(bl % 1000) / 999.0f, static_cast<float>(a % 1000) / 999.0f); break;
      case 4: glColor4d((r % 1000) / 999.0, (g % 1000) / 999.0, (bl % 1000) / 999.0, (a % 1000) / 999.0); break;
      case 5: glColor4ub(static_cast<GLubyte>(r), static_cast<GLubyte>(g), static_cast<GLubyte>(bl), static_cast<GLubyte>(a)); break;
      case 6: glColor4us(static_cast<GLushort>(r), static_cast<GLushort>(g), static_cast<GLushort>(bl), static_cast<GLushort>(a)); break;
      default: glColor4ui(r, g, bl, a); break;
    }
    glRectf(0.0f, 0.0f, 1.0f, 1.0f);
  }
}

// --- Matrix values ----------------------------------------------------------------------

namespace {
// Each step of matrix_values applies one command and records the resulting matrix.
// Every step starts from a fixed matrix (kMatrixBase on the modelview stack, the
// identity on the projection stack) so that a difference points at one command, except
// the steps marked "(after the previous)".
struct MatrixStep {
  const char* what;  // as in matrix_steps.hpp, which the tests use to name a failing step
  GLenum stack;
  void (*apply)();
};

constexpr GLfloat kMatrixBase[16] = {0.8f, 0.6f, 0.0f, 0.0f, -0.6f, 0.8f, 0.0f, 0.0f,
                                     0.0f, 0.0f, 1.0f, 0.0f, 0.5f, -0.25f, -3.0f, 1.0f};

constexpr MatrixStep kMatrixSteps[] = {
    {"glRotatef(35, 1, 0.3, 0)", GL_MODELVIEW, [] { glRotatef(35.0f, 1.0f, 0.3f, 0.0f); }},
    {"glRotatef(30, 0, 0, 1)", GL_MODELVIEW, [] { glRotatef(30.0f, 0.0f, 0.0f, 1.0f); }},
    {"glRotated(-47.5, 0, 0, 2)", GL_MODELVIEW, [] { glRotated(-47.5, 0.0, 0.0, 2.0); }},
    {"glRotatef(60, 1, 1, 1)", GL_MODELVIEW, [] { glRotatef(60.0f, 1.0f, 1.0f, 1.0f); }},
    {"glRotatef(400, 0, 1, 0)", GL_MODELVIEW, [] { glRotatef(400.0f, 0.0f, 1.0f, 0.0f); }},
    {"glRotatef(90, 1, 0, 0)", GL_MODELVIEW, [] { glRotatef(90.0f, 1.0f, 0.0f, 0.0f); }},
    {"glRotatef(10, 0, 0, 0) (zero axis)", GL_MODELVIEW, [] { glRotatef(10.0f, 0.0f, 0.0f, 0.0f); }},
    {"glTranslatef(0.3, -1.7, 2.5)", GL_MODELVIEW, [] { glTranslatef(0.3f, -1.7f, 2.5f); }},
    {"glTranslated(1e-3, 7.25, -0.1)", GL_MODELVIEW, [] { glTranslated(1e-3, 7.25, -0.1); }},
    {"glScalef(1.3, 0.6, -1)", GL_MODELVIEW, [] { glScalef(1.3f, 0.6f, -1.0f); }},
    {"glScaled(0.1, 3, 0.7)", GL_MODELVIEW, [] { glScaled(0.1, 3.0, 0.7); }},
    {"glLoadIdentity() (after the previous)", GL_MODELVIEW, [] { glLoadIdentity(); }},
    {"glFrustum(-1, 1, -1, 1, 1.5, 20)", GL_PROJECTION, [] { glFrustum(-1, 1, -1, 1, 1.5, 20); }},
    {"glFrustum(-0.2, 1.4, -1.1, 0.6, 1, 8)", GL_PROJECTION,
     [] { glFrustum(-0.2, 1.4, -1.1, 0.6, 1.0, 8.0); }},
    {"glFrustum(-0.05, 0.05, -0.05, 0.05, 1, 100)", GL_PROJECTION,
     [] { glFrustum(-0.05, 0.05, -0.05, 0.05, 1.0, 100.0); }},
    {"glOrtho(-0.5, 2.5, -0.3, 1.2, -2, 2)", GL_PROJECTION,
     [] { glOrtho(-0.5, 2.5, -0.3, 1.2, -2.0, 2.0); }},
    {"glOrtho(0, 333, 0, 199, -1, 1)", GL_PROJECTION,
     [] { glOrtho(0.0, 333.0, 0.0, 199.0, -1.0, 1.0); }},
    {"glOrtho(1, -1, -1, 1, 0.1, 0.6)", GL_PROJECTION, [] { glOrtho(1, -1, -1, 1, 0.1, 0.6); }},
    {"glFrustum(-0.3, 0.7, -0.4, 0.45, 0.7, 9) (after the previous)", GL_PROJECTION,
     [] { glFrustum(-0.3, 0.7, -0.4, 0.45, 0.7, 9.0); }},
    {"glRotatef(20, 1e-5, 0, 0) (tiny x axis)", GL_MODELVIEW, [] { glRotatef(20.0f, 1e-5f, 0.0f, 0.0f); }},
    {"glRotatef(20, 1e-5, 1e-5, 0) (tiny oblique axis)", GL_MODELVIEW, [] { glRotatef(20.0f, 1e-5f, 1e-5f, 0.0f); }},
    {"glRotatef(-70, 0, -2, 0)", GL_MODELVIEW, [] { glRotatef(-70.0f, 0.0f, -2.0f, 0.0f); }},
    {"glLoadMatrixd(...)", GL_MODELVIEW,
     [] {
       const GLdouble m[16] = {1.2, 0.1, 0, 0, -0.3, 1.2, 0, 0, 0.1, -0.05, -1.1, -1, 0.7, 0.2, -0.4, 1};
       glLoadMatrixd(m);
     }},
    {"glMultMatrixf(...)", GL_MODELVIEW,
     [] {
       const GLfloat m[16] = {1, 0.2f, 0, 0, 0.35f, 1, 0, 0, 0, 0, 1, 0, 0.5f, 0.25f, 0.125f, 1};
       glMultMatrixf(m);
     }},
    {"glMultTransposeMatrixd(...)", GL_MODELVIEW,
     [] {
       const GLdouble m[16] = {0.8, -0.6, 0, 0.1, 0.6, 0.8, 0, -0.1, 0, 0, 1, 0, 0, 0, 0, 1};
       glMultTransposeMatrixd(m);
     }},
    {"glLoadTransposeMatrixf(...)", GL_MODELVIEW,
     [] {
       const GLfloat m[16] = {1, 0, 0, 0.3f, 0, 1, 0, 0, 0, 0, 1, -2.5f, 0, 0, 0.1f, 1};
       glLoadTransposeMatrixf(m);
     }},
    {"glPushMatrix(); glRotatef(33, 0.2, 0.4, 0.9); glPopMatrix() (after the previous)", GL_MODELVIEW,
     [] {
       glPushMatrix();
       glRotatef(33.0f, 0.2f, 0.4f, 0.9f);
       glPopMatrix();
     }},
};

constexpr bool step_names_match() {
  if (std::size(kMatrixSteps) != std::size(mgl::scenes::kMatrixStepNames)) return false;
  for (std::size_t i = 0; i < std::size(kMatrixSteps); ++i)
    if (std::string_view(kMatrixSteps[i].what) != mgl::scenes::kMatrixStepNames[i]) return false;
  return true;
}
static_assert(step_names_match(), "matrix_steps.hpp must name the steps of kMatrixSteps in order");
}  // namespace

MGL_SCENE(matrix_values, "Every matrix command, the resulting matrix recorded after each (compared exactly)") {
  clear_to(0.0f, 0.0f, 0.0f);
  for (const MatrixStep& s : kMatrixSteps) {
    glMatrixMode(s.stack);
    if (!std::string_view(s.what).ends_with("(after the previous)")) {
      if (s.stack == GL_MODELVIEW) glLoadMatrixf(kMatrixBase); else glLoadIdentity();
    }
    s.apply();
    record_matrix(p, s.stack == GL_PROJECTION ? GL_PROJECTION_MATRIX : GL_MODELVIEW_MATRIX);
  }
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1.0f, 1.0f, 1.0f);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
}

// --- Batching ---------------------------------------------------------------------------

namespace {
// Two smooth quads in separate glBegin/glEnd pairs: one inside the view volume, one
// reaching past the right edge (clipped). `state_change` puts a state command between
// the pairs, which ends Mesa's batch.
void two_quads(bool state_change) {
  clear_to(0.0f, 0.0f, 0.0f);
  const float c[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
  auto quad = [&](float cx, float cy, float r) {
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; ++k) {
      glColor3fv(c[k]);
      glVertex2f(cx + r * std::cos(0.9f + 1.5707963f * static_cast<float>(k)),
                 cy + r * std::sin(0.9f + 1.5707963f * static_cast<float>(k)));
    }
    glEnd();
  };
  quad(-0.4f, 0.0f, 0.5f);
  if (state_change) glLineWidth(2.0f);
  quad(0.9f, 0.0f, 0.5f);
}
}  // namespace

MGL_SCENE(quads_merged_batches, "Two glBegin/glEnd quad pairs, the second clipped, nothing between them (Mesa draws them as one batch)") {
  two_quads(false);
}

MGL_SCENE(quads_separate_batches, "The same two quads with a state change between the pairs (two batches)") { two_quads(true); }

MGL_SCENE(clear_scissored_first, "Scissored clears as the first command after glFinish, then shapes beyond them") {
  // After glFinish the back end starts empty, so each clear below is the first command
  // of the tiles it reaches, and the shapes are the first of the tiles it does not.
  clear_to(0.0f, 0.0f, 0.0f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  const int w = p.width, h = p.height;
  const int boxes[3][4] = {{0, 0, w * 2 / 5, h}, {w / 3, h / 4, w / 3, h / 2}, {w * 3 / 4, 0, w - w * 3 / 4, h / 3}};
  for (int k = 0; k < 3; ++k) {
    glFinish();
    glEnable(GL_SCISSOR_TEST);
    glScissor(boxes[k][0], boxes[k][1], boxes[k][2], boxes[k][3]);
    glClearColor(0.2f * static_cast<float>(k + 1), 0.4f, 0.6f, 1.0f);
    glClearDepth(0.5 + 0.2 * k);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glColor3f(1.0f, 0.5f * static_cast<float>(k), 0.0f);
    const float x = -0.9f + 0.6f * static_cast<float>(k);
    glRectf(x, -0.8f + 0.2f * static_cast<float>(k), x + 1.1f, 0.8f);
  }
  glDisable(GL_DEPTH_TEST);
  glClearDepth(1.0);
}
