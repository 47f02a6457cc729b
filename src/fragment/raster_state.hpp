// The immutable snapshot of state that the back end needs (rasterization and
// per-fragment operations). It is validated from the context before primitives are
// handed over, holds no pointers into the context, and so can be shared by tile
// workers running while the application changes GL state.
#pragma once

#include "surface/framebuffer.hpp"

#include <GL/gl.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>

namespace mgl::fragment {

struct ShadeState;
bool same_shading(const ShadeState& a, const ShadeState& b);

// Blending as llvmpipe performs it on RGBA8: in 8-bit fixed point (fragment/blend.hpp).
// Factors and the equation are GL's enums; the constant colour is already converted to
// RGBA8, as llvmpipe converts it once per state change.
struct BlendSnapshot {
  bool enabled = false;
  GLenum src_rgb = GL_ONE, dst_rgb = GL_ZERO, src_alpha = GL_ONE, dst_alpha = GL_ZERO;
  GLenum equation_rgb = GL_FUNC_ADD, equation_alpha = GL_FUNC_ADD;
  std::uint32_t color = 0;  // RGBA8, R in the low byte like the colour buffer
  bool operator==(const BlendSnapshot&) const = default;
};

// Texturing, the colour sum and fog of a draw that uses texturing or fog
// (fragment/shade.hpp), shared by the draw's pieces; null otherwise. Compared by value.
struct ShadeRef {
  std::shared_ptr<const ShadeState> state;
  explicit operator bool() const { return state != nullptr; }
  bool operator==(const ShadeRef& o) const {
    return state == o.state || (state && o.state && same_shading(*state, *o.state));
  }
};

// The alpha test (GL 1.5 § 4.1.4) as llvmpipe runs it on RGBA8: the reference already in
// 8 bits, compared with the fragment's alpha byte (fragment/stages.hpp).
struct AlphaSnapshot {
  bool enabled = false;
  GLenum func = GL_ALWAYS;
  std::uint32_t ref = 0;
  bool operator==(const AlphaSnapshot&) const = default;
};

// The stencil test (§ 4.1.5) on an 8-bit stencil buffer: the reference clamped to
// [0, 255], the masks cut to 8 bits, as Mesa's state tracker hands them to llvmpipe.
// Enabled only when the framebuffer has stencil bits.
struct StencilSnapshot {
  bool enabled = false;
  GLenum func = GL_ALWAYS;
  std::uint32_t ref = 0, value_mask = 0xFF, write_mask = 0xFF;
  GLenum fail = GL_KEEP, zfail = GL_KEEP, zpass = GL_KEEP;
  bool operator==(const StencilSnapshot&) const = default;
};

struct RasterState {
  // Per-fragment operations (GL 1.5 chapter 4).
  bool depth_test = false;
  GLenum depth_func = GL_LESS;
  bool depth_write = true;
  AlphaSnapshot alpha;
  StencilSnapshot stencil;
  BlendSnapshot blend;  // disabled while the logic op is on (§ 4.1.10)
  bool logic_op = false;  // GL_COLOR_LOGIC_OP
  GLenum logic_op_mode = GL_COPY;
  std::uint32_t color_write_mask = 0xFFFFFFFFu;  // per byte: 0xFF where glColorMask allows writing
  bool flat_shading = false;
  bool color_sum = false;  // add the secondary colour to the primary (§ 3.9), unless `shade` does
  ShadeRef shade;
  // Polygon stipple (§ 3.5.5): 32 rows of 32 bits, bottom row first, MSB leftmost.
  std::array<std::uint8_t, 128> polygon_stipple{};
  // The active occlusion query's counter (state/query_state.hpp), null when none: the
  // walks add the fragments that pass every test of § 4.1 to it.
  std::atomic<std::uint64_t>* samples_passed = nullptr;
  // Snapshots equal by value share one slot of a submission (backend/tiles.cpp).
  bool operator==(const RasterState&) const = default;
};

// Depth value conversion from window z to the buffer's integer format, as llvmpipe
// converts (lp_build_clamped_float_to_unsigned_norm): 16-bit values round through the
// float mantissa like colours; a 24-bit value is the float product rounded to nearest;
// 32-bit values go through double precision here.
inline std::uint32_t depth_to_fixed(float z, std::uint32_t depth_max) {
  if (!(z > 0.0f)) return 0;  // also catches NaN
  if (z >= 1.0f) return depth_max;
  if (depth_max > 0xFFFFFFu) return static_cast<std::uint32_t>(static_cast<double>(z) * depth_max + 0.5);
  if (depth_max == 0xFFFFFFu) return static_cast<std::uint32_t>(std::lrint(z * 16777215.0f));
  return float_to_unorm<16>(z);  // the remaining format: 16 bits
}

// False on a worker while it runs a submission's commands again for a second colour
// buffer (backend/tiles.hpp): a fragment counts once in an occlusion query (§ 4.1.7).
inline thread_local bool count_samples = true;

// The counter a walk adds the fragments that pass to: null when nothing counts them.
inline std::atomic<std::uint64_t>* samples_counter(const RasterState& s) {
  return count_samples ? s.samples_passed : nullptr;
}

}  // namespace mgl::fragment
