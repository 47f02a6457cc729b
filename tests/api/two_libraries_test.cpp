// One process, two GL implementations: miniGL (static) and Mesa's libOSMesa linked into
// the same binary, the same scenes drawn through both, their images compared pixel for
// pixel. Each library keeps its own current context, so both may be current at once on
// one thread and their calls interleave freely.
//
// This file sees no GL header: it drives each side through api_log.hpp.
#include "api_log.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <vector>

namespace {

namespace minigl = mgl::apitest::minigl;
namespace mesa = mgl::apitest::mesa;

// Pixels that differ from the first one: a scene that drew nothing has none.
std::size_t drawn_pixels(const std::vector<std::uint8_t>& rgba) {
  std::size_t n = 0;
  for (std::size_t i = 4; i < rgba.size(); i += 4)
    if (rgba[i] != rgba[0] || rgba[i + 1] != rgba[1] || rgba[i + 2] != rgba[2] || rgba[i + 3] != rgba[3]) ++n;
  return n;
}

std::size_t differing_pixels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
    if (a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2] || a[i + 3] != b[i + 3]) ++n;
  return n;
}

TEST_CASE("two libraries: the same scenes through miniGL and Mesa", "[two-libraries]") {
  REQUIRE(minigl::scene_count() == mesa::scene_count());
  for (int k = 0; k < minigl::scene_count(); ++k)
    for (auto [w, h] : {std::pair{64, 48}, std::pair{37, 53}}) {
      CAPTURE(k, w, h);
      std::vector<std::uint8_t> a(static_cast<std::size_t>(w) * h * 4, 0), b = a;
      void* ca = minigl::open_context(w, h, a.data());
      REQUIRE(ca);
      minigl::draw_scene(k, w, h);
      CHECK(minigl::gl_error() == 0);
      minigl::close_context(ca);
      void* cb = mesa::open_context(w, h, b.data());
      REQUIRE(cb);
      mesa::draw_scene(k, w, h);
      CHECK(mesa::gl_error() == 0);
      mesa::close_context(cb);
      const std::size_t drawn_a = drawn_pixels(a), drawn_b = drawn_pixels(b), diff = differing_pixels(a, b);
      std::printf("[two libraries] scene %d at %dx%d: %zu pixels drawn by miniGL, %zu by Mesa, %zu differ\n", k, w, h,
                  drawn_a, drawn_b, diff);
      CHECK(drawn_a > static_cast<std::size_t>(w * h / 10));
      CHECK(drawn_b > static_cast<std::size_t>(w * h / 10));
      CHECK(diff == 0);
    }
}

TEST_CASE("two libraries: both current at once, calls interleaved", "[two-libraries]") {
  const int w = 40, h = 30;
  std::vector<std::uint8_t> a(w * h * 4, 0), b = a;
  void* ca = minigl::open_context(w, h, a.data());
  void* cb = mesa::open_context(w, h, b.data());
  REQUIRE(ca);
  REQUIRE(cb);
  // Frame by frame, alternating the libraries; neither disturbs the other's context.
  for (int frame = 0; frame < 2 * minigl::scene_count(); ++frame) {
    const int k = frame % minigl::scene_count();
    CAPTURE(frame, k);
    mesa::draw_scene(k, w, h);
    minigl::draw_scene(k, w, h);
    CHECK(minigl::gl_error() == 0);
    CHECK(mesa::gl_error() == 0);
    CHECK(drawn_pixels(a) > 0);
    CHECK(differing_pixels(a, b) == 0);
  }
  // Rebinding one library's context leaves the other's alone.
  std::vector<std::uint8_t> a2(w * h * 4, 0);
  minigl::make_current(ca, w, h, a2.data());
  mesa::draw_scene(0, w, h);
  minigl::draw_scene(0, w, h);
  CHECK(differing_pixels(a2, b) == 0);
  minigl::close_context(ca);
  mesa::close_context(cb);
}

}  // namespace
