// Rasterization of edge primitives (triangles, and lines and points as llvmpipe draws
// them: quads) by half-space edge functions in fixed point (GL 1.5 § 3.5.1): a pixel is
// covered when its centre is on the inner side of every edge, ties already resolved by
// the fill rule that setup folded into each edge constant. Varyings are evaluated from
// their plane equations at each covered pixel centre.
#include "fragment/fragment_ops.hpp"
#include "fragment/shade.hpp"
#include "raster/coverage.hpp"
#include "raster/primitives.hpp"
#include "raster/row_spans.hpp"
#include "raster/span.hpp"
#include "util/fma_clones.hpp"

#include <algorithm>

namespace mgl::raster {

namespace {

// The general walk: one pixel at a time, every state. The specialized walks (span.hpp)
// take the common states and must produce the same bytes.
//
// Interpolation uses fused multiply-adds (Plane::at), so the walk has an FMA clone
// (util/fma_clones.hpp).

template <int Edges>
MGL_FMA_CLONES void walk(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1,
                         int y0, int y1) {
  const auto& e = prim.edge;
  const fragment::Interpolants& in = prim.interp;
  const int height = fb.height();
  float values[kVaryingCount];
  // The secondary colour is only interpolated when the colour sum uses it.
  const int count = state.color_sum ? kVaryingCount : kVaryingColorA + 1;
  std::uint64_t passed = 0;  // for an occlusion query
  for (int y = y0; y < y1; ++y) {
    std::int64_t w[Edges];
    for (int i = 0; i < Edges; ++i) w[i] = e[i].c + e[i].dx * x0 + e[i].dy * y;
    const float r = static_cast<float>(height - 1 - y);
    for (int x = x0; x < x1; ++x) {
      std::int64_t inside = 0;
      for (int i = 0; i < Edges; ++i) inside |= w[i];
      for (int i = 0; i < Edges; ++i) w[i] += e[i].dx;
      if (inside < 0) continue;
      if (prim.polygon_stipple) {
        const std::uint8_t bits = state.polygon_stipple[static_cast<std::size_t>((y & 31) * 4 + ((x & 31) >> 3))];
        if (!((bits >> (7 - (x & 7))) & 1u)) continue;
      }
      const float fx = static_cast<float>(x);
      const float z = in.z.at(fx, r) + in.z_offset;
      if (state.shade) {
        // Texturing, the colour sum and fog (fragment/shade.hpp) on the varyings of the
        // draw's layout, before coverage and the per-fragment operations.
        fragment::interpolate(*state.shade.state, in, fx, r, values);
        fragment::shade(*state.shade.state, in, x, height - 1 - y, values);
      } else {
        const float wc = 1.0f / in.oow.at(fx, r);
        for (int k = 0; k < count; ++k) values[k] = in.varying[k].at(fx, r) * wc;
      }
      if (prim.coverage.kind != CoverageKind::none && !apply_coverage(prim, x, y, fx, r, values)) continue;
      passed += fragment::write_fragment(state, fb, x, y, z, values);
    }
  }
  if (std::atomic<std::uint64_t>* counter = fragment::samples_counter(state); counter && passed)
    counter->fetch_add(passed, std::memory_order_relaxed);
}

// Out of line, so that the specialized walks' primitives do not pay for its frame.
[[gnu::noinline]] void draw_general(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb,
                                    int x0, int x1, int y0, int y1, bool thin) {
  if (thin) {
    RowSpans<4> rows(prim, y0);
    for (int y = y0; y < y1; ++y, rows.next()) {
      int lo, hi;
      rows.span(x0, x1, lo, hi);
      if (lo >= hi) continue;
      if (prim.edge_count == 3)
        walk<3>(state, prim, fb, lo, hi, y, y + 1);
      else
        walk<4>(state, prim, fb, lo, hi, y, y + 1);
    }
  } else if (prim.edge_count == 3) {
    walk<3>(state, prim, fb, x0, x1, y0, y1);
  } else {
    walk<4>(state, prim, fb, x0, x1, y0, y1);
  }
}

}  // namespace

void draw_edge_primitive(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, const Rect& clip) {
  const int x0 = std::max(prim.bounds.x0, clip.x0), x1 = std::min(prim.bounds.x1, clip.x1);
  const int y0 = std::max(prim.bounds.y0, clip.y0), y1 = std::min(prim.bounds.y1, clip.y1);
  if (x0 >= x1 || y0 >= y1) return;
  // Lines are quads a pixel (or a few) across, and smooth lines two triangles of such a
  // quad: most of their bounding box is outside them, so they are walked over the
  // covered columns of each row only.
  constexpr int kThinSpan = 6;
  const bool line_like = prim.edge_count == 4 || prim.coverage.kind == CoverageKind::line;
  const bool thin = line_like && (x1 - x0 > kThinSpan || y1 - y0 > kThinSpan);
  if (const SpanWalks walks = span_walks(); walks != SpanWalks::general) [[likely]]
    return draw_specialized(walks, state, prim, fb, x0, x1, y0, y1, thin);
  draw_general(state, prim, fb, x0, x1, y0, y1, thin);
}

}  // namespace mgl::raster
