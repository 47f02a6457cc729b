// Coverage agreement: thousands of aliased triangles of every awkward kind (sub-pixel,
// slivers, near-degenerate, shared edges, fans, vertices on pixel centres, clipped at
// the window edges) at several window sizes, odd ones included. Triangles are drawn in
// batches of about 100, one batch per scene render with its own seed, so a failure
// names the batch. Every batch must cover exactly the pixels Mesa covers; the "own_"
// batches, one flat colour per triangle, must also agree on which triangle owns each
// pixel, i.e. on every tie of the fill rule.
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <cstdio>

using namespace mgl;
using render_test::Size;

namespace {

const Size kSizes[] = {{61, 47}, {256, 256}, {333, 199}, {512, 512}};
constexpr unsigned kSeedsPerSize = 1;  // each render costs a Mesa context: keep the count modest

struct Batch {
  const char* scene;
  int triangles;  // triangles submitted per render (some are degenerate on purpose)
  bool may_be_blank = false;  // at the smallest size a batch may cover no pixel at all
};

void run_batches(const Batch* batches, std::size_t count, const render_test::Expectation& e, const char* what) {
  render_test::Totals totals;
  std::size_t triangles = 0;
  for (std::size_t b = 0; b < count; ++b) {
    render_test::Totals per_scene;
    for (std::size_t s = 0; s < std::size(kSizes); ++s)
      for (unsigned k = 0; k < kSeedsPerSize; ++k) {
        const unsigned seed = static_cast<unsigned>(1000 * (b + 1) + 10 * s + k);
        bool passed = false;
        render_test::Expectation eb = e;
        eb.may_be_blank = batches[b].may_be_blank;
        const harness::Agreement a =
            render_test::check_scene(batches[b].scene, harness::SceneParams{kSizes[s].width, kSizes[s].height, seed}, eb,
                                     harness::RenderConfig{}, &passed);
        totals.add(a, passed);
        per_scene.add(a, passed);
        triangles += static_cast<std::size_t>(batches[b].triangles);
      }
    std::printf("  %s total: %s\n", batches[b].scene, per_scene.describe().c_str());
  }
  std::printf("%s: %zu triangles in %zu batches\n  %s\n", what, triangles, totals.runs, totals.describe().c_str());
  std::fflush(stdout);
}

}  // namespace

TEST_CASE("coverage: white triangles cover exactly the pixels Mesa covers", "[coverage]") {
  static const Batch batches[] = {
      {"cov_random", 100},    {"cov_tiny", 100},     {"cov_sliver", 100},   {"cov_near_degenerate", 100, true},
      {"cov_grid_mesh", 98},  {"cov_fans", 100},     {"cov_aligned", 100},  {"cov_crossing", 100},
      {"cov_ndc_random", 100},
  };
  run_batches(batches, std::size(batches), render_test::exact(), "coverage");
}

TEST_CASE("coverage: every pixel on a shared edge goes to the triangle Mesa gives it", "[coverage]") {
  static const Batch batches[] = {
      {"own_grid_mesh", 98}, {"own_aligned_mesh", 100}, {"own_snapped_mesh", 98}, {"own_fans", 100},
      {"own_many", 30000}};
  run_batches(batches, std::size(batches), render_test::exact(), "ownership");
}
