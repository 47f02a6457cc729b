// Post-setup primitives: what setup (src/setup) hands to the back end. Everything is
// resolved to integers and plane equations so a rasterizer, on any thread and for any
// tile, needs nothing but the primitive, a RasterState and the framebuffer.
//
// Coordinates: pixel (x, y) is GL window column x and row y (y up). Plane equations are
// evaluated at x and at the y-down row r = height - 1 - y with the pixel centre folded
// into a0, exactly as llvmpipe evaluates them, so interpolation rounds as Mesa's does.
#pragma once

#include "raster/raster_state.hpp"
#include "surface/framebuffer.hpp"
#include "tnl/clip_vertex.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace mgl::raster {

// a(x, r) = a0 + dadx * x + dady * r, evaluated with two fused multiply-adds in that
// order, as llvmpipe's fragment shader does on CPUs with FMA.
struct Plane {
  float a0 = 0.0f, dadx = 0.0f, dady = 0.0f;
  float at(float x, float r) const { return std::fma(dady, r, std::fma(dadx, x, a0)); }
};

// An edge function in 1/256-pixel units: E(x, y) = c + dx * x + dy * y for the pixel
// centre (x, y); the pixel is on the inner side when E >= 0. The fill rule's tie
// breaking is already folded into c.
struct EdgeFunction {
  std::int64_t c, dx, dy;
};

// Clip rectangle in pixels, inclusive minimum, exclusive maximum.
struct Rect {
  int x0, y0, x1, y1;
};

struct Interpolants {
  Plane z;
  float z_offset = 0.0f;  // polygon offset, added to the interpolated depth as llvmpipe does
  Plane oow;
  std::array<Plane, kVaryingCount> varying;
};

// A convex region bounded by up to four edge functions, with the planes that
// interpolate depth and varyings across it. Triangles use three edges; llvmpipe
// rasterizes lines and points as quads, so they use four.
struct EdgePrimitive {
  int edge_count = 3;
  bool polygon_stipple = false;  // a filled polygon under GL_POLYGON_STIPPLE
  std::array<EdgeFunction, 4> edge;
  Rect bounds;  // pixels whose centres may be covered (a superset is fine)
  Interpolants interp;
};

void draw_edge_primitive(const RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, const Rect& clip);

}  // namespace mgl::raster
