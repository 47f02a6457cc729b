// The lane helpers of the AVX2 (8-lane) span walks, included by raster/span_walks.inl inside
// namespace mgl::raster::avx2, compiled for AVX2 and FMA: kLanes, fma_v, round_v (round to nearest even, as
// std::lrint), any_v and sign_mask (bit l set when lane l < 0), as span_kernel.inl expects.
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
// The 32-bit words at base + offset (bytes), one per lane.
inline auto gather_v(const std::uint8_t* base, std::int32_t __attribute__((vector_size(32))) offset) {
  using vu8 = std::uint32_t __attribute__((vector_size(32)));
  return (vu8)_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), (__m256i)offset, 1);
}
// The 32-bit words base[index], one per lane.
inline auto gather4_v(const std::uint32_t* base, std::int32_t __attribute__((vector_size(32))) index) {
  using vu8 = std::uint32_t __attribute__((vector_size(32)));
  return (vu8)_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), (__m256i)index, 4);
}
