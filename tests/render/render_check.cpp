// The render tests' checking helper (see render_check.hpp).
#include "render_check.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>

namespace mgl::render_test {

using harness::Agreement;
using harness::Image;

Agreement check_scene(const std::string& scene, const harness::SceneParams& params, const Expectation& e,
                      const harness::RenderConfig& config, bool* passed) {
  Image m, r;
  const bool rendered_m = harness::render(harness::Side::minigl, scene, params, config, m);
  const bool rendered_r = harness::render(harness::Side::mesa, scene, params, config, r);
  const std::string label = scene + "_" + std::to_string(params.width) + "x" + std::to_string(params.height) + "_s" +
                            std::to_string(params.seed);
  INFO("scene " << label);
  REQUIRE(rendered_m);
  REQUIRE(rendered_r);
  return check_images(label, m, r, e, passed);
}

Agreement check_images(const std::string& label, const Image& m, const Image& r, const Expectation& e, bool* passed) {
  INFO("scene " << label);
  const Agreement a = harness::compare(m, r);

  const bool ok_cov = !e.zero_coverage || a.coverage_mismatches == 0;
  const bool ok_exact = a.exact >= e.min_exact;
  const bool ok_within1 = a.within1 >= e.min_within1;
  const bool ok_depth = !a.has_depth || (a.depth_within2 >= e.min_depth_within2 && a.max_depth_diff <= e.max_depth_diff);
  const bool ok_error = m.gl_error == r.gl_error;
  const bool ok_drawn = e.may_be_blank || a.covered > 0;
  const bool ok = !a.size_mismatch && ok_cov && ok_exact && ok_within1 && ok_depth && ok_error && ok_drawn;
  std::printf("%-34s %s%s\n", label.c_str(), harness::describe(a).c_str(), ok ? "" : "  <-- FAIL");
  if (!ok) {
    const std::string dir = harness::write_failure_images(label, m, r);
    std::printf("  images: %s\n", dir.c_str());
    UNSCOPED_INFO("images in " << dir);
  }
  std::fflush(stdout);
  INFO(harness::describe(a));
  CHECK_FALSE(a.size_mismatch);
  if (!ok_drawn) UNSCOPED_INFO("both images are the background alone: the scene drew nothing");
  CHECK(ok_drawn);
  CHECK(ok_error);
  if (!ok_error) UNSCOPED_INFO("glGetError: miniGL " << m.gl_error << ", Mesa " << r.gl_error);
  if (e.zero_coverage) CHECK(a.coverage_mismatches == 0);
  CHECK(a.exact >= e.min_exact);
  CHECK(a.within1 >= e.min_within1);
  if (a.has_depth) {
    CHECK(a.depth_within2 >= e.min_depth_within2);
    CHECK(a.max_depth_diff <= e.max_depth_diff);
  }
  if (passed) *passed = ok;
  return a;
}

void check_feature(const std::string& scene, const Expectation& e) {
  for (const Size& s : feature_sizes()) check_scene(scene, harness::SceneParams{s.width, s.height, 1}, e);
}

void Totals::add(const Agreement& a, bool passed) {
  ++runs;
  failed_runs += !passed;
  pixels += a.pixels;
  covered += a.covered;
  coverage_mismatches += a.coverage_mismatches;
  exact_pixels += a.exact * static_cast<double>(a.pixels);
  within1_pixels += a.within1 * static_cast<double>(a.pixels);
  if (a.has_depth) {
    depth_pixels += static_cast<double>(a.pixels);
    depth_within2_pixels += a.depth_within2 * static_cast<double>(a.pixels);
  }
  max_channel_diff = std::max(max_channel_diff, a.max_channel_diff);
  max_depth_diff = std::max(max_depth_diff, a.max_depth_diff);
}

std::string Totals::describe() const {
  char buf[320];
  const double n = pixels ? static_cast<double>(pixels) : 1.0;
  std::snprintf(buf, sizeof buf,
                "%zu runs (%zu failed) | %zu px compared, %zu covered | exact %.4f%% | +-1 %.4f%% | max %d | "
                "coverage mismatches %zu | depth<=2 %.4f%% (max %u)",
                runs, failed_runs, pixels, covered, 100.0 * exact_pixels / n, 100.0 * within1_pixels / n,
                max_channel_diff, coverage_mismatches,
                depth_pixels > 0 ? 100.0 * depth_within2_pixels / depth_pixels : 100.0, max_depth_diff);
  return buf;
}

}  // namespace mgl::render_test
