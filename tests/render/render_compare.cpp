// render_compare: renders registered scenes through miniGL and Mesa and prints their
// agreement, for investigating a failing test by hand.
//
//   render_compare --list
//   render_compare [--size WxH] [--seed N] [--depth-bits N] [--stencil-bits N] [--accum-bits N]
//                  [--batches FIRST END] [--images] [--pixels N] scene...
//
// --images writes minigl.png, mesa.png and diff.png under the test-output directory;
// --pixels N prints the first N differing pixels (colour or depth) with both values;
// --batches draws only batches FIRST to END - 1 of a random-state scene.
#include "harness.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace mgl::harness;

namespace {

void print_differences(const Image& m, const Image& r, int limit) {
  int shown = 0;
  const bool depth = m.depth.size() == r.depth.size() && !m.depth.empty();
  for (int y = 0; y < m.height && shown < limit; ++y)
    for (int x = 0; x < m.width && shown < limit; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * m.width + x;
      const bool color_differs = std::memcmp(m.rgba.data() + i * 4, r.rgba.data() + i * 4, 4) != 0;
      const long long dm = depth ? static_cast<long long>(m.depth[i] >> 8) : 0;
      const long long dr = depth ? static_cast<long long>(r.depth[i] >> 8) : 0;
      if (!color_differs && dm == dr) continue;
      const std::uint8_t* a = m.rgba.data() + i * 4;
      const std::uint8_t* b = r.rgba.data() + i * 4;
      std::printf("  (%d, %d) miniGL %3d %3d %3d %3d  Mesa %3d %3d %3d %3d", x, y, a[0], a[1], a[2], a[3], b[0], b[1],
                  b[2], b[3]);
      if (depth) std::printf("  depth24 miniGL %lld Mesa %lld (%+lld)", dm, dr, dm - dr);
      std::printf("\n");
      ++shown;
    }
}

}  // namespace

int main(int argc, char** argv) {
  SceneParams params;
  RenderConfig config;
  bool images = false;
  int pixels = 0;
  std::vector<std::string> scenes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") {
      for (const SceneInfo& s : scene_registry(Side::minigl)) std::printf("%-32s %s\n", s.name, s.description);
      return 0;
    }
    if (a == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &params.width, &params.height) != 2) return 2;
    } else if (a == "--seed" && i + 1 < argc) {
      params.seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    } else if (a == "--depth-bits" && i + 1 < argc) {
      config.depth_bits = std::atoi(argv[++i]);
    } else if (a == "--stencil-bits" && i + 1 < argc) {
      config.stencil_bits = std::atoi(argv[++i]);
    } else if (a == "--batches" && i + 2 < argc) {
      params.first_batch = std::atoi(argv[++i]);
      params.end_batch = std::atoi(argv[++i]);
    } else if (a == "--accum-bits" && i + 1 < argc) {
      config.accum_bits = std::atoi(argv[++i]);
    } else if (a == "--images") {
      images = true;
    } else if (a == "--pixels" && i + 1 < argc) {
      pixels = std::atoi(argv[++i]);
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "usage: %s --list | [--size WxH] [--seed N] [--depth-bits N] [--stencil-bits N] [--accum-bits N] [--batches FIRST END] [--images] [--pixels N] scene...\n",
                   argv[0]);
      return 2;
    } else {
      scenes.push_back(a);
    }
  }
  if (scenes.empty())
    for (const SceneInfo& s : scene_registry(Side::minigl)) scenes.emplace_back(s.name);
  int status = 0;
  for (const std::string& name : scenes) {
    Image m, r;
    const Agreement a = render_and_compare(name, params, config, &m, &r);
    std::printf("%-32s %s\n", name.c_str(), describe(a).c_str());
    if (a.size_mismatch) {
      status = 1;
      continue;
    }
    if (m.depth_bits != r.depth_bits || m.stencil_bits != r.stencil_bits)
      std::printf("  depth/stencil bits: miniGL %d/%d, Mesa %d/%d\n", m.depth_bits, m.stencil_bits, r.depth_bits,
                  r.stencil_bits);
    if (m.gl_error != r.gl_error) std::printf("  glGetError: miniGL 0x%04X, Mesa 0x%04X\n", m.gl_error, r.gl_error);
    if (pixels > 0) print_differences(m, r, pixels);
    if (images) std::printf("  images: %s\n", write_failure_images(name + "_" + std::to_string(params.width) + "x" +
                                                                        std::to_string(params.height) + "_s" +
                                                                        std::to_string(params.seed),
                                                                    m, r)
                                                   .c_str());
  }
  return status;
}
