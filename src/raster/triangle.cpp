// Triangle rasterization by half-space edge functions in fixed point (GL 1.5 § 3.5.1),
// the way llvmpipe does it: a pixel is covered when its centre is inside all three
// edges, with ties broken by the fill rule that setup folded into each edge constant.
// Varyings are evaluated from their plane equations at each covered pixel centre.
#include "fragment/fragment_ops.hpp"
#include "raster/primitives.hpp"

#include <algorithm>

namespace mgl::raster {

void draw_triangle(const RasterState& state, const Triangle& tri, Framebuffer& fb, const Rect& clip) {
  const int x0 = std::max(tri.bounds.x0, clip.x0), x1 = std::min(tri.bounds.x1, clip.x1);
  const int y0 = std::max(tri.bounds.y0, clip.y0), y1 = std::min(tri.bounds.y1, clip.y1);
  if (x0 >= x1 || y0 >= y1) return;

  const auto& e = tri.edge;
  const Interpolants& in = tri.interp;
  const int height = fb.height();
  float rgba[kVaryingCount];

  for (int y = y0; y < y1; ++y) {
    std::int64_t w0 = e[0].c + e[0].dx * x0 + e[0].dy * y;
    std::int64_t w1 = e[1].c + e[1].dx * x0 + e[1].dy * y;
    std::int64_t w2 = e[2].c + e[2].dx * x0 + e[2].dy * y;
    const float r = static_cast<float>(height - 1 - y);
    for (int x = x0; x < x1; ++x, w0 += e[0].dx, w1 += e[1].dx, w2 += e[2].dx) {
      if ((w0 | w1 | w2) < 0) continue;
      const float fx = static_cast<float>(x);
      const float z = in.z.at(fx, r);
      if (state.perspective) {
        const float w = 1.0f / in.oow.at(fx, r);
        for (int i = 0; i < kVaryingCount; ++i) rgba[i] = in.varying[i].at(fx, r) * w;
      } else {
        for (int i = 0; i < kVaryingCount; ++i) rgba[i] = in.varying[i].at(fx, r);
      }
      fragment::write_fragment(state, fb, x, y, z, rgba);
    }
  }
}

}  // namespace mgl::raster
