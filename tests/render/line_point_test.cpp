// Lines and points: GL_POINTS, the line modes and polygon modes GL_LINE / GL_POINT.
// Since miniGL rasterizes aliased lines with llvmpipe's diamond-exit rule and points as
// llvmpipe does, these are held to the same standard as filled triangles: no pixel
// covered by one side only, and every channel within +-1 on at least 99.9% of pixels.
// (render_check.hpp's lines() expectation, >= 99% exactly equal, is the looser bar for
// line features that are not yet exact.)
#include <catch2/catch.hpp>

#include "render_check.hpp"

using namespace mgl;
using render_test::aliased;
using render_test::check_feature;

TEST_CASE("primitive_modes (points and lines included)", "[lines]") { check_feature("primitive_modes", aliased()); }
TEST_CASE("points_viewport_edges", "[lines]") { check_feature("points_viewport_edges", aliased()); }
TEST_CASE("polygon_mode_line", "[lines]") { check_feature("polygon_mode_line", aliased()); }
TEST_CASE("polygon_mode_point", "[lines]") { check_feature("polygon_mode_point", aliased()); }
TEST_CASE("polygon_mode_mixed", "[lines]") { check_feature("polygon_mode_mixed", aliased()); }
TEST_CASE("polygon_mode_point_line", "[lines]") { check_feature("polygon_mode_point_line", aliased()); }
TEST_CASE("polygon_mode_line_stipple_clipped", "[lines]") {
  check_feature("polygon_mode_line_stipple_clipped", aliased());
}
TEST_CASE("polygon_mode_line_stipple_mixed_faces", "[lines]") {
  for (const render_test::Size s : render_test::feature_sizes())
    for (unsigned seed : {0u, 1u}) render_test::check_scene("polygon_mode_line_stipple_mixed_faces", {s.width, s.height, seed}, aliased());
}
TEST_CASE("polygon_mode_culled", "[lines]") { check_feature("polygon_mode_culled", aliased()); }
