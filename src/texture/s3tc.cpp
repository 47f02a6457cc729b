// S3TC (EXT_texture_compression_s3tc): DXT1 RGB and RGBA, DXT3, DXT5; and LATC1 and
// LATC2 (EXT_texture_compression_latc, RGTC's luminance forms), whose blocks are DXT5's
// alpha block, once or twice.
//
// Decoding is llvmpipe's (gallivm lp_bld_format_s3tc.c, which its samplers, its blits
// and so glGetTexImage use): the 5- and 6-bit endpoints widen by bit replication; the
// four-colour mode's thirds are e0 + floor(85 (e1 - e0) / 256) and
// e0 + floor(85 (e1 - e0) / 128) (a 16-bit multiply by 255/3, shifted); DXT1's
// three-colour mode averages rounding up (SSE2's pavgb) and its fourth colour is
// transparent black; DXT3's alpha nibble is a * 17; DXT5's interpolated alpha is
// a0 + floor((a1 - a0) w / 256) with the weight w = (W (code - 1)) >> 6, W = 16320 / 7
// or 16320 / 5 rounded down. These differ from Mesa's C decoder (texcompress_s3tc_tmp.h:
// exact division by 3, 2, 7 and 5), which llvmpipe never uses for a texture it samples.
//
// Encoding reproduces Mesa's compressor (texcompress_s3tc_tmp.h, from libtxc_dxtn)
// byte for byte: the lowest and highest luminance-weighted colours as endpoints, one
// refinement step from the mean error toward each, a spread for endpoints that would
// quantize alike, then the better of the four- and (DXT1) three-colour encodings; for
// DXT5 alpha the best of three encodings. Its arithmetic is kept exactly, including its
// slips (the spread compares the second endpoint's red with the first's green; the
// final ordering shifts the whole second packed colour right by 3).
#include "texture/codecs.hpp"

#include <array>
#include <cstdlib>
#include <cstring>

namespace mgl::codec {

namespace {

using Rgba = std::array<int, 4>;

std::uint32_t le16(const std::uint8_t* p) { return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8; }
std::uint32_t le32(const std::uint8_t* p) { return le16(p) | le16(p + 2) << 16; }
std::uint64_t le64(const std::uint8_t* p) { return std::uint64_t(le32(p)) | std::uint64_t(le32(p + 4)) << 32; }

Rgba widen565(std::uint32_t c) {
  const int r = int(c >> 11) & 31, g = int(c >> 5) & 63, b = int(c) & 31;
  return {r << 3 | r >> 2, g << 2 | g >> 4, b << 3 | b >> 2, 0};
}

// Arithmetic shift of a possibly negative product: floor division by 2^n.
int floor_shift(int v, int n) { return v >= 0 ? v >> n : -((-v + (1 << n) - 1) >> n); }

enum class ColorMode { four, dxt1_rgb, dxt1_rgba };

// The colour half of a block (8 bytes) into rgba, alpha 255 unless DXT1 RGBA's
// transparent black; DXT3 and DXT5 overwrite alpha.
void decode_colors(const std::uint8_t* block, ColorMode mode, std::uint8_t (*rgba)[4]) {
  const std::uint32_t c0 = le16(block), c1 = le16(block + 2), codes = le32(block + 4);
  const Rgba e0 = widen565(c0), e1 = widen565(c1);
  std::uint8_t palette[4][4];
  const bool four = mode == ColorMode::four || c0 > c1;
  for (int k = 0; k < 3; ++k) {
    const int d = e1[k] - e0[k];
    palette[0][k] = std::uint8_t(e0[k]);
    palette[1][k] = std::uint8_t(e1[k]);
    if (four) {
      palette[2][k] = std::uint8_t(e0[k] + floor_shift(85 * d, 8));
      palette[3][k] = std::uint8_t(e0[k] + floor_shift(85 * d, 7));
    } else {
      palette[2][k] = std::uint8_t((e0[k] + e1[k] + 1) >> 1);
      palette[3][k] = 0;
    }
  }
  palette[0][3] = palette[1][3] = palette[2][3] = palette[3][3] = 0xFF;
  if (!four && mode == ColorMode::dxt1_rgba) palette[3][3] = 0;
  for (int t = 0; t < 16; ++t) std::memcpy(rgba[t], palette[(codes >> (2 * t)) & 3], 4);
}

}  // namespace

void decode_dxt1_rgb(const std::uint8_t* block, std::uint8_t (*rgba)[4]) { decode_colors(block, ColorMode::dxt1_rgb, rgba); }

void decode_dxt1_rgba(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  decode_colors(block, ColorMode::dxt1_rgba, rgba);
}

void decode_dxt3(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  decode_colors(block + 8, ColorMode::four, rgba);
  const std::uint64_t alpha = le64(block);
  for (int t = 0; t < 16; ++t) rgba[t][3] = std::uint8_t(((alpha >> (4 * t)) & 15) * 17);
}

namespace {

// DXT5's alpha block, which is also each channel of LATC1 and LATC2 (RGTC): two
// endpoints and sixteen 3-bit codes, into rgba[t][channel].
void decode_channel(const std::uint8_t* block, std::uint8_t (*rgba)[4], int channel) {
  const int a0 = block[0], a1 = block[1];
  const std::uint64_t codes = le64(block) >> 16;
  const int weight = a0 > a1 ? 16320 / 7 : 16320 / 5;
  for (int t = 0; t < 16; ++t) {
    const int code = int(codes >> (3 * t)) & 7;
    int a;
    if (code == 0) a = a0;
    else if (code == 1) a = a1;
    else if (a0 <= a1 && code == 6) a = 0;
    else if (a0 <= a1 && code == 7) a = 255;
    else a = a0 + floor_shift((a1 - a0) * ((weight * (code - 1)) >> 6), 8);
    rgba[t][channel] = std::uint8_t(a);
  }
}

// Mesa's C decoder of the same block (u_format_rgtc.c fetch_texel_rgtc: exact divisions
// by 7 and 5), which glGetTexImage of an LATC2 image goes through: st_GetTexSubImage
// finds no blit for it and decompresses on the CPU (LATC1 it blits, through the sampler;
// probed: a block whose codes give 178 sampled reads back 179 from LATC2, 178 from LATC1).
void decode_channel_exact(const std::uint8_t* block, std::uint8_t (*rgba)[4], int channel) {
  const int a0 = block[0], a1 = block[1];
  const std::uint64_t codes = le64(block) >> 16;
  for (int t = 0; t < 16; ++t) {
    const int code = int(codes >> (3 * t)) & 7;
    int a;
    if (code == 0) a = a0;
    else if (code == 1) a = a1;
    else if (a0 > a1) a = (a0 * (8 - code) + a1 * (code - 1)) / 7;
    else if (code < 6) a = (a0 * (6 - code) + a1 * (code - 1)) / 5;
    else a = code == 6 ? 0 : 255;
    rgba[t][channel] = std::uint8_t(a);
  }
}

}  // namespace

void read_latc2(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  decode_channel_exact(block, rgba, 0);
  decode_channel_exact(block + 8, rgba, 3);
  for (int t = 0; t < 16; ++t) rgba[t][1] = rgba[t][2] = rgba[t][0];
}

void decode_dxt5(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  decode_colors(block + 8, ColorMode::four, rgba);
  decode_channel(block, rgba, 3);
}

// LATC1: luminance in red, green and blue (gallivm's latc1_to_rgba_aos), alpha 1;
// LATC2: luminance, then alpha.
void decode_latc1(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  decode_channel(block, rgba, 0);
  for (int t = 0; t < 16; ++t) rgba[t][1] = rgba[t][2] = rgba[t][0], rgba[t][3] = 0xFF;
}

void decode_latc2(const std::uint8_t* block, std::uint8_t (*rgba)[4]) {
  decode_channel(block, rgba, 0);
  decode_channel(block + 8, rgba, 3);
  for (int t = 0; t < 16; ++t) rgba[t][1] = rgba[t][2] = rgba[t][0];
}

// --- Mesa's compressor ---

namespace {

constexpr int kRedWeight = 4, kGreenWeight = 16, kBlueWeight = 1;
constexpr int kAlphaCut = 127;  // DXT1 RGBA: alpha at or below is transparent black

enum class Target { dxt1_rgb, dxt1_rgba, dxt3, dxt5, latc1, latc2 };
bool is_dxt1(Target t) { return t == Target::dxt1_rgb || t == Target::dxt1_rgba; }

// A block's source texels [row][column][channel]. Mesa keeps one such array for a whole
// image, so texels beyond a partial block keep the previous block's values (DXT3's
// alpha reads all sixteen).
using Texels = std::uint8_t[4][4][4];

int weighted_length(const std::uint8_t* c) {
  return c[0] * c[0] * kRedWeight + c[1] * c[1] * kGreenWeight + c[2] * c[2] * kBlueWeight;
}

unsigned colour_error(const std::uint8_t* src, const int* cv) {
  const int dr = src[0] - cv[0], dg = src[1] - cv[1], db = src[2] - cv[2];
  return unsigned(dr * dr * kRedWeight) + unsigned(dg * dg * kGreenWeight) + unsigned(db * db * kBlueWeight);
}

int pack565(const int* c) { return (c[0] & 0xF8) << 8 | (c[1] & 0xFC) << 3 | c[2] >> 3; }

// Mesa's fancybasecolorsearch: one step of both endpoints toward the mean error of the
// texels that use them (weighted 3, 2, 1 by the palette entry), then a spread for
// endpoints too close to quantize apart.
void refine_endpoints(const Texels& src, int nx, int ny, int (&best)[2][3]) {
  int t[2][3];
  const int first = pack565(best[0]) < pack565(best[1]) ? 0 : 1;
  for (int k = 0; k < 3; ++k) t[0][k] = best[first][k], t[1][k] = best[1 - first][k];
  int cv[4][3];
  for (int k = 0; k < 3; ++k) {
    cv[0][k] = t[0][k];
    cv[1][k] = t[1][k];
    cv[2][k] = (t[0][k] * 2 + t[1][k]) / 3;
    cv[3][k] = (t[0][k] + t[1][k] * 2) / 3;
  }
  int lin[2][3] = {};
  int count[2] = {0, 0};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      unsigned best_err = 0xFFFFFFFFu;
      int enc = 0, dist[3] = {0, 0, 0};
      for (int c = 0; c < 4; ++c) {
        const unsigned e = colour_error(src[j][i], cv[c]);
        if (e < best_err) {
          best_err = e;
          enc = c;
          for (int k = 0; k < 3; ++k) dist[k] = src[j][i][k] - cv[c][k];
        }
      }
      // Weights of the two endpoints in each palette entry.
      static constexpr int kShare[4][2] = {{3, 0}, {0, 3}, {2, 1}, {1, 2}};
      for (int e = 0; e < 2; ++e) {
        for (int k = 0; k < 3; ++k) lin[e][k] += kShare[enc][e] * dist[k];
        count[e] += kShare[enc][e];
      }
    }
  for (int e = 0; e < 2; ++e) {
    if (count[e] == 0) count[e] = 1;
    for (int k = 0; k < 3; ++k) {
      const int v = t[e][k] + lin[e][k] / count[e];
      t[e][k] = v <= 0 ? 0 : v >= 255 ? 255 : v;
    }
  }
  if (std::abs(t[0][0] - t[1][0]) < 8 && std::abs(t[0][1] - t[1][1]) < 4 && std::abs(t[0][2] - t[1][2]) < 8) {
    const int dr = std::abs(t[0][0] - t[1][0]), dg = 2 * std::abs(t[0][1] - t[1][1]), db = std::abs(t[0][2] - t[1][2]);
    int dmax = dr;
    if (dmax < dg) dmax = dg;
    if (dmax < db) dmax = db;
    if (dmax > 0) {
      const int factor = dmax > 4 ? 2 : dmax > 2 ? 3 : 4;
      const int hi = t[1][1] >= t[0][1] ? 1 : 0, lo = 1 - hi;
      const auto raise = [&](int& v, int by) { v = v + by <= 255 ? v + by : 255; };
      raise(t[hi][1], factor * dg);
      raise(t[hi][0] - t[lo][1] > 0 ? t[hi][0] : t[lo][0], factor * dr);  // Mesa compares red with green here
      raise(t[hi][2] - t[lo][2] > 0 ? t[hi][2] : t[lo][2], factor * db);
    }
  }
  // Mesa shifts the whole of the second packed colour here, not only its blue.
  const bool keep = pack565(t[0]) < ((t[1][0] & 0xF8) << 8 | (t[1][1] & 0xFC) << 3 | t[1][2]) >> 3;
  for (int k = 0; k < 3; ++k) {
    best[0][k] = keep ? t[0][k] : t[1][k];
    best[1][k] = keep ? t[1][k] : t[0][k];
  }
}

// Mesa's storedxtencodedblock: the four-colour encoding, and for DXT1 the three-colour
// one; the latter when it errs less or when DXT1 RGBA has transparent texels.
void store_color_block(std::uint8_t* out, const Texels& src, int nx, int ny, Target target, bool have_alpha,
                       int (&best)[2][3]) {
  for (int e = 0; e < 2; ++e) best[e][0] &= 0xF8, best[e][1] &= 0xFC, best[e][2] &= 0xF8;
  int color0 = best[0][0] << 8 | best[0][1] << 3 | best[0][2] >> 3;
  int color1 = best[1][0] << 8 | best[1][1] << 3 | best[1][2] >> 3;
  int b0 = 0, b1 = 1;
  if (color0 < color1) {
    std::swap(color0, color1);
    std::swap(b0, b1);
  }
  int cv[4][3];
  for (int k = 0; k < 3; ++k) {
    cv[0][k] = best[b0][k];
    cv[1][k] = best[b1][k];
    cv[2][k] = (best[b0][k] * 2 + best[b1][k]) / 3;
    cv[3][k] = (best[b0][k] + best[b1][k] * 2) / 3;
  }
  unsigned error4 = 0;
  std::uint32_t bits4 = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      unsigned best_err = 0xFFFFFFFFu;
      int enc = 0;
      for (int c = 0; c < 4; ++c)
        if (const unsigned e = colour_error(src[j][i], cv[c]); e < best_err) best_err = e, enc = c;
      error4 += best_err;
      bits4 |= std::uint32_t(enc) << (2 * (j * 4 + i));
    }
  unsigned error3 = 0xFFFFFFFFu;
  std::uint32_t bits3 = 0;
  if (is_dxt1(target)) {
    for (int k = 0; k < 3; ++k) cv[2][k] = (best[b0][k] + best[b1][k]) / 2, cv[3][k] = 0;
    error3 = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        unsigned best_err = 0xFFFFFFFFu;
        int enc = 0;
        if (target == Target::dxt1_rgba && src[j][i][3] <= kAlphaCut) {
          enc = 3;
          best_err = 0;
        } else {
          // The endpoints swap places in the three-colour block.
          for (int c = 0; c < 3; ++c)
            if (const unsigned e = colour_error(src[j][i], cv[c]); e < best_err) best_err = e, enc = c > 1 ? c : c ^ 1;
        }
        error3 += best_err;
        bits3 |= std::uint32_t(enc) << (2 * (j * 4 + i));
      }
  }
  const bool three = error4 > error3 || have_alpha;
  const int first = three ? color1 : color0, second = three ? color0 : color1;
  const std::uint32_t bits = three ? bits3 : bits4;
  out[0] = std::uint8_t(first), out[1] = std::uint8_t(first >> 8);
  out[2] = std::uint8_t(second), out[3] = std::uint8_t(second >> 8);
  for (int k = 0; k < 4; ++k) out[4 + k] = std::uint8_t(bits >> (8 * k));
}

// Mesa's encodedxtcolorblockfaster: the endpoints are the texels of least and greatest
// weighted length (DXT1 RGBA: among the opaque ones), refined, then stored.
void encode_color_block(std::uint8_t* out, const Texels& src, int nx, int ny, Target target) {
  int low = weighted_length(src[0][0]), high = low;
  const std::uint8_t* lo = src[0][0];
  const std::uint8_t* hi = src[0][0];
  bool have_alpha = false;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (target != Target::dxt1_rgba || src[j][i][3] > kAlphaCut) {
        const int v = weighted_length(src[j][i]);
        if (v > high) high = v, hi = src[j][i];
        else if (v < low) low = v, lo = src[j][i];
      } else {
        have_alpha = true;
      }
    }
  int best[2][3] = {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
  refine_endpoints(src, nx, ny, best);
  store_color_block(out, src, nx, ny, target, have_alpha, best);
}

// Codes of the texels of one DXT5 alpha block. Mesa's arrays for them are locals
// written only for the texels inside the image; these persist per image like the
// texels (the codes of texels outside a partial block are never sampled).
struct AlphaCodes {
  std::uint8_t c[3][16] = {};
};

void write_alpha_block(std::uint8_t* out, int a0, int a1, const std::uint8_t* codes) {
  out[0] = std::uint8_t(a0);
  out[1] = std::uint8_t(a1);
  std::uint64_t bits = 0;
  for (int t = 0; t < 16; ++t) bits |= std::uint64_t(codes[t] & 7) << (3 * t);
  for (int k = 0; k < 6; ++k) out[2 + k] = std::uint8_t(bits >> (8 * k));
}

// Mesa's encodedxt5alpha, and its copy for RGTC channels (texcompress_rgtc_tmp.h
// encode_rgtc_ubyte, which also takes the shortcut for a block of one inner value): the
// eight-value encoding between the extremes (0 and 255 included when present), the
// six-value one between the inner extremes with 0 and 255 as codes 6 and 7, and that
// one again with endpoints moved by the mean error.
void encode_alpha_block(std::uint8_t* out, const Texels& src, int channel, bool rgtc, int nx, int ny, AlphaCodes& codes) {
  int base[2] = {0xFF, 0};
  bool has0 = false, has255 = false;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = src[j][i][channel];
      if (a == 0) has0 = true;
      else if (a == 255) has255 = true;
      else {
        if (a > base[1]) base[1] = a;
        if (a < base[0]) base[0] = a;
      }
    }
  if ((base[0] > base[1] && !(has0 && has255)) || (rgtc && base[0] == base[1] && !has0 && !has255)) {
    // Only 0 or only 255 (RGTC: or one other value): the first texel's value, all codes
    // 0. Mesa skips the second byte, which keeps what the storage held (zero in fresh
    // storage).
    out[0] = src[0][0][channel];
    for (int k = 2; k < 8; ++k) out[k] = 0;
    return;
  }
  unsigned error1 = 0, error2 = 0xFFFFFFFFu, error3 = 0xFFFFFFFFu;
  const int use0 = has0 ? 0 : base[0], use1 = has255 ? 255 : base[1];
  int cut[7];
  for (int k = 0; k < 7; ++k) cut[k] = std::uint8_t((use0 * (2 * k + 1) + use1 * (14 - (2 * k + 1))) / 14);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = src[j][i][channel];
      int code = 1, value = use0;
      if (a > cut[0]) code = 0, value = use1;
      else
        for (int k = 1; k < 7; ++k)
          if (a > cut[k]) {
            code = k + 1;
            value = (use1 * (7 - k) + use0 * k) / 7;
            break;
          }
      codes.c[0][4 * j + i] = std::uint8_t(code);
      const int d = std::int16_t(a - value);
      error1 += unsigned(d * d);
    }
  int test[2] = {0xFF, 0};
  if (error1 >= 32) {
    // Six values between ends[0] and ends[1], texels near 0 and 255 as those.
    const auto six = [&](const int (&ends)[2], std::uint8_t* enc) {
      int c[5];
      for (int k = 0; k < 5; ++k) c[k] = std::uint8_t((ends[0] * (10 - (2 * k + 1)) + ends[1] * (2 * k + 1)) / 10);
      unsigned error = 0;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const int a = src[j][i][channel];
          int code, d;
          if (a <= ends[0] / 2) code = 6, d = a;
          else if (a > (255 + ends[1]) / 2) code = 7, d = 255 - a;
          else if (a <= c[0]) code = 0, d = a - ends[0];
          else if (a <= c[1]) code = 2, d = a - (ends[0] * 4 + ends[1] * 1) / 5;
          else if (a <= c[2]) code = 3, d = a - (ends[0] * 3 + ends[1] * 2) / 5;
          else if (a <= c[3]) code = 4, d = a - (ends[0] * 2 + ends[1] * 3) / 5;
          else if (a <= c[4]) code = 5, d = a - (ends[0] * 1 + ends[1] * 4) / 5;
          else code = 1, d = a - ends[1];
          enc[4 * j + i] = std::uint8_t(code);
          d = std::int16_t(d);
          error += unsigned(d * d);
        }
      return error;
    };
    // Six values between the inner extremes; 0 and 255 exactly, as codes 6 and 7.
    {
      int c[5];
      for (int k = 0; k < 5; ++k) c[k] = std::uint8_t((base[0] * (10 - (2 * k + 1)) + base[1] * (2 * k + 1)) / 10);
      error2 = 0;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const int a = src[j][i][channel];
          int code, d;
          if (a == 0) code = 6, d = 0;
          else if (a == 255) code = 7, d = 0;
          else if (a <= c[0]) code = 0, d = a - base[0];
          else if (a <= c[1]) code = 2, d = a - (base[0] * 4 + base[1] * 1) / 5;
          else if (a <= c[2]) code = 3, d = a - (base[0] * 3 + base[1] * 2) / 5;
          else if (a <= c[3]) code = 4, d = a - (base[0] * 2 + base[1] * 3) / 5;
          else if (a <= c[4]) code = 5, d = a - (base[0] * 1 + base[1] * 4) / 5;
          else code = 1, d = a - base[1];
          codes.c[1][4 * j + i] = std::uint8_t(code);
          d = std::int16_t(d);
          error2 += unsigned(d * d);
        }
    }
    if (error2 > 96 && error1 > 96) {
      // Endpoints near the range's ends map to 0 and 255; move them by the mean error.
      const int spread = (base[1] - base[0]) / 28;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const int a = src[j][i][channel];
          if (a > test[1] && a < 255 - spread) test[1] = a;
          if (a < test[0] && a > spread) test[0] = a;
        }
      if (test[1] <= test[0]) test[0] = 1, test[1] = 254;
      int c[5];
      for (int k = 0; k < 5; ++k) c[k] = std::uint8_t((test[0] * (10 - (2 * k + 1)) + test[1] * (2 * k + 1)) / 10);
      int lin_low = 0, lin_high = 0, n_low = 0, n_high = 0;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const int a = src[j][i][channel];
          if (a <= test[0] / 2 || a > (255 + test[1]) / 2) continue;
          if (a <= c[0]) {
            lin_low += a - test[0];
            ++n_low;
          } else if (a <= c[4]) {
            const int k = a <= c[1] ? 1 : a <= c[2] ? 2 : a <= c[3] ? 3 : 4;
            const int d = a - (test[0] * (5 - k) + test[1] * k) / 5;
            lin_low += d, lin_high += d;
            ++n_low, ++n_high;
          } else {
            lin_high += a - test[1];
            ++n_high;
          }
        }
      lin_low = std::int16_t(lin_low), lin_high = std::int16_t(lin_high);
      if (n_low == 0) n_low = 1;
      if (n_high == 0) n_high = 1;
      test[0] = std::int16_t(test[0] + lin_low / n_low);
      if (test[0] < 0) test[0] = 0;
      test[1] = std::int16_t(test[1] + lin_high / n_high);
      if (test[1] > 255) test[1] = 255;
      error3 = six(test, codes.c[2]);
    }
  }
  if (error1 <= error2 && error1 <= error3) write_alpha_block(out, use1, use0, codes.c[0]);
  else if (error2 <= error3) write_alpha_block(out, base[0], base[1], codes.c[1]);
  else write_alpha_block(out, std::uint8_t(test[0]), std::uint8_t(test[1]), codes.c[2]);
}

void encode(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks, Target target) {
  Texels src = {};
  AlphaCodes codes;
  std::uint8_t* out = blocks;
  for (int y = 0; y < height; y += 4) {
    const int ny = height - y < 4 ? height - y : 4;
    for (int x = 0; x < width; x += 4) {
      const int nx = width - x < 4 ? width - x : 4;
      for (int j = 0; j < ny; ++j)
        std::memcpy(src[j], rgba + (std::size_t(y + j) * std::size_t(width) + std::size_t(x)) * 4, std::size_t(nx) * 4);
      if (target == Target::dxt3) {
        for (int k = 0; k < 8; ++k) {
          const std::uint8_t* row = src[k / 2][2 * (k % 2)];
          out[k] = std::uint8_t(row[3] >> 4 | (row[7] & 0xF0));
        }
        encode_color_block(out + 8, src, nx, ny, target);
        out += 16;
      } else if (target == Target::dxt5) {
        encode_alpha_block(out, src, 3, false, nx, ny, codes);
        encode_color_block(out + 8, src, nx, ny, target);
        out += 16;
      } else if (target == Target::latc1) {
        encode_alpha_block(out, src, 0, true, nx, ny, codes);
        out += 8;
      } else if (target == Target::latc2) {
        encode_alpha_block(out, src, 0, true, nx, ny, codes);
        encode_alpha_block(out + 8, src, 3, true, nx, ny, codes);
        out += 16;
      } else {
        encode_color_block(out, src, nx, ny, target);
        out += 8;
      }
    }
  }
}

}  // namespace

void encode_dxt1_rgb(const std::uint8_t* rgba, int w, int h, std::uint8_t* blocks) { encode(rgba, w, h, blocks, Target::dxt1_rgb); }
void encode_dxt1_rgba(const std::uint8_t* rgba, int w, int h, std::uint8_t* blocks) {
  encode(rgba, w, h, blocks, Target::dxt1_rgba);
}
void encode_dxt3(const std::uint8_t* rgba, int w, int h, std::uint8_t* blocks) { encode(rgba, w, h, blocks, Target::dxt3); }
void encode_dxt5(const std::uint8_t* rgba, int w, int h, std::uint8_t* blocks) { encode(rgba, w, h, blocks, Target::dxt5); }
void encode_latc1(const std::uint8_t* rgba, int w, int h, std::uint8_t* blocks) { encode(rgba, w, h, blocks, Target::latc1); }
void encode_latc2(const std::uint8_t* rgba, int w, int h, std::uint8_t* blocks) { encode(rgba, w, h, blocks, Target::latc2); }

}  // namespace mgl::codec
