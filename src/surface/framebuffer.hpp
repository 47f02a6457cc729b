// The drawable: colour, depth, stencil and accumulation buffers of one context.
//
// Colour is RGBA8 with bytes in R, G, B, A memory order (OSMESA_RGBA), held as one
// little-endian uint32 per pixel. It lives either in the caller's memory (rendered into
// directly, never copied) or in a buffer the framebuffer owns. GL's window row y is
// found through an origin and a signed row stride, so a caller's buffer may be stored
// bottom-up (GL and OSMesa's default) or top-down.
//
// Depth is one uint32 per pixel holding the value in the configured bit depth
// (0 .. 2^bits - 1); stencil one byte per pixel. Both are owned, bottom-up, unpadded.
// Owned buffers start as zeros without being written (util/large_alloc.hpp): a buffer is
// faulted in by its first clear, on huge pages when large, and not at all if unused.
#pragma once

#include "util/large_alloc.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>

namespace mgl {

static_assert(std::endian::native == std::endian::little,
              "colour packing assumes a little-endian host");

struct SurfaceConfig {
  int depth_bits = 24;   // 0, 16, 24 or 32
  int stencil_bits = 8;  // 0 or 8
  int accum_bits = 0;    // 0 or 16 per channel
  bool double_buffer = false;
};

class Framebuffer {
 public:
  // Attaches storage for a width x height drawable. `external` may be null, in which
  // case the colour buffer is owned. row_length is in pixels (0 means width).
  void attach(const SurfaceConfig& config, void* external, int width, int height,
              int row_length, bool y_up);

  // A double-buffered drawable's front colour buffer, after attach() made the back
  // (owned): the caller's memory laid out as `row_length` and `y_up` say, or owned when
  // `external` is null. Drawing and reading go to the back until select_color().
  void attach_front(void* external, int row_length, bool y_up);
  bool has_front() const { return front_.origin != nullptr; }
  // The colour buffers drawing writes (§ 4.2.1: the front, the back or both of a
  // double-buffered drawable; a single-buffered one has only its front, which it always
  // writes) and the one read_row() reads. Binned work must be flushed before a change.
  void select_color(bool draw_front, bool draw_back, bool read_front);
  bool draws_front() const { return draw_front_; }
  bool draws_back() const { return draw_back_; }
  // How many colour buffers drawing writes (2 only for the front and back together),
  // and the one color_row() addresses: the i-th of them (0 the back when both).
  int draw_color_count() const { return draw_count_; }
  void draw_color(int i) {
    color_origin_ = draw_views_[i].origin;
    color_stride_ = draw_views_[i].stride;
  }
  // Drawing into two colour buffers runs the same commands once per buffer from the same
  // depth and stencil (a fragment is tested and updates them once, then is written to
  // each buffer): these keep a copy of both before the first run and put it back before
  // the next. The copy's storage is kept for the next time.
  void save_depth_stencil();
  void restore_depth_stencil();
  const std::uint32_t* read_row(int y) const { return read_origin_ + static_cast<std::ptrdiff_t>(y) * read_stride_; }
  // A double-buffered drawable's swap: the back's pixels copied to the front.
  void copy_back_to_front();

  int width() const { return width_; }
  int height() const { return height_; }
  bool attached() const { return width_ > 0; }

  std::uint32_t* color_row(int y) { return color_origin_ + static_cast<std::ptrdiff_t>(y) * color_stride_; }
  const std::uint32_t* color_row(int y) const { return color_origin_ + static_cast<std::ptrdiff_t>(y) * color_stride_; }
  std::uint32_t* depth_row(int y) { return depth_.data() + static_cast<std::ptrdiff_t>(y) * width_; }
  const std::uint32_t* depth_row(int y) const { return depth_.data() + static_cast<std::ptrdiff_t>(y) * width_; }
  std::uint8_t* stencil_row(int y) { return stencil_.data() + static_cast<std::ptrdiff_t>(y) * width_; }
  // The accumulation buffer: four int16 per pixel (RGBA, value / 32767), as Mesa's RGBA16_SNORM.
  std::int16_t* accum_row(int y) { return accum_.data() + static_cast<std::ptrdiff_t>(y) * width_ * 4; }
  bool has_accum() const { return accum_bits_ > 0; }

  bool has_depth() const { return depth_bits_ > 0; }
  bool has_stencil() const { return stencil_bits_ > 0; }
  int depth_bits() const { return depth_bits_; }
  int stencil_bits() const { return stencil_bits_; }
  int accum_bits() const { return accum_bits_; }
  // The largest depth value, 2^depth_bits - 1.
  std::uint32_t depth_max() const { return depth_max_; }

  // Start of the caller's or the owned colour memory, as OSMesaGetColorBuffer reports it.
  void* color_base() { return color_base_; }
  int row_length() const { return row_length_; }
  bool y_up() const { return y_up_; }
  std::uint32_t* depth_data() { return depth_.data(); }

 private:
  int width_ = 0, height_ = 0, row_length_ = 0;
  bool y_up_ = true;
  int depth_bits_ = 0, stencil_bits_ = 0, accum_bits_ = 0;
  std::uint32_t depth_max_ = 0;
  void* color_base_ = nullptr;
  std::uint32_t* color_origin_ = nullptr;  // the colour buffer drawn into
  std::ptrdiff_t color_stride_ = 0;
  const std::uint32_t* read_origin_ = nullptr;  // the colour buffer read
  std::ptrdiff_t read_stride_ = 0;
  struct ColorView {
    std::uint32_t* origin = nullptr;
    std::ptrdiff_t stride = 0;
  };
  ColorView back_, front_;  // of a double-buffered drawable (front_ empty otherwise)
  ColorView draw_views_[2];  // the draw_count_ buffers drawing writes, back first
  int draw_count_ = 1;
  bool draw_front_ = false, draw_back_ = true;
  util::ZeroedArray<std::uint32_t> saved_depth_;
  util::ZeroedArray<std::uint8_t> saved_stencil_;
  util::ZeroedArray<std::uint32_t> owned_front_;
  util::ZeroedArray<std::uint32_t> owned_color_;
  util::ZeroedArray<std::uint32_t> depth_;
  util::ZeroedArray<std::uint8_t> stencil_;
  util::ZeroedArray<std::int16_t> accum_;
};

// Converts a float in [0, 1] to an n-bit unsigned normalized value (n <= 23) the way
// Mesa does (float_to_ubyte, lp_build_clamped_float_to_unsigned_norm): scale by
// (2^n - 1) / 2^n, then add 2^(23 - n) so that the float addition itself rounds the
// result, to nearest-even, into the low n bits of the mantissa.
template <int Bits>
inline std::uint32_t float_to_unorm(float c) {
  static_assert(Bits <= 23);
  if (!(c > 0.0f)) return 0;  // NaN too
  if (c >= 1.0f) return (1u << Bits) - 1u;
  constexpr float kScale = static_cast<float>(((1u << Bits) - 1u)) / static_cast<float>(1u << Bits);
  constexpr float kBias = static_cast<float>(1u << (23 - Bits));
  const float biased = c * kScale + kBias;  // two roundings (the build never fuses them)
  return std::bit_cast<std::uint32_t>(biased) & ((1u << Bits) - 1u);
}

// Packs a colour into RGBA8.
inline std::uint32_t pack_rgba8(float r, float g, float b, float a) {
  return float_to_unorm<8>(r) | (float_to_unorm<8>(g) << 8) | (float_to_unorm<8>(b) << 16) |
         (float_to_unorm<8>(a) << 24);
}

}  // namespace mgl
