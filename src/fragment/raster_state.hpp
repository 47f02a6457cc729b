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

// The stencil test as the walks run it (fragment/stages.inl, stencil_depth): the
// reference masked, and the operations that cannot apply dropped to KEEP, so that
// stencil_depth() skips them by one predictable branch. Under ALWAYS no fragment fails
// the stencil test (sfail never applies); without a depth test every fragment passing it
// passes both (zfail never applies). quads_stencil (ALWAYS, INCR_WRAP on zpass, no depth
// test failing): shade_tested 148.1 M -> 135.5 M instructions a frame at 512x512.
struct StencilOps {
  std::uint32_t ref = 0, ref_masked = 0, value_mask = 0xFF, write_mask = 0xFF;
  GLenum func = GL_ALWAYS, fail = GL_KEEP, zfail = GL_KEEP, zpass = GL_KEEP;
  bool whole_write = true;  // the write mask keeps no bit: the result is stored as it is
  bool writes = false;      // an operation that can apply changes a stored bit
  bool operator==(const StencilOps&) const = default;
};

// What the walks choose from the rest of a RasterState and the framebuffer, derived
// once per state change (derive_choices, at validation) instead of for every primitive.
struct RasterChoices {
  bool depth = false;  // the depth test runs: enabled, and the framebuffer has a depth buffer
  // The span walks' depth mode (raster/span_walks.hpp): 0 no depth test, 1 GL_LESS,
  // 2 GL_LEQUAL, 3 any function.
  std::uint8_t depth_mode = 0;
  std::uint8_t depth_bits = 24;  // the depth buffer's bits: 16, 24 or 32
  // The span walk's index in its table (raster/span_kernel.inl, walk_for_key).
  std::uint8_t walk_key = 0;
  bool saturate_add = false;  // the blend is is_saturate_add()'s
  // The alpha test, the stencil test or the logic op is on: the walks run § 4.1's
  // stages in order, in the span loop of the tested keys' box walks and out of line in
  // the others (an occlusion query's counter does too, per walk).
  bool tested = false;
  StencilOps stencil;  // when the snapshot's stencil test is enabled
  bool operator==(const RasterChoices&) const = default;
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
  // Derived from the fields above by derive_choices(), after the last of them is set.
  RasterChoices choices;
  // Snapshots equal by value share one slot of a submission (backend/tiles.cpp).
  bool operator==(const RasterState&) const = default;
};

// Blending with SRC_ALPHA and ONE_MINUS_SRC_ALPHA (the span walks' blend key 2).
inline bool is_alpha_blend(const BlendSnapshot& b) {
  return b.src_rgb == GL_SRC_ALPHA && b.src_alpha == GL_SRC_ALPHA && b.dst_rgb == GL_ONE_MINUS_SRC_ALPHA &&
         b.dst_alpha == GL_ONE_MINUS_SRC_ALPHA && b.equation_rgb == GL_FUNC_ADD && b.equation_alpha == GL_FUNC_ADD;
}

// The antialiasing blend of § 3.5.6's polygon smoothing: GL_SRC_ALPHA_SATURATE, GL_ONE and
// GL_FUNC_ADD (the span walks' blend_saturate_add).
inline bool is_saturate_add(const BlendSnapshot& b) {
  return b.src_rgb == GL_SRC_ALPHA_SATURATE && (b.src_alpha == GL_SRC_ALPHA_SATURATE || b.src_alpha == GL_ONE) &&
         b.dst_rgb == GL_ONE && b.dst_alpha == GL_ONE && b.equation_rgb == GL_FUNC_ADD &&
         b.equation_alpha == GL_FUNC_ADD;
}

// The span walks' tables (raster/span_kernel.inl, walk_for_key): the plain walks by
// depth mode (bits 0-1) and blend (key / 4) up to kPlainWalkKeys, then the colour sum's
// four walks, then the plain keys again for draws with the alpha test, the stencil test
// or the logic op (whose box walk runs them in its span loop); the shaded walks
// (texturing or fog) by the plain key alone, in their own table.
inline constexpr int kPlainWalkKeys = 12, kFirstTestedWalkKey = kPlainWalkKeys + 4, kTestedWalkKeys = kPlainWalkKeys;

// Fills s.choices from the rest of `s` for drawing into `fb`.
inline void derive_choices(RasterState& s, const Framebuffer& fb) {
  RasterChoices& c = s.choices;
  c = RasterChoices{};
  c.depth = s.depth_test && fb.has_depth();
  c.depth_mode = !c.depth ? 0 : s.depth_func == GL_LESS ? 1 : s.depth_func == GL_LEQUAL ? 2 : 3;
  c.depth_bits = fb.depth_max() == 0xFFFFu ? 16 : fb.depth_max() == 0xFFFFFFu ? 24 : 32;
  const int blend = !s.blend.enabled ? 0 : is_alpha_blend(s.blend) ? 2 : 1;
  c.tested = s.alpha.enabled || s.stencil.enabled || s.logic_op;
  if (s.shade || !s.color_sum)
    c.walk_key = static_cast<std::uint8_t>(c.depth_mode + 4 * blend + (c.tested && !s.shade ? kFirstTestedWalkKey : 0));
  else
    c.walk_key = static_cast<std::uint8_t>(kPlainWalkKeys + (c.depth_mode != 0 ? 1 : 0) + (s.blend.enabled ? 2 : 0));
  c.saturate_add = is_saturate_add(s.blend);
  if (s.stencil.enabled) {
    const StencilSnapshot& st = s.stencil;
    StencilOps& o = c.stencil;
    o.ref = st.ref;
    o.ref_masked = st.ref & st.value_mask;
    o.value_mask = st.value_mask;
    o.write_mask = st.write_mask;
    o.func = st.func;
    o.fail = st.func == GL_ALWAYS ? GLenum(GL_KEEP) : st.fail;
    o.zfail = c.depth && st.func != GL_NEVER ? st.zfail : GLenum(GL_KEEP);
    o.zpass = st.func != GL_NEVER ? st.zpass : GLenum(GL_KEEP);
    o.whole_write = st.write_mask == 0xFFu;
    o.writes = (st.write_mask & 0xFFu) != 0 && (o.fail != GL_KEEP || o.zfail != GL_KEEP || o.zpass != GL_KEEP);
  }
}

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
