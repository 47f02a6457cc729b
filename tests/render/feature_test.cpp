// One agreement test per feature scene of tests/scenes/core_scenes.cpp. Filled
// geometry must cover exactly the pixels Mesa covers and agree within +-1 on at least
// 99.9% of pixels (depth within 2 units of 24 bits); flat colours that convert exactly
// must agree on every pixel.
#include <catch2/catch.hpp>

#include "matrix_steps.hpp"
#include "render_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>

using namespace mgl;
using render_test::aliased;
using render_test::check_feature;
using render_test::exact;

TEST_CASE("smooth_triangle", "[feature]") { check_feature("smooth_triangle", aliased()); }
TEST_CASE("depth_interpenetrating", "[feature][depth]") { check_feature("depth_interpenetrating", aliased()); }
TEST_CASE("filled_modes", "[feature]") { check_feature("filled_modes", aliased()); }

TEST_CASE("flat shading uses the provoking vertex of each mode", "[feature][flat]") {
  for (const char* s : {"shade_triangles", "shade_triangle_strip", "shade_triangle_fan", "shade_quads",
                        "shade_quad_strip", "shade_polygon"})
    check_feature(s, aliased());
}

TEST_CASE("rect_variants", "[feature]") { check_feature("rect_variants", exact()); }

TEST_CASE("clear_color", "[feature][clear]") {
  for (unsigned seed = 1; seed <= 6; ++seed)
    render_test::check_scene("clear_color", harness::SceneParams{16, 16, seed}, exact());
}

TEST_CASE("clear_color_rounding", "[feature][clear]") {
  // Levels across the range, each with values a hair either side of the rounding
  // boundary; clear_color_scissored has every level at once.
  render_test::Totals totals;
  for (unsigned k = 0; k < 255; ++k) {
    if (!(k % 17 == 0 || k < 4 || k > 250 || k == 127 || k == 128)) continue;
    bool passed = false;
    const harness::Agreement a =
        render_test::check_scene("clear_color_rounding", harness::SceneParams{4, 4, k}, exact(), {}, &passed);
    totals.add(a, passed);
  }
  std::printf("clear_color_rounding: %s\n", totals.describe().c_str());
  render_test::check_scene("clear_color_scissored", harness::SceneParams{64, 64, 1}, exact());
}

TEST_CASE("clear_scissored_first", "[feature][clear]") { check_feature("clear_scissored_first", exact()); }
TEST_CASE("clear_depth", "[feature][clear][depth]") { check_feature("clear_depth", aliased()); }
TEST_CASE("clear_depth_clamped", "[feature][clear][depth]") { check_feature("clear_depth_clamped", exact()); }
TEST_CASE("clear_depth_masked", "[feature][clear][depth]") { check_feature("clear_depth_masked", exact()); }

TEST_CASE("viewport_variations", "[feature][viewport]") { check_feature("viewport_variations", aliased()); }
TEST_CASE("viewport_large", "[feature][viewport]") { check_feature("viewport_large", aliased()); }
TEST_CASE("depth_range", "[feature][viewport][depth]") { check_feature("depth_range", aliased()); }

TEST_CASE("matrix_translate_rotate_scale", "[feature][matrix]") {
  check_feature("matrix_translate_rotate_scale", aliased());
}
TEST_CASE("matrix_frustum", "[feature][matrix]") { check_feature("matrix_frustum", aliased()); }
TEST_CASE("matrix_ortho", "[feature][matrix]") { check_feature("matrix_ortho", aliased()); }
TEST_CASE("matrix_load_mult", "[feature][matrix]") { check_feature("matrix_load_mult", aliased()); }
TEST_CASE("matrix_transpose", "[feature][matrix]") { check_feature("matrix_transpose", aliased()); }
TEST_CASE("matrix_push_pop", "[feature][matrix]") { check_feature("matrix_push_pop", aliased()); }
TEST_CASE("perspective_cube", "[feature][matrix][depth]") {
  for (unsigned seed = 0; seed < 7; seed += 3)
    render_test::check_scene("perspective_cube", harness::SceneParams{256, 256, seed}, aliased());
  check_feature("perspective_cube_noculling", aliased());
}

TEST_CASE("clip_near_far", "[feature][clip]") { check_feature("clip_near_far", aliased()); }
TEST_CASE("clip_behind_eye", "[feature][clip]") { check_feature("clip_behind_eye", aliased()); }
TEST_CASE("clip_w_zero", "[feature][clip]") { check_feature("clip_w_zero", aliased()); }
TEST_CASE("clip_huge_1e6", "[feature][clip]") { check_feature("clip_huge_1e6", aliased()); }
TEST_CASE("clip_huge_1e30", "[feature][clip]") { check_feature("clip_huge_1e30", aliased()); }
TEST_CASE("degenerate_triangles", "[feature][clip]") { check_feature("degenerate_triangles", aliased()); }

TEST_CASE("depth_funcs", "[feature][depth]") { check_feature("depth_funcs", aliased()); }
TEST_CASE("depth_funcs_invariance", "[feature][depth]") {
  for (unsigned seed = 1; seed <= 3; ++seed)
    render_test::check_scene("depth_funcs_invariance", harness::SceneParams{256, 256, seed}, aliased());
}
TEST_CASE("depth_mask", "[feature][depth]") { check_feature("depth_mask", exact()); }

TEST_CASE("cull_modes", "[feature][cull]") { check_feature("cull_modes", aliased()); }
TEST_CASE("cull_strip_winding", "[feature][cull]") { check_feature("cull_strip_winding", aliased()); }

TEST_CASE("vertex_variants", "[feature][variants]") { check_feature("vertex_variants", exact()); }
TEST_CASE("color_variants", "[feature][variants]") { check_feature("color_variants", aliased()); }
TEST_CASE("color_flat_variants", "[feature][variants]") {
  for (unsigned seed = 1; seed <= 3; ++seed)
    render_test::check_scene("color_flat_variants", harness::SceneParams{128, 64, seed}, exact());
}

namespace {
std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
}  // namespace

TEST_CASE("matrix commands give Mesa's matrices exactly", "[feature][matrix]") {
  harness::Image m, r;
  REQUIRE(harness::render(harness::Side::minigl, "matrix_values", harness::SceneParams{16, 16, 1}, {}, m));
  REQUIRE(harness::render(harness::Side::mesa, "matrix_values", harness::SceneParams{16, 16, 1}, {}, r));
  const std::size_t steps = std::size(scenes::kMatrixStepNames);
  REQUIRE(m.values.size() == steps * 16);
  REQUIRE(r.values.size() == steps * 16);
  std::size_t differing_steps = 0;
  for (std::size_t s = 0; s < steps; ++s) {
    int differing = 0;
    double worst = 0.0;
    for (std::size_t k = 0; k < 16; ++k) {
      const double a = m.values[s * 16 + k], b = r.values[s * 16 + k];
      if (a != b) {
        ++differing;
        worst = std::max(worst, std::fabs(a - b));
      }
    }
    std::printf("  %-60s %s\n", scenes::kMatrixStepNames[s],
                differing ? ("differs in " + std::to_string(differing) + " elements, max |d| " + fmt_g(worst)).c_str()
                          : "identical");
    if (differing) {
      ++differing_steps;
      for (std::size_t k = 0; k < 16; ++k)
        if (m.values[s * 16 + k] != r.values[s * 16 + k])
          std::printf("    [%zu] miniGL %.9g Mesa %.9g\n", k, m.values[s * 16 + k], r.values[s * 16 + k]);
    }
    INFO(scenes::kMatrixStepNames[s]);
    CHECK(differing == 0);
  }
  std::printf("matrix_values: %zu of %zu steps differ\n", differing_steps, steps);
}

TEST_CASE("quads split per batch as Mesa batches them", "[feature][quads]") {
  // Mesa merges consecutive glBegin/glEnd pairs of one mode with no state change between
  // them into one draw, and the split of smooth quads (v0-v2 or v1-v3) follows whether
  // that whole draw needs clipping.
  check_feature("quads_separate_batches", aliased());
  check_feature("quads_merged_batches", aliased());
}
