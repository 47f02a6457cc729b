// The lane helpers of the SSE2 (4-lane, the x86-64 baseline) span walks, included by raster/span_walks.inl inside
// namespace mgl::raster::sse2: kLanes, fma_v, round_v (round to nearest even, as
// std::lrint), any_v and sign_mask (bit l set when lane l < 0), as span_kernel.inl expects.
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
// The 32-bit words at base + offset (bytes), one per lane.
inline auto gather_v(const std::uint8_t* base, std::int32_t __attribute__((vector_size(16))) offset) {
  using vu4 = std::uint32_t __attribute__((vector_size(16)));
  vu4 v;
  for (int l = 0; l < 4; ++l) std::memcpy(&v[l], base + offset[l], 4);
  return v;
}
// The 32-bit words base[index], one per lane.
inline auto gather4_v(const std::uint32_t* base, std::int32_t __attribute__((vector_size(16))) index) {
  using vu4 = std::uint32_t __attribute__((vector_size(16)));
  vu4 v;
  for (int l = 0; l < 4; ++l) v[l] = base[index[l]];
  return v;
}
// Each lane's texel pointer bases[level] (lane_bases), and the 32-bit words at those
// pointers + index.
struct LaneBases {
  const std::uint32_t* p[4];
};
inline LaneBases lane_bases(const std::uint32_t* const* bases, std::int32_t __attribute__((vector_size(16))) level) {
  return {{bases[level[0]], bases[level[1]], bases[level[2]], bases[level[3]]}};
}
inline auto gather_levels_v(const LaneBases& b, std::int32_t __attribute__((vector_size(16))) index) {
  using vu4 = std::uint32_t __attribute__((vector_size(16)));
  vu4 v;
  for (int l = 0; l < 4; ++l) v[l] = b.p[l][index[l]];
  return v;
}
// Four stencil bytes widened to 32-bit lanes, and the low bytes of four lanes stored:
// a shuffle, where GCC compiles a vector conversion of bytes lane by lane.
#if MGL_HAVE_AVX2_WALK
inline auto widen_bytes(const std::uint8_t* p) {
  using vi4 = std::int32_t __attribute__((vector_size(16)));
  std::int32_t word;
  std::memcpy(&word, p, 4);
  const __m128i zero = _mm_setzero_si128();
  return (vi4)_mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(word), zero), zero);
}
inline void narrow_bytes(std::int32_t __attribute__((vector_size(16))) v, std::uint8_t* p) {
  __m128i m = _mm_and_si128((__m128i)v, _mm_set1_epi32(0xFF));  // exact in the saturating packs
  m = _mm_packs_epi32(m, m);
  const std::int32_t word = _mm_cvtsi128_si32(_mm_packus_epi16(m, m));
  std::memcpy(p, &word, 4);
}
#else
inline auto widen_bytes(const std::uint8_t* p) {
  using vi4 = std::int32_t __attribute__((vector_size(16)));
  vi4 v;
  for (int l = 0; l < 4; ++l) v[l] = p[l];
  return v;
}
inline void narrow_bytes(std::int32_t __attribute__((vector_size(16))) v, std::uint8_t* p) {
  for (int l = 0; l < 4; ++l) p[l] = static_cast<std::uint8_t>(v[l]);
}
#endif
