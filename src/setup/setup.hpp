// Primitive setup: from clipped vertices to back-end primitives (GL 1.5 § 2.11 and
// § 3.3-3.5). Perspective division and the viewport transform, facing and culling,
// polygon mode and offset, line stipple, fixed-point snapping with the fill rule, and
// plane equations for interpolation: by primitive kind in triangle.cpp, line.cpp and
// point.cpp, on fixed_point.hpp and planes.hpp; each record binned for the workers has
// its writer and its reader in the file of its primitive kind.
//
// One Setup is made per batch; it draws with the SetupState derived at validation,
// which holds the RasterState snapshot its primitives are drawn with.
#pragma once

#include "raster/primitives.hpp"
#include "setup/antialias.hpp"
#include "setup/fixed_point.hpp"
#include "setup/window_vertex.hpp"

#include <GL/gl.h>

#include <array>
#include <cstddef>
#include <cstdint>

namespace mgl {
struct Context;
struct VaryingLayout;
}
namespace mgl::backend {
class TileBins;
}

namespace mgl::setup {

// The pixels fragments may reach: the drawable, within the viewport if asked (drawing)
// or not (glClear), within the scissor box when the scissor test is on.
raster::Rect window_rect(const Context& ctx, bool within_viewport);

// Setup's parameters of a draw: derived from the state at validation
// (pipeline/validate.hpp) and shared by every piece of every draw until the state changes.
// `slot` and `point_slot` intern the snapshot per submission: the pieces and draws of an
// unchanged state name the slot of the first, without comparing or copying it again.
struct BinSlot {
  raster::Rect clip;        // the pixels the primitives' fragments may reach
  std::uint32_t index = 0;  // in the bins ...
  std::uint64_t epoch = 0;  // ... valid while the bins' epoch is this one
};

struct SetupState {
  fragment::RasterState state;
  // Lines and polygons stay inside the viewport; points only inside the drawable and
  // the scissor box (see derive_setup).
  BinSlot slot, point_slot;
  bool cull_front = false, cull_back = false;
  bool front_is_ccw = true;
  GLenum front_mode = GL_FILL, back_mode = GL_FILL;
  bool offset_fill = false, offset_line = false, offset_point = false;
  bool offset_in_draw = false;  // the draw module's offset stage, not llvmpipe's setup
  float offset_factor = 0.0f, offset_units = 0.0f;  // units already scaled to depth values
  bool polygon_stipple = false;
  bool two_side = false;  // two-sided lighting: back-facing polygons take the back colours
  bool reads_coordinates = false;  // the layout holds texture or fog coordinates
  bool polygon_smooth = false, line_smooth = false, point_smooth = false;
  bool point_size_per_vertex = false;  // distance attenuation gives each vertex its size
  float smooth_line_width = 1.0f;
  int line_width = 1;  // aliased width in pixels
  bool line_stipple = false;  // enabled with a pattern other than 0xFFFF (no stipple to Mesa)
  GLushort stipple_pattern = 0xFFFF;
  int stipple_repeat = 1;
  // The varyings the primitives carry and how they interpolate (interned: records name
  // it in their flags), and the floats of a deferred triangle.
  const VaryingLayout* layout = nullptr;
  std::uint32_t layout_flags = 0;
  int deferred_floats = 0;
  bool fill_covers_centres = false;  // every triangle is filled, covering pixel centres only
  bool defer_whole = false;  // triangles within one tile go to the workers unsnapped
  // The size of those records and the state they carry (WholeTriangle::flags).
  std::size_t whole_bytes = 0;
  std::uint32_t whole_flags = 0;
};

// The parameters of the context's state as it stands (setup.cpp), and the sizes and
// flags of the triangle records under them (triangle.cpp).
void derive_setup(const Context& ctx, SetupState& out);
void derive_triangle_records(SetupState& s);

class Setup {
 public:
  // Draws with `s`, the parameters validation derived (pipeline/validate.hpp), into the
  // context's bins.
  Setup(Context& ctx, SetupState& s);

  // Vertices are in the order the application gave them. `edge` flags the edge that
  // starts at each vertex (for GL_LINE and GL_POINT polygon modes). Under flat shading
  // assembly has already given every vertex the provoking vertex's varyings.
  // `restart_stipple` marks the first triangle of a primitive, where the line stipple
  // pattern of its outline starts again.
  void triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2, const bool edge[3],
                bool restart_stipple);
  // A line segment; `restart_stipple` restarts the stipple pattern at its first vertex.
  void line(const WindowVertex& v0, const WindowVertex& v1, bool restart_stipple);
  void point(const WindowVertex& v);
  // Whether the draw runs through Mesa's draw pipeline (for triangles: an unfilled face,
  // polygon stipple, offset or two-sided lighting left to the module, or a vertex that
  // needs clipping; for points: smooth points or clipping), where each triangle and
  // point that passes the stipple stage restarts its pattern (stipple_reset_tri and
  // stipple_reset_point). Only matters, and only set, under line stipple.
  void set_draw_pipeline(bool pipeline) { stipple_resets_ = pipeline && s_.line_stipple; }
  // Whether a draw's triangles run through Mesa's draw pipeline (as above), where its cull
  // stage gives each triangle (each piece of a clipped one too) a determinant in floating
  // point, from which the unfilled stage takes the face's polygon mode, the two-side
  // stage its colours and the cull stage its culling; llvmpipe's setup then culls the
  // filled ones again by the sign of their snapped area. The stage runs when culling is
  // on or a later stage needs the determinant (draw_pipe_validate.c).
  void set_triangle_pipeline(bool pipeline);
  bool line_stipple() const { return s_.line_stipple; }

  const fragment::RasterState& state() const { return s_.state; }
  // Whether the draw's fragments read a flat-shaded input (fragment::reads_colors).
  bool reads_colors() const;

 private:
  // `snapped` are v's positions in fixed point and `area` their signed area (nonzero).
  // The rest of triangle() once the facing is known and the face's colours chosen.
  void faced_triangle(const WindowVertex* const v[3], const FixedCorner (&p)[3], std::int64_t area, bool front,
                      const bool edge[3], bool restart_stipple);
  // triangle() for a triangle not deferred whole: snapped, faced and culled here.
  // `det` is the draw module's determinant when draw_facing_.
  void snapped_triangle(const WindowVertex* const v[3], const bool edge[3], bool restart_stipple, float det);
  void defer_whole_triangle(const WindowVertex* const v[3], const raster::Rect& bounds);
  void fill_triangle(const WindowVertex* const v[3], const FixedCorner snapped[3], std::int64_t area, float z_offset);
  void stippled_line(const WindowVertex& v0, const WindowVertex& v1);
  void line_segment(const WindowVertex& v0, const WindowVertex& v1);
  // An antialiased line or point: the quad antialias.cpp makes of it, drawn as its two
  // triangles with coverage.
  void smooth_quad(const antialias::Quad& quad, raster::CoverageKind kind);
  float polygon_offset(const WindowVertex* v[3]) const;
  float draw_polygon_offset(const WindowVertex* v[3]) const;
  std::uint32_t use_slot(BinSlot& slot);  // adds the slot to the bins unless they hold it already
  void emit(const raster::EdgePrimitive& prim, BinSlot& slot);
  // The primitive the application's thread sets up next, before emit(): reused, as
  // value-initializing its 40 varying planes for every line cost more than setting it up.
  // Fields outside the header below are set by each primitive's setup as its layout needs.
  raster::EdgePrimitive& new_primitive() {
    prim_.polygon_stipple = false;
    prim_.coverage.kind = raster::CoverageKind::none;
    prim_.interp.z_offset = 0.0f;
    return prim_;
  }
  raster::EdgePrimitive prim_;

  Framebuffer& fb_;
  backend::TileBins& bins_;
  SetupState& s_;
  float& stipple_counter_;       // the context's line_stipple_counter
  bool stipple_resets_ = false;  // see set_draw_pipeline
  bool draw_facing_ = false;     // see set_triangle_pipeline
};

}  // namespace mgl::setup
