#include "texture/etc2.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace mgl::etc2 {

namespace {

constexpr int kDistance[8] = {3, 6, 11, 16, 23, 32, 41, 64};

// ETC1's intensity modifiers by table and index (index = MSB << 1 | LSB).
constexpr int kModifier[8][4] = {{2, 8, -2, -8},     {5, 17, -5, -17},   {9, 29, -9, -29},     {13, 42, -13, -42},
                                 {18, 60, -18, -60}, {24, 80, -24, -80}, {33, 106, -33, -106}, {47, 183, -47, -183}};
// The punch-through format's modifiers for a non-opaque block: index 2 is transparent.
constexpr int kModifierNonOpaque[8][4] = {{0, 8, 0, -8},   {0, 17, 0, -17}, {0, 29, 0, -29},   {0, 42, 0, -42},
                                          {0, 60, 0, -60}, {0, 80, 0, -80}, {0, 106, 0, -106}, {0, 183, 0, -183}};
// EAC's modifiers by table and 3-bit index.
constexpr int kEacModifier[16][8] = {
    {-3, -6, -9, -15, 2, 5, 8, 14}, {-3, -7, -10, -13, 2, 6, 9, 12}, {-2, -5, -8, -13, 1, 4, 7, 12},
    {-2, -4, -6, -13, 1, 3, 5, 12}, {-3, -6, -8, -12, 2, 5, 7, 11},  {-3, -7, -9, -11, 2, 6, 8, 10},
    {-4, -7, -8, -11, 3, 6, 7, 10}, {-3, -5, -8, -11, 2, 4, 7, 10},  {-2, -6, -8, -10, 1, 5, 7, 9},
    {-2, -5, -8, -10, 1, 4, 7, 9},  {-2, -4, -8, -10, 1, 3, 7, 9},   {-2, -5, -7, -10, 1, 4, 6, 9},
    {-3, -4, -7, -10, 2, 3, 6, 9},  {-1, -2, -3, -10, 0, 1, 2, 9},   {-4, -6, -8, -9, 3, 5, 7, 8},
    {-3, -5, -7, -9, 2, 4, 6, 8}};

constexpr int clamp255(int v) { return std::clamp(v, 0, 255); }
constexpr int ext4(int x) { return (x << 4) | x; }

// A block's 16 texels as RGBA8 words (red in the low byte), texel (x, y) at y * 4 + x.
using Words = std::uint32_t[16];

static_assert(std::endian::native == std::endian::little, "texels are stored as bytes R, G, B, A");
constexpr std::uint32_t rgb_word(int r, int g, int b) {
  return std::uint32_t(r) | std::uint32_t(g) << 8 | std::uint32_t(b) << 16 | 0xFF000000u;
}

// The colour part of an ETC2 block (8 bytes) into `out`, alpha 255, or 0 for a
// transparent texel of the punch-through format (then the whole texel is 0).
// Each mode's colours are computed once, for the 4 (or twice 4) indices, and the texels
// look them up: the same arithmetic as per texel, done once a colour.
void decode_color(const std::uint8_t* s, bool punchthrough, Words out) {
  static constexpr int kDelta[8] = {0, 1, 2, 3, -4, -3, -2, -1};
  const int r_dr = (s[0] >> 3) + kDelta[s[0] & 7];
  const int g_dg = (s[1] >> 3) + kDelta[s[1] & 7];
  const int b_db = (s[2] >> 3) + kDelta[s[2] & 7];
  const bool flag = s[3] & 2;  // differential, or opaque for punch-through
  const bool opaque = punchthrough ? flag : true;
  const std::uint32_t indices = std::uint32_t(s[4]) << 24 | std::uint32_t(s[5]) << 16 | std::uint32_t(s[6]) << 8 | s[7];
  // Texel (x, y)'s index is bit y + 4x of each half of `indices`, MSB in the high half.
  const auto index = [&](int x, int y) {
    const int bit = y + 4 * x;
    return int(((indices >> (15 + bit)) & 2) | ((indices >> bit) & 1));
  };
  // pal[sub-block][index]; the sub-block is the block's left or right (top or bottom,
  // flipped) half.
  std::uint32_t pal[2][4];
  bool flipped = false;

  if (!punchthrough && !flag) {
    // Individual: two 4-bit base colours.
    int base[2][3];
    for (int i = 0; i < 3; ++i) {
      base[0][i] = ext4(s[i] >> 4);
      base[1][i] = ext4(s[i] & 15);
    }
    const int* table[2] = {kModifier[(s[3] >> 5) & 7], kModifier[(s[3] >> 2) & 7]};
    for (int blk = 0; blk < 2; ++blk)
      for (int i = 0; i < 4; ++i) {
        const int m = table[blk][i];
        pal[blk][i] = rgb_word(clamp255(base[blk][0] + m), clamp255(base[blk][1] + m), clamp255(base[blk][2] + m));
      }
    flipped = s[3] & 1;
  } else if (r_dr < 0 || r_dr > 31 || g_dg < 0 || g_dg > 31) {
    // T or H: four paint colours from two 4-bit base colours and a distance.
    int paint[4][3];
    if (r_dr < 0 || r_dr > 31) {
      const int c1[3] = {ext4((((s[0] >> 3) & 3) << 2) | (s[0] & 3)), ext4(s[1] >> 4), ext4(s[1] & 15)};
      const int c2[3] = {ext4(s[2] >> 4), ext4(s[2] & 15), ext4(s[3] >> 4)};
      const int d = kDistance[(((s[3] >> 2) & 3) << 1) | (s[3] & 1)];
      for (int i = 0; i < 3; ++i) {
        paint[0][i] = clamp255(c1[i]);
        paint[1][i] = clamp255(c2[i] + d);
        paint[2][i] = clamp255(c2[i]);
        paint[3][i] = clamp255(c2[i] - d);
      }
    } else {
      const int c1[3] = {ext4((s[0] >> 3) & 15), ext4(((s[0] & 7) << 1) | ((s[1] >> 4) & 1)),
                         ext4((s[1] & 8) | ((s[1] & 3) << 1) | ((s[2] >> 7) & 1))};
      const int c2[3] = {ext4((s[2] >> 3) & 15), ext4(((s[2] & 7) << 1) | ((s[3] >> 7) & 1)), ext4((s[3] >> 3) & 15)};
      const int v1 = (c1[0] << 16) + (c1[1] << 8) + c1[2];
      const int v2 = (c2[0] << 16) + (c2[1] << 8) + c2[2];
      const int d = kDistance[(s[3] & 4) | ((s[3] & 1) << 1) | (v1 >= v2 ? 1 : 0)];
      for (int i = 0; i < 3; ++i) {
        paint[0][i] = clamp255(c1[i] + d);
        paint[1][i] = clamp255(c1[i] - d);
        paint[2][i] = clamp255(c2[i] + d);
        paint[3][i] = clamp255(c2[i] - d);
      }
    }
    for (int i = 0; i < 4; ++i) pal[0][i] = pal[1][i] = rgb_word(paint[i][0], paint[i][1], paint[i][2]);
    if (!opaque) pal[0][2] = pal[1][2] = 0;
  } else if (b_db < 0 || b_db > 31) {
    // Planar: origin, horizontal and vertical colours (6, 7, 6 bits), always opaque.
    const auto e6 = [](int t) { return (t << 2) | (t >> 4); };
    const auto e7 = [](int t) { return (t << 1) | (t >> 6); };
    const int o[3] = {e6((s[0] >> 1) & 0x3f), e7(((s[0] & 1) << 6) | ((s[1] >> 1) & 0x3f)),
                      e6(((s[1] & 1) << 5) | (s[2] & 0x18) | ((s[2] & 3) << 1) | ((s[3] >> 7) & 1))};
    const int h[3] = {e6(((s[3] & 0x7c) >> 1) | (s[3] & 1)), e7((s[4] >> 1) & 0x7f),
                      e6(((s[4] & 1) << 5) | ((s[5] >> 3) & 0x1f))};
    const int v[3] = {e6(((s[5] & 7) << 3) | ((s[6] >> 5) & 7)), e7(((s[6] & 0x1f) << 2) | ((s[7] >> 6) & 3)),
                      e6(s[7] & 0x3f)};
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        int c[3];
        for (int i = 0; i < 3; ++i) c[i] = clamp255((x * (h[i] - o[i]) + y * (v[i] - o[i]) + 4 * o[i] + 2) >> 2);
        out[y * 4 + x] = rgb_word(c[0], c[1], c[2]);
      }
    return;
  } else {
    // Differential: a 5-bit base colour and a 3-bit signed difference.
    int base[2][3];
    for (int i = 0; i < 3; ++i) {
      base[0][i] = (s[i] & 0xf8) | (s[i] >> 5);
      const int lo = ((s[i] >> 3) + kDelta[s[i] & 7]) & 0xff;  // in 0..31 here
      base[1][i] = ((lo << 3) | (lo >> 2)) & 0xff;
    }
    const auto& tables = opaque ? kModifier : kModifierNonOpaque;
    const int* table[2] = {tables[(s[3] >> 5) & 7], tables[(s[3] >> 2) & 7]};
    for (int blk = 0; blk < 2; ++blk) {
      for (int i = 0; i < 4; ++i) {
        const int m = table[blk][i];
        pal[blk][i] = rgb_word(clamp255(base[blk][0] + m), clamp255(base[blk][1] + m), clamp255(base[blk][2] + m));
      }
      if (!opaque) pal[blk][2] = 0;
    }
    flipped = s[3] & 1;
  }
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) out[y * 4 + x] = pal[flipped ? y >= 2 : x >= 2][index(x, y)];
}

struct Eac {
  int base, multiplier;
  const int* table;
  std::uint64_t indices;
  explicit Eac(const std::uint8_t* s)
      : base(s[0]), multiplier(s[1] >> 4), table(kEacModifier[s[1] & 15]), indices(0) {
    for (int i = 2; i < 8; ++i) indices = indices << 8 | s[i];
  }
  // Texel (x, y)'s 3-bit index.
  int index(int x, int y) const { return int((indices >> (((3 - y) + (3 - x) * 4) * 3)) & 7); }
};

// An 8-bit alpha channel (EAC, the RGBA8 format's first 8 bytes) into the words' top
// byte.
void decode_alpha(const std::uint8_t* s, Words out) {
  const Eac e(s);
  std::uint32_t alpha[8];
  for (int i = 0; i < 8; ++i) alpha[i] = std::uint32_t(clamp255(e.base + e.table[i] * e.multiplier)) << 24;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) out[y * 4 + x] = (out[y * 4 + x] & 0x00FFFFFFu) | alpha[e.index(x, y)];
}

// An 11-bit channel widened to 16 bits by bit replication (a negative value is
// replicated on its magnitude): the 8 values of the block's table, then the texels'.
using Channel16 = std::uint16_t[4][4];
void decode_r11(const std::uint8_t* s, bool is_signed, Channel16 out) {
  const Eac e(s);
  std::uint16_t value[8];
  for (int i = 0; i < 8; ++i) {
    const int m = e.table[i];
    int c;
    if (!is_signed) {
      c = e.multiplier ? ((e.base << 3) | 4) + ((m * e.multiplier) << 3) : ((e.base << 3) | 4) + m;
      c = std::clamp(c, 0, 2047);
      c = (c << 5) | (c >> 6);
    } else {
      const int base = std::max(int(std::int8_t(std::uint8_t(e.base))), -127);
      c = e.multiplier ? base * 8 + m * e.multiplier * 8 : base * 8 + m;
      c = std::clamp(c, -1023, 1023);
      c = c >= 0 ? (c << 5) | (c >> 5) : -(((-c) << 5) | ((-c) >> 5));
    }
    value[i] = std::uint16_t(c);
  }
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) out[y][x] = value[e.index(x, y)];
}

// One block of the three RGBA8 formats.
void decode_rgba(Format f, const std::uint8_t* src, Words out) {
  if (f == Format::rgba8_eac) {
    decode_color(src + 8, false, out);
    decode_alpha(src, out);
  } else {
    decode_color(src, f == Format::rgb8_punchthrough_a1, out);
  }
}

// One block of the 11-bit formats: rows of 4 texels of 1 or 2 channels.
void decode_channels(Format f, const std::uint8_t* src, std::uint8_t* texels) {
  const bool is_signed = f == Format::signed_r11 || f == Format::signed_rg11;
  const int channels = f == Format::r11 || f == Format::signed_r11 ? 1 : 2;
  if (channels == 1) {
    Channel16 block;
    decode_r11(src, is_signed, block);
    std::memcpy(texels, block, sizeof block);
    return;
  }
  Channel16 r, g;
  decode_r11(src, is_signed, r);
  decode_r11(src + 8, is_signed, g);
  std::uint16_t rg[32];
  for (int k = 0; k < 16; ++k) rg[2 * k] = r[k / 4][k % 4], rg[2 * k + 1] = g[k / 4][k % 4];
  std::memcpy(texels, rg, sizeof rg);
}

}  // namespace

void decode(Format f, const std::uint8_t* src, int width, int height, std::uint8_t* dst, std::size_t dst_stride) {
  const int bytes = block_bytes(f);
  const std::size_t texel = std::size_t(decoded_bytes(f));
  const bool rgba = f == Format::rgb8 || f == Format::rgb8_punchthrough_a1 || f == Format::rgba8_eac;
  for (int by = 0; by < height; by += 4)
    for (int bx = 0; bx < width; bx += 4, src += bytes) {
      const int w = std::min(4, width - bx), h = std::min(4, height - by);
      std::uint8_t* at = dst + std::size_t(by) * dst_stride + std::size_t(bx) * texel;
      std::uint8_t block[16 * 4];
      if (rgba) {
        Words words;
        decode_rgba(f, src, words);
        std::memcpy(block, words, sizeof block);
      } else {
        decode_channels(f, src, block);
      }
      for (int y = 0; y < h; ++y) std::memcpy(at + std::size_t(y) * dst_stride, block + std::size_t(y) * 4 * texel, std::size_t(w) * texel);
    }
}

}  // namespace mgl::etc2

namespace mgl::etc2 {

namespace {
void block_rgba(Format f, const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  Words words;
  decode_rgba(f, block, words);
  std::memcpy(rgba, words, sizeof words);
}
}  // namespace

void decode_block_rgb8(const std::uint8_t* block, std::uint8_t (*rgba)[4]) { block_rgba(Format::rgb8, block, rgba); }
void decode_block_rgb8_punchthrough_a1(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  block_rgba(Format::rgb8_punchthrough_a1, block, rgba);
}
void decode_block_rgba8_eac(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  block_rgba(Format::rgba8_eac, block, rgba);
}

}  // namespace mgl::etc2

namespace mgl::etc2 {

void decode_block_r11(const std::uint8_t* block, std::uint8_t* texels) { decode_channels(Format::r11, block, texels); }
void decode_block_signed_r11(const std::uint8_t* block, std::uint8_t* texels) {
  decode_channels(Format::signed_r11, block, texels);
}
void decode_block_rg11(const std::uint8_t* block, std::uint8_t* texels) { decode_channels(Format::rg11, block, texels); }
void decode_block_signed_rg11(const std::uint8_t* block, std::uint8_t* texels) {
  decode_channels(Format::signed_rg11, block, texels);
}

}  // namespace mgl::etc2
