// Scan-line polygon filling: small cases worked by hand (pixel centres on edges and
// vertices), the two winding rules on self-intersecting polygons, and properties
// against an independent exact per-pixel oracle: random polygons, tilings that must
// cover every pixel exactly once, orientation and translation invariance.
#include "test_util.hpp"

#include <map>
#include <random>

using tbtest::fill;
using tbtest::PixelSet;
using tbtest::to_set;

namespace {

// The winding number at pixel centre (x + 0.5, y + 0.5) with the header's tie rules,
// in exact integer arithmetic on coordinates scaled by 512 (vertices must be multiples
// of 1/256). An edge counts when its lower end is at or below the centre's line and its
// upper end above it, and when it crosses that line at or left of the centre. No
// division, nothing shared with the implementation.
int winding_at(const std::vector<MGLtbVec2>& v, int px, int py) {
  const long long cx = 512LL * px + 256, cy = 512LL * py + 256;
  int w = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    MGLtbVec2 a = v[i], b = v[(i + 1) % v.size()];
    int dir = +1;
    if (a.y > b.y) {
      std::swap(a, b);
      dir = -1;
    }
    const long long ax = std::llround(a.x * 512), ay = std::llround(a.y * 512);
    const long long bx = std::llround(b.x * 512), by = std::llround(b.y * 512);
    if (!(ay <= cy && cy < by)) continue;
    // crossing x <= cx  <=>  (bx - ax)(cy - ay) <= (cx - ax)(by - ay), as by - ay > 0
    if ((bx - ax) * (cy - ay) <= (cx - ax) * (by - ay)) w += dir;
  }
  return w;
}

PixelSet oracle(const std::vector<MGLtbVec2>& v, int rule, int x0, int y0, int x1, int y1) {
  PixelSet s;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const int w = winding_at(v, x, y);
      if (rule == MGLTB_NONZERO ? w != 0 : (w & 1) != 0) s.insert({x, y});
    }
  return s;
}

void check_span_shape(const std::vector<MGLtbSpan>& spans) {
  for (std::size_t i = 0; i < spans.size(); ++i) {
    CHECK(spans[i].x_start < spans[i].x_end);
    if (i > 0) {
      const MGLtbSpan& p = spans[i - 1];
      // Bottom row first, left to right, never touching.
      CHECK((p.y < spans[i].y || (p.y == spans[i].y && p.x_end < spans[i].x_start)));
    }
  }
}

std::vector<MGLtbVec2> regular(double cx, double cy, double r, int n, int step) {
  std::vector<MGLtbVec2> v;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979323846 * ((i * step) % n) / n;
    // Rounded to the 1/256 grid so the oracle is exact.
    v.push_back({std::round((cx + r * std::sin(a)) * 256) / 256, std::round((cy + r * std::cos(a)) * 256) / 256});
  }
  return v;
}

}  // namespace

TEST_CASE("Fill: a rectangle whose edges run through pixel centres", "[textbook][fill]") {
  // x from 1.5 to 4.5 and y from 1.5 to 3.5: the centres on the left and bottom edges
  // are in, those on the right and top edges are out: pixels x = 1..3, rows y = 1..2.
  const std::vector<MGLtbVec2> rect = {{1.5, 1.5}, {4.5, 1.5}, {4.5, 3.5}, {1.5, 3.5}};
  for (int rule : {MGLTB_EVEN_ODD, MGLTB_NONZERO}) {
    const auto spans = fill(rect, rule);
    REQUIRE(spans.size() == 2);
    CHECK((spans[0].y == 1 && spans[0].x_start == 1 && spans[0].x_end == 4));
    CHECK((spans[1].y == 2 && spans[1].x_start == 1 && spans[1].x_end == 4));
  }
  // The same rectangle a hair larger takes the right column and the top row too.
  const std::vector<MGLtbVec2> larger = {{1.5, 1.5}, {4.5 + 1.0 / 256, 1.5}, {4.5 + 1.0 / 256, 3.5 + 1.0 / 256},
                                         {1.5, 3.5 + 1.0 / 256}};
  CHECK(to_set(fill(larger, MGLTB_EVEN_ODD)).size() == 4 * 3);
}

TEST_CASE("Fill: a triangle worked by hand", "[textbook][fill]") {
  // (0,0), (8,0), (0,8): centre (x+0.5, y+0.5) is inside when x + y + 1 < 8 (the
  // hypotenuse is a right edge: centres on it are out), i.e. x + y <= 6.
  const std::vector<MGLtbVec2> tri = {{0, 0}, {8, 0}, {0, 8}};
  const auto spans = fill(tri, MGLTB_NONZERO);
  REQUIRE(spans.size() == 7);
  for (int y = 0; y < 7; ++y) {
    CHECK(spans[static_cast<std::size_t>(y)].y == y);
    CHECK(spans[static_cast<std::size_t>(y)].x_start == 0);
    CHECK(spans[static_cast<std::size_t>(y)].x_end == 7 - y);
  }
  // Mirrored, (0,0), (8,0), (8,8), the hypotenuse is a left edge and keeps its centres:
  // inside when x + 0.5 >= y + 0.5 and x + 0.5 < 8, i.e. y <= x <= 7.
  const std::vector<MGLtbVec2> mirrored = {{0, 0}, {8, 0}, {8, 8}};
  const auto m = fill(mirrored, MGLTB_NONZERO);
  REQUIRE(m.size() == 8);
  for (int y = 0; y < 8; ++y) {
    CHECK(m[static_cast<std::size_t>(y)].x_start == y);
    CHECK(m[static_cast<std::size_t>(y)].x_end == 8);
  }
}

TEST_CASE("Fill: the two winding rules on self-intersecting polygons", "[textbook][fill]") {
  // A pentagram: its centre pentagon winds twice.
  const auto star = regular(50, 50, 40, 5, 2);
  const auto even_odd = to_set(fill(star, MGLTB_EVEN_ODD));
  const auto nonzero = to_set(fill(star, MGLTB_NONZERO));
  CHECK(even_odd.count({50, 50}) == 0);
  CHECK(nonzero.count({50, 50}) == 1);
  CHECK(tbtest::minus(even_odd, nonzero).empty());  // even-odd is a subset here
  CHECK(nonzero.size() > even_odd.size());
  CHECK(nonzero == oracle(star, MGLTB_NONZERO, 0, 0, 100, 100));
  CHECK(even_odd == oracle(star, MGLTB_EVEN_ODD, 0, 0, 100, 100));

  // A pentagon traversed twice: winding 2 everywhere inside; even-odd fills nothing,
  // nonzero fills the pentagon.
  auto twice = regular(50, 50, 40, 5, 1);
  const auto once = twice;
  twice.insert(twice.end(), once.begin(), once.end());
  CHECK(fill(twice, MGLTB_EVEN_ODD).empty());
  CHECK(to_set(fill(twice, MGLTB_NONZERO)) == to_set(fill(once, MGLTB_NONZERO)));

  // A bow tie: lobes wound +1 and -1, both filled under both rules.
  const std::vector<MGLtbVec2> bow = {{10, 10}, {90, 90}, {90, 10}, {10, 90}};
  CHECK(to_set(fill(bow, MGLTB_EVEN_ODD)) == to_set(fill(bow, MGLTB_NONZERO)));
  CHECK(to_set(fill(bow, MGLTB_EVEN_ODD)).count({20, 50}) == 1);
  CHECK(to_set(fill(bow, MGLTB_EVEN_ODD)).count({50, 20}) == 0);
}

TEST_CASE("Fill: random polygons against the exact per-pixel oracle", "[textbook][fill]") {
  std::mt19937 rng(17);
  // Coordinates on the 1/256 grid, many on the 1/2 grid so centres hit edges and vertices.
  std::uniform_int_distribution<int> fine(0, 40 * 256), coarse(0, 80);
  std::uniform_int_distribution<int> count(3, 12);
  std::size_t pixels = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<MGLtbVec2> v;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      if (trial % 2) v.push_back({fine(rng) / 256.0, fine(rng) / 256.0});
      else v.push_back({coarse(rng) / 2.0, coarse(rng) / 2.0});
    }
    for (int rule : {MGLTB_EVEN_ODD, MGLTB_NONZERO}) {
      CAPTURE(trial, rule);
      const auto spans = fill(v, rule);
      check_span_shape(spans);
      const auto got = to_set(spans);
      const auto want = oracle(v, rule, -1, -1, 42, 42);
      CHECK(got == want);
      pixels += got.size();
      // Reversed orientation: the winding number changes sign, neither rule notices.
      auto reversed = v;
      std::reverse(reversed.begin(), reversed.end());
      CHECK(to_set(fill(reversed, rule)) == got);
      // Translated by whole pixels: the same pixels, translated.
      auto moved = v;
      for (auto& p : moved) p = {p.x + 7, p.y - 3};
      PixelSet shifted;
      for (const auto& [x, y] : got) shifted.insert({x + 7, y - 3});
      CHECK(to_set(fill(moved, rule)) == shifted);
    }
  }
  WARN("fill vs oracle: 400 polygons, both rules, " << pixels << " pixels compared");
}

TEST_CASE("Fill: polygons that tile a square cover each pixel exactly once", "[textbook][fill]") {
  // A jittered 6 x 6 grid of points, on the 1/4 grid so that centres fall on edges and
  // vertices; every cell is cut into two triangles along a random diagonal, and every
  // other cell is instead kept as a quadrilateral (convex or not).
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> jitter(-12, 12), coin(0, 2);
  constexpr int N = 6, S = 16;
  MGLtbVec2 grid[N + 1][N + 1];
  for (int j = 0; j <= N; ++j)
    for (int i = 0; i <= N; ++i) {
      const bool border_x = i == 0 || i == N, border_y = j == 0 || j == N;
      grid[j][i] = {i * S + (border_x ? 0 : jitter(rng) / 4.0), j * S + (border_y ? 0 : jitter(rng) / 4.0)};
    }
  std::map<std::pair<int, int>, int> hits;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const MGLtbVec2 a = grid[j][i], b = grid[j][i + 1], c = grid[j + 1][i + 1], d = grid[j + 1][i];
      std::vector<std::vector<MGLtbVec2>> parts;
      switch (coin(rng)) {
        case 0: parts = {{a, b, c}, {a, c, d}}; break;
        case 1: parts = {{a, b, d}, {b, c, d}}; break;
        default: parts = {{a, b, c, d}}; break;
      }
      for (auto& part : parts) {
        if (coin(rng) == 0) std::reverse(part.begin(), part.end());
        for (const auto& p : to_set(fill(part, MGLTB_NONZERO))) ++hits[p];
      }
    }
  REQUIRE(hits.size() == static_cast<std::size_t>(N * S * N * S));
  for (const auto& [p, n] : hits) {
    CAPTURE(p.first, p.second);
    CHECK(n == 1);
    CHECK((p.first >= 0 && p.first < N * S && p.second >= 0 && p.second < N * S));
  }
}

TEST_CASE("Fill API conventions", "[textbook][fill][api]") {
  const MGLtbVec2 tri[3] = {{0, 0}, {4, 0}, {0, 4}};
  CHECK(mgltbFillPolygon(tri, 3, MGLTB_EVEN_ODD, nullptr, 0) == 3);
  MGLtbSpan one[1];
  CHECK(mgltbFillPolygon(tri, 3, MGLTB_EVEN_ODD, one, 1) == 3);
  CHECK((one[0].y == 0 && one[0].x_start == 0 && one[0].x_end == 3));
  CHECK(mgltbFillPolygon(tri, 2, MGLTB_EVEN_ODD, nullptr, 0) == 0);
  CHECK(mgltbFillPolygon(tri, 3, 2, nullptr, 0) == -1);
  CHECK(mgltbFillPolygon(nullptr, 3, MGLTB_NONZERO, nullptr, 0) == -1);
  CHECK(mgltbFillPolygon(tri, -1, MGLTB_NONZERO, nullptr, 0) == -1);
  const MGLtbVec2 bad[3] = {{0, 0}, {4, 0}, {0, std::nan("")}};
  CHECK(mgltbFillPolygon(bad, 3, MGLTB_NONZERO, nullptr, 0) == -1);
  // Two squares joined by a doubled vertical edge, whose crossings cancel in the rows
  // between them.
  const MGLtbVec2 two[8] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 10}, {2, 10}, {2, 12}, {0, 12}};
  const auto spans = fill(std::vector<MGLtbVec2>(two, two + 8), MGLTB_EVEN_ODD);
  CHECK(spans.size() == 4);
}
