#include "texture/fxt1.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

namespace mgl::fxt1 {

namespace {

// ---- Bits of a block ------------------------------------------------------------------

struct Block {
  std::uint32_t w[4];
  explicit Block(const std::uint8_t* b) {
    for (int i = 0; i < 4; ++i)
      w[i] = std::uint32_t(b[4 * i]) | std::uint32_t(b[4 * i + 1]) << 8 | std::uint32_t(b[4 * i + 2]) << 16 |
             std::uint32_t(b[4 * i + 3]) << 24;
  }
  // `n` bits (n <= 25) from bit `pos` of the 128, crossing word boundaries.
  std::uint32_t bits(int pos, int n) const {
    const int word = pos / 32, shift = pos % 32;
    std::uint64_t v = w[word];
    if (word < 3) v |= std::uint64_t(w[word + 1]) << 32;
    return std::uint32_t(v >> shift) & ((1u << n) - 1);
  }
};

// 5 and 6 bits to 8, rounded to nearest (Mesa's _rgb_scale_5 / _rgb_scale_6 tables).
constexpr std::uint8_t up5(std::uint32_t c) { return std::uint8_t(((c & 31) * 255 + 15) / 31); }
constexpr std::uint8_t up6(std::uint32_t c5, std::uint32_t low) {
  return std::uint8_t(((((c5 & 31) << 1) | (low & 1)) * 255 + 31) / 63);
}
constexpr std::uint8_t lerp(int n, int t, int c0, int c1) { return std::uint8_t(((n - t) * c0 + t * c1 + n / 2) / n); }

void set(std::uint8_t* rgba, int r, int g, int b, int a) {
  rgba[0] = std::uint8_t(r);
  rgba[1] = std::uint8_t(g);
  rgba[2] = std::uint8_t(b);
  rgba[3] = std::uint8_t(a);
}

// Each mode's colour `i` (the texel's index) of the block's left or right half.
void decode_hi(const Block& k, bool /*right*/, int i, std::uint8_t* rgba) {
  if (i == 7) return set(rgba, 0, 0, 0, 0);
  const int b0 = up5(k.bits(96, 5)), g0 = up5(k.bits(101, 5)), r0 = up5(k.bits(106, 5));
  const int b1 = up5(k.bits(111, 5)), g1 = up5(k.bits(116, 5)), r1 = up5(k.bits(121, 5));
  if (i == 0) return set(rgba, r0, g0, b0, 255);
  if (i == 6) return set(rgba, r1, g1, b1, 255);
  set(rgba, lerp(6, i, r0, r1), lerp(6, i, g0, g1), lerp(6, i, b0, b1), 255);
}

void decode_chroma(const Block& k, bool /*right*/, int i, std::uint8_t* rgba) {
  const std::uint32_t c = k.bits(64 + 15 * i, 15);
  set(rgba, up5(c >> 10), up5(c >> 5), up5(c), 255);
}

void decode_mixed(const Block& k, bool right, int i, std::uint8_t* rgba) {
  const int base = right ? 94 : 64;  // colours 2 and 3, or 0 and 1
  const std::uint32_t c0b = k.bits(base, 5), c0g = k.bits(base + 5, 5), c0r = k.bits(base + 10, 5);
  const std::uint32_t c1b = k.bits(base + 15, 5), c1g = k.bits(base + 20, 5), c1r = k.bits(base + 25, 5);
  const std::uint32_t glsb = k.bits(right ? 126 : 125, 1);
  const std::uint32_t selb = k.bits(right ? 33 : 1, 1);
  if (k.bits(124, 1)) {
    // Three colours and transparent black.
    if (i == 3) return set(rgba, 0, 0, 0, 0);
    if (i == 0) return set(rgba, up5(c0r), up5(c0g), up5(c0b), 255);
    if (i == 2) return set(rgba, up5(c1r), up6(c1g, glsb), up5(c1b), 255);
    return set(rgba, (up5(c0r) + up5(c1r)) / 2, (up5(c0g) + up6(c1g, glsb)) / 2, (up5(c0b) + up5(c1b)) / 2, 255);
  }
  const int r0 = up5(c0r), g0 = up6(c0g, glsb ^ selb), b0 = up5(c0b);
  const int r1 = up5(c1r), g1 = up6(c1g, glsb), b1 = up5(c1b);
  if (i == 0) return set(rgba, r0, g0, b0, 255);
  if (i == 3) return set(rgba, r1, g1, b1, 255);
  set(rgba, lerp(3, i, r0, r1), lerp(3, i, g0, g1), lerp(3, i, b0, b1), 255);
}

// decode_mixed's four colours of a half at once (the block decoder's palette).
void mixed_palette(const Block& k, bool right, std::uint8_t (*p)[4]) {
  const int base = right ? 94 : 64;
  const std::uint32_t c0b = k.bits(base, 5), c0g = k.bits(base + 5, 5), c0r = k.bits(base + 10, 5);
  const std::uint32_t c1b = k.bits(base + 15, 5), c1g = k.bits(base + 20, 5), c1r = k.bits(base + 25, 5);
  const std::uint32_t glsb = k.bits(right ? 126 : 125, 1);
  const std::uint32_t selb = k.bits(right ? 33 : 1, 1);
  if (k.bits(124, 1)) {
    const int r0 = up5(c0r), g0 = up5(c0g), b0 = up5(c0b), r1 = up5(c1r), g1 = up6(c1g, glsb), b1 = up5(c1b);
    set(p[0], r0, g0, b0, 255);
    set(p[1], (r0 + r1) / 2, (g0 + g1) / 2, (b0 + b1) / 2, 255);
    set(p[2], r1, g1, b1, 255);
    set(p[3], 0, 0, 0, 0);
    return;
  }
  const int r0 = up5(c0r), g0 = up6(c0g, glsb ^ selb), b0 = up5(c0b);
  const int r1 = up5(c1r), g1 = up6(c1g, glsb), b1 = up5(c1b);
  set(p[0], r0, g0, b0, 255);
  for (int i = 1; i < 3; ++i) set(p[i], lerp(3, i, r0, r1), lerp(3, i, g0, g1), lerp(3, i, b0, b1), 255);
  set(p[3], r1, g1, b1, 255);
}

void decode_alpha(const Block& k, bool right, int i, std::uint8_t* rgba) {
  if (k.bits(124, 1)) {
    // Interpolated: colour 0 (left) or 2 (right) to colour 1.
    const int base = right ? 94 : 64;
    const int a0 = up5(k.bits(right ? 119 : 109, 5));
    const int b0 = up5(k.bits(base, 5)), g0 = up5(k.bits(base + 5, 5)), r0 = up5(k.bits(base + 10, 5));
    const int b1 = up5(k.bits(79, 5)), g1 = up5(k.bits(84, 5)), r1 = up5(k.bits(89, 5)), a1 = up5(k.bits(114, 5));
    if (i == 0) return set(rgba, r0, g0, b0, a0);
    if (i == 3) return set(rgba, r1, g1, b1, a1);
    return set(rgba, lerp(3, i, r0, r1), lerp(3, i, g0, g1), lerp(3, i, b0, b1), lerp(3, i, a0, a1));
  }
  if (i == 3) return set(rgba, 0, 0, 0, 0);
  const std::uint32_t c = k.bits(64 + 15 * i, 15);
  set(rgba, up5(c >> 10), up5(c >> 5), up5(c), up5(k.bits(109 + 5 * i, 5)));
}

// ---- The encoder ------------------------------------------------------------------------

constexpr int kTexels = 32;
using Texels = std::uint8_t[kTexels][4];

bool transparent_black(const std::uint8_t* t) { return (t[0] | t[1] | t[2] | t[3]) == 0; }

// C's (int32_t) of a float on x86-64 (cvttss2si): truncation, and INT32_MIN for NaN
// and anything out of range.
std::int32_t to_int32(float f) {
  if (!(f > -2147483904.0f && f < 2147483648.0f)) return INT32_MIN;
  return std::int32_t(f);
}

// The projection of texels onto the segment v0 -> v1, scaled to 0..nv (Mesa's MAKEIVEC
// and CALCCDOT): index = trunc(dot(texel, iv) + b), clamped.
struct Projection {
  float iv[4] = {0, 0, 0, 0};
  float b = 0.0f;
  int nv = 0, nc = 0;
  template <typename V0, typename V1>
  Projection(int nv_, int nc_, const V0* v0, const V1* v1) : nv(nv_), nc(nc_) {
    float d2 = 0.0f;
    for (int i = 0; i < nc; ++i) {
      iv[i] = float(v1[i] - v0[i]) * 1.0f;
      d2 += iv[i] * iv[i];
    }
    const float rd2 = float(nv) / d2;
    for (int i = 0; i < nc; ++i) {
      iv[i] *= 1.0f;
      b -= iv[i] * float(v0[i]);
      iv[i] *= rd2;
    }
    b = b * rd2 + 0.5f;
  }
  std::uint32_t index(const std::uint8_t* texel) const {
    float dot = 0.0f;
    for (int i = 0; i < nc; ++i) dot += float(texel[i]) * iv[i];
    const std::int32_t t = to_int32(dot + b);
    return std::uint32_t(t < 0 ? 0 : t > nv ? nv : t);
  }
};

// The header word pair: `head`, then 5-bit fields shifted in from the most significant
// end (Mesa builds it with FX64_SHL / FX64_OR32).
struct High {
  std::uint64_t v;
  explicit High(std::uint64_t head) : v(head) {}
  void push(std::uint32_t five) { v = (v << 5) | five; }
};

void store(std::uint8_t* dst, std::uint32_t w0, std::uint32_t w1, std::uint64_t hi) {
  const std::uint32_t w[4] = {w0, w1, std::uint32_t(hi), std::uint32_t(hi >> 32)};
  for (int i = 0; i < 4; ++i)
    for (int b = 0; b < 4; ++b) dst[4 * i + b] = std::uint8_t(w[i] >> (8 * b));
}

// The channel (of the first three) with the largest variance over 16 texels.
int widest_channel(const std::uint8_t (*in)[4]) {
  int best = 0;
  double maxvar = -1;
  const double teenth = 1.0 / 16;
  for (int i = 0; i < 3; ++i) {
    std::int32_t sx = 0, sx2 = 0;
    for (int k = 0; k < 16; ++k) {
      const std::int32_t t = in[k][i];
      sx += t;
      sx2 += t * t;
    }
    const double var = sx2 * teenth - sx * sx * teenth * teenth;
    if (maxvar < var) {
      maxvar = var;
      best = i;
    }
  }
  return best;
}

// Opaque block: MIXED with four colours per half, ends at the extremes of the half's
// widest channel.
void quantize_mixed0(const Texels in, std::uint8_t* dst) {
  std::uint8_t vec[4][3];
  std::uint32_t lo[2] = {0, 0};
  for (int half = 0; half < 2; ++half) {
    const std::uint8_t(*h)[4] = in + 16 * half;
    const int ch = widest_channel(h);
    int min_val = 2000, max_val = -1, min_k = 0, max_k = 0;
    for (int k = 0; k < 16; ++k) {
      const int t = h[k][ch];
      if (min_val > t) min_val = t, min_k = k;
      if (max_val < t) max_val = t, max_k = k;
    }
    std::uint8_t* v0 = vec[2 * half];
    std::uint8_t* v1 = vec[2 * half + 1];
    std::memcpy(v0, h[min_k], 3);
    std::memcpy(v1, h[max_k], 3);
    if (min_k == max_k) continue;
    const Projection p(3, 3, v0, v1);
    std::uint32_t bits = 0;
    for (int k = 15; k >= 0; --k) bits = (bits << 2) | p.index(h[k]);
    // The first colour's green LSB is implied by the index of texel 0 (bit 1), so the
    // ends swap, and the indices invert, when they disagree.
    if (((bits >> 1) & 1) != std::uint32_t(((v1[1] ^ v0[1]) >> 2) & 1)) {
      std::memcpy(v1, h[min_k], 3);
      std::memcpy(v0, h[max_k], 3);
      bits = ~bits;
    }
    lo[half] = bits;
  }
  High hi(8u | (vec[3][1] & 4u) | ((vec[1][1] >> 1) & 2u));
  for (int j = 3; j >= 0; --j)
    for (int i = 0; i < 3; ++i) hi.push(vec[j][i] >> 3);
  store(dst, lo[0], lo[1], hi.v);
}

// Opaque texels and transparent black: MIXED with alpha, three colours per half (ends
// at the darkest and brightest by R + G + B) and index 3 for transparent black.
void quantize_mixed1(const Texels in, std::uint8_t* dst) {
  std::uint8_t vec[4][3];
  std::uint32_t lo[2];
  for (int half = 0; half < 2; ++half) {
    const std::uint8_t(*h)[4] = in + 16 * half;
    int min_sum = 2000, max_sum = -1, min_k = 0, max_k = -1;
    for (int k = 0; k < 16; ++k) {
      if (transparent_black(h[k])) continue;
      const int sum = h[k][0] + h[k][1] + h[k][2];
      if (min_sum > sum) min_sum = sum, min_k = k;
      if (max_sum < sum) max_sum = sum, max_k = k;
    }
    std::uint8_t* v0 = vec[2 * half];
    std::uint8_t* v1 = vec[2 * half + 1];
    if (max_k == -1) {
      lo[half] = ~0u;
      std::memset(v0, 0, 3);
      std::memset(v1, 0, 3);
      continue;
    }
    lo[half] = 0;
    std::memcpy(v0, h[min_k], 3);
    std::memcpy(v1, h[max_k], 3);
    if (min_k == max_k) continue;  // every texel index 0, transparent black too (Mesa's)
    const Projection p(2, 3, v0, v1);
    std::uint32_t bits = 0;
    for (int k = 15; k >= 0; --k) bits = (bits << 2) | (transparent_black(h[k]) ? 3u : p.index(h[k]));
    lo[half] = bits;
  }
  High hi(9u | (vec[3][1] & 4u) | ((vec[1][1] >> 1) & 2u));
  for (int j = 3; j >= 0; --j)
    for (int i = 0; i < 3; ++i) hi.push(vec[j][i] >> 3);
  store(dst, lo[0], lo[1], hi.v);
}

// Translucent texels: ALPHA with interpolation. Each half's extremes by the sum of its
// channels (fewer channels while they coincide); the two closest extremes of the two
// halves merge into the shared colour 1, weighted by the halves' summed sums.
void quantize_alpha1(const Texels in, std::uint8_t* dst) {
  int min_k[2] = {0, 0}, max_k[2] = {0, 0};
  std::int32_t total[2] = {0, 0};
  for (int half = 0; half < 2; ++half) {
    const std::uint8_t(*h)[4] = in + 16 * half;
    for (int nc = 4; min_k[half] == max_k[half] && nc; --nc) {
      int min_sum = 2000, max_sum = -1;
      for (int k = 0; k < 16; ++k) {
        int sum = 0;
        for (int i = 0; i < nc; ++i) sum += h[k][i];
        if (min_sum > sum) min_sum = sum, min_k[half] = k;
        if (max_sum < sum) max_sum = sum, max_k[half] = k;
        total[half] += sum;
      }
    }
  }
  float tv[4][4];
  for (int i = 0; i < 4; ++i) {
    tv[0][i] = in[min_k[0]][i];
    tv[1][i] = in[max_k[0]][i];
    tv[2][i] = in[16 + min_k[1]][i];
    tv[3][i] = in[16 + max_k[1]][i];
  }
  int v1 = 0, v2 = 0;
  float err = 1e9f;
  for (int j1 = 0; j1 < 2; ++j1)
    for (int j2 = 2; j2 < 4; ++j2) {
      float e = 0.0f;
      for (int i = 0; i < 4; ++i) e += (tv[j1][i] - tv[j2][i]) * (tv[j1][i] - tv[j2][i]);
      if (e < err) err = e, v1 = j1, v2 = j2;
    }
  float vec[3][4];
  for (int i = 0; i < 4; ++i) {
    vec[0][i] = tv[1 - v1][i];
    vec[1][i] = (tv[v1][i] * float(total[0]) + tv[v2][i] * float(total[1])) / float(total[0] + total[1]);
    vec[2][i] = tv[5 - v2][i];
  }
  std::uint32_t lo[2] = {0, 0};
  for (int half = 0; half < 2; ++half) {
    if (min_k[half] == max_k[half]) continue;
    const std::uint8_t(*h)[4] = in + 16 * half;
    const Projection p(3, 4, vec[2 * half], vec[1]);
    std::uint32_t bits = 0;
    for (int k = 15; k >= 0; --k) bits = (bits << 2) | p.index(h[k]);
    lo[half] = bits;
  }
  // C's (uint32_t) of a value in [0, 32): truncation.
  const auto five = [](float f) { return std::uint32_t(f / 8.0f); };
  High hi(7);
  for (int j = 2; j >= 0; --j) hi.push(five(vec[j][3]));
  for (int j = 2; j >= 0; --j)
    for (int i = 0; i < 3; ++i) hi.push(five(vec[j][i]));
  store(dst, lo[0], lo[1], hi.v);
}

// One 8x4 block; `rows` are its four source rows of 8 RGBA8 texels.
void quantize(const std::uint8_t* const rows[4], bool rgb, std::uint8_t* dst) {
  Texels in;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      std::uint8_t* t = in[x < 4 ? x + 4 * y : 16 + (x - 4) + 4 * y];
      std::memcpy(t, rows[y] + 4 * x, 4);
      if (rgb) t[3] = 255;
    }
  int visible = kTexels;
  bool translucent = false;
  if (!rgb) {
    visible = 0;
    for (int k = 0; k < kTexels; ++k) {
      if (transparent_black(in[k])) continue;
      ++visible;
      if (in[k][3] < 253) translucent = true;
    }
  }
  if (translucent) return quantize_alpha1(in, dst);
  if (visible == 0) return store(dst, ~0u, ~0u, 0xFFFFFFFFull);
  if (visible < kTexels) return quantize_mixed1(in, dst);
  quantize_mixed0(in, dst);
}

}  // namespace

namespace {

using DecodeColour = void (*)(const Block&, bool, int, std::uint8_t*);

// The block's mode: its colour function and whether its indices are 3 bits (HI) or 2.
DecodeColour mode(const Block& k, bool& hi) {
  hi = false;
  switch (k.w[3] >> 29) {
    case 0:
    case 1: hi = true; return decode_hi;
    case 2: return decode_chroma;
    case 3: return decode_alpha;
    default: return decode_mixed;
  }
}

// Texel t's index: texels 0-15 the left half (4 a row), 16-31 the right.
int texel_index(const Block& k, bool hi, int t) { return hi ? int(k.bits(3 * t, 3)) : int(k.bits(2 * t, 2)); }

// All 32 texels: each half's colours decoded once, then looked up by index.
void decode_block(const std::uint8_t* block, std::uint8_t (*rgba)[4], bool opaque) {
  const Block k(block);
  bool hi;
  const DecodeColour colour = mode(k, hi);
  std::uint8_t palette[2][8][4];
  const int colours = hi ? 8 : 4;
  // HI and CHROMA blocks have one set of colours for both halves.
  const bool shared = colour == decode_hi || colour == decode_chroma;
  for (int half = 0; half < 2; ++half)
    for (int i = 0; i < colours; ++i) {
      if (half == 1 && shared) {
        std::memcpy(palette[1][i], palette[0][i], 4);
        continue;
      }
      if (colour == decode_mixed) {
        if (i == 0) mixed_palette(k, half == 1, palette[half]);
      } else {
        colour(k, half == 1, i, palette[half][i]);
      }
      if (opaque) palette[half][i][3] = 255;
    }
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      const int t = (x & 4 ? 16 + (x & 3) : x & 3) + 4 * y;
      std::memcpy(rgba[8 * y + x], palette[x >> 2][texel_index(k, hi, t)], 4);
    }
}

}  // namespace

void decode_texel(const std::uint8_t* block, int x, int y, std::uint8_t rgba[4]) {
  const Block k(block);
  const int t = (x & 4 ? 16 + (x & 3) : x & 3) + 4 * (y & 3);
  bool hi;
  const DecodeColour colour = mode(k, hi);
  colour(k, t >= 16, texel_index(k, hi, t), rgba);
}

void encode(int width, int height, bool rgb, const std::uint8_t* src, std::size_t src_stride, std::uint8_t* dst) {
  if (width <= 0 || height <= 0) return;
  const int pw = (width + 7) & ~7, ph = (height + 3) & ~3;
  std::vector<std::uint8_t> padded;
  if (pw != width || ph != height) {
    padded.resize(std::size_t(pw) * std::size_t(ph) * 4);
    for (int y = 0; y < ph; ++y)
      for (int x = 0; x < pw; ++x)
        std::memcpy(&padded[(std::size_t(y) * std::size_t(pw) + std::size_t(x)) * 4],
                    src + std::size_t(y % height) * src_stride + std::size_t(x % width) * 4, 4);
    src = padded.data();
    src_stride = std::size_t(pw) * 4;
  }
  for (int y = 0; y < ph; y += 4)
    for (int x = 0; x < pw; x += 8) {
      const std::uint8_t* rows[4];
      for (int r = 0; r < 4; ++r) rows[r] = src + std::size_t(y + r) * src_stride + std::size_t(x) * 4;
      quantize(rows, rgb, dst);
      dst += kBlockBytes;
    }
}

}  // namespace mgl::fxt1

namespace mgl::fxt1 {

void decode_block_rgb(const std::uint8_t* block, std::uint8_t (*rgba)[4]) { decode_block(block, rgba, true); }
void decode_block_rgba(const std::uint8_t* block, std::uint8_t (*rgba)[4]) { decode_block(block, rgba, false); }
void encode_rgb(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks) {
  encode(width, height, true, rgba, std::size_t(width) * 4, blocks);
}
void encode_rgba(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks) {
  encode(width, height, false, rgba, std::size_t(width) * 4, blocks);
}

}  // namespace mgl::fxt1
