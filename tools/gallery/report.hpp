// The gallery's data model and its HTML pages. gallery.cpp renders the scenes and fills
// in one SceneResult per scene; write_report() turns them into index.html beside the
// images (the summary and one row of thumbnails and figures per scene, differing scenes
// first, filters by verdict and feature area) and one full-size page per scene.
#pragma once

#include "harness.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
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
  double ms_minigl = 0, ms_mesa = 0;  // wall time of each side's render (context, scene, read-back)
  // Entries of tests/render/expected-differences.txt that name this scene: name, text.
  std::vector<std::pair<std::string, std::string>> known_differences;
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

// The entries of an expected-differences file (a name at the start of a line, its text
// indented below; # comments), as name and text; empty if the file cannot be read.
std::vector<std::pair<std::string, std::string>> read_known_differences(const std::filesystem::path& file);

// The feature area a scene belongs to, from its name's prefix ("lit_" -> "lighting").
std::string feature_area(const std::string& scene_name);

}  // namespace mgl::gallery
