// Evaluator agreement: every scene of tests/scenes/eval_scenes.cpp drawn by miniGL and
// by Mesa, at a square and an odd size. Colours within +-1 on at least 99.9% of pixels,
// the same pixels covered, every depth value equal: the evaluated vertices must round
// as Mesa's do (Horner and de Casteljau in Mesa's float order, u += du grids).
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <cstdio>

using namespace mgl;

TEST_CASE("evaluators: curves, surfaces, mesh modes, auto normals, lists", "[eval]") {
  render_test::Totals totals;
  for (const char* scene : {"eval_curves", "eval_surface_fill", "eval_surface_modes", "eval_auto_normal",
                            "eval_rational_orders", "eval_in_list"})
    for (const auto& s : render_test::feature_sizes()) {
      bool passed = false;
      render_test::Expectation e = render_test::aliased();
      e.max_depth_diff = 0;
      const harness::Agreement a = render_test::check_scene(scene, harness::SceneParams{s.width, s.height, 1}, e,
                                                            harness::RenderConfig{}, &passed);
      totals.add(a, passed);
    }
  std::printf("evaluators: %s\n", totals.describe().c_str());
  std::fflush(stdout);
}
