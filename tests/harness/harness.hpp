// The comparison harness: renders a scene through miniGL and through Mesa (OSMesa,
// llvmpipe) in the same process and measures how far the two images and depth buffers
// agree. Used by the render tests, the gallery tool and the benchmarks.
#pragma once

#include "scene_types.hpp"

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
  unsigned gl_error = 0;             // glGetError() right after the scene (GL_NO_ERROR = 0)
  std::string renderer;              // glGetString(GL_RENDERER) of the side that drew it
  int depth_bits = 0, stencil_bits = 0;  // glGetIntegerv(GL_DEPTH_BITS / GL_STENCIL_BITS) of the context
  std::vector<double> values;        // what the scene recorded through SceneParams::values
};

// Renders the scene registered under `name` on one side. The context is created with
// the OSMesa API of that side, made current on a fresh buffer of params.width x height,
// the scene runs, glFinish, and colour and depth are read back with glReadPixels.
// Returns false if the scene is unknown or the context cannot be made.
bool render(Side side, const std::string& name, const SceneParams& params, const RenderConfig& config, Image& out);

// The same for a scene function compiled for `side` (a registry entry of that side).
bool render_scene(Side side, SceneFn fn, const SceneParams& params, const RenderConfig& config, Image& out);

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
  std::size_t covered = 0;     // pixels either side touched
  bool size_mismatch = false;  // the images differ in size (nothing else is then filled in)
};

// Compares two images; `background` is the RGBA8 clear colour used for coverage, packed
// as its bytes in memory order on a little-endian host (R | G << 8 | B << 16 | A << 24).
Agreement compare(const Image& minigl, const Image& mesa, std::uint32_t background_rgba = 0xFF000000u);

// Renders both sides and compares them. On failure of the caller's check it is useful
// to call write_failure_images().
Agreement render_and_compare(const std::string& name, const SceneParams& params, const RenderConfig& config,
                             Image* minigl_out = nullptr, Image* mesa_out = nullptr,
                             std::uint32_t background_rgba = 0xFF000000u);

// Writes minigl.png, mesa.png and an amplified diff.png into
// <build>/test-output/<label>/ and returns that directory's path (printed by tests).
// diff.png is grey where colours differ (|d| * 32, the largest channel), red where only
// miniGL touched a pixel and green where only Mesa did; with depth, depth_diff.png
// shows depth differences the same way. The environment variable MGL_TEST_OUTPUT
// overrides the output root.
std::string write_failure_images(const std::string& label, const Image& minigl, const Image& mesa,
                                 std::uint32_t background_rgba = 0xFF000000u);

// Writes one image as a PNG (top row first); false on failure.
bool write_png(const std::string& path, const Image& image);

// The output root: MGL_TEST_OUTPUT if set, else <build>/test-output.
std::string output_root();

// One-line human-readable summary, e.g.
// "65536 px | exact 99.980% | +-1 100.000% | max 1 | coverage 0 of 19696 | depth<=2 100.000% (max 0)":
// pixels compared, the exact and +-1 fractions, the largest channel difference,
// coverage mismatches of the pixels either side touched, and depth agreement.
std::string describe(const Agreement& a);

}  // namespace mgl::harness
