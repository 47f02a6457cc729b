// Post-setup primitives: what setup (src/setup) hands to the back end. Everything is
// resolved to integers and plane equations so a rasterizer, on any thread and for any
// tile, needs nothing but the primitive, a RasterState and the framebuffer.
//
// Coordinates: pixel (x, y) is GL window column x and row y (y up). Plane equations
// (fragment/interpolants.hpp) are evaluated at x and at the y-down row r = height - 1 - y
// with the pixel centre folded into a0, exactly as llvmpipe evaluates them, so
// interpolation rounds as Mesa's does.
#pragma once

#include "fragment/interpolants.hpp"
#include "fragment/raster_state.hpp"
#include "surface/framebuffer.hpp"
#include "state/varyings.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace mgl::raster {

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

// Antialiasing (GL 1.5 § 3.3.2, 3.4.2, 3.5.6): which coverage function
// (raster/coverage.hpp) multiplies a fragment's alpha, and what it reads.
enum class CoverageKind : std::uint8_t { none, line, point, polygon };

struct CoverageInputs {
  CoverageKind kind = CoverageKind::none;
  // Smooth lines and points carry a four-component coordinate interpolated across their
  // quad (premultiplied by 1/w, divided by `oow` per pixel): for lines (distance across,
  // half width, distance along, half length), for points (x, y, k, 1) on the unit disc.
  // Polygons read only the edges.
  std::array<fragment::Plane, 4> coord;
  fragment::Plane oow;
};

// A convex region bounded by up to four edge functions, with the planes that
// interpolate depth and varyings across it. Triangles use three edges; llvmpipe
// rasterizes lines and points as quads, so they use four.
struct EdgePrimitive {
  int edge_count = 3;
  bool polygon_stipple = false;  // a filled polygon under GL_POLYGON_STIPPLE
  std::array<EdgeFunction, 4> edge;
  Rect bounds;  // pixels whose centres may be covered (a superset is fine)
  fragment::Interpolants interp;
  CoverageInputs coverage;
};

void draw_edge_primitive(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, const Rect& clip);

}  // namespace mgl::raster
