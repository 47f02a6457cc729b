// The binned back end must write the same bytes whatever the number of worker threads
// (src/backend): every registered scene is rendered by miniGL with 1, 2 and 8 threads,
// at a size that is a whole number of tiles and at one that is not, and colour and
// depth must be identical byte for byte. The lighting scenes (lit_*, issue #6) are among
// them, lit_many_spheres with enough triangles for several sets of bins; the test
// requires them, so that they cannot drop out of the registry unnoticed.
#include <catch2/catch.hpp>

#include <minigl/minigl.h>

#include "harness.hpp"

#include <cstdio>
#include <string>
#include <string_view>

using namespace mgl;

namespace {

// The context API's default applies to the contexts the harness creates afterwards.
struct DefaultThreads {
  explicit DefaultThreads(int n) { mglSetThreads(nullptr, n); }
  ~DefaultThreads() { mglSetThreads(nullptr, 0); }
};

}  // namespace

TEST_CASE("the default thread count reaches new contexts", "[threads]") {
  for (const int n : {1, 2, 8}) {
    const DefaultThreads threads(n);
    MGLcontext* ctx = mglCreateContext(nullptr);
    REQUIRE(ctx);
    int value = 0;
    CHECK(mglGetContextInfo(ctx, MGL_THREADS, &value) == 1);
    CHECK(value == n);
    CHECK(mglSetThreads(ctx, 3) == 1);
    CHECK(mglGetContextInfo(ctx, MGL_THREADS, &value) == 1);
    CHECK(value == 3);
    CHECK(mglSetThreads(ctx, -1) == 0);
    mglDestroyContext(ctx);
  }
}

TEST_CASE("every scene renders the same bytes with 1, 2 and 8 threads", "[threads]") {
  const auto& scenes = harness::scene_registry(harness::Side::minigl);
  REQUIRE(scenes.size() > 20);
  std::size_t compared = 0, differing = 0, lit = 0;
  bool many_lit = false;
  for (const harness::SceneInfo& scene : scenes) {
    const std::string_view name = scene.name;
    lit += name.starts_with("lit_");
    many_lit = many_lit || name == "lit_many_spheres";
    for (const auto& [w, h] : {std::pair{256, 256}, std::pair{161, 97}}) {
      harness::SceneParams params;
      params.width = w;
      params.height = h;
      harness::Image reference;
      {
        const DefaultThreads threads(1);
        REQUIRE(harness::render_scene(harness::Side::minigl, scene.fn, params, harness::RenderConfig{}, reference));
      }
      for (const int n : {2, 8}) {
        const DefaultThreads threads(n);
        harness::Image image;
        REQUIRE(harness::render_scene(harness::Side::minigl, scene.fn, params, harness::RenderConfig{}, image));
        ++compared;
        const bool same = image.rgba == reference.rgba && image.depth == reference.depth;
        if (!same) {
          ++differing;
          std::printf("%s at %dx%d: %d threads differ from 1\n", scene.name, w, h, n);
        }
      }
    }
  }
  std::printf("thread determinism: %zu scenes (%zu lit), %zu renderings compared with 1 thread, %zu differ\n",
              scenes.size(), lit, compared, differing);
  CHECK(differing == 0);
  CHECK(lit >= 30);
  CHECK(many_lit);
}
