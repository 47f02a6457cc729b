// Texturing, the colour sum and fog (fragment/shade.hpp) for kLanes fragments at once:
// the span walks' shading stage. Included by raster/span_kernel.inl in each walk's
// namespace (after its lane types, PlaneV, at(), saturate_v and fabs_v), so that the
// AVX2 copy is compiled for AVX2 and FMA; no #include here.
//
// Every lane computes what fragment::interpolate and fragment::shade compute for its
// pixel, operation for operation (the same roundings, fused where they fuse), so the
// bytes are the general walk's (tests/render/raster_path_test.cpp, every texture and fog
// scene). The units that llvmpipe's 8-bit sampler serves from a 2D RGBA8 or RGBX8 image
// (the common textures: every filter and LOD state, REPEAT and CLAMP_TO_EDGE) are
// sampled in lanes, and so are those its float sampler serves from such an image with
// one level and filter (FXT1, other wraps); a draw with any other unit (other formats,
// the float sampler with a level of detail, cube maps, 1D and 3D) shades each live lane
// with the scalar functions instead, still inside the span walk.

// The four channels of kLanes colours.
struct Vec4V {
  vf c[4];
};

inline Vec4V splat4(const glm::vec4& v) { return {{vf{} + v.r, vf{} + v.g, vf{} + v.b, vf{} + v.a}}; }
inline Vec4V splat4(vf v) { return {{v, v, v, v}}; }

// texture/sample.cpp's conversions per lane: cvttps2dq and cvtps2dq (INT_MIN out of
// range), floor from a truncation for |x| < 2^23 (the sign of a zero is lost as there).
inline vi itrunc_v(vf x) { return __builtin_convertvector(x, vi); }
inline vf ffloor_v(vf x) {
  const vf t = __builtin_convertvector(itrunc_v(x), vf);
  const vf f = t > x ? t - 1.0f : t;
  return fabs_v(x) < 8388608.0f ? f : x;
}
inline vi ifloor_v(vf x) {
  const vi t = itrunc_v(x);
  const vi f = __builtin_convertvector(t, vf) > x ? t - 1 : t;
  return t == INT32_MIN ? t : f;
}
inline bool all_v(vi m) { return sign_mask(m) == (1u << kLanes) - 1u; }
inline vf fract_v(vf x) { return x - ffloor_v(x); }
inline vi clamp_v(vi v, vi lo, vi hi) { return v < lo ? lo : (hi < v ? hi : v); }  // std::clamp
inline vi exponent_v(vf x) { return (((vi)x >> 23) & 0xFF) - 127; }

// The 8-bit sampler's texel coordinates (sample.cpp linear_aos, nearest_aos) per lane,
// for sizes that may differ from lane to lane (each lane's level).
inline void linear_aos_v(vf s, vi size, GLenum wrap, vi& i0, vi& i1, vi& w) {
  const vi last = size - 1;
  vi u = round_v(s * __builtin_convertvector(size * 256, vf)) - 128;
  if (wrap == GL_REPEAT) {
    const vi pot = (size & last) == 0;
    if (!all_v(pot)) {
      const vi un = round_v(fract_v(s) * __builtin_convertvector(size, vf) * 256.0f) - 128;
      u = pot ? u : un;
    }
    vi i = u >> 8;
    w = u & 255;
    vi in = i < 0 ? last : i;
    in = in < last ? in : last;
    i = pot ? (i & last) : in;
    i0 = i;
    i1 = i == last ? vi{} : i + 1;
    return;
  }
  const vi i = u >> 8;
  w = u & 255;
  const vi c = clamp_v(i, vi{}, last);
  i1 = (i >= 0) & (i < last) ? c + 1 : c;
  i0 = c;
}

inline vi nearest_aos_v(vf s, vi size, GLenum wrap) {
  const vi last = size - 1;
  const vf fs = __builtin_convertvector(size, vf);
  if (wrap == GL_REPEAT) {
    const vi pot = (size & last) == 0;
    vi i = ifloor_v(s * fs) & last;
    if (!all_v(pot)) {
      vf f = fract_v(s);
      const vf top = vf{} + (1.0f - 0x1p-24f);
      f = top < f ? top : f;  // std::min(f, top)
      i = pot ? i : clamp_v(itrunc_v(f * fs), vi{}, last);
    }
    return i;
  }
  return clamp_v(ifloor_v(s * fs), vi{}, last);
}

// One axis of a level known for the whole primitive: its size, and whether REPEAT
// wraps it by a mask (a power-of-two size).
struct AxisLanes {
  // Set by init() for every primitive (not zeroed first: small triangles pay for it).
  vi size, last;
  vf size256;
  // linear_axis_v's constants, read from here: as literals GCC rebuilds each of them
  // (mov, movd, broadcast) at every use.
  vi one, half, fraction;
  bool repeat_pot, pot;
  void init(int n, GLenum wrap) {
    pot = (n & (n - 1)) == 0;
    size = vi{} + n;
    last = vi{} + (n - 1);
    one = vi{} + 1;
    half = vi{} + 128;
    fraction = vi{} + 255;
    size256 = vf{} + static_cast<float>(n * 256);
    repeat_pot = wrap == GL_REPEAT && (n & (n - 1)) == 0;
  }
};

// linear_aos_v on such an axis: for REPEAT of a power of two, the index masked and its
// neighbour the next one masked (sample.cpp linear_aos).
inline void linear_axis_v(vf s, const AxisLanes& a, GLenum wrap, vi& i0, vi& i1, vi& w) {
  if (a.repeat_pot) {
    const vi u = round_v(s * a.size256) - a.half;
    i0 = (u >> 8) & a.last;
    i1 = (i0 + a.one) & a.last;
    w = u & a.fraction;
    return;
  }
  linear_aos_v(s, a.size, wrap, i0, i1, w);
}

// 0, 0, 2, 2, ...: each lane's even neighbour (a shuffle mask).
inline vi even_lanes() { return lane_ints() & ~1; }

// One texture unit of a shaded draw.
// Its fields are set by ShadeLanes::init for the enabled units only, and have no
// initializers: a Shader is made for every primitive, and zeroing all eight units for
// each cost sphere_lit_fogged's walk_small 10 M instructions a frame (102.1 M -> 92.1 M).
struct UnitLanes {
  const texture::SamplerView* view;
  PlaneV coord[4];
  std::uint32_t alpha_or;  // RGBX8: alpha reads as 255
  float base_w, base_h;
  // The combiner GL_MODULATE makes of an RGBA, LA or I texture: every channel the
  // texture's times the previous colour's (the generic combiner's products, without its
  // switches).
  bool modulate;
  // Without a level of detail (no mip filter, one filter for minification and
  // magnification) every lane samples the first level with the magnification filter:
  // its texels and sizes, read once per primitive.
  const std::uint8_t* texels0;
  // Every level's texels, indexed by level from the first, filled for views with a
  // level of detail only (not zeroed: a primitive's setup would pay for every unit).
  std::array<const std::uint32_t*, kMaxTextureLevels> level_texels;
  // The first level's size: level k's is max(1, size >> k) (make_view checks the chain).
  std::int32_t base_wi, base_hi;
  AxisLanes s0, t0;
  bool linear0;
  bool soa;  // sampled by the float sampler (sample_single_soa_v), not the 8-bit one
  // The 1 / q of the coordinates when q and 1/w are constant over the primitive (the
  // same bits at every pixel, as Shader's constant 1/w).
  bool rq_constant;
  vf rq;
};

// Level index (from the first level) of each lane, with the second level and weight of
// a LINEAR mip filter (texture/sample.cpp choose_level).
struct LevelsV {
  vi level0{}, level1{};
  vf frac{};
  vi minified{};
};

inline bool mip_filter_v(GLenum f) { return f != GL_NEAREST && f != GL_LINEAR; }
inline bool linear_image_v(GLenum f) {
  return f == GL_LINEAR || f == GL_LINEAR_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_LINEAR;
}

// choose_level for 2D views, lane by lane.
inline LevelsV choose_level_v(const UnitLanes& u, vf dsx, vf dtx, vf dsy, vf dty) {
  const texture::SamplerView& v = *u.view;
  LevelsV out;
  const bool mip = mip_filter_v(v.min_filter);
  if (!mip && v.min_filter == v.mag_filter) return out;
  const bool nearest_mip = mip && v.min_filter != GL_NEAREST_MIPMAP_LINEAR && v.min_filter != GL_LINEAR_MIPMAP_LINEAR;
  const vi last = vi{} + (v.last_level - v.first_level);
  const bool filters_differ = v.min_filter != v.mag_filter;
  vf lod;
  if (v.min_max_lod_equal) {
    lod = vf{} + v.min_lod;
  } else {
    const vf sx = dsx * u.base_w, tx = dtx * u.base_h;
    const vf sy = dsy * u.base_w, ty = dty * u.base_h;
    const vf rx = sx * sx + tx * tx, ry = sy * sy + ty * ty;
    vf rho = rx < ry ? ry : rx;  // std::max(rx, ry)
    rho = ((vi)rho & 0x7F800000) != 0x7F800000 ? rho : vf{};  // not finite: 0
    const bool fast = v.lod_bias == 0.0f && !v.apply_max_lod && !v.apply_min_lod && (!mip || nearest_mip);
    if (fast) {
      const vi ipart = (exponent_v(rho) + 1) >> 1;
      out.minified = rho > 1.0f;
      if (mip) {
        vi level = clamp_v(ipart, vi{}, last);
        if (filters_differ) level = out.minified ? level : vi{};
        out.level0 = out.level1 = level;
      }
      return out;
    }
    const vi b = (vi)rho;
    const vf m = (vf)((b & 0x007FFFFF) | 0x3F800000);
    lod = (__builtin_convertvector(exponent_v(rho) - 1, vf) + m) * 0.5f;  // fast_log2(rho) * 0.5
    lod = lod + v.lod_bias;
    if (v.apply_max_lod) lod = v.max_lod < lod ? vf{} + v.max_lod : lod;
    if (v.apply_min_lod) lod = lod < v.min_lod ? vf{} + v.min_lod : lod;
  }
  out.minified = lod > 0.0f;
  if (!mip) return out;
  const vi keep = filters_differ ? out.minified : vi{} - 1;  // else the first level, unfiltered
  if (nearest_mip) {
    out.level0 = out.level1 = clamp_v(round_v(lod), vi{}, last) & keep;
    return out;
  }
  const vf f = ffloor_v(lod);
  const vi i = ifloor_v(lod);
  const vi below = i < 0, above = i >= last;
  out.level0 = below ? vi{} : above ? last : i;
  out.level1 = below ? vi{} : above ? last : i + 1;
  out.frac = (below | above) ? vf{} : lod - f;
  out.level0 &= keep;
  out.level1 &= keep;
  out.frac = keep ? out.frac : vf{};
  return out;
}

// RGBA8 texels as two vectors of 16-bit lanes: `rb` holds red and blue, `ga` green and
// alpha, each value at most 255. The filters run on these without widening: the
// 8-bit lerp ((256 - w) v0 + w v1 + 128) >> 8 stays below 65,536 in a 16-bit lane.
struct SplitV {
  vw rb, ga;
};
inline SplitV split(vu c) { return {(vw)(c & 0x00FF00FFu), (vw)c >> 8}; }
#if MGL_SPAN_AVX2
// A weight w of 0..255 per 32-bit lane, as 128 w in both of its 16-bit lanes; the lerp
// a + ((b - a) 128 w + 2^14) >> 15 (pmulhrsw), which equals ((256 - w) a + w b + 128) >> 8
// for all 8-bit a, b and w (checked exhaustively) in three operations instead of five.
// The weight's byte in both 16-bit lanes by one shuffle (w is below 256 everywhere).
inline vw weight_w(vi w) {
  const __m256i low_byte = _mm256_setr_epi8(0, -1, 0, -1, 4, -1, 4, -1, 8, -1, 8, -1, 12, -1, 12, -1, 0, -1, 0, -1, 4,
                                            -1, 4, -1, 8, -1, 8, -1, 12, -1, 12, -1);
  return (vw)_mm256_slli_epi16(_mm256_shuffle_epi8((__m256i)w, low_byte), 7);
}
inline vw lerp_w(vw w, vw a, vw b) { return a + (vw)_mm256_mulhrs_epi16((__m256i)(b - a), (__m256i)w); }
#else
// A weight of 0..255 per 32-bit lane in both of its 16-bit lanes (SSE2 has no pmulhrsw).
inline vw weight_w(vi w) { return (vw)(w | (w << 16)); }
inline vw lerp_w(vw w, vw a, vw b) { return ((256 - w) * a + w * b + 0x80) >> 8; }
#endif
inline SplitV lerp_split(vw w, const SplitV& a, const SplitV& b) { return {lerp_w(w, a.rb, b.rb), lerp_w(w, a.ga, b.ga)}; }
inline SplitV select_split(vi m, const SplitV& a, const SplitV& b) {
  return {(vw)(m ? (vu)a.rb : (vu)b.rb), (vw)(m ? (vu)a.ga : (vu)b.ga)};
}

// sample_rgba8_v for a view without a level of detail: one image, one filter.
__attribute__((always_inline)) inline SplitV sample_single_v(const UnitLanes& u, vf s, vf t) {
  const texture::SamplerView& v = *u.view;
  const auto* texels = reinterpret_cast<const std::uint32_t*>(u.texels0);
  if (!u.linear0) {
    const vi x = nearest_aos_v(s, u.s0.size, v.wrap_s), y = nearest_aos_v(t, u.t0.size, v.wrap_t);
    return split(gather4_v(texels, y * u.s0.size + x) | u.alpha_or);
  }
  vi s0, s1, sw, t0, t1, tw;
  linear_axis_v(s, u.s0, v.wrap_s, s0, s1, sw);
  linear_axis_v(t, u.t0, v.wrap_t, t0, t1, tw);
  const vi row0 = t0 * u.s0.size, row1 = t1 * u.s0.size;
  const SplitV a = split(gather4_v(texels, row0 + s0)), b = split(gather4_v(texels, row0 + s1));
  const SplitV c = split(gather4_v(texels, row1 + s0)), d = split(gather4_v(texels, row1 + s1));
  const vw ws = weight_w(sw);
  SplitV out = lerp_split(weight_w(tw), lerp_split(ws, a, b), lerp_split(ws, c, d));
  // RGBX8's alpha set once after the filter: the lerps of 255 and 255 are 255.
  out.ga = (vw)((vu)out.ga | (u.alpha_or >> 8));
  return out;
}

// The float sampler (texture/sample.cpp sample_soa) for a view without a level of
// detail on a 2D RGBA8 or RGBX8 image, under any wrap: the views llvmpipe does not
// sample in 8 bits although their texels are 8-bit (FXT1; GL_CLAMP, CLAMP_TO_BORDER,
// MIRRORED_REPEAT), lane for lane the scalar nearest_soa, linear_soa, fetchf and lerpf.

// nearest_even (round half to even below 2^23, else x itself) per lane.
inline vf nearest_even_v(vf x) {
  return fabs_v(x) < 8388608.0f ? __builtin_convertvector(round_v(x), vf) : x;
}
// MIRRORED_REPEAT's |2 (s/2 - nearest_even(s/2))|.
inline vf mirror_v(vf s) {
  const vf half = s * 0.5f;
  return fabs_v(2.0f * (half - nearest_even_v(half)));
}

// `border`: the lanes whose texel is the border colour (CLAMP_TO_BORDER outside the
// image); their index is clamped inside it, to gather something.
inline vi nearest_soa_v(vf s, const AxisLanes& a, GLenum wrap, vi& border) {
  const vf fs = __builtin_convertvector(a.size, vf);
  border = vi{};
  switch (wrap) {
    case GL_REPEAT: {
      if (a.pot) return ifloor_v(s * fs) & a.last;
      vf f = fract_v(s);
      const vf top = vf{} + (1.0f - 0x1p-24f);
      f = top < f ? top : f;  // std::min(f, top)
      return clamp_v(itrunc_v(f * fs), vi{}, a.last);
    }
    case GL_CLAMP_TO_BORDER: {
      const vi i = ifloor_v(s * fs);
      border = (i < 0) | (a.last < i);
      return clamp_v(i, vi{}, a.last);
    }
    case GL_MIRRORED_REPEAT: return clamp_v(itrunc_v(mirror_v(s) * fs), vi{}, a.last);
    default: return clamp_v(itrunc_v(s * fs), vi{}, a.last);  // CLAMP, CLAMP_TO_EDGE
  }
}

inline void linear_soa_v(vf s, const AxisLanes& a, GLenum wrap, vi& i0, vi& i1, vf& w, vi& b0, vi& b1) {
  const vf fs = __builtin_convertvector(a.size, vf);
  vf u;
  switch (wrap) {
    case GL_REPEAT: u = a.pot ? s * fs - 0.5f : fract_v(s) * fs - 0.5f; break;
    case GL_CLAMP_TO_EDGE: {  // std::max(std::min(s * fs, fs) - 0.5f, 0.0f)
      const vf sf = s * fs;
      const vf m = (fs < sf ? fs : sf) - 0.5f;
      u = m < 0.0f ? vf{} : m;
      break;
    }
    case GL_CLAMP: {  // std::clamp(s * fs, 0.0f, fs) - 0.5f
      const vf sf = s * fs;
      u = (sf < 0.0f ? vf{} : (fs < sf ? fs : sf)) - 0.5f;
      break;
    }
    case GL_MIRRORED_REPEAT: u = mirror_v(s) * fs - 0.5f; break;
    default: u = s * fs - 0.5f; break;  // CLAMP_TO_BORDER
  }
  w = u - ffloor_v(u);
  const vi i = ifloor_v(u);
  b0 = b1 = vi{};
  switch (wrap) {
    case GL_REPEAT:
      if (a.pot) {
        i0 = i & a.last;
        i1 = (i + 1) & a.last;
        return;
      }
      i0 = u < 0.0f ? a.last : i;
      i1 = i0 == a.last ? vi{} : i0 + 1;
      break;
    case GL_CLAMP_TO_EDGE:
      i0 = i;
      i1 = a.last < i + 1 ? a.last : i + 1;  // std::min(i + 1, size - 1)
      break;
    case GL_MIRRORED_REPEAT:
      i0 = i < 0 ? vi{} : i;                  // std::max(i, 0)
      i1 = a.last < i + 1 ? a.last : i + 1;  // std::min(i + 1, size - 1)
      break;
    default:  // CLAMP, CLAMP_TO_BORDER: texels outside the image are the border colour
      i0 = i;
      i1 = i + 1;
      b0 = (i0 < 0) | (a.last < i0);
      b1 = (i1 < 0) | (a.last < i1);
      break;
  }
  i0 = clamp_v(i0, vi{}, a.last);
  i1 = clamp_v(i1, vi{}, a.last);
}

// fetchf of RGBA8 / RGBX8 texels: c * f32(1 / 255), RGBX8's alpha 1.
inline Vec4V texels_to_float_v(vu c, bool rgbx) {
  const float k = 1.0f / 255.0f;
  const auto f = [&](vu x) { return __builtin_convertvector((vi)(x & 0xFFu), vf) * k; };
  return {{f(c), f(c >> 8), f(c >> 16), rgbx ? vf{} + 1.0f : f(c >> 24)}};
}

inline Vec4V lerp_soa_v(vf w, const Vec4V& a, const Vec4V& b) {
  Vec4V o;
  for (int c = 0; c < 4; ++c) o.c[c] = fma_v(w, b.c[c] - a.c[c], a.c[c]);
  return o;
}

__attribute__((always_inline)) inline Vec4V sample_single_soa_v(const UnitLanes& u, vf s, vf t) {
  const texture::SamplerView& v = *u.view;
  const auto* texels = reinterpret_cast<const std::uint32_t*>(u.texels0);
  const bool rgbx = u.alpha_or != 0;
  const bool bordered = v.wrap_s == GL_CLAMP || v.wrap_s == GL_CLAMP_TO_BORDER || v.wrap_t == GL_CLAMP ||
                        v.wrap_t == GL_CLAMP_TO_BORDER;
  const auto texel = [&](vi index, vi border) {
    Vec4V x = texels_to_float_v(gather4_v(texels, index), rgbx);
    if (bordered && any_v(border))
      for (int c = 0; c < 4; ++c) x.c[c] = border ? vf{} + v.border[c] : x.c[c];
    return x;
  };
  if (!u.linear0) {
    vi bx, by;
    const vi x = nearest_soa_v(s, u.s0, v.wrap_s, bx), y = nearest_soa_v(t, u.t0, v.wrap_t, by);
    return texel(y * u.s0.size + x, bx | by);
  }
  vi s0, s1, t0, t1, bs0, bs1, bt0, bt1;
  vf sw, tw;
  linear_soa_v(s, u.s0, v.wrap_s, s0, s1, sw, bs0, bs1);
  linear_soa_v(t, u.t0, v.wrap_t, t0, t1, tw, bt0, bt1);
  const vi row0 = t0 * u.s0.size, row1 = t1 * u.s0.size;
  const Vec4V r0 = lerp_soa_v(sw, texel(row0 + s0, bs0 | bt0), texel(row0 + s1, bs1 | bt0));
  const Vec4V r1 = lerp_soa_v(sw, texel(row1 + s0, bs0 | bt1), texel(row1 + s1, bs1 | bt1));
  return lerp_soa_v(tw, r0, r1);
}

// The 8-bit sampler on 2D RGBA8/RGBX8 levels: each lane's level `k`, filtered LINEAR
// where `linear` is set, NEAREST elsewhere. Lanes on one level gather from its image;
// lanes on several levels gather each from its own level's texels (gather_levels_v).
// sample_rgba8_v on one level under LINEAR and REPEAT of a power of two (every level of
// such a base is one): linear_aos_v's masked indices (linear_axis_v) with the level's
// sizes as scalars.
__attribute__((always_inline)) inline SplitV sample_rgba8_pot_v(const UnitLanes& u, int k, vf s, vf t) {
  const std::uint32_t* texels = u.level_texels[static_cast<std::size_t>(k)];
  const int w = std::max(u.base_wi >> k, 1), h = std::max(u.base_hi >> k, 1);
  const vi su = round_v(s * static_cast<float>(w * 256)) - 128, tu = round_v(t * static_cast<float>(h * 256)) - 128;
  const vi s0 = (su >> 8) & (w - 1), s1 = (s0 + 1) & (w - 1);
  const vi t0 = (tu >> 8) & (h - 1), t1 = (t0 + 1) & (h - 1);
  const vi row0 = t0 * w, row1 = t1 * w;
  const auto fetch = [&](vi index) { return split(gather4_v(texels, index) | u.alpha_or); };
  const vw ws = weight_w(su & 255);
  const SplitV r0 = lerp_split(ws, fetch(row0 + s0), fetch(row0 + s1));
  const SplitV r1 = lerp_split(ws, fetch(row1 + s0), fetch(row1 + s1));
  return lerp_split(weight_w(tu & 255), r0, r1);
}

__attribute__((noinline)) inline SplitV sample_rgba8_any_v(const UnitLanes& u, vi k, vf s, vf t, vi linear) {
  const texture::SamplerView& v = *u.view;
  const bool one_level = all_v(k == k[0]);
  const std::uint32_t* texels = u.level_texels[static_cast<std::size_t>(k[0])];
  LaneBases bases{};
  vi w, h;
  if (one_level) {
    w = vi{} + std::max(u.base_wi >> k[0], 1);
    h = vi{} + std::max(u.base_hi >> k[0], 1);
  } else {
    bases = lane_bases(u.level_texels.data(), k);
    w = (vi{} + u.base_wi) >> k;
    h = (vi{} + u.base_hi) >> k;
    w = w < 1 ? vi{} + 1 : w;
    h = h < 1 ? vi{} + 1 : h;
  }
  const auto fetch = [&](vi x, vi y) {
    const vi index = y * w + x;
    return split((one_level ? gather4_v(texels, index) : gather_levels_v(bases, index)) | u.alpha_or);
  };
  SplitV nearest{}, filtered{};
  const bool any_linear = any_v(linear), all_linear = all_v(linear);
  if (!all_linear) nearest = fetch(nearest_aos_v(s, w, v.wrap_s), nearest_aos_v(t, h, v.wrap_t));
  if (any_linear) {
    vi s0, s1, sw, t0, t1, tw;
    linear_aos_v(s, w, v.wrap_s, s0, s1, sw);
    linear_aos_v(t, h, v.wrap_t, t0, t1, tw);
    const vw ws = weight_w(sw);
    const SplitV row0 = lerp_split(ws, fetch(s0, t0), fetch(s1, t0));
    const SplitV row1 = lerp_split(ws, fetch(s0, t1), fetch(s1, t1));
    filtered = lerp_split(weight_w(tw), row0, row1);
  }
  return all_linear ? filtered : select_split(linear, filtered, nearest);
}

// The pot case inline, where the mipmapped textures go; the rest out of line.
__attribute__((always_inline)) inline SplitV sample_rgba8_v(const UnitLanes& u, vi k, vf s, vf t, vi linear) {
  if (u.s0.repeat_pot && u.t0.repeat_pot && all_v(k == k[0]) && all_v(linear)) return sample_rgba8_pot_v(u, k[0], s, t);
  return sample_rgba8_any_v(u, k, s, t, linear);
}

// The texel values as floats: c * (1 / 255) per channel, as texture::sample's to_float.
inline Vec4V split_to_float(const SplitV& t) {
  const float k = 1.0f / 255.0f;
  const auto f = [&](vu c) { return __builtin_convertvector((vi)c, vf) * k; };
  return {{f((vu)t.rb & 0xFFFFu), f((vu)t.ga & 0xFFFFu), f((vu)t.rb >> 16), f((vu)t.ga >> 16)}};
}

// lp_build_exp2 (shade.cpp llvmpipe_exp2) per lane.
inline vf exp2_v(vf x) {
  x = 128.0f < x ? vf{} + 128.0f : x;              // std::min(x, 128)
  x = x < -126.99999f ? vf{} - 126.99999f : x;     // std::max(x, -126.99999)
  const vf fi = ffloor_v(x);  // std::floor in this range, but for the sign of a zero, which the sum below absorbs
  const vi i = itrunc_v(fi);
  const vf g = x - fi;
  const vf c0 = vf{} + 1.0f, c1 = vf{} + 0.693153073200168932794f, c2 = vf{} + 0.240153617044375388211f,
           c3 = vf{} + 0.0558263180532956664775f, c4 = vf{} + 0.00898934009049466391101f,
           c5 = vf{} + 0.00187757667519147912699f;
  const vf g2 = g * g;
  vf o = fma_v(g2, c5, c3);
  vf e = fma_v(g2, c4, c2);
  o = fma_v(g2, o, c1);
  e = fma_v(g2, e, c0);
  const vf p = fma_v(o, g, e);
  return (vf)((i + 127) << 23) * p;
}

inline Vec4V operand_v(const Vec4V& x, GLenum op) {
  switch (op) {
    case GL_ONE_MINUS_SRC_COLOR: return {{1.0f - x.c[0], 1.0f - x.c[1], 1.0f - x.c[2], 1.0f - x.c[3]}};
    case GL_SRC_ALPHA: return splat4(x.c[3]);
    case GL_ONE_MINUS_SRC_ALPHA: return splat4(1.0f - x.c[3]);
    default: return x;
  }
}

// shade.cpp combine(), channel by channel.
inline Vec4V combine_v(GLenum mode, const Vec4V (&a)[3], bool one_minus0, const Vec4V& x0) {
  Vec4V o;
  switch (mode) {
    case GL_REPLACE: return a[0];
    case GL_MODULATE:
      for (int c = 0; c < 4; ++c) o.c[c] = a[0].c[c] * a[1].c[c];
      return o;
    case GL_ADD:
      for (int c = 0; c < 4; ++c) o.c[c] = a[0].c[c] + a[1].c[c];
      return o;
    case GL_ADD_SIGNED:
      for (int c = 0; c < 4; ++c) o.c[c] = (one_minus0 ? 0.5f - x0.c[c] : a[0].c[c] + -0.5f) + a[1].c[c];
      return o;
    case GL_SUBTRACT:
      for (int c = 0; c < 4; ++c) o.c[c] = a[0].c[c] - a[1].c[c];
      return o;
    case GL_INTERPOLATE:
      for (int c = 0; c < 4; ++c) o.c[c] = a[0].c[c] * a[2].c[c] + a[1].c[c] * (1.0f - a[2].c[c]);
      return o;
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA: {
      vf t0[3], t1[3];
      for (int c = 0; c < 3; ++c) {
        t0[c] = a[0].c[c] * 2.0f + -1.0f;
        t1[c] = a[1].c[c] * 2.0f + -1.0f;
      }
      return splat4((t0[2] * t1[2] + t0[1] * t1[1]) + t0[0] * t1[0]);
    }
    default: return a[0];
  }
}

// What a span walk needs to shade the fragments of one primitive.
struct ShadeLanes {
  const fragment::ShadeState* state = nullptr;
  const fragment::Interpolants* in = nullptr;
  // Every enabled unit samples in lanes; else each live lane goes through
  // fragment::interpolate and fragment::shade.
  bool lanes = false;
  PlaneV oow;
  // 1/w constant over the primitive: its reciprocal taken once (as Shader's).
  bool oow_constant = false;
  vf constant_wc{};
  // Every enabled unit modulates: each is sampled and applied in turn.
  bool all_modulate = false;
  // ... and samples one level with one filter (no level of detail): the common textured
  // draw, shaded by a function of its own that pays for none of the general path's
  // frame, spills and switches (quads_textured: 308 instructions a call to 154).
  bool single_level = false;
  // How run() shades: 0 the general path, else run_single_level for one unit (1) or two
  // (2) and four interpolated colours, or for any other single_level draw (3); and
  // run_general's: run_single_lod for one modulating unit with a level of detail and
  // four interpolated colours (4).
  int single_kind = 0;
  std::array<const UnitLanes*, kMaxTextureUnits> enabled{};  // the enabled units, in order
  int enabled_count = 0;
  // The colours (primary, secondary): 0 unused (zero), 1 flat, 2 interpolated.
  std::array<std::uint8_t, 7> color_kind{};
  PlaneV color[7];
  PlaneV fog;
  std::array<UnitLanes, kMaxTextureUnits> unit;

  // Per primitive: the planes and images only; what the state decides (which path,
  // the combiners, the colours' kinds) ShadeState holds from validation (derive_lanes).
  void init(const fragment::ShadeState& s, const fragment::Interpolants& interp) {
    state = &s;
    in = &interp;
    lanes = s.lanes;
    single_level = false;
    single_kind = 0;
    if (!lanes) return;
    all_modulate = s.all_modulate;
    color_kind = s.color_kind;
    for (int u = 0; u < s.units; ++u) {
      const fragment::ShadeUnit& su = s.unit[static_cast<std::size_t>(u)];
      if (!su.enabled) continue;
      const texture::SamplerView& v = su.view;
      const int k0 = kVaryingTexCoord0 + 4 * u;
      UnitLanes& ul = unit[static_cast<std::size_t>(u)];
      ul.view = &v;
      for (int c = 0; c < 4; ++c) ul.coord[c] = PlaneV(interp.varying[static_cast<std::size_t>(k0 + c)]);
      ul.alpha_or = v.format == TexelFormat::rgbx8 ? 0xFF000000u : 0u;
      const TextureImage& base = *v.levels[0][0];
      ul.base_w = static_cast<float>(base.width);
      ul.base_h = static_cast<float>(base.height);
      ul.texels0 = base.texels.data();
      for (int k = 0; k <= (v.needs_lod ? v.last_level - v.first_level : 0); ++k) {
        const TextureImage& img = *v.levels[0][static_cast<std::size_t>(k)];
        ul.level_texels[static_cast<std::size_t>(k)] = reinterpret_cast<const std::uint32_t*>(img.texels.data());
      }
      ul.base_wi = base.width;
      ul.base_hi = base.height;
      ul.s0.init(base.width, v.wrap_s);
      ul.t0.init(base.height, v.wrap_t);
      ul.linear0 = linear_image_v(v.mag_filter);
      ul.soa = !v.aos;
      const fragment::Plane& q = interp.varying[static_cast<std::size_t>(k0 + 3)];
      ul.rq_constant = constant(q) && constant(interp.oow);
      if (ul.rq_constant) {
        const vf lanes = lane_index();
        ul.rq = 1.0f / (at(ul.coord[3], lanes, vf{}) * (1.0f / at(PlaneV(interp.oow), lanes, vf{})));
      }
      ul.modulate = s.modulate[static_cast<std::size_t>(u)];
    }
    oow = PlaneV(interp.oow);
    oow_constant = constant(interp.oow);
    if (oow_constant) constant_wc = 1.0f / at(oow, lane_index(), vf{});
    single_level = all_modulate;
    enabled_count = 0;
    for (int u = 0; u < s.units; ++u) {
      if (!s.unit[static_cast<std::size_t>(u)].enabled) continue;
      const UnitLanes& ul = unit[static_cast<std::size_t>(u)];
      if (ul.view->needs_lod) single_level = false;
      enabled[static_cast<std::size_t>(enabled_count++)] = &ul;
    }
    for (int k = 0; k < (s.color_sum ? 7 : 4); ++k) color[k] = PlaneV(interp.varying[static_cast<std::size_t>(k)]);
    if (s.fog) fog = PlaneV(interp.varying[kVaryingFogCoord]);
    const bool smooth = color_kind[0] == 2 && color_kind[1] == 2 && color_kind[2] == 2 && color_kind[3] == 2;
    single_kind = !single_level ? 0 : smooth && enabled_count == 1 ? 1 : smooth && enabled_count == 2 ? 2 : 3;
    if (!single_level && all_modulate && smooth && enabled_count == 1) single_kind = 4;
  }

  // A unit's (s, t) at (fx, r) after the projective divide (shade.cpp unit_coord).
  __attribute__((always_inline)) void unit_st(const UnitLanes& u, vf fx, vf r, vf& s, vf& t) const {
    const vf wc = 1.0f / at(oow, fx, r);
    const vf rq = 1.0f / (at(u.coord[3], fx, r) * wc);
    s = (at(u.coord[0], fx, r) * wc) * rq;
    t = (at(u.coord[1], fx, r) * wc) * rq;
  }

  // The texel values of unit u at the lanes' pixels (texture::sample).
  __attribute__((always_inline)) Vec4V sample(const UnitLanes& u, vf fx, vf r, vf wc) const {
    const texture::SamplerView& v = *u.view;
    const vf rq = u.rq_constant ? u.rq : 1.0f / (at(u.coord[3], fx, r) * wc);
    const vf s = (at(u.coord[0], fx, r) * wc) * rq, t = (at(u.coord[1], fx, r) * wc) * rq;
    if (!v.needs_lod) return u.soa ? sample_single_soa_v(u, s, t) : split_to_float(sample_single_v(u, s, t));
    LevelsV lv;
    if (v.needs_lod) {
      // The quad's top-left, top-right and bottom-left pixels of llvmpipe's grid.
      vf tls, tlt, trs, trt, bls, blt;
      const vi ix = itrunc_v(fx), ir = itrunc_v(r);
      if ((ix[0] & 1) == 0 && all_v(ix == ix[0] + lane_ints()) && all_v(ir == ir[0])) {
        // Lanes along a row from an even column: the quads' top-left and top-right pixels
        // are the even and odd lanes of their top row, the bottom-left the even lanes of
        // the bottom row, and one of the two rows is the lanes' own.
        vf os, ot;
        const bool top = (ir[0] & 1) == 0;
        unit_st(u, fx, top ? r + 1.0f : r - 1.0f, os, ot);
        const vf ts = top ? s : os, tt = top ? t : ot, bs = top ? os : s, bt = top ? ot : t;
        tls = __builtin_shuffle(ts, even_lanes());
        tlt = __builtin_shuffle(tt, even_lanes());
        trs = __builtin_shuffle(ts, even_lanes() + 1);
        trt = __builtin_shuffle(tt, even_lanes() + 1);
        bls = __builtin_shuffle(bs, even_lanes());
        blt = __builtin_shuffle(bt, even_lanes());
      } else {
        const vf qx = __builtin_convertvector(ix & ~1, vf), qr = __builtin_convertvector(ir & ~1, vf);
        unit_st(u, qx, qr, tls, tlt);
        unit_st(u, qx + 1.0f, qr, trs, trt);
        unit_st(u, qx, qr + 1.0f, bls, blt);
      }
      lv = choose_level_v(u, trs - tls, trt - tlt, bls - tls, blt - tlt);
    }
    const vi min_linear = vi{} - (linear_image_v(v.min_filter) ? 1 : 0);
    const vi mag_linear = vi{} - (linear_image_v(v.mag_filter) ? 1 : 0);
    const vi lin = lv.minified ? min_linear : mag_linear;
    SplitV texel = sample_rgba8_v(u, lv.level0, s, t, lin);
    const vi two = (lv.level1 != lv.level0) & lv.minified;
    if (any_v(two)) {
      const SplitV second = sample_rgba8_v(u, lv.level1, s, t, lin);
      vi wl = itrunc_v(lv.frac * 256.0f);
      wl = wl < 0 ? vi{} : wl;
      texel = select_split(two, lerp_split(weight_w(wl), texel, second), texel);
    }
    return split_to_float(texel);
  }

  // A colour varying k at (fx, r): zero, flat or interpolated.
  __attribute__((always_inline)) vf color_varying(int k, vf fx, vf r, vf wc) const {
    const std::uint8_t kind = color_kind[static_cast<std::size_t>(k)];
    return kind == 0 ? vf{} : kind == 1 ? at(color[k], fx, r) : at(color[k], fx, r) * wc;
  }

  // The colour sum and fog on the combined colour.
  __attribute__((always_inline)) void sum_and_fog(Vec4V& color, vf fx, vf r, vf wc) const {
    const fragment::ShadeState& s = *state;
    if (s.color_sum)
      for (int c = 0; c < 3; ++c) color.c[c] = color.c[c] + color_varying(4 + c, fx, r, wc);
    if (s.fog) {
      const vf z = at(fog, fx, r) * wc;
      vf f;
      switch (s.fog_mode) {
        case GL_LINEAR: f = z * s.fog_params[0] + s.fog_params[1]; break;
        case GL_EXP: f = exp2_v(-(z * s.fog_params[2])); break;
        default: {
          const vf t = z * s.fog_params[3];
          f = exp2_v(-(t * t));
          break;
        }
      }
      f = saturate_v(f);
      const vf g = 1.0f - f;
      for (int c = 0; c < 3; ++c) color.c[c] = s.fog_color[c] * g + color.c[c] * f;
    }
  }

  // Units that do not all modulate: every unit sampled first (a combiner may read any
  // unit's texture), then the combiners in order.
  __attribute__((noinline)) Vec4V run_combiners(vf fx, vf r, vf wc) const {
    const fragment::ShadeState& s = *state;
    const Vec4V primary{{color_varying(0, fx, r, wc), color_varying(1, fx, r, wc), color_varying(2, fx, r, wc),
                         color_varying(3, fx, r, wc)}};
    Vec4V color = primary;
    if (s.units > 0) {
      std::array<Vec4V, kMaxTextureUnits> tex;
      for (int u = 0; u < s.units; ++u)
        if (s.unit[static_cast<std::size_t>(u)].enabled)
          tex[static_cast<std::size_t>(u)] = sample(unit[static_cast<std::size_t>(u)], fx, r, wc);
      for (int u = 0; u < s.units; ++u) {
        const fragment::ShadeUnit& su = s.unit[static_cast<std::size_t>(u)];
        if (!su.enabled) continue;
        if (unit[static_cast<std::size_t>(u)].modulate) {
          const Vec4V& t = tex[static_cast<std::size_t>(u)];
          for (int c = 0; c < 4; ++c) color.c[c] = t.c[c] * color.c[c];
          continue;
        }
        const fragment::Combiner& cb = su.combiner;
        const auto source = [&](GLenum src) -> Vec4V {
          switch (src) {
            case GL_TEXTURE: return tex[static_cast<std::size_t>(u)];
            case GL_CONSTANT: return splat4(su.env_color);
            case GL_PRIMARY_COLOR: return primary;
            case GL_PREVIOUS: return color;
            default: {
              const GLuint n = src - GL_TEXTURE0;
              if (n < GLuint(kMaxTextureUnits) && s.unit[n].enabled) return tex[n];
              return splat4(vf{});
            }
          }
        };
        const auto count = [](GLenum mode) { return mode == GL_REPLACE ? 1 : mode == GL_INTERPOLATE ? 3 : 2; };
        Vec4V rgb_args[3], alpha_args[3];
        const int nr = count(cb.mode_rgb), na = count(cb.mode_alpha);
        for (int i = 0; i < nr; ++i)
          rgb_args[i] = operand_v(source(cb.source_rgb[static_cast<std::size_t>(i)]), cb.operand_rgb[static_cast<std::size_t>(i)]);
        for (int i = 0; i < na; ++i)
          alpha_args[i] =
              operand_v(source(cb.source_alpha[static_cast<std::size_t>(i)]), cb.operand_alpha[static_cast<std::size_t>(i)]);
        const auto one_minus = [](GLenum op) { return op == GL_ONE_MINUS_SRC_COLOR || op == GL_ONE_MINUS_SRC_ALPHA; };
        const auto raw = [&](GLenum src, GLenum op) {
          const Vec4V x = source(src);
          return op == GL_ONE_MINUS_SRC_ALPHA ? splat4(x.c[3]) : x;
        };
        const bool shifted = cb.shift_rgb != 0 || cb.shift_alpha != 0;
        const bool add_signed_rgb = cb.mode_rgb == GL_ADD_SIGNED, add_signed_alpha = cb.mode_alpha == GL_ADD_SIGNED;
        const Vec4V rgb = combine_v(cb.mode_rgb, rgb_args, one_minus(cb.operand_rgb[0]),
                                    add_signed_rgb ? raw(cb.source_rgb[0], cb.operand_rgb[0]) : Vec4V{});
        Vec4V o;
        if (cb.mode_rgb == GL_DOT3_RGBA) {
          o = rgb;
          if (!shifted)
            for (int c = 0; c < 4; ++c) o.c[c] = saturate_v(o.c[c]);
        } else {
          const Vec4V a = combine_v(cb.mode_alpha, alpha_args, one_minus(cb.operand_alpha[0]),
                                    add_signed_alpha ? raw(cb.source_alpha[0], cb.operand_alpha[0]) : Vec4V{});
          o = {{rgb.c[0], rgb.c[1], rgb.c[2], a.c[3]}};
          const auto saturates = [](GLenum m) {
            return m == GL_ADD || m == GL_ADD_SIGNED || m == GL_SUBTRACT || m == GL_DOT3_RGB || m == GL_DOT3_RGBA;
          };
          if (!cb.shift_rgb && saturates(cb.mode_rgb))
            for (int c = 0; c < 3; ++c) o.c[c] = saturate_v(o.c[c]);
          if (!cb.shift_alpha && saturates(cb.mode_alpha)) o.c[3] = saturate_v(o.c[3]);
        }
        if (shifted) {
          const float fr = float(1 << cb.shift_rgb), fa = float(1 << cb.shift_alpha);
          for (int c = 0; c < 3; ++c) o.c[c] = saturate_v(o.c[c] * fr);
          o.c[3] = saturate_v(o.c[3] * fa);
        }
        color = o;
      }
    }
    sum_and_fog(color, fx, r, wc);
    return color;
  }

  // run() for single_level draws: Units of them (0: enabled_count) and, when Smooth,
  // the four colours interpolated.
  template <int Units, bool Smooth>
  __attribute__((noinline)) Vec4V run_single_level(vf fx, vf r) const {
    const vf wc = oow_constant ? constant_wc : 1.0f / at(oow, fx, r);
    vf c[4];  // not the returned Vec4V, which GCC would store at every unit
    for (int k = 0; k < 4; ++k) c[k] = Smooth ? at(color[k], fx, r) * wc : color_varying(k, fx, r, wc);
    const int n = Units > 0 ? Units : enabled_count;
    for (int i = 0; i < n; ++i) {
      const UnitLanes& u = *enabled[static_cast<std::size_t>(i)];
      const vf rq = u.rq_constant ? u.rq : 1.0f / (at(u.coord[3], fx, r) * wc);
      const vf s = (at(u.coord[0], fx, r) * wc) * rq, t = (at(u.coord[1], fx, r) * wc) * rq;
      const Vec4V x = u.soa ? sample_single_soa_v(u, s, t) : split_to_float(sample_single_v(u, s, t));
      for (int k = 0; k < 4; ++k) c[k] = x.c[k] * c[k];
    }
    Vec4V out{{c[0], c[1], c[2], c[3]}};
    sum_and_fog(out, fx, r, wc);
    return out;
  }

  // run() for one modulating unit with a level of detail (the mipmapped textures):
  // run_general's operations without its loop over the units and the colours' kinds.
  __attribute__((noinline)) Vec4V run_single_lod(vf fx, vf r) const {
    const vf wc = oow_constant ? constant_wc : 1.0f / at(oow, fx, r);
    vf c[4];
    for (int k = 0; k < 4; ++k) c[k] = at(color[k], fx, r) * wc;
    const Vec4V t = sample(*enabled[0], fx, r, wc);
    Vec4V out{{t.c[0] * c[0], t.c[1] * c[1], t.c[2] * c[2], t.c[3] * c[3]}};
    sum_and_fog(out, fx, r, wc);
    return out;
  }

  // The colours of the fragments at (fx, r), unclamped (shade.cpp shade()).
  __attribute__((always_inline)) Vec4V run(vf fx, vf r, vi live) const {
    switch (single_kind) {
      case 1: return run_single_level<1, true>(fx, r);
      case 2: return run_single_level<2, true>(fx, r);
      case 3: return run_single_level<0, false>(fx, r);
      default: return run_general(fx, r, live);
    }
  }

  __attribute__((noinline)) Vec4V run_general(vf fx, vf r, vi live) const {
    // Dispatched here rather than in run(): a fifth case there costs the walks that
    // inline it (quads_multitexture's walk 221.9 M -> 227.2 M instructions).
    if (single_kind == 4) return run_single_lod(fx, r);
    const fragment::ShadeState& s = *state;
    if (!lanes) {
      Vec4V out;
      float values[kVaryingCount];
      for (int c = 0; c < 4; ++c) out.c[c] = vf{};
      for (int l = 0; l < kLanes; ++l) {
        if (!live[l]) continue;
        fragment::interpolate(s, *in, fx[l], r[l], values);
        fragment::shade(s, *in, static_cast<int>(fx[l]), static_cast<int>(r[l]), values);
        for (int c = 0; c < 4; ++c) out.c[c][l] = values[c];
      }
      return out;
    }
    const vf wc = oow_constant ? constant_wc : 1.0f / at(oow, fx, r);
    if (!all_modulate) return run_combiners(fx, r, wc);
    // Every enabled unit modulates: each sampled and applied in turn.
    vf c0 = color_varying(0, fx, r, wc), c1 = color_varying(1, fx, r, wc), c2 = color_varying(2, fx, r, wc),
       c3 = color_varying(3, fx, r, wc);
    for (int u = 0; u < s.units; ++u) {
      if (!s.unit[static_cast<std::size_t>(u)].enabled) continue;
      const Vec4V t = sample(unit[static_cast<std::size_t>(u)], fx, r, wc);
      c0 = t.c[0] * c0, c1 = t.c[1] * c1, c2 = t.c[2] * c2, c3 = t.c[3] * c3;
    }
    Vec4V color{{c0, c1, c2, c3}};
    sum_and_fog(color, fx, r, wc);
    return color;
  }
};
