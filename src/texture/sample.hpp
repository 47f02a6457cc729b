// Texture sampling (GL 1.5 § 3.8.8-3.8.10) as llvmpipe samples: pure functions of a
// SamplerView, the immutable per-draw snapshot of one unit's texture (its images are
// shared, so a binned draw keeps sampling what it was given, texture/image.hpp).
//
// llvmpipe has two samplers that round differently (lp_bld_sample_aos.c, _soa.c): unorm
// formats of at most 8 bits under REPEAT or CLAMP_TO_EDGE take the 8-bit fixed-point
// path, everything else the float path; the view records which one (`aos`). The level
// of detail is computed once per 2x2 quad of llvmpipe's y-down pixel grid from the
// coordinates of its top-left, top-right and bottom-left pixels (lp_bld_sample.c).
#pragma once

#include "state/texture_state.hpp"
#include "texture/image.hpp"

#include <GL/gl.h>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <memory>

namespace mgl::texture {

struct SamplerView {
  TextureTarget target = TextureTarget::t2D;
  int dims = 2;  // coordinates that address texels: 1, 2 or 3 (cube maps: 2 per face)
  GLenum base = GL_RGBA;  // the base internal format the environment sees (depth: DEPTH_TEXTURE_MODE)
  TexelFormat format = TexelFormat::rgba8;
  int faces = 1;
  // levels[face][k] is level first_level + k.
  std::array<std::array<std::shared_ptr<const TextureImage>, kMaxTextureLevels>, 6> levels{};
  int first_level = 0, last_level = 0;  // absolute level numbers
  GLenum min_filter = GL_NEAREST, mag_filter = GL_NEAREST;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, wrap_r = GL_REPEAT;
  glm::vec4 border{0.0f};  // expanded by the base format, clamped
  // The LOD state as llvmpipe's sampler keys it (lp_sampler_static_sampler_state).
  float lod_bias = 0.0f, min_lod = 0.0f, max_lod = 1000.0f;
  bool apply_min_lod = false, apply_max_lod = false, min_max_lod_equal = false;
  bool depth = false;  // a depth texture (then `base` is DEPTH_TEXTURE_MODE)
  bool compare = false;
  GLenum compare_func = GL_LEQUAL;
  GLenum depth_mode = GL_LUMINANCE;
  bool aos = false;  // the 8-bit fixed-point sampler
  // Whether a level of detail is computed (a mip filter, or min and mag filters that
  // differ): only then are the quad's neighbours read.
  bool needs_lod = false;

  // Views are equal when they sample the same images the same way (images by identity:
  // an image never changes once stored).
  bool operator==(const SamplerView&) const = default;
};

// The view of `unit`'s enabled target, or no view when the target is incomplete (§ 3.8.10:
// then the unit is as if disabled, as Mesa treats it).
std::optional<SamplerView> make_view(const TextureUnit& unit);

// The texture coordinates of one pixel after the projective divide.
struct Coord {
  float s = 0.0f, t = 0.0f, r = 0.0f;
};

// One 2x2 quad of coordinates on llvmpipe's y-down grid, and where the pixel is in it.
// The derivatives are TR - TL and BL - TL for the quad, except for cube maps, whose
// per-pixel LOD takes the pixel's row and column (lp_build_ddx, lp_build_ddy): then the
// bottom-right corner is read too. When reads_other_quad(view), `other` holds the
// corners of the other quad of the pixel's 4x2 shader vector.
struct QuadCoords {
  Coord tl, tr, bl, br;
  bool right = false, bottom = false;
  struct Corners {
    Coord tl, tr, bl;
  } other;
};

// llvmpipe's widening of a unorm channel of at most 8 bits to 8: bit replication
// (lp_bld_format_aos.c scale_bits_up).
inline int widen8(std::uint32_t v, int bits) {
  switch (bits) {
    case 8: return int(v);
    case 1: return v ? 255 : 0;
    case 2: return int(v * 0x55u);
    case 3: return int((v << 5) | (v << 2) | (v >> 1));
    case 4: return int(v << 4 | v);
    case 5: return int(v << 3 | v >> 2);
    case 6: return int(v << 2 | v >> 4);
    default: return int(v >> (bits - 8));
  }
}

// Whether a pixel's filter depends on the other 2x2 quad of its shader vector too.
// llvmpipe shades 8 pixels at once, the quads at x and x ^ 2 of a 4x4 block's two rows
// (lp_bld_interp.c quad_offset_x). With different minification and magnification
// filters and a LOD per quad, its float sampler (lp_build_sample_general: the views not
// sampled in 8-bit fixed point, i.e. not `aos`; cube maps aside) filters the whole vector
// linearly once either quad needs LINEAR, and gives the pixels of a NEAREST quad the
// texel whose linear weight is larger (lp_build_sample_image_linear's linear_mask):
// that is the nearest texel except where the linear wrap differs, which under GL_CLAMP
// below 0 is the border colour where NEAREST reads the edge texel.
inline bool reads_other_quad(const SamplerView& v) {
  const auto linear = [](GLenum f) { return f == GL_LINEAR || f == GL_LINEAR_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_LINEAR; };
  return v.needs_lod && !v.aos && v.faces == 1 && linear(v.min_filter) != linear(v.mag_filter);
}

// The texel value (RGBA, swizzled by the base format) at `c`, the level chosen from `quad`.
glm::vec4 sample(const SamplerView& v, const Coord& c, const QuadCoords& quad);

}  // namespace mgl::texture
