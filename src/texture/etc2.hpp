// ETC2 and EAC (ARB_ES3_compatibility): 4x4 blocks of 64 or 128 bits, decoded as
// Mesa 22.3.6 decodes them (main/texcompress_etc.c). llvmpipe cannot sample ETC2
// (lp_screen.c accepts ETC1 only), so Mesa's state tracker decodes each compressed
// image on upload into an uncompressed one (st_mesa_format_to_pipe_format): the RGB
// formats into R8G8B8A8_UNORM, the 11-bit ones into R16 / R16G16, UNORM or SNORM, and
// keeps the compressed bytes for glGetCompressedTexImage. There is no encoder: Mesa
// refuses uncompressed data for these formats (_mesa_format_no_online_compression).
#pragma once

#include <cstddef>
#include <cstdint>

namespace mgl::etc2 {

enum class Format : std::uint8_t {
  rgb8,                  // GL_COMPRESSED_RGB8_ETC2, to RGBA8 (alpha 255)
  rgb8_punchthrough_a1,  // GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2, to RGBA8
  rgba8_eac,             // GL_COMPRESSED_RGBA8_ETC2_EAC, to RGBA8
  r11,                   // GL_COMPRESSED_R11_EAC, to R16 (unsigned)
  signed_r11,            // GL_COMPRESSED_SIGNED_R11_EAC, to R16 (signed)
  rg11,                  // GL_COMPRESSED_RG11_EAC, to R16G16 (unsigned)
  signed_rg11,           // GL_COMPRESSED_SIGNED_RG11_EAC, to R16G16 (signed)
};

inline constexpr int block_bytes(Format f) {
  return f == Format::rgb8 || f == Format::rgb8_punchthrough_a1 || f == Format::r11 || f == Format::signed_r11 ? 8
                                                                                                               : 16;
}
// Bytes of one decoded texel: 4 (RGBA8), 2 (R16) or 4 (R16G16).
inline constexpr int decoded_bytes(Format f) { return f == Format::r11 || f == Format::signed_r11 ? 2 : 4; }

inline std::size_t image_bytes(Format f, int width, int height) {
  return std::size_t((width + 3) / 4) * std::size_t((height + 3) / 4) * std::size_t(block_bytes(f));
}

// Decodes a width x height image (rows of blocks, tightly packed, row 0 first) into
// rows of `dst_stride` bytes of decoded texels (16-bit channels in native order).
void decode(Format f, const std::uint8_t* src, int width, int height, std::uint8_t* dst, std::size_t dst_stride);

}  // namespace mgl::etc2

namespace mgl::etc2 {

// The texture/compressed.hpp block decoder of the three RGBA8 formats: 16 texels, rows
// of 4.
void decode_block_rgb8(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
void decode_block_rgb8_punchthrough_a1(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
void decode_block_rgba8_eac(const std::uint8_t* block, std::uint8_t (*rgba)[4]);

}  // namespace mgl::etc2

namespace mgl::etc2 {

// The texture/compressed.hpp raw decoders of the 11-bit formats: 16 texels, rows of 4,
// as R16 or R16G16 (native order).
void decode_block_r11(const std::uint8_t* block, std::uint8_t* texels);
void decode_block_signed_r11(const std::uint8_t* block, std::uint8_t* texels);
void decode_block_rg11(const std::uint8_t* block, std::uint8_t* texels);
void decode_block_signed_rg11(const std::uint8_t* block, std::uint8_t* texels);

}  // namespace mgl::etc2
