// llvmpipe's fixed point (lp_setup_tri.c, lp_setup_line.c, lp_setup_point.c): window
// positions snapped to 1/256 pixel in gallium's y-down space with pixel centres on the
// integer grid, and the edge functions and bounds built from snapped corners. An edge
// is a plane E = c - dcdx * X + dcdy * Y, positive inside, built from consecutive
// fixed-point corners; gl_edge() re-expresses it over GL's y-up rows. Shared by the
// triangle, line and point setup on the application's thread and by the workers'
// expansion of deferred triangles.
#pragma once

#include "raster/primitives.hpp"
#include "setup/window_vertex.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace mgl::setup {

// A window position snapped to llvmpipe's fixed point: 1/256 pixel, y down.
struct FixedCorner {
  std::int64_t x, y;
};

// Window positions are snapped to 1/256 pixel after moving the pixel centre to the
// integer grid, rounding to nearest-even (util_iround on x86).
constexpr int kSubpixelBits = 8;
constexpr std::int64_t kSubpixelOne = 1 << kSubpixelBits;

// lrint in the default rounding mode (nearest-even), inline: the baseline x86-64 build
// otherwise calls libm for every corner.
inline std::int64_t round_even(float v) {
#if defined(__x86_64__) && defined(__SSE__)
  return _mm_cvtss_si64(_mm_set_ss(v));
#else
  return static_cast<std::int64_t>(std::lrint(v));
#endif
}

inline std::int64_t snap(float coord) { return round_even((coord - 0.5f) * static_cast<float>(kSubpixelOne)); }

// llvmpipe's line and point setup round with util_iround, which on x86-64 is
// (int)(f + 0.5f) for f >= 0 and (int)(f - 0.5f) otherwise: halves go away from zero
// (triangles round them to even). A line end exactly half a step from the grid snaps
// one step further, which decides a run crossing a pixel-centre line at a pixel edge.
inline std::int64_t round_half_away(float v) {
  return v >= 0.0f ? static_cast<std::int64_t>(v + 0.5f) : static_cast<std::int64_t>(v - 0.5f);
}

inline std::int64_t snap_line(float coord) { return round_half_away((coord - 0.5f) * static_cast<float>(kSubpixelOne)); }

// floor() of a snappable coordinate, without a library call on baseline x86-64.
[[maybe_unused]] inline int floor_int(float x) {
  const int t = static_cast<int>(x);
  return t - (x < static_cast<float>(t) ? 1 : 0);
}

inline std::int64_t signed_area(const FixedCorner p[3]) {
  return (p[0].x - p[1].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[0].y - p[1].y);
}

inline std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

inline raster::EdgeFunction gl_edge(const FixedCorner& a, const FixedCorner& b, int height) {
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

// The least and greatest x and y of n >= 1 fixed-point corners.
struct CornerBox {
  std::int64_t min_x, min_y, max_x, max_y;
};
inline CornerBox corner_box(const FixedCorner* p, int n) {
  CornerBox b{p[0].x, p[0].y, p[0].x, p[0].y};
  for (int i = 1; i < n; ++i) {
    b.min_x = std::min(b.min_x, p[i].x), b.max_x = std::max(b.max_x, p[i].x);
    b.min_y = std::min(b.min_y, p[i].y), b.max_y = std::max(b.max_y, p[i].y);
  }
  return b;
}

// Conservative pixel bounds of fixed-point corners, in GL rows.
inline raster::Rect gl_bounds(const FixedCorner* p, int n, int height) {
  const auto [min_x, min_y, max_x, max_y] = corner_box(p, n);
  // Arithmetic shifts divide rounding down, as floor_div does.
  const auto lo = [](std::int64_t v) { return v >> kSubpixelBits; };
  const auto hi = [](std::int64_t v) { return (v >> kSubpixelBits) + 2; };
  constexpr std::int64_t kFar = 1 << 30;
  raster::Rect r;
  r.x0 = static_cast<int>(std::clamp<std::int64_t>(lo(min_x), -1, kFar));
  r.x1 = static_cast<int>(std::clamp<std::int64_t>(hi(max_x), -1, kFar));
  const std::int64_t r0 = lo(min_y), r1 = hi(max_y);  // y-down rows [r0, r1)
  r.y0 = static_cast<int>(std::clamp<std::int64_t>(height - r1, -1, kFar));
  r.y1 = static_cast<int>(std::clamp<std::int64_t>(height - r0, -1, kFar));
  return r;
}

// The pixels whose centres lie in the box of fixed-point corners, in GL rows: the only
// pixels a filled triangle can cover (tighter than gl_bounds by the pixel on each side
// whose centre the box misses; empty when it holds no centre, as llvmpipe's setup finds).
inline raster::Rect centre_bounds(const FixedCorner* p, int n, int height) {
  const auto [min_x, min_y, max_x, max_y] = corner_box(p, n);
  constexpr std::int64_t kUp = kSubpixelOne - 1;
  const auto clamp = [](std::int64_t v) { return static_cast<int>(std::clamp<std::int64_t>(v, -1, 1 << 30)); };
  // Columns [ceil(min_x), floor(max_x)], y-down rows [ceil(min_y), floor(max_y)].
  raster::Rect r;
  r.x0 = clamp((min_x + kUp) >> kSubpixelBits);
  r.x1 = clamp((max_x >> kSubpixelBits) + 1);
  r.y0 = clamp(height - 1 - (max_y >> kSubpixelBits));
  r.y1 = clamp(height - ((min_y + kUp) >> kSubpixelBits));
  return r;
}

// Outside this range fixed-point products could overflow; clipping keeps every real
// primitive far inside it, so only degenerate input is dropped.
inline bool snappable(float x, float y) { return std::fabs(x) < 1.0e6f && std::fabs(y) < 1.0e6f; }

// Snaps a triangle's corners and returns their signed area in fixed point (positive:
// counter-clockwise in GL's window space).
inline std::int64_t snap_triangle(const WindowVertex* const v[3], FixedCorner p[3]) {
  for (int i = 0; i < 3; ++i) p[i] = {snap(v[i]->x), snap(v[i]->y_down)};
  return signed_area(p);
}

// The edges and bounds of a triangle whose corners are in llvmpipe's order.
inline void triangle_edges(const FixedCorner p[3], int height, raster::EdgePrimitive& prim) {
  prim.edge_count = 3;
  for (int i = 0; i < 3; ++i) prim.edge[i] = gl_edge(p[i], p[(i + 1) % 3], height);
  prim.bounds = gl_bounds(p, 3, height);
}

}  // namespace mgl::setup
