// Coverage scenes: batches of about 100 aliased triangles, drawn in window coordinates
// (a pixel-unit glOrtho), no depth. The white-on-black ones show which pixels are
// covered; the "own_" ones give every triangle its own flat colour, so the image also
// shows which triangle owns each pixel along shared edges (the fill rule's tie breaks).
// Each scene takes its triangles from p.seed and scales them to p.width x p.height.
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

struct V2 {
  float x, y;
};

void white_setup(const mgl::harness::SceneParams& p) {
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_FLAT);
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glColor3f(1.0f, 1.0f, 1.0f);
}

void vertex(V2 v) { glVertex2f(v.x, v.y); }

void triangle(V2 a, V2 b, V2 c) {
  vertex(a);
  vertex(b);
  vertex(c);
}

float fw(const mgl::harness::SceneParams& p) { return static_cast<float>(p.width); }
float fh(const mgl::harness::SceneParams& p) { return static_cast<float>(p.height); }

// A triangle of roughly `size` pixels around a random point inside the window.
void random_triangle(Rng& rng, const mgl::harness::SceneParams& p, float size) {
  const float cx = rng.range(0.0f, fw(p)), cy = rng.range(0.0f, fh(p));
  V2 v[3];
  for (V2& q : v) {
    q.x = std::clamp(cx + size * rng.range(-1.0f, 1.0f), 0.0f, fw(p));
    q.y = std::clamp(cy + size * rng.range(-1.0f, 1.0f), 0.0f, fh(p));
  }
  triangle(v[0], v[1], v[2]);
}

V2 random_point(Rng& rng, const mgl::harness::SceneParams& p) { return {rng.range(0.0f, fw(p)), rng.range(0.0f, fh(p))}; }

// The vertices of a jittered grid with cols x rows cells spanning the window; border
// vertices stay on the border so the mesh covers the window exactly.
std::vector<V2> jittered_grid(Rng& rng, const mgl::harness::SceneParams& p, int cols, int rows, float jitter,
                              float quantum) {
  std::vector<V2> g(static_cast<std::size_t>((cols + 1) * (rows + 1)));
  const float cw = fw(p) / static_cast<float>(cols), ch = fh(p) / static_cast<float>(rows);
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) {
      float x = static_cast<float>(i) * cw, y = static_cast<float>(j) * ch;
      if (i > 0 && i < cols) x += jitter * cw * rng.range(-1.0f, 1.0f);
      if (j > 0 && j < rows) y += jitter * ch * rng.range(-1.0f, 1.0f);
      if (quantum > 0.0f) {
        x = std::round(x / quantum) * quantum;
        y = std::round(y / quantum) * quantum;
      }
      g[static_cast<std::size_t>(j * (cols + 1) + i)] = {x, y};
    }
  return g;
}

// Draws the grid as two triangles per cell, the diagonal chosen at random; with
// `ids`, each triangle in its own colour.
void draw_grid(Rng& rng, const std::vector<V2>& g, int cols, int rows, bool ids) {
  auto at = [&](int i, int j) { return g[static_cast<std::size_t>(j * (cols + 1) + i)]; };
  unsigned id = 0;
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const V2 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      const bool flip = rng.below(2) != 0;
      if (ids) id_color(id++);
      if (flip) triangle(a, b, c); else triangle(a, b, d);
      if (ids) id_color(id++);
      if (flip) triangle(a, c, d); else triangle(b, c, d);
    }
  glEnd();
}

// Fans around random centres, the spokes at increasing angles covering a full turn.
void draw_fans(Rng& rng, const mgl::harness::SceneParams& p, bool ids) {
  unsigned id = 0;
  const float r_max = 0.3f * std::min(fw(p), fh(p));
  for (int f = 0; f < 8; ++f) {
    const V2 c = random_point(rng, p);
    const int spokes = 12 + (f % 2);  // 100 triangles in all
    const float r = rng.range(0.2f, 1.0f) * r_max;
    glBegin(GL_TRIANGLE_FAN);
    if (ids) id_color(id++);
    vertex(c);
    const float a0 = rng.range(0.0f, 6.2831853f);
    for (int s = 0; s <= spokes; ++s) {
      const float a = a0 + 6.2831853f * static_cast<float>(s % spokes) / static_cast<float>(spokes);
      const float rr = r * (s % spokes == 0 ? 1.0f : rng.range(0.5f, 1.0f));
      // The first vertex of the fan carries no colour of its own; every later one
      // completes a triangle and, under flat shading, gives it its colour.
      if (ids) id_color(id++);
      vertex({c.x + rr * std::cos(a), c.y + rr * std::sin(a)});
    }
    glEnd();
  }
}

}  // namespace

MGL_SCENE(cov_random, "100 white triangles, sizes from half a pixel to the whole window") {
  white_setup(p);
  Rng rng(p.seed);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 100; ++i) random_triangle(rng, p, rng.log_range(0.5f, 0.6f * std::max(fw(p), fh(p))));
  glEnd();
}

MGL_SCENE(cov_tiny, "100 sub-pixel and pixel-sized white triangles") {
  white_setup(p);
  Rng rng(p.seed);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 100; ++i) random_triangle(rng, p, rng.log_range(0.02f, 1.5f));
  glEnd();
}

MGL_SCENE(cov_sliver, "100 long white slivers, 0.01 to 1.5 pixels wide") {
  white_setup(p);
  Rng rng(p.seed);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 100; ++i) {
    const V2 a = random_point(rng, p), b = random_point(rng, p);
    const float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
    if (len < 1.0f) continue;
    const float t = rng.uniform(), width = rng.log_range(0.01f, 1.5f);
    const V2 c = {a.x + t * dx - dy / len * width, a.y + t * dy + dx / len * width};
    triangle(a, b, c);
  }
  glEnd();
}

MGL_SCENE(cov_near_degenerate, "100 nearly collinear, collinear and repeated-vertex white triangles") {
  white_setup(p);
  Rng rng(p.seed);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 100; ++i) {
    const V2 a = random_point(rng, p), b = random_point(rng, p);
    const float dx = b.x - a.x, dy = b.y - a.y, len = std::max(1e-3f, std::sqrt(dx * dx + dy * dy));
    const float t = rng.range(-0.5f, 1.5f);
    switch (i % 5) {
      case 0: triangle(a, b, {a.x + t * dx, a.y + t * dy}); break;  // collinear
      case 1: triangle(a, a, b); break;                              // repeated vertex
      case 2: {                                                      // within 1/512 pixel: snaps together
        const V2 a2 = {a.x + rng.range(-1.0f, 1.0f) / 1024.0f, a.y + rng.range(-1.0f, 1.0f) / 1024.0f};
        triangle(a, b, a2);
        break;
      }
      default: {  // off the line by 1e-5 to 0.02 pixels
        const float off = rng.log_range(1e-5f, 0.02f);
        triangle(a, b, {a.x + t * dx - dy / len * off, a.y + t * dy + dx / len * off});
      }
    }
  }
  glEnd();
}

MGL_SCENE(cov_grid_mesh, "A jittered 7x7 mesh of 98 white triangles sharing edges: no gaps") {
  white_setup(p);
  Rng rng(p.seed);
  const auto g = jittered_grid(rng, p, 7, 7, 0.4f, 0.0f);
  draw_grid(rng, g, 7, 7, false);
}

MGL_SCENE(cov_fans, "Eight white triangle fans of 12 or 13 spokes (100 triangles) around random centres") {
  white_setup(p);
  Rng rng(p.seed);
  draw_fans(rng, p, false);
}

MGL_SCENE(cov_aligned, "100 white triangles with vertices on pixel centres and corners (fill-rule ties)") {
  white_setup(p);
  Rng rng(p.seed);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 100; ++i) {
    const float size = rng.log_range(1.0f, 0.3f * std::max(fw(p), fh(p)));
    const float cx = std::round(rng.range(0.0f, fw(p))), cy = std::round(rng.range(0.0f, fh(p)));
    V2 v[3];
    for (V2& q : v) {
      q.x = std::clamp(std::round(2.0f * (cx + size * rng.range(-1.0f, 1.0f))) * 0.5f, 0.0f, fw(p));
      q.y = std::clamp(std::round(2.0f * (cy + size * rng.range(-1.0f, 1.0f))) * 0.5f, 0.0f, fh(p));
    }
    triangle(v[0], v[1], v[2]);
  }
  glEnd();
}

MGL_SCENE(cov_crossing, "100 white triangles reaching past the window edges (clipped)") {
  white_setup(p);
  Rng rng(p.seed);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 100; ++i) {
    V2 v[3];
    const float size = rng.log_range(2.0f, 0.5f * std::max(fw(p), fh(p)));
    // A centre near one of the four borders.
    const int side = rng.below(4);
    float cx = rng.range(0.0f, fw(p)), cy = rng.range(0.0f, fh(p));
    if (side == 0) cx = rng.range(-0.1f, 0.1f) * fw(p);
    if (side == 1) cx = rng.range(0.9f, 1.1f) * fw(p);
    if (side == 2) cy = rng.range(-0.1f, 0.1f) * fh(p);
    if (side == 3) cy = rng.range(0.9f, 1.1f) * fh(p);
    for (V2& q : v) q = {cx + size * rng.range(-1.0f, 1.0f), cy + size * rng.range(-1.0f, 1.0f)};
    triangle(v[0], v[1], v[2]);
  }
  glEnd();
}

MGL_SCENE(cov_ndc_random, "100 white triangles given directly in clip coordinates (identity matrices)") {
  glDisable(GL_DEPTH_TEST);
  clear_to(0.0f, 0.0f, 0.0f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1.0f, 1.0f, 1.0f);
  Rng rng(p.seed);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 100; ++i) {
    const float size = rng.log_range(0.005f, 0.8f);
    const float cx = rng.range(-1.0f, 1.0f), cy = rng.range(-1.0f, 1.0f);
    for (int k = 0; k < 3; ++k)
      glVertex2f(std::clamp(cx + size * rng.range(-1.0f, 1.0f), -1.0f, 1.0f),
                 std::clamp(cy + size * rng.range(-1.0f, 1.0f), -1.0f, 1.0f));
  }
  glEnd();
}

MGL_SCENE(own_grid_mesh, "A jittered 7x7 mesh, each of its 98 triangles in its own flat colour") {
  white_setup(p);
  Rng rng(p.seed);
  const auto g = jittered_grid(rng, p, 7, 7, 0.4f, 0.0f);
  draw_grid(rng, g, 7, 7, true);
}

MGL_SCENE(own_aligned_mesh, "A 10x5 mesh on the half-pixel grid, each triangle its own colour (ties)") {
  white_setup(p);
  Rng rng(p.seed);
  const auto g = jittered_grid(rng, p, 10, 5, 0.45f, 0.5f);
  draw_grid(rng, g, 10, 5, true);
}

MGL_SCENE(own_snapped_mesh, "A 7x7 mesh on the 1/256-pixel snap grid, each triangle its own colour") {
  white_setup(p);
  Rng rng(p.seed);
  const auto g = jittered_grid(rng, p, 7, 7, 0.45f, 1.0f / 256.0f);
  draw_grid(rng, g, 7, 7, true);
}

MGL_SCENE(own_fans, "Eight triangle fans, each triangle in its own flat colour") {
  white_setup(p);
  Rng rng(p.seed);
  draw_fans(rng, p, true);
}

// Enough triangles to fill the back end's bins several times over (src/backend): the
// later sets of bins are binned while the worker threads draw the earlier ones, and
// every tile must still see its triangles in order. Overlapping, no depth test, each
// triangle in its own flat colour: any reordering changes pixels.
MGL_SCENE(own_many, "30,000 overlapping triangles of 1 to 24 pixels, each in its own flat colour, one glBegin/glEnd") {
  white_setup(p);
  Rng rng(p.seed);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 30000; ++i) {
    glColor3f(rng.range(0.0f, 1.0f), rng.range(0.0f, 1.0f), rng.range(0.0f, 1.0f));
    random_triangle(rng, p, rng.log_range(1.0f, 24.0f));
  }
  glEnd();
}
