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
// Each lane's texel pointer bases[level] (lane_bases), and the 32-bit words at those
// pointers + index: mipmap levels are separate allocations, so 64-bit addresses.
struct LaneBases {
  __m256i lo, hi;
};
inline LaneBases lane_bases(const std::uint32_t* const* bases, std::int32_t __attribute__((vector_size(32))) level) {
  const auto* table = reinterpret_cast<const long long*>(bases);
  const __m256i l = (__m256i)level;
  return {_mm256_i32gather_epi64(table, _mm256_castsi256_si128(l), 8),
          _mm256_i32gather_epi64(table, _mm256_extracti128_si256(l, 1), 8)};
}
inline auto gather_levels_v(const LaneBases& b, std::int32_t __attribute__((vector_size(32))) index) {
  using vu8 = std::uint32_t __attribute__((vector_size(32)));
  const __m256i i = (__m256i)index;
  const __m256i lo = _mm256_add_epi64(b.lo, _mm256_slli_epi64(_mm256_cvtepi32_epi64(_mm256_castsi256_si128(i)), 2));
  const __m256i hi = _mm256_add_epi64(b.hi, _mm256_slli_epi64(_mm256_cvtepi32_epi64(_mm256_extracti128_si256(i, 1)), 2));
  const __m128i wlo = _mm256_i64gather_epi32(static_cast<const int*>(nullptr), lo, 1);
  const __m128i whi = _mm256_i64gather_epi32(static_cast<const int*>(nullptr), hi, 1);
  return (vu8)_mm256_inserti128_si256(_mm256_castsi128_si256(wlo), whi, 1);
}
// Eight stencil bytes widened to 32-bit lanes, and the low bytes of eight lanes stored:
// vpmovzxbd and a byte shuffle, where GCC compiles a vector conversion of bytes lane by lane.
inline auto widen_bytes(const std::uint8_t* p) {
  using vi8 = std::int32_t __attribute__((vector_size(32)));
  long long bytes;
  std::memcpy(&bytes, p, 8);
  return (vi8)_mm256_cvtepu8_epi32(_mm_cvtsi64_si128(bytes));
}
inline void narrow_bytes(std::int32_t __attribute__((vector_size(32))) v, std::uint8_t* p) {
  // Each 128-bit half's four low bytes to its bytes 0-3, then the halves side by side.
  const __m256i order = _mm256_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,  //
                                         0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
  const __m256i low = _mm256_shuffle_epi8((__m256i)v, order);
  const __m128i both = _mm_unpacklo_epi32(_mm256_castsi256_si128(low), _mm256_extracti128_si256(low, 1));
  const long long bytes = _mm_cvtsi128_si64(both);
  std::memcpy(p, &bytes, 8);
}
