#include "pixel/pixel_format.hpp"

#include "state/context.hpp"

#include <algorithm>
#include <utility>

namespace mgl::pixel {

int elem_bytes(Elem e) {
  switch (e) {
    case Elem::u8:
    case Elem::s8: return 1;
    case Elem::u16:
    case Elem::s16: return 2;
    default: return 4;
  }
}

int PixelDesc::max_bits() const {
  if (!packed) return 8 * elem_bytes(elem);
  int m = 0;
  for (int k = 0; k < count; ++k) m = std::max<int>(m, bits[std::size_t(k)]);
  return m;
}

std::array<std::uint8_t, 4> PixelDesc::holds() const {
  std::array<std::uint8_t, 4> h{kNone, kNone, kNone, kNone};
  for (std::uint8_t e = 0; e < count; ++e)
    for (std::uint8_t c = 0; c < 4; ++c)
      if (swizzle[c] == e && h[e] == kNone) h[e] = c;
  return h;
}

namespace {

bool plain_type(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT: return true;
    default: return false;
  }
}

}  // namespace

GLenum check_format_and_type(GLenum format, GLenum type) {
  // Mesa's _mesa_error_check_format_and_type: packed types first.
  switch (type) {
    case GL_BITMAP:
      if (format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX) return GL_INVALID_ENUM;
      return GL_NO_ERROR;
    case GL_UNSIGNED_BYTE_3_3_2:
    case GL_UNSIGNED_BYTE_2_3_3_REV:
    case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV: return format == GL_RGB ? GL_NO_ERROR : GL_INVALID_OPERATION;
    case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV:
    case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV:
      return format == GL_RGBA || format == GL_BGRA ? GL_NO_ERROR : GL_INVALID_OPERATION;
    default: break;
  }
  switch (format) {
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA:
    case GL_DEPTH_COMPONENT:
    case GL_RGB:
    case GL_BGR:
    case GL_RGBA:
    case GL_BGRA: return plain_type(type) ? GL_NO_ERROR : GL_INVALID_ENUM;
    default: return GL_INVALID_ENUM;
  }
}

std::optional<PixelDesc> client_desc(GLenum format, GLenum type) {
  PixelDesc d;
  // The components of `format` in memory order, and their count.
  std::array<std::uint8_t, 4> order{};  // RGBA component of each element or field
  int n = 0;
  switch (format) {
    case GL_RED: order = {0}; n = 1; break;
    case GL_GREEN: order = {1}; n = 1; break;
    case GL_BLUE: order = {2}; n = 1; break;
    case GL_ALPHA: order = {3}; n = 1; break;
    case GL_DEPTH_COMPONENT: order = {0}; n = 1; d.depth = true; break;
    case GL_LUMINANCE: n = 1; break;
    case GL_LUMINANCE_ALPHA: n = 2; break;
    case GL_RGB: order = {0, 1, 2}; n = 3; break;
    case GL_BGR: order = {2, 1, 0}; n = 3; break;
    case GL_RGBA: order = {0, 1, 2, 3}; n = 4; break;
    case GL_BGRA: order = {2, 1, 0, 3}; n = 4; break;
    default: return std::nullopt;
  }
  d.count = std::uint8_t(n);
  if (format == GL_LUMINANCE) {
    d.swizzle = {0, 0, 0, kOne};  // L goes to R, G and B
  } else if (format == GL_LUMINANCE_ALPHA) {
    d.swizzle = {0, 0, 0, 1};
  } else {
    d.swizzle = {kZero, kZero, kZero, kOne};
    for (int e = 0; e < n; ++e) d.swizzle[order[std::size_t(e)]] = std::uint8_t(e);
  }
  switch (type) {
    case GL_UNSIGNED_BYTE: d.elem = Elem::u8; return d;
    case GL_BYTE: d.elem = Elem::s8; return d;
    case GL_UNSIGNED_SHORT: d.elem = Elem::u16; return d;
    case GL_SHORT: d.elem = Elem::s16; return d;
    case GL_UNSIGNED_INT: d.elem = Elem::u32; return d;
    case GL_INT: d.elem = Elem::s32; return d;
    case GL_FLOAT: d.elem = Elem::f32; return d;
    default: break;
  }
  // 8_8_8_8 types are byte arrays to Mesa (little-endian): _REV in component order,
  // the other reversed; SWAP_BYTES swaps their whole words.
  if (type == GL_UNSIGNED_INT_8_8_8_8 || type == GL_UNSIGNED_INT_8_8_8_8_REV) {
    if (n != 4) return std::nullopt;
    d.elem = Elem::u8;
    d.mesa_format = true;
    d.swap = 4;
    if (type == GL_UNSIGNED_INT_8_8_8_8)
      for (std::uint8_t c = 0; c < 4; ++c) d.swizzle[c] = std::uint8_t(3 - d.swizzle[c]);
    return d;
  }
  // Packed types (table 3.8): field sizes from the most significant bits down; without
  // _REV the first component is in the most significant field, with _REV in the least.
  std::array<int, 4> sizes{};
  bool rev = false;
  int fields = 0;
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: d.elem = Elem::u8; sizes = {3, 3, 2}; fields = 3; break;
    case GL_UNSIGNED_BYTE_2_3_3_REV: d.elem = Elem::u8; sizes = {2, 3, 3}; fields = 3; rev = true; break;
    case GL_UNSIGNED_SHORT_5_6_5: d.elem = Elem::u16; sizes = {5, 6, 5}; fields = 3; break;
    case GL_UNSIGNED_SHORT_5_6_5_REV: d.elem = Elem::u16; sizes = {5, 6, 5}; fields = 3; rev = true; break;
    case GL_UNSIGNED_SHORT_4_4_4_4: d.elem = Elem::u16; sizes = {4, 4, 4, 4}; fields = 4; break;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: d.elem = Elem::u16; sizes = {4, 4, 4, 4}; fields = 4; rev = true; break;
    case GL_UNSIGNED_SHORT_5_5_5_1: d.elem = Elem::u16; sizes = {5, 5, 5, 1}; fields = 4; break;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: d.elem = Elem::u16; sizes = {1, 5, 5, 5}; fields = 4; rev = true; break;
    case GL_UNSIGNED_INT_10_10_10_2: d.elem = Elem::u32; sizes = {10, 10, 10, 2}; fields = 4; break;
    case GL_UNSIGNED_INT_2_10_10_10_REV: d.elem = Elem::u32; sizes = {2, 10, 10, 10}; fields = 4; rev = true; break;
    default: return std::nullopt;
  }
  if (fields != n) return std::nullopt;
  d.packed = true;
  d.mesa_format = true;
  int total = 0;
  for (int k = 0; k < fields; ++k) total += sizes[std::size_t(k)];
  int pos = 0;  // bits below the current component
  for (int k = 0; k < fields; ++k) {
    const int size = rev ? sizes[std::size_t(fields - 1 - k)] : sizes[std::size_t(k)];
    d.bits[std::size_t(k)] = std::uint8_t(size);
    if (rev) {
      d.shift[std::size_t(k)] = std::uint8_t(pos);
    } else {
      d.shift[std::size_t(k)] = std::uint8_t(total - pos - size);
    }
    pos += size;
  }
  return d;
}

ImageLayout image_layout(const PixelStoreState& store, const PixelDesc& desc, int width, int height, int dims) {
  ImageLayout l;
  const std::size_t s = std::size_t(elem_bytes(desc.elem));
  const std::size_t n = desc.packed ? 1 : desc.count;
  l.pixel_bytes = s * n;
  const std::size_t row_pixels = std::size_t(store.row_length > 0 ? store.row_length : std::max(width, 0));
  const std::size_t a = std::size_t(std::max(store.alignment, 1));
  // § 3.6.4: rows start on multiples of the alignment (when elements are smaller).
  const std::size_t bytes = s * n * row_pixels;
  l.row_stride = s >= a ? bytes : (bytes + a - 1) / a * a;
  const std::size_t rows = std::size_t(dims == 3 && store.image_height > 0 ? store.image_height : std::max(height, 0));
  l.image_stride = l.row_stride * rows;
  l.offset = std::size_t(std::max(store.skip_pixels, 0)) * l.pixel_bytes +
             std::size_t(std::max(store.skip_rows, 0)) * l.row_stride +
             (dims == 3 ? std::size_t(std::max(store.skip_images, 0)) * l.image_stride : 0);
  return l;
}

void swap_bytes(std::uint8_t* p, const PixelDesc& desc, std::size_t n) {
  const int s = desc.swap ? desc.swap : elem_bytes(desc.elem);
  if (s == 1) return;
  const std::size_t elems = std::size_t(desc.bytes()) / std::size_t(s) * n;
  for (std::size_t i = 0; i < elems; ++i, p += s) {
    if (s == 2) {
      std::swap(p[0], p[1]);
    } else {
      std::swap(p[0], p[3]);
      std::swap(p[1], p[2]);
    }
  }
}

}  // namespace mgl::pixel
