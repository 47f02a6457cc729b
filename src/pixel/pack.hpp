// Packing framebuffer pixels into client memory (GL 1.5 § 4.3.2), as Mesa's
// _mesa_readpixels does it on the CPU (main/readpix.c): colour through
// pixel/convert.hpp (directly, or through float RGBA when pixel transfer or luminance
// needs it), depth and stencil through their span routines (pixel/depth.hpp, Mesa's
// _mesa_pack_stencil_span). Rows only: the caller addresses them (pixel/pixel_format.hpp).
#pragma once

#include "pixel/pixel_format.hpp"
#include "state/pixel_state.hpp"

#include <cstddef>
#include <cstdint>

namespace mgl::pixel {

// The colour buffer's pixels: RGBA8 bytes (R8G8B8A8_UNORM), a mesa_format as the RGBA8
// texel format (texture/formats.cpp) is, so that conversions take the same paths.
const PixelDesc& framebuffer_color_desc();

// `n` RGBA8 pixels into client pixels `dst` of `format` (a colour or luminance format).
// Luminance is R + G + B, clamped; under pixel transfer the components are clamped after
// it as § 3.6.5's final conversion says (Mesa leaves them unclamped for GL_FLOAT and the
// signed types; and converts a luminance or transferred 1.0 into 32-bit integers as 0
// or INT_MIN: miniGL gives the largest value).
void pack_color_row(const PixelTransferState& t, const PixelMaps& maps, const std::uint8_t* rgba8, std::size_t n,
                    GLenum format, const PixelDesc& dst, std::uint8_t* out);

// `n` depth words of a `bits`-bit buffer into client values of `type`, after
// GL_DEPTH_SCALE and GL_DEPTH_BIAS. Mesa replicates the bits into GL_UNSIGNED_INT only
// when no scale, bias or byte swapping (`swap`, which the caller then does) applies.
void pack_depth_row(const PixelTransferState& t, const std::uint32_t* z, int bits, std::size_t n, GLenum type,
                    bool swap, std::uint8_t* out);

// `n` stencil indices into client values of `type` (not GL_BITMAP: pixel/bitmap.hpp)
// after the index shift, offset and GL_MAP_STENCIL.
void pack_stencil_row(const PixelTransferState& t, const PixelMaps& maps, const std::uint8_t* s, std::size_t n,
                      GLenum type, std::uint8_t* out);

}  // namespace mgl::pixel
