// Pixel formats of client memory and of stored images (GL 1.5 § 3.6.4, § 4.3.2): how a
// pixel is laid out (elements of one type, or fields of one packed word), which RGBA
// component each element or field holds, and how a rectangle of pixels is addressed
// under the pixel-store state. One description serves both directions: glTexImage
// unpacks through it, glGetTexImage packs through it, and the stored texel formats
// (texture/formats.hpp) are described the same way, so one conversion routine
// (pixel/convert.hpp) moves pixels between any two of them.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace mgl {

struct PixelStoreState;

namespace pixel {

enum class Elem : std::uint8_t { u8, s8, u16, s16, u32, s32, f32 };
int elem_bytes(Elem e);

// Swizzle values beyond the element or field indices 0-3.
inline constexpr std::uint8_t kZero = 4, kOne = 5, kNone = 6;

struct PixelDesc {
  bool packed = false;
  Elem elem = Elem::u8;  // array: the elements' type; packed: the word holding the fields
  std::uint8_t count = 0;  // elements (array) or fields (packed)
  std::array<std::uint8_t, 4> shift{}, bits{};  // packed: each field's position and width
  // For each RGBA component, the element or field holding it, or kZero / kOne.
  std::array<std::uint8_t, 4> swizzle{kZero, kZero, kZero, kOne};
  bool depth = false;  // a depth image (one element or field: the depth)
  // Mesa describes it by a mesa_format rather than an array format (stored texel
  // formats, packed client types): its conversions take the fast paths of
  // _mesa_format_convert when the other side is RGBA8 or RGBA float (pixel/convert.cpp).
  bool mesa_format = false;
  std::uint8_t swap = 0;  // the unit of SWAP_BYTES, when not the element size (8_8_8_8 types)

  int bytes() const { return packed ? elem_bytes(elem) : count * elem_bytes(elem); }
  // Mesa's _mesa_get_format_max_bits: the widest element or field.
  int max_bits() const;
  bool is_rgba(Elem e) const { return !packed && elem == e && count == 4 && swizzle == std::array<std::uint8_t, 4>{0, 1, 2, 3}; }
  bool signed_or_float() const { return !packed && (elem == Elem::s8 || elem == Elem::s16 || elem == Elem::s32 || elem == Elem::f32); }
  // Which RGBA component each element or field holds (the inverse of `swizzle`: the
  // first component that reads it), kNone for padding.
  std::array<std::uint8_t, 4> holds() const;
};

// § 3.6.4's format and type: the error Mesa gives for the pair (GL_INVALID_ENUM for an
// unknown format or type, GL_INVALID_OPERATION for a packed type the format does not
// match), or GL_NO_ERROR. Color-index and stencil formats are accepted here; the
// callers reject what they cannot take.
GLenum check_format_and_type(GLenum format, GLenum type);

// The description of client pixels of `format` and `type` (a valid pair whose format
// is a colour, luminance or depth format), or nothing.
std::optional<PixelDesc> client_desc(GLenum format, GLenum type);

// Where the pixels of a width x height x depth rectangle lie in client memory (§ 3.6.4
// with the unpack or pack state): row and image strides in bytes and the offset of the
// first pixel, after the skips. As in Mesa, SKIP_ROWS applies to 1D images too and
// SKIP_IMAGES only to 3D ones. Element sizes 2 and 4 are byte-swapped under SWAP_BYTES
// by the callers.
struct ImageLayout {
  std::size_t pixel_bytes = 0;
  std::size_t row_stride = 0;
  std::size_t image_stride = 0;
  std::size_t offset = 0;
  // Bytes from the start of the data to the end of the last pixel.
  std::size_t extent(int width, int height, int depth) const {
    if (width <= 0 || height <= 0 || depth <= 0) return 0;
    return offset + std::size_t(depth - 1) * image_stride + std::size_t(height - 1) * row_stride +
           std::size_t(width) * pixel_bytes;
  }
};
ImageLayout image_layout(const PixelStoreState& store, const PixelDesc& desc, int width, int height, int dims);

// Reverses the bytes of each 2- or 4-byte element of `n` pixels in place.
void swap_bytes(std::uint8_t* p, const PixelDesc& desc, std::size_t n);

}  // namespace pixel
}  // namespace mgl
