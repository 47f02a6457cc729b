// Coverage of antialiased primitives (GL 1.5 § 3.2: "coverage ... multiplies the
// fragment's alpha"), evaluated per fragment after the colour is interpolated.
//
// Smooth lines and points use the arithmetic of the fragment code Mesa's draw module
// adds for them (nir_lower_aaline_fs, nir_lower_aapoint_fs), in its operation order
// and unfused, so that alpha rounds as llvmpipe's does. Smooth polygons, which
// llvmpipe does not antialias, get the exact area of the pixel square inside the
// polygon, as § 3.5.6 specifies.
#pragma once

#include "raster/primitives.hpp"
#include "fragment/raster_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace mgl::raster {

// How far an edge function rises from a pixel's centre to the farthest corner of its
// square. Setup adds it to the edges of a smooth polygon so that every pixel the polygon
// touches is visited; polygon_coverage() takes it off again.
inline std::int64_t half_pixel_reach(const EdgeFunction& e) { return (std::abs(e.dx) + std::abs(e.dy)) / 2; }

namespace coverage_detail {

// NIR's fsat, lowered for llvmpipe to min(max(v, 0), 1).
inline float saturate(float v) { return std::min(std::max(v, 0.0f), 1.0f); }

// c = (across, half width, along, half length): the quad reaches half a pixel past each
// end and `half width` to each side (draw_pipe_aaline.c); coverage falls linearly over
// the last pixel on every side. nir_lower_aaline_fs multiplies the two saturated terms
// and nothing else: lines shorter than a pixel get their tent from the half length
// aaline_line gives them (antialias.cpp, line_quad), not from here.
inline float line(const float c[4]) {
  const float across = saturate(c[1] - std::fabs(c[0]));
  const float along = saturate(c[3] - std::fabs(c[2]));
  return across * along;
}

// c = (x, y, k, 1) on the point's unit disc, d = x^2 + y^2 (squared, as Mesa's
// NORMALIZE 0). Outside the disc the fragment is discarded (negative result).
// draw_pipe_aapoint.c documents coverage 1 inside d <= k, falling as (1 - d) / (1 - k)
// towards the rim; Mesa 22.3's NIR lowering (nir_lower_aapoint_fs) selects the two
// the other way round, so the rim ring keeps its full alpha and the inner disc gets
// (1 - d) / (1 - k) >= 1, which the colour clamp takes back to 1 unless alpha was
// below 1. miniGL draws what llvmpipe draws (expected-differences.txt, smooth-points).
inline float point(const float c[4]) {
  const float d = c[0] * c[0] + c[1] * c[1];
  if (c[3] < d) return -1.0f;
  const float ramp = (1.0f / (c[3] - c[2])) * (c[3] - d);
  return c[2] >= d ? ramp : 1.0f;
}

// The area of pixel (x, y)'s square on the inner side of every edge (exact but for
// double rounding): the square clipped by each half-plane, Sutherland-Hodgman, then
// the shoelace formula. Corners are relative to the pixel centre, in pixels.
template <int Edges>
float polygon(const EdgePrimitive& prim, int x, int y) {
  constexpr int kMax = 4 + Edges;
  double px[kMax], py[kMax], qx[kMax], qy[kMax];
  int n = 4;
  px[0] = -0.5, py[0] = -0.5, px[1] = 0.5, py[1] = -0.5, px[2] = 0.5, py[2] = 0.5, px[3] = -0.5, py[3] = 0.5;
  for (int i = 0; i < Edges; ++i) {
    const EdgeFunction& e = prim.edge[static_cast<std::size_t>(i)];
    const double centre = static_cast<double>(e.c - half_pixel_reach(e) + e.dx * x + e.dy * y);
    const double ex = static_cast<double>(e.dx), ey = static_cast<double>(e.dy);
    // An edge with the whole square strictly inside clips nothing: every vertex left
    // (the square's, or a clipped one inside it, whose value here is at least the
    // nearest corner's, 0.5 or more, far above the rounding) is kept as it is, so
    // skipping it changes no bit. Most pixels a smooth polygon's edge crosses lie
    // inside its other edges.
    if (centre - 0.5 * (std::fabs(ex) + std::fabs(ey)) > 0.0) continue;
    int m = 0;
    for (int j = 0; j < n; ++j) {
      const int k = (j + 1) % n;
      const double ej = centre + ex * px[j] + ey * py[j], ek = centre + ex * px[k] + ey * py[k];
      if (ej >= 0.0) qx[m] = px[j], qy[m] = py[j], ++m;
      if ((ej >= 0.0) != (ek >= 0.0)) {
        const double t = ej / (ej - ek);
        qx[m] = px[j] + t * (px[k] - px[j]), qy[m] = py[j] + t * (py[k] - py[j]), ++m;
      }
    }
    n = m;
    if (n == 0) return 0.0f;
    std::copy(qx, qx + n, px);
    std::copy(qy, qy + n, py);
  }
  double twice_area = 0.0;
  for (int j = 0; j < n; ++j) {
    const int k = (j + 1) % n;
    twice_area += px[j] * py[k] - px[k] * py[j];
  }
  return static_cast<float>(std::clamp(0.5 * twice_area, 0.0, 1.0));
}

}  // namespace coverage_detail

// The one hook of the pixel walk: multiplies the fragment's alpha (rgba[3]) by its
// coverage at pixel (x, y), whose plane coordinates are (fx, r). Returns false when
// the fragment is discarded. Smooth lines keep their zero-coverage fragments, as
// Mesa's do (their colour is written with alpha 0).
inline bool apply_coverage(const EdgePrimitive& prim, int x, int y, float fx, float r, float* rgba) {
  const CoverageInputs& in = prim.coverage;
  float coverage;
  if (in.kind == CoverageKind::polygon) {
    coverage = prim.edge_count == 3 ? coverage_detail::polygon<3>(prim, x, y) : coverage_detail::polygon<4>(prim, x, y);
    if (!(coverage > 0.0f)) return false;
  } else {
    const float wc = 1.0f / in.oow.at(fx, r);
    float c[4];
    for (int k = 0; k < 4; ++k) c[k] = in.coord[static_cast<std::size_t>(k)].at(fx, r) * wc;
    if (in.kind == CoverageKind::line) {
      coverage = coverage_detail::line(c);
    } else {
      coverage = coverage_detail::point(c);
      if (coverage < 0.0f) return false;
    }
  }
  rgba[3] = rgba[3] * coverage;
  return true;
}

}  // namespace mgl::raster
