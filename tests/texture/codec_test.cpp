// miniGL's FXT1 and ETC2/EAC codecs (src/texture/fxt1.cpp, etc2.cpp) against Mesa's,
// through Mesa's GL in the same run: FXT1 images encoded by glTexImage2D and read back
// with glGetCompressedTexImage, byte for byte; random and structured compressed images
// uploaded with glCompressedTexImage2D and read back decoded with glGetTexImage, texel
// for texel.
#include <catch2/catch.hpp>

#include "codec_probe.hpp"
#include "texture/etc2.hpp"
#include "texture/fxt1.hpp"

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

using mgl::codec_probe::Job;

constexpr unsigned kRgbFxt1 = 0x86B0, kRgbaFxt1 = 0x86B1;
constexpr unsigned kRgba = 0x1908, kRed = 0x1903, kRg = 0x8227;
constexpr unsigned kUnsignedByte = 0x1401, kUnsignedShort = 0x1403, kShort = 0x1402;

std::vector<std::uint8_t> random_bytes(std::mt19937& rng, std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (auto& b : v) b = std::uint8_t(rng());
  return v;
}

// Images the encoder takes different paths for: noise, smooth gradients, few colours,
// a flat colour, opaque with transparent black holes, translucent, alpha about the
// encoder's opacity threshold (253), all transparent.
std::vector<std::uint8_t> structured_image(int kind, int w, int h, std::mt19937& rng) {
  std::vector<std::uint8_t> v(std::size_t(w) * std::size_t(h) * 4);
  const std::uint8_t palette[4][4] = {{255, 0, 0, 255}, {0, 128, 255, 255}, {30, 200, 40, 90}, {0, 0, 0, 0}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* t = &v[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
      const std::uint32_t r = rng();
      switch (kind % 9) {
        case 0: for (int c = 0; c < 4; ++c) t[c] = std::uint8_t(r >> (8 * c)); break;
        case 1: t[0] = std::uint8_t(x * 255 / std::max(1, w - 1)); t[1] = std::uint8_t(y * 255 / std::max(1, h - 1));
                t[2] = std::uint8_t((x + y) * 7); t[3] = 255; break;
        case 2: std::memcpy(t, palette[r % 2], 4); break;
        case 3: t[0] = 77; t[1] = 150; t[2] = 200; t[3] = 255; break;
        case 4: std::memcpy(t, palette[(r % 5 == 0) ? 3 : r % 2], 4); break;  // holes
        case 5: for (int c = 0; c < 3; ++c) t[c] = std::uint8_t(r >> (8 * c)); t[3] = std::uint8_t(x * 40 + y * 3); break;
        case 6: std::memcpy(t, palette[r % 4], 4); break;
        case 7: for (int c = 0; c < 3; ++c) t[c] = std::uint8_t(r >> (8 * c)); t[3] = std::uint8_t((x / 8) % 2 ? 252 + (r >> 24) % 4 : 253 + (r >> 24) % 3); break;
        default: std::memset(t, 0, 4); break;
      }
    }
  return v;
}

// miniGL's decoded FXT1 image as glGetTexImage(GL_RGBA, GL_UNSIGNED_BYTE) reads it,
// texel by texel (decode_texel) or block by block (decode_block_rgb / _rgba, what
// uploads use).
std::vector<std::uint8_t> fxt1_decoded(const std::vector<std::uint8_t>& blocks, int w, int h, bool rgb, bool by_block) {
  std::vector<std::uint8_t> out(std::size_t(w) * std::size_t(h) * 4);
  const int across = (w + 7) / 8;
  std::uint8_t block[32][4];
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* t = &out[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
      const std::uint8_t* b = &blocks[(std::size_t(y / 4) * std::size_t(across) + std::size_t(x / 8)) * 16];
      if (by_block) {
        (rgb ? mgl::fxt1::decode_block_rgb : mgl::fxt1::decode_block_rgba)(b, block);
        std::memcpy(t, block[8 * (y % 4) + x % 8], 4);
        continue;
      }
      mgl::fxt1::decode_texel(b, x % 8, y % 4, t);
      if (rgb) t[3] = 255;
    }
  return out;
}

int first_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size()) return -2;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return int(i);
  return -1;
}

const int kSizes[][2] = {{8, 4}, {16, 16}, {1, 1}, {3, 5}, {12, 7}, {33, 9}, {64, 32}, {2, 64}};

}  // namespace

TEST_CASE("FXT1 encoder: the bytes of Mesa's glGetCompressedTexImage", "[texture][compressed][fxt1]") {
  std::mt19937 rng(1234);
  std::vector<Job> jobs;
  for (unsigned f : {kRgbFxt1, kRgbaFxt1})
    for (int kind = 0; kind < 9; ++kind)
      for (const auto& s : kSizes) {
        Job j;
        j.internal_format = f;
        j.width = s[0];
        j.height = s[1];
        j.data = structured_image(kind, s[0], s[1], rng);
        jobs.push_back(std::move(j));
      }
  mgl::codec_probe::mesa::run(jobs);
  int blocks = 0;
  for (const Job& j : jobs) {
    INFO("format 0x" << std::hex << j.internal_format << std::dec << " " << j.width << "x" << j.height);
    REQUIRE(j.error == 0);
    std::vector<std::uint8_t> ours(mgl::fxt1::image_bytes(j.width, j.height));
    mgl::fxt1::encode(j.width, j.height, j.internal_format == kRgbFxt1, j.data.data(), std::size_t(j.width) * 4,
                      ours.data());
    CHECK(first_difference(ours, j.compressed_bytes) == -1);
    blocks += int(ours.size() / 16);
  }
  CHECK(blocks > 300);
}

TEST_CASE("FXT1 decoder: Mesa's texels of random blocks of every mode", "[texture][compressed][fxt1]") {
  std::mt19937 rng(99);
  std::vector<Job> jobs;
  for (unsigned f : {kRgbFxt1, kRgbaFxt1})
    for (const auto& s : kSizes) {
      Job j;
      j.internal_format = f;
      j.width = s[0];
      j.height = s[1];
      j.compressed = true;
      j.data = random_bytes(rng, mgl::fxt1::image_bytes(s[0], s[1]));
      // Every mode (bits 125-127) among the blocks, the MIXED alpha bit (124) both ways.
      for (std::size_t b = 0; b < j.data.size() / 16; ++b) j.data[b * 16 + 15] = std::uint8_t((j.data[b * 16 + 15] & 0x0F) | ((b * 0x10 + rng()) & 0xF0));
      j.read_format = kRgba;
      j.read_type = kUnsignedByte;
      j.read_bytes = std::size_t(s[0]) * std::size_t(s[1]) * 4;
      jobs.push_back(std::move(j));
    }
  mgl::codec_probe::mesa::run(jobs);
  for (const Job& j : jobs) {
    INFO("format 0x" << std::hex << j.internal_format << std::dec << " " << j.width << "x" << j.height);
    REQUIRE(j.error == 0);
    CHECK(j.compressed_bytes == j.data);
    for (bool by_block : {false, true})
      CHECK(first_difference(fxt1_decoded(j.data, j.width, j.height, j.internal_format == kRgbFxt1, by_block), j.texels) ==
            -1);
  }
}

TEST_CASE("ETC2/EAC decoder: Mesa's texels of random and mode-forcing blocks", "[texture][compressed][etc2]") {
  using mgl::etc2::Format;
  struct F {
    unsigned gl;
    Format f;
    unsigned read_format, read_type;
  };
  const F formats[] = {{0x9274, Format::rgb8, kRgba, kUnsignedByte},
                       {0x9276, Format::rgb8_punchthrough_a1, kRgba, kUnsignedByte},
                       {0x9278, Format::rgba8_eac, kRgba, kUnsignedByte},
                       {0x9270, Format::r11, kRed, kUnsignedShort},
                       {0x9271, Format::signed_r11, kRed, kShort},
                       {0x9272, Format::rg11, kRg, kUnsignedShort},
                       {0x9273, Format::signed_rg11, kRg, kShort}};
  std::mt19937 rng(7);
  std::vector<Job> jobs;
  for (const F& f : formats)
    for (const auto& s : kSizes) {
      Job j;
      j.internal_format = f.gl;
      j.width = s[0];
      j.height = s[1];
      j.compressed = true;
      j.data = random_bytes(rng, mgl::etc2::image_bytes(f.f, s[0], s[1]));
      // Colour blocks: force each mode in turn (individual/differential by bit 33, T,
      // H and planar by an overflowing R, G or B with its difference).
      const int bb = mgl::etc2::block_bytes(f.f);
      if (f.f == Format::rgb8 || f.f == Format::rgb8_punchthrough_a1 || f.f == Format::rgba8_eac)
        for (std::size_t b = 0; b < j.data.size() / std::size_t(bb); ++b) {
          std::uint8_t* c = &j.data[b * std::size_t(bb) + (f.f == Format::rgba8_eac ? 8 : 0)];
          switch (b % 5) {
            case 0: break;
            case 1: c[0] = std::uint8_t(0xF8 | 3); c[3] |= 2; break;            // R + dR > 31: T
            case 2: c[0] = 0x40; c[1] = std::uint8_t(0x00 | 4); c[3] |= 2; break;  // G + dG < 0: H
            case 3: c[0] = 0x40; c[1] = 0x40; c[2] = std::uint8_t(0xF8 | 2); c[3] |= 2; break;  // planar
            default: c[0] = 0x40; c[1] = 0x40; c[2] = 0x40; c[3] |= 2; break;  // differential
          }
        }
      // EAC: a zero multiplier and the signed -128 base now and then.
      if (f.f != Format::rgb8 && f.f != Format::rgb8_punchthrough_a1)
        for (std::size_t b = 0; b < j.data.size() / 8; b += 3) {
          if (f.f == Format::rgba8_eac && b % 2) continue;
          j.data[b * 8 + 1] &= 0x0F;
          if (b % 2 == 0) j.data[b * 8] = 0x80;
        }
      j.read_format = f.read_format;
      j.read_type = f.read_type;
      j.read_bytes = std::size_t(s[0]) * std::size_t(s[1]) * std::size_t(mgl::etc2::decoded_bytes(f.f));
      jobs.push_back(std::move(j));
    }
  mgl::codec_probe::mesa::run(jobs);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& j = jobs[k];
    const F& f = formats[k / std::size(kSizes)];
    INFO("format 0x" << std::hex << j.internal_format << std::dec << " " << j.width << "x" << j.height);
    REQUIRE(j.error == 0);
    CHECK(j.compressed_bytes == j.data);
    std::vector<std::uint8_t> ours(j.read_bytes);
    mgl::etc2::decode(f.f, j.data.data(), j.width, j.height, ours.data(),
                      std::size_t(j.width) * std::size_t(mgl::etc2::decoded_bytes(f.f)));
    CHECK(first_difference(ours, j.texels) == -1);
  }
}
