// One translation unit of the span walks (span_walks.hpp): span_kernel.inl compiled for
// the instruction set MGL_SPAN_AVX2 names (0 SSE2, 1 AVX2 with FMA) and the entry point
// MGL_SPAN_PART names (1 draw_plain_filled, 2 draw_plain_thin, 3 draw_shaded), each
// instantiating only its part of the key's walks.
#include "raster/span_walks.hpp"

#include "fragment/fragment_ops.hpp"
#include "fragment/shade.hpp"
#include "raster/coverage.hpp"
#include "raster/row_spans.hpp"
#include "state/varyings.hpp"
#include "texture/sample.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <utility>

#if MGL_HAVE_AVX2_WALK
#include <immintrin.h>
#endif

#if !MGL_SPAN_AVX2 || MGL_HAVE_AVX2_WALK

#if MGL_SPAN_AVX2
#pragma GCC push_options
#pragma GCC target("avx2,fma")
namespace mgl::raster::avx2 {
#include "raster/span_lanes_avx2.inl"
#else
namespace mgl::raster::sse2 {
#include "raster/span_lanes_sse2.inl"
#endif

#include "fragment/stages.inl"
#include "raster/span_kernel.inl"

#if MGL_SPAN_PART == 1
void draw_plain_filled(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1,
                       int y0, int y1) {
  static constexpr auto walks = make_table<false, 0>(std::make_integer_sequence<int, kUnshadedKeys>{});
  walks[state.choices.walk_key](state, prim, fb, x0, x1, y0, y1);
}
#elif MGL_SPAN_PART == 2
void draw_plain_thin(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1,
                     int y0, int y1) {
  static constexpr auto walks = make_table<true, 0>(std::make_integer_sequence<int, kUnshadedKeys>{});
  walks[state.choices.walk_key](state, prim, fb, x0, x1, y0, y1);
}
#elif MGL_SPAN_PART == 3
void draw_shaded(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1, int y0,
                 int y1, bool thin) {
  static constexpr auto walks = make_table<false, kUnshadedKeys>(std::make_integer_sequence<int, kShadedKeys>{});
  static constexpr auto thin_walks = make_table<true, kUnshadedKeys>(std::make_integer_sequence<int, kShadedKeys>{});
  (thin ? thin_walks : walks)[state.choices.walk_key](state, prim, fb, x0, x1, y0, y1);
}
#endif

}  // namespace

#if MGL_SPAN_AVX2
#pragma GCC pop_options
#endif

#endif
