// Which span walk draws a primitive: the state's key, the instruction set the CPU runs
// (or the one MINIGL_RASTER_PATH forces). The walks themselves are span_kernel.inl,
// compiled per instruction set and part of the key in the span_walks_*.cpp units.
#include "raster/span.hpp"

#include "raster/span_walks.hpp"

#include <GL/gl.h>

#include <atomic>
#include <cstdlib>
#include <string_view>

namespace mgl::raster {

namespace {

RasterPath initial_path() {
  const char* env = std::getenv("MINIGL_RASTER_PATH");
  const std::string_view v = env ? env : "";
  if (v == "general") return RasterPath::general;
  if (v == "sse2") return RasterPath::sse2;
  if (v == "avx2") return RasterPath::avx2;
  return RasterPath::automatic;
}

std::atomic<RasterPath>& path_setting() {
  static std::atomic<RasterPath> path{initial_path()};
  return path;
}

bool avx2_supported() {
#if MGL_HAVE_AVX2_WALK
  __builtin_cpu_init();  // also run from static initialization (span_walks_in_use)
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

// A forced AVX2 path on a CPU without AVX2 runs the SSE2 walks.
SpanWalks resolve(RasterPath path) {
  if (path == RasterPath::general) return SpanWalks::general;
  return path != RasterPath::sse2 && cpu_has_avx2() ? SpanWalks::avx2 : SpanWalks::sse2;
}

}  // namespace

std::atomic<SpanWalks> span_walks_in_use{resolve(path_setting().load(std::memory_order_relaxed))};

void set_raster_path(RasterPath path) {
  path_setting().store(path, std::memory_order_relaxed);
  span_walks_in_use.store(resolve(path), std::memory_order_relaxed);
}
RasterPath raster_path() { return path_setting().load(std::memory_order_relaxed); }

bool cpu_has_avx2() {
  static const bool has = avx2_supported();
  return has;
}

// Each call is the last of its branch, so that it is a jump (the walks' own arguments).
void draw_specialized(SpanWalks walks, const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb,
                      int x0, int x1, int y0, int y1, bool thin) {
#if MGL_HAVE_AVX2_WALK
  if (walks == SpanWalks::avx2) {
    if (state.shade) return avx2::draw_shaded(state, prim, fb, x0, x1, y0, y1, thin);
    if (thin) return avx2::draw_plain_thin(state, prim, fb, x0, x1, y0, y1);
    return avx2::draw_plain_filled(state, prim, fb, x0, x1, y0, y1);
  }
#else
  (void)walks;
#endif
  if (state.shade) return sse2::draw_shaded(state, prim, fb, x0, x1, y0, y1, thin);
  if (thin) return sse2::draw_plain_thin(state, prim, fb, x0, x1, y0, y1);
  sse2::draw_plain_filled(state, prim, fb, x0, x1, y0, y1);
}

}  // namespace mgl::raster
