// A vertex after transform and lighting: clip coordinates plus the attributes that the
// rasterizer interpolates ("varyings"). Clipping produces new ClipVertex values by
// linear interpolation in clip space (GL 1.5 § 2.12), which is why every attribute
// lives in one flat float array that can be interpolated without knowing what it is.
#pragma once

#include "state/varyings.hpp"

#include <glm/vec4.hpp>

#include <array>

namespace mgl {

// Flat shading (GL 1.5 § 2.14.7) gives every vertex of a primitive the provoking
// vertex's colours, front and back; any other varying keeps its own value.
inline void copy_colors(std::array<float, kClipVaryingCount>& to, const std::array<float, kClipVaryingCount>& from) {
  for (int k = 0; k < kFaceColorVaryings; ++k) {
    to[static_cast<std::size_t>(kVaryingColorR + k)] = from[static_cast<std::size_t>(kVaryingColorR + k)];
    to[static_cast<std::size_t>(kVaryingBackColorR + k)] = from[static_cast<std::size_t>(kVaryingBackColorR + k)];
  }
}

// The varyings come last: a draw without texturing or fog touches only the colours at
// their front.
struct ClipVertex {
  glm::vec4 position;  // clip coordinates
  float point_size;  // the derived point size (GL 1.5 § 3.3, with distance attenuation)
  // Outcode from transform: bit p set when the vertex is outside clip plane p, in the
  // clipper's plane order (tnl/clip.hpp), counting only the planes enabled.
  unsigned clip_mask;
  std::array<float, kClipVaryingCount> varying;
};

}  // namespace mgl
