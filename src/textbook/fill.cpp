// Scan-line polygon filling (include/minigl/textbook.h) with an edge table and an
// active-edge list: each pixel row is sampled along the line through its centres, the
// active edges' crossings are found, sorted, and swept under the even-odd or the
// nonzero winding rule into spans.
//
// A crossing is kept as the index of the first pixel whose centre lies on or to the
// right of it, ceil(x_cross - 0.5), computed from the edge's end points with a single
// division (never by stepping x by 1/m, whose rounding would drift): for coordinates on
// GL's 1/256 sub-pixel grid the numerator and denominator are exact in double and the
// quotient cannot round across an integer, so every pixel decision is exact.
#include "textbook/sink.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mgl::textbook {

namespace {

struct Edge {
  double x0, y0, x1, y1;  // y0 < y1
  int winding;            // +1 if the polygon runs upwards along it, -1 downwards
  int first_row, last_row;

  // The first pixel of row y whose centre is on or right of this edge.
  int threshold(int y) const {
    const double dy = y1 - y0;
    const double numerator = (x0 - 0.5) * dy + ((y + 0.5) - y0) * (x1 - x0);
    return static_cast<int>(std::ceil(numerator / dy));
  }
};

struct Crossing {
  int x;
  int winding;
};

}  // namespace

template <class Emit>
void scan_fill(const MGLtbVec2* v, int n, int rule, Emit&& emit) {
  std::vector<Edge> edges;
  edges.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const MGLtbVec2 a = v[i];
    const MGLtbVec2 b = v[(i + 1) % n];
    if (a.y == b.y) continue;  // horizontal edges never cross a row's centre line
    Edge e = a.y < b.y ? Edge{a.x, a.y, b.x, b.y, +1, 0, 0} : Edge{b.x, b.y, a.x, a.y, -1, 0, 0};
    // Rows whose centre line Y = y + 0.5 satisfies y0 <= Y < y1: the lower end point is
    // on the edge, the upper one is not, so a vertex between two rising edges counts once.
    e.first_row = static_cast<int>(std::ceil(e.y0 - 0.5));
    e.last_row = static_cast<int>(std::ceil(e.y1 - 0.5)) - 1;
    if (e.first_row <= e.last_row) edges.push_back(e);
  }
  if (edges.empty()) return;
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.first_row < b.first_row; });

  std::vector<const Edge*> active;
  std::vector<Crossing> crossings;
  std::size_t next = 0;
  int last_row = edges.front().last_row;
  for (const Edge& e : edges) last_row = std::max(last_row, e.last_row);
  for (int y = edges.front().first_row; y <= last_row; ++y) {
    while (next < edges.size() && edges[next].first_row == y) active.push_back(&edges[next++]);
    std::erase_if(active, [y](const Edge* e) { return e->last_row < y; });
    if (active.empty()) {
      // Skip rows between disjoint parts of the polygon.
      if (next < edges.size()) y = edges[next].first_row - 1;
      continue;
    }
    crossings.clear();
    for (const Edge* e : active) crossings.push_back(Crossing{e->threshold(y), e->winding});
    std::sort(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
    // Pixel x is inside when the crossings at or left of x wind around it as the rule
    // asks. Crossings at the same pixel index act together: whatever order they come in,
    // they enclose no pixel centre between them.
    int winding = 0;
    int parity = 0;
    bool inside = false;
    int start = 0;
    for (std::size_t i = 0; i < crossings.size();) {
      const int x = crossings[i].x;
      for (; i < crossings.size() && crossings[i].x == x; ++i) {
        winding += crossings[i].winding;
        parity ^= 1;
      }
      const bool now_inside = rule == MGLTB_NONZERO ? winding != 0 : parity != 0;
      if (now_inside && !inside) start = x;
      if (!now_inside && inside) emit(MGLtbSpan{y, start, x});
      inside = now_inside;
    }
  }
}

}  // namespace mgl::textbook

extern "C" MGLTB_API int mgltbFillPolygon(const MGLtbVec2* v, int n, int rule, MGLtbSpan* spans, int capacity) {
  using namespace mgl::textbook;
  if (n < 0 || (n > 0 && !v) || !valid_buffer(spans, capacity)) return -1;
  if (rule != MGLTB_EVEN_ODD && rule != MGLTB_NONZERO) return -1;
  for (int i = 0; i < n; ++i)
    if (!in_limit(v[i].x) || !in_limit(v[i].y)) return -1;
  if (n < 3) return 0;
  return guarded([&] {
    Sink<MGLtbSpan> sink(spans, capacity);
    scan_fill(v, n, rule, [&](const MGLtbSpan& s) { sink.push(s); });
    return sink.result();
  });
}
