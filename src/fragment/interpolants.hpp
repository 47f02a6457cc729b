// The planes setup (src/setup) computes for a primitive and the fragment stage
// evaluates at each pixel: depth, 1/w and the varyings of the draw's layout. Defined
// here, where they are consumed, so that setup, the back end and the walks of
// src/raster all include downward.
//
// Coordinates: a plane is evaluated at GL window column x and at the y-down row
// r = height - 1 - y, with the pixel centre folded into a0, exactly as llvmpipe
// evaluates it (raster/primitives.hpp).
#pragma once

#include "state/varyings.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace mgl::fragment {

// a(x, r) = a0 + dadx * x + dady * r, evaluated with two fused multiply-adds in that
// order, as llvmpipe's fragment shader does on CPUs with FMA.
struct Plane {
  float a0 = 0.0f, dadx = 0.0f, dady = 0.0f;
  float at(float x, float r) const { return std::fma(dady, r, std::fma(dadx, x, a0)); }
};

struct Interpolants {
  Plane z;
  float z_offset = 0.0f;  // polygon offset, added to the interpolated depth as llvmpipe does
  Plane oow;
  // Indexed by the varying slots of tnl/clip_vertex.hpp; setup fills those of the draw's
  // layout (state/varyings.hpp) and gives the others constant zero planes.
  std::array<Plane, kVaryingCount> varying;
  const Plane& color(int c) const { return varying[static_cast<std::size_t>(kVaryingColorR + c)]; }
  const Plane& secondary_color(int c) const { return varying[static_cast<std::size_t>(kVaryingSecondaryR + c)]; }
};

}  // namespace mgl::fragment
