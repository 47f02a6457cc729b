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
struct DerivedState;
}

namespace mgl::tnl {

// `derived` is the context's validated state (state/validate.hpp): the combined matrix,
// the clip planes of each vertex's outcode, the lighting constants.
void transform(const Context& ctx, const DerivedState& derived, const VertexBatch& batch, std::vector<ClipVertex>& out);

}  // namespace mgl::tnl
