// Textured rendering and fog against Mesa (fragment/shade.hpp, texture/sample.hpp):
// each scene of tests/scenes/texture_scenes.cpp rendered by miniGL and by llvmpipe in
// the same run. Filtering rounds in llvmpipe's own ways (8-bit lerps, float lerps, its
// LOD); where miniGL follows them the images agree to the bit.
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <cstdio>

using namespace mgl;

namespace {

void check_seeds(const char* scene, unsigned first, unsigned last, int w, int h, const render_test::Expectation& e) {
  render_test::Totals totals;
  for (unsigned seed = first; seed <= last; ++seed) {
    bool passed = false;
    const harness::Agreement a = render_test::check_scene(scene, harness::SceneParams{w, h, seed}, e, {}, &passed);
    totals.add(a, passed);
  }
  std::printf("%s: %s\n", scene, totals.describe().c_str());
}

}  // namespace

TEST_CASE("texture filters by wrap modes agree with Mesa, every upload format", "[texture]") {
  check_seeds("texture_filter_wrap", 0, 23, 200, 160, render_test::exact());
}

TEST_CASE("mipmapped receding planes agree with Mesa, every minification filter", "[texture]") {
  check_seeds("texture_mipmap_plane", 0, 11, 240, 180, render_test::exact());
}

TEST_CASE("mipmapped tunnels agree with Mesa, every mipmap minification filter", "[texture]") {
  check_seeds("texture_mipmap_tunnel", 0, 7, 200, 150, render_test::exact());
}

TEST_CASE("legacy texture environments agree with Mesa, every base format", "[texture]") {
  check_seeds("texture_env_modes", 0, 3, 180, 150, render_test::exact());
  check_seeds("texture_env_modes", 100, 102, 180, 150, render_test::exact());  // through display lists
}

TEST_CASE("two-unit GL_COMBINE agrees with Mesa", "[texture]") {
  check_seeds("texture_combine", 0, 11, 180, 150, render_test::exact());
  check_seeds("texture_combine", 100, 103, 180, 150, render_test::exact());  // through display lists
}

TEST_CASE("flat-shaded textured quads agree with Mesa, colour read or not", "[texture]") {
  check_seeds("texture_flat_quads", 0, 3, 200, 160, render_test::exact());
}

TEST_CASE("fog modes and coordinate sources agree with Mesa", "[fog]") {
  check_seeds("fog_modes", 0, 5, 200, 200, render_test::exact());
}

TEST_CASE("texture coordinate generation agrees with Mesa, every mode", "[texture]") {
  check_seeds("texture_texgen", 0, 3, 200, 200, render_test::exact());
}

TEST_CASE("1D, 3D, cube-map and depth-compare textures agree with Mesa", "[texture]") {
  check_seeds("texture_targets", 0, 11, 200, 200, render_test::exact());
}

TEST_CASE("the enabled target of highest precedence textures a unit, as in Mesa", "[texture]") {
  check_seeds("texture_enable_precedence", 0, 1, 160, 120, render_test::exact());
}

TEST_CASE("lit textured spheres agree with Mesa, the specular colour single or separate", "[texture]") {
  check_seeds("texture_lit_specular", 0, 3, 200, 120, render_test::exact());
}

TEST_CASE("textures changed between the draws of a frame, and textured lists, agree with Mesa", "[texture]") {
  check_seeds("texture_changes", 0, 3, 160, 120, render_test::exact());
}

TEST_CASE("compressed textures agree with Mesa, S3TC and the generic formats, given and compressed", "[texture]") {
  check_seeds("texture_compressed", 0, 23, 200, 160, render_test::exact());
}

TEST_CASE("FXT1 and ETC2/EAC textures agree with Mesa, given and (FXT1) compressed, mipmapped", "[texture]") {
  check_seeds("texture_fxt1_etc2", 0, 26, 200, 160, render_test::exact());
}
