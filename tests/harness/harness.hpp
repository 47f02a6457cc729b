// The comparison harness: renders a scene through miniGL and through Mesa (OSMesa,
// llvmpipe) in the same process and measures how far the two images and depth buffers
// agree. Used by the render tests, the gallery tool and the benchmarks.
#pragma once

#include "scene.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mgl::harness {

struct RenderConfig {
  int depth_bits = 24;   // as OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL)
  int stencil_bits = 8;
  int accum_bits = 0;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;    // width * height * 4, bottom row first (glReadPixels order)
  std::vector<std::uint32_t> depth;  // glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT); empty without depth
};

// Renders the scene registered under `name` on one side. The context is created with
// the OSMesa API of that side, made current on a fresh buffer of params.width x height,
// the scene runs, glFinish, and colour and depth are read back with glReadPixels.
// Returns false if the scene is unknown or the context cannot be made.
bool render(Side side, const std::string& name, const SceneParams& params, const RenderConfig& config, Image& out);

struct Agreement {
  std::size_t pixels = 0;
  double exact = 0.0;          // fraction of pixels with all four channels equal
  double within1 = 0.0;        // fraction with every channel within +-1
  int max_channel_diff = 0;    // largest channel difference anywhere
  std::size_t coverage_mismatches = 0;  // pixels one side touched (differs from the background) and the other not
  // Depth, in units of a 24-bit buffer (values >> 8).
  bool has_depth = false;
  double depth_within2 = 0.0;  // fraction of pixels whose depth differs by at most 2 units
  std::uint32_t max_depth_diff = 0;
};

// Compares two images; `background` is the RGBA8 clear colour used for coverage.
Agreement compare(const Image& minigl, const Image& mesa, std::uint32_t background_rgba = 0xFF000000u);

// Renders both sides and compares them. On failure of the caller's check it is useful
// to call write_failure_images().
Agreement render_and_compare(const std::string& name, const SceneParams& params, const RenderConfig& config,
                             Image* minigl_out = nullptr, Image* mesa_out = nullptr,
                             std::uint32_t background_rgba = 0xFF000000u);

// Writes minigl.png, mesa.png and an amplified diff.png into
// <build>/test-output/<label>/ and returns that directory's path (printed by tests).
std::string write_failure_images(const std::string& label, const Image& minigl, const Image& mesa);

// One-line human-readable summary: "exact 99.98% | +-1 100.00% | max 1 | coverage 0 | depth<=2 100.00%".
std::string describe(const Agreement& a);

}  // namespace mgl::harness
