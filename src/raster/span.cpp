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

}  // namespace

void set_raster_path(RasterPath path) { path_setting().store(path, std::memory_order_relaxed); }
RasterPath raster_path() { return path_setting().load(std::memory_order_relaxed); }

bool cpu_has_avx2() {
#if MGL_HAVE_AVX2_WALK
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
#else
  return false;
#endif
}

bool draw_specialized(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1, int y0,
                      int y1, bool thin) {
  const RasterPath path = raster_path();
  if (path == RasterPath::general) return false;

#if MGL_HAVE_AVX2_WALK
  if (path != RasterPath::sse2 && cpu_has_avx2()) {
    if (state.shade)
      avx2::draw_shaded(state, prim, fb, x0, x1, y0, y1, thin);
    else if (thin)
      avx2::draw_plain_thin(state, prim, fb, x0, x1, y0, y1);
    else
      avx2::draw_plain_filled(state, prim, fb, x0, x1, y0, y1);
    return true;
  }
#endif
  if (state.shade)
    sse2::draw_shaded(state, prim, fb, x0, x1, y0, y1, thin);
  else if (thin)
    sse2::draw_plain_thin(state, prim, fb, x0, x1, y0, y1);
  else
    sse2::draw_plain_filled(state, prim, fb, x0, x1, y0, y1);
  return true;
}

}  // namespace mgl::raster
