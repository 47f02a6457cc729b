// Pixel transfer state (GL 1.5 § 3.6.3, tables 6.17-6.18): the scales and biases, the
// index shift and offset, the map enables and the zoom (GL_PIXEL_MODE_BIT, which also
// holds the read buffer), and the ten pixel maps of glPixelMap, which no group holds.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstddef>

namespace mgl {

inline constexpr int kMaxPixelMapTable = 256;  // Mesa's MAX_PIXEL_MAP_TABLE
inline constexpr int kPixelMapCount = 10;      // GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A

struct PixelTransferState {
  std::array<GLfloat, 4> scale{1.0f, 1.0f, 1.0f, 1.0f};  // GL_RED_SCALE .. GL_ALPHA_SCALE
  std::array<GLfloat, 4> bias{};                         // GL_RED_BIAS .. GL_ALPHA_BIAS
  GLfloat depth_scale = 1.0f, depth_bias = 0.0f;
  GLint index_shift = 0, index_offset = 0;
  bool map_color = false, map_stencil = false;
  GLfloat zoom_x = 1.0f, zoom_y = 1.0f;

  bool scale_or_bias() const {
    for (int c = 0; c < 4; ++c)
      if (scale[std::size_t(c)] != 1.0f || bias[std::size_t(c)] != 0.0f) return true;
    return false;
  }
  bool stencil_transfer() const { return index_shift != 0 || index_offset != 0 || map_stencil; }
};

// One map: its size (a power of two for the index maps) and its entries, as Mesa keeps
// them: colour maps clamped to [0, 1], S_TO_S rounded, I_TO_I as given.
struct PixelMap {
  GLint size = 1;
  std::array<GLfloat, kMaxPixelMapTable> values{};
};

struct PixelMaps {
  std::array<PixelMap, kPixelMapCount> maps{};
  // The map named by `name` (GL_PIXEL_MAP_I_TO_I ..), or null.
  PixelMap* find(GLenum name) {
    return name >= GL_PIXEL_MAP_I_TO_I && name <= GL_PIXEL_MAP_A_TO_A ? &maps[name - GL_PIXEL_MAP_I_TO_I] : nullptr;
  }
  const PixelMap& operator[](GLenum name) const { return maps[name - GL_PIXEL_MAP_I_TO_I]; }
};

}  // namespace mgl
