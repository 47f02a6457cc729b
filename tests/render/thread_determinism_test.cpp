// The binned back end must write the same bytes whatever the number of worker threads
// (src/backend): every registered scene is rendered by miniGL with 1, 2 and 8 threads,
// at a size that is a whole number of tiles and at one that is not, and colour and
// depth must be identical byte for byte. The lighting scenes (lit_*) are among
// them, lit_many_spheres with enough triangles for several sets of bins; the test
// requires them, so that they cannot drop out of the registry unnoticed.
#include <catch2/catch.hpp>

#include <minigl/minigl.h>

#include "catch_hooks.hpp"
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

namespace {

// One test case per scene (registered before the session, tests/catch_hooks.hpp), so
// that CTest runs them in parallel instead of one long pole.
void check_scene_threads(const harness::SceneInfo& scene) {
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
      const bool same = image.rgba == reference.rgba && image.depth == reference.depth;
      if (!same) std::printf("%s at %dx%d: %d threads differ from 1\n", scene.name, w, h, n);
      CHECK(same);
    }
  }
}

const mgl_test::BeforeSession register_scenes([] {
  for (const harness::SceneInfo& scene : harness::scene_registry(harness::Side::minigl))
    mgl_test::add_test_case(std::string("threads: ") + scene.name + " renders the same bytes with 1, 2 and 8 threads",
                            "[threads]", [&scene] { check_scene_threads(scene); });
});

}  // namespace

TEST_CASE("the thread determinism cases cover every scene, the lit ones included", "[threads]") {
  const auto& scenes = harness::scene_registry(harness::Side::minigl);
  REQUIRE(scenes.size() > 20);
  std::size_t lit = 0;
  bool many_lit = false;
  for (const harness::SceneInfo& scene : scenes) {
    const std::string_view name = scene.name;
    lit += name.starts_with("lit_");
    many_lit = many_lit || name == "lit_many_spheres";
  }
  std::printf("thread determinism: %zu scenes (%zu lit), one test case each\n", scenes.size(), lit);
  CHECK(lit >= 30);
  CHECK(many_lit);
  // Every scene has its registered case.
  std::size_t cases = 0;
  for (const Catch::TestCase& t : Catch::getRegistryHub().getTestCaseRegistry().getAllTests())
    cases += std::string_view(t.name).starts_with("threads: ");
  CHECK(cases == scenes.size());
}
