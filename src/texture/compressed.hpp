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

// The enums of the formats whose extensions miniGL's generated GL/gl.h does not
// declare (it has S3TC's and FXT1's): ETC2/EAC (ARB_ES3_compatibility) and LATC
// (EXT_texture_compression_latc), with glext.h's values.
#ifndef GL_COMPRESSED_RGB8_ETC2
#define GL_COMPRESSED_R11_EAC 0x9270
#define GL_COMPRESSED_SIGNED_R11_EAC 0x9271
#define GL_COMPRESSED_RG11_EAC 0x9272
#define GL_COMPRESSED_SIGNED_RG11_EAC 0x9273
#define GL_COMPRESSED_RGB8_ETC2 0x9274
#define GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2 0x9276
#define GL_COMPRESSED_RGBA8_ETC2_EAC 0x9278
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
// For formats decoded into 16-bit channels (EAC R11 and RG11 into R16 / R16G16): one
// block's texels in the decoded texel format's own layout, rows of `block_width`.
using DecodeBlockRaw = void (*)(const std::uint8_t* block, std::uint8_t* texels);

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
  // Set for the formats whose decoded texels are not RGBA8 (then `decode` is null).
  DecodeBlockRaw decode_raw = nullptr;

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
