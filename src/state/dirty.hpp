// The attribute groups whose derived state (pipeline/validate.hpp) validation recomputes.
// An entry point that changes state of a group sets its bit in Context::dirty
// (api::context_changing); validation, before a draw, recomputes only the groups whose
// bits are set and clears them. glPopAttrib, glEnable/glDisable and a new drawable set
// them all; display lists replay the same entry points, so they set the same bits.
#pragma once

#include <cstdint>

namespace mgl::dirty {

// The modelview, projection and texture matrices and the user clip planes: the combined
// matrix, the clip-space planes, the matrices' Mesa flags, the normal matrix.
inline constexpr std::uint32_t kTransform = 1u << 0;
// Light sources, the light model and the materials: the light-material products, the
// scene colours and what each light contributes independently of the vertex.
inline constexpr std::uint32_t kLighting = 1u << 1;
// The viewport, the depth range and the scissor box: the viewport transform and the
// rectangles fragments may reach.
inline constexpr std::uint32_t kViewport = 1u << 2;
// Everything rasterization and the fragment operations read (polygon, line and point
// state, shading, texturing, fog, the per-fragment tests, blending, masks, the draw
// buffer, the active query): the RasterState snapshot, its varying layout and setup's
// parameters.
inline constexpr std::uint32_t kRaster = 1u << 3;
inline constexpr std::uint32_t kAll = kTransform | kLighting | kViewport | kRaster;

}  // namespace mgl::dirty
