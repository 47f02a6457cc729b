#include "raster/bitmap.hpp"

#include "fragment/fragment_ops.hpp"
#include "fragment/shade.hpp"

namespace mgl::raster {

// The fragments take the raster colour (textured and fogged, § 3.7, as llvmpipe runs its
// current fragment program over the bitmap quad: api/raster_pos.cpp gives the command
// the coordinates) and go through the per-fragment operations.
void run_bitmap(const void* body, Framebuffer& fb, const Rect& r) {
  const auto& c = *static_cast<const BitmapCommand*>(body);
  std::uint64_t passed = 0;  // for an occlusion query
  if (c.state.shade) {
    // Textured with the raster position's texture coordinates, constant over the
    // bitmap, so the LOD is that of magnification.
    fragment::Interpolants in;
    in.oow.a0 = 1.0f;
    for (std::size_t k = 0; k < kVaryingCount; ++k) in.varying[k].a0 = c.color[k];
    float values[kVaryingCount];
    for (int y = r.y0; y < r.y1; ++y) {
      const std::uint8_t* row = c.bits + static_cast<std::ptrdiff_t>(y - c.y0) * c.width;
      for (int x = r.x0; x < r.x1; ++x) {
        if (!row[x - c.x0]) continue;
        std::copy(c.color, c.color + kVaryingCount, values);
        fragment::shade(*c.state.shade.state, in, x, fb.height() - 1 - y, values);
        passed += fragment::write_fragment(c.state, fb, x, y, c.z, values);
      }
    }
  } else {
    for (int y = r.y0; y < r.y1; ++y) {
      const std::uint8_t* row = c.bits + static_cast<std::ptrdiff_t>(y - c.y0) * c.width;
      for (int x = r.x0; x < r.x1; ++x)
        if (row[x - c.x0]) passed += fragment::write_fragment(c.state, fb, x, y, c.z, c.color);
    }
  }
  if (std::atomic<std::uint64_t>* counter = fragment::samples_counter(c.state); counter && passed)
    counter->fetch_add(passed, std::memory_order_relaxed);
}

}  // namespace mgl::raster
