// The specialized pixel walks (span.cpp, span_walks.hpp, span_kernel.inl): a row is
// walked in spans of 4 (SSE2) or 8 (AVX2) pixels, coverage, shading (texturing, the
// colour sum, fog: fragment/shade_lanes.inl), depth, colour, blending and the write
// computed for the whole span at once, with one compiled walk per state key and the
// polygon stipple, antialiasing coverage and the texture state as run-time parameters.
// The general walk in triangle.cpp handles everything; these handle every state (16-,
// 24- and 32-bit depth included) and produce the same bytes.
#pragma once

#include "raster/primitives.hpp"

#include <atomic>

namespace mgl::raster {

// Which walk draw_edge_primitive uses. `automatic` picks the widest specialized walk the
// CPU runs (AVX2 with FMA, else SSE2) when the state has one, the general walk
// otherwise; the others force a walk, for tests (tests/render/raster_path_test.cpp) and
// measurements. MINIGL_RASTER_PATH=general|sse2|avx2 sets the process's initial value.
enum class RasterPath { automatic, general, sse2, avx2 };
void set_raster_path(RasterPath path);
RasterPath raster_path();
bool cpu_has_avx2();

// The walks the path resolves to on this CPU, set with it: read once per primitive
// (a namespace-scope variable, so that no initialization guard is tested per read).
enum class SpanWalks { general, sse2, avx2 };
extern std::atomic<SpanWalks> span_walks_in_use;
inline SpanWalks span_walks() { return span_walks_in_use.load(std::memory_order_relaxed); }

// Draws `prim` over [x0, x1) x [y0, y1) with the specialized walks `walks` (sse2 or avx2)
// name. `thin` walks only the covered pixels (raster/row_spans.hpp), for primitives that
// cover little of their bounding box.
void draw_specialized(SpanWalks walks, const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb,
                      int x0, int x1, int y0, int y1, bool thin);

}  // namespace mgl::raster
