// Transform (GL 1.5 § 2.10-2.11): object coordinates to clip coordinates through the
// combined projection x modelview matrix, and the per-vertex colour (lit or not).
// Output goes into a reused array of ClipVertex.
#pragma once

#include "tnl/clip.hpp"
#include "tnl/clip_vertex.hpp"
#include "tnl/lighting.hpp"
#include "vertex/batch.hpp"

#include <glm/mat4x4.hpp>

#include <vector>

namespace mgl {
struct Context;
}

namespace mgl::tnl {

// What the vertex stages read of the state, derived at validation
// (pipeline/validate.hpp): the combined projection x modelview matrix, in float as
// Mesa's fixed-function program multiplies by it; the enabled user clip planes in clip
// coordinates, for each vertex's outcode; the lighting constants, while lighting is on.
struct VertexConstants {
  glm::mat4 mvp{1.0f};
  ClipPlanes planes;
  LightingConstants lighting;
};

void transform(const Context& ctx, const VertexConstants& constants, const VertexBatch& batch,
               std::vector<ClipVertex>& out);

}  // namespace mgl::tnl
