// Texture images as stored: one level of one face, in the texel format llvmpipe would
// choose for its internal format (texture/formats.hpp).
//
// Lifetime rule: an image is immutable once a texture object holds it. glTexImage stores
// a new image; glTexSubImage stores a modified copy, unless nothing but the object holds
// the image (then it writes in place). A draw's snapshot holds shared references to the
// images it samples, so whatever the application does to the object afterwards, the draw
// samples the images it was given.
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <vector>

namespace mgl {

struct TextureImage {
  GLint width = 0, height = 0, depth = 0;  // without the border
  GLint border = 0;                        // as specified (Mesa strips it from the texels)
  GLenum internal_format = 1;              // as the application named it (TEXTURE_INTERNAL_FORMAT)
  std::vector<std::uint8_t> texels;
};

}  // namespace mgl
