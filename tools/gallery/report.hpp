// The gallery's data model and its HTML page. gallery.cpp renders the scenes and fills
// in one SceneResult per scene; write_report() turns them into index.html beside the
// images, with a summary table on top and one section per scene.
#pragma once

#include "harness.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mgl::gallery {

struct SceneResult {
  std::string name;
  std::string description;
  bool rendered = false;          // both sides produced an image
  std::string problem;            // why not, or another fault worth showing (empty if none)
  harness::Agreement agreement;
  std::uint32_t background = 0;   // RGBA8 in memory order, used for coverage
  unsigned gl_error_minigl = 0, gl_error_mesa = 0;
  // Image paths relative to the report directory; depth_diff is empty without depth.
  std::string minigl_png, mesa_png, diff_png, depth_diff_png;
};

struct ReportInfo {
  int width = 0, height = 0;
  std::string renderer_minigl, renderer_mesa;
};

// Writes <dir>/index.html; returns false if the file cannot be written.
bool write_report(const std::filesystem::path& dir, const ReportInfo& info, const std::vector<SceneResult>& scenes);

// The verdict shown for a scene: "exact" (colour equal everywhere), "within +-1", then
// for either of those with some depth off by more than 2 units "depth differs", and
// "differs" (colour beyond +-1, coverage or the GL error) or "not rendered".
std::string verdict(const SceneResult& r);

}  // namespace mgl::gallery
