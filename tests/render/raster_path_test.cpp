// The specialized pixel walks (src/raster/span.hpp) must write the same bytes as the
// general walk: every registered scene is rendered by miniGL through the general walk,
// the SSE2 walks and, where the CPU has AVX2 and FMA, the AVX2 walks, at a size that is
// a whole number of spans and one that is not, and colour and depth must be identical.
#include <catch2/catch.hpp>

#include "harness.hpp"
#include "raster/span.hpp"

#include <cstdio>
#include <utility>

using namespace mgl;

namespace {

struct ForcePath {
  explicit ForcePath(raster::RasterPath p) { raster::set_raster_path(p); }
  ~ForcePath() { raster::set_raster_path(raster::RasterPath::automatic); }
};

}  // namespace

TEST_CASE("every scene renders the same bytes through the general and the specialized walks", "[raster]") {
  const auto& scenes = harness::scene_registry(harness::Side::minigl);
  REQUIRE(scenes.size() > 20);
  std::vector<raster::RasterPath> paths{raster::RasterPath::sse2};
  if (raster::cpu_has_avx2()) paths.push_back(raster::RasterPath::avx2);
  std::size_t compared = 0, differing = 0;
  for (const harness::SceneInfo& scene : scenes) {
    for (const auto& [w, h] : {std::pair{256, 256}, std::pair{163, 97}}) {
      harness::SceneParams params;
      params.width = w;
      params.height = h;
      harness::Image reference;
      {
        const ForcePath general(raster::RasterPath::general);
        REQUIRE(harness::render_scene(harness::Side::minigl, scene.fn, params, harness::RenderConfig{}, reference));
      }
      for (const raster::RasterPath path : paths) {
        const ForcePath force(path);
        harness::Image image;
        REQUIRE(harness::render_scene(harness::Side::minigl, scene.fn, params, harness::RenderConfig{}, image));
        ++compared;
        if (image.rgba != reference.rgba || image.depth != reference.depth) {
          ++differing;
          std::printf("%s at %dx%d: the %s walks differ from the general walk\n", scene.name, w, h,
                      path == raster::RasterPath::avx2 ? "AVX2" : "SSE2");
        }
      }
    }
  }
  std::printf("raster paths: %zu scenes, %zu renderings compared with the general walk (%s), %zu differ\n",
              scenes.size(), compared, raster::cpu_has_avx2() ? "SSE2 and AVX2" : "SSE2 only", differing);
  CHECK(differing == 0);
}
