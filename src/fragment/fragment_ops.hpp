// Per-fragment operations (GL 1.5 § 4.1) and the final colour write. Called by every
// rasterizer for each fragment it produces, in primitive order.
#pragma once

#include "fragment/blend.hpp"
#include "raster/raster_state.hpp"
#include "surface/framebuffer.hpp"
#include "tnl/clip_vertex.hpp"

#include <GL/gl.h>

#include <cstdint>

namespace mgl::fragment {

inline bool depth_passes(GLenum func, std::uint32_t incoming, std::uint32_t stored) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return incoming < stored;
    case GL_EQUAL: return incoming == stored;
    case GL_LEQUAL: return incoming <= stored;
    case GL_GREATER: return incoming > stored;
    case GL_NOTEQUAL: return incoming != stored;
    case GL_GEQUAL: return incoming >= stored;
    default: return true;  // GL_ALWAYS
  }
}

// Depth-tests, blends and writes one fragment through the colour write mask. `z` is
// window depth; `rgba` the varyings, the colour first, which pack_rgba8 clamps (NaN to 0).
inline void write_fragment(const raster::RasterState& state, Framebuffer& fb, int x, int y, float z,
                           const float* rgba) {
  if (state.depth_test && fb.has_depth()) {
    std::uint32_t* zp = fb.depth_row(y) + x;
    const std::uint32_t zi = raster::depth_to_fixed(z, fb.depth_max());
    if (!depth_passes(state.depth_func, zi, *zp)) return;
    if (state.depth_write) *zp = zi;
  }
  std::uint32_t* cp = fb.color_row(y) + x;
  // § 3.9 colour sum, as Mesa's fixed-function fragment program adds it: rgb only,
  // in float, clamped by the conversion to the buffer.
  std::uint32_t color = state.color_sum
                            ? pack_rgba8(rgba[kVaryingColorR] + rgba[kVaryingSecondaryR],
                                         rgba[kVaryingColorG] + rgba[kVaryingSecondaryG],
                                         rgba[kVaryingColorB] + rgba[kVaryingSecondaryB], rgba[kVaryingColorA])
                            : pack_rgba8(rgba[0], rgba[1], rgba[2], rgba[3]);
  if (state.blend.enabled) color = blend_rgba8(state.blend, color, *cp);
  const std::uint32_t mask = state.color_write_mask;
  *cp = (color & mask) | (*cp & ~mask);
}

}  // namespace mgl::fragment
