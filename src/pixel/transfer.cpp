#include "pixel/transfer.hpp"

#include "util/clamp.hpp"

#include <emmintrin.h>

namespace mgl::pixel {

void transfer_rgba(const PixelTransferState& t, const PixelMaps& maps, float* rgba, std::size_t n, bool clamp) {
  for (std::size_t c = 0; c < 4; ++c) {
    if (t.scale[c] == 1.0f && t.bias[c] == 0.0f) continue;
    for (std::size_t i = 0; i < n; ++i) rgba[4 * i + c] = rgba[4 * i + c] * t.scale[c] + t.bias[c];
  }
  if (t.map_color) {
    for (std::size_t c = 0; c < 4; ++c) {
      const PixelMap& m = maps[GLenum(GL_PIXEL_MAP_R_TO_R + c)];  // enums: GL_PIXEL_MAP_R_TO_R .. GL_PIXEL_MAP_A_TO_A
      const float scale = float(m.size - 1);
      for (std::size_t i = 0; i < n; ++i) {
        // _mesa_lroundevenf: cvtss2si under the default rounding mode. A NaN (an infinite scale
        // times 0, a NaN bias) takes entry 0, as Mesa's 64-bit conversion truncated to int does.
        const int k = _mm_cvtss_si32(_mm_set_ss(clamp_unit(rgba[4 * i + c]) * scale));
        rgba[4 * i + c] = m.values[std::size_t(k)];
      }
    }
  }
  if (clamp)
    for (std::size_t i = 0; i < 4 * n; ++i) rgba[i] = clamp_unit_keep_nan(rgba[i]);
}

void transfer_stencil(const PixelTransferState& t, const PixelMaps& maps, std::uint8_t* s, std::size_t n) {
  if (t.index_shift != 0 || t.index_offset != 0) {
    const int shift = t.index_shift, offset = t.index_offset;
    for (std::size_t i = 0; i < n; ++i) {
      // Shifts of 32 or more are undefined in C; x86-64 counts them modulo 32.
      const unsigned v = s[i];
      const unsigned shifted = shift > 0 ? v << (unsigned(shift) & 31u) : shift < 0 ? v >> ((0u - unsigned(shift)) & 31u) : v;
      s[i] = std::uint8_t(shifted + unsigned(offset));
    }
  }
  if (t.map_stencil) {
    const PixelMap& m = maps[GL_PIXEL_MAP_S_TO_S];
    const unsigned mask = unsigned(m.size - 1);
    for (std::size_t i = 0; i < n; ++i) {
      // (GLubyte) of the float entry: through a 32-bit integer on x86-64.
      const float v = m.values[s[i] & mask];
      s[i] = std::uint8_t(v > -2147483648.0f && v < 2147483648.0f ? std::int32_t(v) : INT32_MIN);
    }
  }
}

}  // namespace mgl::pixel
