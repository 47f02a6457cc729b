#include "raster/bitmap.hpp"

#include "fragment/fragment_ops.hpp"

namespace mgl::raster {

// The fragments take the raster colour and go through the per-fragment operations; the
// texturing and fog that § 3.7 applies to them (llvmpipe runs its current fragment
// program over the bitmap) are not applied yet.
// partial: glBitmap: texturing and fog of its fragments are not applied
void run_bitmap(const void* body, Framebuffer& fb, const Rect& r) {
  const auto& c = *static_cast<const BitmapCommand*>(body);
  std::uint64_t passed = 0;  // for an occlusion query
  for (int y = r.y0; y < r.y1; ++y) {
    const std::uint8_t* row = c.bits + static_cast<std::ptrdiff_t>(y - c.y0) * c.width;
    for (int x = r.x0; x < r.x1; ++x)
      if (row[x - c.x0]) passed += fragment::write_fragment(c.state, fb, x, y, c.z, c.color);
  }
  if (c.state.samples_passed && passed) c.state.samples_passed->fetch_add(passed, std::memory_order_relaxed);
}

}  // namespace mgl::raster
