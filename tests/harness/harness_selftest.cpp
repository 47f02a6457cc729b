// Self-tests of the comparison harness: the arithmetic of compare() on synthetic
// images, the two scene registries agreeing, both renderers producing known output,
// the Mesa side being llvmpipe, and the harness reporting a difference when there is one.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>

using namespace mgl::harness;

namespace {

Image solid(int w, int h, std::uint32_t rgba) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i) std::memcpy(img.rgba.data() + i * 4, &rgba, 4);
  return img;
}

void set_pixel(Image& img, int x, int y, std::uint32_t rgba) {
  std::memcpy(img.rgba.data() + (static_cast<std::size_t>(y) * img.width + x) * 4, &rgba, 4);
}

}  // namespace

TEST_CASE("compare() counts exact, +-1, maximum and coverage differences") {
  const std::uint32_t black = 0xFF000000u;
  Image a = solid(10, 10, black), b = solid(10, 10, black);
  Agreement same = compare(a, b);
  CHECK(same.pixels == 100);
  CHECK(same.exact == 1.0);
  CHECK(same.within1 == 1.0);
  CHECK(same.coverage_mismatches == 0);
  CHECK(same.covered == 0);
  CHECK_FALSE(same.has_depth);

  set_pixel(a, 1, 1, 0xFF000001u);  // red off by one: coverage mismatch, within 1
  set_pixel(a, 2, 2, 0xFF808080u);  // both covered, off by 3 in green
  set_pixel(b, 2, 2, 0xFF807D80u);
  set_pixel(b, 3, 3, 0xFFFFFFFFu);  // only Mesa drew
  const Agreement d = compare(a, b);
  CHECK(d.exact == Approx(0.97));
  CHECK(d.within1 == Approx(0.98));
  CHECK(d.max_channel_diff == 255);
  CHECK(d.coverage_mismatches == 2);
  CHECK(d.covered == 3);

  a.depth.assign(100, 0u);
  b.depth.assign(100, 0u);
  b.depth[5] = 3u << 8;  // 3 units of a 24-bit buffer
  b.depth[6] = 2u << 8;
  b.depth[7] = 0xFFu;    // below one unit
  const Agreement z = compare(a, b);
  CHECK(z.has_depth);
  CHECK(z.depth_within2 == Approx(0.99));
  CHECK(z.max_depth_diff == 3);

  const Agreement sized = compare(a, solid(10, 11, black));
  CHECK(sized.size_mismatch);
  CHECK(sized.pixels == 0);
  INFO(describe(d));
  CHECK(describe(d).find("coverage 2") != std::string::npos);
}

TEST_CASE("both sides register the same scenes in the same order") {
  const auto& m = scene_registry(Side::minigl);
  const auto& r = scene_registry(Side::mesa);
  REQUIRE(m.size() == r.size());
  REQUIRE_FALSE(m.empty());
  std::set<std::string> names;
  for (std::size_t i = 0; i < m.size(); ++i) {
    INFO(m[i].name);
    CHECK(std::string(m[i].name) == r[i].name);
    CHECK(std::string(m[i].description) == r[i].description);
    CHECK(m[i].fn != r[i].fn);
    CHECK(names.insert(m[i].name).second);  // unique
  }
  CHECK(find_scene(Side::minigl, "selftest_clear") != nullptr);
  CHECK(find_scene(Side::mesa, "no such scene") == nullptr);
}

TEST_CASE("both renderers produce the known clear colour and depth") {
  for (Side side : {Side::minigl, Side::mesa}) {
    Image img;
    REQUIRE(render(side, "selftest_clear", SceneParams{7, 5, 1}, RenderConfig{}, img));
    INFO(img.renderer);
    REQUIRE(img.width == 7);
    REQUIRE(img.height == 5);
    REQUIRE(img.rgba.size() == 7u * 5u * 4u);
    REQUIRE(img.depth.size() == 35u);
    CHECK(img.gl_error == 0u);
    for (std::size_t i = 0; i < 35; ++i) {
      CHECK(img.rgba[i * 4 + 0] == 255);
      CHECK(img.rgba[i * 4 + 1] == 128);  // 0.5 * 255 = 127.5 rounds up
      CHECK(img.rgba[i * 4 + 2] == 64);   // 63.75
      CHECK(img.rgba[i * 4 + 3] == 255);
      const std::uint32_t d24 = img.depth[i] >> 8;
      CHECK(d24 >= 0x7FFFFFu);
      CHECK(d24 <= 0x800000u);
    }
  }
}

TEST_CASE("without a depth buffer no depth is read") {
  RenderConfig cfg;
  cfg.depth_bits = 0;
  Image m, r;
  REQUIRE(render(Side::minigl, "selftest_clear", SceneParams{4, 4, 1}, cfg, m));
  REQUIRE(render(Side::mesa, "selftest_clear", SceneParams{4, 4, 1}, cfg, r));
  CHECK(m.depth.empty());
  CHECK(r.depth.empty());
  CHECK_FALSE(compare(m, r).has_depth);
}

TEST_CASE("the Mesa side is llvmpipe and the miniGL side is miniGL") {
  Image m, r;
  REQUIRE(render(Side::minigl, "selftest_clear", SceneParams{2, 2, 1}, RenderConfig{}, m));
  REQUIRE(render(Side::mesa, "selftest_clear", SceneParams{2, 2, 1}, RenderConfig{}, r));
  std::printf("miniGL renderer: %s\nMesa renderer: %s\n", m.renderer.c_str(), r.renderer.c_str());
  CHECK(r.renderer.find("llvmpipe") != std::string::npos);
  CHECK(m.renderer.find("miniGL") != std::string::npos);
}

TEST_CASE("a difference between the sides is reported and written out") {
  Image m, r;
  const Agreement a = render_and_compare("selftest_side_dependent", SceneParams{32, 32, 1}, RenderConfig{}, &m, &r);
  std::printf("selftest_side_dependent: %s\n", describe(a).c_str());
  CHECK(a.pixels == 32u * 32u);
  CHECK(a.coverage_mismatches == 16);  // one 8-pixel column on each side of the square
  CHECK(a.covered == 72);
  const std::string dir = write_failure_images("harness-selftest/side_dependent", m, r);
  std::printf("images in %s\n", dir.c_str());
  for (const char* f : {"minigl.png", "mesa.png", "diff.png", "depth_diff.png", "summary.txt"}) {
    INFO(f);
    CHECK(std::filesystem::exists(std::filesystem::path(dir) / f));
  }
}

TEST_CASE("unknown scenes fail and GL errors are reported") {
  Image img;
  CHECK_FALSE(render(Side::minigl, "no such scene", SceneParams{}, RenderConfig{}, img));
  CHECK(render_and_compare("no such scene", SceneParams{}, RenderConfig{}).size_mismatch);
  for (Side side : {Side::minigl, Side::mesa}) {
    INFO((side == Side::minigl ? "miniGL" : "Mesa"));
    REQUIRE(render(side, "selftest_error", SceneParams{4, 4, 1}, RenderConfig{}, img));
    CHECK(img.gl_error == 0x0500u);  // GL_INVALID_ENUM
  }
}
