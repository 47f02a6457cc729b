// A vertex after transform and lighting: clip coordinates plus the attributes that the
// rasterizer interpolates ("varyings"). Clipping produces new ClipVertex values by
// linear interpolation in clip space (GL 1.5 § 2.12), which is why every attribute
// lives in one flat float array that can be interpolated without knowing what it is.
#pragma once

#include <glm/vec4.hpp>

#include <array>

namespace mgl {

// Varying slots. Colour is all of them for now; texture coordinates, the secondary
// colour and the fog coordinate take the following slots when they arrive.
enum Varying : int {
  kVaryingColorR = 0,
  kVaryingColorG,
  kVaryingColorB,
  kVaryingColorA,
  kVaryingCount
};

inline constexpr int kMaxUserClipPlanes = 6;

struct ClipVertex {
  glm::vec4 position;  // clip coordinates
  std::array<float, kVaryingCount> varying;
  // Signed distances to the enabled user clip planes (inside when >= 0), interpolated at
  // cuts like the varyings.
  std::array<float, kMaxUserClipPlanes> clip_distance;
  float point_size;  // the derived point size (GL 1.5 § 3.3, with distance attenuation)
  // Outcode from transform: bit p set when the vertex is outside clip plane p, in the
  // clipper's plane order (tnl/clip.cpp), counting only the planes enabled.
  unsigned clip_mask;
};

}  // namespace mgl
