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

}  // namespace mgl::pixel
