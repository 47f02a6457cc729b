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

namespace {
// The values a scene recorded (glGet results), equal on both sides.
void check_values(const char* scene, const harness::SceneParams& params) {
  harness::Image m, r;
  REQUIRE(harness::render(harness::Side::minigl, scene, params, {}, m));
  REQUIRE(harness::render(harness::Side::mesa, scene, params, {}, r));
  REQUIRE(m.values.size() == r.values.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < m.values.size(); ++i) {
    if (m.values[i] == r.values[i] || (m.values[i] != m.values[i] && r.values[i] != r.values[i])) continue;
    if (++differing <= 10) std::printf("  value %zu: miniGL %.9g, Mesa %.9g\n", i, m.values[i], r.values[i]);
  }
  std::printf("%s: %zu values compared, %zu differ\n", scene, m.values.size(), differing);
  CHECK(differing == 0);
}
}  // namespace

TEST_CASE("glRasterPos and glWindowPos set the raster position and its attributes as Mesa does", "[bitmap]") {
  for (unsigned seed = 1; seed <= 2; ++seed) check_values("raster_pos_queries", harness::SceneParams{160, 120, seed});
}

TEST_CASE("glBitmap text agrees with Mesa bit for bit", "[bitmap]") {
  for (unsigned seed = 1; seed <= 2; ++seed)
    render_test::check_scene("bitmap_text", harness::SceneParams{256, 192, seed}, render_test::exact());
  check_values("bitmap_text", harness::SceneParams{256, 192, 1});
  // Textured bitmaps: the raster position's texture coordinates (miniGL drew them
  // untextured before: 93.75 % exact, every bitmap pixel white where Mesa's is the texel).
  for (unsigned seed : {1u, 2u})
    render_test::check_scene("bitmap_textured", harness::SceneParams{256, 256, seed}, render_test::exact());
}

TEST_CASE("glBitmap and glDrawPixels under fog agree with Mesa bit for bit", "[bitmap]") {
  for (unsigned seed : {1u, 2u})
    render_test::check_scene("bitmap_fog", harness::SceneParams{256, 144, seed}, render_test::exact());
}

TEST_CASE("the accumulation buffer agrees with Mesa bit for bit", "[accum]") {
  harness::RenderConfig with_accum;
  with_accum.accum_bits = 16;
  for (unsigned seed = 1; seed <= 2; ++seed) {
    render_test::check_scene("accum_motion_blur", harness::SceneParams{192, 144, seed}, render_test::exact(), with_accum);
    render_test::check_scene("accum_ops", harness::SceneParams{192, 144, seed}, render_test::exact(), with_accum);
    render_test::check_scene("accum_depth_of_field", harness::SceneParams{192, 144, seed}, render_test::exact(),
                             with_accum);
  }
  render_test::check_scene("accum_load_return", harness::SceneParams{128, 128, 1}, render_test::exact(), with_accum);
}
