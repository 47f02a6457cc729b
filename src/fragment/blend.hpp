// Blending (GL 1.5 § 4.1.7) on RGBA8 the way llvmpipe does it for unorm8 colour
// buffers, so that results agree bit for bit (Mesa 22.3, lp_bld_blend_aos.c,
// lp_bld_blend.c, lp_bld_arit.c):
//  - the fragment colour is first converted to 8 bits exactly as an unblended write
//    converts it; factors, products and sums are then 8-bit integers;
//  - a product is a*b/255 rounded to nearest, computed as (t + (t >> 8) + 128) >> 8 with
//    t = a*b (lp_build_mul_norm), which is exact for every pair of bytes;
//  - 1 - x is 255 - x; SRC_ALPHA_SATURATE is min(As, 255 - Ad) for R, G, B and 1 for A;
//  - FUNC_ADD saturates at 255, the subtractions at 0 (paddusb / psubusb);
//  - MIN and MAX ignore the factors (Mesa's state tracker sets them to ONE);
//  - the constant colour is converted once with the colour-buffer conversion
//    (float_to_ubyte).
// llvmpipe would lerp when the source and destination factors are complementary and
// "not alpha dependent", but its AoS path only calls that case when the source factor
// equals the destination factor, which complementary factors never do, so the plain
// two products above are what it computes.
#pragma once

#include "fragment/raster_state.hpp"
#include "state/blend_state.hpp"
#include "surface/framebuffer.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cstdint>

namespace mgl::fragment {

inline std::uint32_t mul_unorm8(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t t = a * b;
  return (t + (t >> 8) + 0x80u) >> 8;
}

inline std::uint32_t channel(std::uint32_t rgba, int c) { return (rgba >> (8 * c)) & 0xFFu; }

// Factor `f` for channel c (3 is alpha) of source s, destination d, constant k.
inline std::uint32_t blend_factor(GLenum f, int c, std::uint32_t s, std::uint32_t d, std::uint32_t k) {
  switch (f) {
    case GL_ZERO: return 0;
    case GL_ONE: return 255;
    case GL_SRC_COLOR: return channel(s, c);
    case GL_ONE_MINUS_SRC_COLOR: return 255 - channel(s, c);
    case GL_DST_COLOR: return channel(d, c);
    case GL_ONE_MINUS_DST_COLOR: return 255 - channel(d, c);
    case GL_SRC_ALPHA: return channel(s, 3);
    case GL_ONE_MINUS_SRC_ALPHA: return 255 - channel(s, 3);
    case GL_DST_ALPHA: return channel(d, 3);
    case GL_ONE_MINUS_DST_ALPHA: return 255 - channel(d, 3);
    case GL_CONSTANT_COLOR: return channel(k, c);
    case GL_ONE_MINUS_CONSTANT_COLOR: return 255 - channel(k, c);
    case GL_CONSTANT_ALPHA: return channel(k, 3);
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 255 - channel(k, 3);
    case GL_SRC_ALPHA_SATURATE: return c == 3 ? 255 : std::min(channel(s, 3), 255 - channel(d, 3));
    default: return 0;  // unreachable: the entry points accept only the factors above
  }
}

inline std::uint32_t blend_equation(GLenum eq, std::uint32_t ts, std::uint32_t td) {
  switch (eq) {
    case GL_FUNC_SUBTRACT: return ts > td ? ts - td : 0;
    case GL_FUNC_REVERSE_SUBTRACT: return td > ts ? td - ts : 0;
    case GL_MIN: return std::min(ts, td);
    case GL_MAX: return std::max(ts, td);
    default: return std::min(ts + td, 255u);  // GL_FUNC_ADD
  }
}

// The blended RGBA8 colour of source s over destination d.
inline std::uint32_t blend_rgba8(const BlendSnapshot& b, std::uint32_t s, std::uint32_t d) {
  std::uint32_t out = 0;
  for (int c = 0; c < 4; ++c) {
    const std::uint32_t sc = channel(s, c), dc = channel(d, c);
    const GLenum eq = c == 3 ? b.equation_alpha : b.equation_rgb;
    std::uint32_t v;
    if (eq == GL_MIN || eq == GL_MAX) {
      v = blend_equation(eq, sc, dc);
    } else {
      const GLenum sf = c == 3 ? b.src_alpha : b.src_rgb, df = c == 3 ? b.dst_alpha : b.dst_rgb;
      v = blend_equation(eq, mul_unorm8(sc, blend_factor(sf, c, s, d, b.color)),
                         mul_unorm8(dc, blend_factor(df, c, s, d, b.color)));
    }
    out |= v << (8 * c);
  }
  return out;
}

// The back end's snapshot of the blend state, GL_BLEND enabled or not.
inline BlendSnapshot blend_snapshot(const BlendState& b, bool enabled) {
  BlendSnapshot s;
  s.enabled = enabled;
  s.src_rgb = b.src_rgb;
  s.dst_rgb = b.dst_rgb;
  s.src_alpha = b.src_alpha;
  s.dst_alpha = b.dst_alpha;
  s.equation_rgb = b.equation_rgb;
  s.equation_alpha = b.equation_alpha;
  s.color = pack_rgba8(b.color.r, b.color.g, b.color.b, b.color.a);
  return s;
}

// glColorMask as a per-byte mask of the RGBA8 pixel; nothing under glDrawBuffer(GL_NONE)
// (§ 4.2.1: fragments still update depth and stencil, and count in occlusion queries).
inline std::uint32_t color_write_mask(const BlendState& b, GLenum draw_buffer) {
  if (draw_buffer == GL_NONE) return 0;
  std::uint32_t m = 0;
  for (int c = 0; c < 4; ++c)
    if (b.color_mask[static_cast<std::size_t>(c)]) m |= 0xFFu << (8 * c);
  return m;
}

}  // namespace mgl::fragment
