// A vertex after transform and lighting: clip coordinates plus the attributes that the
// rasterizer interpolates ("varyings"). Clipping produces new ClipVertex values by
// linear interpolation in clip space (GL 1.5 § 2.12), which is why every attribute
// lives in one flat float array that can be interpolated without knowing what it is.
#pragma once

#include <glm/vec4.hpp>

#include <array>

namespace mgl {

// Texture units whose coordinates are varyings (GL_MAX_TEXTURE_UNITS, as Mesa's OSMesa
// reports it; state/client_arrays.hpp checks the two agree).
inline constexpr int kVaryingTextureUnits = 8;

// Varying slots. The first kVaryingCount reach the rasterizer; the back-facing colours
// of two-sided lighting follow them, carried through clipping until setup knows the
// facing and puts them in the front slots (as llvmpipe's setup does). A draw's varying
// layout (state/validate.hpp) names the slots it carries: the colours, the coordinates
// (s, t, r, q) of each enabled texture unit, the fog coordinate when fog is on.
enum Varying : int {
  kVaryingColorR = 0,
  kVaryingColorG,
  kVaryingColorB,
  kVaryingColorA,
  kVaryingSecondaryR,  // GL 1.4 secondary colour (alpha has no use, § 3.9)
  kVaryingSecondaryG,
  kVaryingSecondaryB,
  kVaryingColorCount,  // the colour slots, which flat shading affects (§ 2.14.7)
  kVaryingTexCoord0 = kVaryingColorCount,  // unit u's s, t, r, q at kVaryingTexCoord0 + 4u
  kVaryingFogCoord = kVaryingTexCoord0 + 4 * kVaryingTextureUnits,  // eye distance or glFogCoord (§ 3.10)
  kVaryingCount,
  kVaryingBackColorR = kVaryingCount,
  kVaryingBackColorG,
  kVaryingBackColorB,
  kVaryingBackColorA,
  kVaryingBackSecondaryR,
  kVaryingBackSecondaryG,
  kVaryingBackSecondaryB,
  kClipVaryingCount
};
// The colour slots (primary and secondary) that have back counterparts, and how far
// after its front slot each back slot is.
inline constexpr int kFaceColorVaryings = kVaryingSecondaryB + 1;
inline constexpr int kBackVaryingOffset = kVaryingBackColorR - kVaryingColorR;
static_assert(kBackVaryingOffset + kFaceColorVaryings == kClipVaryingCount, "one back slot per colour slot");

// Flat shading (GL 1.5 § 2.14.7) gives every vertex of a primitive the provoking
// vertex's colours, front and back; any other varying keeps its own value.
inline void copy_colors(std::array<float, kClipVaryingCount>& to, const std::array<float, kClipVaryingCount>& from) {
  for (int k = 0; k < kFaceColorVaryings; ++k) {
    to[static_cast<std::size_t>(kVaryingColorR + k)] = from[static_cast<std::size_t>(kVaryingColorR + k)];
    to[static_cast<std::size_t>(kVaryingBackColorR + k)] = from[static_cast<std::size_t>(kVaryingBackColorR + k)];
  }
}

inline constexpr int kMaxUserClipPlanes = 6;

// The varyings come last: a draw without texturing or fog touches only the colours at
// their front.
struct ClipVertex {
  glm::vec4 position;  // clip coordinates
  float point_size;  // the derived point size (GL 1.5 § 3.3, with distance attenuation)
  // Outcode from transform: bit p set when the vertex is outside clip plane p, in the
  // clipper's plane order (tnl/clip.cpp), counting only the planes enabled.
  unsigned clip_mask;
  std::array<float, kClipVaryingCount> varying;
};

}  // namespace mgl
