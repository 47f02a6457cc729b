// Points (GL 1.5 § 3.3) as llvmpipe draws GL's legacy points (lp_setup_point.c);
// smooth points become antialias.cpp's quads.
#include "setup/setup.hpp"

#include "state/context.hpp"
#include "backend/tiles.hpp"
#include "setup/fixed_point.hpp"
#include "setup/planes.hpp"
#include "state/varyings.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

namespace mgl::setup {

// Points as llvmpipe draws GL's legacy (non-sprite) points (§ 3.3): a square of integer
// size around the pixel that contains the point, found from the position snapped
// without the half-pixel offset; every varying is the vertex's own.
void Setup::point(const WindowVertex& v) {
  if (stipple_resets_) stipple_counter_ = 0.0f;
  if (!snappable(v.x, v.y_down)) return;
  const float requested = std::isfinite(v.point_size) ? std::min(v.point_size, kMaxPointSize) : 1.0f;
  if (s_.point_smooth)
    return smooth_quad(antialias::point_quad(v, antialias::point_radius(requested, s_.point_size_per_vertex)),
                       raster::CoverageKind::point);
  // Widths round half down to a whole number of pixels, at least one.
  const std::int64_t fixed = round_half_away(requested * static_cast<float>(kSubpixelOne));
  const std::int64_t size =
      std::max<std::int64_t>(kSubpixelOne, (fixed + kSubpixelOne / 2 - 1) & ~(kSubpixelOne - 1)) / kSubpixelOne;
  const std::int64_t x0 = round_half_away(v.x * static_cast<float>(kSubpixelOne));
  // The bottom-left fill convention moves y-down positions on a pixel boundary up a row.
  const std::int64_t y0 = round_half_away(v.y_down * static_cast<float>(kSubpixelOne)) - 1;
  std::int64_t col, row;  // first column and y-down row of the square
  if (size % 2 == 1) {
    col = floor_div(x0, kSubpixelOne) - (size - 1) / 2;
    row = floor_div(y0, kSubpixelOne) - (size - 1) / 2;
  } else {
    col = floor_div(x0 + kSubpixelOne / 2, kSubpixelOne) - size / 2;
    row = floor_div(y0 + kSubpixelOne / 2, kSubpixelOne) - size / 2;
  }
  // Corners half a pixel outside the covered centres, so no centre lies on an edge.
  const std::int64_t half = kSubpixelOne / 2;
  const std::int64_t l = col * kSubpixelOne - half, r = (col + size - 1) * kSubpixelOne + half;
  const std::int64_t t = row * kSubpixelOne - half, b = (row + size - 1) * kSubpixelOne + half;
  const FixedCorner q[4] = {{l, t}, {l, b}, {r, b}, {r, t}};
  const int height = fb_.height();
  raster::EdgePrimitive& prim = new_primitive();
  prim.edge_count = 4;
  for (int i = 0; i < 4; ++i) prim.edge[i] = gl_edge(q[i], q[(i + 1) % 4], height);
  prim.bounds = gl_bounds(q, 4, height);
  fragment::Interpolants& in = prim.interp;
  in.z = constant_plane(v.z);
  in.oow = constant_plane(1.0f);
  const VaryingLayout& layout = *s_.layout;
  for (int j = 0; j < layout.unused_count; ++j) in.varying[layout.unused[j]] = constant_plane(0.0f);
  for (int j = 0; j < layout.flat_count; ++j) in.varying[layout.flat[j]] = constant_plane(v.varying[layout.flat[j]]);
  for (int j = 0; j < layout.smooth_count; ++j) in.varying[layout.smooth[j]] = constant_plane(v.varying[layout.smooth[j]]);
  emit(prim, s_.point_slot);
}

}  // namespace mgl::setup
