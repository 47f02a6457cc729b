// Antialiased points, lines and polygons (tests/scenes/smooth_scenes.cpp).
//
// Smooth points and lines go through the same quads and coverage arithmetic as
// llvmpipe's (Mesa's draw module, aapoint and aaline stages, stipple included), so
// every pixel must be equal: alpha, which carries the coverage, rounds from the same
// float. llvmpipe draws GL_POLYGON_SMOOTH polygons aliased; miniGL
// computes the coverage § 3.5.6 asks for, so smooth polygons are checked against the
// exact area of the scene's triangles and against Mesa's colours wherever Mesa draws.
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

using namespace mgl;
using render_test::check_feature;
using render_test::exact;

TEST_CASE("smooth points", "[antialias]") {
  for (const char* s : {"smooth_points_alpha", "smooth_points_translucent_alpha", "smooth_points_attenuated_alpha",
                        "points_attenuated"})
    check_feature(s, exact());
}

TEST_CASE("smooth points and lines blended (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)", "[antialias][blend]") {
  for (const char* s : {"smooth_points_blended", "smooth_points_translucent_blended"}) check_feature(s, exact());
  check_feature("smooth_lines_blended", exact());
}

TEST_CASE("smooth lines", "[antialias]") {
  for (const char* s : {"smooth_lines_alpha", "smooth_lines_short_alpha", "smooth_lines_polygon_mode_alpha"})
    check_feature(s, exact());
}

TEST_CASE("smooth lines, stippled", "[antialias]") { check_feature("smooth_lines_stippled_alpha", exact()); }

TEST_CASE("smooth lines and points across the window's edges", "[antialias]") {
  check_feature("smooth_edges_alpha", exact());
}

TEST_CASE("smooth lines in perspective", "[antialias]") {
  check_feature("smooth_lines_perspective_alpha", exact());
}

// The alpha of every pixel is the area of its square inside the triangle, so alpha
// summed over the image is the triangles' total area, up to rounding each pixel's alpha
// to 8 bits (half a step per partly covered pixel at most). Every pixel Mesa's aliased
// rasterization draws has its centre inside a triangle; miniGL must draw it too, with
// the same colour.
TEST_CASE("smooth polygons: coverage is the area inside", "[antialias]") {
  for (const render_test::Size& size : render_test::feature_sizes())
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const harness::SceneParams params{size.width, size.height, seed};
      harness::Image m, r;
      REQUIRE(harness::render(harness::Side::minigl, "smooth_polygons_alpha", params, {}, m));
      REQUIRE(harness::render(harness::Side::mesa, "smooth_polygons_alpha", params, {}, r));
      REQUIRE(m.values.size() == 1);
      REQUIRE(m.gl_error == r.gl_error);
      const double area = m.values[0];
      double alpha_sum = 0.0;
      std::size_t partial = 0, mesa_drawn = 0, colour_mismatch = 0, missing = 0;
      for (std::size_t i = 0; i < m.rgba.size(); i += 4) {
        const std::uint8_t* a = &m.rgba[i];
        const std::uint8_t* b = &r.rgba[i];
        const bool m_drawn = a[0] | a[1] | a[2] || a[3] != 255;
        const bool r_drawn = b[0] | b[1] | b[2];
        // The background has alpha 1 and black; a drawn pixel's alpha is its coverage.
        if (m_drawn) {
          alpha_sum += a[3] / 255.0;
          partial += a[3] != 255;
        }
        if (!r_drawn) continue;
        ++mesa_drawn;
        if (!m_drawn) {
          ++missing;
          continue;
        }
        for (int c = 0; c < 3; ++c) colour_mismatch += std::abs(a[c] - b[c]) > 1;
      }
      const double tolerance = 0.5 / 255.0 * static_cast<double>(partial);
      std::printf("smooth_polygons_alpha %dx%d s%u: area %.2f, summed alpha %.2f (%+.3f%%), %zu partly covered px, "
                  "%zu px drawn by Mesa (aliased), %zu of them missing, %zu colour mismatches\n",
                  size.width, size.height, seed, area, alpha_sum, 100.0 * (alpha_sum - area) / area, partial,
                  mesa_drawn, missing, colour_mismatch);
      std::fflush(stdout);
      CHECK(std::fabs(alpha_sum - area) <= tolerance);
      CHECK(missing == 0);
      CHECK(colour_mismatch == 0);
      CHECK(partial > 0);
    }
}

namespace {
// The area of the unit square at (px, py) inside triangle t (x0 y0 x1 y1 x2 y2): the
// square clipped by each of the triangle's three edges in turn (Sutherland-Hodgman).
double covered_area(const double* t, int px, int py) {
  if (std::max({t[0], t[2], t[4]}) <= px || std::min({t[0], t[2], t[4]}) >= px + 1.0 ||
      std::max({t[1], t[3], t[5]}) <= py || std::min({t[1], t[3], t[5]}) >= py + 1.0)
    return 0.0;
  std::vector<std::pair<double, double>> poly = {{px, py}, {px + 1.0, py}, {px + 1.0, py + 1.0}, {px, py + 1.0}};
  const double orient = (t[2] - t[0]) * (t[5] - t[1]) - (t[4] - t[0]) * (t[3] - t[1]);
  if (orient == 0.0) return 0.0;
  for (int e = 0; e < 3 && !poly.empty(); ++e) {
    const double ax = t[2 * e], ay = t[2 * e + 1], bx = t[2 * ((e + 1) % 3)], by = t[2 * ((e + 1) % 3) + 1];
    // Inside: on the triangle's side of the edge a -> b.
    auto side = [&](const std::pair<double, double>& q) {
      return ((bx - ax) * (q.second - ay) - (by - ay) * (q.first - ax)) * (orient > 0 ? 1.0 : -1.0);
    };
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto& p = poly[i];
      const auto& q = poly[(i + 1) % poly.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) {
        const double k = sp / (sp - sq);
        out.push_back({p.first + k * (q.first - p.first), p.second + k * (q.second - p.second)});
      }
    }
    poly = std::move(out);
  }
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    a += p.first * q.second - q.first * p.second;
  }
  return std::fabs(a) / 2.0;
}
}  // namespace

// Antialiasing through blending (§ 4.1.7): GL_SRC_ALPHA_SATURATE's alpha factor is 1, so
// each pixel's alpha is its coverage summed over the triangles, clamped at 1; its colour
// takes from each triangle at most what the nearer ones left. Mesa's aliased triangles
// give each pixel its first triangle's colour. Pixels that no triangle's edge crosses
// (every triangle covers all of the square or none of it) must agree with Mesa; the
// others carry miniGL's coverage (expected-differences.txt, polygon-smooth-saturate).
TEST_CASE("smooth polygons through GL_SRC_ALPHA_SATURATE agree with Mesa away from their edges", "[antialias][blend]") {
  for (const render_test::Size& size : render_test::feature_sizes())
    for (unsigned seed = 1; seed <= 2; ++seed) {
      const harness::SceneParams params{size.width, size.height, seed};
      harness::Image m, r;
      REQUIRE(harness::render(harness::Side::minigl, "polygon_smooth_saturate", params, {}, m));
      REQUIRE(harness::render(harness::Side::mesa, "polygon_smooth_saturate", params, {}, r));
      REQUIRE(m.gl_error == r.gl_error);
      REQUIRE(m.values.size() % 6 == 0);
      REQUIRE(!m.values.empty());
      const std::size_t triangles = m.values.size() / 6;
      std::size_t interior = 0, interior_mismatch = 0, edge = 0, edge_differ = 0, alpha_off = 0, drawn = 0;
      for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
          double coverage = 0.0;
          int crossing = 0;
          for (std::size_t t = 0; t < triangles; ++t) {
            const double c = covered_area(&m.values[t * 6], x, y);
            coverage += c;
            crossing += c > 0.0 && c < 1.0;
          }
          const std::size_t i = (static_cast<std::size_t>(y) * size.width + x) * 4;
          const std::uint8_t* a = &m.rgba[i];
          const std::uint8_t* b = &r.rgba[i];
          drawn += coverage > 0.0;
          if (crossing == 0) {
            ++interior;
            for (int c = 0; c < 4; ++c) interior_mismatch += a[c] != b[c];
            continue;
          }
          ++edge;
          edge_differ += a[0] != b[0] || a[1] != b[1] || a[2] != b[2] || a[3] != b[3];
          // Each triangle's coverage is rounded to 8 bits before it is summed.
          const double expected = std::min(1.0, coverage);
          alpha_off += std::fabs(a[3] / 255.0 - expected) > (0.5 * crossing + 1.0) / 255.0;
        }
      std::printf("polygon_smooth_saturate %dx%d s%u: %zu triangles, %zu px covered, %zu px crossed by an edge "
                  "(%zu differ from Mesa, %zu with alpha off the summed coverage), %zu px inside or outside every "
                  "triangle (%zu channels differ)\n",
                  size.width, size.height, seed, triangles, drawn, edge, edge_differ, alpha_off, interior,
                  interior_mismatch);
      std::fflush(stdout);
      CHECK(interior_mismatch == 0);
      CHECK(alpha_off == 0);
      CHECK(edge_differ > 0);
    }
}
