// FXT1 (GL_3DFX_texture_compression_FXT1): 128-bit blocks of 8x4 texels, as Mesa
// 22.3.6 encodes and llvmpipe decodes them (util/format/u_format_fxt1.c).
//
// A block is four little-endian 32-bit words; bits 125-127 pick the mode: 00x HI,
// 010 CHROMA, 011 ALPHA, 1xx MIXED. Texel (x, y) of a block is texel number
// t = x + 4y of the left 4x4 half (x < 4) or 16 + (x - 4) + 4y of the right one.
//
// Encoding is Mesa's, to the bit: it uses only MIXED (opaque blocks, or blocks with
// transparent black texels) and ALPHA with interpolation (blocks with a texel whose
// alpha is below 253), plus an all-transparent-black block; its choices of end points
// and indices are single-precision float arithmetic in Mesa's order, which this code
// follows operation for operation (with -ffp-contract=off, as the project builds).
#pragma once

#include <cstddef>
#include <cstdint>

namespace mgl::fxt1 {

inline constexpr int kBlockWidth = 8;
inline constexpr int kBlockHeight = 4;
inline constexpr int kBlockBytes = 16;

// The bytes of a width x height image: whole blocks, rounded up.
inline std::size_t image_bytes(int width, int height) {
  return std::size_t((width + 7) / 8) * std::size_t((height + 3) / 4) * kBlockBytes;
}

// Texel (x, y), 0 <= x < 8, 0 <= y < 4, of one block as the block's mode gives it,
// alpha included (the RGB format's sampler replaces alpha with 1: llvmpipe fetches
// through util_format_fxt1_rgb_fetch_rgba).
void decode_texel(const std::uint8_t* block, int x, int y, std::uint8_t rgba[4]);

// Encodes a width x height image of RGBA8 texels (rows of `src_stride` bytes, row 0
// first) into image_bytes(width, height) bytes at `dst`, rows of blocks in order. With
// `rgb` the alpha channel is ignored (the block is opaque). A size that is not a
// multiple of the block is first padded by repeating the image (Mesa's
// upscale_teximage2d: texel (x, y) of the padded image is texel (x % width, y % height)).
void encode(int width, int height, bool rgb, const std::uint8_t* src, std::size_t src_stride, std::uint8_t* dst);

}  // namespace mgl::fxt1

namespace mgl::fxt1 {

// The texture/compressed.hpp codec signatures: one block's 32 texels (rows of 8) as
// llvmpipe samples them (the RGB format's alpha 255), and whole tightly packed images.
void decode_block_rgb(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
void decode_block_rgba(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
void encode_rgb(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks);
void encode_rgba(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks);

}  // namespace mgl::fxt1
