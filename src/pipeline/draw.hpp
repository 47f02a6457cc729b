// The batch driver: runs a batch of vertices down the pipeline in data-flow order, above
// every stage it calls. It validates the state (pipeline/validate.hpp), transforms and
// lights the vertices (tnl/transform.hpp), and hands them through primitive assembly
// and clipping (tnl/assemble.hpp, tnl/clip.hpp) to the render mode's primitive sink:
// setup and rasterization (setup/setup.hpp) under GL_RENDER, selection and feedback
// (setup/feedback.hpp) otherwise. glEnd, the array draws and display lists call it.
#pragma once

#include "state/vertex_batch.hpp"

#include <GL/gl.h>

#include <cstddef>

namespace mgl {
struct Context;
}

namespace mgl::pipeline {

void draw_batch(Context& ctx, const VertexBatch& batch);

// Immediate mode keeps the vertices of a finished glBegin/glEnd pair of independent
// primitives pending in the context's batch, so that the next pair of the same mode
// continues the same batch (Mesa's vbo module merges such pairs into one draw; the split
// of a quad depends on it). Any command that may not appear between glBegin and glEnd
// ends the batch first (api/entry.hpp's context_outside_begin_end): this draws what is
// pending, makes the batch's last glMaterial current and empties the batch.
void draw_pending_vertices(Context& ctx);

// A long glBegin/glEnd goes to draw_batch in pieces of kPieceVertices vertices (a
// multiple of every primitive's vertex count, and even, so that pieces of strips keep
// their winding parity). Each piece passes on to the next vertex 0 (`keep_first`) and
// its last `keep_last` vertices: those the primitives continuing past it still need.
// Modes that do not `split` go whole (api/begin_end.cpp; the array draws and display
// lists cut their pieces by the same rule).
inline constexpr std::size_t kPieceVertices = 1020;
struct PieceCarry {
  bool split = false;
  bool keep_first = false;
  std::size_t keep_last = 0;
};
PieceCarry piece_carry(GLenum mode, bool line_stipple);

// Between glBegin and glEnd: draws the batch's first `whole` vertices (whole primitives
// of an independent mode) and keeps the rest in the batch, as Mesa's vbo module draws the
// vertices stored before its vertex format changes (api/begin_end.cpp).
void draw_leading_vertices(Context& ctx, std::size_t whole);
// draw_leading_vertices with the colour as a constant, that of the first vertex, and the
// rest's colour varying: what Mesa draws when a colour first comes after `k` vertices
// (immediate mode and display lists, lists/compiler.cpp).
void draw_leading_without_color(Context& ctx, std::size_t k);

}  // namespace mgl::pipeline
