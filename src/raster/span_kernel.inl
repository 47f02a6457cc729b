// The specialized pixel walk, written once for a vector of kLanes pixels of one row and
// included by raster/span_walks.inl in each walk's namespace: sse2 (4 lanes, the x86-64
// baseline) and avx2 (8 lanes, compiled for AVX2 and FMA), one translation unit per
// instruction set and part of the key. No system #include here: span_walks.inl includes
// everything first, so each copy is plain code in its own namespace.
//
// It computes, lane by lane, exactly what the general walk (triangle.cpp) and
// fragment::write_fragment compute for one pixel: the same fused multiply-adds in the
// same order, IEEE division, Mesa's conversions and llvmpipe's 8-bit blend arithmetic,
// all of which are exactly rounded per lane, so the bytes are the same
// (tests/render/raster_path_test.cpp renders every scene both ways). Texturing, the
// colour sum and fog of shaded draws are fragment/shade_lanes.inl's.
//
// Expected before inclusion: kLanes, and fma_v(a, b, c), round_v(v) (round to nearest
// even, as std::lrint), any_v(mask) and sign_mask(v) (bit l set when lane l < 0) for
// the lane types (raster/span_lanes_*.inl).

using vf = float __attribute__((vector_size(4 * kLanes)));
using vi = std::int32_t __attribute__((vector_size(4 * kLanes)));
using vu = std::uint32_t __attribute__((vector_size(4 * kLanes)));

inline vf lane_index() {
  vf v{};
  for (int l = 0; l < kLanes; ++l) v[l] = static_cast<float>(l);
  return v;
}

inline vi lane_ints() {
  vi v{};
  for (int l = 0; l < kLanes; ++l) v[l] = l;
  return v;
}

inline vi lane_bits() {
  vi v{};
  for (int l = 0; l < kLanes; ++l) v[l] = 1 << l;
  return v;
}

// A Plane with its coefficients in every lane, broadcast once per primitive.
struct PlaneV {
  vf a0, dadx, dady;
  explicit PlaneV(const fragment::Plane& p) : a0(vf{} + p.a0), dadx(vf{} + p.dadx), dady(vf{} + p.dady) {}
  PlaneV() = default;
};

// A plane whose gradients are zero evaluates to the same value at every pixel:
// fma(0, r, fma(0, x, a0)) is a0 (or its sign-flipped zero, which converts alike) for
// any finite x and r, so such values are computed once per primitive.
inline bool constant(const fragment::Plane& p) { return p.dadx == 0.0f && p.dady == 0.0f; }

// Plane::at for every lane: fma(dady, r, fma(dadx, x, a0)).
inline vf at(const PlaneV& p, vf fx, vf r) { return fma_v(p.dady, r, fma_v(p.dadx, fx, p.a0)); }

// Varying k, divided by the interpolated 1/w (wc: its reciprocal). (Not a lambda: a
// lambda would not inherit span.cpp's target options.)
inline vf varying(const PlaneV& p, vf fx, vf r, vf wc) { return at(p, fx, r) * wc; }

// Loads and stores n <= kLanes pixels (the last span of a row may be short).
template <typename V>
inline V load(const std::uint32_t* p, int n) {
  V v{};
  if (n == kLanes)
    std::memcpy(&v, p, sizeof v);
  else
    for (int l = 0; l < n; ++l) v[l] = static_cast<decltype(v[0] + 0)>(p[l]);
  return v;
}
template <typename V>
inline void store(std::uint32_t* p, V v, int n) {
  if (n == kLanes)
    std::memcpy(p, &v, sizeof v);
  else
    for (int l = 0; l < n; ++l) p[l] = static_cast<std::uint32_t>(v[l]);
}

// float_to_unorm<8> (surface/framebuffer.hpp) of four channels per lane, packed as
// RGBA8. The channel is clamped to [0, 1] first (NaN to 0), which gives the two ends
// their results 0 and 255 through the same two roundings: 1 * (255/256) + 32768 is
// exactly 32768 + 255/256. Each biased float is 0x47000000 plus its byte, so only red
// needs a mask: the shifts of the others push the exponent out. (GCC compiles the clamps
// as compares and selects: as many instructions as the selects on the result before.)
inline vu unorm8_biased(vf c) {
  c = c > 0.0f ? c : vf{};         // NaN and negatives to 0
  c = c < 1.0f ? c : vf{} + 1.0f;  // above 1 to 1
  return (vu)(c * (255.0f / 256.0f) + 32768.0f);  // two roundings, as there
}
inline vu pack_unorm8(vf r, vf g, vf b, vf a) {
  return (unorm8_biased(r) & 0xFFu) | (unorm8_biased(g) << 8) | (unorm8_biased(b) << 16) | (unorm8_biased(a) << 24);
}

// fragment::depth_to_fixed for a 24-bit buffer, per lane.
inline vi depth24(vf z) {
  vi zi = round_v(z * 16777215.0f);
  zi = z > 0.0f ? zi : vi{};
  zi = z >= 1.0f ? vi{} + 0xFFFFFF : zi;
  return zi;
}

// depth_to_fixed for a 16-bit buffer (float_to_unorm<16>, as unorm8_biased()), per lane.
inline vi depth16(vf z) {
  const vf biased = z * (65535.0f / 65536.0f) + 128.0f;  // two roundings, as there
  vi zi = (vi)biased & 0xFFFF;
  zi = z > 0.0f ? zi : vi{};
  zi = z >= 1.0f ? vi{} + 0xFFFF : zi;
  return zi;
}

// depth_to_fixed for a 32-bit buffer, per lane: through double precision, truncated.
// Values of 2^31 and above are truncated less 2^31 (exact there: both in [2^31, 2^32))
// so that the conversion is the signed one the instruction sets have.
inline vi depth32(vf z) {
  using vd = double __attribute__((vector_size(8 * kLanes)));
  constexpr double kHalfRange = 2147483648.0;
  const vd v = __builtin_convertvector(z, vd) * 4294967295.0 + 0.5;
  const auto high = v >= kHalfRange;
  const vi low = __builtin_convertvector(high ? v - kHalfRange : v, vi);
  vi zi = low | (__builtin_convertvector(high, vi) & INT32_MIN);
  zi = z > 0.0f ? zi : vi{};
  zi = z >= 1.0f ? vi{} - 1 : zi;
  return zi;
}

// fragment::depth_passes per lane (values below 2^24, so signed compares are exact;
// 32-bit values are compared with their sign bits flipped, Shader::depth_test).
// DepthMode: 0 no depth test, 1 GL_LESS, 2 GL_LEQUAL, 3 any function (`func`).
template <int DepthMode>
inline vi depth_passes_v(GLenum func, vi incoming, vi stored) {
  if constexpr (DepthMode == 1) return incoming < stored;
  if constexpr (DepthMode == 2) return incoming <= stored;
  switch (func) {
    case GL_NEVER: return vi{};
    case GL_LESS: return incoming < stored;
    case GL_EQUAL: return incoming == stored;
    case GL_LEQUAL: return incoming <= stored;
    case GL_GREATER: return incoming > stored;
    case GL_NOTEQUAL: return incoming != stored;
    case GL_GEQUAL: return incoming >= stored;
    default: return vi{} - 1;  // GL_ALWAYS
  }
}

// fragment::blend_rgba8 per lane for GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA and
// GL_FUNC_ADD on every channel, the usual transparency, without the state switches.
// All four channels at once in 16-bit lanes: a product of two bytes, plus its high
// byte and the rounding half, stays below 65536, so mul_unorm8 is exact there too.
using vb = std::uint8_t __attribute__((vector_size(4 * kLanes)));
using vh = std::uint16_t __attribute__((vector_size(8 * kLanes)));
using vw = std::uint16_t __attribute__((vector_size(4 * kLanes)));  // two 16-bit lanes per pixel

// Each pixel's alpha in all four of its bytes.
inline vu splat_alpha(vu rgba) {
  const vu alpha = rgba >> 24;
  return alpha | (alpha << 8) | (alpha << 16) | (alpha << 24);
}

inline vu blend_alpha(vu src, vu dst) {
  // (No helper returns a vh: it is wider than the target's vectors, which changes the ABI.)
  // The alpha widened like the colours: a byte shuffle of 16-bit lanes
  // (__builtin_shuffle) would be compiled lane by lane.
  const vh s = __builtin_convertvector((vb)src, vh);
  const vh d = __builtin_convertvector((vb)dst, vh);
  const vh a = __builtin_convertvector((vb)splat_alpha(src), vh);
  const vh ia = 0xFF - a;
  vh ts = s * a, td = d * ia;
  ts = (ts + (ts >> 8) + 0x80) >> 8;
  td = (td + (td >> 8) + 0x80) >> 8;
  vh sum = ts + td;
  sum = sum > 0xFF ? vh{} + 0xFF : sum;
  return (vu)__builtin_convertvector(sum, vb);
}

// fragment::blend_rgba8 per lane for GL_SRC_ALPHA_SATURATE, GL_ONE and GL_FUNC_ADD (the
// antialiasing blend of § 3.5.6's polygon smoothing), without blend()'s switches and its
// 16-bit lanes of whole pixels, which GCC moves through memory. The destination's term is
// the destination itself ((255 d + (255 d >> 8) + 0x80) >> 8 = d for every byte d), so a
// pixel is the saturated byte sum of its destination and its source scaled by the factor:
// red and blue, then green and alpha (whose factor is 1), as two 16-bit products in each
// 32-bit lane, rounded as mul_unorm8 does. quads_smooth_saturate 512x512, one thread:
// the walk 216.3 M -> 160.4 M instructions a frame. (fragment::is_saturate_add.)
inline vu blend_saturate_add(vu src, vu dst) {
  // min(As, 1 - Ad) as in factor_bytes(), in the low byte of each lane.
  const vi as = (vi)(src >> 24), inv = (vi)(~dst >> 24);
  const vu f = (vu)(as < inv ? as : inv);
  vw rb = (vw)(src & 0x00FF00FFu) * (vw)(f * 0x00010001u);
  vw ga = (vw)((src >> 8) & 0x00FF00FFu) * (vw)(f | 0x00FF0000u);
  rb = (rb + (rb >> 8) + 0x80) >> 8;
  ga = (ga + (ga >> 8) + 0x80) >> 8;
  // The saturated sum of bytes: min(t, 255 - d) + d.
  const vb t = (vb)((vu)rb | ((vu)ga << 8)), d = (vb)dst, room = ~d;
  return (vu)((t < room ? t : room) + d);
}

// fragment::blend_factor for the four channels at once, as the bytes of an RGBA8
// vector (255 - x is ~x in a byte); s, d and k are the packed source, destination and
// constant colours. Byte 3 is the factor's alpha, as blend_factor gives it for c = 3.
inline vu factor_bytes(GLenum f, vu s, vu d, vu k) {
  switch (f) {
    case GL_ZERO: return vu{};
    case GL_ONE: return ~vu{};
    case GL_SRC_COLOR: return s;
    case GL_ONE_MINUS_SRC_COLOR: return ~s;
    case GL_DST_COLOR: return d;
    case GL_ONE_MINUS_DST_COLOR: return ~d;
    case GL_SRC_ALPHA: return splat_alpha(s);
    case GL_ONE_MINUS_SRC_ALPHA: return ~splat_alpha(s);
    case GL_DST_ALPHA: return splat_alpha(d);
    case GL_ONE_MINUS_DST_ALPHA: return ~splat_alpha(d);
    case GL_CONSTANT_COLOR: return k;
    case GL_ONE_MINUS_CONSTANT_COLOR: return ~k;
    case GL_CONSTANT_ALPHA: return splat_alpha(k);
    case GL_ONE_MINUS_CONSTANT_ALPHA: return ~splat_alpha(k);
    case GL_SRC_ALPHA_SATURATE: {
      // min(As, 1 - Ad) for rgb, 1 for alpha: one 32-bit minimum, spread to three bytes.
      // (Signed lanes: both below 256, and SSE2 has no unsigned compare.)
      const vi as = (vi)(s >> 24), inv = (vi)(~d >> 24);
      const vu f = (vu)(as < inv ? as : inv);
      return f * 0x010101u | 0xFF000000u;
    }
    default: return vu{};
  }
}

// fragment::blend_rgba8 per lane, every factor and equation: the four channels at once
// in 16-bit lanes, as blend_alpha() computes them.
__attribute__((always_inline)) inline vu blend(const fragment::BlendSnapshot& b, vu src, vu dst) {
  const vu k = vu{} + b.color;
  vu fs = factor_bytes(b.src_rgb, src, dst, k), fd = factor_bytes(b.dst_rgb, src, dst, k);
  if (b.src_alpha != b.src_rgb) fs = (fs & 0x00FFFFFFu) | (factor_bytes(b.src_alpha, src, dst, k) & 0xFF000000u);
  if (b.dst_alpha != b.dst_rgb) fd = (fd & 0x00FFFFFFu) | (factor_bytes(b.dst_alpha, src, dst, k) & 0xFF000000u);
  const vh s = __builtin_convertvector((vb)src, vh);
  const vh d = __builtin_convertvector((vb)dst, vh);
  vh ts = s * __builtin_convertvector((vb)fs, vh), td = d * __builtin_convertvector((vb)fd, vh);
  ts = (ts + (ts >> 8) + 0x80) >> 8;
  td = (td + (td >> 8) + 0x80) >> 8;
  // fragment::blend_equation for the rgb lanes, then the alpha lanes if theirs differs.
  vh out{};
  for (int group = 0; group < 2; ++group) {
    const GLenum eq = group == 0 ? b.equation_rgb : b.equation_alpha;
    if (group == 1 && eq == b.equation_rgb) break;
    vh v;
    switch (eq) {
      case GL_FUNC_SUBTRACT: v = ts > td ? ts - td : vh{}; break;
      case GL_FUNC_REVERSE_SUBTRACT: v = td > ts ? td - ts : vh{}; break;
      case GL_MIN: v = s < d ? s : d; break;  // MIN and MAX ignore the factors
      case GL_MAX: v = s > d ? s : d; break;
      default: {
        const vh sum = ts + td;
        v = sum > 0xFF ? vh{} + 0xFF : sum;
      }
    }
    if (group == 0) {
      out = v;
    } else {
      vh alpha_lanes{};
      for (int l = 3; l < 4 * kLanes; l += 4) alpha_lanes[l] = 0xFFFF;
      out = (v & alpha_lanes) | (out & ~alpha_lanes);
    }
  }
  return (vu)__builtin_convertvector(out, vb);
}

// The fragment colours of a span as RGBA8, before blending; wc is 1 / the interpolated
// 1/w; `secondary`: the secondary colour's planes when the colour sum adds them, else
// null (the walks pass a constant).
inline vu span_color(const PlaneV* color, const PlaneV* secondary, vf wc, vf fx, vf r, const vf* coverage = nullptr) {
  vf c[4];
  for (int k = 0; k < 4; ++k) c[k] = varying(color[k], fx, r, wc);
  // Coverage multiplies the alpha (apply_coverage), before the colour sum, which adds to rgb only.
  if (coverage) c[3] = c[3] * *coverage;
  if (secondary)
    for (int k = 0; k < 3; ++k) c[k] = c[k] + varying(secondary[k], fx, r, wc);
  return pack_unorm8(c[0], c[1], c[2], c[3]);
}

// The covered lanes of the span at (x, row) as a bit mask; `w` holds each edge's value
// at lane 0. Edges are linear, so the two end lanes decide whole spans.
inline unsigned coverage(const std::int64_t* edge_dx, int edge_count, const std::int64_t* w, int n) {
  unsigned mask = (1u << n) - 1u;
  for (int i = 0; i < edge_count; ++i) {
    const std::int64_t dx = edge_dx[i];
    const std::int64_t first = w[i], last = w[i] + dx * (n - 1);
    if (first >= 0 && last >= 0) continue;
    if (first < 0 && last < 0) return 0;
    unsigned m = 0;
    for (int l = 0; l < n; ++l)
      if (first + dx * l >= 0) m |= 1u << l;
    mask &= m;
  }
  return mask;
}

// The edge functions of a primitive over a box [x0, x1) x [y0, y1), in 32-bit lanes:
// one vector per edge holding its values at the kLanes pixels of the current span, so
// that a span's coverage is an OR and a sign mask instead of a test per lane and edge.
// Edges that are >= 0 over the whole box are dropped; the others must stay within 32
// bits over it (they do for triangles of a few tens of pixels: a 20-pixel edge has
// |dx| about 2^20 in these units), else init() says so and the walk takes the 64-bit
// coverage(). Values are computed and stepped modulo 2^32 (unsigned lanes), so a lane
// inside the box, whose true value fits, has it exactly. Dropped edges stay zero
// vectors (inside everywhere): a span's test is four ORs, with no branch on the count.
struct BoxEdges {
  enum Fit { wide = 0, empty = -1, fits = 1 };
  int count = 0;
  vu row[4];  // at lanes x0 + l of the current row
  vu dx_span[4], dy[4];

  // The edge divided by the largest power of two 2^k that divides both gradients, its
  // constant rounded down: for integers m, 2^k m + c >= 0 exactly when m + floor(c / 2^k)
  // >= 0, so every pixel keeps its side. Setup's gradients are whole multiples of 256
  // (1/256-pixel vertices, a pixel's step), so the values shrink by 2^8 or more and the
  // edges of large triangles fit in 32 bits over a tile (stencil_mirror 1920x1080, one
  // thread: 7.4 M spans a frame took the 64-bit coverage(), walk<1,0> 1,436 M -> 990 M
  // instructions).
  static EdgeFunction reduced(const EdgeFunction& e) {
    const auto gradients = static_cast<std::uint64_t>(e.dx | e.dy);
    if (gradients == 0) return e;
    const int k = std::countr_zero(gradients);
    return {e.c >> k, e.dx >> k, e.dy >> k};
  }
  Fit init(const EdgePrimitive& prim, int x0, int x1, int y0, int y1) {
    return init(prim.edge.data(), prim.edge_count, x0, x1, y0, y1);
  }
  Fit init(const EdgeFunction* edges, int edge_count, int x0, int x1, int y0, int y1) {
    const vi lanes = lane_ints();
    for (int i = 0; i < edge_count; ++i) {
      const EdgeFunction e = reduced(edges[i]);
      const std::int64_t corner = e.c + e.dx * x0 + e.dy * y0;
      const std::int64_t across = e.dx * (x1 - 1 - x0), down = e.dy * (y1 - 1 - y0);
      const std::int64_t lo = corner + std::min<std::int64_t>(across, 0) + std::min<std::int64_t>(down, 0);
      const std::int64_t hi = corner + std::max<std::int64_t>(across, 0) + std::max<std::int64_t>(down, 0);
      if (lo >= 0) continue;
      if (hi < 0) return empty;
      if (lo < INT32_MIN || hi > INT32_MAX) return wide;
      const auto dx = static_cast<std::uint32_t>(e.dx);
      row[count] = (vu)lanes * dx + static_cast<std::uint32_t>(corner);
      dx_span[count] = vu{} + dx * kLanes;
      dy[count] = vu{} + static_cast<std::uint32_t>(e.dy);
      ++count;
    }
    for (int i = count; i < 4; ++i) row[i] = dx_span[i] = dy[i] = vu{};
    return fits;
  }
  void next_row() {
    for (int i = 0; i < 4; ++i) row[i] += dy[i];
  }
  // The covered lanes, of the first n, of the span whose edge values are w; steps w on
  // to the next span.
  unsigned span(vu* w, int n) const {
    vu outside{};
    for (int i = 0; i < 4; ++i) {
      outside |= w[i];
      w[i] += dx_span[i];
    }
    return ~sign_mask((vi)outside) & ((1u << n) - 1u);
  }
};

// Polygon stipple (§ 3.5.5) of row y in lane order: bit i for the columns x with
// x mod 32 = i (the pattern's bytes hold their leftmost pixel in the high bit).
inline std::uint32_t stipple_row(const std::uint8_t* pattern, int y) {
  std::uint32_t v;
  std::memcpy(&v, pattern + (y & 31) * 4, 4);
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  return ((v >> 4) & 0x0F0F0F0Fu) | ((v & 0x0F0F0F0Fu) << 4);
}
// The stipple's bits for the kLanes columns from x on, lane l in bit l.
inline unsigned stipple_lanes(std::uint32_t row, int x) {
  const std::uint64_t twice = static_cast<std::uint64_t>(row) | (static_cast<std::uint64_t>(row) << 32);
  return static_cast<unsigned>(twice >> (x & 31)) & ((1u << kLanes) - 1u);
}

// raster/coverage.hpp's arithmetic per lane, in the same operations and order. Vector
// compares select as std::min and std::max do, NaN included.
inline vf saturate_v(vf v) {
  v = v < 0.0f ? vf{} : v;        // std::max(v, 0.0f)
  return 1.0f < v ? vf{} + 1.0f : v;  // std::min(v, 1.0f)
}
inline vf fabs_v(vf v) { return (vf)((vu)v & 0x7FFFFFFFu); }

// The coverage inputs of an antialiased primitive, broadcast like PlaneV.
struct CoverageV {
  CoverageKind kind = CoverageKind::none;
  PlaneV coord[4], oow;
  const EdgePrimitive* prim = nullptr;
  // Polygons: the edges moved in so that E >= 0 where the pixel's whole square is
  // inside the edge. polygon_coverage()'s test 2 * E_centre >= |dx| + |dy| (E_centre
  // without the widening half_pixel_reach) is E_centre >= ceil((|dx| + |dy|) / 2).
  std::array<EdgeFunction, 4> inner;

  void set_inner(const EdgePrimitive& p) {
    for (int i = 0; i < p.edge_count; ++i) {
      const EdgeFunction& e = p.edge[static_cast<std::size_t>(i)];
      const std::int64_t reach = std::abs(e.dx) + std::abs(e.dy);
      inner[static_cast<std::size_t>(i)] = {e.c - half_pixel_reach(e) - (reach + 1) / 2, e.dx, e.dy};
    }
  }
  bool square_inside(int x, int y) const {
    for (int i = 0; i < prim->edge_count; ++i) {
      const EdgeFunction& e = inner[static_cast<std::size_t>(i)];
      if (e.c + e.dx * x + e.dy * y < 0) return false;
    }
    return true;
  }
};

// apply_coverage for the live lanes of pixels (xs, ys) at plane coordinates (fx, r):
// returns each lane's coverage and takes the discarded fragments out of `live`.
// Polygons: a pixel square inside every edge has coverage 1 (polygon() of it is the
// whole square); only the others are clipped, lane by lane. `inside`: when `known`, the
// lanes whose squares are inside (the walk's BoxEdges of CoverageV::inner), else unknown.
__attribute__((noinline)) inline vf coverage_lanes(const CoverageV& cv, vf fx, vf r, vi xs, vi ys, vi& live,
                                                   bool row, bool known, unsigned inside) {
  const vf one = vf{} + 1.0f;
  if (cv.kind == CoverageKind::polygon) {
    const EdgePrimitive& prim = *cv.prim;
    // A span of one row (xs consecutive) lies inside when both of its end lanes do: the
    // edges are linear along the row.
    if (row && !known && cv.square_inside(xs[0], ys[0]) && cv.square_inside(xs[kLanes - 1], ys[0])) return one;
    vf cov = one;
    for (int l = 0; l < kLanes; ++l) {
      if (!live[l]) continue;
      if (known ? (inside >> l & 1u) != 0 : cv.square_inside(xs[l], ys[l])) continue;
      const float c = prim.edge_count == 3 ? coverage_detail::polygon<3>(prim, xs[l], ys[l])
                                           : coverage_detail::polygon<4>(prim, xs[l], ys[l]);
      if (!(c > 0.0f)) live[l] = 0;
      cov[l] = c;
    }
    return cov;
  }
  const vf wc = 1.0f / at(cv.oow, fx, r);
  vf c[4];
  for (int k = 0; k < 4; ++k) c[k] = at(cv.coord[k], fx, r) * wc;
  if (cv.kind == CoverageKind::line) {
    const vf across = saturate_v(c[1] - fabs_v(c[0]));
    const vf along = saturate_v(c[3] - fabs_v(c[2]));
    return across * along;
  }
  const vf d = c[0] * c[0] + c[1] * c[1];
  live &= !(c[3] < d);
  const vf ramp = (1.0f / (c[3] - c[2])) * (c[3] - d);
  return c[2] >= d ? ramp : one;
}

// Only the shaded walks' unit (MGL_SPAN_PART 3, span_walks.inl) shades; the plain walks
// see ShadeLanes's interface alone, so that they neither compile nor depend on it.
#if MGL_SPAN_PART == 3
#include "fragment/shade_lanes.inl"
#else
struct Vec4V {
  vf c[4];
};
struct ShadeLanes {
  void init(const fragment::ShadeState&, const fragment::Interpolants&) {}
  Vec4V run(vf, vf, vi) const { return {}; }
};
#endif

// What a walk computes for a span of kLanes fragments, with what the common loop reads
// copied from the state and the primitive first: the framebuffer stores could alias
// them, which would reload them for every span. What only the rare paths read (the
// alpha and stencil tests, the logic op, the stipple pattern) is read through `state`,
// whose choices validation derived (fragment::derive_choices). Blend: 0 off, 1 any
// blend state, 2 fragment::is_alpha_blend().
template <int DepthMode, int Blend, bool ColorSum, bool Shaded>
struct Shader {
  const fragment::RasterState* state;
  static constexpr bool Depth = DepthMode != 0;
  PlaneV z_plane, oow_plane;
  PlaneV color_planes[4], secondary_planes[3];
  // The colour sum adds secondary_planes (plain walks only: shading adds it itself).
  static constexpr bool color_sum = ColorSum && !Shaded;
  float z_offset;
  // The depth buffer's bits (16, 24 or 32): a dynamic parameter, 24 the common case.
  int depth_bits;
  GLenum depth_func;
  bool depth_write;
  fragment::BlendSnapshot blend_state;  // Blend 1 only
  bool saturate_add;  // fragment::is_saturate_add(blend_state)
  std::uint32_t write_mask;
  bool reads_dst;  // reads_destination()
  // The alpha test, the stencil test or the logic op (dynamic parameters, which can kill
  // a fragment after its colour is known or replace blending), or an occlusion query to
  // count for: shade() then runs § 4.1's stages in order out of line (shade_tested), so
  // that the common loop stays as small as it was without them (lines took 21 % longer
  // with them inline: the instruction cache, not the instruction count, 8 % more).
  bool tested;
  // Which of them are on (the first branches of shade_tested, read from here rather than
  // through `state`: quads_stencil's shade_tested 210 -> 209 instructions a span).
  bool alpha_test, stencil, logic;
  // Flat colours (and quads at one depth) are the common case of large primitives.
  bool color_constant, z_constant;
  vu constant_src;
  vi constant_z;
  // 1/w constant over the primitive (no perspective in the projection): its reciprocal
  // is taken once, not per span. Plane coordinates are >= 0, so a constant plane has the
  // same bits at every pixel, its zeros' signs included.
  bool oow_constant;
  vf constant_wc;
  // Dynamic parameters (no key bit): antialiasing coverage and the polygon stipple
  // (state->polygon_stipple).
  CoverageV cov;
  bool stipple;
  // An occlusion query's counter, and the fragments of this walk that passed: added
  // once, when the walk's shader goes away.
  std::atomic<std::uint64_t>* samples;
  mutable std::uint64_t passed = 0;
  // Texturing, the colour sum and fog (Shaded: the draw has a ShadeState).
  ShadeLanes shading;

  __attribute__((always_inline)) Shader(const fragment::RasterState& s, const EdgePrimitive& prim) : state(&s) {
    const fragment::RasterChoices& choices = s.choices;
    samples = fragment::samples_counter(s);
    depth_bits = choices.depth_bits;
    const fragment::Interpolants& in = prim.interp;
    cov.kind = prim.coverage.kind;
    if (cov.kind != CoverageKind::none) {
      for (int k = 0; k < 4; ++k) cov.coord[k] = PlaneV(prim.coverage.coord[static_cast<std::size_t>(k)]);
      cov.oow = PlaneV(prim.coverage.oow);
      cov.prim = &prim;
      if (cov.kind == CoverageKind::polygon) cov.set_inner(prim);
    }
    stipple = prim.polygon_stipple;
    z_plane = PlaneV(in.z);
    oow_plane = PlaneV(in.oow);
    z_offset = in.z_offset;
    // (Shading computes the colours itself.)
    if constexpr (!Shaded)
      for (int k = 0; k < 4; ++k) color_planes[k] = PlaneV(in.varying[static_cast<std::size_t>(kVaryingColorR + k)]);
    if constexpr (color_sum)
      for (int k = 0; k < 3; ++k)
        secondary_planes[k] = PlaneV(in.varying[static_cast<std::size_t>(kVaryingSecondaryR + k)]);
    depth_func = s.depth_func;
    depth_write = s.depth_write;
    if constexpr (Blend == 1) {
      blend_state = s.blend;
      saturate_add = choices.saturate_add;
    }
    write_mask = s.color_write_mask;
    reads_dst = Blend != 0 || s.logic_op || write_mask != 0xFFFFFFFFu;
    alpha_test = s.alpha.enabled;
    stencil = s.stencil.enabled;
    logic = s.logic_op;
    tested = choices.tested || samples != nullptr;
    if constexpr (Shaded) shading.init(*s.shade.state, in);
    color_constant = !Shaded && constant(in.oow) && cov.kind == CoverageKind::none;
    for (int k = 0; k < (color_sum ? kVaryingSecondaryB + 1 : kVaryingColorA + 1); ++k)
      color_constant = color_constant && constant(in.varying[static_cast<std::size_t>(k)]);
    z_constant = constant(in.z);
    const vf lanes = lane_index();
    oow_constant = constant(in.oow);
    constant_wc = oow_constant ? 1.0f / at(oow_plane, lanes, vf{}) : vf{};
    constant_src = color_constant ? span_color(color_planes, secondary(), reciprocal_w(lanes, vf{}), lanes, vf{})
                                  : vu{};
    constant_z = Depth && z_constant ? depth_fixed(at(z_plane, lanes, vf{}) + z_offset) : vi{};
  }

  Shader(const Shader&) = delete;
  Shader& operator=(const Shader&) = delete;
  ~Shader() {
    if (samples && passed) samples->fetch_add(passed, std::memory_order_relaxed);
  }
  // The live lanes pass every test: counted when a query is active.
  __attribute__((always_inline)) void count(vi live) const {
    if (samples) passed += static_cast<unsigned>(std::popcount(sign_mask(live)));
  }

  // The planes the colour sum adds, null without it.
  __attribute__((always_inline)) const PlaneV* secondary() const { return color_sum ? secondary_planes : nullptr; }
  // 1 / the interpolated 1/w at (fx, r).
  __attribute__((always_inline)) vf reciprocal_w(vf fx, vf r) const {
    return oow_constant ? constant_wc : 1.0f / at(oow_plane, fx, r);
  }
  // Window depth z in the depth buffer's format. Bits: the format when the caller is
  // compiled for one (16, 24 or 32), else 0 and depth_bits decides.
  template <int Bits = 0>
  __attribute__((always_inline)) vi depth_fixed(vf z) const {
    const int bits = Bits ? Bits : depth_bits;
    if (bits == 24) [[likely]]
      return depth24(z);
    return bits == 16 ? depth16(z) : depth32(z);
  }
  // The window depth of the fragments at (fx, r), in the depth buffer's format.
  template <int Bits = 0>
  __attribute__((always_inline)) vi depth(vf fx, vf r) const {
    return z_constant ? constant_z : depth_fixed<Bits>(at(z_plane, fx, r) + z_offset);
  }
  template <int Bits = 0>
  __attribute__((always_inline)) vi depth_test(vi incoming, vi stored) const {
    if ((Bits ? Bits : depth_bits) == 32) [[unlikely]]
      return depth_passes_v<DepthMode>(depth_func, incoming ^ INT32_MIN, stored ^ INT32_MIN);
    return depth_passes_v<DepthMode>(depth_func, incoming, stored);
  }
  // The coverage of the live lanes (1 without antialiasing); takes the fragments it
  // discards out of `live`. Before the depth test: a discarded fragment writes no depth.
  // `row`: the lanes are consecutive pixels of one row.
  // `known`: `inside` holds the lanes whose pixel squares are inside a polygon.
  __attribute__((always_inline)) vf coverage(vf fx, vf r, vi xs, vi ys, vi& live, bool row, bool known = false,
                                             unsigned inside = 0) const {
    if (cov.kind == CoverageKind::none) return vf{} + 1.0f;
    if (known && (sign_mask(live) & ~inside) == 0) return vf{} + 1.0f;
    return coverage_lanes(cov, fx, r, xs, ys, live, row, known, inside);
  }
  // Whether color() reads `dst`: not when it replaces every byte.
  __attribute__((always_inline)) bool reads_destination() const { return reads_dst; }
  // The fragments' colours (fragment::fragment_color): interpolated, with alpha times
  // the coverage, as RGBA8.
  __attribute__((always_inline)) vu source(vf fx, vf r, vf coverage, vi live) const {
    if constexpr (Shaded) {
      // shade() computes the colour (the colour sum included), then coverage multiplies its alpha.
      Vec4V c = shading.run(fx, r, live);
      if (cov.kind != CoverageKind::none) c.c[3] = c.c[3] * coverage;
      return pack_unorm8(c.c[0], c.c[1], c.c[2], c.c[3]);
    }
    return color_constant ? constant_src
                          : span_color(color_planes, secondary(), reciprocal_w(fx, r), fx, r,
                                                              cov.kind != CoverageKind::none ? &coverage : nullptr);
  }
  // The colours to write over `dst`: blended or through the logic op, through the
  // write mask.
  template <bool Logic = true>
  __attribute__((always_inline)) vu finish(vu src, vu dst) const {
    if constexpr (Blend == 1) src = saturate_add ? blend_saturate_add(src, dst) : blend(blend_state, src, dst);
    if constexpr (Blend == 2) src = blend_alpha(src, dst);
    if constexpr (Logic)
      if (logic) src = logic_op(state->logic_op_mode, src, dst);
    return (src & write_mask) | (dst & ~write_mask);
  }
  // Without the logic op (shade()'s common path).
  __attribute__((always_inline)) vu color(vf fx, vf r, vu dst, vf coverage, vi live) const {
    return finish<false>(source(fx, r, coverage, live), dst);
  }
};

// The buffers under kLanes consecutive pixels from column x of a row, n of them inside
// the walk: the whole span is loaded and stored, unchanged lanes with their old values.
// The rows, not the pixels' addresses, so that building one costs nothing where only
// the out-of-line shade_tested() would read the stencil row (null without a stencil test).
struct RowPixels {
  std::uint32_t* color_row;
  std::uint32_t* depth_row;
  std::uint8_t* stencil_row;
  int x, n;
  vu load_color(bool) const { return load<vu>(color_row + x, n); }
  void store_color(vi live, vu v, vu old) const { store(color_row + x, live ? v : old, n); }
  vi load_depth() const { return load<vi>(depth_row + x, n); }
  void store_depth(vi live, vi v, vi old) const { store(depth_row + x, live ? v : old, n); }
  vi load_stencil() const {
    if (n == kLanes) return widen_bytes(stencil_row + x);
    vi v{};
    for (int l = 0; l < n; ++l) v[l] = stencil_row[x + l];
    return v;
  }
  void store_stencil(vi v) const {
    if (n == kLanes) return narrow_bytes(v, stencil_row + x);
    for (int l = 0; l < n; ++l) stencil_row[x + l] = static_cast<std::uint8_t>(v[l]);
  }
};

// n <= kLanes fragments gathered from anywhere in the tile, each its own pixel: only
// the live lanes are written.
struct GatheredPixels {
  std::uint32_t* color[kLanes];
  std::uint32_t* depth[kLanes];
  std::uint8_t* stencil[kLanes];
  int n;
  vu load_color(bool needed) const {
    vu v{};
    if (needed)
      for (int l = 0; l < n; ++l) v[l] = *color[l];
    return v;
  }
  void store_color(vi live, vu v, vu) const {
    for (int l = 0; l < n; ++l)
      if (live[l]) *color[l] = v[l];
  }
  vi load_depth() const {
    vi v{};
    for (int l = 0; l < n; ++l) v[l] = static_cast<std::int32_t>(*depth[l]);
    return v;
  }
  void store_depth(vi live, vi v, vi) const {
    for (int l = 0; l < n; ++l)
      if (live[l]) *depth[l] = static_cast<std::uint32_t>(v[l]);
  }
  vi load_stencil() const {
    vi v{};
    for (int l = 0; l < n; ++l) v[l] = *stencil[l];
    return v;
  }
  void store_stencil(vi v) const {
    for (int l = 0; l < n; ++l) *stencil[l] = static_cast<std::uint8_t>(v[l]);
  }
};

// What shade_tested() reads `px` through: a copy of a RowPixels, made in memory on that
// branch only, so that the span loop keeps its rows and column in registers.
inline RowPixels tested_pixels(const RowPixels& px) { return px; }
inline const GatheredPixels& tested_pixels(const GatheredPixels& px) { return px; }

// The fragment pipeline of § 4.1 for the live lanes of `px`, after coverage, with the
// alpha test, the stencil test or the logic op: the alpha test, stencil and depth tests,
// blending or the logic op, the masks (fragment/stages.hpp, as fragment::write_fragment
// runs them). Without the alpha test the colours are computed after the tests, only
// for a span with a lane left: nothing before them reads the colour.
template <class S, class P>
__attribute__((noinline)) void shade_tested(const S& shader, const P& px, vi live, vf fx, vf r, vf coverage) {
  constexpr bool Depth = S::Depth;
  const fragment::RasterState& state = *shader.state;
  const bool alpha_test = shader.alpha_test;
  vu src{};
  if (alpha_test) {
    src = shader.source(fx, r, coverage, live);
    // Parenthesized: this walk's copy, not fragment::'s for the baseline, which argument-
    // dependent lookup would also find through AlphaSnapshot.
    live &= (alpha_passes<vi>)(state.alpha, src);
    if (!any_v(live)) return;
  }
  vi zi{}, stored{}, depth_pass = vi{} - 1;
  if constexpr (Depth) {
    zi = shader.depth(fx, r);
    stored = px.load_depth();
    depth_pass = shader.depth_test(zi, stored);
  }
  if (shader.stencil) {
    const fragment::StencilOps& ops = state.choices.stencil;
    vi s = px.load_stencil();
    live = (stencil_depth)(ops, live, s, depth_pass);  // this walk's copy, as alpha_passes
    // Operations that all keep leave the values as they are.
    if (ops.writes) px.store_stencil(s);
  } else {
    live &= depth_pass;
  }
  if (!any_v(live)) return;
  shader.count(live);
  if constexpr (Depth)
    if (shader.depth_write) px.store_depth(live, zi, stored);
  if (!alpha_test) src = shader.source(fx, r, coverage, live);
  const vu dst = px.load_color(shader.reads_destination());
  px.store_color(live, shader.finish(src, dst), dst);
}

// The same without those three: no later test can kill a fragment, so the depth test
// runs first and the colours are interpolated only if a lane passes it. DepthBits: the
// depth buffer's format when the walk is compiled for one, else 0 (Shader::depth_fixed).
template <int DepthBits = 0, class S, class P>
__attribute__((always_inline)) inline void shade(const S& shader, const P& px, vi live, vf fx, vf r, vf coverage) {
  if (shader.tested) [[unlikely]]
    return shade_tested(shader, tested_pixels(px), live, fx, r, coverage);
  if constexpr (S::Depth) {
    const vi zi = shader.template depth<DepthBits>(fx, r);
    const vi stored = px.load_depth();
    live &= shader.template depth_test<DepthBits>(zi, stored);
    if (!any_v(live)) return;
    if (shader.depth_write) px.store_depth(live, zi, stored);
  }
  const vu dst = px.load_color(shader.reads_destination());
  px.store_color(live, shader.color(fx, r, dst, coverage, live), dst);
}

// walk()'s rows, with the 32-bit coverage of BoxEdges (Fits) or the 64-bit coverage(),
// for the depth format DepthBits (0: any, Shader::depth_bits).
template <bool Fits, int DepthBits, class S>
__attribute__((always_inline)) inline void walk_rows(const S& shader, const EdgePrimitive& prim, BoxEdges& box,
                                                     Framebuffer& fb, int x0, int x1, int y0, int y1) {
  constexpr bool Depth = S::Depth;
  const int edge_count = prim.edge_count;
  std::int64_t edge_dx[4];
  if constexpr (!Fits)
    for (int i = 0; i < edge_count; ++i) edge_dx[i] = prim.edge[static_cast<std::size_t>(i)].dx;
  const int height = fb.height();
  const vf lanes = lane_index();
  const vi bits = lane_bits();
  // Smooth polygons: the lanes whose whole pixel square is inside (coverage 1), from
  // the edges moved in (CoverageV::inner), when they fit in 32 bits over the box.
  BoxEdges inner;
  BoxEdges::Fit inner_fit = BoxEdges::wide;
  if (shader.cov.kind == CoverageKind::polygon)
    inner_fit = inner.init(shader.cov.inner.data(), edge_count, x0, x1, y0, y1);
  const bool inner_known = inner_fit != BoxEdges::wide;
  for (int y = y0; y < y1; ++y) {
    std::int64_t w[4];
    vu w32[4], w_inner[4] = {};
    if (inner_fit == BoxEdges::fits) {
      for (int i = 0; i < 4; ++i) w_inner[i] = inner.row[i];
      inner.next_row();
    }
    if constexpr (Fits) {
      for (int i = 0; i < 4; ++i) w32[i] = box.row[i];
      box.next_row();
    } else {
      for (int i = 0; i < edge_count; ++i) {
        const EdgeFunction& e = prim.edge[static_cast<std::size_t>(i)];
        w[i] = e.c + e.dx * x0 + e.dy * y;
      }
    }
    const vf r = vf{} + static_cast<float>(height - 1 - y);
    std::uint32_t* const color_row = fb.color_row(y);
    std::uint32_t* const depth_row = Depth ? fb.depth_row(y) : nullptr;
    std::uint8_t* const stencil_row = shader.stencil ? fb.stencil_row(y) : nullptr;
    const std::uint32_t stipple = shader.stipple ? stipple_row(shader.state->polygon_stipple.data(), y) : ~0u;
    const vi ys = vi{} + y;
    for (int step = x0; step < x1; step += kLanes) {
      int n = std::min(kLanes, x1 - step);
      unsigned mask;
      if constexpr (Fits) {
        mask = box.span(w32, n);
      } else {
        mask = coverage(edge_dx, edge_count, w, n);
        for (int i = 0; i < edge_count; ++i) w[i] += edge_dx[i] * kLanes;
      }
      unsigned inside = inner_fit == BoxEdges::fits ? inner.span(w_inner, n) : 0u;
      if (!mask) continue;
      // A short last span is moved left to end at x1, over pixels of the previous one
      // (not live here), so that it is loaded and stored whole: lane by lane copies of
      // short spans cost more than the span's shading (small triangles).
      int x = step;
      if (n < kLanes && x1 - x0 >= kLanes) {
        x = x1 - kLanes;
        mask <<= kLanes - n;
        inside <<= kLanes - n;
        n = kLanes;
      }
      if (shader.stipple) {
        mask &= stipple_lanes(stipple, x);
        if (!mask) continue;
      }
      vi live = (bits & static_cast<int>(mask)) != 0;
      const vf fx = static_cast<float>(x) + lanes;
      const vf coverage = shader.coverage(fx, r, x + lane_ints(), ys, live, true, inner_known, inside);
      shade<DepthBits>(shader, RowPixels{color_row, depth_row, stencil_row, x, n}, live, fx, r, coverage);
    }
  }
}

template <int DepthMode, int Blend, bool ColorSum, bool Shaded>
void walk(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1, int y0, int y1) {
  BoxEdges box;
  const BoxEdges::Fit fit = box.init(prim, x0, x1, y0, y1);
  if (fit == BoxEdges::empty) return;
  const Shader<DepthMode, Blend, ColorSum, Shaded> shader(state, prim);
  // The common 24-bit depth buffer has its own copy of the rows (the format's tests out
  // of the span loop: quads_flat's walk 83.5 M -> 75.9 M instructions a frame); other
  // formats, and edges too long for 32 bits, share one that tests it per span.
  if (fit != BoxEdges::fits) return walk_rows<false, 0>(shader, prim, box, fb, x0, x1, y0, y1);
  if constexpr (DepthMode != 0)
    if (shader.depth_bits == 24) return walk_rows<true, 24>(shader, prim, box, fb, x0, x1, y0, y1);
  walk_rows<true, 0>(shader, prim, box, fb, x0, x1, y0, y1);
}

// Fragments of one primitive gathered from anywhere in the tile, kLanes at a time,
// and shaded together: the pixels of a steep line, one or two per row.
struct Gathered {
  std::int32_t x[kLanes] = {}, y[kLanes] = {};
  int n = 0;
};

// Shades the n <= kLanes gathered fragments, each read from and written to its own pixel.
template <int DepthMode, int Blend, bool ColorSum, bool Shaded>
__attribute__((always_inline)) inline void shade_gathered(const Shader<DepthMode, Blend, ColorSum, Shaded>& shader,
                                                          Framebuffer& fb, const Gathered& g) {
  const int n = g.n;
  vi xs, ys;
  std::memcpy(&xs, g.x, sizeof xs);
  std::memcpy(&ys, g.y, sizeof ys);
  const vf fx = __builtin_convertvector(xs, vf);
  const vf r = __builtin_convertvector((fb.height() - 1) - ys, vf);
  vi live = lane_ints() < n;
  const vf coverage = shader.coverage(fx, r, xs, ys, live, false);
  if (!any_v(live)) return;
  GatheredPixels px;
  px.n = n;
  for (int l = 0; l < n; ++l) {
    px.color[l] = fb.color_row(g.y[l]) + g.x[l];
    if constexpr (DepthMode != 0) px.depth[l] = fb.depth_row(g.y[l]) + g.x[l];
  }
  if (shader.stencil) [[unlikely]]
    for (int l = 0; l < n; ++l) px.stencil[l] = fb.stencil_row(g.y[l]) + g.x[l];
  shade(shader, px, live, fx, r, coverage);
}

// The walk of thin primitives (row_spans.hpp): only the covered pixels, along the
// longer side of [x0, x1) x [y0, y1). Along rows, runs of kLanes go straight from the
// row like the spans of walk(); the pixels left over, and those of column runs, are
// gathered from several runs into one vector of fragments. Every lane computes what it
// would compute in walk(), and the pixels of one primitive are distinct, so the order
// of their writes does not matter.
template <int DepthMode, int Blend, bool ColorSum, bool Shaded>
void walk_thin(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1, int y0,
               int y1) {
  constexpr bool Depth = DepthMode != 0;
  const Shader<DepthMode, Blend, ColorSum, Shaded> shader(state, prim);
  Gathered g;
  // The rows (columns) of a quad at least a pixel across are consecutive, so its walk
  // ends at the first empty one after a run; a triangle's are not (a smooth line's half,
  // a sliver narrowing to a point, passes between the centres of a row and covers some
  // of the next), so its walk goes on to the box's end.
  const bool runs_consecutive = prim.edge_count == 4;
  bool seen = false;
  if (y1 - y0 > x1 - x0) {
    RowSpans<4> columns(prim, x0, true);  // (a triangle's fourth edge is inside everywhere)
    for (int x = x0; x < x1; ++x, columns.next()) {
      int lo, hi;
      columns.span(y0, y1, lo, hi);
      if (lo >= hi) {
        if (seen && runs_consecutive) break;
        continue;
      }
      seen = true;
      for (int y = lo; y < hi; ++y) {
        if (shader.stipple && !(stipple_row(shader.state->polygon_stipple.data(), y) >> (x & 31) & 1u)) continue;
        g.x[g.n] = x;
        g.y[g.n] = y;
        if (++g.n == kLanes) {
          shade_gathered(shader, fb, g);
          g.n = 0;
        }
      }
    }
  } else {
    RowSpans<4> rows(prim, y0);
    const int height = fb.height();
    const vf lanes = lane_index();
    for (int y = y0; y < y1; ++y, rows.next()) {
      int lo, hi;
      rows.span(x0, x1, lo, hi);
      if (lo >= hi) {
        if (seen && runs_consecutive) break;
        continue;
      }
      seen = true;
      int x = lo;
      const std::uint32_t stipple = shader.stipple ? stipple_row(shader.state->polygon_stipple.data(), y) : ~0u;
      if (hi - x >= kLanes) {
        const vf r = vf{} + static_cast<float>(height - 1 - y);
        std::uint32_t* const color_row = fb.color_row(y);
        std::uint32_t* const depth_row = Depth ? fb.depth_row(y) : nullptr;
        std::uint8_t* const stencil_row = shader.stencil ? fb.stencil_row(y) : nullptr;
        const vi ys = vi{} + y;
        for (; hi - x >= kLanes; x += kLanes) {
          const vf fx = static_cast<float>(x) + lanes;
          vi live = vi{} - 1;
          if (shader.stipple) live = (lane_bits() & static_cast<int>(stipple_lanes(stipple, x))) != 0;
          const vf coverage = shader.coverage(fx, r, x + lane_ints(), ys, live, true);
          if (!any_v(live)) continue;
          shade(shader, RowPixels{color_row, depth_row, stencil_row, x, kLanes}, live, fx, r, coverage);
        }
      }
      for (; x < hi; ++x) {
        if (!(stipple >> (x & 31) & 1u)) continue;
        g.x[g.n] = x;
        g.y[g.n] = y;
        if (++g.n == kLanes) {
          shade_gathered(shader, fb, g);
          g.n = 0;
        }
      }
    }
  }
  if (g.n) shade_gathered(shader, fb, g);
}

// The walk of small primitives (a few pixels, the common triangle of a dense mesh): the
// covered pixels of the whole box are tested one by one and shaded kLanes at a time,
// where walk() would shade a mostly empty span per row. Coverage is walk()'s (every edge
// >= 0 at the centre) and every lane computes what it would compute there.
constexpr int kSmallArea = 8 * kLanes;

template <int DepthMode, int Blend, bool ColorSum, bool Shaded>
void walk_small(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1, int y0,
                int y1) {
  // (x1 - x0) * (y1 - y0) <= kSmallArea: walk_filled's choice.
  const int edge_count = prim.edge_count;
  std::int32_t xs[kSmallArea], ys[kSmallArea];
  int n = 0;
  BoxEdges box;
  const BoxEdges::Fit fit = box.init(prim, x0, x1, y0, y1);
  if (fit == BoxEdges::empty) return;
  if (fit == BoxEdges::fits) {
    for (int y = y0; y < y1; ++y, box.next_row()) {
      vu w[4];
      for (int i = 0; i < 4; ++i) w[i] = box.row[i];
      for (int x = x0; x < x1; x += kLanes)
        for (unsigned m = box.span(w, std::min(kLanes, x1 - x)); m; m &= m - 1) {
          xs[n] = x + std::countr_zero(m);
          ys[n] = y;
          ++n;
        }
    }
  } else {
    for (int y = y0; y < y1; ++y) {
      std::int64_t w[4];
      for (int i = 0; i < edge_count; ++i) {
        const EdgeFunction& e = prim.edge[static_cast<std::size_t>(i)];
        w[i] = e.c + e.dx * x0 + e.dy * y;
      }
      for (int x = x0; x < x1; ++x) {
        std::int64_t inside = 0;
        for (int i = 0; i < edge_count; ++i) {
          inside |= w[i];
          w[i] += prim.edge[static_cast<std::size_t>(i)].dx;
        }
        if (inside < 0) continue;
        xs[n] = x;
        ys[n] = y;
        ++n;
      }
    }
  }
  if (prim.polygon_stipple) {
    int kept = 0;
    for (int i = 0; i < n; ++i)
      if (stipple_row(state.polygon_stipple.data(), ys[i]) >> (xs[i] & 31) & 1u) {
        xs[kept] = xs[i];
        ys[kept] = ys[i];
        ++kept;
      }
    n = kept;
  }
  if (!n) return;
  const Shader<DepthMode, Blend, ColorSum, Shaded> shader(state, prim);
  Gathered part;
  for (int first = 0; first < n; first += kLanes) {
    part.n = std::min(kLanes, n - first);
    for (int l = 0; l < part.n; ++l) {
      part.x[l] = xs[first + l];
      part.y[l] = ys[first + l];
    }
    shade_gathered(shader, fb, part);
  }
}

// Filled primitives: walk_small for small boxes, walk() otherwise.
template <int DepthMode, int Blend, bool ColorSum, bool Shaded>
void walk_filled(const fragment::RasterState& state, const EdgePrimitive& prim, Framebuffer& fb, int x0, int x1, int y0,
                 int y1) {
  if ((x1 - x0) * (y1 - y0) <= kSmallArea)
    return walk_small<DepthMode, Blend, ColorSum, Shaded>(state, prim, fb, x0, x1, y0, y1);
  walk<DepthMode, Blend, ColorSum, Shaded>(state, prim, fb, x0, x1, y0, y1);
}

using WalkFn = void (*)(const fragment::RasterState&, const EdgePrimitive&, Framebuffer&, int, int, int, int);

// The specializations, indexed by the state key (fragment::RasterChoices::walk_key,
// derived at validation): depth mode (bits 0-1) and blend (Key / 4) up to kPlainKeys; then the colour sum's four walks, on any depth function
// (depth mode 3) or none and any blend state (blend 1) or none, which compute what the
// specialized ones would (a rare state: one walk each instead of a copy of every key);
// after them the shaded walks (texturing or fog: fragment/shade_lanes.inl, which adds
// the secondary colour itself) by the plain key. Stipple, coverage, the alpha and
// stencil tests, the logic op and the depth format are dynamic parameters of the same
// code. Every varying is perspective-correct, as llvmpipe interpolates them whatever
// GL_PERSPECTIVE_CORRECTION_HINT says.
inline constexpr int kPlainKeys = fragment::kPlainWalkKeys, kColorSumKeys = 4, kShadedKeys = 12;
inline constexpr int kUnshadedKeys = kPlainKeys + kColorSumKeys;
template <bool Thin, int Key>
constexpr WalkFn walk_for_key() {
  if constexpr (Key >= kUnshadedKeys) {
    constexpr int K = Key - kUnshadedKeys;
    if constexpr (Thin)
      return &walk_thin<(K & 3), K / 4, false, true>;
    else
      return &walk_filled<(K & 3), K / 4, false, true>;
  } else if constexpr (Key >= kPlainKeys) {
    constexpr int C = Key - kPlainKeys;
    if constexpr (Thin)
      return &walk_thin<(C & 1) ? 3 : 0, (C & 2) ? 1 : 0, true, false>;
    else
      return &walk_filled<(C & 1) ? 3 : 0, (C & 2) ? 1 : 0, true, false>;
  } else if constexpr (Thin) {
    return &walk_thin<(Key & 3), Key / 4, false, false>;
  } else {
    return &walk_filled<(Key & 3), Key / 4, false, false>;
  }
}
template <bool Thin, int First, int... Keys>
constexpr std::array<WalkFn, sizeof...(Keys)> make_table(std::integer_sequence<int, Keys...>) {
  return {walk_for_key<Thin, First + Keys>()...};
}

