#include "fragment/shade.hpp"

#include "state/context.hpp"
#include "state/varyings.hpp"
#include "util/fma_clones.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace mgl::fragment {

namespace {

int scale_shift(GLint scale) { return scale == 4 ? 2 : scale == 2 ? 1 : 0; }

// calculate_derived_texenv (texstate.c): the legacy modes as combiners, by the base
// format of the texture.
Combiner derive_combiner(const TextureEnv& env, GLenum base) {
  Combiner c;
  if (env.mode == GL_COMBINE) {
    c.mode_rgb = env.combine_rgb;
    c.mode_alpha = env.combine_alpha;
    c.source_rgb = env.source_rgb;
    c.source_alpha = env.source_alpha;
    c.operand_rgb = env.operand_rgb;
    c.operand_alpha = env.operand_alpha;
    c.shift_rgb = scale_shift(env.rgb_scale);
    c.shift_alpha = scale_shift(env.alpha_scale);
    // The DOT3 modes' RGB scale applies (the _EXT modes, not in GL 1.5, would ignore it).
    return c;
  }
  c.source_rgb = c.source_alpha = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  c.operand_rgb = {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  c.operand_alpha = {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  switch (base) {
    case GL_ALPHA: c.source_rgb[0] = GL_PREVIOUS; break;
    case GL_LUMINANCE:
    case GL_RGB: c.source_alpha[0] = GL_PREVIOUS; break;
    default: break;
  }
  GLenum mode_rgb = GL_MODULATE, mode_a = GL_MODULATE;
  switch (env.mode) {
    case GL_REPLACE:
    case GL_MODULATE:
      mode_rgb = base == GL_ALPHA ? GL_REPLACE : env.mode;
      mode_a = env.mode;
      break;
    case GL_DECAL:
      mode_rgb = GL_INTERPOLATE;
      mode_a = GL_REPLACE;
      c.source_alpha[0] = GL_PREVIOUS;
      switch (base) {
        case GL_ALPHA:
        case GL_LUMINANCE:
        case GL_LUMINANCE_ALPHA:
        case GL_INTENSITY: c.source_rgb[0] = GL_PREVIOUS; break;
        case GL_RGB: mode_rgb = GL_REPLACE; break;
        default: c.source_rgb[2] = GL_TEXTURE; break;  // RGBA
      }
      break;
    case GL_BLEND:
      mode_rgb = GL_INTERPOLATE;
      mode_a = GL_MODULATE;
      if (base == GL_ALPHA) {
        mode_rgb = GL_REPLACE;
      } else {
        if (base == GL_INTENSITY) {
          mode_a = GL_INTERPOLATE;
          c.source_alpha[0] = GL_CONSTANT;
          c.operand_alpha[2] = GL_SRC_ALPHA;
        }
        c.source_rgb[2] = GL_TEXTURE;
        c.source_alpha[2] = GL_TEXTURE;
        c.source_rgb[0] = GL_CONSTANT;
        c.operand_rgb[2] = GL_SRC_COLOR;
      }
      break;
    case GL_ADD:
      mode_rgb = base == GL_ALPHA ? GL_REPLACE : GL_ADD;
      mode_a = base == GL_INTENSITY ? GL_ADD : GL_MODULATE;
      break;
    default: break;
  }
  c.mode_rgb = c.source_rgb[0] != GL_PREVIOUS ? mode_rgb : GL_REPLACE;
  c.mode_alpha = c.source_alpha[0] != GL_PREVIOUS ? mode_a : GL_REPLACE;
  return c;
}

bool needs_saturate(GLenum mode) {
  return mode == GL_ADD || mode == GL_ADD_SIGNED || mode == GL_SUBTRACT || mode == GL_DOT3_RGB || mode == GL_DOT3_RGBA;
}

float sat(float x) { return std::min(std::max(x, 0.0f), 1.0f); }

// lp_build_exp2 (lp_bld_arit.c): a degree-5 polynomial on the fraction, fused.
MGL_FMA_CLONES float llvmpipe_exp2(float x) {
  x = std::min(x, 128.0f);
  x = std::max(x, -126.99999f);
  const float fi = std::floor(x);
  const int i = static_cast<int>(fi);
  const float g = x - fi;
  const float c0 = 1.0f, c1 = 0.693153073200168932794f, c2 = 0.240153617044375388211f,
              c3 = 0.0558263180532956664775f, c4 = 0.00898934009049466391101f, c5 = 0.00187757667519147912699f;
  const float g2 = g * g;
  float o = std::fma(g2, c5, c3);
  float e = std::fma(g2, c4, c2);
  o = std::fma(g2, o, c1);
  e = std::fma(g2, e, c0);
  const float p = std::fma(o, g, e);
  const float two_i = std::bit_cast<float>(static_cast<std::uint32_t>(i + 127) << 23);
  return two_i * p;
}

}  // namespace

std::shared_ptr<ShadeState> shade_state(const Context& ctx, bool color_sum) {
  ShadeState s;
  s.color_sum = color_sum;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnit& unit = ctx.texture.units[std::size_t(u)];
    const std::optional<texture::SamplerView> view = texture::make_view(unit);
    if (!view) continue;
    ShadeUnit& su = s.unit[std::size_t(u)];
    su.enabled = true;
    su.view = *view;
    su.combiner = derive_combiner(unit.env, view->base);
    su.env_color = unit.env.color;
    s.units = u + 1;
  }
  if (ctx.enabled[GL_FOG]) {
    const FogState& f = ctx.fog;
    s.fog = true;
    s.fog_mode = f.mode;
    const float p0 = f.end == f.start ? 1.0f : -1.0f / (f.end - f.start);
    s.fog_params = {p0, f.end * -p0, static_cast<float>(double(f.density) * 1.4426950408889634),
                    static_cast<float>(double(f.density) * 1.201122408786449815)};
    s.fog_color = f.color;
  }
  if (s.units == 0 && !s.fog) return nullptr;
  return std::make_shared<ShadeState>(s);
}

bool same_shading(const ShadeState& a, const ShadeState& b) { return a == b; }

void derive_lanes(ShadeState& s) {
  const VaryingLayout& l = interned_varying_layout(s.layout);
  // Each varying's kind in one pass over the layout's lists (a flat entry wins).
  std::array<std::uint8_t, kVaryingCount> kinds{};
  for (int j = 0; j < l.smooth_count; ++j) kinds[l.smooth[std::size_t(j)]] = 2;
  for (int j = 0; j < l.flat_count; ++j) kinds[l.flat[std::size_t(j)]] = 1;
  s.lanes = !s.fog || kinds[kVaryingFogCoord] == 2;
  s.all_modulate = true;
  for (int u = 0; u < s.units; ++u) {
    const ShadeUnit& su = s.unit[std::size_t(u)];
    s.modulate[std::size_t(u)] = false;
    if (!su.enabled) continue;
    const texture::SamplerView& v = su.view;
    const bool rgba8 = v.format == TexelFormat::rgba8 || v.format == TexelFormat::rgbx8;
    // The float sampler in lanes: one level and filter (shade_lanes.inl
    // sample_single_soa_v).
    const bool soa_lanes = !v.aos && !v.depth && !v.needs_lod;
    if (!((v.aos || soa_lanes) && v.dims == 2 && v.faces == 1 && rgba8 && kinds[std::size_t(kVaryingTexCoord0 + 4 * u)] == 2))
      s.lanes = false;
    const Combiner& cb = su.combiner;
    const bool modulate_rgb = cb.mode_rgb == GL_MODULATE && cb.shift_rgb == 0 && cb.source_rgb[0] == GL_TEXTURE &&
                              cb.source_rgb[1] == GL_PREVIOUS && cb.operand_rgb[0] == GL_SRC_COLOR &&
                              cb.operand_rgb[1] == GL_SRC_COLOR;
    const bool modulate_alpha = cb.mode_alpha == GL_MODULATE && cb.shift_alpha == 0 && cb.source_alpha[0] == GL_TEXTURE &&
                                cb.source_alpha[1] == GL_PREVIOUS && cb.operand_alpha[0] == GL_SRC_ALPHA &&
                                cb.operand_alpha[1] == GL_SRC_ALPHA;
    // An RGBX8 texel's alpha samples as exactly 1 in lanes (255 * f32(1 / 255) rounds to
    // 1), so the alpha an RGB texture's MODULATE keeps (REPLACE by the previous alpha) is
    // the modulating product's: such a unit takes the modulate path too.
    const bool keeps_alpha = v.format == TexelFormat::rgbx8 && cb.mode_alpha == GL_REPLACE && cb.shift_alpha == 0 &&
                             cb.source_alpha[0] == GL_PREVIOUS && cb.operand_alpha[0] == GL_SRC_ALPHA;
    s.modulate[std::size_t(u)] = modulate_rgb && (modulate_alpha || keeps_alpha);
    s.all_modulate = s.all_modulate && s.modulate[std::size_t(u)];
  }
  for (std::size_t k = 0; k < s.color_kind.size(); ++k) s.color_kind[k] = kinds[k];
}

namespace {

int combiner_arguments(GLenum mode) {
  switch (mode) {
    case GL_REPLACE: return 1;
    case GL_INTERPOLATE: return 3;
    default: return 2;
  }
}

}  // namespace

bool reads_colors(const ShadeState& s) {
  if (s.color_sum) return true;
  // Backwards from the result: which parts (rgb, alpha) of the previous unit's result the
  // units after it read; unit 0's previous is the primary colour.
  bool rgb = true, alpha = true, primary = false;
  for (int u = s.units - 1; u >= 0; --u) {
    const ShadeUnit& unit = s.unit[std::size_t(u)];
    if (!unit.enabled) continue;
    const Combiner& c = unit.combiner;
    bool prev_rgb = false, prev_alpha = false;
    const auto read = [&](GLenum source, bool of_alpha) {
      if (source == GL_PRIMARY_COLOR) primary = true;
      if (source == GL_PREVIOUS) (of_alpha ? prev_alpha : prev_rgb) = true;
    };
    const bool dot3_alpha = c.mode_rgb == GL_DOT3_RGBA;
    if (rgb || (alpha && dot3_alpha))
      for (int i = 0; i < combiner_arguments(c.mode_rgb); ++i)
        read(c.source_rgb[std::size_t(i)],
             c.operand_rgb[std::size_t(i)] == GL_SRC_ALPHA || c.operand_rgb[std::size_t(i)] == GL_ONE_MINUS_SRC_ALPHA);
    if (alpha && !dot3_alpha)
      for (int i = 0; i < combiner_arguments(c.mode_alpha); ++i) read(c.source_alpha[std::size_t(i)], true);
    rgb = prev_rgb;
    alpha = prev_alpha;
  }
  return primary || rgb || alpha;
}

unsigned sampled_units(const ShadeState& s) {
  unsigned m = 0;
  for (int u = 0; u < s.units; ++u)
    if (s.unit[std::size_t(u)].enabled) m |= 1u << u;
  return m;
}

MGL_FMA_CLONES void interpolate(const ShadeState& s, const Interpolants& in, float fx, float fr, float* values) {
  const VaryingLayout& l = interned_varying_layout(s.layout);
  const float wc = 1.0f / in.oow.at(fx, fr);
  for (int j = 0; j < l.smooth_count; ++j) {
    const int k = l.smooth[std::size_t(j)];
    values[k] = in.varying[std::size_t(k)].at(fx, fr) * wc;
  }
  for (int j = 0; j < l.flat_count; ++j) {
    const int k = l.flat[std::size_t(j)];
    values[k] = in.varying[std::size_t(k)].at(fx, fr);
  }
  for (int j = 0; j < l.unused_count; ++j) values[l.unused[std::size_t(j)]] = 0.0f;
}

namespace {

// A unit's coordinates at a pixel after the projective divide (s * rcp(q), nir_lower_tex).
MGL_FMA_CLONES texture::Coord unit_coord(const VaryingLayout& l, const Interpolants& in, int unit, float fx,
                                         float fr) {
  const int k0 = kVaryingTexCoord0 + 4 * unit;
  float v[4];
  bool flat = false;
  for (int j = 0; j < l.flat_count; ++j) flat = flat || l.flat[std::size_t(j)] == k0;
  if (flat) {
    for (int c = 0; c < 4; ++c) v[c] = in.varying[std::size_t(k0 + c)].a0;
  } else {
    const float wc = 1.0f / in.oow.at(fx, fr);
    for (int c = 0; c < 4; ++c) v[c] = in.varying[std::size_t(k0 + c)].at(fx, fr) * wc;
  }
  const float rq = 1.0f / v[3];
  return {v[0] * rq, v[1] * rq, v[2] * rq};
}

using Vec4 = glm::vec4;

Vec4 operand(const Vec4& x, GLenum op) {
  switch (op) {
    case GL_ONE_MINUS_SRC_COLOR: return {1.0f - x.r, 1.0f - x.g, 1.0f - x.b, 1.0f - x.a};
    case GL_SRC_ALPHA: return {x.a, x.a, x.a, x.a};
    case GL_ONE_MINUS_SRC_ALPHA: {
      const float a = 1.0f - x.a;
      return {a, a, a, a};
    }
    default: return x;  // SRC_COLOR
  }
}

// emit_combine: the combiner function on three arguments, plain float, as written.
// `one_minus0`: the first argument is 1 - x0 (a ONE_MINUS operand of `x0`), which NIR's
// inexact reassociation folds with ADD_SIGNED's constant (nir_opt_algebraic: (1 - x0) +
// -0.5 becomes 0.5 - x0; otherwise (a0 + b) + -0.5 becomes (a0 + -0.5) + b).
Vec4 combine(GLenum mode, const Vec4 (&a)[3], bool one_minus0 = false, const Vec4& x0 = Vec4(0.0f)) {
  switch (mode) {
    case GL_REPLACE: return a[0];
    case GL_MODULATE: return a[0] * a[1];
    case GL_ADD: return a[0] + a[1];
    case GL_ADD_SIGNED: return (one_minus0 ? Vec4(0.5f) - x0 : a[0] + Vec4(-0.5f)) + a[1];
    case GL_SUBTRACT: return a[0] - a[1];
    case GL_INTERPOLATE: return a[0] * a[2] + a[1] * (Vec4(1.0f) - a[2]);
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA: {
      const Vec4 t0 = a[0] * 2.0f + Vec4(-1.0f), t1 = a[1] * 2.0f + Vec4(-1.0f);
      const float d = (t0.z * t1.z + t0.y * t1.y) + t0.x * t1.x;
      return Vec4(d);
    }
    default: return a[0];
  }
}

int argument_count(GLenum mode) {
  switch (mode) {
    case GL_REPLACE: return 1;
    case GL_INTERPOLATE: return 3;
    default: return 2;
  }
}

}  // namespace

void shade(const ShadeState& s, const Interpolants& in, int x, int r, float* values) {
  const Vec4 primary(values[kVaryingColorR], values[kVaryingColorG], values[kVaryingColorB], values[kVaryingColorA]);
  Vec4 color = primary;
  if (s.units > 0) {
    const VaryingLayout& l = interned_varying_layout(s.layout);
    // Every unit's texture first (the crossbar reads any of them), then the combiners
    // in unit order (ff_fragment_shader.cpp's two passes).
    std::array<Vec4, kMaxTextureUnits> tex{};
    const float qx = static_cast<float>(x & ~1), qr = static_cast<float>(r & ~1);
    for (int u = 0; u < s.units; ++u) {
      const ShadeUnit& su = s.unit[std::size_t(u)];
      if (!su.enabled) continue;
      texture::QuadCoords quad;
      if (su.view.needs_lod) {
        quad.tl = unit_coord(l, in, u, qx, qr);
        quad.tr = unit_coord(l, in, u, qx + 1.0f, qr);
        quad.bl = unit_coord(l, in, u, qx, qr + 1.0f);
        if (su.view.faces == 6) {
          quad.br = unit_coord(l, in, u, qx + 1.0f, qr + 1.0f);
          quad.right = (x & 1) != 0;
          quad.bottom = (r & 1) != 0;
        }
        if (texture::reads_other_quad(su.view)) {
          const float ox = static_cast<float>((x & ~1) ^ 2);
          quad.other = {unit_coord(l, in, u, ox, qr), unit_coord(l, in, u, ox + 1.0f, qr),
                        unit_coord(l, in, u, ox, qr + 1.0f)};
        }
      }
      // The pixel's own coordinates, as interpolate() computed them, projected.
      const float* t = values + kVaryingTexCoord0 + 4 * u;
      const float rq = 1.0f / t[3];
      const texture::Coord c{t[0] * rq, t[1] * rq, t[2] * rq};
      tex[std::size_t(u)] = texture::sample(su.view, c, quad);
    }
    for (int u = 0; u < s.units; ++u) {
      const ShadeUnit& su = s.unit[std::size_t(u)];
      if (!su.enabled) continue;
      const Combiner& cb = su.combiner;
      const auto source = [&](GLenum src) -> Vec4 {
        switch (src) {
          case GL_TEXTURE: return tex[std::size_t(u)];
          case GL_CONSTANT: return su.env_color;
          case GL_PRIMARY_COLOR: return primary;
          case GL_PREVIOUS: return color;
          default: {
            const GLuint n = src - GL_TEXTURE0;
            if (n < GLuint(kMaxTextureUnits) && s.unit[n].enabled) return tex[n];
            return Vec4(0.0f);  // a disabled unit's texture reads as zero (load_texture)
          }
        }
      };
      Vec4 rgb_args[3], alpha_args[3];
      const int nr = argument_count(cb.mode_rgb), na = argument_count(cb.mode_alpha);
      for (int i = 0; i < nr; ++i) rgb_args[i] = operand(source(cb.source_rgb[std::size_t(i)]), cb.operand_rgb[std::size_t(i)]);
      for (int i = 0; i < na; ++i)
        alpha_args[i] = operand(source(cb.source_alpha[std::size_t(i)]), cb.operand_alpha[std::size_t(i)]);
      const bool shifted = cb.shift_rgb != 0 || cb.shift_alpha != 0;
      Vec4 out;
      const auto one_minus = [](GLenum op) { return op == GL_ONE_MINUS_SRC_COLOR || op == GL_ONE_MINUS_SRC_ALPHA; };
      const auto raw = [&](GLenum src, GLenum op) {
        const Vec4 x = source(src);
        return op == GL_ONE_MINUS_SRC_ALPHA ? Vec4(x.a) : x;
      };
      const Vec4 rgb = combine(cb.mode_rgb, rgb_args, one_minus(cb.operand_rgb[0]),
                               raw(cb.source_rgb[0], cb.operand_rgb[0]));
      if (cb.mode_rgb == GL_DOT3_RGBA) {
        out = rgb;
        if (!shifted) out = Vec4(sat(out.r), sat(out.g), sat(out.b), sat(out.a));
      } else {
        const Vec4 a = combine(cb.mode_alpha, alpha_args, one_minus(cb.operand_alpha[0]),
                               raw(cb.source_alpha[0], cb.operand_alpha[0]));
        out = Vec4(rgb.r, rgb.g, rgb.b, a.a);
        if (!cb.shift_rgb && needs_saturate(cb.mode_rgb)) out = Vec4(sat(out.r), sat(out.g), sat(out.b), out.a);
        if (!cb.shift_alpha && needs_saturate(cb.mode_alpha)) out.a = sat(out.a);
      }
      if (shifted) {
        // The scales, then a saturation of all four channels (emit_texenv).
        const float fr = float(1 << cb.shift_rgb), fa = float(1 << cb.shift_alpha);
        out = Vec4(sat(out.r * fr), sat(out.g * fr), sat(out.b * fr), sat(out.a * fa));
      }
      color = out;
    }
  }
  if (s.color_sum) {
    color.r = color.r + values[kVaryingSecondaryR];
    color.g = color.g + values[kVaryingSecondaryG];
    color.b = color.b + values[kVaryingSecondaryB];
  }
  if (s.fog) {
    const float z = values[kVaryingFogCoord];
    float f;
    switch (s.fog_mode) {
      case GL_LINEAR: f = z * s.fog_params[0] + s.fog_params[1]; break;
      case GL_EXP: f = llvmpipe_exp2(-(z * s.fog_params[2])); break;
      default: {
        const float t = z * s.fog_params[3];
        f = llvmpipe_exp2(-(t * t));
        break;
      }
    }
    f = sat(f);
    const float g = 1.0f - f;
    color.r = s.fog_color.r * g + color.r * f;
    color.g = s.fog_color.g * g + color.g * f;
    color.b = s.fog_color.b * g + color.b * f;
  }
  values[kVaryingColorR] = color.r;
  values[kVaryingColorG] = color.g;
  values[kVaryingColorB] = color.b;
  values[kVaryingColorA] = color.a;
}

}  // namespace mgl::fragment
