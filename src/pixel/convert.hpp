// Pixel conversion between any two PixelDescs, as Mesa 22.3's _mesa_format_convert
// (main/format_utils.c) does it, so that uploads and read-backs agree with llvmpipe to
// the bit:
//  - two array formats: each element converted straight from its source element
//    (_mesa_swizzle_and_convert's normalized conversions: rounding integer rescales,
//    bit replication when widening, round-to-nearest-even from float);
//  - otherwise through an RGBA intermediate: 8-bit when the destination is unsigned
//    and at most 8 bits wide, else float; packed words unpack with util_format's
//    conversions (rescale or bit replication to 8 bits, x * (1/max) to float) and pack
//    with them (rescale from 8 bits, (int)(x * max + 0.5f) from float).
// `rebase`, if given, is an RGBA swizzle applied between the two (0-3 a component,
// kZero, kOne), as Mesa rebases luminance textures when they are read back.
#pragma once

#include "pixel/pixel_format.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace mgl::pixel {

void convert_row(const PixelDesc& from, const std::uint8_t* src, const PixelDesc& to, std::uint8_t* dst, std::size_t n,
                 const std::array<std::uint8_t, 4>* rebase = nullptr);

}  // namespace mgl::pixel
