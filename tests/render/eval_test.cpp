// Evaluator agreement: every scene of tests/scenes/eval_scenes.cpp drawn by miniGL and
// by Mesa, at a square and an odd size, bit-identical in colour and depth: the
// evaluated vertices must round as Mesa's do (Horner and de Casteljau in Mesa's float
// order, u += du grids), and a colour no map evaluates is the constant current colour
// of Mesa's fragment program (eval_surface_modes' 0.9 on lines: VertexBatch::color_varies).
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
      const render_test::Expectation e{true, 1.0, 1.0, 1.0, 0};
      const harness::Agreement a = render_test::check_scene(scene, harness::SceneParams{s.width, s.height, 1}, e,
                                                            harness::RenderConfig{}, &passed);
      totals.add(a, passed);
    }
  std::printf("evaluators: %s\n", totals.describe().c_str());
  std::fflush(stdout);
}
