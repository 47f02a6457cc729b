// Primitive assembly (GL 1.5 § 2.6.1, table 2.2): groups the transformed vertices of a
// batch into points, line segments and triangles by the batch's mode, decides each
// primitive's provoking vertex and edge flags, and hands them to the clipper.
//
// Quads, quad strips and polygons are split into triangles the way Mesa splits them,
// so that smooth shading across the split agrees with it.
#pragma once

#include "vertex/batch.hpp"

namespace mgl {
struct Context;
}

namespace mgl::tnl {

// Runs a batch through transform, assembly and clipping into setup and rasterization.
void draw_batch(Context& ctx, const VertexBatch& batch);

}  // namespace mgl::tnl
