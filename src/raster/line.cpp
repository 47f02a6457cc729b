// Aliased line rasterization (GL 1.5 § 3.4.1). A 1-pixel line produces one fragment per
// column (x-major) or row (y-major) whose centre lies on the half-open span from the
// first endpoint towards the second, the usual approximation of the diamond-exit rule.
// Issue #3 replaces this with llvmpipe's exact rule, wide lines and stipple.
#include "fragment/fragment_ops.hpp"
#include "raster/primitives.hpp"

#include <cmath>

namespace mgl::raster {

namespace {

// Pixel indices i whose centre i + 0.5 lies in [from, to) or (to, from].
void centre_span(float from, float to, long& first, long& last) {
  if (from <= to) {
    first = static_cast<long>(std::ceil(from - 0.5f));
    last = static_cast<long>(std::ceil(to - 0.5f)) - 1;
  } else {
    first = static_cast<long>(std::floor(to - 0.5f)) + 1;
    last = static_cast<long>(std::floor(from - 0.5f));
  }
}

}  // namespace

void draw_line(const RasterState& state, const LineSegment& line, Framebuffer& fb, const Rect& clip) {
  const float dx = line.x1 - line.x0, dy = line.y1 - line.y0;
  if (!std::isfinite(dx) || !std::isfinite(dy) || (dx == 0.0f && dy == 0.0f)) return;
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  const float major0 = x_major ? line.x0 : line.y0;
  const float major1 = x_major ? line.x1 : line.y1;
  const float major_delta = major1 - major0;
  long first, last;
  centre_span(major0, major1, first, last);
  // Never walk more pixels than the clip rectangle can hold.
  const long lo = x_major ? clip.x0 : clip.y0, hi = (x_major ? clip.x1 : clip.y1) - 1;
  if (first < lo) first = lo;
  if (last > hi) last = hi;

  float values[kVaryingCount];
  for (long i = first; i <= last; ++i) {
    const float t = (static_cast<float>(i) + 0.5f - major0) / major_delta;
    const float minor = (x_major ? line.y0 + t * dy : line.x0 + t * dx);
    const long m = static_cast<long>(std::floor(minor));
    const long x = x_major ? i : m, y = x_major ? m : i;
    if (x < clip.x0 || x >= clip.x1 || y < clip.y0 || y >= clip.y1) continue;
    const float z = line.z0 + t * (line.z1 - line.z0);
    const float oow = line.oow0 + t * (line.oow1 - line.oow0);
    const float w = state.perspective ? 1.0f / oow : 1.0f;
    for (int k = 0; k < kVaryingCount; ++k) values[k] = (line.v0[k] + t * (line.v1[k] - line.v0[k])) * w;
    fragment::write_fragment(state, fb, static_cast<int>(x), static_cast<int>(y), z, values);
  }
}

void draw_point(const RasterState& state, const Point& point, Framebuffer& fb, const Rect& clip) {
  if (!(std::fabs(point.x) < 1.0e9f) || !(std::fabs(point.y) < 1.0e9f)) return;
  const long x = static_cast<long>(std::floor(point.x)), y = static_cast<long>(std::floor(point.y));
  if (x < clip.x0 || x >= clip.x1 || y < clip.y0 || y >= clip.y1) return;
  fragment::write_fragment(state, fb, static_cast<int>(x), static_cast<int>(y), point.z, point.varying.data());
}

}  // namespace mgl::raster
