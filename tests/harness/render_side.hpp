// The two compilations of render_side.cpp, declared side-neutrally: one renders through
// miniGL's OSMesa API, the other through Mesa's. harness.cpp dispatches on Side.
#pragma once

#include "harness.hpp"

namespace mgl::harness {

namespace minigl_side {
bool render(SceneFn fn, const SceneParams& params, const RenderConfig& config, Image& out);
}

namespace mesa_side {
bool render(SceneFn fn, const SceneParams& params, const RenderConfig& config, Image& out);
}

}  // namespace mgl::harness
