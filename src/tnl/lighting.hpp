// Lighting (GL 1.5 § 2.14.1-2.14.3): the colours of a batch's vertices from their
// normals, the light sources, the light model and the materials, computed as Mesa's
// fixed-function vertex program computes them on llvmpipe (see lighting.cpp).
#pragma once

#include "tnl/clip_vertex.hpp"
#include "vertex/batch.hpp"

#include <vector>

namespace mgl {
struct Context;
}

namespace mgl::tnl {

// Writes the lit front colours (primary, and secondary under
// GL_SEPARATE_SPECULAR_COLOR) of every vertex of `batch` into `out`, and the back
// colours too under two-sided lighting; clamped to [0, 1]. `out` already holds the
// batch's clip positions.
void light_vertices(const Context& ctx, const VertexBatch& batch, std::vector<ClipVertex>& out);

// pow(x, y) as llvmpipe computes it: exp2(y * log2(x)) with gallivm's polynomial
// approximations, and 0 for x == 0.
float llvmpipe_pow(float x, float y);

}  // namespace mgl::tnl
