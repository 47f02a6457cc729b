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
#include <cstddef>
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

// Whether every corner of the triangle is snappable and, if so, pixel bounds that
// contain gl_bounds' (snapping moves a corner by half a pixel and less than a step of
// 1/256), from the floors of the corners' least and greatest x and y_down; and whether
// the box of its snapped corners may hold a pixel centre. A filled triangle covers only
// centres inside that box, and most triangles of a dense mesh hold none (llvmpipe's
// setup culls them by the same box, lp_setup_tri.c); the test is made on the unsnapped
// corners, widened by more than snapping and the float arithmetic can move them, and
// only where that arithmetic is exact enough (corners within 8192 pixels).
// Setup::triangle calls it on every triangle: snappable_bounds_sse2 where SSE2 is, the
// same results four lanes at once (tests/api/snappable_bounds_test.cpp holds them equal).
constexpr float kBoundsWiden = 1.0f / 256.0f, kBoundsExact = 8192.0f;

inline raster::Rect snappable_rect(int floor_min_x, int floor_min_y, int floor_max_x, int floor_max_y, int height) {
  return raster::Rect{floor_min_x - 1, height - (floor_max_y + 2), floor_max_x + 2, height - (floor_min_y - 1)};
}

inline bool snappable_bounds_scalar(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2, int height,
                                    raster::Rect& bounds, bool& may_hold_centre) {
  const WindowVertex* v[3] = {&v0, &v1, &v2};
  for (const WindowVertex* w : v)
    if (!snappable(w->x, w->y_down)) return false;
  const float min_x = std::min({v0.x, v1.x, v2.x}), max_x = std::max({v0.x, v1.x, v2.x});
  const float min_y = std::min({v0.y_down, v1.y_down, v2.y_down}), max_y = std::max({v0.y_down, v1.y_down, v2.y_down});
  // Centres on the integer grid; the least corners moved down, the greatest up. No
  // integer lies in [lo, hi] when floor(hi) < lo.
  const float lo_x = min_x - 0.5f - kBoundsWiden, hi_x = max_x - 0.5f + kBoundsWiden;
  const float lo_y = min_y - 0.5f - kBoundsWiden, hi_y = max_y - 0.5f + kBoundsWiden;
  bool exact = true;
  for (const WindowVertex* w : v) exact = exact && std::fabs(w->x) < kBoundsExact && std::fabs(w->y_down) < kBoundsExact;
  may_hold_centre = !exact || (floor_int(hi_x) >= lo_x && floor_int(hi_y) >= lo_y);
  bounds = snappable_rect(floor_int(min_x), floor_int(min_y), floor_int(max_x), floor_int(max_y), height);
  return true;
}

#if defined(__x86_64__) && defined(__SSE2__)
inline bool snappable_bounds_sse2(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2, int height,
                                  raster::Rect& bounds, bool& may_hold_centre) {
  // The same comparisons, minima, maxima (of finite values, so their order does not
  // matter) and floor_int as the scalar code.
  static_assert(offsetof(WindowVertex, y_down) == offsetof(WindowVertex, x) + sizeof(float));
  const auto xy = [](const WindowVertex& w) { return reinterpret_cast<const __m64*>(&w.x); };
  const __m128 a = _mm_loadh_pi(_mm_loadl_pi(_mm_setzero_ps(), xy(v0)), xy(v1));  // x0 y0 x1 y1
  const __m128 c = _mm_loadl_pi(_mm_setzero_ps(), xy(v2));
  const __m128 b = _mm_movelh_ps(c, c);  // x2 y2 x2 y2
  const __m128 sign = _mm_set1_ps(-0.0f), limit = _mm_set1_ps(1.0e6f);
  const __m128 ok = _mm_and_ps(_mm_cmplt_ps(_mm_andnot_ps(sign, a), limit), _mm_cmplt_ps(_mm_andnot_ps(sign, b), limit));
  if (_mm_movemask_ps(ok) != 0xF) return false;
  __m128 lo = _mm_min_ps(a, b), hi = _mm_max_ps(a, b);
  lo = _mm_min_ps(lo, _mm_movehl_ps(lo, lo));
  hi = _mm_max_ps(hi, _mm_movehl_ps(hi, hi));
  const __m128 m = _mm_movelh_ps(lo, hi);  // min x, min y, max x, max y
  // floor_int: one less where truncation went up (the comparison's mask is -1).
  const auto floor_lanes = [](__m128 v) {
    const __m128i t = _mm_cvttps_epi32(v);
    return _mm_add_epi32(t, _mm_castps_si128(_mm_cmplt_ps(v, _mm_cvtepi32_ps(t))));
  };
  alignas(16) int out[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(out), floor_lanes(m));
  const __m128 grid = _mm_add_ps(
      m, _mm_set_ps(kBoundsWiden - 0.5f, kBoundsWiden - 0.5f, -kBoundsWiden - 0.5f, -kBoundsWiden - 0.5f));
  const __m128 floors = _mm_cvtepi32_ps(floor_lanes(grid));
  const __m128 exact = _mm_cmplt_ps(_mm_andnot_ps(sign, m), _mm_set1_ps(kBoundsExact));
  const int empty = _mm_movemask_ps(_mm_cmplt_ps(_mm_movehl_ps(floors, floors), grid)) & 3;
  may_hold_centre = empty == 0 || _mm_movemask_ps(exact) != 0xF;
  bounds = snappable_rect(out[0], out[1], out[2], out[3], height);
  return true;
}
#endif

inline bool snappable_bounds(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2, int height,
                             raster::Rect& bounds, bool& may_hold_centre) {
#if defined(__x86_64__) && defined(__SSE2__)
  return snappable_bounds_sse2(v0, v1, v2, height, bounds, may_hold_centre);
#else
  return snappable_bounds_scalar(v0, v1, v2, height, bounds, may_hold_centre);
#endif
}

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
