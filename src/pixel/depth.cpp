#include "pixel/depth.hpp"

#include <cstring>
#include <emmintrin.h>

namespace mgl::pixel {

std::uint64_t trunc_u64(double v) {
  if (!(v > -9.2e18 && v < 9.2e18)) return 0;
  return std::uint64_t(std::int64_t(v));
}

float depth_to_float(GLenum type, const std::uint8_t* p, bool& clamp) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return float(*p) / 255.0f;
    case GL_BYTE: {
      clamp = true;
      const auto b = std::int8_t(*p);
      return b == 0 ? 0.0f : (2.0f * float(b) + 1.0f) * (1.0f / 255.0f);
    }
    case GL_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return float(v) * (1.0f / 65535.0f);
    }
    case GL_SHORT: {
      clamp = true;
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return v == 0 ? 0.0f : (2.0f * float(v) + 1.0f) * (1.0f / 65535.0f);
    }
    case GL_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return float(double(v) * double(1.0f / 4294967295.0));
    }
    case GL_INT: {
      clamp = true;
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return float(double(2.0f * float(v) + 1.0f) * double(1.0f / 4294967294.0));
    }
    default: {
      clamp = true;
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

void pack_depth_span(const float* depth, std::size_t n, GLenum type, std::uint8_t* dst) {
  for (std::size_t i = 0; i < n; ++i) {
    const float d = depth[i];
    switch (type) {
      case GL_UNSIGNED_BYTE: dst[i] = std::uint8_t(trunc_u64(d * 255.0f)); break;
      case GL_BYTE: dst[i] = std::uint8_t((std::int32_t(trunc_u64(255.0f * d)) - 1) / 2); break;
      case GL_UNSIGNED_SHORT: {
        const auto v = std::uint16_t(_mm_cvtss_si64(_mm_set_ss(d * 65535.0f)));
        std::memcpy(dst + 2 * i, &v, 2);
        break;
      }
      case GL_SHORT: {
        const auto v = std::int16_t((std::int32_t(trunc_u64(65535.0f * d)) - 1) / 2);
        std::memcpy(dst + 2 * i, &v, 2);
        break;
      }
      case GL_UNSIGNED_INT: {
        const auto v = std::uint32_t(trunc_u64(double(d) * 4294967295.0));
        std::memcpy(dst + 4 * i, &v, 4);
        break;
      }
      case GL_INT: {
        const auto v = std::int32_t(trunc_u64(2147483647.0 * double(d)));
        std::memcpy(dst + 4 * i, &v, 4);
        break;
      }
      default: std::memcpy(dst + 4 * i, &d, 4); break;
    }
  }
}

void scale_and_bias_depth(float* d, std::size_t n, float scale, float bias) {
  for (std::size_t i = 0; i < n; ++i) {
    const float v = d[i] * scale + bias;
    d[i] = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
  }
}

float stored_depth_to_float(std::uint32_t z, int bits) {
  if (bits == 16) return float(z) * (1.0f / 65535.0f);
  if (bits == 24) return float(double(z & 0xffffff) * (1.0 / double(0xffffff)));
  return float(double(z) * (1.0 / 0xffffffff));
}

float sampled_depth(std::uint32_t z, int bits) {
  if (bits == 16) return float(z & 0xffff) * float(1.0 / 65535.0);
  if (bits == 24) return float(z & 0xffffff) * float(1.0 / 16777215.0);
  // 1.0 with the top 23 bits as mantissa, less 1.0: exact, then one rounding.
  return float(z >> 9) * 0x1p-23f * float(8388608.0 / 8388607.0);
}

float drawpixels_depth(GLenum type, float v) {
  switch (type) {
    case GL_UNSIGNED_SHORT: return sampled_depth(std::uint32_t(trunc_u64(v * 65535.0f)) & 0xffffu, 16);
    case GL_UNSIGNED_INT: {
      const double z = double(v) * 4294967295.0;
      return sampled_depth(z >= 4294967295.0 ? 0xffffffffu : std::uint32_t(trunc_u64(z)), 32);
    }
    case GL_FLOAT: return v;
    default: return sampled_depth(std::uint32_t(trunc_u64(v * 16777215.0f)), 24);
  }
}

float drawpixels_depth(GLenum type, const std::uint8_t* p) {
  if (type == GL_UNSIGNED_SHORT) {
    std::uint16_t z;
    std::memcpy(&z, p, 2);
    return sampled_depth(z, 16);
  }
  if (type == GL_UNSIGNED_INT) {
    std::uint32_t z;
    std::memcpy(&z, p, 4);
    return sampled_depth(z, 32);
  }
  bool clamp = false;
  const float v = depth_to_float(type, p, clamp);
  return drawpixels_depth(type, v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v));  // NaN stays, as Mesa's CLAMP keeps it
}

}  // namespace mgl::pixel
