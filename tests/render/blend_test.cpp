// Blending and the colour write mask against Mesa (llvmpipe blends RGBA8 in 8-bit fixed
// point; fragment/blend.hpp). Inputs are whole bytes, so every pixel must be equal:
// every source and destination factor under every equation, glBlendFuncSeparate and
// glBlendEquationSeparate with random factors and equations, the constant colour, and
// all 16 colour masks.
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <cstdio>

using namespace mgl;

TEST_CASE("blend factors and equations agree with Mesa bit for bit", "[blend]") {
  render_test::Totals totals;
  // Seeds 0-4 walk the five equations, each with its own rotation of factor pairs.
  for (unsigned seed = 0; seed < 5; ++seed) {
    bool passed = false;
    const harness::Agreement a =
        render_test::check_scene("blend_factors", harness::SceneParams{240, 224, seed}, render_test::exact(), {}, &passed);
    totals.add(a, passed);
  }
  std::printf("blend_factors: %s\n", totals.describe().c_str());
}

TEST_CASE("glBlendFuncSeparate and glBlendColor agree with Mesa bit for bit", "[blend]") {
  render_test::Totals totals;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    bool passed = false;
    const harness::Agreement a =
        render_test::check_scene("blend_separate", harness::SceneParams{128, 128, seed}, render_test::exact(), {}, &passed);
    totals.add(a, passed);
  }
  std::printf("blend_separate: %s\n", totals.describe().c_str());
}

TEST_CASE("glColorMask agrees with Mesa bit for bit", "[blend]") {
  for (unsigned seed = 1; seed <= 2; ++seed)
    render_test::check_scene("blend_color_mask", harness::SceneParams{256, 128, seed}, render_test::exact());
}

TEST_CASE("blended smooth depth-tested triangles agree with Mesa", "[blend]") {
  for (unsigned seed = 1; seed <= 3; ++seed)
    render_test::check_scene("blend_smooth_depth", harness::SceneParams{256, 256, seed}, render_test::aliased());
  render_test::check_scene("blend_smooth_depth", harness::SceneParams{333, 199, 1}, render_test::aliased());
}

TEST_CASE("stippled blended triangles under colour masks agree with Mesa", "[blend]") {
  for (unsigned seed = 1; seed <= 3; ++seed)
    render_test::check_scene("polygon_stipple_blend", harness::SceneParams{256, 256, seed}, render_test::aliased());
  render_test::check_scene("polygon_stipple_blend", harness::SceneParams{333, 199, 1}, render_test::aliased());
}
