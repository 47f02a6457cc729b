#include "texture/etc2.hpp"

#include <algorithm>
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

// Texel (x, y) of a 4x4 block, RGBA8 (ETC2 colour) or 16-bit (EAC).
using Rgba = std::uint8_t[4][4][4];  // [y][x][channel]

// The colour part of an ETC2 block (8 bytes) into `out`; alpha is written only by the
// punch-through format (255, or 0 for a transparent texel).
void decode_color(const std::uint8_t* s, bool punchthrough, Rgba out) {
  static constexpr int kDelta[8] = {0, 1, 2, 3, -4, -3, -2, -1};
  const int r_dr = (s[0] >> 3) + kDelta[s[0] & 7];
  const int g_dg = (s[1] >> 3) + kDelta[s[1] & 7];
  const int b_db = (s[2] >> 3) + kDelta[s[2] & 7];
  const bool flag = s[3] & 2;  // differential, or opaque for punch-through
  const bool opaque = punchthrough ? flag : true;
  const std::uint32_t indices = std::uint32_t(s[4]) << 24 | std::uint32_t(s[5]) << 16 | std::uint32_t(s[6]) << 8 | s[7];
  const auto index = [&](int x, int y) {
    const int bit = y + 4 * x;
    return int(((indices >> (15 + bit)) & 2) | ((indices >> bit) & 1));
  };
  const auto put = [&](int x, int y, int r, int g, int b) {
    out[y][x][0] = std::uint8_t(r);
    out[y][x][1] = std::uint8_t(g);
    out[y][x][2] = std::uint8_t(b);
    if (punchthrough) out[y][x][3] = 255;
  };
  // The T, H and differential modes: each texel's index picks its colour, but index 2
  // of a non-opaque punch-through block is transparent black.
  const auto paint_texels = [&](auto colour) {
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        const int i = index(x, y);
        if (!opaque && i == 2) {
          std::memset(out[y][x], 0, 4);
          continue;
        }
        colour(x, y, i);
      }
  };

  if (!punchthrough && !flag) {
    // Individual: two 4-bit base colours.
    int base[2][3];
    for (int i = 0; i < 3; ++i) {
      base[0][i] = ext4(s[i] >> 4);
      base[1][i] = ext4(s[i] & 15);
    }
    const int* table[2] = {kModifier[(s[3] >> 5) & 7], kModifier[(s[3] >> 2) & 7]};
    const bool flipped = s[3] & 1;
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        const int blk = flipped ? y >= 2 : x >= 2;
        const int m = table[blk][index(x, y)];
        put(x, y, clamp255(base[blk][0] + m), clamp255(base[blk][1] + m), clamp255(base[blk][2] + m));
      }
    return;
  }
  if (r_dr < 0 || r_dr > 31 || g_dg < 0 || g_dg > 31) {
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
    paint_texels([&](int x, int y, int i) { put(x, y, paint[i][0], paint[i][1], paint[i][2]); });
    return;
  }
  if (b_db < 0 || b_db > 31) {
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
        put(x, y, c[0], c[1], c[2]);
      }
    return;
  }
  // Differential: a 5-bit base colour and a 3-bit signed difference.
  int base[2][3];
  for (int i = 0; i < 3; ++i) {
    base[0][i] = (s[i] & 0xf8) | (s[i] >> 5);
    const int lo = ((s[i] >> 3) + kDelta[s[i] & 7]) & 0xff;  // in 0..31 here
    base[1][i] = ((lo << 3) | (lo >> 2)) & 0xff;
  }
  const auto& tables = opaque ? kModifier : kModifierNonOpaque;
  const int* table[2] = {tables[(s[3] >> 5) & 7], tables[(s[3] >> 2) & 7]};
  const bool flipped = s[3] & 1;
  paint_texels([&](int x, int y, int i) {
    const int blk = flipped ? y >= 2 : x >= 2;
    const int m = table[blk][i];
    put(x, y, clamp255(base[blk][0] + m), clamp255(base[blk][1] + m), clamp255(base[blk][2] + m));
  });
}

struct Eac {
  int base, multiplier;
  const int* table;
  std::uint64_t indices;
  explicit Eac(const std::uint8_t* s)
      : base(s[0]), multiplier(s[1] >> 4), table(kEacModifier[s[1] & 15]), indices(0) {
    for (int i = 2; i < 8; ++i) indices = indices << 8 | s[i];
  }
  int modifier(int x, int y) const { return table[(indices >> (((3 - y) + (3 - x) * 4) * 3)) & 7]; }
};

// An 8-bit alpha channel (EAC, the RGBA8 format's first 8 bytes) into channel 3.
void decode_alpha(const std::uint8_t* s, Rgba out) {
  const Eac e(s);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) out[y][x][3] = std::uint8_t(clamp255(e.base + e.modifier(x, y) * e.multiplier));
}

// An 11-bit channel widened to 16 bits by bit replication (a negative value is
// replicated on its magnitude).
using Channel16 = std::uint16_t[4][4];
void decode_r11(const std::uint8_t* s, bool is_signed, Channel16 out) {
  const Eac e(s);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const int m = e.modifier(x, y);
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
      out[y][x] = std::uint16_t(c);
    }
}

}  // namespace

void decode(Format f, const std::uint8_t* src, int width, int height, std::uint8_t* dst, std::size_t dst_stride) {
  const int bytes = block_bytes(f);
  const std::size_t texel = std::size_t(decoded_bytes(f));
  for (int by = 0; by < height; by += 4)
    for (int bx = 0; bx < width; bx += 4, src += bytes) {
      const int w = std::min(4, width - bx), h = std::min(4, height - by);
      const auto row = [&](int y) { return dst + std::size_t(by + y) * dst_stride + std::size_t(bx) * texel; };
      if (f == Format::rgb8 || f == Format::rgb8_punchthrough_a1 || f == Format::rgba8_eac) {
        Rgba block;
        for (auto& r : block)
          for (auto& t : r) t[3] = 255;
        if (f == Format::rgba8_eac) {
          decode_color(src + 8, false, block);
          decode_alpha(src, block);
        } else {
          decode_color(src, f == Format::rgb8_punchthrough_a1, block);
        }
        for (int y = 0; y < h; ++y) std::memcpy(row(y), block[y], std::size_t(w) * 4);
        continue;
      }
      const bool is_signed = f == Format::signed_r11 || f == Format::signed_rg11;
      const int channels = f == Format::r11 || f == Format::signed_r11 ? 1 : 2;
      for (int c = 0; c < channels; ++c) {
        Channel16 block;
        decode_r11(src + 8 * c, is_signed, block);
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) std::memcpy(row(y) + (std::size_t(x) * std::size_t(channels) + std::size_t(c)) * 2, &block[y][x], 2);
      }
    }
}

}  // namespace mgl::etc2

namespace mgl::etc2 {

void decode_block_rgb8(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  decode(Format::rgb8, block, 4, 4, &rgba[0][0], 16);
}
void decode_block_rgb8_punchthrough_a1(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  decode(Format::rgb8_punchthrough_a1, block, 4, 4, &rgba[0][0], 16);
}
void decode_block_rgba8_eac(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  decode(Format::rgba8_eac, block, 4, 4, &rgba[0][0], 16);
}

}  // namespace mgl::etc2

namespace mgl::etc2 {

void decode_block_r11(const std::uint8_t* block, std::uint8_t* texels) { decode(Format::r11, block, 4, 4, texels, 8); }
void decode_block_signed_r11(const std::uint8_t* block, std::uint8_t* texels) {
  decode(Format::signed_r11, block, 4, 4, texels, 8);
}
void decode_block_rg11(const std::uint8_t* block, std::uint8_t* texels) { decode(Format::rg11, block, 4, 4, texels, 16); }
void decode_block_signed_rg11(const std::uint8_t* block, std::uint8_t* texels) {
  decode(Format::signed_rg11, block, 4, 4, texels, 16);
}

}  // namespace mgl::etc2
