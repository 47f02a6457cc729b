// glBitmap's tile command (GL 1.5 § 3.7): the fragments of the set bits of an unpacked
// bitmap, at the raster position's depth in its colour, through the per-fragment
// operations of the state in force (fragment::write_fragment), as llvmpipe draws the
// bitmap's quad: no polygon stipple, culling or offset.
#pragma once

#include "raster/primitives.hpp"
#include "fragment/raster_state.hpp"
#include "surface/framebuffer.hpp"
#include "state/varyings.hpp"

#include <cstdint>

namespace mgl::raster {

struct BitmapCommand {
  fragment::RasterState state;
  int x0 = 0, y0 = 0, width = 0;  // the bitmap's lower left pixel and its row length
  float z = 0.0f;                   // window depth
  float color[kVaryingCount] = {};  // the raster colour, then zeros
  const std::uint8_t* bits = nullptr;  // one byte per pixel, rows bottom first (a payload)
};

// backend::RunCommand for a BitmapCommand body.
void run_bitmap(const void* body, Framebuffer& fb, const Rect& r);

}  // namespace mgl::raster
