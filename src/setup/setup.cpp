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
  // Multiply by the reciprocal, then scale and translate in one fused multiply-add, as
  // Mesa's draw module does on CPUs with FMA: vertices on pixel centres land on the
  // same side of the centre as Mesa's, which decides diamond-exit and fill-rule ties.
  const float oow = 1.0f / v.position.w;
  WindowVertex w;
  w.x = std::fma(v.position.x * oow, scale_[0], translate_[0]);
  w.y_down = std::fma(v.position.y * oow, scale_[1], translate_[1]);
  w.z = std::fma(v.position.z * oow, scale_[2], translate_[2]);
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

// The three setup routines below follow llvmpipe's (lp_setup_tri.c, lp_setup_line.c,
// lp_setup_point.c) step for step, in gallium's y-down window space with pixel centres
// on the integer grid, because agreement is decided by exactly these roundings. An edge
// there is a plane E = c - dcdx * X + dcdy * Y, positive inside, built from consecutive
// fixed-point corners; gl_edge() re-expresses it over GL's y-up rows.
namespace {

struct FixedCorner {
  std::int64_t x, y;  // 1/256 pixel, y down
};

raster::EdgeFunction gl_edge(const FixedCorner& a, const FixedCorner& b, int height) {
  const std::int64_t dcdx = a.y - b.y, dcdy = a.x - b.x;
  std::int64_t c = dcdx * a.x - dcdy * a.y;
  // The fill rule (GL's bottom-left convention in this flipped space): centres exactly
  // on left edges, and on horizontal edges with dcdy < 0, are inside.
  if (dcdx < 0 || (dcdx == 0 && dcdy < 0)) ++c;
  // At GL pixel (x, y) the y-down row is r = height - 1 - y; "E > 0" becomes "E - 1 >= 0".
  raster::EdgeFunction e;
  e.dx = -dcdx * kSubpixelOne;
  e.dy = -dcdy * kSubpixelOne;
  e.c = c + dcdy * kSubpixelOne * (height - 1) - 1;
  return e;
}

// Conservative pixel bounds of fixed-point corners, in GL rows.
raster::Rect gl_bounds(const FixedCorner* p, int n, int height) {
  std::int64_t min_x = p[0].x, max_x = p[0].x, min_y = p[0].y, max_y = p[0].y;
  for (int i = 1; i < n; ++i) {
    min_x = std::min(min_x, p[i].x), max_x = std::max(max_x, p[i].x);
    min_y = std::min(min_y, p[i].y), max_y = std::max(max_y, p[i].y);
  }
  const auto lo = [](std::int64_t v) { return floor_div(v, kSubpixelOne); };
  const auto hi = [](std::int64_t v) { return floor_div(v, kSubpixelOne) + 2; };
  raster::Rect r;
  r.x0 = static_cast<int>(std::max<std::int64_t>(lo(min_x), -1));
  r.x1 = static_cast<int>(std::min<std::int64_t>(hi(max_x), 1 << 30));
  const std::int64_t r0 = lo(min_y), r1 = hi(max_y);  // y-down rows [r0, r1)
  r.y0 = static_cast<int>(std::max<std::int64_t>(height - r1, -1));
  r.y1 = static_cast<int>(std::min<std::int64_t>(height - r0, 1 << 30));
  return r;
}

// Outside this range fixed-point products could overflow; clipping keeps every real
// primitive far inside it, so only degenerate input is dropped.
bool snappable(float x, float y) { return std::fabs(x) < 1.0e6f && std::fabs(y) < 1.0e6f; }

}  // namespace

void Setup::fill_triangle(const WindowVertex* v[3]) {
  FixedCorner p[3];
  for (int i = 0; i < 3; ++i) {
    if (!snappable(v[i]->x, v[i]->y_down)) return;
    p[i] = {snap(v[i]->x), snap(v[i]->y_down)};
  }
  const std::int64_t area =
      (p[0].x - p[1].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[0].y - p[1].y);
  if (area == 0) return;
  if (area < 0) std::swap(p[1], p[2]);  // walk the edges in llvmpipe's "ccw" order

  const int height = fb_.height();
  raster::EdgePrimitive prim;
  prim.edge_count = 3;
  for (int i = 0; i < 3; ++i) prim.edge[i] = gl_edge(p[i], p[(i + 1) % 3], height);
  prim.bounds = gl_bounds(p, 3, height);

  // Interpolation planes, in float on unsnapped positions as llvmpipe computes them.
  float px[3], py[3];
  for (int i = 0; i < 3; ++i) {
    px[i] = v[i]->x - 0.5f;
    py[i] = v[i]->y_down - 0.5f;
  }
  const float det = (px[0] - px[1]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[0] - py[1]);
  const float ooa = 1.0f / det;
  raster::Interpolants& in = prim.interp;
  in.z = plane(px, py, v[0]->z, v[1]->z, v[2]->z, ooa);
  if (state_.flat_shading) {
    in.oow = constant_plane(1.0f);
    for (int k = 0; k < kVaryingCount; ++k) in.varying[k] = constant_plane(v[0]->varying[k]);
  } else {
    in.oow = plane(px, py, v[0]->oow, v[1]->oow, v[2]->oow, ooa);
    for (int k = 0; k < kVaryingCount; ++k)
      in.varying[k] = plane(px, py, v[0]->varying[k] * v[0]->oow, v[1]->varying[k] * v[1]->oow,
                            v[2]->varying[k] * v[2]->oow, ooa);
  }
  raster::draw_edge_primitive(state_, prim, fb_, clip_);
}

namespace {
bool non_negative(float x) { return x >= 0.0f; }
float fraction(float f) { return f - std::floor(f); }
}  // namespace

// Aliased lines as llvmpipe draws them (GL 1.5 § 3.4.1): a quad one pixel wide along
// the minor axis, its ends moved so that the diamond-exit rule decides whether the
// first and last pixel are drawn.
void Setup::line(const WindowVertex& w1, const WindowVertex& w2) {
  const WindowVertex* v1 = &w1;
  const WindowVertex* v2 = &w2;
  if (!snappable(v1->x, v1->y_down) || !snappable(v2->x, v2->y_down)) return;
  const float dx = v1->x - v2->x, dy = v1->y_down - v2->y_down;
  const float len2 = dx * dx + dy * dy;
  if (len2 == 0.0f) return;

  float x1diff = v1->x - std::floor(v1->x) - 0.5f, y1diff = v1->y_down - std::floor(v1->y_down) - 0.5f;
  float x2diff = v2->x - std::floor(v2->x) - 0.5f, y2diff = v2->y_down - std::floor(v2->y_down) - 0.5f;
  const std::int64_t width = kSubpixelOne;  // 1 pixel; glLineWidth arrives with issue #3
  float x_off = 0, y_off = 0, x_off_end = 0, y_off_end = 0;
  // Interpolation runs along the major axis only ("the preferred wide-lines formula").
  float grad_x = dx, grad_y = dy;
  const WindowVertex* plane_origin = v1;
  FixedCorner q[4];

  if (std::fabs(dx) >= std::fabs(dy)) {
    const float dydx = dy / dx;
    if (y2diff == -0.5f && dy < 0.0f) y2diff = 0.5f;
    bool draw_start, draw_end;
    if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) draw_start = true;
    else if (non_negative(x1diff) == non_negative(-dx)) draw_start = false;
    else if (non_negative(-y1diff) != non_negative(dy)) draw_start = true;
    else {
      const float yi = fraction(v1->y_down) + x1diff * dydx;
      draw_start = yi < 1.0f && yi > 0.0f;
    }
    if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) draw_end = false;
    else if (non_negative(x2diff) != non_negative(-dx)) draw_end = false;
    else if (non_negative(-y2diff) == non_negative(dy)) draw_end = true;
    else {
      const float yi = fraction(v2->y_down) + x2diff * dydx;
      draw_end = yi < 1.0f && yi > 0.0f;
    }
    grad_x = dx * (1.0f + dydx * dydx);
    grad_y = 0.0f;
    // Whether the quad as it stands already covers the first and last pixel.
    const bool will_draw_start = non_negative(-x1diff) != non_negative(dx);
    const bool will_draw_end = non_negative(x2diff) == non_negative(-dx) || x2diff == 0.0f;
    if (dx < 0.0f) {
      std::swap(v1, v2);
      if (will_draw_start != draw_start) x_off_end = -x1diff - 0.5f, y_off_end = x_off_end * dydx;
      if (will_draw_end != draw_end) x_off = -x2diff - 0.5f, y_off = x_off * dydx;
    } else {
      if (will_draw_start != draw_start) x_off = -x1diff + 0.5f, y_off = x_off * dydx;
      if (will_draw_end != draw_end) x_off_end = -x2diff + 0.5f, y_off_end = x_off_end * dydx;
    }
    const std::int64_t ax = snap(v1->x + x_off), bx = snap(v2->x + x_off_end);
    const std::int64_t ay = snap(v1->y_down + y_off), by = snap(v2->y_down + y_off_end);
    q[0] = {ax, ay - width / 2};
    q[1] = {bx, by - width / 2};
    q[2] = {bx, by + width / 2};
    q[3] = {ax, ay + width / 2};
  } else {
    const float dxdy = dx / dy;
    if (x2diff == -0.5f && dx < 0.0f) x2diff = 0.5f;
    bool draw_start, draw_end;
    if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) draw_start = true;
    else if (non_negative(-y1diff) == non_negative(dy)) draw_start = false;
    else if (non_negative(x1diff) != non_negative(-dx)) draw_start = true;
    else {
      const float xi = fraction(v1->x) + y1diff * dxdy;
      draw_start = xi < 1.0f && xi > 0.0f;
    }
    if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) draw_end = false;
    else if (non_negative(-y2diff) != non_negative(dy)) draw_end = false;
    else if (non_negative(x2diff) == non_negative(-dx)) draw_end = true;
    else {
      const float xi = fraction(v2->x) + y2diff * dxdy;
      draw_end = xi < 1.0f && xi >= 0.0f;
    }
    grad_x = 0.0f;
    grad_y = dy * (1.0f + dxdy * dxdy);
    const bool will_draw_start = non_negative(y1diff) == non_negative(dy);
    const bool will_draw_end = non_negative(-y2diff) == non_negative(dy) || y2diff == 0.0f;
    if (dy > 0.0f) {
      std::swap(v1, v2);
      if (will_draw_start != draw_start) y_off_end = -y1diff + 0.5f, x_off_end = y_off_end * dxdy;
      if (will_draw_end != draw_end) y_off = -y2diff + 0.5f, x_off = y_off * dxdy;
    } else {
      if (will_draw_start != draw_start) y_off = -y1diff - 0.5f, x_off = y_off * dxdy;
      if (will_draw_end != draw_end) y_off_end = -y2diff - 0.5f, x_off_end = y_off_end * dxdy;
    }
    const std::int64_t ax = snap(v1->x + x_off), bx = snap(v2->x + x_off_end);
    const std::int64_t ay = snap(v1->y_down + y_off), by = snap(v2->y_down + y_off_end);
    q[0] = {ax - width / 2, ay};
    q[1] = {bx - width / 2, by};
    q[2] = {bx + width / 2, by};
    q[3] = {ax + width / 2, ay};
  }

  const int height = fb_.height();
  raster::EdgePrimitive prim;
  prim.edge_count = 4;
  for (int i = 0; i < 4; ++i) prim.edge[i] = gl_edge(q[i], q[(i + 1) % 4], height);
  prim.bounds = gl_bounds(q, 4, height);

  // Planes along the line from the first endpoint as given (before any swap).
  const float ooa = 1.0f / len2;
  const float ox = plane_origin->x - 0.5f, oy = plane_origin->y_down - 0.5f;
  const WindowVertex& a = w1;
  const WindowVertex& b = w2;
  auto line_plane = [&](float va, float vb) {
    raster::Plane pl;
    const float d = va - vb;
    pl.dadx = d * grad_x * ooa;
    pl.dady = d * grad_y * ooa;
    pl.a0 = va - (pl.dadx * ox + pl.dady * oy);
    return pl;
  };
  raster::Interpolants& in = prim.interp;
  in.z = line_plane(a.z, b.z);
  if (state_.flat_shading) {
    in.oow = constant_plane(1.0f);
    for (int k = 0; k < kVaryingCount; ++k) in.varying[k] = constant_plane(b.varying[k]);
  } else {
    in.oow = line_plane(a.oow, b.oow);
    for (int k = 0; k < kVaryingCount; ++k)
      in.varying[k] = line_plane(a.varying[k] * a.oow, b.varying[k] * b.oow);
  }
  raster::draw_edge_primitive(state_, prim, fb_, clip_);
}

// Points as llvmpipe draws GL's legacy (non-sprite) points (GL 1.5 § 3.3): a square of
// the integer size around the pixel that contains the point, found from the position
// snapped without the half-pixel offset; every varying is the vertex's own.
void Setup::point(const WindowVertex& v) {
  if (!snappable(v.x, v.y_down)) return;
  const int size = 1;  // glPointSize arrives with issue #3
  const std::int64_t x0 = std::lrint(v.x * static_cast<float>(kSubpixelOne));
  // The bottom-left fill convention moves y-down positions on a pixel boundary up a row.
  const std::int64_t y0 = std::lrint(v.y_down * static_cast<float>(kSubpixelOne)) - 1;
  std::int64_t col, row;  // first column and y-down row of the square
  if (size == 1 || size % 2 == 1) {
    col = floor_div(x0, kSubpixelOne) - (size - 1) / 2;
    row = floor_div(y0, kSubpixelOne) - (size - 1) / 2;
  } else {
    col = floor_div(x0 + kSubpixelOne / 2, kSubpixelOne) - size / 2;
    row = floor_div(y0 + kSubpixelOne / 2, kSubpixelOne) - size / 2;
  }
  // Corners half a pixel outside the covered centres, so no centre lies on an edge.
  const std::int64_t half = kSubpixelOne / 2;
  const std::int64_t l = col * kSubpixelOne - half, r = (col + size - 1) * kSubpixelOne + half;
  const std::int64_t t = row * kSubpixelOne - half, b = (row + size - 1) * kSubpixelOne + half;
  FixedCorner q[4] = {{l, t}, {l, b}, {r, b}, {r, t}};
  const int height = fb_.height();
  raster::EdgePrimitive prim;
  prim.edge_count = 4;
  for (int i = 0; i < 4; ++i) prim.edge[i] = gl_edge(q[i], q[(i + 1) % 4], height);
  prim.bounds = gl_bounds(q, 4, height);
  raster::Interpolants& in = prim.interp;
  in.z = constant_plane(v.z);
  in.oow = constant_plane(1.0f);
  for (int k = 0; k < kVaryingCount; ++k) in.varying[k] = constant_plane(v.varying[k]);
  raster::draw_edge_primitive(state_, prim, fb_, clip_);
}

}  // namespace mgl::setup
