// The span walks (span_kernel.inl) as compiled: per instruction set (sse2: 4 lanes, the
// x86-64 baseline; avx2: 8 lanes, AVX2 and FMA) and per part of the state key, each part
// its own translation unit (span_walks_*.cpp, through span_walks.inl), so that a build
// compiles them in parallel. span.cpp chooses among them.
#pragma once

#include "raster/primitives.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define MGL_HAVE_AVX2_WALK 1
#endif

namespace mgl::raster {

// The key of a state's walk is its choices' walk_key (fragment::derive_choices): the depth
// mode (0 no depth test, 1 GL_LESS, 2 GL_LEQUAL, 3 any function of 16-, 24- or 32-bit
// depth, a dynamic parameter of the walks), the blend, the colour sum, and whether the
// alpha test, the stencil test or the logic op is on.
// The plain walks take untextured, unfogged states; the shaded walks every state with a
// ShadeState (texturing or fog). thin: walk only the covered pixels (row_spans.hpp).
#define MGL_SPAN_WALK_ENTRIES                                                                                        \
  void draw_plain_filled(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0,   \
                         int x1, int y0, int y1);                                                                  \
  void draw_plain_thin(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0,     \
                       int x1, int y0, int y1);                                                                    \
  void draw_shaded(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1, \
                   int y0, int y1, bool thin);

namespace sse2 {
MGL_SPAN_WALK_ENTRIES
}
#if MGL_HAVE_AVX2_WALK
namespace avx2 {
MGL_SPAN_WALK_ENTRIES
}
#endif
#undef MGL_SPAN_WALK_ENTRIES

}  // namespace mgl::raster
