// Per-fragment operations (GL 1.5 § 4.1) and the final colour write, one fragment at a
// time: the general walk's fragment pipeline. The stages that decide with integers are
// fragment/stages.hpp's, shared with the span walks (raster/span_kernel.inl), here on
// vectors of one lane.
#pragma once

#include "fragment/blend.hpp"
#include "fragment/stages.hpp"
#include "fragment/raster_state.hpp"
#include "surface/framebuffer.hpp"
#include "state/varyings.hpp"

#include <GL/gl.h>

#include <cstdint>

namespace mgl::fragment {

using Lane1 = std::int32_t __attribute__((vector_size(4)));
using ULane1 = std::uint32_t __attribute__((vector_size(4)));

inline bool depth_passes(GLenum func, std::uint32_t incoming, std::uint32_t stored) {
  return compare(func, ULane1{incoming}, ULane1{stored})[0] != 0;
}

// The fragment's colour after the stages of chapter 3 that compute it (texturing, the
// colour sum, fog: § 3.8-3.10), as RGBA8. `rgba` holds the varyings, the colour first;
// pack_rgba8 clamps (NaN to 0).
inline std::uint32_t fragment_color(const RasterState& state, const float* rgba) {
  // § 3.9 colour sum, as Mesa's fixed-function fragment program adds it: rgb only,
  // in float, clamped by the conversion to the buffer.
  if (state.color_sum)
    return pack_rgba8(rgba[kVaryingColorR] + rgba[kVaryingSecondaryR], rgba[kVaryingColorG] + rgba[kVaryingSecondaryG],
                      rgba[kVaryingColorB] + rgba[kVaryingSecondaryB], rgba[kVaryingColorA]);
  return pack_rgba8(rgba[0], rgba[1], rgba[2], rgba[3]);
}

// Runs one fragment through § 4.1 in order (alpha test, stencil test, depth test,
// blending or the logic op, the write masks) and writes it. `z` is window depth.
// Returns whether it passed the tests (what an occlusion query counts).
inline bool write_fragment(const RasterState& state, Framebuffer& fb, int x, int y, float z,
                           const float* rgba) {
  std::uint32_t color = fragment_color(state, rgba);
  if (state.alpha.enabled && !alpha_passes<Lane1>(state.alpha, ULane1{color})[0]) return false;
  const bool depth = state.choices.depth;
  std::uint32_t* zp = nullptr;
  std::uint32_t zi = 0;
  bool pass = true;
  if (depth) {
    zp = fb.depth_row(y) + x;
    zi = depth_to_fixed(z, fb.depth_max());
    pass = depth_passes(state.depth_func, zi, *zp);
  }
  if (state.stencil.enabled) {
    std::uint8_t* sp = fb.stencil_row(y) + x;
    Lane1 s{*sp};
    pass = stencil_depth(state.choices.stencil, Lane1{-1}, s, Lane1{pass ? -1 : 0})[0] != 0;
    *sp = static_cast<std::uint8_t>(s[0]);
  }
  if (!pass) return false;
  if (depth && state.depth_write) *zp = zi;
  std::uint32_t* cp = fb.color_row(y) + x;
  if (state.blend.enabled) color = blend_rgba8(state.blend, color, *cp);
  if (state.logic_op) color = logic_op(state.logic_op_mode, ULane1{color}, ULane1{*cp})[0];
  const std::uint32_t mask = state.color_write_mask;
  *cp = (color & mask) | (*cp & ~mask);
  return true;
}

}  // namespace mgl::fragment
