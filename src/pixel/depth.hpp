// Depth values in client memory (GL 1.5 § 3.6.4 and § 4.3.2 for DEPTH_COMPONENT), as
// Mesa's _mesa_unpack_depth_span and _mesa_pack_depth_span convert them (main/pack.c,
// with the macros of main/macros.h: truncating scales, not _mesa_format_convert's
// rounding). The stored side (a texture's or the depth buffer's words) is the caller's.
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

namespace mgl::pixel {

// One client depth value of `type` as a float; `clamp` is set for the types whose
// values may leave [0, 1] (signed and float), which Mesa clamps before storing.
float depth_to_float(GLenum type, const std::uint8_t* p, bool& clamp);

// `n` depths into client values of `type` (no byte swapping).
void pack_depth_span(const float* d, std::size_t n, GLenum type, std::uint8_t* dst);

// GL_DEPTH_SCALE and GL_DEPTH_BIAS (§ 3.6.5), then the clamp to [0, 1], unfused.
void scale_and_bias_depth(float* d, std::size_t n, float scale, float bias);

// A stored depth word of a `bits`-bit buffer (16, 24 or 32) as Mesa's
// _mesa_unpack_float_z_row reads it.
float stored_depth_to_float(std::uint32_t z, int bits);

// The same word as llvmpipe's sampler reads a UNORM depth texel
// (lp_build_unsigned_norm_to_float): z times the float nearest 1 / (2^bits - 1) for 16
// and 24 bits; for 32, the top 23 bits times the float nearest 2^23 / (2^23 - 1).
float sampled_depth(std::uint32_t z, int bits);

// glDrawPixels' depth as llvmpipe samples it from the texture Mesa's state tracker
// stores the image in (st_cb_drawpixels.c make_texture): Z16 for GL_UNSIGNED_SHORT, Z32
// for GL_UNSIGNED_INT, Z32F for GL_FLOAT and Z24X8 for the other types, each filled by
// _mesa_unpack_depth_span (truncating). `v` is the client value as depth_to_float gives
// it after the depth scale and bias and the clamp to [0, 1].
float drawpixels_depth(GLenum type, float v);
// The same for the client value at `p` when no scale or bias applies: Mesa then copies
// GL_UNSIGNED_SHORT and GL_UNSIGNED_INT images into Z16 and Z32 as they are.
float drawpixels_depth(GLenum type, const std::uint8_t* p);

// C's double-to-unsigned conversion as x86-64 does it (NaN and out of range give 0 in
// the low bits), without the undefined behaviour.
std::uint64_t trunc_u64(double v);

}  // namespace mgl::pixel
