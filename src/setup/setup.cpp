// Setup's state and its sink: the parameters derived at validation (derive_setup), the
// bins' state slots, and the record of primitives set up whole on the application's
// thread (PackedPrimitive: lines, points, smooth polygons), its writer and its reader.
// The primitive kinds are set up in triangle.cpp, line.cpp and point.cpp, on the
// fixed point of fixed_point.hpp and the planes of planes.hpp.
#include "setup/setup.hpp"

#include "fragment/blend.hpp"
#include "fragment/shade.hpp"
#include "fragment/snapshot.hpp"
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

void derive_setup(const Context& ctx, SetupState& s) {
  s = SetupState{};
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
  // not cut in x and y (tnl/clip.hpp) but llvmpipe keeps their fragments inside the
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
  const PolygonState::DrawnModes modes = poly.drawn_modes(ctx.enabled[GL_CULL_FACE]);
  s.front_mode = modes.front;
  s.back_mode = modes.back;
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
  s.line_stipple = ctx.enabled[GL_LINE_STIPPLE] && ctx.line.stipple_pattern != 0xFFFF;
  s.stipple_pattern = ctx.line.stipple_pattern;
  s.stipple_repeat = ctx.line.stipple_repeat;

  // Texturing and fog (fragment/shade.hpp) add their varyings, and take the colour sum
  // over: it comes after texturing (§ 3.9).
  std::shared_ptr<fragment::ShadeState> shade = fragment::shade_state(ctx, s.state.color_sum);
  const std::uint32_t layout_index =
      intern(shade ? varying_layout(s.state.flat_shading, s.state.color_sum, fragment::sampled_units(*shade), shade->fog,
                                    ctx.uniform_colors)
                   : varying_layout(s.state.flat_shading, s.state.color_sum, 0, false, ctx.uniform_colors));
  if (shade) {
    shade->layout = layout_index;
    fragment::derive_lanes(*shade);
    s.state.color_sum = false;
    s.state.shade.state = std::move(shade);
  }
  s.layout = &interned_varying_layout(layout_index);
  for (int j = 0; j < s.layout->smooth_count; ++j)
    s.reads_coordinates = s.reads_coordinates || s.layout->smooth[j] >= kVaryingTexCoord0;
  s.layout_flags = layout_flags(layout_index, *s.layout);
  // llvmpipe leaves polygon offset to Mesa's draw module, whose offset stage moves the
  // vertices, when its rasterizer state needs the module anyway (lp_state_rasterizer.c;
  // a stipple pattern of all ones is no stipple to Mesa).
  s.offset_in_draw = s.front_mode != GL_FILL || s.back_mode != GL_FILL || s.polygon_stipple || s.line_smooth ||
                     s.point_smooth || s.line_stipple;
  s.fill_covers_centres = s.front_mode == GL_FILL && s.back_mode == GL_FILL && !s.polygon_smooth;
  s.defer_whole = s.layout->flat_count == 0 && s.front_mode == GL_FILL && s.back_mode == GL_FILL && !s.two_side &&
                  !s.polygon_smooth && !(s.offset_fill && s.offset_in_draw);
  fragment::derive_choices(s.state, fb);
  derive_triangle_records(s);
}

Setup::Setup(Context& ctx, SetupState& s)
    : fb_(ctx.framebuffer), bins_(ctx.bins), s_(s), stipple_counter_(ctx.line_stipple_counter) {}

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

namespace {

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
  fragment::Plane z, oow;
  float z_offset;
  raster::CoverageInputs coverage;
  // Then the layout's planes: the flat ones, then the interpolated ones.
  static std::size_t bytes(const VaryingLayout& layout) {
    const std::size_t b = sizeof(PackedPrimitive) + sizeof(fragment::Plane) * static_cast<std::size_t>(layout.count());
    return (b + 7) & ~std::size_t{7};
  }
};

const raster::EdgePrimitive& expand_packed(const void* record, const fragment::RasterState&, int,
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
  fragment::Interpolants& in = prim.interp;
  in.z = t->z;
  in.oow = t->oow;
  in.z_offset = t->z_offset;
  const auto* plane = reinterpret_cast<const fragment::Plane*>(t + 1);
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
    auto* plane = reinterpret_cast<fragment::Plane*>(t + 1);
    for (int j = 0; j < layout.flat_count; ++j) *plane++ = prim.interp.varying[layout.flat[j]];
    for (int j = 0; j < layout.smooth_count; ++j) *plane++ = prim.interp.varying[layout.smooth[j]];
  };
  bins_.add_record(use_slot(slot), prim.bounds, prim.edge.data(), prim.edge_count, PackedPrimitive::bytes(layout),
                   &expand_packed, write);
}

bool Setup::reads_colors() const { return !s_.state.shade.state || fragment::reads_colors(*s_.state.shade.state); }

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
    triangle_primitive(v, p, area, fb_.height(), *s_.layout, coord, prim);
    prim.coverage.kind = kind;
    emit(prim, kind == raster::CoverageKind::point ? s_.point_slot : s_.slot);
  }
}

}  // namespace mgl::setup
