#include "setup/setup.hpp"

#include "fragment/shade.hpp"

#include "fragment/blend.hpp"
#include "fragment/snapshot.hpp"

#include "backend/tiles.hpp"
#include "state/context.hpp"
#include "state/validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

// The routines below follow llvmpipe (lp_setup_tri.c, lp_setup_line.c,
// lp_setup_point.c, lp_state_setup.c) and Mesa's draw module (draw_pipe_stipple.c,
// draw_pipe_offset.c, draw_pipe_unfilled.c) step for step, in gallium's y-down window
// space with pixel centres on the integer grid, because agreement is decided by exactly
// these roundings. An edge there is a plane E = c - dcdx * X + dcdy * Y, positive
// inside, built from consecutive fixed-point corners; gl_edge() re-expresses it over
// GL's y-up rows.
namespace mgl::setup {

namespace {

// Window positions are snapped to 1/256 pixel after moving the pixel centre to the
// integer grid, rounding to nearest-even (util_iround on x86).
constexpr int kSubpixelBits = 8;
constexpr std::int64_t kSubpixelOne = 1 << kSubpixelBits;

// lrint in the default rounding mode (nearest-even), inline: the baseline x86-64 build
// otherwise calls libm for every corner.
std::int64_t round_even(float v) {
#if defined(__x86_64__) && defined(__SSE__)
  return _mm_cvtss_si64(_mm_set_ss(v));
#else
  return static_cast<std::int64_t>(std::lrint(v));
#endif
}

std::int64_t snap(float coord) { return round_even((coord - 0.5f) * static_cast<float>(kSubpixelOne)); }

// llvmpipe's line and point setup round with util_iround, which on x86-64 is
// (int)(f + 0.5f) for f >= 0 and (int)(f - 0.5f) otherwise: halves go away from zero
// (triangles round them to even). A line end exactly half a step from the grid snaps
// one step further, which decides a run crossing a pixel-centre line at a pixel edge.
std::int64_t round_half_away(float v) {
  return v >= 0.0f ? static_cast<std::int64_t>(v + 0.5f) : static_cast<std::int64_t>(v - 0.5f);
}

std::int64_t snap_line(float coord) { return round_half_away((coord - 0.5f) * static_cast<float>(kSubpixelOne)); }

// floor() of a snappable coordinate, without a library call on baseline x86-64.
[[maybe_unused]] int floor_int(float x) {
  const int t = static_cast<int>(x);
  return t - (x < static_cast<float>(t) ? 1 : 0);
}

std::int64_t signed_area(const FixedCorner p[3]) {
  return (p[0].x - p[1].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[0].y - p[1].y);
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

raster::Plane constant_plane(float a) { return raster::Plane{a, 0.0f, 0.0f}; }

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

// Outside this range fixed-point products could overflow; clipping keeps every real
// primitive far inside it, so only degenerate input is dropped.
bool snappable(float x, float y) { return std::fabs(x) < 1.0e6f && std::fabs(y) < 1.0e6f; }

bool non_negative(float x) { return x >= 0.0f; }

float fraction(float f) { return f - std::floor(f); }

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

// The records below name their varying layout (state/validate.hpp) in the bits of
// their flags from kLayoutShift on, and its smooth_prefix (0 if above 15) in the four
// from kPrefixShift: the workers expand the common layouts without looking them up.
constexpr int kPrefixShift = 4, kLayoutShift = 8;
std::uint32_t layout_flags(std::uint32_t index, const VaryingLayout& layout) {
  const std::uint32_t prefix = layout.smooth_prefix < 16 ? static_cast<std::uint32_t>(layout.smooth_prefix) : 0u;
  return index << kLayoutShift | prefix << kPrefixShift;
}
static_assert(kMaxVaryingLayouts <= (1u << (32 - kLayoutShift)), "a layout index fits the flags");

// The floats of a DeferredTriangle (below) under this layout.
int deferred_floats(const VaryingLayout& layout) {
  return 9 + layout.flat_count + (layout.smooth_count > 0 ? 3 + 3 * layout.smooth_count : 0);
}

// A triangle binned as its vertices (Setup::defer_whole_triangle), under a layout
// without flat varyings: then floats, for each vertex in the application's order, x,
// y_down, z, 1/w and the layout's varyings in its order.
static_assert(offsetof(WindowVertex, y_down) == sizeof(float) && offsetof(WindowVertex, z) == 2 * sizeof(float) &&
                  offsetof(WindowVertex, oow) == 3 * sizeof(float) &&
                  offsetof(WindowVertex, varying) == 4 * sizeof(float),
              "defer_whole_triangle copies a vertex's leading floats, with a layout's prefix, at once");
struct WholeTriangle {
  static constexpr std::uint32_t kStipple = 1, kCullFront = 2, kCullBack = 4, kFrontIsCcw = 8;
  float z_offset;
  std::uint32_t flags;
};

WindowVertex offset_z(const WindowVertex& v, float offset) {
  WindowVertex r = v;
  r.z = std::clamp(v.z + offset, 0.0f, 1.0f);
  return r;
}

}  // namespace

void derive_setup(const Context& ctx, SetupState& s) {
  s = SetupState{};
  s.viewport = ViewportTransform(ctx);
  const Framebuffer& fb = ctx.framebuffer;
  s.state.depth_test = ctx.enabled[GL_DEPTH_TEST];
  s.state.depth_func = ctx.depth.func;
  s.state.depth_write = ctx.depth.write_mask;
  s.state.flat_shading = ctx.lighting.shade_model == GL_FLAT;
  s.state.blend = fragment::blend_snapshot(ctx.blend, ctx.enabled[GL_BLEND]);
  s.state.color_write_mask = fragment::color_write_mask(ctx.blend, ctx.color_buffer.draw_buffer);
  s.state.samples_passed = ctx.queries.counter;
  fragment::snapshot_fragment_tests(ctx, s.state);
  // § 3.9: the secondary colour is added when GL_COLOR_SUM is on, and always when
  // lighting produces a separate specular colour.
  const bool lighting = ctx.enabled[GL_LIGHTING];
  s.state.color_sum =
      ctx.enabled[GL_COLOR_SUM] || (lighting && ctx.lighting.color_control == GL_SEPARATE_SPECULAR_COLOR);
  s.two_side = lighting && ctx.lighting.two_side;
  s.state.polygon_stipple = ctx.polygon.stipple;

  // Fragments stay inside the drawable and, when enabled, the scissor box. Lines are
  // not cut in x and y (tnl/clip.cpp) but llvmpipe keeps their fragments inside the
  // viewport, where clipping would have put them. A point is discarded only when its
  // centre lies outside the view volume (§ 2.12): a wide one may cross the viewport's
  // edge, and llvmpipe draws what lies beyond it.
  s.slot.clip = window_rect(ctx, true);
  s.point_slot.clip = window_rect(ctx, false);

  const PolygonState& poly = ctx.polygon;
  if (ctx.enabled[GL_CULL_FACE]) {
    s.cull_front = poly.cull_face == GL_FRONT || poly.cull_face == GL_FRONT_AND_BACK;
    s.cull_back = poly.cull_face == GL_BACK || poly.cull_face == GL_FRONT_AND_BACK;
  }
  s.front_is_ccw = poly.front_face == GL_CCW;
  s.front_mode = poly.front_mode;
  s.back_mode = poly.back_mode;
  s.offset_fill = ctx.enabled[GL_POLYGON_OFFSET_FILL];
  s.offset_line = ctx.enabled[GL_POLYGON_OFFSET_LINE];
  s.offset_point = ctx.enabled[GL_POLYGON_OFFSET_POINT];
  s.offset_factor = poly.offset_factor;
  // Mesa scales units by twice the minimum resolvable difference of the depth format.
  const double mrd = fb.depth_max() ? 1.0 / static_cast<double>(fb.depth_max()) : 0.0;
  s.offset_units = static_cast<float>(static_cast<double>(poly.offset_units) * mrd * 2.0);
  s.polygon_stipple = ctx.enabled[GL_POLYGON_STIPPLE];
  s.polygon_smooth = ctx.enabled[GL_POLYGON_SMOOTH];
  s.line_smooth = ctx.enabled[GL_LINE_SMOOTH];
  s.point_smooth = ctx.enabled[GL_POINT_SMOOTH];
  s.point_size_per_vertex = ctx.point.distance_attenuation != glm::vec3(1.0f, 0.0f, 0.0f);
  s.smooth_line_width = std::clamp(ctx.line.width, 0.0f, kMaxLineWidth);

  // Aliased widths round to whole pixels, halves up (llvmpipe).
  s.line_width = static_cast<int>(std::floor(std::clamp(ctx.line.width, 1.0f, kMaxLineWidth) + 0.5f));
  s.line_stipple = ctx.enabled[GL_LINE_STIPPLE];
  s.stipple_pattern = ctx.line.stipple_pattern;
  s.stipple_repeat = ctx.line.stipple_repeat;

  // Texturing and fog (fragment/shade.hpp) add their varyings, and take the colour sum
  // over: it comes after texturing (§ 3.9).
  std::shared_ptr<fragment::ShadeState> shade = fragment::shade_state(ctx, s.state.color_sum);
  const std::uint32_t layout_index =
      intern(shade ? varying_layout(s.state.flat_shading, s.state.color_sum, fragment::sampled_units(*shade), shade->fog)
                   : varying_layout(s.state.flat_shading, s.state.color_sum));
  if (shade) {
    shade->layout = layout_index;
    s.state.color_sum = false;
    s.state.shade.state = std::move(shade);
  }
  s.layout = &interned_varying_layout(layout_index);
  bool coordinates = false;
  for (int j = 0; j < s.layout->smooth_count; ++j) coordinates = coordinates || s.layout->smooth[j] >= kVaryingTexCoord0;
  s.viewport.back_colors = s.two_side;
  s.viewport.coordinates = coordinates;
  s.layout_flags = layout_flags(layout_index, *s.layout);
  s.deferred_floats = deferred_floats(*s.layout);
  s.defer_whole = s.layout->flat_count == 0 && s.front_mode == GL_FILL && s.back_mode == GL_FILL && !s.two_side &&
                 !s.polygon_smooth;
  s.whole_bytes = sizeof(WholeTriangle) + sizeof(float) * static_cast<std::size_t>(3 * (4 + s.layout->smooth_count));
  s.whole_flags = (s.polygon_stipple ? WholeTriangle::kStipple : 0u) | (s.cull_front ? WholeTriangle::kCullFront : 0u) |
                 (s.cull_back ? WholeTriangle::kCullBack : 0u) | (s.front_is_ccw ? WholeTriangle::kFrontIsCcw : 0u) |
                 s.layout_flags;
}

Setup::Setup(Context& ctx) : fb_(ctx.framebuffer), bins_(ctx.bins), s_(validate(ctx).setup) {}

// Primitives go to the tile bins (src/backend); the state snapshot is added once, when
// the first primitive of this Setup is binned, and again only after a flush.
std::uint32_t Setup::use_slot(BinSlot& slot) {
  if (slot.epoch != bins_.epoch()) {
    slot.index = bins_.add_state(s_.state, slot.clip);
    slot.epoch = bins_.epoch();
  }
  return slot.index;
}

raster::Rect window_rect(const Context& ctx, bool within_viewport) {
  const Framebuffer& fb = ctx.framebuffer;
  const auto clamp_x = [&](long v) { return static_cast<int>(std::clamp<long>(v, 0, fb.width())); };
  const auto clamp_y = [&](long v) { return static_cast<int>(std::clamp<long>(v, 0, fb.height())); };
  const auto box = [&](long x, long y, long w, long h) {
    return raster::Rect{clamp_x(x), clamp_y(y), clamp_x(x + w), clamp_y(y + h)};
  };
  raster::Rect r{0, 0, fb.width(), fb.height()};
  if (within_viewport) {
    const ViewportState& v = ctx.viewport;
    r = box(v.x, v.y, v.width, v.height);
  }
  if (ctx.enabled[GL_SCISSOR_TEST]) {
    const ScissorState& s = ctx.scissor;
    const raster::Rect b = box(s.x, s.y, s.width, s.height);
    r = raster::Rect{std::max(r.x0, b.x0), std::max(r.y0, b.y0), std::min(r.x1, b.x1), std::min(r.y1, b.y1)};
  }
  return r;
}

// The depth offset of a polygon (§ 3.5.5): factor * max |dz/dx|, |dz/dy| + units * r,
// with the slopes computed as llvmpipe's setup computes them.
float Setup::polygon_offset(const WindowVertex* v[3]) const {
  const float dx01 = v[0]->x - v[1]->x, dy01 = v[0]->y_down - v[1]->y_down, dz01 = v[0]->z - v[1]->z;
  const float dx20 = v[2]->x - v[0]->x, dy20 = v[2]->y_down - v[0]->y_down, dz20 = v[2]->z - v[0]->z;
  const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
  const float dzdx = std::fabs((dz20 * dy01 - dy20 * dz01) * ooa);
  const float dzdy = std::fabs((dx20 * dz01 - dz20 * dx01) * ooa);
  const float slope = dzdx > dzdy ? dzdx : dzdy;
  const float offset = s_.offset_units + slope * s_.offset_factor;
  return std::isfinite(offset) ? offset : 0.0f;
}

namespace {
const raster::EdgePrimitive& expand_whole_triangle(const void* record, const raster::RasterState&, int height,
                                                   raster::EdgePrimitive& prim);
}  // namespace

namespace {

// Whether every corner of the triangle is snappable and, if so, pixel bounds that
// contain gl_bounds' (snapping moves a corner by half a pixel and less than a step of
// 1/256), from the floors of the corners' least and greatest x and y_down.
bool snappable_bounds(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2, int height,
                      raster::Rect& bounds) {
  int floor_min_x, floor_min_y, floor_max_x, floor_max_y;
#if defined(__x86_64__) && defined(__SSE2__)
  // Four lanes at once, on every triangle: the same comparisons, minima, maxima (of
  // finite values, so their order does not matter) and floor_int as the scalar code.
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
  const __m128i t = _mm_cvttps_epi32(m);
  // floor_int: one less where truncation went up (the comparison's mask is -1).
  const __m128i f = _mm_add_epi32(t, _mm_castps_si128(_mm_cmplt_ps(m, _mm_cvtepi32_ps(t))));
  alignas(16) int out[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(out), f);
  floor_min_x = out[0], floor_min_y = out[1], floor_max_x = out[2], floor_max_y = out[3];
#else
  const WindowVertex* v[3] = {&v0, &v1, &v2};
  for (const WindowVertex* w : v)
    if (!snappable(w->x, w->y_down)) return false;
  floor_min_x = floor_int(std::min({v0.x, v1.x, v2.x}));
  floor_min_y = floor_int(std::min({v0.y_down, v1.y_down, v2.y_down}));
  floor_max_x = floor_int(std::max({v0.x, v1.x, v2.x}));
  floor_max_y = floor_int(std::max({v0.y_down, v1.y_down, v2.y_down}));
#endif
  bounds = raster::Rect{floor_min_x - 1, height - (floor_max_y + 2), floor_max_x + 2, height - (floor_min_y - 1)};
  return true;
}

}  // namespace

bool Setup::reads_colors() const { return !s_.state.shade.state || fragment::reads_colors(*s_.state.shade.state); }

void Setup::triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2, const bool edge[3],
                     bool restart_stipple) {
  const WindowVertex* v[3] = {&v0, &v1, &v2};
  raster::Rect bounds;
  if (!snappable_bounds(v0, v1, v2, fb_.height(), bounds)) return;
  // Within one tile the edges are not needed for binning and the workers do
  // everything from snapping on.
  if (s_.defer_whole && backend::TileBins::within_one_tile(bounds)) return defer_whole_triangle(v, bounds);
  snapped_triangle(v, edge, restart_stipple);
}

void Setup::snapped_triangle(const WindowVertex* const v[3], const bool edge[3], bool restart_stipple) {
  const WindowVertex& v0 = *v[0];
  const WindowVertex& v1 = *v[1];
  const WindowVertex& v2 = *v[2];
  // Facing (§ 3.5.1) from the sign of the snapped area, as llvmpipe culls; a positive
  // area in this y-down form is counter-clockwise in GL's window space.
  FixedCorner p[3];
  const std::int64_t area = snap_triangle(v, p);
  bool ccw = area > 0;
  if (area == 0) {
    const float det = (v0.x - v1.x) * (v2.y_down - v0.y_down) - (v2.x - v0.x) * (v0.y_down - v1.y_down);
    ccw = det > 0.0f;
  }
  const bool front = ccw == s_.front_is_ccw;
  if (front ? s_.cull_front : s_.cull_back) return;
  if (s_.two_side && !front) {
    // Two-sided lighting (§ 2.14.1): a back-facing polygon takes the back colours, as
    // llvmpipe's setup substitutes them once it knows the facing.
    WindowVertex back[3] = {v0, v1, v2};
    for (WindowVertex& b : back)
      for (int k = 0; k < kFaceColorVaryings; ++k) b.varying[k] = b.varying[k + kBackVaryingOffset];
    const WindowVertex* const bv[3] = {&back[0], &back[1], &back[2]};
    return faced_triangle(bv, p, area, front, edge, restart_stipple);
  }
  faced_triangle(v, p, area, front, edge, restart_stipple);
}

void Setup::faced_triangle(const WindowVertex* const vin[3], const FixedCorner (&p)[3], std::int64_t area, bool front,
                           const bool edge[3], bool restart_stipple) {
  const WindowVertex* v[3] = {vin[0], vin[1], vin[2]};
  const WindowVertex& v0 = *v[0];
  const WindowVertex& v1 = *v[1];
  const WindowVertex& v2 = *v[2];

  const GLenum mode = front ? s_.front_mode : s_.back_mode;
  // Mesa's line stipple stage, which the outlines of unfilled faces pass through, starts
  // its pattern again at every triangle and point that passes it too (draw_pipe_stipple.c,
  // stipple_reset_tri and stipple_reset_point): a filled face or a face's corner drawn
  // between the edges of one polygon restarts the pattern of the edges after it.
  if (mode == GL_FILL) {
    stipple_counter_ = 0.0f;
    if (area != 0) fill_triangle(v, p, area, s_.offset_fill ? polygon_offset(v) : 0.0f);
    return;
  }
  const bool use_offset = mode == GL_LINE ? s_.offset_line : s_.offset_point;
  const float offset = use_offset ? polygon_offset(v) : 0.0f;
  const WindowVertex o[3] = {offset_z(v0, offset), offset_z(v1, offset), offset_z(v2, offset)};
  if (mode == GL_LINE) {
    if (restart_stipple) stipple_counter_ = 0.0f;
    // Mesa's unfilled stage draws the closing edge first.
    if (edge[2]) line(o[2], o[0], false);
    if (edge[0]) line(o[0], o[1], false);
    if (edge[1]) line(o[1], o[2], false);
  } else {
    for (int i = 0; i < 3; ++i)
      if (edge[i]) {
        stipple_counter_ = 0.0f;
        point(o[i]);
      }
  }
}

std::int64_t snap_triangle(const WindowVertex* const v[3], FixedCorner p[3]) {
  for (int i = 0; i < 3; ++i) p[i] = {snap(v[i]->x), snap(v[i]->y_down)};
  return signed_area(p);
}

namespace {

// llvmpipe's interpolation planes of a triangle (lp_setup_tri.c), in float on the
// unsnapped positions of its (rotated) vertices, in llvmpipe's operation order.
class PlaneSetup {
 public:
  PlaneSetup(float x0, float y0, float x1, float y1, float x2, float y2) {
    const float dx01 = x0 - x1, dy01 = y0 - y1;
    const float dx20 = x2 - x0, dy20 = y2 - y0;
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    dy20_ooa_ = dy20 * ooa, dy01_ooa_ = dy01 * ooa, dx20_ooa_ = dx20 * ooa, dx01_ooa_ = dx01 * ooa;
    x0c_ = x0 - 0.5f, y0c_ = y0 - 0.5f;
  }
  raster::Plane operator()(float a0, float a1, float a2) const {
    const float da01 = a0 - a1, da20 = a2 - a0;
    raster::Plane pl;
    pl.dadx = da01 * dy20_ooa_ - da20 * dy01_ooa_;
    pl.dady = da20 * dx01_ooa_ - da01 * dx20_ooa_;
    pl.a0 = a0 - (pl.dadx * x0c_ + pl.dady * y0c_);
    return pl;
  }

 private:
  float dy20_ooa_, dy01_ooa_, dx20_ooa_, dx01_ooa_, x0c_, y0c_;
};

// The planes of a layout's varyings, for every record that carries a triangle's
// varyings to its setup: flat(j) is the j-th flat varying's value (the provoking
// vertex's), smooth(j, i) the j-th interpolated varying's at vertex i, whose 1/w is
// oow[i] (perspective-correct planes of value/w). The varyings no slot holds get
// constant zero planes. Inline, so that each record gets its own loops (the workers
// run them per tile).
template <int N, class Smooth>
[[gnu::always_inline]] inline void prefix_planes(const PlaneSetup& plane, const float oow[3], Smooth&& smooth,
                                                 raster::Interpolants& in) {
  for (int k = 0; k < N; ++k) in.varying[k] = plane(smooth(k, 0) * oow[0], smooth(k, 1) * oow[1], smooth(k, 2) * oow[2]);
  for (int k = N; k < kVaryingColorCount; ++k) in.varying[k] = constant_plane(0.0f);
}

// `prefix` is the layout's smooth_prefix, or 0 to take the general loops.
template <class Flat, class Smooth>
[[gnu::always_inline]] inline void layout_planes(int prefix, const VaryingLayout& layout, const PlaneSetup& plane,
                                                 const float oow[3], Flat&& flat, Smooth&& smooth,
                                                 raster::Interpolants& in) {
  // The common layouts, unrolled: the primary colour, with the secondary or without.
  if (prefix == kVaryingColorA + 1) return prefix_planes<kVaryingColorA + 1>(plane, oow, smooth, in);
  if (prefix == kVaryingSecondaryB + 1) return prefix_planes<kVaryingSecondaryB + 1>(plane, oow, smooth, in);
  for (int j = 0; j < layout.unused_count; ++j) in.varying[layout.unused[j]] = constant_plane(0.0f);
  for (int j = 0; j < layout.flat_count; ++j) in.varying[layout.flat[j]] = constant_plane(flat(j));
  for (int j = 0; j < layout.smooth_count; ++j)
    in.varying[layout.smooth[j]] = plane(smooth(j, 0) * oow[0], smooth(j, 1) * oow[1], smooth(j, 2) * oow[2]);
}

// The edges and bounds of a triangle whose corners are in llvmpipe's order.
void triangle_edges(const FixedCorner p[3], int height, raster::EdgePrimitive& prim) {
  prim.edge_count = 3;
  for (int i = 0; i < 3; ++i) prim.edge[i] = gl_edge(p[i], p[(i + 1) % 3], height);
  prim.bounds = gl_bounds(p, 3, height);
}

// A filled triangle as binned when the workers do its setup: its snapped corners, then
// floats: x, y_down, z of each vertex; each flat varying of the layout once; if the
// layout interpolates any, 1/w of each vertex and, for each interpolated varying, its
// value at each vertex. The vertices are in llvmpipe's order (rotated when clockwise).
struct DeferredTriangle {
  static constexpr std::uint32_t kStipple = 1;
  std::int32_t corner[3][2];
  float z_offset;
  std::uint32_t flags;  // kStipple, and the layout from kLayoutShift on
};

// The worker's half of fill_triangle: exactly the edges, bounds and planes
// triangle_primitive computes from the same values.
const raster::EdgePrimitive& expand_triangle(const void* record, const raster::RasterState&, int height,
                                             raster::EdgePrimitive& prim) {
  const auto* t = static_cast<const DeferredTriangle*>(record);
  const int prefix = static_cast<int>((t->flags >> kPrefixShift) & 15u);
  const VaryingLayout& layout = interned_varying_layout(t->flags >> kLayoutShift);
  const int flat_count = prefix > 0 ? 0 : layout.flat_count;
  const int smooth_count = prefix > 0 ? prefix : layout.smooth_count;
  const float* f = reinterpret_cast<const float*>(t + 1);
  const FixedCorner p[3] = {{t->corner[0][0], t->corner[0][1]}, {t->corner[1][0], t->corner[1][1]},
                            {t->corner[2][0], t->corner[2][1]}};
  triangle_edges(p, height, prim);
  prim.polygon_stipple = (t->flags & DeferredTriangle::kStipple) != 0;
  prim.coverage.kind = raster::CoverageKind::none;
  raster::Interpolants& in = prim.interp;
  const PlaneSetup plane(f[0], f[1], f[3], f[4], f[6], f[7]);
  in.z = plane(f[2], f[5], f[8]);
  in.z_offset = t->z_offset;
  const float* flat = f + 9;
  const float* w = flat + flat_count;  // 1/w, then the interpolated values
  static constexpr float kNoW[3] = {1.0f, 1.0f, 1.0f};
  if (smooth_count == 0) w = kNoW;
  in.oow = smooth_count > 0 ? plane(w[0], w[1], w[2]) : constant_plane(1.0f);
  const float* value = w + 3;
  layout_planes(
      prefix, layout, plane, w, [&](int j) { return flat[j]; }, [&](int j, int i) { return value[3 * j + i]; }, in);
  return prim;
}

// Setup::triangle's facing and culling and fill_triangle's setup, on the worker. A
// triangle that draws nothing comes back with empty bounds.
const raster::EdgePrimitive& expand_whole_triangle(const void* record, const raster::RasterState&, int height,
                                                   raster::EdgePrimitive& prim) {
  const auto* t = static_cast<const WholeTriangle*>(record);
  const int prefix = static_cast<int>((t->flags >> kPrefixShift) & 15u);
  const VaryingLayout& layout = interned_varying_layout(t->flags >> kLayoutShift);
  const float* f = reinterpret_cast<const float*>(t + 1);
  const int stride = 4 + (prefix > 0 ? prefix : layout.smooth_count);
  const float* v[3] = {f, f + stride, f + 2 * stride};
  FixedCorner p[3];
  for (int i = 0; i < 3; ++i) p[i] = {snap(v[i][0]), snap(v[i][1])};
  const std::int64_t area = signed_area(p);
  const bool front = (area > 0) == ((t->flags & WholeTriangle::kFrontIsCcw) != 0);
  if (area == 0 || (t->flags & (front ? WholeTriangle::kCullFront : WholeTriangle::kCullBack))) {
    prim.bounds = raster::Rect{0, 0, 0, 0};
    return prim;
  }
  if (area < 0) {
    // llvmpipe (provoking vertex last) rotates a clockwise triangle to (v1, v0, v2).
    std::swap(p[0], p[1]);
    std::swap(v[0], v[1]);
  }
  triangle_edges(p, height, prim);
  prim.polygon_stipple = (t->flags & WholeTriangle::kStipple) != 0;
  prim.coverage.kind = raster::CoverageKind::none;
  raster::Interpolants& in = prim.interp;
  const PlaneSetup plane(v[0][0], v[0][1], v[1][0], v[1][1], v[2][0], v[2][1]);
  in.z = plane(v[0][2], v[1][2], v[2][2]);
  in.z_offset = t->z_offset;
  in.oow = plane(v[0][3], v[1][3], v[2][3]);
  const float oow[3] = {v[0][3], v[1][3], v[2][3]};
  layout_planes(
      prefix, layout, plane, oow, [](int) { return 0.0f; }, [&](int j, int i) { return v[i][4 + j]; }, in);
  return prim;
}

// The record of a primitive set up on the application's thread (lines, points, smooth
// polygons): an EdgePrimitive without the varyings its layout leaves out, which are most
// of them (a colour-only line carries 4 of 40 planes; binning whole EdgePrimitives made
// lines 21 % slower once the texture and fog slots existed).
struct PackedPrimitive {
  static constexpr std::uint32_t kStipple = 1;
  std::int32_t edge_count;
  std::uint32_t flags;  // kStipple, and the layout from kLayoutShift on
  std::array<raster::EdgeFunction, 4> edge;
  raster::Rect bounds;
  raster::Plane z, oow;
  float z_offset;
  raster::CoverageInputs coverage;
  // Then the layout's planes: the flat ones, then the interpolated ones.
  static std::size_t bytes(const VaryingLayout& layout) {
    const std::size_t b = sizeof(PackedPrimitive) + sizeof(raster::Plane) * static_cast<std::size_t>(layout.count());
    return (b + 7) & ~std::size_t{7};
  }
};

const raster::EdgePrimitive& expand_packed(const void* record, const raster::RasterState&, int,
                                           raster::EdgePrimitive& prim) {
  const auto* t = static_cast<const PackedPrimitive*>(record);
  const VaryingLayout& layout = interned_varying_layout(t->flags >> kLayoutShift);
  prim.edge_count = t->edge_count;
  prim.polygon_stipple = (t->flags & PackedPrimitive::kStipple) != 0;
  std::copy_n(t->edge.begin(), t->edge_count, prim.edge.begin());
  prim.bounds = t->bounds;
  // Expanded once per tile the record touches (ten times for a long line): only what
  // the walks will read.
  prim.coverage.kind = t->coverage.kind;
  if (t->coverage.kind != raster::CoverageKind::none) prim.coverage = t->coverage;
  raster::Interpolants& in = prim.interp;
  in.z = t->z;
  in.oow = t->oow;
  in.z_offset = t->z_offset;
  const auto* plane = reinterpret_cast<const raster::Plane*>(t + 1);
  for (int j = 0; j < layout.unused_count; ++j) in.varying[layout.unused[j]] = constant_plane(0.0f);
  for (int j = 0; j < layout.flat_count; ++j) in.varying[layout.flat[j]] = *plane++;
  for (int j = 0; j < layout.smooth_count; ++j) in.varying[layout.smooth[j]] = *plane++;
  return prim;
}

}  // namespace

void Setup::emit(const raster::EdgePrimitive& prim, BinSlot& slot) {
  const VaryingLayout& layout = *s_.layout;
  const auto write = [&](void* record) {
    auto* t = new (record) PackedPrimitive;
    t->edge_count = prim.edge_count;
    t->flags = (prim.polygon_stipple ? PackedPrimitive::kStipple : 0u) | s_.layout_flags;
    t->edge = prim.edge;
    t->bounds = prim.bounds;
    t->z = prim.interp.z;
    t->oow = prim.interp.oow;
    t->z_offset = prim.interp.z_offset;
    t->coverage = prim.coverage;
    auto* plane = reinterpret_cast<raster::Plane*>(t + 1);
    for (int j = 0; j < layout.flat_count; ++j) *plane++ = prim.interp.varying[layout.flat[j]];
    for (int j = 0; j < layout.smooth_count; ++j) *plane++ = prim.interp.varying[layout.smooth[j]];
  };
  bins_.add_record(use_slot(slot), prim.bounds, prim.edge.data(), prim.edge_count, PackedPrimitive::bytes(layout),
                   &expand_packed, write);
}

void triangle_primitive(const WindowVertex* const vin[3], const FixedCorner snapped[3], std::int64_t area, int height,
                        const raster::RasterState& state, const VaryingLayout& layout,
                        const std::array<float, 4>* coord_in, raster::EdgePrimitive& prim) {
  const WindowVertex* v[3] = {vin[0], vin[1], vin[2]};
  FixedCorner p[3] = {snapped[0], snapped[1], snapped[2]};
  const std::array<float, 4>* coord[3] = {coord_in, coord_in + 1, coord_in + 2};
  if (area < 0) {
    // llvmpipe (provoking vertex last) rotates a clockwise triangle to (v1, v0, v2).
    std::swap(p[0], p[1]);
    std::swap(v[0], v[1]);
    std::swap(coord[0], coord[1]);
  }

  triangle_edges(p, height, prim);
  const PlaneSetup plane(v[0]->x, v[0]->y_down, v[1]->x, v[1]->y_down, v[2]->x, v[2]->y_down);
  raster::Interpolants& in = prim.interp;
  in.z = plane(v[0]->z, v[1]->z, v[2]->z);
  const float oow[3] = {v[0]->oow, v[1]->oow, v[2]->oow};
  in.oow = layout.smooth_count > 0 ? plane(oow[0], oow[1], oow[2]) : constant_plane(1.0f);
  // Flat varyings from v[0]: assembly gave every vertex the provoking vertex's colours.
  layout_planes(
      layout.smooth_prefix, layout, plane, oow, [&](int j) { return v[0]->varying[layout.flat[j]]; },
      [&](int j, int i) { return v[i]->varying[layout.smooth[j]]; }, in);
  if (coord_in) {
    // Mesa's coverage coordinate is a generic input: perspective-correct whatever the
    // shade model.
    raster::CoverageInputs& cv = prim.coverage;
    const auto w = [&](int i) { return state.perspective ? v[i]->oow : 1.0f; };
    cv.oow = plane(w(0), w(1), w(2));
    for (std::size_t k = 0; k < 4; ++k)
      cv.coord[k] = plane((*coord[0])[k] * w(0), (*coord[1])[k] * w(1), (*coord[2])[k] * w(2));
  }
}

// A smooth-shaded triangle filled on both faces, binned as its vertices: the workers
// snap it, cull it and set it up (expand_whole_triangle), exactly as triangle() and
// fill_triangle() would have. Inline: triangle() calls it for most triangles.
inline void Setup::defer_whole_triangle(const WindowVertex* const v[3], const raster::Rect& bounds) {
  const WindowVertex* pv[3] = {v[0], v[1], v[2]};
  const float z_offset = s_.offset_fill ? polygon_offset(pv) : 0.0f;
  const auto write = [&](void* record) {
    auto* t = new (record) WholeTriangle;
    t->z_offset = z_offset;
    t->flags = s_.whole_flags;
    float* f = reinterpret_cast<float*>(t + 1);
    const VaryingLayout& layout = *s_.layout;
    // The common layouts: x, y_down, z, 1/w and the varyings are consecutive in
    // WindowVertex (copies of a constant size, inline).
    const auto copy_prefix = [&]<std::size_t N>(std::integral_constant<std::size_t, N>) {
      for (int i = 0; i < 3; ++i, f += 4 + N) std::memcpy(f, &v[i]->x, sizeof(float) * (4 + N));
    };
    if (layout.smooth_prefix == kVaryingColorA + 1)
      return copy_prefix(std::integral_constant<std::size_t, kVaryingColorA + 1>{});
    if (layout.smooth_prefix == kVaryingSecondaryB + 1)
      return copy_prefix(std::integral_constant<std::size_t, kVaryingSecondaryB + 1>{});
    for (int i = 0; i < 3; ++i) {
      std::memcpy(f, &v[i]->x, sizeof(float) * 4);  // x, y_down, z, 1/w
      f += 4;
      for (int j = 0; j < layout.smooth_count; ++j) *f++ = v[i]->varying[layout.smooth[j]];
    }
  };
  bins_.add_record(use_slot(s_.slot), bounds, nullptr, 3, s_.whole_bytes, &expand_whole_triangle, write);
}

// Smooth polygons keep their setup here (the coverage widening needs the edges);
// every other filled triangle leaves its planes to the workers (expand_triangle), which
// balances the threads: binning gets smaller records and the workers, idle otherwise
// while the application's thread transforms and sets up, compute the planes.
void Setup::fill_triangle(const WindowVertex* const v[3], const FixedCorner p[3], std::int64_t area,
                          float z_offset) {
  const int height = fb_.height();
  if (s_.polygon_smooth) {
    raster::EdgePrimitive& prim = new_primitive();
    triangle_primitive(v, p, area, height, s_.state, *s_.layout, nullptr, prim);
    prim.polygon_stipple = s_.polygon_stipple;
    prim.interp.z_offset = z_offset;
    antialias::widen_for_coverage(prim);
    return emit(prim, s_.slot);
  }
  const WindowVertex* w[3] = {v[0], v[1], v[2]};
  FixedCorner q[3] = {p[0], p[1], p[2]};
  if (area < 0) {
    std::swap(q[0], q[1]);
    std::swap(w[0], w[1]);
  }
  const raster::Rect bounds = gl_bounds(q, 3, height);
  // The edges only decide which of several tiles it covers.
  raster::EdgeFunction edges[3];
  if (!backend::TileBins::within_one_tile(bounds))
    for (int i = 0; i < 3; ++i) edges[i] = gl_edge(q[i], q[(i + 1) % 3], height);
  const std::size_t bytes = sizeof(DeferredTriangle) + sizeof(float) * static_cast<std::size_t>(s_.deferred_floats);
  const auto write = [&](void* record) {
    auto* t = new (record) DeferredTriangle;
    for (int i = 0; i < 3; ++i) {
      // Snapped positions of snappable vertices fit in 32 bits.
      t->corner[i][0] = static_cast<std::int32_t>(q[i].x);
      t->corner[i][1] = static_cast<std::int32_t>(q[i].y);
    }
    t->z_offset = z_offset;
    t->flags = (s_.polygon_stipple ? DeferredTriangle::kStipple : 0u) | s_.layout_flags;
    float* f = reinterpret_cast<float*>(t + 1);
    for (int i = 0; i < 3; ++i) *f++ = w[i]->x, *f++ = w[i]->y_down, *f++ = w[i]->z;
    const VaryingLayout& layout = *s_.layout;
    for (int j = 0; j < layout.flat_count; ++j) *f++ = w[0]->varying[layout.flat[j]];
    if (layout.smooth_count > 0) {
      for (int i = 0; i < 3; ++i) *f++ = w[i]->oow;
      for (int j = 0; j < layout.smooth_count; ++j)
        for (int i = 0; i < 3; ++i) *f++ = w[i]->varying[layout.smooth[j]];
    }
  };
  bins_.add_record(use_slot(s_.slot), bounds, edges, 3, bytes, &expand_triangle, write);
}

void Setup::smooth_quad(const antialias::Quad& quad, raster::CoverageKind kind) {
  for (const auto& t : quad.triangle) {
    const WindowVertex* v[3] = {&quad.corner[t[0]], &quad.corner[t[1]], &quad.corner[t[2]]};
    const std::array<float, 4> coord[3] = {quad.coord[t[0]], quad.coord[t[1]], quad.coord[t[2]]};
    bool ok = true;
    for (const WindowVertex* w : v) ok = ok && snappable(w->x, w->y_down);
    if (!ok) continue;
    FixedCorner p[3];
    const std::int64_t area = snap_triangle(v, p);
    if (area == 0) continue;
    raster::EdgePrimitive& prim = new_primitive();
    triangle_primitive(v, p, area, fb_.height(), s_.state, *s_.layout, coord, prim);
    prim.coverage.kind = kind;
    emit(prim, kind == raster::CoverageKind::point ? s_.point_slot : s_.slot);
  }
}

void Setup::line(const WindowVertex& v0, const WindowVertex& v1, bool restart_stipple) {
  if (restart_stipple) stipple_counter_ = 0.0f;
  if (s_.line_stipple) return stippled_line(v0, v1);
  line_segment(v0, v1);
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
    raster::Plane pl;
    const float d = va - vb;
    pl.dadx = d * grad_x * ooa;
    pl.dady = d * grad_y * ooa;
    pl.a0 = va - (pl.dadx * ox + pl.dady * oy);
    return pl;
  };
  raster::Interpolants& in = prim.interp;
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

// Points as llvmpipe draws GL's legacy (non-sprite) points (§ 3.3): a square of integer
// size around the pixel that contains the point, found from the position snapped
// without the half-pixel offset; every varying is the vertex's own.
void Setup::point(const WindowVertex& v) {
  if (!snappable(v.x, v.y_down)) return;
  const float requested = std::isfinite(v.point_size) ? std::min(v.point_size, kMaxPointSize) : 1.0f;
  if (s_.point_smooth)
    return smooth_quad(antialias::point_quad(v, antialias::point_radius(requested, s_.point_size_per_vertex)),
                       raster::CoverageKind::point);
  // Widths round half down to a whole number of pixels, at least one.
  const std::int64_t fixed = round_half_away(requested * static_cast<float>(kSubpixelOne));
  const std::int64_t size =
      std::max<std::int64_t>(kSubpixelOne, (fixed + kSubpixelOne / 2 - 1) & ~(kSubpixelOne - 1)) / kSubpixelOne;
  const std::int64_t x0 = round_half_away(v.x * static_cast<float>(kSubpixelOne));
  // The bottom-left fill convention moves y-down positions on a pixel boundary up a row.
  const std::int64_t y0 = round_half_away(v.y_down * static_cast<float>(kSubpixelOne)) - 1;
  std::int64_t col, row;  // first column and y-down row of the square
  if (size % 2 == 1) {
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
  const FixedCorner q[4] = {{l, t}, {l, b}, {r, b}, {r, t}};
  const int height = fb_.height();
  raster::EdgePrimitive& prim = new_primitive();
  prim.edge_count = 4;
  for (int i = 0; i < 4; ++i) prim.edge[i] = gl_edge(q[i], q[(i + 1) % 4], height);
  prim.bounds = gl_bounds(q, 4, height);
  raster::Interpolants& in = prim.interp;
  in.z = constant_plane(v.z);
  in.oow = constant_plane(1.0f);
  const VaryingLayout& layout = *s_.layout;
  for (int j = 0; j < layout.unused_count; ++j) in.varying[layout.unused[j]] = constant_plane(0.0f);
  for (int j = 0; j < layout.flat_count; ++j) in.varying[layout.flat[j]] = constant_plane(v.varying[layout.flat[j]]);
  for (int j = 0; j < layout.smooth_count; ++j) in.varying[layout.smooth[j]] = constant_plane(v.varying[layout.smooth[j]]);
  emit(prim, s_.point_slot);
}

}  // namespace mgl::setup
