// The batch driver: runs a batch of vertices down the pipeline in data-flow order, above
// every stage it calls. It validates the state (pipeline/validate.hpp), transforms and
// lights the vertices (tnl/transform.hpp), and hands them through primitive assembly
// and clipping (tnl/assemble.hpp, tnl/clip.hpp) to the render mode's primitive sink:
// setup and rasterization (setup/setup.hpp) under GL_RENDER, selection and feedback
// (setup/feedback.hpp) otherwise. glEnd, the array draws and display lists call it.
#pragma once

#include "vertex/batch.hpp"

namespace mgl {
struct Context;
}

namespace mgl::pipeline {

void draw_batch(Context& ctx, const VertexBatch& batch);

}  // namespace mgl::pipeline
