// The textbook's line and circle algorithms: its worked examples reproduced row for row,
// then properties over many lines and radii (DDA against Bresenham, Bresenham against
// exact rounding, the circle against the nearest-integer circle and the midpoint form).
#include "test_util.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <cstdlib>
#include <numeric>
#include <random>

using tbtest::collect;

namespace {

std::vector<MGLtbDDAStep> dda_table(int xa, int ya, int xb, int yb, int rounding) {
  return collect<MGLtbDDAStep>(
      [&](MGLtbDDAStep* b, int c) { return mgltbLineDDATable(xa, ya, xb, yb, rounding, b, c); });
}

std::vector<MGLtbBresenhamStep> bresenham_table(int x0, int y0, int x1, int y1) {
  return collect<MGLtbBresenhamStep>(
      [&](MGLtbBresenhamStep* b, int c) { return mgltbLineBresenhamTable(x0, y0, x1, y1, b, c); });
}

std::vector<MGLtbCircleStep> circle_table(int r) {
  return collect<MGLtbCircleStep>([&](MGLtbCircleStep* b, int c) { return mgltbCircleBresenhamTable(r, b, c); });
}

std::vector<MGLtbPixel> circle(int xc, int yc, int r) {
  return collect<MGLtbPixel>([&](MGLtbPixel* b, int c) { return mgltbCircleBresenham(xc, yc, r, b, c); });
}

}  // namespace

TEST_CASE("DDA reproduces the textbook's table for (2,3)-(6,6)", "[textbook][dda]") {
  // The textbook: length = 4, x_inc = 1, y_inc = 0.75, and the rows
  //   i  x  y     Round(x,y)
  //   0  2  3     (2,3)
  //   1  3  3.75  (3,3.75)
  //   2  4  4.5   (4,4.5)
  //   3  5  5.25  (5,5.25)
  //   4  6  6     (6,6)
  // Its last column repeats x and y unrounded; the pixels plotted are those values
  // rounded, which depends on the rounding the reader takes: Round (floor(v + 0.5)) or
  // its pseudocode's ceil. 4.5 is a tie, and 5.25 is where the two differ.
  const double xs[] = {2, 3, 4, 5, 6};
  const double ys[] = {3, 3.75, 4.5, 5.25, 6};
  const int round_y[] = {3, 4, 5, 5, 6};
  const int ceil_y[] = {3, 4, 5, 6, 6};
  for (int rounding : {MGLTB_DDA_ROUND, MGLTB_DDA_CEIL}) {
    const auto rows = dda_table(2, 3, 6, 6, rounding);
    REQUIRE(rows.size() == 5);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      CAPTURE(rounding, i);
      CHECK(rows[i].i == static_cast<int>(i));
      CHECK(rows[i].x == xs[i]);  // exact: 0.75 is a binary fraction
      CHECK(rows[i].y == ys[i]);
      CHECK(rows[i].plot_x == static_cast<int>(xs[i]));
      CHECK(rows[i].plot_y == (rounding == MGLTB_DDA_ROUND ? round_y[i] : ceil_y[i]));
    }
  }
  const auto pixels = collect<MGLtbPixel>([](MGLtbPixel* b, int c) { return mgltbLineDDA(2, 3, 6, 6, MGLTB_DDA_ROUND, b, c); });
  const std::vector<std::pair<int, int>> expected = {{2, 3}, {3, 4}, {4, 5}, {5, 5}, {6, 6}};
  REQUIRE(pixels.size() == expected.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) CHECK(std::pair{pixels[i].x, pixels[i].y} == expected[i]);
}

TEST_CASE("Bresenham reproduces the textbook's table for (2,3)-(6,6)", "[textbook][bresenham]") {
  // The textbook: dx = 4, dy = 3, 2dy = 6, 2dy - 2dx = -2, p0 = 2dy - dx = 2, and
  //   K  Pk  Xk+1  Yk+1
  //   0   2   2     3
  //   1   0   3     4
  //   2  -2   4     5
  //   3   4   5     5
  //   4   2   6     6
  // (the column headers say k+1, but each row holds the pixel plotted at step k and the
  // p_k computed there, p4 included).
  const int expected[5][4] = {{0, 2, 2, 3}, {1, 0, 3, 4}, {2, -2, 4, 5}, {3, 4, 5, 5}, {4, 2, 6, 6}};
  const auto rows = bresenham_table(2, 3, 6, 6);
  REQUIRE(rows.size() == 5);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    CAPTURE(k);
    CHECK(rows[k].k == expected[k][0]);
    CHECK(rows[k].p == expected[k][1]);
    CHECK(rows[k].x == expected[k][2]);
    CHECK(rows[k].y == expected[k][3]);
  }
  // p1 = 0 is an exact tie: the line is at y = 4.5 at x = 4, and p >= 0 takes y = 5.
  CHECK(3 + 0.75 * 2 == 4.5);
  const auto pixels = tbtest::bresenham(2, 3, 6, 6);
  const auto dda = collect<MGLtbPixel>([](MGLtbPixel* b, int c) { return mgltbLineDDA(2, 3, 6, 6, MGLTB_DDA_ROUND, b, c); });
  CHECK(tbtest::to_set(pixels) == tbtest::to_set(dda));
}

TEST_CASE("Bresenham's exercise (20,10)-(30,18)", "[textbook][bresenham]") {
  // The textbook leaves it to the reader. Worked by hand: dx = 10, dy = 8, p0 = 6,
  // increments +16 (p < 0) and -4 (p >= 0).
  const int expected[11][3] = {{6, 20, 10},  {2, 21, 11},  {-2, 22, 12}, {14, 23, 12}, {10, 24, 13}, {6, 25, 14},
                               {2, 26, 15},  {-2, 27, 16}, {14, 28, 16}, {10, 29, 17}, {6, 30, 18}};
  const auto rows = bresenham_table(20, 10, 30, 18);
  REQUIRE(rows.size() == 11);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    CAPTURE(k);
    CHECK(rows[k].p == expected[k][0]);
    CHECK(rows[k].x == expected[k][1]);
    CHECK(rows[k].y == expected[k][2]);
  }
}

TEST_CASE("DDA exercises (0,0)-(6,7) and (0,0)-(-5,5)", "[textbook][dda]") {
  // (0,0)-(6,7): y-major, x_inc = 6/7, y_inc = 1. Rounded: x = round(6k/7).
  auto rows = dda_table(0, 0, 6, 7, MGLTB_DDA_ROUND);
  REQUIRE(rows.size() == 8);
  for (int k = 0; k <= 7; ++k) {
    CAPTURE(k);
    CHECK(rows[k].plot_y == k);
    CHECK(rows[k].plot_x == (12 * k + 7) / 14);  // floor(6k/7 + 1/2) in integers
    CHECK(rows[k].x == Approx(6.0 * k / 7.0).margin(1e-12));
  }
  // (0,0)-(-5,5): the diagonal, walked leftwards: x_inc = -1, y_inc = 1, all exact.
  rows = dda_table(0, 0, -5, 5, MGLTB_DDA_ROUND);
  REQUIRE(rows.size() == 6);
  for (int k = 0; k <= 5; ++k) {
    CHECK(rows[k].plot_x == -k);
    CHECK(rows[k].plot_y == k);
  }
}

namespace {

// The exact line position along the major axis, as a fraction num / den of the minor
// coordinate relative to the walk's first pixel, for Bresenham's normalized walk.
struct Walk {
  bool x_major;
  int major0, minor0, d_major, d_minor;  // d_major >= 0
};

Walk normalize(int x0, int y0, int x1, int y1) {
  const bool x_major = std::abs(x1 - x0) >= std::abs(y1 - y0);
  if (x_major ? x0 > x1 : y0 > y1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  return x_major ? Walk{true, x0, y0, x1 - x0, y1 - y0} : Walk{false, y0, x0, y1 - y0, x1 - x0};
}

}  // namespace

TEST_CASE("Bresenham rounds the exact line to the nearest pixel, ties towards its minor step", "[textbook][bresenham]") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-60, 60);
  for (int trial = 0; trial < 3000; ++trial) {
    const int x0 = coord(rng), y0 = coord(rng), x1 = coord(rng), y1 = coord(rng);
    CAPTURE(x0, y0, x1, y1);
    const auto pixels = tbtest::bresenham(x0, y0, x1, y1);
    const Walk w = normalize(x0, y0, x1, y1);
    REQUIRE(pixels.size() == static_cast<std::size_t>(w.d_major) + 1);
    CHECK(((pixels.front().x == x0 && pixels.front().y == y0) || (pixels.front().x == x1 && pixels.front().y == y1)));
    CHECK(((pixels.back().x == x0 && pixels.back().y == y0) || (pixels.back().x == x1 && pixels.back().y == y1)));
    int wrong = 0;
    for (int k = 0; k <= w.d_major; ++k) {
      const MGLtbPixel p = pixels[static_cast<std::size_t>(k)];
      const int major = w.x_major ? p.x : p.y;
      const int minor = w.x_major ? p.y : p.x;
      // Exact minor offset: k * d_minor / d_major. Nearest integer; at a tie (the
      // fraction is exactly 1/2) the minor step's direction, i.e. away from the start.
      const long long magnitude = w.d_major ? (2LL * k * std::abs(w.d_minor) + w.d_major) / (2LL * w.d_major) : 0;
      const long long expected = w.d_minor < 0 ? -magnitude : magnitude;
      if (major != w.major0 + k || minor - w.minor0 != expected) ++wrong;
    }
    CHECK(wrong == 0);
    // Order of the end points does not matter.
    CHECK(tbtest::bresenham(x1, y1, x0, y0).size() == pixels.size());
    CHECK(tbtest::to_set(tbtest::bresenham(x1, y1, x0, y0)) == tbtest::to_set(pixels));
  }
}

TEST_CASE("DDA and Bresenham agree except at ties", "[textbook][dda][bresenham]") {
  // DDA with Round plots floor(v + 0.5) of a running sum; Bresenham rounds the exact
  // value, ties towards its minor step. Away from ties the DDA's accumulated rounding
  // error (~1e-14 here) is far below the distance 1/(2 d_major) from a tie, so they must
  // agree there; at ties they differ whenever the tie is broken the other way.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(-200, 200);
  int lines = 0, columns = 0, ties = 0, tie_differences = 0, other_differences = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int x0 = coord(rng), y0 = coord(rng), x1 = coord(rng), y1 = coord(rng);
    const auto bres = tbtest::bresenham(x0, y0, x1, y1);
    const auto dda =
        collect<MGLtbPixel>([&](MGLtbPixel* b, int c) { return mgltbLineDDA(x0, y0, x1, y1, MGLTB_DDA_ROUND, b, c); });
    REQUIRE(dda.size() == bres.size());
    const Walk w = normalize(x0, y0, x1, y1);
    ++lines;
    // The DDA's pixels by major coordinate: exactly one in each column of the walk.
    std::vector<const MGLtbPixel*> column(bres.size(), nullptr);
    bool one_per_column = true;
    for (const MGLtbPixel& d : dda) {
      const int k = (w.x_major ? d.x : d.y) - w.major0;
      if (k < 0 || k >= static_cast<int>(column.size()) || column[static_cast<std::size_t>(k)]) one_per_column = false;
      else column[static_cast<std::size_t>(k)] = &d;
    }
    REQUIRE(one_per_column);
    for (const MGLtbPixel& b : bres) {
      const int k = (w.x_major ? b.x : b.y) - w.major0;
      const MGLtbPixel* it = column[static_cast<std::size_t>(k)];
      if (!it) FAIL("no DDA pixel in column " << k);
      const bool tie = w.d_major != 0 && (2LL * k * std::abs(w.d_minor)) % (2LL * w.d_major) == w.d_major;
      const bool same = it->x == b.x && it->y == b.y;
      ++columns;
      if (tie) {
        ++ties;
        if (!same) ++tie_differences;
        if (std::abs(w.x_major ? it->y - b.y : it->x - b.x) > 1) FAIL_CHECK("a tie's candidates are one pixel apart");
      } else if (!same) {
        ++other_differences;
        FAIL_CHECK("DDA and Bresenham differ away from a tie at (" << b.x << "," << b.y << ") for (" << x0 << "," << y0
                                                                   << ")-(" << x1 << "," << y1 << ")");
      }
    }
  }
  WARN("DDA vs Bresenham over " << lines << " lines, " << columns << " columns: " << ties << " ties, "
                                << tie_differences << " of them broken differently, " << other_differences
                                << " other differences");
  CHECK(other_differences == 0);
  CHECK(tie_differences > 0);  // the ties are real: the two rules do differ there
}

TEST_CASE("Line API conventions", "[textbook][api]") {
  CHECK(mgltbLineBresenham(0, 0, 9, 3, nullptr, 0) == 10);
  MGLtbPixel few[3];
  CHECK(mgltbLineBresenham(0, 0, 9, 3, few, 3) == 10);  // truncated, full length returned
  CHECK(few[0].x == 0);
  CHECK(few[2].x == 2);
  CHECK(mgltbLineBresenham(0, 0, 9, 3, few, -1) == -1);
  CHECK(mgltbLineDDA(0, 0, 9, 3, 7, nullptr, 0) == -1);
  CHECK(mgltbLineDDA(0, 0, MGLTB_COORD_LIMIT + 1, 0, MGLTB_DDA_ROUND, nullptr, 0) == -1);
  CHECK(mgltbLineBresenham(4, 4, 4, 4, nullptr, 0) == 1);
  CHECK(mgltbCircleBresenham(0, 0, -1, nullptr, 0) == -1);
}

TEST_CASE("Bresenham circle of radius 10", "[textbook][circle]") {
  // The textbook gives the algorithm (p0 = 3 - 2r) but no worked example. Worked by
  // hand for r = 10; the octant points are those of the classic midpoint-circle example
  // for r = 10: (0,10) (1,10) (2,10) (3,10) (4,9) (5,9) (6,8) (7,7).
  const int expected[8][3] = {{-17, 0, 10}, {-11, 1, 10}, {-1, 2, 10}, {13, 3, 10},
                              {-5, 4, 9},   {17, 5, 9},   {11, 6, 8},  {13, 7, 7}};
  const auto rows = circle_table(10);
  REQUIRE(rows.size() == 8);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    CAPTURE(k);
    CHECK(rows[k].k == static_cast<int>(k));
    CHECK(rows[k].p == expected[k][0]);
    CHECK(rows[k].x == expected[k][1]);
    CHECK(rows[k].y == expected[k][2]);
  }
  // Eight images of each octant point; (0,10) and (7,7) have only four each.
  const auto pixels = circle(100, 50, 10);
  CHECK(pixels.size() == 6 * 8 + 2 * 4);
  CHECK(pixels.front().x == 100);
  CHECK(pixels.front().y == 60);
}

TEST_CASE("Bresenham circle: nearest-integer circle, eight-way symmetric, equal to the midpoint form",
          "[textbook][circle]") {
  for (int r = 0; r <= 400; ++r) {
    CAPTURE(r);
    const auto rows = circle_table(r);
    // Midpoint form with the integer decision 1 - r: the same choices, because
    // Bresenham's d equals 2 f(x+1, y-1/2) + 1/2 and f is an integer plus 1/4.
    int mx = 0, my = r, mp = 1 - r;
    int even_p = 0, not_nearest = 0;
    for (const MGLtbCircleStep& s : rows) {
      if (s.x != mx || s.y != my) FAIL("row " << s.k << " is not the midpoint form's (" << mx << "," << my << ")");
      if (s.p % 2 == 0) ++even_p;  // must be odd: never a tie, so "< 0" and "<= 0" agree
      // y is the integer nearest sqrt(r^2 - x^2): (2y-1)^2 < 4(r^2 - x^2) < (2y+1)^2.
      const long long four = 4LL * (static_cast<long long>(r) * r - static_cast<long long>(s.x) * s.x);
      if (!(s.y == 0 || (2LL * s.y - 1) * (2LL * s.y - 1) < four) || !(four < (2LL * s.y + 1) * (2LL * s.y + 1)))
        ++not_nearest;
      if (mp < 0) {
        mp += 2 * mx + 3;
      } else {
        mp += 2 * (mx - my) + 5;
        --my;
      }
      ++mx;
    }
    CHECK(even_p == 0);
    CHECK(not_nearest == 0);
    CHECK(mx > my);  // the octant ended where the midpoint form ends
    const auto pixels = circle(3, -2, r);
    const auto set = tbtest::to_set(pixels);
    CHECK(set.size() == pixels.size());  // each pixel once
    int asymmetric = 0;
    for (const auto& [x, y] : set) {
      const int dx = x - 3, dy = y + 2;
      const std::initializer_list<std::pair<int, int>> images = {{dx, -dy}, {-dx, dy}, {dy, dx}, {-dy, -dx}};
      for (const auto& [ix, iy] : images) asymmetric += set.count({3 + ix, -2 + iy}) == 1 ? 0 : 1;
    }
    CHECK(asymmetric == 0);
  }
}
