#include "setup/setup.hpp"

#include "state/context.hpp"

#include <cmath>
#include <cstdint>

namespace mgl::setup {

namespace {

// llvmpipe snaps window positions to 1/256 pixel after moving the pixel centre to the
// integer grid, rounding to nearest-even (util_iround on x86).
constexpr int kSubpixelBits = 8;
constexpr std::int64_t kSubpixelOne = 1 << kSubpixelBits;

std::int64_t snap(float coord) {
  return static_cast<std::int64_t>(std::lrint((coord - 0.5f) * static_cast<float>(kSubpixelOne)));
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// Plane through three (x, y, value) points, as llvmpipe's setup computes it in float.
raster::Plane plane(const float px[3], const float py[3], float a0, float a1, float a2, float one_over_area) {
  const float dx01 = px[0] - px[1], dy01 = py[0] - py[1];
  const float dx20 = px[2] - px[0], dy20 = py[2] - py[0];
  const float da01 = a0 - a1, da20 = a2 - a0;
  raster::Plane p;
  p.dadx = (da01 * dy20 - dy01 * da20) * one_over_area;
  p.dady = (da20 * dx01 - dx20 * da01) * one_over_area;
  p.a0 = a0 - (p.dadx * px[0] + p.dady * py[0]);
  return p;
}

raster::Plane constant_plane(float a) { return raster::Plane{a, 0.0f, 0.0f}; }

}  // namespace

Setup::Setup(Context& ctx) : fb_(ctx.framebuffer) {
  state_.depth_test = ctx.enabled[GL_DEPTH_TEST];
  state_.depth_func = ctx.depth.func;
  state_.depth_write = ctx.depth.write_mask;
  state_.flat_shading = ctx.lighting.shade_model == GL_FLAT;

  clip_ = raster::Rect{0, 0, fb_.width(), fb_.height()};

  const ViewportState& vp = ctx.viewport;
  const float half_w = 0.5f * static_cast<float>(vp.width);
  const float half_h = 0.5f * static_cast<float>(vp.height);
  const float n = static_cast<float>(vp.depth_near), f = static_cast<float>(vp.depth_far);
  const float half_d = (f - n) * 0.5f;
  scale_[0] = half_w;
  translate_[0] = half_w + static_cast<float>(vp.x);
  scale_[1] = -half_h;
  translate_[1] = static_cast<float>(fb_.height()) - (half_h + static_cast<float>(vp.y));
  scale_[2] = half_d;
  translate_[2] = n + half_d;

  const PolygonState& poly = ctx.polygon;
  if (ctx.enabled[GL_CULL_FACE]) {
    cull_front_ = poly.cull_face == GL_FRONT || poly.cull_face == GL_FRONT_AND_BACK;
    cull_back_ = poly.cull_face == GL_BACK || poly.cull_face == GL_FRONT_AND_BACK;
  }
  front_is_ccw_ = poly.front_face == GL_CCW;
  front_mode_ = poly.front_mode;
  back_mode_ = poly.back_mode;
}

WindowVertex Setup::to_window(const ClipVertex& v) const {
  // Multiply by the reciprocal, as Mesa's draw module does.
  const float oow = 1.0f / v.position.w;
  WindowVertex w;
  w.x = v.position.x * oow * scale_[0] + translate_[0];
  w.y_down = v.position.y * oow * scale_[1] + translate_[1];
  w.z = v.position.z * oow * scale_[2] + translate_[2];
  w.oow = oow;
  w.varying = v.varying;
  return w;
}

void Setup::triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2,
                     const bool edge[3]) {
  const WindowVertex* v[3] = {&v0, &v1, &v2};
  // Facing from the signed area in GL's y-up window space (GL 1.5 § 3.5.1, eq. 3.6);
  // y_down flips the sign.
  const double area = -((static_cast<double>(v1.x) - v0.x) * (static_cast<double>(v2.y_down) - v0.y_down) -
                        (static_cast<double>(v2.x) - v0.x) * (static_cast<double>(v1.y_down) - v0.y_down));
  const bool ccw = area > 0.0;
  const bool front = ccw == front_is_ccw_;
  if (front ? cull_front_ : cull_back_) return;

  const GLenum mode = front ? front_mode_ : back_mode_;
  if (mode == GL_FILL) {
    fill_triangle(v);
  } else if (mode == GL_LINE) {
    for (int i = 0; i < 3; ++i)
      if (edge[i]) line(*v[i], *v[(i + 1) % 3]);
  } else {
    for (int i = 0; i < 3; ++i)
      if (edge[i]) point(*v[i]);
  }
}

void Setup::fill_triangle(const WindowVertex* v[3]) {
  const std::int64_t height_fixed = static_cast<std::int64_t>(fb_.height() - 1) * kSubpixelOne;
  std::int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    // Outside this range the products below could overflow; clipping keeps real
    // primitives far inside it, so only degenerate input is dropped here.
    if (!(std::fabs(v[i]->x) < 1.0e6f) || !(std::fabs(v[i]->y_down) < 1.0e6f)) return;
    X[i] = snap(v[i]->x);
    Y[i] = height_fixed - snap(v[i]->y_down);
  }
  const std::int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area == 0) return;

  // Edges are walked counter-clockwise so that the inside is where E >= 0.
  int order[3] = {0, 1, 2};
  if (area < 0) std::swap(order[1], order[2]);

  raster::Triangle tri;
  std::int64_t min_x = X[0], max_x = X[0], min_y = Y[0], max_y = Y[0];
  for (int i = 0; i < 3; ++i) {
    const int a = order[i], b = order[(i + 1) % 3];
    const std::int64_t ex = X[b] - X[a], ey = Y[b] - Y[a];
    raster::EdgeFunction& e = tri.edge[i];
    e.dx = -ey * kSubpixelOne;
    e.dy = ex * kSubpixelOne;
    e.c = ey * X[a] - ex * Y[a];
    // Fill rule: centres exactly on a left edge, or on a bottom edge (the triangle
    // above it), belong to the triangle; on right and top edges they do not.
    const bool inclusive = ey < 0 || (ey == 0 && ex > 0);
    if (!inclusive) e.c -= 1;
    min_x = std::min(min_x, X[i]);
    max_x = std::max(max_x, X[i]);
    min_y = std::min(min_y, Y[i]);
    max_y = std::max(max_y, Y[i]);
  }
  tri.bounds.x0 = static_cast<int>(-floor_div(-min_x, kSubpixelOne));
  tri.bounds.x1 = static_cast<int>(floor_div(max_x, kSubpixelOne) + 1);
  tri.bounds.y0 = static_cast<int>(-floor_div(-min_y, kSubpixelOne));
  tri.bounds.y1 = static_cast<int>(floor_div(max_y, kSubpixelOne) + 1);

  // Interpolation planes, in float on unsnapped positions as llvmpipe computes them.
  float px[3], py[3];
  for (int i = 0; i < 3; ++i) {
    px[i] = v[i]->x - 0.5f;
    py[i] = v[i]->y_down - 0.5f;
  }
  const float det = (px[0] - px[1]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[0] - py[1]);
  const float ooa = 1.0f / det;
  raster::Interpolants& in = tri.interp;
  in.z = plane(px, py, v[0]->z, v[1]->z, v[2]->z, ooa);
  if (state_.flat_shading) {
    const WindowVertex& pv = *v[0];
    in.oow = constant_plane(1.0f);
    for (int k = 0; k < kVaryingCount; ++k) in.varying[k] = constant_plane(pv.varying[k]);
  } else {
    in.oow = plane(px, py, v[0]->oow, v[1]->oow, v[2]->oow, ooa);
    for (int k = 0; k < kVaryingCount; ++k)
      in.varying[k] = plane(px, py, v[0]->varying[k] * v[0]->oow, v[1]->varying[k] * v[1]->oow,
                            v[2]->varying[k] * v[2]->oow, ooa);
  }
  raster::draw_triangle(state_, tri, fb_, clip_);
}

void Setup::line(const WindowVertex& v0, const WindowVertex& v1) {
  raster::LineSegment seg;
  const float h = static_cast<float>(fb_.height());
  seg.x0 = v0.x;
  seg.y0 = h - v0.y_down;
  seg.x1 = v1.x;
  seg.y1 = h - v1.y_down;
  seg.z0 = v0.z;
  seg.z1 = v1.z;
  if (state_.flat_shading) {
    seg.oow0 = seg.oow1 = 1.0f;
    seg.v0 = seg.v1 = v0.varying;
  } else {
    seg.oow0 = v0.oow;
    seg.oow1 = v1.oow;
    for (int k = 0; k < kVaryingCount; ++k) {
      seg.v0[k] = v0.varying[k] * v0.oow;
      seg.v1[k] = v1.varying[k] * v1.oow;
    }
  }
  raster::draw_line(state_, seg, fb_, clip_);
}

void Setup::point(const WindowVertex& v) {
  raster::Point p;
  p.x = v.x;
  p.y = static_cast<float>(fb_.height()) - v.y_down;
  p.z = v.z;
  p.varying = v.varying;
  raster::draw_point(state_, p, fb_, clip_);
}

}  // namespace mgl::setup
