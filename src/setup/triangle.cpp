// Triangles (GL 1.5 § 3.5): facing, culling, polygon mode and offset on the
// application's thread, and the two records of a filled triangle with their writers and
// readers: WholeTriangle (binned as its vertices, snapped and culled by the worker) and
// DeferredTriangle (snapped here, its planes set up by the worker). llvmpipe's
// lp_setup_tri.c and Mesa's draw_pipe_offset.c and draw_pipe_unfilled.c step for step.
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
const raster::EdgePrimitive& expand_triangle(const void* record, const fragment::RasterState&, int height,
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
  prim.bounds = centre_bounds(p, 3, height);
  if (prim.bounds.x0 >= prim.bounds.x1 || prim.bounds.y0 >= prim.bounds.y1) return prim;
  prim.polygon_stipple = (t->flags & DeferredTriangle::kStipple) != 0;
  prim.coverage.kind = raster::CoverageKind::none;
  fragment::Interpolants& in = prim.interp;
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
const raster::EdgePrimitive& expand_whole_triangle(const void* record, const fragment::RasterState&, int height,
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
  prim.bounds = centre_bounds(p, 3, height);
  if (prim.bounds.x0 >= prim.bounds.x1 || prim.bounds.y0 >= prim.bounds.y1) return prim;
  prim.polygon_stipple = (t->flags & WholeTriangle::kStipple) != 0;
  prim.coverage.kind = raster::CoverageKind::none;
  fragment::Interpolants& in = prim.interp;
  const PlaneSetup plane(v[0][0], v[0][1], v[1][0], v[1][1], v[2][0], v[2][1]);
  in.z = plane(v[0][2], v[1][2], v[2][2]);
  in.z_offset = t->z_offset;
  in.oow = plane(v[0][3], v[1][3], v[2][3]);
  const float oow[3] = {v[0][3], v[1][3], v[2][3]};
  layout_planes(
      prefix, layout, plane, oow, [](int) { return 0.0f; }, [&](int j, int i) { return v[i][4 + j]; }, in);
  return prim;
}

}  // namespace

// The sizes and flags of the triangle records under `s`'s layout and polygon state.
void derive_triangle_records(SetupState& s) {
  s.deferred_floats = deferred_floats(*s.layout);
  s.whole_bytes = sizeof(WholeTriangle) + sizeof(float) * static_cast<std::size_t>(3 * (4 + s.layout->smooth_count));
  s.whole_flags = (s.polygon_stipple ? WholeTriangle::kStipple : 0u) | (s.cull_front ? WholeTriangle::kCullFront : 0u) |
                  (s.cull_back ? WholeTriangle::kCullBack : 0u) | (s.front_is_ccw ? WholeTriangle::kFrontIsCcw : 0u) |
                  s.layout_flags;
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

// The offset of Mesa's draw module (draw_pipe_offset.c, do_offset_tri), from the edges
// v0 - v2 and v1 - v2 and the determinant its cull stage computed from them.
float Setup::draw_polygon_offset(const WindowVertex* v[3]) const {
  const float ex = v[0]->x - v[2]->x, ey = v[0]->y_down - v[2]->y_down, ez = v[0]->z - v[2]->z;
  const float fx = v[1]->x - v[2]->x, fy = v[1]->y_down - v[2]->y_down, fz = v[1]->z - v[2]->z;
  const float inv_det = 1.0f / (ex * fy - ey * fx);
  const float a = ey * fz - ez * fy, b = ez * fx - ex * fz;
  const float dzdx = std::fabs(a * inv_det), dzdy = std::fabs(b * inv_det);
  const float offset = s_.offset_units + std::max(dzdx, dzdy) * s_.offset_factor;
  return std::isfinite(offset) ? offset : 0.0f;
}

void Setup::set_triangle_pipeline(bool pipeline) {
  const bool offset = s_.offset_in_draw && (s_.offset_fill || s_.offset_line || s_.offset_point);
  const bool needs_det = s_.front_mode != GL_FILL || s_.back_mode != GL_FILL || offset || (s_.offset_in_draw && s_.two_side);
  draw_facing_ = pipeline && (needs_det || s_.cull_front || s_.cull_back);
}

void Setup::triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2, const bool edge[3],
                     bool restart_stipple) {
  const WindowVertex* v[3] = {&v0, &v1, &v2};
  float det = 0.0f;
  if (draw_facing_) {
    // draw_pipe_cull.c: e = v0 - v2, f = v1 - v2; negative is counter-clockwise in its
    // y-down window space, and a zero determinant is a back face to culling.
    const float ex = v0.x - v2.x, ey = v0.y_down - v2.y_down, fx = v1.x - v2.x, fy = v1.y_down - v2.y_down;
    det = ex * fy - ey * fx;
    if (!std::isfinite(det)) return;
    const bool front = det != 0.0f && (det < 0.0f) == s_.front_is_ccw;
    if (front ? s_.cull_front : s_.cull_back) return;
  }
  raster::Rect bounds;
  bool may_hold_centre;
  if (!snappable_bounds(v0, v1, v2, fb_.height(), bounds, may_hold_centre)) return;
  // A triangle filled on both faces that holds no pixel centre draws nothing (unless
  // the stipple stage sees it, which it restarts; smooth polygons cover more).
  if (!may_hold_centre && s_.fill_covers_centres && !stipple_resets_) return;
  // Within one tile the edges are not needed for binning and the workers do
  // everything from snapping on.
  // (Not when the stipple stage sees the triangles: culled ones do not restart it.)
  if (s_.defer_whole && !stipple_resets_ && backend::TileBins::within_one_tile(bounds))
    return defer_whole_triangle(v, bounds);
  snapped_triangle(v, edge, restart_stipple, det);
}

void Setup::snapped_triangle(const WindowVertex* const v[3], const bool edge[3], bool restart_stipple, float det) {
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
  bool front = ccw == s_.front_is_ccw;
  bool back_colors = !front;
  if (draw_facing_) {
    // The draw module's facing (set_triangle_pipeline): the unfilled stage takes a zero
    // determinant for clockwise, the two-side stage (when llvmpipe leaves two-sided
    // colours to the module) for a front face.
    const bool snapped_front = front;
    front = (det < 0.0f) == s_.front_is_ccw;
    if (s_.offset_in_draw) back_colors = det != 0.0f && !front;
    const GLenum mode = front ? s_.front_mode : s_.back_mode;
    if (mode == GL_FILL && (snapped_front ? s_.cull_front : s_.cull_back)) {
      if (stipple_resets_) stipple_counter_ = 0.0f;  // the stipple stage saw it before llvmpipe culled it
      return;
    }
  } else if (front ? s_.cull_front : s_.cull_back) {
    return;
  }
  if (s_.two_side && back_colors) {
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
  // stipple_reset_tri and stipple_reset_point; set_draw_pipeline): a filled face or a
  // face's corner drawn between the edges of one polygon restarts the pattern of the
  // edges after it.
  if (mode == GL_FILL) {
    if (stipple_resets_) stipple_counter_ = 0.0f;
    if (area == 0) return;
    if (!s_.offset_fill || !s_.offset_in_draw)
      return fill_triangle(v, p, area, s_.offset_fill ? polygon_offset(v) : 0.0f);
    // The draw module's offset stage moves and clamps each vertex's z (then llvmpipe
    // interpolates them); the corners stay where they were snapped.
    const float offset = draw_polygon_offset(v);
    const WindowVertex o[3] = {offset_z(v0, offset), offset_z(v1, offset), offset_z(v2, offset)};
    const WindowVertex* const ov[3] = {&o[0], &o[1], &o[2]};
    return fill_triangle(ov, p, area, 0.0f);
  }
  const bool use_offset = mode == GL_LINE ? s_.offset_line : s_.offset_point;
  const float offset = use_offset ? draw_polygon_offset(v) : 0.0f;
  const WindowVertex o[3] = {offset_z(v0, offset), offset_z(v1, offset), offset_z(v2, offset)};
  if (mode == GL_LINE) {
    if (restart_stipple && s_.line_stipple) stipple_counter_ = 0.0f;
    // Mesa's unfilled stage draws the closing edge first.
    if (edge[2]) line(o[2], o[0], false);
    if (edge[0]) line(o[0], o[1], false);
    if (edge[1]) line(o[1], o[2], false);
  } else {
    for (int i = 0; i < 3; ++i)
      if (edge[i]) point(o[i]);
  }
}

void triangle_primitive(const WindowVertex* const vin[3], const FixedCorner snapped[3], std::int64_t area, int height,
                        const VaryingLayout& layout, const std::array<float, 4>* coord_in,
                        raster::EdgePrimitive& prim) {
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
  fragment::Interpolants& in = prim.interp;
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
    const auto w = [&](int i) { return v[i]->oow; };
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
    triangle_primitive(v, p, area, height, *s_.layout, nullptr, prim);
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

}  // namespace mgl::setup
