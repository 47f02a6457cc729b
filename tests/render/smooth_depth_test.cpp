// Interpolation agreement: smooth colours and depth on random depth-tested triangles
// and on perspective-projected meshes. Colours must agree within +-1 on at least 99.9%
// of pixels and depth within 2 units of a 24-bit buffer on at least 99.9%; coverage,
// being aliased triangles, exactly.
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <cstdio>

using namespace mgl;

TEST_CASE("smooth shading and depth agree with Mesa", "[smooth][depth]") {
  const render_test::Size sizes[] = {{61, 47}, {256, 256}, {333, 199}, {512, 512}};
  render_test::Totals totals;
  for (const char* scene : {"random_smooth_depth", "perspective_mesh", "perspective_tunnel", "triangle_box_sizes"}) {
    render_test::Totals per_scene;
    for (const auto& s : sizes)
      for (unsigned seed = 1; seed <= (s.width == 256 ? 3u : 1u); ++seed) {
        bool passed = false;
        const harness::Agreement a = render_test::check_scene(scene, harness::SceneParams{s.width, s.height, seed},
                                                              render_test::aliased(), harness::RenderConfig{}, &passed);
        totals.add(a, passed);
        per_scene.add(a, passed);
      }
    std::printf("  %s total: %s\n", scene, per_scene.describe().c_str());
  }
  std::printf("smooth + depth: %s\n", totals.describe().c_str());
  std::fflush(stdout);
}

TEST_CASE("smooth shading and depth agree with a 16-bit depth buffer", "[smooth][depth]") {
  // Without stencil: with a stencil buffer Mesa packs depth with it and gives 24 bits.
  harness::RenderConfig cfg;
  cfg.depth_bits = 16;
  cfg.stencil_bits = 0;
  for (unsigned seed = 1; seed <= 2; ++seed)
    render_test::check_scene("random_smooth_depth", harness::SceneParams{256, 256, seed}, render_test::aliased(), cfg);
  render_test::check_scene("perspective_mesh", harness::SceneParams{256, 256, 1}, render_test::aliased(), cfg);
}

TEST_CASE("depth buffer formats: the requested depth and stencil sizes give Mesa's buffers", "[depth]") {
  // OSMesaCreateContextExt rounds requests to the formats llvmpipe has; miniGL must end
  // up with the same depth precision or every depth-tested comparison drifts.
  const int configs[][2] = {{16, 0}, {16, 8}, {24, 0}, {24, 8}, {32, 0}, {32, 8}};
  for (const auto& c : configs) {
    harness::RenderConfig cfg;
    cfg.depth_bits = c[0];
    cfg.stencil_bits = c[1];
    harness::Image m, r;
    REQUIRE(harness::render(harness::Side::minigl, "depth_single_slope", harness::SceneParams{64, 64, 1}, cfg, m));
    REQUIRE(harness::render(harness::Side::mesa, "depth_single_slope", harness::SceneParams{64, 64, 1}, cfg, r));
    std::printf("requested depth %d stencil %d: miniGL has %d/%d, Mesa %d/%d | %s\n", c[0], c[1], m.depth_bits,
                m.stencil_bits, r.depth_bits, r.stencil_bits, harness::describe(harness::compare(m, r)).c_str());
    INFO("requested depth " << c[0] << " stencil " << c[1]);
    CHECK(m.depth_bits == r.depth_bits);
    CHECK(m.stencil_bits == r.stencil_bits);
    render_test::check_scene("depth_single_slope", harness::SceneParams{64, 64, 1}, render_test::aliased(), cfg);
  }
}
