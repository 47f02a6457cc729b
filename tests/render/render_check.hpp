// Shared checking for the render tests: render a scene on both sides, print the
// agreement line (visible with ctest -V), check it against an expectation with Catch,
// and on failure write the images and print where they went.
#pragma once

#include "harness.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mgl::render_test {

struct Expectation {
  bool zero_coverage = true;     // no pixel touched by one side only
  double min_exact = 0.0;        // fraction of pixels exactly equal
  double min_within1 = 0.999;    // fraction within +-1 in every channel
  double min_depth_within2 = 0.999;
  // Largest depth difference allowed anywhere, in 24-bit units (0: every depth equal).
  std::uint32_t max_depth_diff = 0xFFFFFFFFu;
  // Whether both images may be the background alone: a scene that draws nothing agrees
  // trivially, so only the scenes meant to draw nothing say so.
  bool may_be_blank = false;
};

// Aliased triangles, colours interpolated: the default.
inline Expectation aliased() { return Expectation{}; }
// Flat colours that convert exactly: every pixel must be equal.
inline Expectation exact() { return Expectation{true, 1.0, 1.0, 0.999}; }
// Lines and points, whose rasterization rule is not yet llvmpipe's exact one.
inline Expectation lines() { return Expectation{false, 0.99, 0.0, 0.0}; }

struct Size {
  int width, height;
};

// The sizes feature scenes are checked at: a square and an odd, non-square one.
inline const std::vector<Size>& feature_sizes() {
  static const std::vector<Size> s = {{256, 256}, {333, 199}};
  return s;
}

// Renders `scene` with `params` on both sides and checks `e`. Returns the agreement;
// `passed` (optional) tells whether every condition held.
harness::Agreement check_scene(const std::string& scene, const harness::SceneParams& params, const Expectation& e,
                               const harness::RenderConfig& config = {}, bool* passed = nullptr);

// The same for images already rendered (miniGL's `m`, Mesa's `r`); `label` names them.
harness::Agreement check_images(const std::string& label, const harness::Image& m, const harness::Image& r,
                                const Expectation& e, bool* passed = nullptr);

// check_scene at every size of feature_sizes() with seed 1.
void check_feature(const std::string& scene, const Expectation& e);

// Running totals over many checks, printed at the end of a test case.
struct Totals {
  std::size_t runs = 0, failed_runs = 0, pixels = 0, covered = 0, coverage_mismatches = 0;
  double exact_pixels = 0, within1_pixels = 0, depth_within2_pixels = 0, depth_pixels = 0;
  int max_channel_diff = 0;
  unsigned max_depth_diff = 0;
  void add(const harness::Agreement& a, bool passed);
  std::string describe() const;
};

}  // namespace mgl::render_test
