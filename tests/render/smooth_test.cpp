// Antialiased points, lines and polygons (tests/scenes/smooth_scenes.cpp).
//
// Smooth points and lines go through the same quads and coverage arithmetic as
// llvmpipe's (Mesa's draw module, aapoint and aaline stages), so they are held to the
// standard of aliased geometry: the same pixels touched, and alpha, which carries the
// coverage, within +-1. llvmpipe draws GL_POLYGON_SMOOTH polygons aliased; miniGL
// computes the coverage § 3.5.6 asks for, so smooth polygons are checked against the
// exact area of the scene's triangles and against Mesa's colours wherever Mesa draws.
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace mgl;
using render_test::aliased;
using render_test::check_feature;
using render_test::exact;

TEST_CASE("smooth points", "[antialias]") {
  for (const char* s : {"smooth_points_alpha", "smooth_points_translucent_alpha", "smooth_points_attenuated_alpha",
                        "points_attenuated"})
    check_feature(s, exact());
}

TEST_CASE("smooth points and lines blended (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)", "[antialias][blend]") {
  for (const char* s : {"smooth_points_blended", "smooth_points_translucent_blended"}) check_feature(s, exact());
  check_feature("smooth_lines_blended", aliased());
}

TEST_CASE("smooth lines", "[antialias]") {
  for (const char* s : {"smooth_lines_alpha", "smooth_lines_short_alpha", "smooth_lines_polygon_mode_alpha"})
    check_feature(s, aliased());
}

TEST_CASE("smooth lines, stippled", "[antialias]") { check_feature("smooth_lines_stippled_alpha", aliased()); }

TEST_CASE("smooth lines and points across the window's edges", "[antialias]") {
  check_feature("smooth_edges_alpha", aliased());
}

TEST_CASE("smooth lines in perspective", "[antialias]") {
  check_feature("smooth_lines_perspective_alpha", aliased());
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
