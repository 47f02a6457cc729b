#include "texture/sample.hpp"

#include "util/fma_clones.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <immintrin.h>

namespace mgl::texture {

namespace {

bool mip_filter(GLenum min) { return min != GL_NEAREST && min != GL_LINEAR; }
bool linear_image(GLenum f) { return f == GL_LINEAR || f == GL_LINEAR_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_LINEAR; }
bool linear_mip(GLenum f) { return f == GL_NEAREST_MIPMAP_LINEAR || f == GL_LINEAR_MIPMAP_LINEAR; }

int floor_log2(int v) { return v > 0 ? std::bit_width(static_cast<unsigned>(v)) - 1 : 0; }

// util_quantize_lod_bias: clamped to [-16, 16], rounded to 1/256.
float quantize_bias(float b) {
  b = std::clamp(b, -16.0f, 16.0f);
  return std::round(b * 256.0f) * (1.0f / 256.0f);
}

// util_format_fits_8unorm over the stored formats: unorm, at most 8 bits per channel.
bool fits_8unorm(TexelFormat f) {
  const TexelFormatInfo& info = texel_format_info(f);
  return !info.desc.depth && info.desc.max_bits() <= 8;
}

// st_translate_color: the border colour as the base format reads it.
glm::vec4 translate_border(glm::vec4 c, GLenum base) {
  switch (base) {
    case GL_ALPHA: return {0.0f, 0.0f, 0.0f, c.a};
    case GL_LUMINANCE: return {c.r, c.r, c.r, 1.0f};
    case GL_LUMINANCE_ALPHA: return {c.r, c.r, c.r, c.a};
    case GL_INTENSITY: return {c.r, c.r, c.r, c.r};
    case GL_RGB: return {c.r, c.g, c.b, 1.0f};
    default: return c;
  }
}

}  // namespace

std::optional<SamplerView> make_view(const TextureUnit& unit) {
  const std::optional<TextureTarget> target = unit.enabled_target();
  if (!target) return std::nullopt;
  const TextureObject& obj = *unit.bound[std::size_t(*target)];
  const TextureParams& p = obj.params;
  SamplerView v;
  v.target = *target;
  v.faces = *target == TextureTarget::cube ? 6 : 1;
  v.dims = *target == TextureTarget::t1D ? 1 : *target == TextureTarget::t3D ? 3 : 2;
  const int base = p.base_level;
  if (base < 0 || base >= kMaxTextureLevels || base > p.max_level) return std::nullopt;
  const std::shared_ptr<const TextureImage>& b = obj.images[0][std::size_t(base)];
  if (!b || b->width <= 0 || b->height <= 0 || b->depth <= 0) return std::nullopt;
  const int size = std::max({b->width, v.dims >= 2 ? b->height : 1, v.dims == 3 ? b->depth : 1});
  // Mesa's _MaxLevel: the last level the base level's size allows, within MAX_LEVEL.
  const int last = std::min({p.max_level, base + floor_log2(size), kMaxTextureLevels - 1});
  const bool mipmapped = mip_filter(p.min_filter);
  // § 3.8.10 completeness: the levels the filter reads, each half the last, one format.
  for (int f = 0; f < v.faces; ++f) {
    for (int l = base; l <= (mipmapped ? last : base); ++l) {
      const std::shared_ptr<const TextureImage>& img = obj.images[std::size_t(f)][std::size_t(l)];
      const int k = l - base;
      if (!img || img->format != b->format || img->compressed != b->compressed || img->internal_format != b->internal_format)
        return std::nullopt;
      if (img->width != std::max(1, b->width >> k)) return std::nullopt;
      if (v.dims >= 2 && img->height != std::max(1, b->height >> k)) return std::nullopt;
      if (v.dims == 3 && img->depth != std::max(1, b->depth >> k)) return std::nullopt;
      if (v.faces == 6 && img->width != img->height) return std::nullopt;
      v.levels[std::size_t(f)][std::size_t(k)] = img;
    }
  }
  v.first_level = base;
  v.last_level = mipmapped ? last : base;
  v.format = b->format;
  const TexelFormatInfo& info = texel_format_info(b->format);
  v.base = info.desc.depth ? p.depth_texture_mode : b->base;
  v.min_filter = p.min_filter;
  v.mag_filter = p.mag_filter;
  // A texture of one level samples it whatever the mip filter (st_sampler_view: the
  // mip filter becomes NONE).
  if (v.last_level == v.first_level && mipmapped)
    v.min_filter = linear_image(p.min_filter) ? GL_LINEAR : GL_NEAREST;
  v.wrap_s = p.wrap_s;
  v.wrap_t = p.wrap_t;
  v.wrap_r = p.wrap_r;
  if (v.faces == 6) v.wrap_s = v.wrap_t = v.wrap_r = GL_CLAMP_TO_EDGE;
  v.border = translate_border(p.border_color, info.desc.depth ? GL_LUMINANCE : b->base);
  v.depth = info.desc.depth;
  v.compare = info.desc.depth && p.compare_mode == GL_COMPARE_R_TO_TEXTURE;
  v.compare_func = p.compare_func;
  v.depth_mode = p.depth_texture_mode;
  // The sampler state as st_convert_sampler and lp_sampler_static_sampler_state key it.
  v.lod_bias = quantize_bias(p.lod_bias) + quantize_bias(unit.env.lod_bias);
  v.min_lod = std::max(p.min_lod, 0.0f);
  v.max_lod = p.max_lod;
  if (mip_filter(v.min_filter) || v.min_filter != v.mag_filter) {
    if (v.min_lod == v.max_lod) {
      v.min_max_lod_equal = true;
    } else {
      v.apply_min_lod = v.min_lod > 0.0f;
      v.apply_max_lod = v.max_lod < 15.0f;
    }
  }
  v.needs_lod = mip_filter(v.min_filter) || v.min_filter != v.mag_filter;
  const auto aos_wrap = [](GLenum w) { return w == GL_REPEAT || w == GL_CLAMP_TO_EDGE; };
  // A compressed image samples as llvmpipe samples its compressed format (its decoded
  // texels are what llvmpipe's fetch yields).
  v.aos = fits_8unorm(v.format) && (!b->compressed || b->compressed->fits_8unorm) && !v.compare && aos_wrap(v.wrap_s) && (v.dims < 2 || aos_wrap(v.wrap_t)) &&
          (v.dims < 3 || aos_wrap(v.wrap_r)) &&
          // Cube maps with a mip filter have a LOD per pixel: the 8-bit sampler takes
          // them only when one filter serves both minification and magnification.
          !(v.faces == 6 && mip_filter(v.min_filter) && linear_image(v.min_filter) != linear_image(v.mag_filter));
  return v;
}

namespace {

// ---- Texels ---------------------------------------------------------------------------

std::uint32_t load(const std::uint8_t* p, pixel::Elem e) {
  switch (e) {
    case pixel::Elem::u8: return p[0];
    case pixel::Elem::u16: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

int elem_bits(pixel::Elem e) { return e == pixel::Elem::u8 ? 8 : e == pixel::Elem::u16 ? 16 : 32; }

// The raw channels of a texel: value and width of each element or field.
struct Raw {
  std::array<std::uint32_t, 4> v{};
  std::array<int, 4> bits{};
};

Raw raw_texel(const TextureImage& img, const pixel::PixelDesc& d, int x, int y, int z) {
  const std::uint8_t* p = img.row(y, z) + std::size_t(x) * std::size_t(d.bytes());
  Raw r;
  if (d.packed) {
    const std::uint32_t word = load(p, d.elem);
    for (int i = 0; i < d.count; ++i) {
      r.bits[i] = d.bits[i];
      r.v[i] = (word >> d.shift[i]) & ((d.bits[i] >= 32 ? 0u : 1u << d.bits[i]) - 1u);
    }
  } else {
    const int eb = elem_bits(d.elem);
    for (int i = 0; i < d.count; ++i) {
      r.bits[i] = eb;
      r.v[i] = load(p + i * (eb / 8), d.elem);
    }
  }
  return r;
}

using Texel8 = std::array<int, 4>;  // 0..255 per channel, RGBA

Texel8 fetch8(const SamplerView& view, const TextureImage& img, int x, int y, int z) {
  if (view.format == TexelFormat::rgba8 || view.format == TexelFormat::rgbx8) {
    const std::uint8_t* p = img.row(y, z) + std::size_t(x) * 4;
    return {p[0], p[1], p[2], view.format == TexelFormat::rgba8 ? p[3] : 255};
  }
  const pixel::PixelDesc& d = texel_format_info(view.format).desc;
  const Raw r = raw_texel(img, d, x, y, z);
  Texel8 t;
  for (int c = 0; c < 4; ++c) {
    const std::uint8_t s = d.swizzle[std::size_t(c)];
    t[std::size_t(c)] = s == pixel::kZero ? 0 : s == pixel::kOne ? 255 : widen8(r.v[s], r.bits[s]);
  }
  return t;
}

// The float sampler's conversion: c * f32(1 / (2^n - 1)) (lp_build_unsigned_norm_to_float);
// 32-bit depth keeps its top 24 bits' worth through the float conversion.
float unorm_to_float(std::uint32_t v, int bits) {
  if (bits >= 32) return static_cast<float>(static_cast<double>(v) * (1.0 / 4294967295.0));
  const float scale = 1.0f / static_cast<float>((1u << bits) - 1u);
  return static_cast<float>(v) * scale;
}

glm::vec4 fetchf(const SamplerView& view, const TextureImage& img, int x, int y, int z) {
  const pixel::PixelDesc& d = texel_format_info(view.format).desc;
  const Raw r = raw_texel(img, d, x, y, z);
  glm::vec4 t;
  for (int c = 0; c < 4; ++c) {
    const std::uint8_t s = d.swizzle[std::size_t(c)];
    t[c] = s == pixel::kZero ? 0.0f : s == pixel::kOne ? 1.0f : unorm_to_float(r.v[s], r.bits[s]);
  }
  return t;
}

glm::vec4 to_float(const Texel8& t) {
  const float k = 1.0f / 255.0f;
  return {float(t[0]) * k, float(t[1]) * k, float(t[2]) * k, float(t[3]) * k};
}

// ---- Integer helpers with x86 semantics (cvtps2dq, cvttps2dq: out of range is INT_MIN) --

// The conversions as SSE does them (cvtss2si rounds to nearest-even, cvttss2si
// truncates; both give INT_MIN out of range), and floor from a truncation, without
// library calls.
int iround(float x) { return _mm_cvtss_si32(_mm_set_ss(x)); }
int itrunc(float x) { return _mm_cvttss_si32(_mm_set_ss(x)); }
float ffloor(float x) {
  if (!(std::fabs(x) < 8388608.0f)) return x;  // integral already (or NaN)
  const float t = static_cast<float>(static_cast<int>(x));
  return t > x ? t - 1.0f : t;
}
int ifloor(float x) {
  const int t = itrunc(x);
  if (t == std::numeric_limits<int>::min()) return t;
  return static_cast<float>(t) > x ? t - 1 : t;
}
float nearest_even(float x) {
  if (!(std::fabs(x) < 8388608.0f)) return x;
  return static_cast<float>(iround(x));
}
float fract(float x) { return x - ffloor(x); }
bool pot(int n) { return (n & (n - 1)) == 0; }

// ---- The 8-bit sampler (lp_bld_sample_aos.c) ------------------------------------------

int nearest_aos(float s, int size, GLenum wrap) {
  if (wrap == GL_REPEAT) {
    if (pot(size)) return ifloor(s * static_cast<float>(size)) & (size - 1);
    const float f = std::min(fract(s), 1.0f - 0x1p-24f);
    return std::clamp(itrunc(f * static_cast<float>(size)), 0, size - 1);
  }
  return std::clamp(ifloor(s * static_cast<float>(size)), 0, size - 1);  // CLAMP_TO_EDGE
}

struct Linear8 {
  int i0, i1, w;
};

// u - 128 in 1/256 texels, wrapping as llvmpipe's vector subtract does: iround gives
// INT_MIN for huge and NaN coordinates, where a signed subtraction would overflow.
int minus_half_texel(int u) { return static_cast<int>(static_cast<std::uint32_t>(u) - 128u); }

Linear8 linear_aos(float s, int size, GLenum wrap) {
  Linear8 l;
  if (wrap == GL_REPEAT && !pot(size)) {
    const int u = minus_half_texel(iround(fract(s) * static_cast<float>(size) * 256.0f));
    l.i0 = u >> 8;
    l.w = u & 255;
    if (l.i0 < 0) l.i0 = size - 1;
    l.i0 = std::min(l.i0, size - 1);
    l.i1 = l.i0 == size - 1 ? 0 : l.i0 + 1;
    return l;
  }
  const int u = minus_half_texel(iround(s * static_cast<float>(size * 256)));
  l.i0 = u >> 8;
  l.w = u & 255;
  if (wrap == GL_REPEAT) {
    l.i0 &= size - 1;
    l.i1 = l.i0 == size - 1 ? 0 : l.i0 + 1;
  } else {
    const int c = std::clamp(l.i0, 0, size - 1);
    l.i1 = l.i0 >= 0 && l.i0 < size - 1 ? c + 1 : c;
    l.i0 = c;
  }
  return l;
}

// lp_build_lerp_simple on 8-bit values: v0 + floor((w (v1 - v0) + 128) / 256).
int lerp8(int w, int v0, int v1) { return v0 + ((w * (v1 - v0) + 128) >> 8); }
Texel8 lerp8(int w, const Texel8& a, const Texel8& b) {
  return {lerp8(w, a[0], b[0]), lerp8(w, a[1], b[1]), lerp8(w, a[2], b[2]), lerp8(w, a[3], b[3])};
}

// RGBA8 texels as four 16-bit lanes of a word: the 8-bit lerp of all four channels at
// once, v0 + floor((w (v1 - v0) + 128) / 256) = ((256 - w) v0 + w v1 + 128) >> 8, whose
// lanes stay below 65,536 (at most 256 * 255 + 128).
std::uint64_t spread(std::uint32_t c) {
  return (c & 0xFFu) | std::uint64_t(c & 0xFF00u) << 8 | std::uint64_t(c & 0xFF0000u) << 16 |
         std::uint64_t(c & 0xFF000000u) << 24;
}
std::uint64_t lerp_lanes(int w, std::uint64_t a, std::uint64_t b) {
  return ((std::uint64_t(256 - w) * a + std::uint64_t(w) * b + 0x0080008000800080ull) >> 8) & 0x00FF00FF00FF00FFull;
}

Texel8 bilinear_rgba8(const SamplerView& v, const TextureImage& img, const Linear8& ls, const Linear8& lt) {
  const std::uint32_t alpha = v.format == TexelFormat::rgbx8 ? 0xFF000000u : 0u;
  const auto texel = [&](int x, int y) {
    std::uint32_t c;
    std::memcpy(&c, img.row(y, 0) + std::size_t(x) * 4, 4);
    return spread(c | alpha);
  };
  const std::uint64_t row0 = lerp_lanes(ls.w, texel(ls.i0, lt.i0), texel(ls.i1, lt.i0));
  const std::uint64_t row1 = lerp_lanes(ls.w, texel(ls.i0, lt.i1), texel(ls.i1, lt.i1));
  const std::uint64_t t = lerp_lanes(lt.w, row0, row1);
  return {int(t & 0xFF), int(t >> 16 & 0xFF), int(t >> 32 & 0xFF), int(t >> 48 & 0xFF)};
}

Texel8 sample_aos(const SamplerView& v, const TextureImage& img, const Coord& c, bool linear) {
  const int w = img.width, h = v.dims >= 2 ? img.height : 1, d = v.dims == 3 ? img.depth : 1;
  if (linear && v.dims == 2 && (v.format == TexelFormat::rgba8 || v.format == TexelFormat::rgbx8))
    return bilinear_rgba8(v, img, linear_aos(c.s, w, v.wrap_s), linear_aos(c.t, h, v.wrap_t));
  if (!linear) {
    const int x = nearest_aos(c.s, w, v.wrap_s);
    const int y = v.dims >= 2 ? nearest_aos(c.t, h, v.wrap_t) : 0;
    const int z = v.dims == 3 ? nearest_aos(c.r, d, v.wrap_r) : 0;
    return fetch8(v, img, x, y, z);
  }
  const Linear8 ls = linear_aos(c.s, w, v.wrap_s);
  const auto plane = [&](int z, const Linear8& lt) {
    const Texel8 row0 = lerp8(ls.w, fetch8(v, img, ls.i0, lt.i0, z), fetch8(v, img, ls.i1, lt.i0, z));
    if (v.dims < 2) return row0;
    const Texel8 row1 = lerp8(ls.w, fetch8(v, img, ls.i0, lt.i1, z), fetch8(v, img, ls.i1, lt.i1, z));
    return lerp8(lt.w, row0, row1);
  };
  const Linear8 lt = v.dims >= 2 ? linear_aos(c.t, h, v.wrap_t) : Linear8{0, 0, 0};
  if (v.dims < 3) return plane(0, lt);
  const Linear8 lr = linear_aos(c.r, d, v.wrap_r);
  return lerp8(lr.w, plane(lr.i0, lt), plane(lr.i1, lt));
}

// ---- The float sampler (lp_bld_sample_soa.c) ------------------------------------------

// A texel index or "the border colour" (-1 meaning outside when `border` is set).
struct Index {
  int i;
  bool border;
};

Index nearest_soa(float s, int size, GLenum wrap) {
  const float fs = static_cast<float>(size);
  switch (wrap) {
    case GL_REPEAT:
      if (pot(size)) return {ifloor(s * fs) & (size - 1), false};
      return {std::clamp(itrunc(std::min(fract(s), 1.0f - 0x1p-24f) * fs), 0, size - 1), false};
    case GL_CLAMP_TO_BORDER: {
      const int i = ifloor(s * fs);
      return {i, i < 0 || i > size - 1};
    }
    case GL_MIRRORED_REPEAT: {
      const float half = s * 0.5f;
      const float m = std::fabs(2.0f * (half - nearest_even(half)));
      return {std::clamp(itrunc(m * fs), 0, size - 1), false};
    }
    default:  // CLAMP, CLAMP_TO_EDGE
      return {std::clamp(itrunc(s * fs), 0, size - 1), false};
  }
}

struct LinearF {
  Index i0, i1;
  float w;
};

LinearF linear_soa(float s, int size, GLenum wrap) {
  const float fs = static_cast<float>(size);
  float u;
  switch (wrap) {
    case GL_REPEAT: u = pot(size) ? s * fs - 0.5f : fract(s) * fs - 0.5f; break;
    case GL_CLAMP_TO_EDGE: u = std::max(std::min(s * fs, fs) - 0.5f, 0.0f); break;
    case GL_CLAMP: u = std::clamp(s * fs, 0.0f, fs) - 0.5f; break;
    case GL_MIRRORED_REPEAT: {
      const float half = s * 0.5f;
      u = std::fabs(2.0f * (half - nearest_even(half))) * fs - 0.5f;
      break;
    }
    default: u = s * fs - 0.5f; break;  // CLAMP_TO_BORDER
  }
  const float f = ffloor(u);
  LinearF l;
  l.w = u - f;
  int i0 = ifloor(u), i1 = i0 + 1;
  switch (wrap) {
    case GL_REPEAT:
      if (pot(size)) {
        i0 &= size - 1;
        i1 &= size - 1;
      } else {
        if (u < 0.0f) i0 = size - 1;
        i1 = i0 == size - 1 ? 0 : i0 + 1;
      }
      l.i0 = {i0, false};
      l.i1 = {i1, false};
      break;
    case GL_CLAMP_TO_EDGE:
      l.i0 = {i0, false};
      l.i1 = {std::min(i1, size - 1), false};
      break;
    case GL_MIRRORED_REPEAT:
      l.i0 = {std::max(i0, 0), false};
      l.i1 = {std::min(i1, size - 1), false};
      break;
    default:  // CLAMP, CLAMP_TO_BORDER: texels outside the image are the border colour
      l.i0 = {i0, i0 < 0 || i0 > size - 1};
      l.i1 = {i1, i1 < 0 || i1 > size - 1};
      return l;
  }
  // Every finite coordinate gives indices inside the image here; a NaN or huge one gives
  // ifloor's INT_MIN (found by the extremes test: a read far before the image under
  // MIRRORED_REPEAT), which the clamp keeps inside.
  l.i0.i = std::clamp(l.i0.i, 0, size - 1);
  l.i1.i = std::clamp(l.i1.i, 0, size - 1);
  return l;
}

MGL_FMA_CLONES float lerpf(float w, float a, float b) { return std::fma(w, b - a, a); }
glm::vec4 lerpf(float w, const glm::vec4& a, const glm::vec4& b) {
  return {lerpf(w, a.x, b.x), lerpf(w, a.y, b.y), lerpf(w, a.z, b.z), lerpf(w, a.w, b.w)};
}

// A NEAREST pixel of a vector filtered linearly (reads_other_quad): the linear filter's
// texels, the one of larger weight taking all of it.
float snap_weight(float w) { return w > 0.5f ? 1.0f : 0.0f; }

// `snap`: a linear filter whose weights are snapped (snap_weight).
glm::vec4 sample_soa(const SamplerView& v, const TextureImage& img, const Coord& c, bool linear, bool snap = false) {
  const int w = img.width, h = v.dims >= 2 ? img.height : 1, d = v.dims == 3 ? img.depth : 1;
  const auto texel = [&](const Index& x, const Index& y, const Index& z) {
    if (x.border || y.border || z.border) return v.border;
    return fetchf(v, img, x.i, y.i, z.i);
  };
  if (!linear) {
    const Index x = nearest_soa(c.s, w, v.wrap_s);
    const Index y = v.dims >= 2 ? nearest_soa(c.t, h, v.wrap_t) : Index{0, false};
    const Index z = v.dims == 3 ? nearest_soa(c.r, d, v.wrap_r) : Index{0, false};
    return texel(x, y, z);
  }
  LinearF ls = linear_soa(c.s, w, v.wrap_s);
  LinearF lt = v.dims >= 2 ? linear_soa(c.t, h, v.wrap_t) : LinearF{{0, false}, {0, false}, 0.0f};
  if (snap) ls.w = snap_weight(ls.w), lt.w = snap_weight(lt.w);
  const auto plane = [&](const Index& z) {
    const glm::vec4 row0 = lerpf(ls.w, texel(ls.i0, lt.i0, z), texel(ls.i1, lt.i0, z));
    if (v.dims < 2) return row0;
    const glm::vec4 row1 = lerpf(ls.w, texel(ls.i0, lt.i1, z), texel(ls.i1, lt.i1, z));
    return lerpf(lt.w, row0, row1);
  };
  if (v.dims < 3) return plane(Index{0, false});
  LinearF lr = linear_soa(c.r, d, v.wrap_r);
  if (snap) lr.w = snap_weight(lr.w);
  return lerpf(lr.w, plane(lr.i0), plane(lr.i1));
}

// ---- Level of detail (lp_bld_sample.c lp_build_lod_selector) ------------------------

int exponent(float x) { return int((std::bit_cast<std::uint32_t>(x) >> 23) & 0xFFu) - 127; }

float fast_log2(float x) {
  const std::uint32_t b = std::bit_cast<std::uint32_t>(x);
  const float m = std::bit_cast<float>((b & 0x007FFFFFu) | 0x3F800000u);
  return static_cast<float>(exponent(x) - 1) + m;
}

// Which levels to sample and how: level0 (and level1 with weight `frac` when two).
struct LevelChoice {
  int level0 = 0, level1 = 0;
  float frac = 0.0f;
  bool minified = false;
};

// The quad's derivatives, in the coordinates that address the level (cube faces: the
// face's, per pixel).
struct Derivatives {
  float sx = 0.0f, tx = 0.0f, rx = 0.0f, sy = 0.0f, ty = 0.0f, ry = 0.0f;
};

LevelChoice choose_level(const SamplerView& v, const Derivatives& q) {
  LevelChoice out;
  out.level0 = out.level1 = v.first_level;
  const bool mip = mip_filter(v.min_filter);
  if (!mip && v.min_filter == v.mag_filter) return out;
  const bool nearest_mip = mip && !linear_mip(v.min_filter);
  float lod;
  if (v.min_max_lod_equal) {
    lod = v.min_lod;
  } else {
    // rho: the texel-space scale of the quad's derivatives, on the base level.
    const TextureImage& b = *v.levels[0][0];
    const float ws = static_cast<float>(b.width), hs = static_cast<float>(b.height),
                ds = static_cast<float>(b.depth);
    float rho;
    bool squared = v.dims > 1;
    if (v.dims == 1) {
      rho = std::max(std::fabs(q.sx), std::fabs(q.sy)) * ws;
    } else {
      const float sx = q.sx * ws, tx = q.tx * hs;
      const float sy = q.sy * ws, ty = q.ty * hs;
      float rx = sx * sx + tx * tx, ry = sy * sy + ty * ty;
      if (v.dims == 3) {
        const float rxz = q.rx * ds, ryz = q.ry * ds;
        rx = rx + rxz * rxz;
        ry = ry + ryz * ryz;
      }
      rho = std::max(rx, ry);
    }
    if (!std::isfinite(rho)) rho = 0.0f;
    const bool fast = v.lod_bias == 0.0f && !v.apply_max_lod && !v.apply_min_lod && (!mip || nearest_mip);
    if (fast) {
      const int ipart = squared ? (exponent(rho) + 1) >> 1 : exponent(rho * 1.41421356f);
      out.minified = rho > 1.0f;
      if (!out.minified && v.min_filter != v.mag_filter) return out;
      if (mip) out.level0 = out.level1 = std::clamp(v.first_level + ipart, v.first_level, v.last_level);
      return out;
    }
    if (!squared) rho = rho * rho;
    lod = fast_log2(rho) * 0.5f;
    lod = lod + v.lod_bias;
    if (v.apply_max_lod) lod = std::min(lod, v.max_lod);
    if (v.apply_min_lod) lod = std::max(lod, v.min_lod);
  }
  out.minified = lod > 0.0f;
  if (!out.minified && v.min_filter != v.mag_filter) return out;
  if (!mip) return out;
  if (nearest_mip) {
    out.level0 = out.level1 = std::clamp(v.first_level + iround(lod), v.first_level, v.last_level);
    return out;
  }
  const float f = ffloor(lod);
  const int i = ifloor(lod);
  const int l0 = v.first_level + i;
  if (i < 0 || l0 < v.first_level) {
    out.level0 = out.level1 = v.first_level;
  } else if (l0 >= v.last_level) {
    out.level0 = out.level1 = v.last_level;
  } else {
    out.level0 = l0;
    out.level1 = l0 + 1;
    out.frac = lod - f;
  }
  return out;
}

}  // namespace

namespace {

// lp_build_cube_lookup: the face of (s, t, r), its coordinates in [0, 1] and, when a LOD
// is needed, the face's derivatives from the quad's derivatives of s, t, r.
struct CubeLookup {
  int face;
  Coord c;
  Derivatives d;
};

CubeLookup cube_lookup(const Coord& c, const Derivatives& raw, bool derivs) {
  const float as = std::fabs(c.s), at = std::fabs(c.t), ar = std::fabs(c.r);
  // z wins ties against x and y, y against x (the comparisons llvmpipe makes).
  const int axis = ar >= std::max(as, at) ? 2 : as > at ? 0 : 1;
  const float ma = axis == 0 ? c.s : axis == 1 ? c.t : c.r;
  const bool negative = std::signbit(ma);
  float sc, tc, dscx, dtcx, dscy, dtcy, dmax, dmay;
  switch (axis) {
    case 0:  // +X (-r, -t), -X (r, -t)
      sc = negative ? c.r : -c.r, tc = -c.t;
      dscx = negative ? raw.rx : -raw.rx, dtcx = -raw.tx, dscy = negative ? raw.ry : -raw.ry, dtcy = -raw.ty;
      dmax = raw.sx, dmay = raw.sy;
      break;
    case 1:  // +Y (s, r), -Y (s, -r)
      sc = c.s, tc = negative ? -c.r : c.r;
      dscx = raw.sx, dtcx = negative ? -raw.rx : raw.rx, dscy = raw.sy, dtcy = negative ? -raw.ry : raw.ry;
      dmax = raw.tx, dmay = raw.ty;
      break;
    default:  // +Z (s, -t), -Z (-s, -t)
      sc = negative ? -c.s : c.s, tc = -c.t;
      dscx = negative ? -raw.sx : raw.sx, dtcx = -raw.tx, dscy = negative ? -raw.sy : raw.sy, dtcy = -raw.ty;
      dmax = raw.rx, dmay = raw.ry;
      break;
  }
  CubeLookup out;
  out.face = 2 * axis + (negative ? 1 : 0);
  const float ima = 1.0f / ma;
  const float imahalf = 0.5f * ima;
  const float k = ma == 0.0f ? 0.0f : std::fabs(imahalf);
  out.c = {sc * k + 0.5f, tc * k + 0.5f, 0.0f};
  if (derivs) {
    const float mx = dmax * ima, my = dmay * ima;
    out.d.sx = (dscx - mx * sc) * imahalf;
    out.d.tx = (dtcx - mx * tc) * imahalf;
    out.d.sy = (dscy - my * sc) * imahalf;
    out.d.ty = (dtcy - my * tc) * imahalf;
  }
  return out;
}

bool compare(GLenum func, float ref, float texel) {
  switch (func) {
    case GL_LEQUAL: return ref <= texel;
    case GL_GEQUAL: return ref >= texel;
    case GL_LESS: return ref < texel;
    case GL_GREATER: return ref > texel;
    case GL_EQUAL: return ref == texel;
    case GL_NOTEQUAL: return !(ref == texel);
    case GL_ALWAYS: return true;
    default: return false;  // NEVER
  }
}

// Depth textures (lp_bld_sample_soa.c lp_build_sample_comparefunc): the reference r
// clamped to [0, 1] against each texel, 1 or 0; LINEAR weights the results of a row as
// (c01 ? fs : 0) + (c00 ? 1 - fs : 0), then the rows by an fma lerp.
MGL_FMA_CLONES float sample_shadow(const SamplerView& v, const TextureImage& img, const Coord& c, bool linear,
                                   bool snap = false) {
  const float ref = std::clamp(c.r, 0.0f, 1.0f);
  const int w = img.width, h = v.dims >= 2 ? img.height : 1;
  const auto test = [&](const Index& x, const Index& y) {
    const float d = x.border || y.border ? v.border.r : fetchf(v, img, x.i, y.i, 0).r;
    return compare(v.compare_func, ref, d);
  };
  if (!linear) {
    const Index x = nearest_soa(c.s, w, v.wrap_s);
    const Index y = v.dims >= 2 ? nearest_soa(c.t, h, v.wrap_t) : Index{0, false};
    return test(x, y) ? 1.0f : 0.0f;
  }
  LinearF ls = linear_soa(c.s, w, v.wrap_s);
  if (snap) ls.w = snap_weight(ls.w);
  const auto row = [&](const Index& y) {
    return (test(ls.i1, y) ? ls.w : 0.0f) + (test(ls.i0, y) ? 1.0f - ls.w : 0.0f);
  };
  if (v.dims < 2) return row(Index{0, false});
  LinearF lt = linear_soa(c.t, h, v.wrap_t);
  if (snap) lt.w = snap_weight(lt.w);
  return std::fma(lt.w, row(lt.i1) - row(lt.i0), row(lt.i0));
}

// A depth value or comparison result through DEPTH_TEXTURE_MODE.
glm::vec4 depth_swizzle(GLenum mode, float d) {
  switch (mode) {
    case GL_INTENSITY: return glm::vec4(d);
    case GL_ALPHA: return {0.0f, 0.0f, 0.0f, d};
    default: return {d, d, d, 1.0f};  // LUMINANCE
  }
}

}  // namespace

glm::vec4 sample(const SamplerView& v, const Coord& pixel, const QuadCoords& quad) {
  Derivatives d;
  if (v.needs_lod && v.faces == 6) {
    const Coord& l = quad.bottom ? quad.bl : quad.tl;
    const Coord& r = quad.bottom ? quad.br : quad.tr;
    const Coord& t = quad.right ? quad.tr : quad.tl;
    const Coord& b = quad.right ? quad.br : quad.bl;
    d = {r.s - l.s, r.t - l.t, r.r - l.r, b.s - t.s, b.t - t.t, b.r - t.r};
  } else if (v.needs_lod) {
    d = {quad.tr.s - quad.tl.s, quad.tr.t - quad.tl.t, quad.tr.r - quad.tl.r,
         quad.bl.s - quad.tl.s, quad.bl.t - quad.tl.t, quad.bl.r - quad.tl.r};
  }
  Coord c = pixel;
  int face = 0;
  // A cube map's LOD is per pixel with a mip filter; without one (a LOD only to choose
  // between different min and mag filters) it is per quad, the top-left pixel's
  // (lp_build_rho packs element 0 of each quad).
  const bool quad_lod = v.faces == 6 && v.needs_lod && !mip_filter(v.min_filter);
  if (v.faces == 6) {
    const CubeLookup cl = cube_lookup(pixel, d, v.needs_lod && !quad_lod);
    face = cl.face;
    c = cl.c;
    d = cl.d;
  }
  if (quad_lod) {
    const Derivatives tl = {quad.tr.s - quad.tl.s, quad.tr.t - quad.tl.t, quad.tr.r - quad.tl.r,
                            quad.bl.s - quad.tl.s, quad.bl.t - quad.tl.t, quad.bl.r - quad.tl.r};
    d = cube_lookup(quad.tl, tl, true).d;
  }
  const LevelChoice lc = choose_level(v, d);
  const GLenum filter = lc.minified ? v.min_filter : v.mag_filter;
  bool linear = linear_image(filter), snap = false;
  if (!linear && reads_other_quad(v)) {
    const QuadCoords::Corners& o = quad.other;
    const Derivatives od = {o.tr.s - o.tl.s, o.tr.t - o.tl.t, o.tr.r - o.tl.r,
                            o.bl.s - o.tl.s, o.bl.t - o.tl.t, o.bl.r - o.tl.r};
    linear = snap = linear_image(choose_level(v, od).minified ? v.min_filter : v.mag_filter);
  }
  const auto& levels = v.levels[std::size_t(face)];
  const TextureImage& img0 = *levels[std::size_t(lc.level0 - v.first_level)];
  const bool two = lc.level1 != lc.level0 && lc.minified;
  if (v.aos) {
    Texel8 t = sample_aos(v, img0, c, linear);
    if (two) {
      const TextureImage& img1 = *levels[std::size_t(lc.level1 - v.first_level)];
      const int wl = std::max(itrunc(lc.frac * 256.0f), 0);
      t = lerp8(wl, t, sample_aos(v, img1, c, linear));
    }
    return to_float(t);
  }
  if (v.depth) {
    if (v.compare) {
      float r = sample_shadow(v, img0, c, linear, snap);
      if (two) {
        const TextureImage& img1 = *levels[std::size_t(lc.level1 - v.first_level)];
        r = lerpf(std::max(lc.frac, 0.0f), r, sample_shadow(v, img1, c, linear, snap));
      }
      return depth_swizzle(v.depth_mode, r);
    }
  }
  glm::vec4 t = sample_soa(v, img0, c, linear, snap);
  if (two) {
    const TextureImage& img1 = *levels[std::size_t(lc.level1 - v.first_level)];
    t = lerpf(std::max(lc.frac, 0.0f), t, sample_soa(v, img1, c, linear, snap));
  }
  return v.depth ? depth_swizzle(v.depth_mode, t.r) : t;
}

}  // namespace mgl::texture
