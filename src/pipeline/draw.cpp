#include "pipeline/draw.hpp"

#include "pipeline/validate.hpp"
#include "setup/feedback.hpp"
#include "setup/setup.hpp"
#include "state/context.hpp"
#include "tnl/assemble.hpp"
#include "tnl/clip.hpp"
#include "tnl/transform.hpp"

#include <cstddef>
#include <vector>

namespace mgl::pipeline {

namespace {

// Whether Mesa's draw module would run this batch through its pipeline stages rather
// than hand it straight to llvmpipe, which changes how it splits quads. Clipping counts
// only for the vertices of whole primitives: the draw module trims an incomplete last
// quad (draw_pt_trim_count) before it shades and clip-tests the vertices.
//
// llvmpipe hands polygon offset and two-sided colour selection to the draw module when
// its rasterizer state needs the module for something else (smooth points or lines, line
// stipple: lp_state_rasterizer.c), and then draw_need_pipeline runs filled triangles
// through the pipeline for them too. A stipple pattern of all ones is no stipple to Mesa
// (st_atom_rasterizer.c).
// Whether a vertex of the batch's primitives needs clipping, which runs the whole draw
// through Mesa's pipeline.
bool any_clipped(const VertexBatch& batch, const std::vector<ClipVertex>& v) {
  std::size_t n = batch.primitive_vertices();
  const std::size_t left_out = batch.mode == GL_QUADS ? n % 4 : batch.mode == GL_QUAD_STRIP ? n % 2 : 0;
  // An indexed batch holds the elements its indices name, each once: with no index left
  // out, they are the vertices to look at, in memory order (a third of the indices of a
  // mesh's triangles: mesh_1m 30.1 M -> 6.1 M instructions a frame).
  if (!batch.elements.empty() && left_out == 0) {
    for (const ClipVertex& c : v)
      if (tnl::needs_clipping(c)) return true;
    return false;
  }
  n -= left_out;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = batch.elements.empty() ? i : std::size_t(batch.elements[i]);
    if (k < v.size() && tnl::needs_clipping(v[k])) return true;
  }
  return false;
}

bool needs_draw_pipeline(const Context& ctx, const VertexBatch& batch, const std::vector<ClipVertex>& v) {
  const PolygonState::DrawnModes modes = ctx.polygon.drawn_modes(ctx.enabled[GL_CULL_FACE]);
  if (modes.front != GL_FILL || modes.back != GL_FILL) return true;
  if (ctx.enabled[GL_POLYGON_STIPPLE]) return true;
  const bool line_stipple = ctx.enabled[GL_LINE_STIPPLE] && ctx.line.stipple_pattern != 0xFFFF;
  if (line_stipple || ctx.enabled[GL_LINE_SMOOTH] || ctx.enabled[GL_POINT_SMOOTH]) {
    if (ctx.enabled[GL_POLYGON_OFFSET_FILL] || ctx.enabled[GL_POLYGON_OFFSET_LINE] ||
        ctx.enabled[GL_POLYGON_OFFSET_POINT])
      return true;
    if (ctx.enabled[GL_LIGHTING] && ctx.lighting.two_side) return true;
  }
  return any_clipped(batch, v);
}

}  // namespace

void draw_batch(Context& ctx, const VertexBatch& batch) {
  const std::size_t n = batch.primitive_vertices();
  // Unlit and smooth, a colour that is no varying of Mesa's draw is a constant of its
  // fragment program, exactly the current colour, where interpolating it (value/w over
  // 1/w) would round it: 0.9 drawn as 229 rather than 230 in 1,202 of eval_surface_modes'
  // 3,319 line pixels.
  unsigned uniform = 0;
  if (!ctx.enabled[GL_LIGHTING] && ctx.lighting.shade_model != GL_FLAT)
    uniform = (batch.color_varies || batch.color.per_vertex() ? 0u : 1u) |
              (batch.secondary_varies || batch.secondary_color.per_vertex() ? 0u : 2u);
  if (uniform != ctx.uniform_colors) [[unlikely]] {
    ctx.uniform_colors = uniform;
    ctx.dirty |= dirty::kRaster;
  }
  DerivedState& derived = validate(ctx);
  if (n == 0 || !ctx.framebuffer.attached()) return;
  static thread_local tnl::AssemblyVertices v;
  tnl::transform(ctx, derived.vertex, batch, v.clip);
  const tnl::ClipPlanes& planes = derived.vertex.planes;
  const bool flat = ctx.lighting.shade_model == GL_FLAT;
  // The primitive sink: setup and rasterization, or selection and feedback (§ 5.2, 5.3).
  if (ctx.render_mode.mode != GL_RENDER) [[unlikely]] {
    setup::FeedbackSink sink(ctx);
    // Feedback vertices carry every varying.
    const tnl::ViewportTransform viewport(ctx);
    // Mesa's draw module always runs its pipeline here, which splits quads along q1-q3.
    const bool unclipped = flat && sink.flat_shades_unclipped();
    const tnl::Flat f{flat, unclipped, unclipped};
    return tnl::assemble_into(sink, planes, viewport, batch, v, f, true);
  }
  setup::Setup setup(ctx, derived.setup);
  // Only independent quads split by it (a pass over every vertex otherwise wasted).
  // llvmpipe's own split of non-indexed quads (lp_setup_draw_arrays) is along q0-q2 only
  // when no input is interpolated as a constant; flat shading takes the q1-q3 split when
  // the fragment shader reads a colour (a texture that replaces it leaves none to read).
  // glRect is a quad to Mesa (its _mesa_Rectf and the list compiler's save_Rectf).
  // Quad strips split the same both ways, but emit their two triangles in another order.
  const bool quads = batch.mode == GL_QUADS || batch.rect;
  const bool triangles = batch.mode >= GL_TRIANGLES;
  const bool draw_pipeline = triangles && needs_draw_pipeline(ctx, batch, v.clip);
  const bool pipeline = (quads && (batch.indexed || (flat && setup.reads_colors()) || draw_pipeline)) ||
                        (batch.mode == GL_QUAD_STRIP && draw_pipeline);
  if (triangles) setup.set_triangle_pipeline(draw_pipeline);
  // Under line stipple, whether the draw's triangles and points pass Mesa's stipple stage.
  if (setup.line_stipple()) {
    if (batch.mode == GL_POINTS)
      setup.set_draw_pipeline(ctx.enabled[GL_POINT_SMOOTH] || any_clipped(batch, v.clip));
    else if (batch.mode >= GL_TRIANGLES)
      setup.set_draw_pipeline(pipeline || draw_pipeline);
  }
  tnl::assemble_into(setup, planes, derived.viewport, batch, v, tnl::Flat{flat, flat, flat}, pipeline);
}

PieceCarry piece_carry(GLenum mode, bool line_stipple) {
  switch (mode) {
    case GL_POINTS:
    case GL_LINES:
    case GL_TRIANGLES:
    case GL_QUADS: return {true, false, 0};  // whole primitives only, by kPieceVertices
    case GL_TRIANGLE_STRIP:
    case GL_QUAD_STRIP: return {true, false, 2};
    case GL_TRIANGLE_FAN: return {true, true, 1};
    // The stipple pattern runs on along the strip inside one Setup: unsplit.
    case GL_LINE_STRIP: return {!line_stipple, false, 1};
    default: return {};  // loops and polygons close on their first vertex: unsplit
  }
}

void draw_pending_vertices(Context& ctx) {
  ctx.batch_pending = false;
  draw_batch(ctx, ctx.batch);
  // glMaterial between glBegin and glEnd lit the vertices after it; now it is current.
  for (const MaterialChange& c : ctx.batch.material_changes) set_material(ctx.lighting.material, c.mask, c.value);
  if (!ctx.batch.material_changes.empty()) ctx.dirty |= dirty::kLighting;
  ctx.batch.clear();
}

namespace {
// `constant_color`: the vertices drawn all take the colour of the first.
void draw_leading(Context& ctx, std::size_t whole, bool constant_color) {
  VertexBatch& b = ctx.batch;
  static thread_local VertexBatch rest;
  rest.clear();
  rest.mode = b.mode;
  rest.append(b, whole, b.size());
  b.truncate(whole);
  if (constant_color && whole > 0) b.color.set_constant(glm::vec4(b.color[0]));
  draw_batch(ctx, b);
  b.keep(false, 0);
  b.append(rest, 0, rest.size());
}
}  // namespace

void draw_leading_vertices(Context& ctx, std::size_t whole) { draw_leading(ctx, whole, false); }

void draw_leading_without_color(Context& ctx, std::size_t k) {
  VertexBatch& b = ctx.batch;
  b.color_varies = false;
  draw_leading(ctx, k, true);
  b.color_varies = true;
}

}  // namespace mgl::pipeline
