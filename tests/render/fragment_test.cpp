// The alpha test, the stencil test and operations, and the logic op against Mesa
// (fragment/stages.inl). Inputs are whole bytes or gradients both sides interpolate
// alike, and the tests decide with integers, so the flat scenes must agree on every
// pixel; the stencil scenes carry the stencil buffer in the alpha channel.
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <cstdio>

using namespace mgl;

TEST_CASE("every alpha function and reference agrees with Mesa bit for bit", "[fragment]") {
  for (unsigned seed = 1; seed <= 2; ++seed)
    render_test::check_scene("alpha_test_functions", harness::SceneParams{256, 200, seed}, render_test::exact());
}

TEST_CASE("alpha-tested blended triangles over depth agree with Mesa", "[fragment]") {
  for (unsigned seed = 1; seed <= 2; ++seed)
    render_test::check_scene("alpha_test_depth", harness::SceneParams{256, 256, seed}, render_test::exact());
}

TEST_CASE("every stencil function and operation agrees with Mesa bit for bit", "[fragment]") {
  // Seeds 0-3 rotate every operation through every function in each role.
  render_test::Totals totals;
  for (unsigned seed = 0; seed < 4; ++seed) {
    bool passed = false;
    const harness::Agreement a = render_test::check_scene("stencil_functions_ops", harness::SceneParams{256, 96, seed},
                                                          render_test::exact(), {}, &passed);
    totals.add(a, passed);
  }
  std::printf("stencil_functions_ops: %s\n", totals.describe().c_str());
}

TEST_CASE("stencil clears under masks and scissor, and INCR/DECR passes, agree with Mesa", "[fragment]") {
  for (unsigned seed = 1; seed <= 2; ++seed)
    render_test::check_scene("stencil_clear_masks", harness::SceneParams{200, 160, seed}, render_test::exact());
}

TEST_CASE("the stencil mirror agrees with Mesa", "[fragment]") {
  render_test::check_scene("stencil_mirror", harness::SceneParams{256, 192, 1}, render_test::exact());
}

TEST_CASE("every logic op agrees with Mesa bit for bit", "[fragment]") {
  for (unsigned seed = 1; seed <= 2; ++seed)
    render_test::check_scene("logic_ops", harness::SceneParams{256, 128, seed}, render_test::exact());
  render_test::check_scene("logic_ops_smooth", harness::SceneParams{256, 256, 1}, render_test::exact());
}
