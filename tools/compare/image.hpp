// Images of the comparison tool: reading the PNGs the GLUT layer writes, the
// side-by-side picture (miniGL | Mesa | amplified difference) and the figures that
// harness::compare() does not give (PSNR).
#pragma once

#include "harness.hpp"

#include <string>

namespace mgl::compare {

// Reads a PNG into an RGBA8 image, bottom row first (the harness's glReadPixels order).
// On failure returns false with the reason in `error`.
bool read_png(const std::string& path, harness::Image& out, std::string& error);

// Writes miniGL | Mesa | difference side by side, separated by a 4-pixel grey gap.
// The difference panel is harness::write_failure_images()'s: grey by the largest channel
// difference times 32, red where only miniGL drew, green where only Mesa drew.
bool write_side_by_side(const std::string& path, const harness::Image& minigl, const harness::Image& mesa,
                        std::uint32_t background);

// Peak signal-to-noise ratio over the RGBA channels in dB; infinite for equal images.
double psnr(const harness::Image& a, const harness::Image& b);

// The clear colour for coverage: what Mesa's four corners share, else opaque black.
std::uint32_t background_of(const harness::Image& img);

}  // namespace mgl::compare
