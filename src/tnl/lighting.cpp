// Lighting as Mesa 22.3 computes it for llvmpipe. Mesa turns the fixed-function state
// into a vertex program (main/ffvertex_prog.c), translates it to NIR and compiles it
// with gallivm; agreement to the last bit of a colour needs the same formulas in the
// same order with the same roundings:
//
// - Per-batch constants are computed on the CPU in float, as Mesa's state code does:
//   light x material products, the scene colour a_cm * a_cs + e_cm, normalized
//   directions (x * (1 / sqrtf(x . x))), the infinite-viewer half vector.
// - Per vertex: the eye-space normal and position of tnl/eye_space.hpp, which texgen
//   shares; every normalization as x * rsq(x . x) with rsq = 1 / sqrt (gallivm divides;
//   it does not use rsqrtps).
// - Every per-vertex DP3 (n . VP, n . h, VP . VP, the spot's and the attenuation's)
//   summed from its last product, (z z' + y y') + x x': llvmpipe lowers NIR's fdot so
//   (lower_fdot, nir_lower_alu_width.c), as tnl/eye_space.hpp's dot products are.
// - Positional lights: VP = P - V, distance attenuation 1 / (c + l d + q d^2) with
//   the constant term multiplied by d * rsq (Mesa's DP3 trick) and d = RCP(RSQ(VP . VP)),
//   which NIR's algebraic pass makes sqrt(VP . VP), d^2 VP . VP itself (its inexact
//   rules frcp(frsq(a)) -> fsqrt(a), fsqrt(a) * fsqrt(a) -> |a|);
//   spot attenuation (dir . -VP > cos cutoff) * pow(|dir . -VP|, exponent).
// - The LIT instruction: diffuse max(n . VP, 0); specular 0 when n . VP <= 0, else
//   pow(max(n . h, 0), shininess) with llvmpipe's pow (exp2/log2 polynomials, below);
//   with every shininess zero Mesa takes a shortcut: specular is 1 when n . VP > 0.
// - Sums: c = att * ambient + c; c = diffuse * lit + c; s = specular * lit + s, light
//   by light in order 0 to 7, where s is c itself unless GL_SEPARATE_SPECULAR_COLOR.
//   Alpha is the material's diffuse alpha.
// - Back colours (two-sided lighting) use the negated dot products and the back
//   material; setup picks them for back-facing polygons.
#include "tnl/lighting.hpp"

#include "state/context.hpp"
#include "tnl/eye_space.hpp"
#include "util/clamp.hpp"
#include "util/fma_clones.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace mgl::tnl {

namespace {

// gallivm's minimax polynomials (lp_bld_arit.c, EXP_POLY_DEGREE 5, LOG_POLY_DEGREE 4),
// in float as its constant vectors hold them.
constexpr float kExp2Poly[] = {1.0f, 0.693153073200168932794f, 0.240153617044375388211f,
                               0.0558263180532956664775f, 0.00898934009049466391101f,
                               0.00187757667519147912699f};
constexpr float kLog2Poly[] = {2.88539009343309178325f, 0.961791550404184197881f, 0.577440339438736392009f,
                               0.403343858251329912514f, 0.406718052498846252698f};

// lp_build_polynomial: even and odd terms in x^2 separately, each by Horner's rule
// with fused multiply-adds (lp_build_mad is llvm.fmuladd, fused on CPUs with FMA).
// Written out so that the loops calling them vectorize.
[[gnu::always_inline]] inline float poly_log2(float x) {
  const float x2 = x * x;
  const float even = std::fma(x2, std::fma(x2, kLog2Poly[4], kLog2Poly[2]), kLog2Poly[0]);
  const float odd = std::fma(x2, kLog2Poly[3], kLog2Poly[1]);
  return std::fma(odd, x, even);
}
[[gnu::always_inline]] inline float poly_exp2(float x) {
  const float x2 = x * x;
  const float even = std::fma(x2, std::fma(x2, kExp2Poly[4], kExp2Poly[2]), kExp2Poly[0]);
  const float odd = std::fma(x2, std::fma(x2, kExp2Poly[5], kExp2Poly[3]), kExp2Poly[1]);
  return std::fma(odd, x, even);
}

// lp_build_log2_safe, without branches so that loops over vertices vectorize: NaN and
// negative inputs give NaN, 0 gives -inf, +inf stays.
[[gnu::always_inline]] inline float log2_safe(float x) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  const float logexp = static_cast<float>(static_cast<int>((bits & 0x7F800000u) >> 23) - 127);
  const float mant = std::bit_cast<float>((bits & 0x007FFFFFu) | 0x3F800000u);
  const float y = (mant - 1.0f) / (mant + 1.0f);
  const float z = y * y;
  float r = std::fma(y, poly_log2(z), logexp);
  r = x == kInf ? kInf : r;
  r = x == 0.0f ? -kInf : r;
  return x >= 0.0f ? r : std::numeric_limits<float>::quiet_NaN();  // false for NaN too
}

// lp_build_exp2, without branches; NaN stays NaN.
[[gnu::always_inline]] inline float exp2_approx(float x) {
  // Comparisons rather than fmin/fmax, which are library calls: x is not NaN here.
  const float hi = x < 128.0f ? x : 128.0f;
  const float c = x == x ? (hi > -126.99999f ? hi : -126.99999f) : 0.0f;
  const float ipart = std::floor(c);
  const float fpart = c - ipart;
  const auto e = static_cast<std::uint32_t>(static_cast<int>(ipart) + 127) << 23;
  const float r = std::bit_cast<float>(e) * poly_exp2(fpart);
  return x == x ? r : x;
}

// max(x, 0) with NaN giving 0, as the LIT instruction's MAX does.
inline float positive(float x) { return x > 0.0f ? x : 0.0f; }

// llvmpipe's pow: exp2(y * log2(x)), and 0 for x == 0.
[[gnu::always_inline]] inline float pow_approx(float x, float y) {
  const float r = exp2_approx(log2_safe(x) * y);
  return x == 0.0f ? 0.0f : r;
}

float dot3(const glm::vec3& a, const glm::vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// NORMALIZE_3FV leaves a zero vector alone.
glm::vec3 normalize_cpu(const glm::vec3& v) {
  const float len2 = dot3(v, v);
  return len2 != 0.0f ? v * (1.0f / std::sqrt(len2)) : v;
}

// Vertices are lit in chunks of this many, each step a loop over the chunk.
constexpr std::size_t kChunk = 128;

// One chunk's intermediate values, structure of arrays; per thread, reused.
struct Scratch {
  float nx[kChunk], ny[kChunk], nz[kChunk];  // eye-space normal
  float ex[kChunk], ey[kChunk], ez[kChunk];  // eye-space position
  float hx[kChunk], hy[kChunk], hz[kChunk];  // unit vector to the vertex (local viewer)
  float vx[kChunk], vy[kChunk], vz[kChunk];  // unit vector to the current light
  float rsq[kChunk], dist2[kChunk], att[kChunk], spot[kChunk], nl[kChunk], nh[kChunk], spec[kChunk];
  float cr[kChunk], cg[kChunk], cb[kChunk];  // the vertex colour, for colour material
  float acc[2][7][kChunk];                   // per face: primary rgb, secondary rgb, alpha
};

Scratch& scratch() {
  static thread_local Scratch s;
  return s;
}

// The per-chunk loops call fma (llvmpipe's pow) and floor, and do not vectorize as
// library calls: they have an FMA clone (util/fma_clones.hpp).

// One colour channel of one light's terms: the light's colours (for tracked
// properties, multiplied by the vertex colour) or the precomputed products.
struct LightChannel {
  float light_ambient, light_diffuse, light_specular;
  float ambient, diffuse, specular;
  bool tracked_ambient, tracked_diffuse, tracked_specular;
};

// c = att * ambient + c; c = att * max(n.VP, 0) * diffuse + c; s = att * lit.z *
// specular + s, for one channel of a chunk. Without attenuation att is 1 and the
// products are exact: Mesa's unattenuated ADD. `s` is `c` unless the specular colour
// is separate.
template <bool Separate>
[[gnu::always_inline]] inline void accumulate(std::size_t m, float sign, const float* __restrict nl,
                                              const float* __restrict spec, const float* __restrict att,
                                              const float* __restrict color, const LightChannel& ch,
                                              float* __restrict c, float* __restrict sep) {
  for (std::size_t i = 0; i < m; ++i) {
    const float a = att[i];
    const float diffuse = positive(sign * nl[i]) * a, specular = spec[i] * a;
    const float k = color[i];
    const float ambient_p = ch.tracked_ambient ? ch.light_ambient * k : ch.ambient;
    const float diffuse_p = ch.tracked_diffuse ? ch.light_diffuse * k : ch.diffuse;
    const float specular_p = ch.tracked_specular ? ch.light_specular * k : ch.specular;
    float v = a * ambient_p + c[i];
    v = diffuse * diffuse_p + v;
    if constexpr (Separate) {
      c[i] = v;
      sep[i] = specular * specular_p + sep[i];
    } else {
      c[i] = specular * specular_p + v;
    }
  }
}

// Products and scene colours for the material as it stands (Mesa's STATE_LIGHTPROD
// and STATE_LIGHTMODEL_SCENECOLOR), for the properties colour material does not track.
void update_material_terms(const Context& ctx, LightingConstants& k) {
  const glm::vec3 model_ambient(ctx.lighting.model_ambient);
  for (int face = 0; face < 2; ++face) {
    const Material& m = k.material[static_cast<std::size_t>(face)];
    k.scene[static_cast<std::size_t>(face)] = model_ambient * glm::vec3(m.ambient) + glm::vec3(m.emission);
    for (int l = 0; l < k.light_count; ++l) {
      LightTerms& t = k.lights[static_cast<std::size_t>(l)];
      t.product[face][0] = glm::vec3(t.source->ambient) * glm::vec3(m.ambient);
      t.product[face][1] = glm::vec3(t.source->diffuse) * glm::vec3(m.diffuse);
      t.product[face][2] = glm::vec3(t.source->specular) * glm::vec3(m.specular);
    }
  }
}

class Lighter {
 public:
  // Batches with glMaterial calls in them change the products as they go: on a copy.
  Lighter(const Context& ctx, const LightingConstants& constants, const NormalTransform& normals,
          const VertexBatch& batch)
      : ctx_(ctx), batch_(batch), normals_(normals), k_(&constants) {
    bool shininess_changes = false;
    for (const MaterialChange& c : batch.material_changes)
      if (c.mask & (material_bit(kMaterialShininess, 0) | material_bit(kMaterialShininess, 1))) shininess_changes = true;
    shininess_zero_ = constants.shininess_zero && !shininess_changes;
    if (!batch.material_changes.empty()) k_ = &own_.emplace(constants);
  }

  void run(std::vector<ClipVertex>& out) {
    const std::size_t n = batch_.size();
    std::size_t next_change = 0;
    const auto& changes = batch_.material_changes;
    for (std::size_t begin = 0; begin < n;) {
      // Material changes take effect at their vertex: ranges between them share the
      // products and scene colours.
      while (next_change < changes.size() && changes[next_change].vertex <= begin) {
        set_material(own_->material, changes[next_change].mask & ~own_->tracked, changes[next_change].value);
        ++next_change;
        update_material_terms(ctx_, *own_);
      }
      std::size_t end = std::min(n, begin + kChunk);
      if (next_change < changes.size()) end = std::min<std::size_t>(end, changes[next_change].vertex);
      light_chunk(begin, end - begin, out);
      begin = end;
    }
  }

 private:
  bool tracked(int property, int face) const { return (k_->tracked & material_bit(property, face)) != 0; }

  // Lights vertices [first, first + count) into `out`. Each step is a loop over the
  // chunk with its per-light decisions hoisted, so that it vectorizes (see light_chunk
  // in the FMA clone); the operations and their order are those of Mesa's program.
  MGL_FMA_CLONES void light_chunk(std::size_t first, std::size_t count, std::vector<ClipVertex>& out) {
    Scratch& s = scratch();
    const LightingConstants& lc = *k_;
    const std::size_t m = count;
    const glm::vec4* const position = batch_.position.data() + first;
    // A constant normal or colour (state/vertex_batch.hpp) is computed for vertex 0 of the
    // chunk and copied to the others: the same floats.
    const VertexAttribute<glm::vec3>& normals = batch_.normal;
    const VertexAttribute<glm::vec4>& colors = batch_.color;
    const glm::vec3* const normal = normals.per_vertex() ? normals.values().data() + first : &normals.constant();
    const glm::vec4* const color = colors.per_vertex() ? colors.values().data() + first : &colors.constant();
    const std::size_t normal_count = normals.per_vertex() ? m : 1, color_count = colors.per_vertex() ? m : 1;
    const auto spread = [m](float* a, std::size_t computed) {
      if (computed < m) std::fill_n(a + 1, m - 1, a[0]);
    };

    // Eye-space normals and positions (tnl/eye_space.hpp), the loops apart so that each
    // vectorizes.
    {
      const NormalTransform& nt = normals_;
      for (std::size_t i = 0; i < normal_count; ++i) {
        const glm::vec3 e = nt.rows(normal[i]);
        s.nx[i] = e.x, s.ny[i] = e.y, s.nz[i] = e.z;
      }
      if (nt.normalize) {
        for (std::size_t i = 0; i < normal_count; ++i) {
          const float k = rsq((s.nz[i] * s.nz[i] + s.ny[i] * s.ny[i]) + s.nx[i] * s.nx[i]);
          s.nx[i] *= k, s.ny[i] *= k, s.nz[i] *= k;
        }
      } else if (nt.rescaled) {
        for (std::size_t i = 0; i < normal_count; ++i) s.nx[i] *= nt.rescale, s.ny[i] *= nt.rescale, s.nz[i] *= nt.rescale;
      }
      spread(s.nx, normal_count), spread(s.ny, normal_count), spread(s.nz, normal_count);
    }
    if (lc.need_eye_position) {
      const glm::mat4& mv = ctx_.transform.modelview.top();
      for (std::size_t i = 0; i < m; ++i) {
        const glm::vec4 e = eye_position(mv, position[i]);
        s.ex[i] = e.x, s.ey[i] = e.y, s.ez[i] = e.z;
      }
      if (lc.local_viewer)
        for (std::size_t i = 0; i < m; ++i) {
          const float k = rsq((s.ez[i] * s.ez[i] + s.ey[i] * s.ey[i]) + s.ex[i] * s.ex[i]);
          s.hx[i] = s.ex[i] * k, s.hy[i] = s.ey[i] * k, s.hz[i] = s.ez[i] * k;
        }
    }
    const bool tracks = lc.tracked != 0;
    if (tracks) {
      for (std::size_t i = 0; i < color_count; ++i) s.cr[i] = color[i].r, s.cg[i] = color[i].g, s.cb[i] = color[i].b;
      spread(s.cr, color_count), spread(s.cg, color_count), spread(s.cb, color_count);
    }

    // Scene colours and alpha.
    const int faces = lc.two_side ? 2 : 1;
    const glm::vec3 model_ambient(ctx_.lighting.model_ambient);
    for (int face = 0; face < faces; ++face) {
      float* const pr = s.acc[face][0];
      float* const pg = s.acc[face][1];
      float* const pb = s.acc[face][2];
      const Material& mat = lc.material[static_cast<std::size_t>(face)];
      const bool ta = tracked(kMaterialAmbient, face), te = tracked(kMaterialEmission, face);
      if (ta || te) {
        for (std::size_t i = 0; i < m; ++i) {
          const float ar = ta ? s.cr[i] : mat.ambient.r, ag = ta ? s.cg[i] : mat.ambient.g, ab = ta ? s.cb[i] : mat.ambient.b;
          const float er = te ? s.cr[i] : mat.emission.r, eg = te ? s.cg[i] : mat.emission.g,
                      eb = te ? s.cb[i] : mat.emission.b;
          pr[i] = model_ambient.r * ar + er, pg[i] = model_ambient.g * ag + eg, pb[i] = model_ambient.b * ab + eb;
        }
      } else {
        const glm::vec3& c = lc.scene[face];
        std::fill_n(pr, m, c.r), std::fill_n(pg, m, c.g), std::fill_n(pb, m, c.b);
      }
      for (int k = 3; k < 6; ++k) std::fill_n(s.acc[face][k], m, 0.0f);
      float* const alpha = s.acc[face][6];
      if (tracked(kMaterialDiffuse, face)) {
        for (std::size_t i = 0; i < color_count; ++i) alpha[i] = color[i].a;
        spread(alpha, color_count);
      } else
        std::fill_n(alpha, m, mat.diffuse.a);
    }

    for (int l = 0; l < lc.light_count; ++l) {
      const LightTerms& t = lc.lights[l];
      // VP (unit direction to the light) and the attenuation.
      bool has_att = false;
      if (t.positional) {
        const glm::vec3 lp = t.position, ac = t.attenuation;
        for (std::size_t i = 0; i < m; ++i) {
          float x = lp.x - s.ex[i], y = lp.y - s.ey[i], z = lp.z - s.ez[i];
          const float dist2 = (z * z + y * y) + x * x;
          const float rsq = 1.0f / std::sqrt(dist2);
          s.vx[i] = x * rsq, s.vy[i] = y * rsq, s.vz[i] = z * rsq;
          s.rsq[i] = rsq, s.dist2[i] = dist2;
        }
        if (t.attenuated) {
          // Mesa's DP3 of (c, l, q) with (rsq * d, d, d * d), d = RCP(rsq), as NIR's
          // algebraic pass rewrites it: frcp(frsq(a)) is fsqrt(a), and fsqrt(a) * fsqrt(a)
          // is a itself.
          for (std::size_t i = 0; i < m; ++i) {
            const float rsq = s.rsq[i], d = std::sqrt(s.dist2[i]);
            s.att[i] = 1.0f / ((ac.z * s.dist2[i] + ac.y * d) + ac.x * (rsq * d));
          }
          has_att = true;
        }
      } else {
        std::fill_n(s.vx, m, t.vp.x), std::fill_n(s.vy, m, t.vp.y), std::fill_n(s.vz, m, t.vp.z);
      }
      if (t.spot) {
        const glm::vec3 dir = t.spot_direction;
        const float cos_cutoff = t.cos_cutoff, exponent = t.spot_exponent;
        for (std::size_t i = 0; i < m; ++i) {
          const float sd = (-s.vz[i] * dir.z + -s.vy[i] * dir.y) + -s.vx[i] * dir.x;
          const float inside = cos_cutoff < sd ? 1.0f : 0.0f;
          s.spot[i] = inside * pow_approx(std::fabs(sd), exponent);
        }
        if (has_att)
          for (std::size_t i = 0; i < m; ++i) s.att[i] *= s.spot[i];
        else
          std::copy_n(s.spot, m, s.att);
        has_att = true;
      }
      if (!has_att) std::fill_n(s.att, m, 1.0f);
      for (std::size_t i = 0; i < m; ++i) s.nl[i] = (s.nz[i] * s.vz[i] + s.ny[i] * s.vy[i]) + s.nx[i] * s.vx[i];
      if (!shininess_zero_) {
        if (lc.local_viewer) {
          for (std::size_t i = 0; i < m; ++i) {
            const float x = s.vx[i] - s.hx[i], y = s.vy[i] - s.hy[i], z = s.vz[i] - s.hz[i];
            const float k = 1.0f / std::sqrt((z * z + y * y) + x * x);
            s.nh[i] = (s.nz[i] * (z * k) + s.ny[i] * (y * k)) + s.nx[i] * (x * k);
          }
        } else if (!t.positional) {
          const glm::vec3 h = t.half;
          for (std::size_t i = 0; i < m; ++i) s.nh[i] = (s.nz[i] * h.z + s.ny[i] * h.y) + s.nx[i] * h.x;
        } else {
          for (std::size_t i = 0; i < m; ++i) {
            const float x = s.vx[i], y = s.vy[i], z = s.vz[i] + 1.0f;
            const float k = 1.0f / std::sqrt((z * z + y * y) + x * x);
            s.nh[i] = (s.nz[i] * (z * k) + s.ny[i] * (y * k)) + s.nx[i] * (x * k);
          }
        }
      }
      for (int face = 0; face < faces; ++face) {
        const float sign = face ? -1.0f : 1.0f;
        const float shininess = std::fmax(std::fmin(lc.material[static_cast<std::size_t>(face)].shininess, 128.0f), -128.0f);
        const bool ta = tracked(kMaterialAmbient, face), td = tracked(kMaterialDiffuse, face),
                   ts = tracked(kMaterialSpecular, face);
        const glm::vec3 la(t.source->ambient), ld(t.source->diffuse), ls(t.source->specular);
        const glm::vec3 pa = t.product[face][0], pd = t.product[face][1], ps = t.product[face][2];
        // The LIT coefficients first (pow for every vertex, then the selection: no
        // branch in the loop).
        if (shininess_zero_)
          for (std::size_t i = 0; i < m; ++i) s.spec[i] = 0.0f < sign * s.nl[i] ? 1.0f : 0.0f;
        else
          for (std::size_t i = 0; i < m; ++i) {
            const float p = pow_approx(positive(sign * s.nh[i]), shininess);
            s.spec[i] = sign * s.nl[i] <= 0.0f ? 0.0f : p;
          }
        const float* const col[3] = {s.cr, s.cg, s.cb};
        for (int c = 0; c < 3; ++c) {
          const LightChannel ch{ta ? la[c] : 0.0f, td ? ld[c] : 0.0f, ts ? ls[c] : 0.0f,
                                ta ? 0.0f : pa[c], td ? 0.0f : pd[c], ts ? 0.0f : ps[c],
                                ta, td, ts};
          if (lc.separate)
            accumulate<true>(m, sign, s.nl, s.spec, s.att, col[c], ch, s.acc[face][c], s.acc[face][3 + c]);
          else
            accumulate<false>(m, sign, s.nl, s.spec, s.att, col[c], ch, s.acc[face][c], s.acc[face][3 + c]);
        }
      }
    }

    for (int face = 0; face < faces; ++face) {
      const int base = face ? kBackVaryingOffset : 0;
      const auto& a = s.acc[face];
      for (std::size_t i = 0; i < m; ++i) {
        auto& v = out[first + i].varying;
        v[base + kVaryingColorR] = clamp_unit(a[0][i]);
        v[base + kVaryingColorG] = clamp_unit(a[1][i]);
        v[base + kVaryingColorB] = clamp_unit(a[2][i]);
        v[base + kVaryingColorA] = clamp_unit(a[6][i]);
        v[base + kVaryingSecondaryR] = clamp_unit(a[3][i]);
        v[base + kVaryingSecondaryG] = clamp_unit(a[4][i]);
        v[base + kVaryingSecondaryB] = clamp_unit(a[5][i]);
      }
    }
  }

  const Context& ctx_;
  const VertexBatch& batch_;
  const NormalTransform& normals_;
  const LightingConstants* k_;
  std::optional<LightingConstants> own_;
  bool shininess_zero_ = true;
};

}  // namespace

void derive_lighting(const Context& ctx, const NormalTransform& normals, LightingConstants& k) {
  const LightingState& ls = ctx.lighting;
  const glm::mat4& mv = ctx.transform.modelview.top();
  k = LightingConstants{};
  k.material = ls.material;
  k.two_side = ls.two_side;
  k.separate = ls.color_control == GL_SEPARATE_SPECULAR_COLOR;
  k.local_viewer = ls.local_viewer;
  if (ctx.enabled[GL_COLOR_MATERIAL]) k.tracked = ls.color_material_mask;
  k.shininess_zero = k.material[0].shininess == 0.0f && (!k.two_side || k.material[1].shininess == 0.0f);
  for (int i = 0; i < kMaxLights; ++i) {
    if (!ctx.enabled[static_cast<GLenum>(GL_LIGHT0 + i)]) continue;
    const LightSource& src = ls.light[static_cast<std::size_t>(i)];
    LightTerms t;
    t.source = &src;
    t.positional = src.position.w != 0.0f;
    if (t.positional) {
      const float w_inv = 1.0f / src.position.w;
      t.position = glm::vec3(src.position.x * w_inv, src.position.y * w_inv, src.position.z * w_inv);
      k.need_eye_position = true;
      t.attenuated = src.constant_attenuation != 1.0f || src.linear_attenuation != 0.0f ||
                     src.quadratic_attenuation != 0.0f;
    } else if (normals.eye) {
      t.vp = normalize_cpu(glm::vec3(src.position));
      t.half = normalize_cpu(t.vp + glm::vec3(0.0f, 0.0f, 1.0f));
    } else {
      // Object space (tnl/eye_space.hpp): the direction by the inverse modelview
      // (TRANSFORM_POINT) and the eye's z axis by the modelview (TRANSFORM_NORMAL of
      // (0, 0, 1)), as light.c's compute_light_positions carries them.
      const glm::vec3 eye_z((0.0f * mv[0][0] + 0.0f * mv[0][1]) + 1.0f * mv[0][2],
                            (0.0f * mv[1][0] + 0.0f * mv[1][1]) + 1.0f * mv[1][2],
                            (0.0f * mv[2][0] + 0.0f * mv[2][1]) + 1.0f * mv[2][2]);
      t.vp = normalize_cpu(glm::vec3(eye_position(normals.inverse, src.position)));
      t.half = normalize_cpu(t.vp + eye_z);
    }
    if (src.spot_cutoff != 180.0f) {
      t.spot = true;
      // Mesa normalizes the eye-space spot direction twice.
      t.spot_direction = normalize_cpu(normalize_cpu(src.spot_direction));
      t.cos_cutoff = src.cos_cutoff;
      t.spot_exponent = src.spot_exponent;
    }
    t.attenuation = glm::vec3(src.constant_attenuation, src.linear_attenuation, src.quadratic_attenuation);
    k.lights[static_cast<std::size_t>(k.light_count++)] = t;
  }
  if (k.local_viewer) k.need_eye_position = true;
  update_material_terms(ctx, k);
}

float llvmpipe_pow(float x, float y) { return pow_approx(x, y); }

void light_vertices(const Context& ctx, const LightingConstants& constants, const NormalTransform& normals,
                    const VertexBatch& batch,
                    std::vector<ClipVertex>& out) {
  Lighter lighter(ctx, constants, normals, batch);
  lighter.run(out);
}

}  // namespace mgl::tnl
