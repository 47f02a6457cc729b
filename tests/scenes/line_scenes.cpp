// Line and point batches: aliased GL_LINES and GL_POINTS of every awkward kind in
// window coordinates (a pixel-unit glOrtho), each primitive in its own flat colour so
// that the image shows which one owns every pixel. Each scene takes its primitives
// from p.seed and scales them to p.width x p.height.
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

namespace {

constexpr int kLinesPerBatch = 250;

void setup(const mgl::harness::SceneParams& p) {
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_FLAT);
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
}

// A point anywhere in the window, sometimes on a pixel centre or a pixel corner.
void endpoint(Rng& rng, const mgl::harness::SceneParams& p, float& x, float& y) {
  x = rng.range(0.0f, static_cast<float>(p.width));
  y = rng.range(0.0f, static_cast<float>(p.height));
  switch (rng.below(4)) {
    case 0: x = std::floor(x) + 0.5f, y = std::floor(y) + 0.5f; break;  // pixel centre
    case 1: x = std::floor(x), y = std::floor(y); break;                  // pixel corner
    default: break;
  }
}

// kind: 0 any direction, 1 horizontal, 2 vertical, 3 diagonal (45 degrees),
// 4 sub-pixel, 5 a mix of all.
void random_lines(const mgl::harness::SceneParams& p, int kind) {
  setup(p);
  Rng rng(p.seed);
  glBegin(GL_LINES);
  for (int i = 0; i < kLinesPerBatch; ++i) {
    const int k = kind == 5 ? rng.below(5) : kind;
    float x0, y0, x1, y1;
    endpoint(rng, p, x0, y0);
    const float len = rng.log_range(0.3f, 0.6f * static_cast<float>(p.width));
    switch (k) {
      case 1: x1 = x0 + (rng.below(2) ? len : -len), y1 = y0; break;
      case 2: x1 = x0, y1 = y0 + (rng.below(2) ? len : -len); break;
      case 3: {
        const float sx = rng.below(2) ? 1.0f : -1.0f, sy = rng.below(2) ? 1.0f : -1.0f;
        x1 = x0 + sx * len, y1 = y0 + sy * len;
        break;
      }
      case 4: x1 = x0 + rng.range(-0.9f, 0.9f), y1 = y0 + rng.range(-0.9f, 0.9f); break;
      default: endpoint(rng, p, x1, y1); break;
    }
    id_color(static_cast<unsigned>(i));
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
  }
  glEnd();
}

}  // namespace

MGL_SCENE(lines_random, "250 aliased lines, random ends (some on pixel centres or corners), one colour each") {
  random_lines(p, 0);
}
MGL_SCENE(lines_horizontal, "250 horizontal aliased lines") { random_lines(p, 1); }
MGL_SCENE(lines_vertical, "250 vertical aliased lines") { random_lines(p, 2); }
MGL_SCENE(lines_diagonal, "250 aliased lines at 45 degrees") { random_lines(p, 3); }
MGL_SCENE(lines_subpixel, "250 aliased lines shorter than a pixel") { random_lines(p, 4); }
MGL_SCENE(lines_mixed, "250 aliased lines of every kind") { random_lines(p, 5); }

// Lines with arbitrary float ends, none placed on a centre or a corner on purpose:
// 30 % shorter than 3 pixels, 10 % at exactly 45 degrees, the rest any length and
// direction. Ends half a snapping step off the grid, where llvmpipe's line setup rounds
// away from zero and its triangle setup to even, come from these, not from the
// hand-placed ends above.
MGL_SCENE(lines_float_ends, "2,000 aliased lines with arbitrary float ends, 30% shorter than 3 px, 10% at 45 degrees") {
  setup(p);
  Rng rng(p.seed);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  glBegin(GL_LINES);
  for (int i = 0; i < 2000; ++i) {
    const float x0 = rng.range(0.0f, w), y0 = rng.range(0.0f, h);
    float x1, y1;
    const int k = rng.below(10);
    if (k < 3) {  // shorter than 3 pixels
      const float len = rng.range(0.05f, 3.0f), a = rng.range(0.0f, 6.2831853f);
      x1 = x0 + len * std::cos(a), y1 = y0 + len * std::sin(a);
    } else if (k == 3) {  // 45 degrees
      const float len = rng.log_range(0.5f, 0.5f * w);
      x1 = x0 + (rng.below(2) ? len : -len), y1 = y0 + (rng.below(2) ? len : -len);
    } else {
      x1 = rng.range(0.0f, w), y1 = rng.range(0.0f, h);
    }
    id_color(static_cast<unsigned>(i));
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
  }
  glEnd();
}

// Two lines whose runs cross a pixel-centre line at an exact pixel edge, in window
// coordinates (exact through the projection at 512x512: its scales are powers of
// two). A corner of each quad snaps from exactly half a step (y_down 54.455078 - 0.5
// is 13812.5 / 256): llvmpipe rounds it away from zero and lights (149, 450) for the
// first and (450, 174), not (449, 174), for the second.
MGL_SCENE(lines_edge_ties, "Two aliased lines whose runs cross a pixel-centre line at an exact pixel edge") {
  setup(p);
  glBegin(GL_LINES);
  id_color(0);
  glVertex2f(148.316467f, 457.544922f);
  glVertex2f(174.428421f, 348.291077f);
  id_color(1);
  glVertex2f(468.497375f, 97.8285828f);
  glVertex2f(442.613403f, 205.117615f);
  glEnd();
}

MGL_SCENE(lines_wide_stippled, "Wide (1-10 px) and stippled line strips, one colour each") {
  setup(p);
  Rng rng(p.seed);
  for (int s = 0; s < 24; ++s) {
    glLineWidth(static_cast<float>(1 + rng.below(10)) + (rng.below(3) == 0 ? 0.5f : 0.0f));
    const bool stipple = rng.below(2) == 0;
    if (stipple) {
      glEnable(GL_LINE_STIPPLE);
      glLineStipple(1 + rng.below(4), static_cast<GLushort>(rng.below(65536)));
    }
    glBegin(rng.below(2) ? GL_LINE_STRIP : GL_LINES);
    id_color(static_cast<unsigned>(s));
    for (int v = 0; v < 6; ++v) {
      float x, y;
      endpoint(rng, p, x, y);
      glVertex2f(x, y);
    }
    glEnd();
    glDisable(GL_LINE_STIPPLE);
  }
  glLineWidth(1.0f);
}

MGL_SCENE(points_sized, "Points of sizes 1 to 20, on centres, corners and anywhere, one colour each") {
  setup(p);
  Rng rng(p.seed);
  for (int i = 0; i < 150; ++i) {
    glPointSize(1.0f + rng.range(0.0f, 19.0f));
    glBegin(GL_POINTS);
    id_color(static_cast<unsigned>(i));
    float x, y;
    endpoint(rng, p, x, y);
    glVertex2f(x, y);
    glEnd();
  }
  glPointSize(1.0f);
}

// Wide points whose centres lie near a viewport's edges, just inside and just outside:
// GL discards a point by its centre alone (§ 2.12), so a square that crosses the edge
// of the viewport is drawn whole, the part beyond it included; only the drawable and
// the scissor box bound it. Four viewports with margins between them: aliased points,
// smooth points, points under a scissor box that cuts the viewport, and the GL_POINT
// polygon mode of triangles whose corners lie near the edges.
MGL_SCENE(points_viewport_edges, "Wide points centred near the edges of smaller viewports, some of their pixels beyond them") {
  clear_to(0.0f, 0.0f, 0.0f);
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_FLAT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  Rng rng(p.seed);
  const int margin = p.width / 16, cell_w = p.width / 2, cell_h = p.height / 2;
  const int vw = cell_w - 2 * margin, vh = cell_h - 2 * margin;
  for (int k = 0; k < 4; ++k) {
    glViewport((k % 2) * cell_w + margin, (k / 2) * cell_h + margin, vw, vh);
    if (k == 1) glEnable(GL_POINT_SMOOTH);
    if (k == 2) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(cell_w + margin / 2, 0, vw / 2 + margin, cell_h - margin / 2);
    }
    if (k == 3) glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    // Centres within a few pixels of an edge, on either side; x and y in NDC.
    const auto near_edge = [&](float& x, float& y) {
      const float along = rng.range(-1.1f, 1.1f), across = rng.range(-6.0f, 6.0f);
      switch (rng.below(4)) {
        case 0: x = -1.0f + 2.0f * across / static_cast<float>(vw), y = along; break;
        case 1: x = 1.0f + 2.0f * across / static_cast<float>(vw), y = along; break;
        case 2: x = along, y = -1.0f + 2.0f * across / static_cast<float>(vh); break;
        default: x = along, y = 1.0f + 2.0f * across / static_cast<float>(vh); break;
      }
    };
    for (int i = 0; i < 60; ++i) {
      glPointSize(1.0f + static_cast<float>(rng.below(12)));
      id_color(static_cast<unsigned>(k * 60 + i));
      float x, y;
      if (k == 3) {
        glBegin(GL_TRIANGLES);
        for (int v = 0; v < 3; ++v) {
          near_edge(x, y);
          glVertex2f(x, y);
        }
      } else {
        glBegin(GL_POINTS);
        near_edge(x, y);
        glVertex2f(x, y);
      }
      glEnd();
    }
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_POINT_SMOOTH);
  glPointSize(1.0f);
}
