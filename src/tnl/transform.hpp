// Transform (GL 1.5 § 2.10-2.11): object coordinates to clip coordinates through the
// combined projection x modelview matrix, and the per-vertex colour (lit or not).
// Output goes into a reused array of ClipVertex.
#pragma once

#include "tnl/clip.hpp"
#include "tnl/clip_vertex.hpp"
#include "vertex/batch.hpp"

#include <vector>

namespace mgl {
struct Context;
}

namespace mgl::tnl {

// `planes` are the clip planes enabled, for each vertex's outcode.
void transform(const Context& ctx, const VertexBatch& batch, const ClipPlanes& planes, std::vector<ClipVertex>& out);

}  // namespace mgl::tnl
