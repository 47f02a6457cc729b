// The specialized pixel walks: span_kernel.inl compiled twice, for the x86-64 baseline
// (SSE2, 4 lanes) and for AVX2 with FMA (8 lanes), chosen at run time.
#include "raster/span.hpp"

#include "fragment/fragment_ops.hpp"
#include "raster/coverage.hpp"
#include "raster/row_spans.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <utility>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define MGL_HAVE_AVX2_WALK 1
#include <immintrin.h>
#endif

namespace mgl::raster {

namespace sse2 {
constexpr int kLanes = 4;
using vf4 = float __attribute__((vector_size(16)));
// Without FMA instructions, fma is the exactly rounded library function, lane by lane.
inline vf4 fma_v(vf4 a, vf4 b, vf4 c) {
  vf4 r;
  for (int l = 0; l < 4; ++l) r[l] = std::fma(a[l], b[l], c[l]);
  return r;
}
#if MGL_HAVE_AVX2_WALK
inline auto round_v(vf4 v) {
  using vi4 = std::int32_t __attribute__((vector_size(16)));
  return (vi4)_mm_cvtps_epi32(v);
}
#else
inline auto round_v(vf4 v) {
  using vi4 = std::int32_t __attribute__((vector_size(16)));
  vi4 r;
  for (int l = 0; l < 4; ++l) r[l] = static_cast<std::int32_t>(std::lrint(v[l]));
  return r;
}
#endif
#if MGL_HAVE_AVX2_WALK
inline bool any_v(std::int32_t __attribute__((vector_size(16))) m) { return _mm_movemask_ps((__m128)m) != 0; }
inline unsigned sign_mask(std::int32_t __attribute__((vector_size(16))) v) {
  return static_cast<unsigned>(_mm_movemask_ps((__m128)v));
}
#else
inline bool any_v(std::int32_t __attribute__((vector_size(16))) m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }
inline unsigned sign_mask(std::int32_t __attribute__((vector_size(16))) v) {
  unsigned m = 0;
  for (int l = 0; l < 4; ++l) m |= (v[l] < 0 ? 1u : 0u) << l;
  return m;
}
#endif
#include "fragment/stages.inl"
#include "raster/span_kernel.inl"
}  // namespace sse2

#if MGL_HAVE_AVX2_WALK
#pragma GCC push_options
#pragma GCC target("avx2,fma")
namespace avx2 {
constexpr int kLanes = 8;
using vf8 = float __attribute__((vector_size(32)));
inline vf8 fma_v(vf8 a, vf8 b, vf8 c) {
  return _mm256_fmadd_ps(a, b, c);
}
inline auto round_v(vf8 v) {
  using vi8 = std::int32_t __attribute__((vector_size(32)));
  return (vi8)_mm256_cvtps_epi32(v);
}
inline bool any_v(std::int32_t __attribute__((vector_size(32))) m) { return _mm256_movemask_ps((__m256)m) != 0; }
inline unsigned sign_mask(std::int32_t __attribute__((vector_size(32))) v) {
  return static_cast<unsigned>(_mm256_movemask_ps((__m256)v));
}
#include "fragment/stages.inl"
#include "raster/span_kernel.inl"
}  // namespace avx2
#pragma GCC pop_options
#endif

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

bool draw_specialized(const RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1, int y0,
                      int y1, bool thin) {
  const RasterPath path = raster_path();
  if (path == RasterPath::general) return false;
  // Texturing and fog take the general walk (fragment/shade.hpp).
  if (state.shade) return false;
  // 16- and 32-bit depth take the general walk.
  const bool depth = state.depth_test && fb.has_depth();
  if (depth && fb.depth_max() != 0xFFFFFFu) return false;
  const int depth_mode = !depth ? 0 : state.depth_func == GL_LESS ? 1 : state.depth_func == GL_LEQUAL ? 2 : 3;

#if MGL_HAVE_AVX2_WALK
  if (path != RasterPath::sse2 && cpu_has_avx2()) {
    avx2::draw(state, prim, fb, x0, x1, y0, y1, depth_mode, thin);
    return true;
  }
#endif
  sse2::draw(state, prim, fb, x0, x1, y0, y1, depth_mode, thin);
  return true;
}

}  // namespace mgl::raster
