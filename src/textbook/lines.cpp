// The textbook's scan conversion of lines and circles (include/minigl/textbook.h): the
// DDA, Bresenham's line generalized to all octants, and Bresenham's circle with
// eight-way symmetry. Each algorithm is one walk that emits the rows of the textbook's
// table; the pixel lists are the same walks with the table reduced to pixels, so a
// table and its pixel list can never disagree.
#include "textbook/sink.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace mgl::textbook {

// The DDA as the textbook writes it: the running point starts at (xa, ya) and gains
// (dx, dy) / length at every step, in floating point. The accumulation is the point of
// the algorithm (and its documented drawback), so the rows are not recomputed as
// xa + i * x_inc.
template <class Emit>
void walk_dda(int xa, int ya, int xb, int yb, int rounding, Emit&& emit) {
  const int dx = xb - xa;
  const int dy = yb - ya;
  const int length = std::abs(dx) >= std::abs(dy) ? std::abs(dx) : std::abs(dy);
  const double x_inc = length ? static_cast<double>(dx) / length : 0.0;
  const double y_inc = length ? static_cast<double>(dy) / length : 0.0;
  const auto plot = [rounding](double v) {
    return static_cast<int>(rounding == MGLTB_DDA_CEIL ? std::ceil(v) : std::floor(v + 0.5));
  };
  double x = xa;
  double y = ya;
  for (int i = 0;; ++i) {
    emit(MGLtbDDAStep{i, x, y, plot(x), plot(y)});
    if (i == length) break;
    x += x_inc;
    y += y_inc;
  }
}

// Bresenham in the frame (major, minor): the textbook's algorithm for 0 <= m <= 1,
// with the minor axis stepping by -1 for negative slopes and x and y exchanged for
// steep lines.
template <class Emit>
void walk_bresenham(int x0, int y0, int x1, int y1, Emit&& emit) {
  const bool x_major = std::abs(x1 - x0) >= std::abs(y1 - y0);
  // The walk goes up the major axis: from the left end point, or the bottom one.
  if (x_major ? x0 > x1 : y0 > y1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  int major = x_major ? x0 : y0;
  int minor = x_major ? y0 : x0;
  const int d_major = x_major ? x1 - x0 : y1 - y0;
  const int d_minor_signed = x_major ? y1 - y0 : x1 - x0;
  const int d_minor = std::abs(d_minor_signed);
  const int minor_step = d_minor_signed < 0 ? -1 : 1;
  int p = 2 * d_minor - d_major;
  for (int k = 0;; ++k) {
    emit(MGLtbBresenhamStep{k, p, x_major ? major : minor, x_major ? minor : major});
    if (k == d_major) break;
    if (p >= 0) {
      minor += minor_step;
      p += 2 * d_minor - 2 * d_major;
    } else {
      p += 2 * d_minor;
    }
    ++major;
  }
}

// Bresenham's circle over the second octant, x from 0 to y. The decision parameter is
// d = 2(x+1)^2 + y^2 + (y-1)^2 - 2r^2 for the point just chosen; its increments use
// x and y before the step, which is what the textbook's program does (its pseudocode
// writes x_{k+1}, a transcription slip: with it the increments would be those of a
// different d). d is always odd, so the textbook's "< 0" and its program's "<= 0" agree.
template <class Emit>
void walk_circle(int r, Emit&& emit) {
  int x = 0;
  int y = r;
  int p = 3 - 2 * r;
  for (int k = 0; x <= y; ++k) {
    emit(MGLtbCircleStep{k, p, x, y});
    if (p < 0) {
      p += 4 * x + 6;
    } else {
      p += 4 * (x - y) + 10;
      --y;
    }
    ++x;
  }
}

}  // namespace mgl::textbook

using namespace mgl::textbook;

namespace {

bool valid_line(int xa, int ya, int xb, int yb) { return in_limit(xa) && in_limit(ya) && in_limit(xb) && in_limit(yb); }

}  // namespace

extern "C" {

MGLTB_API int mgltbLineDDATable(int xa, int ya, int xb, int yb, int rounding, MGLtbDDAStep* steps, int capacity) {
  if (!valid_line(xa, ya, xb, yb) || !valid_buffer(steps, capacity)) return -1;
  if (rounding != MGLTB_DDA_ROUND && rounding != MGLTB_DDA_CEIL) return -1;
  Sink<MGLtbDDAStep> sink(steps, capacity);
  walk_dda(xa, ya, xb, yb, rounding, [&](const MGLtbDDAStep& s) { sink.push(s); });
  return sink.result();
}

MGLTB_API int mgltbLineDDA(int xa, int ya, int xb, int yb, int rounding, MGLtbPixel* pixels, int capacity) {
  if (!valid_line(xa, ya, xb, yb) || !valid_buffer(pixels, capacity)) return -1;
  if (rounding != MGLTB_DDA_ROUND && rounding != MGLTB_DDA_CEIL) return -1;
  Sink<MGLtbPixel> sink(pixels, capacity);
  walk_dda(xa, ya, xb, yb, rounding, [&](const MGLtbDDAStep& s) { sink.push(MGLtbPixel{s.plot_x, s.plot_y}); });
  return sink.result();
}

MGLTB_API int mgltbLineBresenhamTable(int x0, int y0, int x1, int y1, MGLtbBresenhamStep* steps, int capacity) {
  if (!valid_line(x0, y0, x1, y1) || !valid_buffer(steps, capacity)) return -1;
  Sink<MGLtbBresenhamStep> sink(steps, capacity);
  walk_bresenham(x0, y0, x1, y1, [&](const MGLtbBresenhamStep& s) { sink.push(s); });
  return sink.result();
}

MGLTB_API int mgltbLineBresenham(int x0, int y0, int x1, int y1, MGLtbPixel* pixels, int capacity) {
  if (!valid_line(x0, y0, x1, y1) || !valid_buffer(pixels, capacity)) return -1;
  Sink<MGLtbPixel> sink(pixels, capacity);
  walk_bresenham(x0, y0, x1, y1, [&](const MGLtbBresenhamStep& s) { sink.push(MGLtbPixel{s.x, s.y}); });
  return sink.result();
}

MGLTB_API int mgltbCircleBresenhamTable(int r, MGLtbCircleStep* steps, int capacity) {
  if (r < 0 || !in_limit(r) || !valid_buffer(steps, capacity)) return -1;
  Sink<MGLtbCircleStep> sink(steps, capacity);
  walk_circle(r, [&](const MGLtbCircleStep& s) { sink.push(s); });
  return sink.result();
}

MGLTB_API int mgltbCircleBresenham(int xc, int yc, int r, MGLtbPixel* pixels, int capacity) {
  if (r < 0 || !in_limit(r) || !in_limit(xc) || !in_limit(yc) || !valid_buffer(pixels, capacity)) return -1;
  Sink<MGLtbPixel> sink(pixels, capacity);
  walk_circle(r, [&](const MGLtbCircleStep& s) {
    const int x = s.x;
    const int y = s.y;
    // The textbook's display() order. Mirror images coincide only on the axes (x == 0)
    // and the diagonals (x == y); different octant points never share an image.
    const std::array<MGLtbPixel, 8> images = {{{xc + x, yc + y},
                                               {xc + x, yc - y},
                                               {xc - x, yc + y},
                                               {xc - x, yc - y},
                                               {xc + y, yc + x},
                                               {xc + y, yc - x},
                                               {xc - y, yc + x},
                                               {xc - y, yc - x}}};
    for (std::size_t i = 0; i < images.size(); ++i) {
      bool seen = false;
      for (std::size_t j = 0; j < i && !seen; ++j) seen = images[j].x == images[i].x && images[j].y == images[i].y;
      if (!seen) sink.push(images[i]);
    }
  });
  return sink.result();
}

}  // extern "C"
