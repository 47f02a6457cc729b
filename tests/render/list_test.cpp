// Display lists (GL 1.5 § 5.4): every list scene of tests/scenes/list_scenes.cpp drawn
// through lists by miniGL must agree with the same lists drawn by Mesa in the same run,
// and its direct calls with Mesa's direct calls. Mesa's lists are not its direct calls
// everywhere: it draws every list through an index buffer, which splits quads along the
// other diagonal (docs/architecture.md, display lists). So each scene states whether
// Mesa's lists render bit-identical to Mesa's direct calls; the test checks that claim on
// Mesa, and where it holds requires the same of miniGL.
#include <catch2/catch.hpp>

#include "harness.hpp"
#include "render_check.hpp"

#include <cstdio>
#include <string>

using namespace mgl;

namespace {

enum class MesaLists {
  as_direct,  // Mesa's lists render its direct calls' bytes; miniGL's must too
  differ,     // Mesa's lists render other bytes than its direct calls (quads split otherwise)
  depart,     // Mesa's lists depart from § 5.4 (expected-differences.txt): miniGL's lists
              // render its direct calls' bytes, which are compared with Mesa's
};

bool identical(const harness::Image& a, const harness::Image& b) {
  return a.gl_error == b.gl_error && a.rgba == b.rgba && a.depth == b.depth;
}

// Seed bit 0: through lists; bit 1: GL_COMPILE_AND_EXECUTE definitions; `case_bits`
// (shifted past those two) choose a part of the scene.
void check_list_scene(const char* scene, MesaLists mesa, const render_test::Expectation& e = render_test::aliased(),
                      unsigned case_bits = 0, bool compile_and_execute = true) {
  for (const render_test::Size s : render_test::feature_sizes()) {
    for (unsigned execute : {0u, 2u}) {
      if (execute && !compile_and_execute) continue;
      const unsigned seed = (case_bits << 2) | execute;
      harness::Image mesa_direct, mesa_listed, direct, listed;
      REQUIRE(harness::render(harness::Side::mesa, scene, {s.width, s.height, seed}, {}, mesa_direct));
      REQUIRE(harness::render(harness::Side::mesa, scene, {s.width, s.height, seed | 1u}, {}, mesa_listed));
      REQUIRE(harness::render(harness::Side::minigl, scene, {s.width, s.height, seed}, {}, direct));
      REQUIRE(harness::render(harness::Side::minigl, scene, {s.width, s.height, seed | 1u}, {}, listed));
      const char* how = execute ? "GL_COMPILE_AND_EXECUTE" : "GL_COMPILE";
      std::printf("%s %dx%d seed %u %s: Mesa list vs Mesa direct %s\n", scene, s.width, s.height, seed, how,
                  harness::describe(harness::compare(mesa_listed, mesa_direct)).c_str());
      std::printf("%s %dx%d seed %u %s: list vs direct (miniGL) %s\n", scene, s.width, s.height, seed, how,
                  harness::describe(harness::compare(listed, direct)).c_str());
      INFO(scene << " " << s.width << "x" << s.height << " seed " << seed);
      const bool mesa_same = identical(mesa_listed, mesa_direct);
      if (mesa == MesaLists::as_direct) CHECK(mesa_same);
      if (mesa == MesaLists::differ) CHECK_FALSE(mesa_same);
      if (mesa != MesaLists::differ) {
        CHECK(listed.gl_error == direct.gl_error);
        CHECK(listed.rgba == direct.rgba);
        CHECK(listed.depth == direct.depth);
      }
      const std::string label = std::string(scene) + "_" + std::to_string(s.width) + "x" + std::to_string(s.height) + "_s";
      render_test::check_images(label + std::to_string(seed), direct, mesa_direct, e);
      if (mesa != MesaLists::depart) render_test::check_images(label + std::to_string(seed | 1u), listed, mesa_listed, e);
    }
  }
}

// Every pixel and depth equal.
render_test::Expectation bit_identical() { return render_test::Expectation{true, 1.0, 1.0, 1.0, 0}; }

}  // namespace

TEST_CASE("lists_primitives", "[lists]") { check_list_scene("lists_primitives", MesaLists::as_direct); }
TEST_CASE("lists_inherit", "[lists]") { check_list_scene("lists_inherit", MesaLists::as_direct); }
TEST_CASE("lists_attrib", "[lists]") { check_list_scene("lists_attrib", MesaLists::as_direct); }
// The colour-sum quad (list 303) splits along q1-q3 in Mesa's list: depth differs.
TEST_CASE("lists_lighting", "[lists]") { check_list_scene("lists_lighting", MesaLists::differ); }
TEST_CASE("lists_long", "[lists]") { check_list_scene("lists_long", MesaLists::as_direct); }
TEST_CASE("lists_arrays", "[lists]") { check_list_scene("lists_arrays", MesaLists::as_direct); }
TEST_CASE("lists_mesa_departs", "[lists]") { check_list_scene("lists_mesa_departs", MesaLists::depart); }
// How Mesa's lists split four-sided primitives, one case at a time (the scene's comment):
// GL_QUADS from glBegin/glEnd or glDrawArrays, and glRect, split otherwise in Mesa's
// lists; quad strips, polygons, glDrawElements(GL_QUADS), flat quads and quads replayed
// as immediate-mode calls do not. Under GL_COMPILE_AND_EXECUTE the definition executes
// where the list is not called, so only GL_COMPILE is drawn.
TEST_CASE("lists_split", "[lists]") {
  const MesaLists mesa[9] = {MesaLists::differ,    MesaLists::as_direct, MesaLists::as_direct,
                             MesaLists::differ,    MesaLists::as_direct, MesaLists::differ,
                             MesaLists::as_direct, MesaLists::differ,    MesaLists::differ};
  // Every case bit-identical, directly and listed: cases 8 and 9 take a colour first
  // given after vertices, before which Mesa's fragment program reads the current colour
  // as a constant (VertexBatch::color_varies; 0.2-0.5 % of the pixels 1 apart when
  // miniGL interpolated it).
  for (unsigned k = 1; k <= 9; ++k) check_list_scene("lists_split", mesa[k - 1], bit_identical(), k, false);
}
