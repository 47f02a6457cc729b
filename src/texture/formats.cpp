#include "texture/formats.hpp"

#include "texture/compressed.hpp"

namespace mgl {

using pixel::Elem;
using pixel::kOne;
using pixel::kZero;
using pixel::PixelDesc;

std::optional<GLenum> base_internal_format(GLint f) {
  switch (f) {
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_ALPHA12:
    case GL_ALPHA16:
    case GL_COMPRESSED_ALPHA: return GL_ALPHA;
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
    case GL_COMPRESSED_LUMINANCE: return GL_LUMINANCE;
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE4_ALPHA4:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
    case GL_COMPRESSED_LUMINANCE_ALPHA: return GL_LUMINANCE_ALPHA;
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8:
    case GL_INTENSITY12:
    case GL_INTENSITY16:
    case GL_COMPRESSED_INTENSITY: return GL_INTENSITY;
    case 3:
    case GL_RGB:
    case GL_R3_G3_B2:
    case GL_RGB4:
    case GL_RGB5:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
    case GL_COMPRESSED_RGB: return GL_RGB;
    case 4:
    case GL_RGBA:
    case GL_RGBA2:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_RGBA8:
    case GL_RGB10_A2:
    case GL_RGBA12:
    case GL_RGBA16:
    case GL_COMPRESSED_RGBA: return GL_RGBA;
    case GL_DEPTH_COMPONENT:
    case GL_DEPTH_COMPONENT16:
    case GL_DEPTH_COMPONENT24:
    case GL_DEPTH_COMPONENT32: return GL_DEPTH_COMPONENT;
    default:
      if (const CompressedFormat* c = compressed_format(f)) return c->base;
      return std::nullopt;
  }
}

namespace {

// st_choose_matching_format for the unsized formats: the stored format equal to the
// client data, when llvmpipe has one whose base is the internal format.
std::optional<TexelFormat> matching_format(GLint internal_format, GLenum format, GLenum type) {
  // BGRA data matches as well as RGBA data (B8G8R8A8, B4G4R4A4, ... have base RGBA).
  if (GLenum(internal_format) != format && !(internal_format == GL_RGBA && format == GL_BGRA)) return std::nullopt;
  switch (format) {
    case GL_BGRA:
      switch (type) {
        case GL_UNSIGNED_BYTE:
        case GL_UNSIGNED_INT_8_8_8_8:
        case GL_UNSIGNED_INT_8_8_8_8_REV: return TexelFormat::rgba8;
        case GL_UNSIGNED_SHORT_4_4_4_4:
        case GL_UNSIGNED_SHORT_4_4_4_4_REV: return TexelFormat::b4g4r4a4;
        case GL_UNSIGNED_SHORT_5_5_5_1:
        case GL_UNSIGNED_SHORT_1_5_5_5_REV: return TexelFormat::b5g5r5a1;
        case GL_UNSIGNED_INT_10_10_10_2:
        case GL_UNSIGNED_INT_2_10_10_10_REV: return TexelFormat::r10g10b10a2;
        default: return std::nullopt;
      }
    case GL_RGBA:
      switch (type) {
        case GL_UNSIGNED_BYTE:
        case GL_UNSIGNED_INT_8_8_8_8:
        case GL_UNSIGNED_INT_8_8_8_8_REV: return TexelFormat::rgba8;
        case GL_UNSIGNED_SHORT: return TexelFormat::rgba16;
        case GL_UNSIGNED_SHORT_4_4_4_4:
        case GL_UNSIGNED_SHORT_4_4_4_4_REV: return TexelFormat::b4g4r4a4;
        case GL_UNSIGNED_SHORT_5_5_5_1:
        case GL_UNSIGNED_SHORT_1_5_5_5_REV: return TexelFormat::b5g5r5a1;
        case GL_UNSIGNED_INT_10_10_10_2:
        case GL_UNSIGNED_INT_2_10_10_10_REV: return TexelFormat::r10g10b10a2;
        default: return std::nullopt;
      }
    case GL_RGB:
      switch (type) {
        case GL_UNSIGNED_SHORT_5_6_5:
        case GL_UNSIGNED_SHORT_5_6_5_REV: return TexelFormat::b5g6r5;
        case GL_UNSIGNED_BYTE_3_3_2:
        case GL_UNSIGNED_BYTE_2_3_3_REV: return TexelFormat::b2g3r3;
        default: return std::nullopt;
      }
    case GL_LUMINANCE:
      if (type == GL_UNSIGNED_BYTE) return TexelFormat::l8;
      if (type == GL_UNSIGNED_SHORT) return TexelFormat::l16;
      return std::nullopt;
    case GL_ALPHA:
      if (type == GL_UNSIGNED_BYTE) return TexelFormat::a8;
      if (type == GL_UNSIGNED_SHORT) return TexelFormat::a16;
      return std::nullopt;
    case GL_LUMINANCE_ALPHA:
      if (type == GL_UNSIGNED_BYTE) return TexelFormat::l8a8;
      if (type == GL_UNSIGNED_SHORT) return TexelFormat::l16a16;
      return std::nullopt;
    case GL_DEPTH_COMPONENT:
      if (type == GL_UNSIGNED_SHORT) return TexelFormat::z16;
      if (type == GL_UNSIGNED_INT) return TexelFormat::z32;
      return std::nullopt;
    default: return std::nullopt;
  }
}

}  // namespace

TexelFormat choose_texel_format(GLint internal_format, GLenum format, GLenum type) {
  const bool unsigned_type = type != GL_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT;
  if (unsigned_type)
    if (const auto m = matching_format(internal_format, format, type)) return *m;
  if (type == GL_UNSIGNED_INT_2_10_10_10_REV) {
    if (internal_format == GL_RGB) internal_format = GL_RGB10;
    if (internal_format == GL_RGBA) internal_format = GL_RGB10_A2;
  }
  if (type == GL_UNSIGNED_SHORT_5_5_5_1) {
    if (internal_format == GL_RGB) internal_format = GL_RGB5;
    if (internal_format == GL_RGBA) internal_format = GL_RGB5_A1;
  }
  switch (internal_format) {
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_COMPRESSED_ALPHA: return TexelFormat::a8;
    case GL_ALPHA12:
    case GL_ALPHA16: return TexelFormat::a16;
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_COMPRESSED_LUMINANCE: return TexelFormat::l8;
    case GL_LUMINANCE12:
    case GL_LUMINANCE16: return TexelFormat::l16;
    case GL_LUMINANCE4_ALPHA4: return TexelFormat::l4a4;
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8:
    case GL_COMPRESSED_LUMINANCE_ALPHA: return TexelFormat::l8a8;
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16: return TexelFormat::l16a16;
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8:
    case GL_COMPRESSED_INTENSITY: return TexelFormat::i8;
    case GL_INTENSITY12:
    case GL_INTENSITY16: return TexelFormat::i16;
    case GL_R3_G3_B2: return TexelFormat::b2g3r3;
    case GL_RGB4: return TexelFormat::b4g4r4x4;
    case GL_RGB5: return TexelFormat::b5g5r5x1;
    case GL_RGB10: return TexelFormat::r10g10b10x2;
    case GL_RGB12:
    case GL_RGB16: return TexelFormat::rgbx16;
    case GL_RGBA2:
    case GL_RGBA4: return TexelFormat::b4g4r4a4;
    case GL_RGB5_A1: return TexelFormat::b5g5r5a1;
    case GL_RGB10_A2: return TexelFormat::r10g10b10a2;
    case GL_RGBA12:
    case GL_RGBA16: return TexelFormat::rgba16;
    case GL_DEPTH_COMPONENT16: return TexelFormat::z16;
    case GL_DEPTH_COMPONENT32: return TexelFormat::z32;
    case GL_DEPTH_COMPONENT:
    case GL_DEPTH_COMPONENT24: return TexelFormat::z24x8;
    case 3:
    case GL_RGB:
    case GL_RGB8:
    case GL_COMPRESSED_RGB: return TexelFormat::rgbx8;
    default: return TexelFormat::rgba8;
  }
}

namespace {

PixelDesc array(Elem e, std::uint8_t count, std::array<std::uint8_t, 4> swizzle) {
  PixelDesc d;
  d.elem = e;
  d.count = count;
  d.swizzle = swizzle;
  d.mesa_format = true;
  return d;
}

// A packed word; fields from the least significant bits up.
PixelDesc packed(Elem word, std::initializer_list<std::uint8_t> sizes, std::array<std::uint8_t, 4> swizzle) {
  PixelDesc d;
  d.packed = true;
  d.elem = word;
  std::uint8_t shift = 0;
  for (std::uint8_t s : sizes) {
    d.shift[d.count] = shift;
    d.bits[d.count] = s;
    shift = std::uint8_t(shift + s);
    ++d.count;
  }
  d.swizzle = swizzle;
  d.mesa_format = true;
  return d;
}

PixelDesc depth(PixelDesc d) {
  d.depth = true;
  return d;
}

}  // namespace

const TexelFormatInfo& texel_format_info(TexelFormat f) {
  static const TexelFormatInfo kInfo[] = {
      // base, layout, R G B A L I D bits
      {GL_RGBA, array(Elem::u8, 4, {0, 1, 2, 3}), 8, 8, 8, 8, 0, 0, 0},
      {GL_RGB, array(Elem::u8, 4, {0, 1, 2, kOne}), 8, 8, 8, 0, 0, 0, 0},
      {GL_ALPHA, array(Elem::u8, 1, {kZero, kZero, kZero, 0}), 0, 0, 0, 8, 0, 0, 0},
      {GL_LUMINANCE, array(Elem::u8, 1, {0, 0, 0, kOne}), 0, 0, 0, 0, 8, 0, 0},
      {GL_INTENSITY, array(Elem::u8, 1, {0, 0, 0, 0}), 0, 0, 0, 0, 0, 8, 0},
      {GL_LUMINANCE_ALPHA, array(Elem::u8, 2, {0, 0, 0, 1}), 0, 0, 0, 8, 8, 0, 0},
      {GL_LUMINANCE_ALPHA, packed(Elem::u8, {4, 4}, {0, 0, 0, 1}), 0, 0, 0, 4, 4, 0, 0},
      {GL_RGB, packed(Elem::u16, {5, 6, 5}, {2, 1, 0, kOne}), 5, 6, 5, 0, 0, 0, 0},
      {GL_RGB, packed(Elem::u16, {5, 5, 5, 1}, {2, 1, 0, kOne}), 5, 5, 5, 0, 0, 0, 0},
      {GL_RGBA, packed(Elem::u16, {5, 5, 5, 1}, {2, 1, 0, 3}), 5, 5, 5, 1, 0, 0, 0},
      {GL_RGB, packed(Elem::u16, {4, 4, 4, 4}, {2, 1, 0, kOne}), 4, 4, 4, 0, 0, 0, 0},
      {GL_RGBA, packed(Elem::u16, {4, 4, 4, 4}, {2, 1, 0, 3}), 4, 4, 4, 4, 0, 0, 0},
      {GL_RGB, packed(Elem::u8, {2, 3, 3}, {2, 1, 0, kOne}), 3, 3, 2, 0, 0, 0, 0},
      {GL_RGB, packed(Elem::u32, {10, 10, 10, 2}, {0, 1, 2, kOne}), 10, 10, 10, 0, 0, 0, 0},
      {GL_RGBA, packed(Elem::u32, {10, 10, 10, 2}, {0, 1, 2, 3}), 10, 10, 10, 2, 0, 0, 0},
      {GL_RGBA, array(Elem::u16, 4, {0, 1, 2, 3}), 16, 16, 16, 16, 0, 0, 0},
      {GL_RGB, array(Elem::u16, 4, {0, 1, 2, kOne}), 16, 16, 16, 0, 0, 0, 0},
      {GL_ALPHA, array(Elem::u16, 1, {kZero, kZero, kZero, 0}), 0, 0, 0, 16, 0, 0, 0},
      {GL_LUMINANCE, array(Elem::u16, 1, {0, 0, 0, kOne}), 0, 0, 0, 0, 16, 0, 0},
      {GL_INTENSITY, array(Elem::u16, 1, {0, 0, 0, 0}), 0, 0, 0, 0, 0, 16, 0},
      {GL_LUMINANCE_ALPHA, array(Elem::u16, 2, {0, 0, 0, 1}), 0, 0, 0, 16, 16, 0, 0},
      {GL_DEPTH_COMPONENT, depth(array(Elem::u16, 1, {0, kZero, kZero, kOne})), 0, 0, 0, 0, 0, 0, 16},
      {GL_DEPTH_COMPONENT, depth(packed(Elem::u32, {24, 8}, {0, kZero, kZero, kOne})), 0, 0, 0, 0, 0, 0, 24},
      {GL_DEPTH_COMPONENT, depth(array(Elem::u32, 1, {0, kZero, kZero, kOne})), 0, 0, 0, 0, 0, 0, 32},
  };
  return kInfo[std::size_t(f)];
}

}  // namespace mgl
