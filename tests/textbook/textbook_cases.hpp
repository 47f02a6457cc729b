// Geometry shared by the textbook scenes (compiled once against miniGL's GL headers and
// once against Mesa's) and by the tests that set the textbook algorithms beside them
// (compiled against no GL header). No GL here: only numbers, generated from the batch
// number a scene receives as SceneParams::seed, with integer arithmetic so that every
// translation unit builds exactly the same cases.
//
// Everything is in an anonymous namespace (see tests/harness/scene.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace {

namespace tbcase {

// SplitMix64, as tests/scenes/scene_util.hpp, but with integer outputs only.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed * 0xD1B54A32D192ED03ull + 0x2545F4914F6CDD1Dull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>((next() >> 33) % static_cast<std::uint64_t>(n)); }
  int range(int lo, int hi) { return lo + below(hi - lo + 1); }  // inclusive

 private:
  std::uint64_t state_;
};

constexpr int kImage = 256;  // every scene renders kImage x kImage

// ---- Lines: one per 16 x 16 cell, end points at pixel centres, 1-pixel margins. ----
constexpr int kLineCell = 16;
constexpr int kLineCells = kImage / kLineCell;  // per row
constexpr int kLinesPerBatch = kLineCells * kLineCells;
constexpr int kLineBatches = 4;

struct Line {
  int x0, y0, x1, y1;  // pixel names; GL draws from (x0 + 0.5, y0 + 0.5) to (x1 + 0.5, y1 + 0.5)
};

// Hand-picked lines for batch 0, relative to their cell: the textbook's worked example
// and exercises, every octant of the example, the axis and diagonal cases.
constexpr std::array<Line, 22> kNamedLines = {{
    {2, 3, 6, 6},     // the worked example (DDA and Bresenham)
    {1, 1, 11, 9},    // Bresenham exercise (20,10)-(30,18), shifted
    {2, 2, 8, 9},     // DDA exercise (0,0)-(6,7), shifted
    {8, 2, 3, 7},     // DDA exercise (0,0)-(-5,5), shifted
    {6, 6, 2, 3},     // the example, reversed
    {2, 6, 6, 3},     // its mirror images
    {6, 3, 2, 6},
    {3, 2, 6, 6},     // steep variants
    {6, 6, 3, 2},
    {3, 6, 6, 2},
    {6, 2, 3, 6},
    {1, 7, 14, 7},    // horizontal
    {14, 8, 1, 8},
    {7, 1, 7, 14},    // vertical
    {8, 14, 8, 1},
    {1, 1, 14, 14},   // diagonals
    {14, 1, 1, 14},
    {1, 2, 13, 6},    // slope 1/3: ties every third column
    {1, 2, 13, 8},    // slope 1/2: a tie every other column
    {2, 1, 8, 13},    // steep slope 2
    {5, 5, 6, 5},     // one step
    {5, 5, 5, 5},     // zero length
}};

inline std::vector<Line> line_batch(unsigned batch) {
  std::vector<Line> lines;
  Rng rng(1000 + batch);
  for (int cell = 0; cell < kLinesPerBatch; ++cell) {
    Line l;
    if (batch == 0 && cell < static_cast<int>(kNamedLines.size())) {
      l = kNamedLines[static_cast<std::size_t>(cell)];
    } else {
      l = {rng.range(1, 14), rng.range(1, 14), rng.range(1, 14), rng.range(1, 14)};
    }
    const int ox = (cell % kLineCells) * kLineCell;
    const int oy = (cell / kLineCells) * kLineCell;
    lines.push_back({l.x0 + ox, l.y0 + oy, l.x1 + ox, l.y1 + oy});
  }
  return lines;
}

// ---- Polygons: vertices on a 1/4-pixel grid, so that many pixel centres fall exactly
// on edges and vertices (the ties the fill rule decides). Stored in quarter pixels. ----
struct QVertex {
  int qx, qy;  // the vertex is (qx / 4, qy / 4) in window coordinates
};
using Polygon = std::vector<QVertex>;

constexpr double to_window(int q) { return q / 4.0; }

inline long long cross(QVertex o, QVertex a, QVertex b) {
  return static_cast<long long>(a.qx - o.qx) * (b.qy - o.qy) - static_cast<long long>(a.qy - o.qy) * (b.qx - o.qx);
}

// Andrew's monotone chain; counter-clockwise, collinear points dropped.
inline Polygon convex_hull(Polygon pts) {
  std::sort(pts.begin(), pts.end(), [](QVertex a, QVertex b) { return a.qx != b.qx ? a.qx < b.qx : a.qy < b.qy; });
  pts.erase(std::unique(pts.begin(), pts.end(), [](QVertex a, QVertex b) { return a.qx == b.qx && a.qy == b.qy; }),
            pts.end());
  if (pts.size() < 3) return pts;
  Polygon hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

// Convex polygons, one per 32 x 32 cell (64 per batch), either orientation.
constexpr int kConvexCell = 32;
constexpr int kConvexCells = kImage / kConvexCell;
constexpr int kConvexBatches = 4;

inline std::vector<Polygon> convex_batch(unsigned batch) {
  std::vector<Polygon> out;
  Rng rng(2000 + batch);
  for (int cell = 0; cell < kConvexCells * kConvexCells; ++cell) {
    const int ox = (cell % kConvexCells) * kConvexCell * 4;
    const int oy = (cell / kConvexCells) * kConvexCell * 4;
    Polygon hull;
    if (batch == 0 && cell < 4) {
      // Edges through pixel centres: an axis-aligned rectangle and triangles with
      // horizontal and vertical edges at half-integers.
      static const std::array<Polygon, 4> named = {{
          {{6, 6}, {102, 6}, {102, 70}, {6, 70}},
          {{10, 10}, {110, 10}, {60, 110}},
          {{10, 110}, {60, 10}, {110, 110}},
          {{10, 10}, {10, 110}, {110, 60}},
      }};
      hull = named[static_cast<std::size_t>(cell)];
    } else {
      Polygon pts;
      const int n = rng.range(3, 9);
      for (int i = 0; i < n; ++i) pts.push_back({rng.range(4, 4 * kConvexCell - 4), rng.range(4, 4 * kConvexCell - 4)});
      hull = convex_hull(pts);
      if (hull.size() < 3) hull = {{8, 8}, {100, 20}, {40, 90}};
      if (rng.below(2)) std::reverse(hull.begin(), hull.end());
    }
    for (QVertex& v : hull) v = {v.qx + ox, v.qy + oy};
    out.push_back(hull);
  }
  return out;
}

// Concave and self-intersecting polygons, one per 64 x 64 cell (16 per batch).
constexpr int kFreeCell = 64;
constexpr int kFreeCells = kImage / kFreeCell;
constexpr int kFreeBatches = 4;

inline std::vector<Polygon> free_batch(unsigned batch) {
  std::vector<Polygon> out;
  Rng rng(3000 + batch);
  for (int cell = 0; cell < kFreeCells * kFreeCells; ++cell) {
    const int ox = (cell % kFreeCells) * kFreeCell * 4;
    const int oy = (cell / kFreeCells) * kFreeCell * 4;
    Polygon p;
    if (batch == 0 && cell < 5) {
      static const std::array<Polygon, 5> named = {{
          // A pentagram: its centre is wound twice (filled by nonzero, empty by even-odd).
          {{128, 236}, {56, 24}, {236, 152}, {20, 152}, {200, 24}},
          // An arrow of 11 sides, concave (the textbook's "arrow like" polygon).
          {{10, 104}, {140, 104}, {120, 64}, {136, 64}, {210, 128}, {136, 192}, {120, 192}, {140, 152},
           {10, 152}, {30, 136}, {30, 120}},
          // A bow tie: its two lobes wind +1 and -1, both filled by both rules.
          {{20, 20}, {236, 236}, {236, 20}, {20, 236}},
          // A pentagon traversed twice: winding 2 everywhere inside.
          {{128, 240}, {20, 160}, {60, 20}, {196, 20}, {236, 160}, {128, 240}, {20, 160}, {60, 20}, {196, 20},
           {236, 160}},
          // A U shape with a horizontal top and bottom at pixel centres.
          {{18, 18}, {238, 18}, {238, 238}, {170, 238}, {170, 82}, {86, 82}, {86, 238}, {18, 238}},
      }};
      p = named[static_cast<std::size_t>(cell)];
    } else {
      const int n = rng.range(5, 10);
      for (int i = 0; i < n; ++i) p.push_back({rng.range(4, 4 * kFreeCell - 4), rng.range(4, 4 * kFreeCell - 4)});
    }
    for (QVertex& v : p) v = {v.qx + ox, v.qy + oy};
    out.push_back(p);
  }
  return out;
}

// ---- Lines across clipping windows: one line per 64 x 64 cell (16 per batch), each with
// the cell's middle 32 x 32 pixels as its window (a viewport of its own); end points
// anywhere in the cell, so most lines cross a window boundary. ----
constexpr int kClipCell = 64;
constexpr int kClipCells = kImage / kClipCell;
constexpr int kClipMargin = 16;  // the window is pixels margin .. cell - margin - 1 of the cell
constexpr int kClipBatches = 8;

struct ClipCase {
  Line line;
  int xmin, ymin, xmax, ymax;  // the window, inclusive pixel names
};

inline std::vector<ClipCase> clip_batch(unsigned batch) {
  std::vector<ClipCase> out;
  Rng rng(4000 + batch);
  for (int cell = 0; cell < kClipCells * kClipCells; ++cell) {
    const int ox = (cell % kClipCells) * kClipCell, oy = (cell / kClipCells) * kClipCell;
    const Line l{ox + rng.below(kClipCell), oy + rng.below(kClipCell), ox + rng.below(kClipCell),
                 oy + rng.below(kClipCell)};
    out.push_back({l, ox + kClipMargin, oy + kClipMargin, ox + kClipCell - kClipMargin - 1,
                   oy + kClipCell - kClipMargin - 1});
  }
  return out;
}

// ---- Window to viewport, the textbook's example scaled by 40 pixels per unit. ----
constexpr double kWindow[4] = {2, 3, 6, 8};       // xwmin, ywmin, xwmax, ywmax
constexpr int kViewport[4] = {40, 80, 120, 120};  // glViewport(x, y, w, h): (1,2)-(4,5) * 40

struct WorldPoint {
  double x, y;
};

// World points spread over the window (and a little beyond it, which GL clips).
inline std::vector<WorldPoint> viewport_points() {
  std::vector<WorldPoint> pts;
  for (int i = 0; i < 23; ++i)
    for (int j = 0; j < 29; ++j) pts.push_back({1.9 + 0.1913 * i, 2.9 + 0.1877 * j});
  return pts;
}

}  // namespace tbcase

}  // namespace
