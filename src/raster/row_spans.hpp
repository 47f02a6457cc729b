// The covered columns of each row of an edge primitive, exactly: for thin primitives
// (lines, which llvmpipe draws as quads a pixel across) most of the bounding box is
// outside, and walking only these columns is what makes them cheap.
#pragma once

#include "raster/primitives.hpp"

#include <algorithm>
#include <cstdint>

namespace mgl::raster {

// Steps along the rows of a convex primitive with `Edges` edges from row y0, one row per
// next(), giving each row's run of covered columns; with `columns`, along its columns
// from column y0, giving each column's run of covered rows (the same with x and y
// exchanged). Per edge it keeps where the edge
// function E(x, y) = at0 + dx * x (at0 = c + dy * y) changes sign as an integer
// quotient and remainder, floor(at0 / |dx|) and at0 mod |dx|, stepped row by row with
// the quotient and remainder of dy: the bounds are exact integers, the same pixels a
// test of every pixel of the row would find inside every edge.
template <int Edges>
class RowSpans {
 public:
  // Edges past the primitive's edge_count are inside everywhere.
  RowSpans(const EdgePrimitive& prim, int y0, bool columns = false) {
    for (int i = 0; i < Edges; ++i) {
      if (i >= prim.edge_count) {
        edge_[i] = Edge{0, 0, 0, 0, 0, false};
        continue;
      }
      const EdgeFunction& f = prim.edge[static_cast<std::size_t>(i)];
      const EdgeFunction e = columns ? EdgeFunction{f.c, f.dy, f.dx} : f;
      const std::int64_t at0 = e.c + e.dy * y0;
      Edge& s = edge_[i];
      s.rising = e.dx > 0;
      if (e.dx == 0) {
        // Each row is inside or outside as a whole: quotient 0 or -1 (remainder unused)
        // by the sign of at0, which rises by dy per row.
        s.divisor = 0;
        s.quotient = at0;
        s.step_quotient = e.dy;
        continue;
      }
      s.divisor = e.dx > 0 ? e.dx : -e.dx;
      s.quotient = floor_div(at0, s.divisor);
      s.remainder = at0 - s.quotient * s.divisor;
      s.step_quotient = floor_div(e.dy, s.divisor);
      s.step_remainder = e.dy - s.step_quotient * s.divisor;
    }
  }

  // The columns [lo, hi) of the current row within [x0, x1) whose centres are on the
  // inner side of every edge; lo >= hi when there are none.
  void span(int x0, int x1, int& lo_out, int& hi_out) const {
    std::int64_t lo = x0, hi = x1;
    for (int i = 0; i < Edges; ++i) {
      const Edge& s = edge_[i];
      if (s.divisor == 0) {
        if (s.quotient < 0) hi = x0;  // quotient holds at0 itself
      } else if (s.rising) {
        // E >= 0 from x = ceil(-at0 / dx) = -floor(at0 / dx).
        lo = std::max(lo, -s.quotient);
      } else {
        // E >= 0 up to x = floor(at0 / -dx).
        hi = std::min(hi, s.quotient + 1);
      }
    }
    // lo only rises from x0 and hi only falls from x1: clamped to [x0, x1] they fit an
    // int and still cross when the run is empty.
    lo_out = static_cast<int>(std::min(lo, static_cast<std::int64_t>(x1)));
    hi_out = static_cast<int>(std::max(hi, static_cast<std::int64_t>(x0)));
  }

  void next() {
    for (int i = 0; i < Edges; ++i) {
      Edge& s = edge_[i];
      s.quotient += s.step_quotient;
      if (s.divisor == 0) continue;
      s.remainder += s.step_remainder;
      if (s.remainder >= s.divisor) {
        s.remainder -= s.divisor;
        ++s.quotient;
      }
    }
  }

 private:
  struct Edge {
    std::int64_t divisor, quotient, remainder = 0, step_quotient, step_remainder = 0;
    bool rising;
  };
  static std::int64_t floor_div(std::int64_t a, std::int64_t b) {  // b > 0
    const std::int64_t q = a / b;
    return q * b > a ? q - 1 : q;
  }
  Edge edge_[Edges];
};

}  // namespace mgl::raster
