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
#include <cstdint>

namespace mgl::raster {

struct Plane {
  float a0 = 0.0f, dadx = 0.0f, dady = 0.0f;
  float at(float x, float r) const { return a0 + dadx * x + dady * r; }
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
  Plane oow;
  std::array<Plane, kVaryingCount> varying;
};

struct Triangle {
  std::array<EdgeFunction, 3> edge;
  Rect bounds;  // pixels whose centres may be covered
  Interpolants interp;
};

// A fragment-producing line or point, rasterized by its own rule.
struct LineSegment {
  float x0, y0, x1, y1;  // GL window coordinates
  float z0, z1, oow0, oow1;
  std::array<float, kVaryingCount> v0, v1;  // varyings, premultiplied by oow when perspective
};

struct Point {
  float x, y, z;
  std::array<float, kVaryingCount> varying;
};

void draw_triangle(const RasterState& state, const Triangle& tri, Framebuffer& fb, const Rect& clip);
void draw_line(const RasterState& state, const LineSegment& line, Framebuffer& fb, const Rect& clip);
void draw_point(const RasterState& state, const Point& point, Framebuffer& fb, const Rect& clip);

}  // namespace mgl::raster
