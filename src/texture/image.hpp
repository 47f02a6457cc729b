// Texture images as stored: one level of one face, in the texel format llvmpipe would
// choose for its internal format (texture/formats.hpp).
//
// Lifetime rule: an image is immutable once a texture object holds it. glTexImage stores
// a new image; glTexSubImage stores a modified copy, unless nothing but the object holds
// the image (then it writes in place). A draw's snapshot holds shared references to the
// images it samples, so whatever the application does to the object afterwards, the draw
// samples the images it was given.
#pragma once

#include "texture/compressed.hpp"
#include "texture/formats.hpp"

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mgl {

struct TextureImage {
  // Mesa strips a border on upload (teximage.c strip_texture_border): the stored image
  // is the inside, and its border is 0 from then on. Proxies keep what was asked.
  GLint width = 0, height = 0, depth = 0;
  GLint border = 0;
  GLint internal_format = 1;  // as the application named it (TEXTURE_INTERNAL_FORMAT)
  GLenum base = GL_RGBA;       // its base internal format
  TexelFormat format = TexelFormat::rgba8;
  // Rows of `width` texels of texel_format_info(format).desc, bottom row first, then
  // the images of a 3D texture; tightly packed.
  std::vector<std::uint8_t> texels;
  // An image stored compressed (texture/compressed.hpp): its format and blocks, which
  // glGetCompressedTexImage returns; `texels` hold what they decode to, in `format`
  // (the format's `decoded`).
  const CompressedFormat* compressed = nullptr;
  std::vector<std::uint8_t> blocks;

  std::size_t texel_bytes() const { return std::size_t(texel_format_info(format).desc.bytes()); }
  std::size_t row_bytes() const { return std::size_t(width) * texel_bytes(); }
  std::uint8_t* row(int y, int z) { return texels.data() + (std::size_t(z) * std::size_t(height) + std::size_t(y)) * row_bytes(); }
  const std::uint8_t* row(int y, int z) const {
    return texels.data() + (std::size_t(z) * std::size_t(height) + std::size_t(y)) * row_bytes();
  }
};

}  // namespace mgl
