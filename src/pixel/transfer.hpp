// The pixel transfer operations of GL 1.5 § 3.6.5 on pixels already converted to float
// RGBA, stencil indices or depths, in Mesa's order and arithmetic (main/pixeltransfer.c,
// on the CPU without fused multiply-adds): scale and bias, then the colour maps, then
// the clamp; for stencil the shift and offset then the map, in 8 bits. glReadPixels and
// the pixel rectangles Mesa transfers on the CPU use them.
#pragma once

#include "state/pixel_state.hpp"

#include <cstddef>
#include <cstdint>

namespace mgl::pixel {

// Whether `rgba` needs transfer_rgba at all (scale, bias or GL_MAP_COLOR).
inline bool rgba_transfer(const PixelTransferState& t) { return t.scale_or_bias() || t.map_color; }

// `n` float RGBA pixels in place: each channel's scale and bias when not (1, 0), the
// R_TO_R .. A_TO_A maps under GL_MAP_COLOR (index RNE(clamp(c) * (size - 1))), and the
// clamp to [0, 1] when `clamp`.
void transfer_rgba(const PixelTransferState& t, const PixelMaps& maps, float* rgba, std::size_t n, bool clamp);

// `n` stencil indices in place: shifted, offset and mapped (S_TO_S, index s & (size - 1)),
// each result kept to its low 8 bits as Mesa's GLubyte arithmetic keeps it.
void transfer_stencil(const PixelTransferState& t, const PixelMaps& maps, std::uint8_t* s, std::size_t n);

}  // namespace mgl::pixel
