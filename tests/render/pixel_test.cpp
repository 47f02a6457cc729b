// Pixel rectangles against Mesa (tests/scenes/pixel_scenes.cpp): glDrawPixels of every
// format and type, zoomed, transferred, of depth and stencil; glCopyPixels.
#include <catch2/catch.hpp>

#include "render_check.hpp"

using namespace mgl;

TEST_CASE("glDrawPixels of every colour format and type agrees with Mesa", "[pixels]") {
  for (unsigned seed = 1; seed <= 2; ++seed)
    render_test::check_scene("drawpixels_formats", harness::SceneParams{128, 96, seed}, render_test::exact());
}

TEST_CASE("glDrawPixels under whole, fractional and negative zoom agrees with Mesa", "[pixels]") {
  render_test::check_scene("drawpixels_zoom", harness::SceneParams{256, 160, 1}, render_test::exact());
}

TEST_CASE("glDrawPixels through scale, bias, colour maps and colour indices agrees with Mesa", "[pixels]") {
  render_test::check_scene("drawpixels_transfer", harness::SceneParams{128, 128, 1}, render_test::exact());
}

TEST_CASE("glDrawPixels of depth and stencil images agrees with Mesa", "[pixels]") {
  // Every colour and every depth value equal.
  render_test::Expectation e = render_test::exact();
  e.min_depth_within2 = 1.0;
  e.max_depth_diff = 0;
  for (unsigned seed = 1; seed <= 2; ++seed)
    render_test::check_scene("drawpixels_depth_stencil", harness::SceneParams{160, 120, seed}, e);
}

TEST_CASE("glCopyPixels of colour, depth and stencil agrees with Mesa", "[pixels]") {
  render_test::check_scene("copypixels", harness::SceneParams{256, 192, 1}, render_test::exact());
}

TEST_CASE("glDrawPixels under texturing and fog agrees with Mesa", "[pixels]") {
  render_test::check_scene("drawpixels_textured", harness::SceneParams{128, 64, 1}, render_test::exact());
}
