#include "pixel/pack.hpp"

#include "pixel/convert.hpp"
#include "pixel/depth.hpp"
#include "pixel/transfer.hpp"
#include "util/clamp.hpp"

#include <cstring>
#include <vector>

namespace mgl::pixel {

const PixelDesc& framebuffer_color_desc() {
  static const PixelDesc desc = [] {
    PixelDesc d;
    d.elem = Elem::u8;
    d.count = 4;
    d.swizzle = {0, 1, 2, 3};
    d.mesa_format = true;
    return d;
  }();
  return desc;
}

namespace {

// Mesa's float-to-32-bit conversions overflow at 1.0 (x * 4294967295.0f rounds to 2^32,
// which wraps to 0; the signed one to INT_MIN). § 4.3.2's table 4.7 gives the largest
// value: put it where the product overflowed.
void saturate_32(const PixelDesc& from, const float* src, const PixelDesc& dst, std::uint8_t* out, std::size_t n) {
  if (dst.packed || (dst.elem != Elem::u32 && dst.elem != Elem::s32)) return;
  const bool u = dst.elem == Elem::u32;
  const float top = u ? 4294967296.0f : 2147483648.0f;
  const float scale = u ? 4294967295.0f : 2147483647.0f;
  const auto holds = dst.holds();
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint8_t j = 0; j < dst.count; ++j) {
      const std::uint8_t c = holds[j];
      if (c > 3 || from.swizzle[c] > 3) continue;
      if (src[i * from.count + from.swizzle[c]] * scale >= top) {
        const std::uint32_t v = u ? 0xFFFFFFFFu : 0x7FFFFFFFu;
        std::memcpy(out + (i * dst.count + j) * 4, &v, 4);
      }
    }
}

}  // namespace

void pack_color_row(const PixelTransferState& t, const PixelMaps& maps, const std::uint8_t* rgba8, std::size_t n,
                    GLenum format, const PixelDesc& dst, std::uint8_t* out) {
  const bool luminance = format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA;
  const bool transfer = rgba_transfer(t);
  if (!transfer && !luminance) {
    convert_row(framebuffer_color_desc(), rgba8, dst, out, n);
    return;
  }
  static const PixelDesc rgba_float = *client_desc(GL_RGBA, GL_FLOAT);
  thread_local std::vector<float> rgba;
  rgba.resize(4 * n);
  convert_row(framebuffer_color_desc(), rgba8, rgba_float, reinterpret_cast<std::uint8_t*>(rgba.data()), n);
  if (transfer) transfer_rgba(t, maps, rgba.data(), n, true);
  if (!luminance) {
    convert_row(rgba_float, reinterpret_cast<const std::uint8_t*>(rgba.data()), dst, out, n);
    saturate_32(rgba_float, rgba.data(), dst, out, n);
    return;
  }
  // Mesa's _mesa_pack_luminance_from_rgba_float: (R + G) + B, clamped; alpha as it is.
  const PixelDesc lum_float = *client_desc(format, GL_FLOAT);
  const std::size_t k = lum_float.count;
  thread_local std::vector<float> lum;
  lum.resize(k * n);
  for (std::size_t i = 0; i < n; ++i) {
    lum[k * i] = clamp_unit_keep_nan(rgba[4 * i] + rgba[4 * i + 1] + rgba[4 * i + 2]);
    if (k == 2) lum[k * i + 1] = rgba[4 * i + 3];
  }
  convert_row(lum_float, reinterpret_cast<const std::uint8_t*>(lum.data()), dst, out, n);
  saturate_32(lum_float, lum.data(), dst, out, n);
}

void pack_depth_row(const PixelTransferState& t, const std::uint32_t* z, int bits, std::size_t n, GLenum type,
                    bool swap, std::uint8_t* out) {
  const bool scale_bias = t.depth_scale != 1.0f || t.depth_bias != 0.0f;
  if (!scale_bias && !swap && type == GL_UNSIGNED_INT) {
    // Mesa's read_uint_depth_pixels: the bits replicated into 32 (so 1.0 reads 0xFFFFFFFF).
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t d = z[i];
      const std::uint32_t v = bits == 24 ? (d << 8) | (d >> 16) : bits == 16 ? (d << 16) | d : d;
      std::memcpy(out + 4 * i, &v, 4);
    }
    return;
  }
  if (!scale_bias && type == GL_UNSIGNED_SHORT && bits == 16) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto v = std::uint16_t(z[i]);
      std::memcpy(out + 2 * i, &v, 2);
    }
    return;
  }
  thread_local std::vector<float> d;
  d.resize(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = stored_depth_to_float(z[i], bits);
  if (scale_bias) scale_and_bias_depth(d.data(), n, t.depth_scale, t.depth_bias);
  pack_depth_span(d.data(), n, type, out);
}

void pack_stencil_row(const PixelTransferState& t, const PixelMaps& maps, const std::uint8_t* s, std::size_t n,
                      GLenum type, std::uint8_t* out) {
  thread_local std::vector<std::uint8_t> v;
  v.assign(s, s + n);
  if (t.stencil_transfer()) transfer_stencil(t, maps, v.data(), n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t x = v[i];
    switch (type) {
      case GL_UNSIGNED_BYTE: out[i] = x; break;
      case GL_BYTE: out[i] = x & 0x7F; break;
      case GL_UNSIGNED_SHORT:
      case GL_SHORT: {
        const std::uint16_t w = x;
        std::memcpy(out + 2 * i, &w, 2);
        break;
      }
      case GL_UNSIGNED_INT:
      case GL_INT: {
        const std::uint32_t w = x;
        std::memcpy(out + 4 * i, &w, 4);
        break;
      }
      case GL_FLOAT: {
        const float f = x;
        std::memcpy(out + 4 * i, &f, 4);
        break;
      }
      default: break;
    }
  }
}

}  // namespace mgl::pixel
