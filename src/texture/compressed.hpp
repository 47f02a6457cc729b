// Compressed internal formats (GL 1.5 § 3.8.3 and the extensions Mesa's llvmpipe
// offers): one table of the formats miniGL stores compressed, each with its block
// geometry, the texel format its blocks decode into, and its codecs.
//
// An image of a compressed format keeps its blocks exactly as given (or as Mesa's
// compressor would have made them from uncompressed data) for glGetCompressedTexImage,
// and the texels its blocks decode to, as llvmpipe's sampler decodes them, in
// `decoded` (texture/image.hpp): the samplers and glGetTexImage read only those, so
// nothing downstream of an upload knows that an image was compressed.
//
// A format plugs in with two functions: `decode`, one block to RGBA8 texels (the
// values llvmpipe's gallivm fetch produces, lp_bld_format_s3tc.c and its siblings), and
// `encode`, Mesa's compressor for uploads of uncompressed data (glTexImage with the
// format as internal format, glTexSubImage into such an image, GL_GENERATE_MIPMAP);
// formats without online compression in Mesa (ETC2) leave `encode` null and glTexImage
// rejects them with GL_INVALID_OPERATION.
#pragma once

#include "texture/formats.hpp"

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

// The formats' enums (EXT_texture_compression_s3tc, EXT_texture_compression_latc), as
// glext.h defines them; GL/gl.h names GL 1.5's.
#ifndef GL_COMPRESSED_RGB_S3TC_DXT1_EXT
#define GL_COMPRESSED_RGB_S3TC_DXT1_EXT 0x83F0
#define GL_COMPRESSED_RGBA_S3TC_DXT1_EXT 0x83F1
#define GL_COMPRESSED_RGBA_S3TC_DXT3_EXT 0x83F2
#define GL_COMPRESSED_RGBA_S3TC_DXT5_EXT 0x83F3
#endif
#ifndef GL_COMPRESSED_LUMINANCE_LATC1_EXT
#define GL_COMPRESSED_LUMINANCE_LATC1_EXT 0x8C70
#define GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT 0x8C72
#endif

namespace mgl {

// One block's texels as RGBA8, row by row (rows in memory order, the image's bottom row
// first like every texture image), `block_width` texels a row.
using DecodeBlock = void (*)(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
// Mesa's compressor: `width` x `height` RGBA8 texels, rows tightly packed, into the
// image's blocks (row by row of blocks, tightly packed). Mesa converts the client's data
// to RGBA8 (RGB8 for DXT1 RGB, whose alpha the compressor ignores) with the base
// internal format applied before compressing, as texture images convert.
using EncodeImage = void (*)(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks);

struct CompressedFormat {
  GLenum internal_format;   // the specific format's enum (GL_TEXTURE_INTERNAL_FORMAT)
  GLenum base;              // its base internal format
  std::uint8_t block_width, block_height, block_bytes;
  bool listed;              // in GL_COMPRESSED_TEXTURE_FORMATS (Mesa's order is the table's)
  bool fits_8unorm;         // llvmpipe's util_format_fits_8unorm: sampled by its 8-bit path
  TexelFormat decoded;      // what the blocks decode into (rgba8, rgbx8, l8, l8a8)
  // Bits glGetTexLevelParameter reports (Mesa's format_info.py get_channel_bits).
  std::uint8_t red, green, blue, alpha, luminance, intensity;
  DecodeBlock decode;
  EncodeImage encode;  // null: no online compression (glTexImage: GL_INVALID_OPERATION)
  // What glGetTexImage (and GL_GENERATE_MIPMAP's read of the base level) decodes, where
  // llvmpipe reads the image back on the CPU with Mesa's C decoder rather than through
  // its sampler; null: `decode`.
  DecodeBlock read_back = nullptr;

  // Bytes of a w x h x d image (Mesa's _mesa_format_image_size).
  std::uint64_t image_bytes(std::int64_t w, std::int64_t h, std::int64_t d) const {
    if (w <= 0 || h <= 0 || d <= 0) return 0;
    return std::uint64_t((w + block_width - 1) / block_width) * std::uint64_t((h + block_height - 1) / block_height) *
           std::uint64_t(d) * block_bytes;
  }
};

// Every format glCompressedTexImage accepts, in the order Mesa lists them.
std::span<const CompressedFormat> compressed_formats();

// The specific compressed format `internal_format` names, or null.
const CompressedFormat* compressed_format(GLint internal_format);

// The format Mesa's state tracker stores a generic compressed internal format in
// (st_format.c format_map: COMPRESSED_RGB as DXT1, RGBA as DXT5, LUMINANCE as LATC1,
// LUMINANCE_ALPHA as LATC2; ALPHA and INTENSITY stay uncompressed), or null.
const CompressedFormat* generic_storage(GLint internal_format);

struct TextureImage;

// An image's texels [x, x + w) x [y, y + h) of slice z as RGBA8 (luminance in red,
// green and blue), rows tightly packed: what Mesa hands its compressor.
std::vector<std::uint8_t> rgba_texels(const TextureImage& img, int x, int y, int z, int w, int h);

// Texels [x, x + w) x [y, y + h) of slice z from RGBA8 (luminance from red).
void store_rgba_texels(TextureImage& img, const std::uint8_t* rgba, int x, int y, int z, int w, int h);

// For an image stored compressed: its texels as glGetTexImage reads them (a copy with
// the texels `read_back` decodes, when the format has that decoder), else null.
std::shared_ptr<TextureImage> read_back_image(const TextureImage& img);

// For an image stored compressed: the blocks covering texels [x, x + w) x [y, y + h) of
// slice z decoded into its texels.
void decode_blocks(TextureImage& img, int x, int y, int z, int w, int h);

// For an image stored compressed whose texels [x, x + w) x [y, y + h) of slice z were
// just written uncompressed (x and y on block boundaries, the region whole blocks or
// reaching the image's edge): those texels compressed into their blocks as Mesa
// compresses an upload of that region, then decoded back (what llvmpipe samples).
void encode_blocks(TextureImage& img, int x, int y, int z, int w, int h);

}  // namespace mgl
