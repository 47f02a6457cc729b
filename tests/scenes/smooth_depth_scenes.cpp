// Smooth-shaded, depth-tested scenes for the interpolation agreement tests: random
// coloured triangles at random depths, and a perspective-projected height-field mesh.
// Colours and depths are interpolated, so these measure +-1 agreement rather than
// exact equality.
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <cmath>

MGL_SCENE(random_smooth_depth, "60 random smooth-coloured triangles at random depths, depth-tested") {
  clear_to(0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  Rng rng(p.seed);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 60; ++i) {
    const float cx = rng.range(-1.0f, 1.0f), cy = rng.range(-1.0f, 1.0f), size = rng.log_range(0.05f, 1.2f);
    for (int v = 0; v < 3; ++v) {
      glColor3f(rng.uniform(), rng.uniform(), rng.uniform());
      glVertex3f(cx + size * rng.range(-1.0f, 1.0f), cy + size * rng.range(-1.0f, 1.0f), rng.range(-0.95f, 0.95f));
    }
  }
  glEnd();
}

MGL_SCENE(perspective_mesh, "A wavy height-field mesh in perspective, smooth colours, depth-tested") {
  clear_to(0.02f, 0.02f, 0.05f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = static_cast<double>(p.width) / p.height;
  glFrustum(-0.6 * aspect, 0.6 * aspect, -0.6, 0.6, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -0.8f, -5.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(static_cast<float>(p.seed % 360) * 7.0f, 0.0f, 1.0f, 0.0f);
  constexpr int n = 24;
  auto height = [&](float x, float z) {
    return 0.35f * std::sin(2.1f * x + 0.3f * static_cast<float>(p.seed)) * std::cos(1.7f * z) + 0.1f * std::sin(5.0f * x * z);
  };
  for (int j = 0; j < n; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= n; ++i) {
      for (int dj = 1; dj >= 0; --dj) {
        const float x = -3.0f + 6.0f * static_cast<float>(i) / n, z = -3.0f + 6.0f * static_cast<float>(j + dj) / n;
        const float y = height(x, z);
        hue_color(0.5f + 0.4f * y + 0.05f * x, 1.0f);
        glVertex3f(x, y, z);
      }
    }
    glEnd();
  }
}

MGL_SCENE(perspective_tunnel, "Looking down a smooth-coloured tunnel whose far end is clipped by the far plane") {
  clear_to(0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = static_cast<double>(p.width) / p.height;
  glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 0.5, 40.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(static_cast<float>(p.seed % 90), 0.0f, 0.0f, 1.0f);
  glTranslatef(0.15f, -0.1f, 0.0f);
  constexpr int sides = 16, rings = 24;
  for (int s = 0; s < sides; ++s) {
    glBegin(GL_QUAD_STRIP);
    for (int r = 0; r <= rings; ++r) {
      for (int ds = 0; ds <= 1; ++ds) {
        const float a = 6.2831853f * static_cast<float>(s + ds) / sides;
        const float z = -0.2f - 2.0f * static_cast<float>(r);
        glColor3f(0.5f + 0.5f * std::cos(a + 0.2f * static_cast<float>(r)), 0.5f + 0.5f * std::sin(0.3f * static_cast<float>(r)),
                  0.5f + 0.5f * std::sin(a));
        glVertex3f(std::cos(a), std::sin(a), z);
      }
    }
    glEnd();
  }
}

MGL_SCENE(depth_single_slope, "One flat-coloured triangle whose depth rises steeply across it") {
  clear_to(0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor3f(0.6f, 0.6f, 0.6f);
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.9f, -0.9f, -0.9f);
  glVertex3f(0.9f, -0.8f, 0.9f);
  glVertex3f(-0.7f, 0.9f, 0.1f);
  glEnd();
}

// The sizes the specialized walks choose between (raster/span_kernel.inl): boxes of a
// few pixels (walk_small), of tens (walk, edges in 32-bit lanes), wide and tall slivers
// (short last spans moved left, boxes narrower than a span), and a few triangles reaching
// far outside the viewport, whose clipped boxes need the 64-bit edge test.
MGL_SCENE(triangle_box_sizes, "2000 smooth depth-tested triangles from 1 to 60 pixels, slivers, and huge ones") {
  clear_to(0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  pixel_projection(p.width, p.height);
  Rng rng(p.seed);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 2000; ++i) {
    const float cx = rng.range(0.0f, static_cast<float>(p.width)), cy = rng.range(0.0f, static_cast<float>(p.height));
    float sx = rng.log_range(0.7f, 60.0f), sy = rng.log_range(0.7f, 60.0f);
    if (i % 7 == 0) sx = rng.range(0.5f, 3.0f);  // tall slivers
    if (i % 11 == 0) sy = rng.range(0.5f, 3.0f);  // wide slivers
    for (int v = 0; v < 3; ++v) {
      glColor3f(rng.uniform(), rng.uniform(), rng.uniform());
      glVertex3f(cx + sx * rng.range(-0.5f, 0.5f), cy + sy * rng.range(-0.5f, 0.5f), rng.range(-0.95f, 0.95f));
    }
  }
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  for (int i = 0; i < 6; ++i) {
    for (int v = 0; v < 3; ++v) {
      // One corner inside, so that long edges cross the viewport.
      const float reach = v == 0 ? 0.5f : 40.0f;
      glColor3f(rng.uniform(), rng.uniform(), rng.uniform());
      glVertex3f(w * (0.5f + rng.range(-reach, reach)), h * (0.5f + rng.range(-reach, reach)),
                 rng.range(-0.95f, 0.95f));
    }
  }
  glEnd();
}
