// Internal formats (GL 1.5 § 3.8.1, tables 3.15-3.16) and the texel formats that store
// them, chosen as llvmpipe's state tracker chooses (st_ChooseTextureFormat): an unsized
// internal format with an unsigned type first takes the format matching the client
// data exactly, when llvmpipe supports it and its base format is the internal format;
// everything else goes through Mesa's table (st_format.c format_map) to the first
// format llvmpipe supports. Three-channel formats narrower than 32 bits per channel
// are not supported, so RGB is stored as RGBX.
#pragma once

#include "pixel/pixel_format.hpp"

#include <GL/gl.h>

#include <cstdint>
#include <optional>

namespace mgl {

enum class TexelFormat : std::uint8_t {
  rgba8, rgbx8, a8, l8, i8, l8a8, l4a4,
  b5g6r5, b5g5r5x1, b5g5r5a1, b4g4r4x4, b4g4r4a4, b2g3r3, r10g10b10x2, r10g10b10a2,
  rgba16, rgbx16, a16, l16, i16, l16a16,
  z16, z24x8, z32,
  // Only what Mesa decodes EAC R11 / RG11 images into (texture/etc2.hpp): R16 and
  // R16G16, unsigned or signed normalized; their base is RGB (Mesa's texture
  // environments treat RED and RG as RGB).
  r16, rg16, r16_snorm, rg16_snorm,
};

// The base internal format (ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB, RGBA or
// DEPTH_COMPONENT) of a GL 1.5 internal format, or nothing (GL_INVALID_VALUE).
std::optional<GLenum> base_internal_format(GLint internal_format);

// The texel format for an image of `internal_format` specified from `format`/`type`.
TexelFormat choose_texel_format(GLint internal_format, GLenum format, GLenum type);

struct TexelFormatInfo {
  GLenum base;  // the stored format's own base (RGBX: RGB)
  pixel::PixelDesc desc;
  // Bits of each component for glGetTexLevelParameter: red, green, blue, alpha,
  // luminance, intensity, depth.
  std::uint8_t red, green, blue, alpha, luminance, intensity, depth;
};
const TexelFormatInfo& texel_format_info(TexelFormat f);

}  // namespace mgl
