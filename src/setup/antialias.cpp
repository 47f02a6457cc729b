#include "setup/antialias.hpp"

#include "raster/coverage.hpp"

#include <cmath>

namespace mgl::setup::antialias {

float line_half_width(float width) { return width <= 1.0f ? 1.0f : 0.5f * width + 0.5f; }

Quad line_quad(const WindowVertex& a, const WindowVertex& b, float half_width) {
  const float dx = b.x - a.x, dy = b.y_down - a.y_down;
  // The direction as Mesa's aaline stage takes it, through the angle (atan2f, cosf and
  // sinf of the C library both sides call): dx / length differs in the last bits, which
  // move the corners and so the depth plane, and a line drawn twice in opposite
  // directions (each edge of a wireframe) then passes the depth test where Mesa's fails.
  const float angle = std::atan2(dy, dx);
  const float c = std::cos(angle), s = std::sin(angle);
  // aaline_line lengthens the coordinate by half a pixel at each end, as it does the quad,
  // except below a pixel's length: there the quad still reaches half a pixel past each
  // end but the coordinate's ends are at twice the half length, so that the along term
  // is a tent whose peak goes to 0 with the length (a line of length 0 would otherwise
  // keep coverage 0.5 at its centre).
  float half_length = 0.5f * std::sqrt(dx * dx + dy * dy);
  half_length = half_length < 0.5f ? 2.0f * half_length : half_length + 0.5f;
  const float t_l = 0.5f, t_w = half_width;
  Quad q;
  // Corners 0 and 1 start at a, 2 and 3 at b; 0 and 2 lie on the side of +(-s, c).
  const WindowVertex* from[4] = {&a, &a, &b, &b};
  const float along[4] = {-t_l, -t_l, t_l, t_l};
  const float across[4] = {t_w, -t_w, t_w, -t_w};
  for (int i = 0; i < 4; ++i) {
    WindowVertex& v = q.corner[i];
    v = *from[i];
    // Each offset in one expression, as Mesa writes it: (along * c - across * s).
    v.x += along[i] * c - across[i] * s;
    v.y_down += along[i] * s + across[i] * c;
    q.coord[i] = {i % 2 == 0 ? -half_width : half_width, half_width, i < 2 ? -half_length : half_length,
                  half_length};
  }
  q.triangle[0][0] = 2, q.triangle[0][1] = 1, q.triangle[0][2] = 0;
  q.triangle[1][0] = 3, q.triangle[1][1] = 1, q.triangle[1][2] = 2;
  return q;
}

float point_radius(float size, bool per_vertex) {
  if (per_vertex) return 0.5f * size;
  return size <= 2.0f ? 1.0f : 0.5f * size;
}

Quad point_quad(const WindowVertex& v, float radius) {
  // The disc's rim is at d = 1; coverage ramps from d = k, with k = (1 - 1/radius)^2
  // written out as Mesa computes it.
  float k = 1.0f / radius;
  k = 1.0f - 2.0f * k + k * k;
  const float sx[4] = {-1.0f, 1.0f, 1.0f, -1.0f}, sy[4] = {-1.0f, -1.0f, 1.0f, 1.0f};
  Quad q;
  for (int i = 0; i < 4; ++i) {
    WindowVertex& c = q.corner[i];
    c = v;
    c.x = sx[i] < 0.0f ? v.x - radius : v.x + radius;
    c.y_down = sy[i] < 0.0f ? v.y_down - radius : v.y_down + radius;
    q.coord[i] = {sx[i], sy[i], k, 1.0f};
  }
  q.triangle[0][0] = 0, q.triangle[0][1] = 1, q.triangle[0][2] = 2;
  q.triangle[1][0] = 0, q.triangle[1][1] = 2, q.triangle[1][2] = 3;
  return q;
}

void widen_for_coverage(raster::EdgePrimitive& prim) {
  for (int i = 0; i < prim.edge_count; ++i) {
    raster::EdgeFunction& e = prim.edge[static_cast<std::size_t>(i)];
    e.c += raster::half_pixel_reach(e);
  }
  prim.bounds.x0 -= 1, prim.bounds.y0 -= 1, prim.bounds.x1 += 1, prim.bounds.y1 += 1;
  prim.coverage.kind = raster::CoverageKind::polygon;
}

}  // namespace mgl::setup::antialias
