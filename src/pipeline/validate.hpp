// State derived at validation, before a draw's vertices go down the pipeline: what the
// stages would otherwise re-derive from the live context for every piece of a draw.
// Entry points mark the attribute groups they change (state/dirty.hpp); validate()
// recomputes the derived values of the dirty groups only, so that the pieces of a draw,
// and the draws between two state changes, share one DerivedState.
//
// Validation sits above the stages it derives state for: the vertex stages' constants
// (tnl), the viewport transform, and setup's parameters with the raster state snapshot
// and the varying layout (state/varyings.hpp). The batch driver (pipeline/draw.hpp)
// hands each stage its part.
#pragma once

#include "setup/setup.hpp"
#include "state/dirty.hpp"
#include "tnl/transform.hpp"
#include "tnl/viewport.hpp"

namespace mgl {

struct Context;

// What the stages read of the state, derived from it.
struct DerivedState {
  // dirty::kTransform: the combined matrix and the clip-space user planes; kLighting and
  // kTransform, while lighting is on: the lighting constants.
  tnl::VertexConstants vertex;
  // dirty::kRaster and kViewport: setup's parameters, the RasterState snapshot (with the
  // fragment key's state and the texture and fog state) and the varying layout; the
  // viewport transform, which gives window vertices only the varyings setup reads.
  setup::SetupState setup;
  tnl::ViewportTransform viewport;
};

// The derived state of the context's state as it stands: recomputes the dirty groups.
// Called before every draw (pipeline::draw_batch, glBitmap, glDrawPixels); the same object
// until the context is destroyed.
DerivedState& validate(Context& ctx);

// Drops the derived state's references to texture images (marking it dirty): called
// before a texture image is modified in place, which it is only when nothing but its
// object holds it (texture/image.hpp), and when textures are deleted.
void release_images(Context& ctx);

}  // namespace mgl
