// Display lists (GL 1.5 § 5.4): every list scene of tests/scenes/list_scenes.cpp drawn
// through lists must be bit-identical, colour and depth, to the same calls made
// directly in miniGL, and must agree with Mesa.
#include <catch2/catch.hpp>

#include "harness.hpp"
#include "render_check.hpp"

#include <cstdio>

using namespace mgl;

namespace {

// `mesa_lists` false: Mesa is compared on the direct calls only (its compiled lists
// depart from the specification there; see the scene).
void check_list_scene(const char* scene, bool mesa_lists = true) {
  for (const render_test::Size s : render_test::feature_sizes()) {
    // Seed bit 0: through lists; bit 1: GL_COMPILE_AND_EXECUTE definitions.
    for (unsigned execute : {0u, 2u}) {
      harness::Image direct, listed;
      REQUIRE(harness::render(harness::Side::minigl, scene, {s.width, s.height, execute}, {}, direct));
      REQUIRE(harness::render(harness::Side::minigl, scene, {s.width, s.height, execute | 1u}, {}, listed));
      const harness::Agreement a = harness::compare(listed, direct);
      std::printf("%s %dx%d %s: list vs direct (miniGL) %s\n", scene, s.width, s.height,
                  execute ? "GL_COMPILE_AND_EXECUTE" : "GL_COMPILE", harness::describe(a).c_str());
      CHECK(listed.gl_error == direct.gl_error);
      CHECK(listed.rgba == direct.rgba);
      CHECK(listed.depth == direct.depth);
      render_test::check_scene(scene, {s.width, s.height, execute | (mesa_lists ? 1u : 0u)}, render_test::aliased());
    }
  }
}

}  // namespace

TEST_CASE("lists_primitives", "[lists]") { check_list_scene("lists_primitives"); }
TEST_CASE("lists_inherit", "[lists]") { check_list_scene("lists_inherit"); }
TEST_CASE("lists_attrib", "[lists]") { check_list_scene("lists_attrib"); }
TEST_CASE("lists_lighting", "[lists]") { check_list_scene("lists_lighting"); }
TEST_CASE("lists_long", "[lists]") { check_list_scene("lists_long"); }
TEST_CASE("lists_arrays", "[lists]") { check_list_scene("lists_arrays"); }
TEST_CASE("lists_mesa_departs", "[lists]") {
  check_list_scene("lists_mesa_departs", false);
  // The figure of expected-differences.txt (lists-where-mesa-departs): Mesa's lists against
  // Mesa's direct calls. Printed, not asserted: it is Mesa's departure, not miniGL's.
  harness::Image direct, listed;
  REQUIRE(harness::render(harness::Side::mesa, "lists_mesa_departs", {256, 256, 0}, {}, direct));
  REQUIRE(harness::render(harness::Side::mesa, "lists_mesa_departs", {256, 256, 1}, {}, listed));
  std::printf("lists_mesa_departs 256x256: Mesa list vs Mesa direct %s\n",
              harness::describe(harness::compare(listed, direct)).c_str());
}
