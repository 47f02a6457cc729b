// Lighting as Mesa 22.3 computes it for llvmpipe. Mesa turns the fixed-function state
// into a vertex program (main/ffvertex_prog.c), translates it to NIR and compiles it
// with gallivm; agreement to the last bit of a colour needs the same formulas in the
// same order with the same roundings:
//
// - Per-batch constants are computed on the CPU in float, as Mesa's state code does:
//   light x material products, the scene colour a_cm * a_cs + e_cm, normalized
//   directions (x * (1 / sqrtf(x . x))), the infinite-viewer half vector.
// - Per vertex: normals by the rows of the inverse transpose of the modelview;
//   GL_NORMALIZE and every normalization as x * rsq(x . x) with rsq = 1 / sqrt (gallivm
//   divides; it does not use rsqrtps); GL_RESCALE_NORMAL by 1 / |third row of the
//   inverse|, only when the modelview does not preserve lengths.
// - Positional lights: VP = P - V, distance attenuation 1 / (c + l d + q d^2) with
//   d = 1 / rsq(VP . VP) and the constant term multiplied by d * rsq (Mesa's DP3 trick);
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
#include "util/clamp.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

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
template <std::size_t N>
float polynomial(float x, const float (&c)[N]) {
  const float x2 = x * x;
  float even = 0.0f, odd = 0.0f;
  bool have_even = false, have_odd = false;
  for (std::size_t i = N; i-- > 0;) {
    if (i % 2 == 0) {
      even = have_even ? std::fma(x2, even, c[i]) : c[i];
      have_even = true;
    } else {
      odd = have_odd ? std::fma(x2, odd, c[i]) : c[i];
      have_odd = true;
    }
  }
  return have_odd ? std::fma(odd, x, even) : even;
}

// lp_build_log2_safe.
float log2_safe(float x) {
  if (std::isnan(x) || x < 0.0f) return std::numeric_limits<float>::quiet_NaN();
  if (x == 0.0f) return -std::numeric_limits<float>::infinity();
  if (x == std::numeric_limits<float>::infinity()) return x;
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  const float logexp = static_cast<float>(static_cast<int>((bits & 0x7F800000u) >> 23) - 127);
  const float mant = std::bit_cast<float>((bits & 0x007FFFFFu) | 0x3F800000u);
  const float y = (mant - 1.0f) / (mant + 1.0f);
  const float z = y * y;
  return std::fma(y, polynomial(z, kLog2Poly), logexp);
}

// lp_build_exp2.
float exp2_approx(float x) {
  if (std::isnan(x)) return x;
  x = std::fmin(128.0f, x);
  x = std::fmax(-126.99999f, x);
  const float ipart = std::floor(x);
  const float fpart = x - ipart;
  const auto e = static_cast<std::uint32_t>(static_cast<int>(ipart) + 127) << 23;
  return std::bit_cast<float>(e) * polynomial(fpart, kExp2Poly);
}

float dot3(const glm::vec3& a, const glm::vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// x * (1 / sqrt(x . x)): NORMALIZE_3FV on the CPU and RSQ + MUL in the program agree.
glm::vec3 normalize_rsq(const glm::vec3& v) { return v * (1.0f / std::sqrt(dot3(v, v))); }

// NORMALIZE_3FV leaves a zero vector alone.
glm::vec3 normalize_cpu(const glm::vec3& v) {
  const float len2 = dot3(v, v);
  return len2 != 0.0f ? v * (1.0f / std::sqrt(len2)) : v;
}

// Whether a matrix only rotates and translates (Mesa's "length preserving" matrices,
// for which it neither rescales normals nor needs eye-space lighting).
bool length_preserving(const glm::mat4& m) {
  constexpr float kEps = 1e-6f;
  if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      const float d = dot3(glm::vec3(m[i]), glm::vec3(m[j])) - (i == j ? 1.0f : 0.0f);
      if (!(std::fabs(d) < kEps)) return false;
    }
  return true;
}

// What a light contributes that does not depend on the vertex.
struct LightTerms {
  bool positional = false;
  bool spot = false;
  bool attenuated = false;  // distance attenuation (positional lights only)
  glm::vec3 position{0.0f};  // positional: eye position divided by w
  glm::vec3 vp{0.0f};        // directional: unit direction to the light
  glm::vec3 half{0.0f};      // directional with an infinite viewer: unit half vector
  glm::vec3 spot_direction{0.0f};
  float cos_cutoff = 0.0f, spot_exponent = 0.0f;
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};
  const LightSource* source = nullptr;
  // Products with the material, per face: ambient, diffuse, specular.
  std::array<std::array<glm::vec3, 3>, 2> product{};
};

// The colours of one face being accumulated.
struct FaceColor {
  glm::vec3 primary, secondary;
  float alpha;
};

class Lighter {
 public:
  Lighter(const Context& ctx, const VertexBatch& batch) : ctx_(ctx), batch_(batch) {
    const LightingState& ls = ctx.lighting;
    const glm::mat4& mv = ctx.transform.modelview.top();
    material_ = ls.material;
    two_side_ = ls.two_side;
    separate_ = ls.color_control == GL_SEPARATE_SPECULAR_COLOR;
    local_viewer_ = ls.local_viewer;
    if (ctx.enabled[GL_COLOR_MATERIAL]) tracked_ = ls.color_material_mask;
    normalize_ = ctx.enabled[GL_NORMALIZE];
    inverse_ = glm::inverse(mv);
    if (!normalize_ && ctx.enabled[GL_RESCALE_NORMAL] && !length_preserving(mv)) {
      float f = inverse_[0][2] * inverse_[0][2] + inverse_[1][2] * inverse_[1][2] + inverse_[2][2] * inverse_[2][2];
      if (f < 1e-12f) f = 1.0f;
      rescale_ = 1.0f / std::sqrt(f);
      rescaled_ = true;
    }
    bool shininess_changes = false;
    for (const MaterialChange& c : batch.material_changes)
      if (c.mask & (material_bit(kMaterialShininess, 0) | material_bit(kMaterialShininess, 1))) shininess_changes = true;
    shininess_zero_ = !shininess_changes && material_[0].shininess == 0.0f &&
                      (!two_side_ || material_[1].shininess == 0.0f);

    for (int i = 0; i < kMaxLights; ++i) {
      if (!ctx.enabled[static_cast<GLenum>(GL_LIGHT0 + i)]) continue;
      const LightSource& src = ls.light[static_cast<std::size_t>(i)];
      LightTerms t;
      t.source = &src;
      t.positional = src.position.w != 0.0f;
      if (t.positional) {
        const float w_inv = 1.0f / src.position.w;
        t.position = glm::vec3(src.position.x * w_inv, src.position.y * w_inv, src.position.z * w_inv);
        need_eye_position_ = true;
        t.attenuated = src.constant_attenuation != 1.0f || src.linear_attenuation != 0.0f ||
                       src.quadratic_attenuation != 0.0f;
      } else {
        t.vp = normalize_cpu(glm::vec3(src.position));
        t.half = normalize_cpu(t.vp + glm::vec3(0.0f, 0.0f, 1.0f));
      }
      if (src.spot_cutoff != 180.0f) {
        t.spot = true;
        // Mesa normalizes the eye-space spot direction twice.
        t.spot_direction = normalize_cpu(normalize_cpu(src.spot_direction));
        t.cos_cutoff = src.cos_cutoff;
        t.spot_exponent = src.spot_exponent;
      }
      t.attenuation = glm::vec3(src.constant_attenuation, src.linear_attenuation, src.quadratic_attenuation);
      lights_[light_count_++] = t;
    }
    if (local_viewer_) need_eye_position_ = true;
    update_material_terms();
  }

  void run(std::vector<ClipVertex>& out) {
    const glm::mat4& mv = ctx_.transform.modelview.top();
    const std::size_t n = batch_.size();
    std::size_t next_change = 0;
    const auto& changes = batch_.material_changes;
    const glm::vec3 row0(inverse_[0]), row1(inverse_[1]), row2(inverse_[2]);
    for (std::size_t i = 0; i < n; ++i) {
      if (next_change < changes.size() && changes[next_change].vertex <= i) {
        while (next_change < changes.size() && changes[next_change].vertex <= i) {
          set_material(material_, changes[next_change].mask & ~tracked_, changes[next_change].value);
          ++next_change;
        }
        update_material_terms();
      }
      const glm::vec3& on = batch_.normal[i];
      glm::vec3 normal(dot3(on, row0), dot3(on, row1), dot3(on, row2));
      if (normalize_)
        normal = normalize_rsq(normal);
      else if (rescaled_)
        normal *= rescale_;
      glm::vec3 eye(0.0f);
      if (need_eye_position_) eye = glm::vec3(mv * batch_.position[i]);
      light_vertex(normal, eye, batch_.color[i], out[i]);
    }
  }

 private:
  // Products and scene colours for the material as it stands (Mesa's STATE_LIGHTPROD
  // and STATE_LIGHTMODEL_SCENECOLOR), for the properties colour material does not track.
  void update_material_terms() {
    const glm::vec3 model_ambient(ctx_.lighting.model_ambient);
    for (int face = 0; face < 2; ++face) {
      const Material& m = material_[static_cast<std::size_t>(face)];
      scene_[face] = model_ambient * glm::vec3(m.ambient) + glm::vec3(m.emission);
      for (int l = 0; l < light_count_; ++l) {
        LightTerms& t = lights_[l];
        t.product[face][0] = glm::vec3(t.source->ambient) * glm::vec3(m.ambient);
        t.product[face][1] = glm::vec3(t.source->diffuse) * glm::vec3(m.diffuse);
        t.product[face][2] = glm::vec3(t.source->specular) * glm::vec3(m.specular);
      }
    }
  }

  bool tracked(int property, int face) const { return (tracked_ & material_bit(property, face)) != 0; }

  void light_vertex(const glm::vec3& normal, const glm::vec3& eye, const glm::vec4& color, ClipVertex& out) const {
    const glm::vec3 rgb(color);
    const int faces = two_side_ ? 2 : 1;
    FaceColor fc[2];
    for (int face = 0; face < faces; ++face) {
      const Material& m = material_[static_cast<std::size_t>(face)];
      glm::vec3 scene = scene_[face];
      if (tracked(kMaterialAmbient, face) || tracked(kMaterialEmission, face)) {
        const glm::vec3 ambient = tracked(kMaterialAmbient, face) ? rgb : glm::vec3(m.ambient);
        const glm::vec3 emission = tracked(kMaterialEmission, face) ? rgb : glm::vec3(m.emission);
        scene = glm::vec3(ctx_.lighting.model_ambient) * ambient + emission;
      }
      fc[face].primary = scene;
      fc[face].secondary = glm::vec3(0.0f);
      fc[face].alpha = tracked(kMaterialDiffuse, face) ? color.a : m.diffuse.a;
    }
    glm::vec3 eye_hat(0.0f);
    if (local_viewer_) eye_hat = normalize_rsq(eye);

    for (int l = 0; l < light_count_; ++l) {
      const LightTerms& t = lights_[l];
      glm::vec3 vp = t.vp;
      float att = 1.0f;
      bool has_att = false;
      if (t.positional) {
        vp = t.position - eye;
        const float rsq = 1.0f / std::sqrt(dot3(vp, vp));
        vp *= rsq;
        if (t.attenuated) {
          const float d = 1.0f / rsq;
          const glm::vec3 dist(rsq * d, d, d * d);
          att = 1.0f / dot3(t.attenuation, dist);
          has_att = true;
        }
      }
      if (t.spot) {
        const float s = dot3(-vp, t.spot_direction);
        const float inside = t.cos_cutoff < s ? 1.0f : 0.0f;
        const float spot = inside * llvmpipe_pow(std::fabs(s), t.spot_exponent);
        att = has_att ? att * spot : spot;
        has_att = true;
      }
      const float nl = dot3(normal, vp);
      float nh = 0.0f;
      if (!shininess_zero_) {
        glm::vec3 half;
        if (local_viewer_)
          half = normalize_rsq(vp - eye_hat);
        else if (!t.positional)
          half = t.half;
        else
          half = normalize_rsq(vp + glm::vec3(0.0f, 0.0f, 1.0f));
        nh = dot3(normal, half);
      }
      for (int face = 0; face < faces; ++face) {
        const float sign_nl = face ? -nl : nl, sign_nh = face ? -nh : nh;
        float diffuse, specular;
        if (shininess_zero_) {
          diffuse = std::fmax(sign_nl, 0.0f);
          specular = 0.0f < sign_nl ? 1.0f : 0.0f;
        } else {
          const float shininess = std::fmax(std::fmin(material_[static_cast<std::size_t>(face)].shininess, 128.0f), -128.0f);
          diffuse = std::fmax(sign_nl, 0.0f);
          specular = sign_nl <= 0.0f ? 0.0f : llvmpipe_pow(std::fmax(sign_nh, 0.0f), shininess);
        }
        const glm::vec3 ambient_p = tracked(kMaterialAmbient, face) ? glm::vec3(t.source->ambient) * rgb : t.product[face][0];
        const glm::vec3 diffuse_p = tracked(kMaterialDiffuse, face) ? glm::vec3(t.source->diffuse) * rgb : t.product[face][1];
        const glm::vec3 specular_p =
            tracked(kMaterialSpecular, face) ? glm::vec3(t.source->specular) * rgb : t.product[face][2];
        FaceColor& c = fc[face];
        if (has_att) {
          diffuse *= att;
          specular *= att;
          c.primary = att * ambient_p + c.primary;
        } else {
          c.primary = ambient_p + c.primary;
        }
        c.primary = diffuse * diffuse_p + c.primary;
        if (separate_)
          c.secondary = specular * specular_p + c.secondary;
        else
          c.primary = specular * specular_p + c.primary;
      }
    }
    for (int face = 0; face < faces; ++face) {
      const int base = face ? kBackVaryingOffset : 0;
      const FaceColor& c = fc[face];
      out.varying[base + kVaryingColorR] = clamp_unit(c.primary.r);
      out.varying[base + kVaryingColorG] = clamp_unit(c.primary.g);
      out.varying[base + kVaryingColorB] = clamp_unit(c.primary.b);
      out.varying[base + kVaryingColorA] = clamp_unit(c.alpha);
      out.varying[base + kVaryingSecondaryR] = clamp_unit(c.secondary.r);
      out.varying[base + kVaryingSecondaryG] = clamp_unit(c.secondary.g);
      out.varying[base + kVaryingSecondaryB] = clamp_unit(c.secondary.b);
    }
  }

  const Context& ctx_;
  const VertexBatch& batch_;
  std::array<Material, 2> material_;
  unsigned tracked_ = 0;
  bool two_side_ = false, separate_ = false, local_viewer_ = false, normalize_ = false;
  bool rescaled_ = false, shininess_zero_ = true, need_eye_position_ = false;
  float rescale_ = 1.0f;
  glm::mat4 inverse_{1.0f};
  std::array<glm::vec3, 2> scene_{};
  std::array<LightTerms, kMaxLights> lights_{};
  int light_count_ = 0;
};

}  // namespace

float llvmpipe_pow(float x, float y) {
  if (x == 0.0f) return 0.0f;
  return exp2_approx(log2_safe(x) * y);
}

void light_vertices(const Context& ctx, const VertexBatch& batch, std::vector<ClipVertex>& out) {
  Lighter lighter(ctx, batch);
  lighter.run(out);
}

}  // namespace mgl::tnl
