// Vertex arrays and buffer objects (tests/scenes/array_scenes.cpp): every array path must
// render exactly the bytes the same geometry renders through glBegin/glEnd in miniGL
// (colour and depth), and agree with Mesa as immediate mode does.
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <cstdio>
#include <string>

using namespace mgl;

namespace {

// The miniGL renderings of `scene` and `reference` must be identical; both checked against Mesa.
void check_identical(const std::string& scene, const std::string& reference, const harness::SceneParams& params,
                     bool against_mesa = true) {
  harness::Image a, b;
  REQUIRE(harness::render(harness::Side::minigl, scene, params, {}, a));
  REQUIRE(harness::render(harness::Side::minigl, reference, params, {}, b));
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); ++i) differing += a.rgba[i] != b.rgba[i];
  std::size_t depth_differing = 0;
  for (std::size_t i = 0; i < a.depth.size() && i < b.depth.size(); ++i) depth_differing += a.depth[i] != b.depth[i];
  std::printf("%-34s vs %s in miniGL (%dx%d seed %u): %zu colour bytes and %zu depth values differ\n", scene.c_str(),
              reference.c_str(), params.width, params.height, params.seed, differing, depth_differing);
  CHECK(a.gl_error == 0);
  CHECK(a.rgba.size() == b.rgba.size());
  CHECK(differing == 0);
  CHECK(depth_differing == 0);
  if (differing || depth_differing) std::printf("  images: %s\n", harness::write_failure_images(scene + "-vs-immediate", a, b).c_str());
  if (against_mesa && params.seed % 2) render_test::check_scene(scene, params, render_test::aliased());
}

}  // namespace

// Seeds: odd smooth, even flat; from 10 on without GL_QUADS (see array_scenes.cpp).
// Against Mesa both are checked (flat quads split as llvmpipe splits them under constant
// interpolation: seed 2's depth agreed on 94.4 % of the pixels with the q0-q2 split).
TEST_CASE("array draws render what glBegin/glEnd renders", "[arrays]") {
  const char* in_order[] = {"arrays_modes_draw_arrays", "arrays_modes_array_element"};
  const char* indexed[] = {"arrays_modes_elements_ubyte", "arrays_modes_elements_ushort", "arrays_modes_elements_uint",
                           "arrays_modes_range_elements", "arrays_modes_multi_draw", "arrays_modes_buffer_objects"};
  const harness::SceneParams smooth{320, 200, 1}, smooth_no_quads{320, 200, 11}, flat{320, 200, 2},
      flat_no_quads{320, 200, 12};
  for (const harness::SceneParams& p : {smooth, smooth_no_quads, flat, flat_no_quads})
    render_test::check_scene("arrays_modes_immediate", p, render_test::aliased());
  for (unsigned seed : {1u, 2u, 11u, 12u})
    for (const char* s : in_order) check_identical(s, "arrays_modes_immediate", harness::SceneParams{320, 200, seed});
  for (unsigned seed : {11u, 12u})
    for (const char* s : indexed) check_identical(s, "arrays_modes_immediate", harness::SceneParams{320, 200, seed});
  // Indexed quads, split as llvmpipe splits them.
  for (const char* s : indexed) render_test::check_scene(s, smooth, render_test::aliased());
}

TEST_CASE("instanced draws render every instance", "[arrays][instanced]") {
  for (unsigned seed : {11u, 12u})
    check_identical("arrays_modes_instanced", "arrays_modes_immediate_lequal", harness::SceneParams{320, 200, seed});
  render_test::check_scene("arrays_modes_instanced", harness::SceneParams{320, 200, 1}, render_test::aliased());
}

TEST_CASE("vertex-array and buffer-object errors agree with Mesa", "[arrays][errors]") {
  harness::Image m, r;
  REQUIRE(harness::render(harness::Side::minigl, "arrays_errors", harness::SceneParams{16, 16, 1}, {}, m));
  REQUIRE(harness::render(harness::Side::mesa, "arrays_errors", harness::SceneParams{16, 16, 1}, {}, r));
  REQUIRE(m.values.size() == r.values.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < m.values.size(); ++i) {
    if (m.values[i] == r.values[i]) continue;
    ++differing;
    std::printf("  value %zu: miniGL %g, Mesa %g\n", i, m.values[i], r.values[i]);
  }
  std::printf("arrays_errors: %zu error codes and values compared, %zu differ\n", m.values.size(), differing);
  CHECK(differing == 0);
}

TEST_CASE("reads past the end of buffers and null arrays read as llvmpipe reads them", "[arrays][robustness]") {
  render_test::check_scene("arrays_out_of_bounds", harness::SceneParams{64, 32, 1}, render_test::exact());
}

TEST_CASE("every array type, size and stride renders what the commands render", "[arrays][types]") {
  // Seed 1: full value ranges (miniGL only: Mesa converts signed colour arrays by c / max,
  // the GL 4.2 rule, where table 2.9 and its own glColor say (2c + 1) / (2^n - 1)).
  // Seed 2: signed colours at values where the two rules agree, also checked against Mesa.
  for (unsigned seed : {1u, 2u}) {
    const harness::SceneParams p{320, 240, seed};
    for (const char* s : {"arrays_types_draw_arrays", "arrays_types_buffer"}) {
      harness::Image a, b;
      REQUIRE(harness::render(harness::Side::minigl, s, p, {}, a));
      REQUIRE(harness::render(harness::Side::minigl, "arrays_types_immediate", p, {}, b));
      std::size_t differing = 0;
      for (std::size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); ++i) differing += a.rgba[i] != b.rgba[i];
      std::printf("%-34s vs arrays_types_immediate in miniGL (seed %u): %zu colour bytes differ\n", s, seed, differing);
      CHECK(a.gl_error == 0);
      CHECK(differing == 0);
      if (seed == 2) render_test::check_scene(s, p, render_test::aliased());
    }
  }
  // Not a pass condition: Mesa's immediate mode itself renders two of these cells
  // differently from its arrays (its vbo module's handling of attribute sizes that change
  // between merged glBegin/glEnd pairs); printed for the record.
  const harness::Agreement imm = harness::render_and_compare("arrays_types_immediate", harness::SceneParams{320, 240, 2}, {});
  std::printf("arrays_types_immediate seed 2 vs Mesa's immediate mode: %s\n", harness::describe(imm).c_str());
  // The residual of seed 1 against Mesa, for docs/ (not a pass condition).
  const harness::Agreement a = harness::render_and_compare("arrays_types_draw_arrays", harness::SceneParams{320, 240, 1}, {});
  std::printf("arrays_types_draw_arrays seed 1 vs Mesa (signed colour rule): %s\n", harness::describe(a).c_str());
}

TEST_CASE("glInterleavedArrays: all 14 formats render what the commands render", "[arrays][interleaved]") {
  check_identical("arrays_interleaved", "arrays_interleaved_immediate", harness::SceneParams{350, 200, 1});
  render_test::check_scene("arrays_interleaved_immediate", harness::SceneParams{350, 200, 1}, render_test::aliased());
}

// Draws longer than a piece of the vertex path, lit, indexed with repeated elements and
// elements past the end of the buffer (tests/scenes/piece_scenes.cpp): each vertex that
// the indexed path transforms and lights once renders as when it is given per use.
// Against Mesa, the glBegin/glEnd and glDrawArrays scenes agree as the other aliased
// scenes do; the elements scene's (0, 0, 0, 0) vertices past the end of the buffer are
// not what llvmpipe's fetch gives (tests/render/expected-differences.txt).
TEST_CASE("long lit array draws render what glBegin/glEnd renders", "[arrays][pieces]") {
  for (unsigned seed : {1u, 2u}) {
    for (const char* s : {"arrays_pieces_elements", "arrays_pieces_draw_arrays"})
      check_identical(s, "arrays_pieces_immediate", harness::SceneParams{250, 120, seed}, false);
    for (const char* s : {"arrays_pieces_immediate", "arrays_pieces_draw_arrays"})
      render_test::check_scene(s, harness::SceneParams{250, 120, seed}, render_test::aliased());
  }
}

// Attributes first given after some vertices of long draws, lit and unlit, merged
// glBegin/glEnd pairs and display lists (tests/scenes/piece_scenes.cpp): the vertex path
// stores an attribute once while it does not vary, and must render exactly what every
// vertex given every attribute renders.
TEST_CASE("attributes first set inside glBegin/glEnd apply from their vertex on", "[arrays][pieces][attributes]") {
  // Seed 2 compiles two of the draws into display lists, which Mesa draws differently
  // from its direct calls (expected-differences.txt, lists-where-mesa-departs): against
  // miniGL's reference only.
  for (unsigned seed : {1u, 2u})
    check_identical("attributes_first_set_late", "attributes_first_set_late_arrays", harness::SceneParams{300, 200, seed}, false);
  for (const char* s : {"attributes_first_set_late", "attributes_first_set_late_arrays"})
    render_test::check_scene(s, harness::SceneParams{300, 200, 1}, render_test::exact());
}

TEST_CASE("quad_strip_twisted", "[arrays]") {
  for (unsigned seed : {1u, 2u, 3u, 4u})
    render_test::check_scene("quad_strip_twisted", harness::SceneParams{200, 200, seed}, render_test::aliased());
}
TEST_CASE("quads_flat_concave_arrays", "[arrays]") {
  render_test::check_scene("quads_flat_concave_arrays", harness::SceneParams{320, 200, 1}, render_test::aliased());
}
