// Setup of antialiased primitives (GL 1.5 § 3.3.2, 3.4.2, 3.5.6).
//
// llvmpipe antialiases lines and points through Mesa's draw module: each smooth line
// or point becomes a quad of two triangles carrying an extra coordinate from which the
// fragment code derives coverage (draw_pipe_aaline.c, draw_pipe_aapoint.c). The quads
// are built here with the same float arithmetic, in gallium's y-down window space;
// setup rasterizes their triangles like any other, and raster/coverage.hpp turns the
// interpolated coordinate into alpha. llvmpipe ignores GL_POLYGON_SMOOTH; miniGL
// follows the specification there (widen_for_coverage).
#pragma once

#include "raster/primitives.hpp"
#include "setup/window_vertex.hpp"

#include <array>

namespace mgl::setup::antialias {

struct Quad {
  WindowVertex corner[4];
  std::array<float, 4> coord[4];  // the coverage coordinate at each corner
  int triangle[2][3];             // corner indices, in the order Mesa emits them
};

// The half width of a smooth line's quad: one pixel up to width 1, else half the width
// plus half a pixel.
float line_half_width(float width);

// The quad of a smooth line from a to b (after stippling): half a pixel longer at
// each end, `half_width` to either side.
Quad line_quad(const WindowVertex& a, const WindowVertex& b, float half_width);

// The radius of a smooth point: half its size from the vertex when sizes are per
// vertex (distance attenuation), else one pixel up to size 2 and half the size above.
float point_radius(float size, bool per_vertex);

// The square of a smooth point, `radius` to each side of its centre.
Quad point_quad(const WindowVertex& v, float radius);

// A smooth polygon (§ 3.5.6) reaches every pixel whose square it touches: its edges
// move out by half a pixel square and its bounds grow by a pixel; the coverage function
// measures the area inside the original edges.
void widen_for_coverage(raster::EdgePrimitive& prim);

}  // namespace mgl::setup::antialias
