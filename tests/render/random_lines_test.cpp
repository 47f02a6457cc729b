// Line and point agreement with llvmpipe: thousands of aliased 1-pixel lines
// (horizontal, vertical, 45-degree, sub-pixel, ends on pixel centres and corners) at
// several window sizes, odd ones included, each line in its own colour. Every pixel must
// be the same on both sides: the same coverage (llvmpipe's diamond-exit quads) and the
// same line on top where lines cross. Wide and stippled lines and sized points likewise.
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <cstdio>

using namespace mgl;
using render_test::Size;

namespace {

const Size kSizes[] = {{61, 47}, {256, 256}, {333, 199}, {512, 512}};

std::size_t run(const char* scene, int per_render, const render_test::Expectation& e) {
  render_test::Totals totals;
  std::size_t primitives = 0;
  for (std::size_t s = 0; s < std::size(kSizes); ++s) {
    bool passed = false;
    const harness::Agreement a = render_test::check_scene(
        scene, harness::SceneParams{kSizes[s].width, kSizes[s].height, static_cast<unsigned>(7 + 31 * s)}, e,
        harness::RenderConfig{}, &passed);
    totals.add(a, passed);
    primitives += static_cast<std::size_t>(per_render);
  }
  std::printf("  %s total: %s\n", scene, totals.describe().c_str());
  std::fflush(stdout);
  return primitives;
}

}  // namespace

TEST_CASE("lines: 5,000 aliased lines agree with llvmpipe pixel for pixel", "[lines][coverage]") {
  std::size_t lines = 0;
  for (const char* scene : {"lines_random", "lines_horizontal", "lines_vertical", "lines_subpixel", "lines_mixed"})
    lines += run(scene, 250, render_test::exact());
  std::printf("lines: %zu aliased lines compared\n", lines);
  CHECK(lines >= 2000);
}

// Exactly 45-degree lines sit on the x-major / y-major boundary, where one float ulp in
// a window coordinate changes the quad llvmpipe builds; a line cut at the viewport gets
// its new end from Mesa's clipper arithmetic (tnl/clip.hpp), ulp for ulp.
TEST_CASE("lines: 1,000 lines at exactly 45 degrees agree with llvmpipe", "[lines]") {
  run("lines_diagonal", 250, render_test::exact());
}

// Arbitrary float ends at 512x512, 30 % shorter than 3 pixels, 10 % at 45 degrees (and
// at an odd size): before line and point snapping rounded halves away from zero as
// llvmpipe's does, 6 pixels of 2,000 lines differed here.
TEST_CASE("lines: 2,000 lines with arbitrary float ends agree with llvmpipe", "[lines][coverage]") {
  for (const Size size : {Size{512, 512}, Size{333, 199}})
    render_test::check_scene("lines_float_ends", harness::SceneParams{size.width, size.height, 12}, render_test::exact());
  render_test::check_scene("lines_edge_ties", harness::SceneParams{512, 512, 1}, render_test::exact());
}

TEST_CASE("lines: wide and stippled line strips agree with llvmpipe", "[lines]") {
  run("lines_wide_stippled", 24, render_test::exact());
}

TEST_CASE("points: sized points agree with llvmpipe", "[points]") { run("points_sized", 150, render_test::exact()); }
