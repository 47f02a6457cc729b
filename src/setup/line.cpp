// Lines (GL 1.5 § 3.4) as llvmpipe draws them (lp_setup_line.c), after Mesa's line
// stipple stage (draw_pipe_stipple.c); smooth lines become antialias.cpp's quads.
#include "setup/setup.hpp"

#include "state/context.hpp"
#include "backend/tiles.hpp"
#include "setup/fixed_point.hpp"
#include "setup/planes.hpp"
#include "state/varyings.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

namespace mgl::setup {

namespace {

// draw_pipe_stipple's screen-space interpolation: every attribute linearly, 1/w included
// (the layout's varyings: the others are not even copied into window vertices).
WindowVertex lerp(const WindowVertex& a, const WindowVertex& b, float t, const VaryingLayout& layout) {
  WindowVertex r = a;
  r.x = a.x + t * (b.x - a.x);
  r.y_down = a.y_down + t * (b.y_down - a.y_down);
  r.z = a.z + t * (b.z - a.z);
  r.oow = a.oow + t * (b.oow - a.oow);
  const auto mix = [&](int k) { r.varying[k] = a.varying[k] + t * (b.varying[k] - a.varying[k]); };
  for (int j = 0; j < layout.flat_count; ++j) mix(layout.flat[j]);
  for (int j = 0; j < layout.smooth_count; ++j) mix(layout.smooth[j]);
  return r;
}

bool non_negative(float x) { return x >= 0.0f; }

float fraction(float f) { return f - std::floor(f); }

}  // namespace

void Setup::line(const WindowVertex& v0, const WindowVertex& v1, bool restart_stipple) {
  if (!s_.line_stipple) return line_segment(v0, v1);
  if (restart_stipple) stipple_counter_ = 0.0f;
  stippled_line(v0, v1);
}

// Line stipple (§ 3.4.2) as Mesa's draw module applies it before rasterization: the
// line is cut into the "on" runs of the pattern, measured along the major axis from
// the restart, and each run is drawn as a line of its own.
void Setup::stippled_line(const WindowVertex& v0, const WindowVertex& v1) {
  // The pattern runs along the major axis, or along the line itself when it is smooth.
  float length;
  if (s_.line_smooth) {
    const float dx = v1.x - v0.x, dy = v1.y_down - v0.y_down;
    length = std::sqrt(dx * dx + dy * dy);
  } else {
    length = std::max(std::fabs(v0.x - v1.x), std::fabs(v0.y_down - v1.y_down));
  }
  const int count = std::isfinite(length) ? static_cast<int>(std::ceil(length)) : 0;
  const int base = static_cast<int>(stipple_counter_);
  const auto on = [&](int i) {
    const int bit = ((base + i) / s_.stipple_repeat) & 0xF;
    return ((s_.stipple_pattern >> bit) & 1u) != 0;
  };
  const auto emit = [&](float t0, float t1) {
    line_segment(t0 > 0.0f ? lerp(v0, v1, t0, *s_.layout) : v0, t1 < 1.0f ? lerp(v0, v1, t1, *s_.layout) : v1);
  };
  bool state = false;
  float start = 0.0f;
  for (int i = 0; i < count; ++i) {
    const bool bit = on(i);
    if (bit == state) continue;
    if (state) emit(start / length, static_cast<float>(i) / length);
    else start = static_cast<float>(i);
    state = bit;
  }
  if (state && start < length) emit(start / length, 1.0f);
  stipple_counter_ += static_cast<float>(count);  // Mesa 22.3 advances by whole pixels
}

// Aliased lines as llvmpipe draws them (§ 3.4.1): a quad `width` pixels across the
// minor axis, its ends moved so that the diamond-exit rule decides whether the first
// and last pixel are drawn.
void Setup::line_segment(const WindowVertex& w1, const WindowVertex& w2) {
  const WindowVertex* v1 = &w1;
  const WindowVertex* v2 = &w2;
  if (!snappable(v1->x, v1->y_down) || !snappable(v2->x, v2->y_down)) return;
  const float dx = v1->x - v2->x, dy = v1->y_down - v2->y_down;
  const float len2 = dx * dx + dy * dy;
  if (len2 == 0.0f) return;
  if (s_.line_smooth)
    return smooth_quad(antialias::line_quad(w1, w2, antialias::line_half_width(s_.smooth_line_width)),
                       raster::CoverageKind::line);

  const float x1diff = v1->x - std::floor(v1->x) - 0.5f, y1diff = v1->y_down - std::floor(v1->y_down) - 0.5f;
  float x2diff = v2->x - std::floor(v2->x) - 0.5f, y2diff = v2->y_down - std::floor(v2->y_down) - 0.5f;
  const std::int64_t width = s_.line_width * kSubpixelOne;
  float x_off = 0, y_off = 0, x_off_end = 0, y_off_end = 0;
  // Interpolation runs along the major axis only ("the preferred wide-lines formula").
  float grad_x = dx, grad_y = dy;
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
    // Whether the quad as it stands already covers the first and last pixel (Mesa 22.3
    // counts an end exactly on a pixel centre as covered; later versions do not).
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
    const std::int64_t ax = snap_line(v1->x + x_off), bx = snap_line(v2->x + x_off_end);
    const std::int64_t ay = snap_line(v1->y_down + y_off), by = snap_line(v2->y_down + y_off_end);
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
    const std::int64_t ax = snap_line(v1->x + x_off), bx = snap_line(v2->x + x_off_end);
    const std::int64_t ay = snap_line(v1->y_down + y_off), by = snap_line(v2->y_down + y_off_end);
    q[0] = {ax - width / 2, ay};
    q[1] = {bx - width / 2, by};
    q[2] = {bx + width / 2, by};
    q[3] = {ax + width / 2, ay};
  }

  const int height = fb_.height();
  raster::EdgePrimitive& prim = new_primitive();
  prim.edge_count = 4;
  for (int i = 0; i < 4; ++i) prim.edge[i] = gl_edge(q[i], q[(i + 1) % 4], height);
  prim.bounds = gl_bounds(q, 4, height);

  // Planes along the line from its first endpoint as given (before any swap).
  const WindowVertex& a = w1;
  const WindowVertex& b = w2;
  const float ooa = 1.0f / len2;
  const float ox = a.x - 0.5f, oy = a.y_down - 0.5f;
  const auto line_plane = [&](float va, float vb) {
    fragment::Plane pl;
    const float d = va - vb;
    pl.dadx = d * grad_x * ooa;
    pl.dady = d * grad_y * ooa;
    pl.a0 = va - (pl.dadx * ox + pl.dady * oy);
    return pl;
  };
  fragment::Interpolants& in = prim.interp;
  in.z = line_plane(a.z, b.z);
  const VaryingLayout& layout = *s_.layout;
  in.oow = layout.smooth_count > 0 ? line_plane(a.oow, b.oow) : constant_plane(1.0f);
  for (int j = 0; j < layout.unused_count; ++j) in.varying[layout.unused[j]] = constant_plane(0.0f);
  // Flat varyings from the second vertex, which provokes (table 2.2).
  for (int j = 0; j < layout.flat_count; ++j) in.varying[layout.flat[j]] = constant_plane(b.varying[layout.flat[j]]);
  for (int j = 0; j < layout.smooth_count; ++j) {
    const int k = layout.smooth[j];
    in.varying[k] = line_plane(a.varying[k] * a.oow, b.varying[k] * b.oow);
  }
  emit(prim, s_.slot);
}

}  // namespace mgl::setup
