// The specialized pixel walks (src/raster/span.hpp) must write the same bytes as the
// general walk: every registered scene is rendered by miniGL through the general walk,
// the SSE2 walks and, where the CPU has AVX2 and FMA, the AVX2 walks, at a size that is
// a whole number of spans and one that is not, and colour and depth must be identical.
#include <catch2/catch.hpp>

#include "catch_hooks.hpp"
#include "harness.hpp"
#include "raster/row_spans.hpp"
#include "raster/span.hpp"

#include <GL/gl.h>
#include <minigl/minigl.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

using namespace mgl;

namespace {

struct ForcePath {
  explicit ForcePath(raster::RasterPath p) { raster::set_raster_path(p); }
  ~ForcePath() { raster::set_raster_path(raster::RasterPath::automatic); }
};

}  // namespace

namespace {

// One test case per scene (registered before the session, tests/catch_hooks.hpp), so
// that CTest runs them in parallel instead of one long pole.
void check_scene_paths(const harness::SceneInfo& scene) {
  std::vector<raster::RasterPath> paths{raster::RasterPath::sse2};
  if (raster::cpu_has_avx2()) paths.push_back(raster::RasterPath::avx2);
  // At 256x256 no edge is long enough for the walks' 64-bit edge test (BoxEdges::wide
  // in span_kernel.inl: an edge crossing a tile's box with values beyond 32 bits); the
  // triangles of triangle_box_sizes that reach outside the viewport need it at 1280x720.
  std::vector<std::pair<int, int>> sizes{{256, 256}, {163, 97}};
  if (std::string_view(scene.name) == "triangle_box_sizes") sizes.emplace_back(1280, 720);
  for (const auto& [w, h] : sizes) {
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
      const bool same = image.rgba == reference.rgba && image.depth == reference.depth;
      if (!same)
        std::printf("%s at %dx%d: the %s walks differ from the general walk\n", scene.name, w, h,
                    path == raster::RasterPath::avx2 ? "AVX2" : "SSE2");
      CHECK(same);
    }
  }
}

const mgl_test::BeforeSession register_scenes([] {
  for (const harness::SceneInfo& scene : harness::scene_registry(harness::Side::minigl))
    mgl_test::add_test_case(std::string("raster paths: ") + scene.name +
                                " renders the same bytes through the general and the specialized walks",
                            "[raster]", [&scene] { check_scene_paths(scene); });
});

}  // namespace

TEST_CASE("the raster path cases cover every scene", "[raster]") {
  const auto& scenes = harness::scene_registry(harness::Side::minigl);
  REQUIRE(scenes.size() > 20);
  std::size_t cases = 0;
  for (const Catch::TestCase& t : Catch::getRegistryHub().getTestCaseRegistry().getAllTests())
    cases += std::string_view(t.name).starts_with("raster paths: ");
  std::printf("raster paths: %zu scenes, one test case each (%s)\n", scenes.size(),
              raster::cpu_has_avx2() ? "SSE2 and AVX2" : "SSE2 only");
  CHECK(cases == scenes.size());
}

namespace {

// A scene drawn by miniGL into a context of `depth_bits` (16 or 32: OSMesa, hence the
// harness, gives 16 or 24), read back as colour and depth.
harness::Image render_with_depth(const harness::SceneInfo& scene, int w, int h, int depth_bits) {
  MGLconfig cfg;
  mglDefaultConfig(&cfg);
  cfg.depth_bits = depth_bits;
  cfg.stencil_bits = 0;
  MGLcontext* c = mglCreateContext(&cfg);
  REQUIRE(c);
  REQUIRE(mglMakeCurrent(c, nullptr, w, h) == 1);
  harness::SceneParams params;
  params.width = w;
  params.height = h;
  scene.fn(params);
  glFinish();
  harness::Image out;
  out.rgba.assign(std::size_t(w) * std::size_t(h) * 4, 0);
  out.depth.assign(std::size_t(w) * std::size_t(h), 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, out.depth.data());
  GLint bits = 0;
  glGetIntegerv(GL_DEPTH_BITS, &bits);
  out.depth_bits = bits;
  CHECK(glGetError() == GL_NO_ERROR);
  mglMakeCurrent(nullptr, nullptr, 0, 0);
  mglDestroyContext(c);
  return out;
}

}  // namespace

// The span walks convert depth to 16-, 24- and 32-bit buffers (a dynamic parameter);
// the 24-bit case is every other test's, these are the other two.
TEST_CASE("depth formats: 16- and 32-bit depth buffers get the same bytes through every walk", "[raster]") {
  std::vector<raster::RasterPath> paths{raster::RasterPath::sse2};
  if (raster::cpu_has_avx2()) paths.push_back(raster::RasterPath::avx2);
  std::size_t compared = 0;
  for (const char* name : {"depth_funcs", "depth_range", "depth_mask", "depth_interpenetrating", "random_smooth_depth",
                           "perspective_mesh", "perspective_tunnel", "perspective_cube_noculling"}) {
    const harness::SceneInfo* scene = harness::find_scene(harness::Side::minigl, name);
    REQUIRE(scene);
    for (const int bits : {16, 32})
      for (const auto& [w, h] : {std::pair{256, 256}, std::pair{163, 97}}) {
        harness::Image reference;
        {
          const ForcePath general(raster::RasterPath::general);
          reference = render_with_depth(*scene, w, h, bits);
        }
        REQUIRE(reference.depth_bits == bits);
        for (const raster::RasterPath path : paths) {
          const ForcePath force(path);
          const harness::Image image = render_with_depth(*scene, w, h, bits);
          const bool same = image.rgba == reference.rgba && image.depth == reference.depth;
          if (!same)
            std::printf("%s at %dx%d, %d-bit depth: the %s walks differ from the general walk\n", name, w, h, bits,
                        path == raster::RasterPath::avx2 ? "AVX2" : "SSE2");
          CHECK(same);
          ++compared;
        }
      }
  }
  std::printf("raster paths, 16- and 32-bit depth: %zu renders compared\n", compared);
}

// The walk of thin primitives draws only the columns raster::RowSpans gives for each row
// and trusts them: they must be exactly the pixels inside every edge, and within the
// rectangle asked for. Random edges, including vertical ones (dx = 0), whose half-plane
// intersections are empty, bounded or not.
TEST_CASE("row spans are exactly the covered columns of each row", "[raster]") {
  std::uint64_t state = 12345;
  const auto next = [&state](int range) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<int>((state >> 33) % static_cast<std::uint64_t>(range));
  };
  std::size_t rows = 0, wrong = 0;
  for (int t = 0; t < 20000; ++t) {
    raster::EdgePrimitive prim;
    prim.edge_count = 4;
    for (raster::EdgeFunction& e : prim.edge) {
      e.dx = next(8) == 0 ? 0 : next(2001) - 1000;
      e.dy = next(2001) - 1000;
      e.c = next(200001) - 100000;
    }
    const int x0 = next(20) - 5, x1 = x0 + next(30), y0 = next(10) - 5, y1 = y0 + 20;
    raster::RowSpans<4> spans(prim, y0);
    for (int y = y0; y < y1; ++y, spans.next()) {
      int lo, hi;
      spans.span(x0, x1, lo, hi);
      ++rows;
      bool ok = lo >= hi || (lo >= x0 && hi <= x1);
      for (int x = x0; x < x1; ++x) {
        bool inside = true;
        for (const raster::EdgeFunction& e : prim.edge) inside = inside && e.c + e.dx * x + e.dy * y >= 0;
        ok = ok && inside == (x >= lo && x < hi);
      }
      if (!ok) ++wrong;
    }
  }
  std::printf("row spans: %zu rows of random four-edge primitives, %zu wrong\n", rows, wrong);
  CHECK(wrong == 0);
}
