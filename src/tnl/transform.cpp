#include "tnl/transform.hpp"

#include "state/context.hpp"
#include "state/matrix_inverse.hpp"
#include "tnl/lighting.hpp"
#include "util/clamp.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#if defined(__SSE__)
#include <immintrin.h>
#endif

namespace mgl::tnl {

namespace {

// dot products as NIR lowers them for llvmpipe: products summed from the last component.
float dot3_last_first(const glm::vec3& a, const glm::vec3& b) { return (a.z * b.z + a.y * b.y) + a.x * b.x; }
float dot4_last_first(const glm::vec4& a, const glm::vec4& b) {
  return ((a.w * b.w + a.z * b.z) + a.y * b.y) + a.x * b.x;
}
// 1/sqrt(x), llvmpipe's rsq (a square root, then a true division).
float rsq(float x) { return 1.0f / std::sqrt(std::fabs(x)); }

// Texture coordinate generation (§ 2.11.4) as ffvertex_prog.c builds it: the eye
// position by the modelview's columns in turn, the normal by Mesa's inverse, normalized
// or rescaled as lighting does, the sphere map by build_sphere_texgen's steps.
class TexGen {
 public:
  TexGen() = default;
  TexGen(const Context& ctx, const TextureUnit& unit) : unit_(&unit) {
    const MatrixStack& mv = ctx.transform.modelview;
    modelview_ = mv.top();
    unsigned flags = mv.top_flags();
    inverse_ = gl_inverse(modelview_, flags);
    normalize_ = ctx.enabled[GL_NORMALIZE];
    if (!normalize_ && ctx.enabled[GL_RESCALE_NORMAL]) {
      float f = inverse_[0][2] * inverse_[0][2] + inverse_[1][2] * inverse_[1][2] + inverse_[2][2] * inverse_[2][2];
      if (f < 1e-12f) f = 1.0f;
      rescale_ = 1.0f / std::sqrt(f);
    }
    for (int c = 0; c < 4; ++c)
      if (unit.gen_enabled[std::size_t(c)] && unit.gen[std::size_t(c)].mode != GL_OBJECT_LINEAR) object_only_ = false;
  }

  void apply(const glm::vec4& p, const glm::vec3& object_normal, glm::vec4& t) const {
    if (object_only_) {
      // Object-linear planes read the object position alone: the eye position, normal and
      // reflection below (two square roots and divisions a vertex) are not needed.
      for (int c = 0; c < 4; ++c)
        if (unit_->gen_enabled[std::size_t(c)]) t[c] = dot4_last_first(p, unit_->gen[std::size_t(c)].object_plane);
      return;
    }
    const glm::mat4& m = modelview_;
    const glm::vec4 eye = ((m[0] * p.x + m[1] * p.y) + m[2] * p.z) + m[3] * p.w;
    glm::vec3 n(dot3_last_first(object_normal, glm::vec3(inverse_[0])),
                dot3_last_first(object_normal, glm::vec3(inverse_[1])),
                dot3_last_first(object_normal, glm::vec3(inverse_[2])));
    if (normalize_) n = n * rsq(dot3_last_first(n, n));
    else if (rescale_ != 1.0f) n = n * rescale_;
    // The unit vector to the vertex and the reflection of it about the normal.
    const glm::vec3 e(eye);
    const glm::vec3 u = e * rsq(dot3_last_first(e, e));
    float d = dot3_last_first(n, u);
    d = d + d;
    const glm::vec3 r = -d * n + u;
    for (int c = 0; c < 4; ++c) {
      if (!unit_->gen_enabled[std::size_t(c)]) continue;
      const TexGenCoord& g = unit_->gen[std::size_t(c)];
      switch (g.mode) {
        case GL_OBJECT_LINEAR: t[c] = dot4_last_first(p, g.object_plane); break;
        case GL_EYE_LINEAR: t[c] = dot4_last_first(eye, g.eye_plane); break;
        case GL_SPHERE_MAP: {
          if (c > 1) break;
          const glm::vec3 v = r + glm::vec3(0.0f, 0.0f, 1.0f);
          const float inv_m = rsq(dot3_last_first(v, v)) * 0.5f;
          t[c] = r[c] * inv_m + 0.5f;
          break;
        }
        case GL_REFLECTION_MAP: if (c < 3) t[c] = r[c]; break;
        case GL_NORMAL_MAP: if (c < 3) t[c] = n[c]; break;
        default: break;
      }
    }
  }

 private:
  const TextureUnit* unit_ = nullptr;
  glm::mat4 modelview_{1.0f}, inverse_{1.0f};
  bool normalize_ = false;
  float rescale_ = 1.0f;
  bool object_only_ = true;  // every generated coordinate is OBJECT_LINEAR
};

// Texture coordinates (§ 2.10.2, § 2.11.4) and the fog coordinate (§ 3.10) of the
// vertices, as Mesa's fixed-function vertex program computes them (ffvertex_prog.c
// build_texture_transform, build_fog), for the units with a texture enabled and for fog.
void texcoords_and_fog(const Context& ctx, const VertexBatch& batch, std::vector<ClipVertex>& out) {
  const std::size_t n = batch.size();
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnit& unit = ctx.texture.units[static_cast<std::size_t>(u)];
    if (!unit.enabled_target()) {
      // Feedback reports unit 0's coordinates whatever the unit's state: Mesa's
      // fixed-function program then passes them through, without texgen or matrix.
      if (u == 0 && ctx.render_mode.mode == GL_FEEDBACK) {
        const VertexAttribute<glm::vec4>& tc = batch.texcoords(0);
        for (std::size_t i = 0; i < n; ++i) {
          float* v = &out[i].varying[kVaryingTexCoord0];
          v[0] = tc[i].x, v[1] = tc[i].y, v[2] = tc[i].z, v[3] = tc[i].w;
        }
      }
      continue;
    }
    const VertexAttribute<glm::vec4>& tc = batch.texcoords(u);
    const MatrixStack& stack = ctx.transform.texture[static_cast<std::size_t>(u)];
    unsigned flags = stack.top_flags();
    analyse(stack.top(), flags);
    // Mesa passes the coordinates through unless the matrix's type is not the identity.
    const bool identity = (flags & matrix_flag::kGeometry) == 0;
    const glm::mat4& m = stack.top();
    const std::size_t k = static_cast<std::size_t>(kVaryingTexCoord0 + 4 * u);
    const bool generated = unit.gen_enabled[0] || unit.gen_enabled[1] || unit.gen_enabled[2] || unit.gen_enabled[3];
    const TexGen gen = generated ? TexGen(ctx, unit) : TexGen();
    for (std::size_t i = 0; i < n; ++i) {
      glm::vec4 t = tc[i];
      if (generated) gen.apply(batch.position[i], batch.normal[i], t);
      // The column chain ((s c0 + t c1) + r c2) + q c3, every operation rounded.
      if (!identity) t = ((m[0] * t.x + m[1] * t.y) + m[2] * t.z) + m[3] * t.w;
      float* v = &out[i].varying[k];
      v[0] = t.x, v[1] = t.y, v[2] = t.z, v[3] = t.w;
    }
  }
  if (!ctx.enabled[GL_FOG]) return;
  if (ctx.fog.coord_src == GL_FOG_COORD) {
    // Mesa uses the coordinate's absolute value (ffvertex_prog.c build_fog).
    for (std::size_t i = 0; i < n; ++i) out[i].varying[kVaryingFogCoord] = std::fabs(batch.fog_coord[i]);
    return;
  }
  // |Ze|: when lighting computed the eye position, its z (the column chain); otherwise
  // a dot product with the modelview's third row, summed from w down.
  const glm::mat4& mv = ctx.transform.modelview.top();
  bool eye_from_lighting = false;
  if (ctx.enabled[GL_LIGHTING]) {
    eye_from_lighting = ctx.lighting.local_viewer;
    for (int l = 0; l < kMaxLights; ++l)
      if (ctx.enabled[static_cast<GLenum>(GL_LIGHT0 + l)] &&
          ctx.lighting.light[static_cast<std::size_t>(l)].position.w != 0.0f)
        eye_from_lighting = true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec4& p = batch.position[i];
    const float ze = eye_from_lighting ? ((p.x * mv[0][2] + p.y * mv[1][2]) + p.z * mv[2][2]) + p.w * mv[3][2]
                                       : ((p.w * mv[3][2] + p.z * mv[2][2]) + p.y * mv[1][2]) + p.x * mv[0][2];
    out[i].varying[kVaryingFogCoord] = std::fabs(ze);
  }
}

}  // namespace

void transform(const Context& ctx, const VertexConstants& constants, const VertexBatch& batch,
               std::vector<ClipVertex>& out) {
  // Mesa's fixed-function vertex program multiplies by one combined matrix, computed
  // in float; doing the same keeps clip coordinates rounded as its are.
  const glm::mat4& modelview = ctx.transform.modelview.top();
  const glm::mat4& mvp = constants.mvp;
  const ClipPlanes& planes = constants.planes;
  const std::size_t n = batch.size();
  out.resize(n);

  // Attenuated point sizes need eye coordinates (§ 3.3); user clip planes are measured
  // in clip coordinates (`planes`).
  const PointState& pt = ctx.point;
  const bool attenuated = pt.distance_attenuation != glm::vec3(1.0f, 0.0f, 0.0f);
  const float fixed_size = std::clamp(pt.size, pt.size_min, pt.size_max);
  const bool lit = ctx.enabled[GL_LIGHTING];
  // A constant colour is read at index 0 for every vertex (vertex/batch.hpp); the loop
  // is compiled for each combination so that neither case pays for the other.
  const glm::vec4* const color = batch.color.base();
  const glm::vec4* const secondary = batch.secondary_color.base();
  const auto vertices = [&](auto color_varies, auto secondary_varies) {
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec4& p = batch.position[i];
      ClipVertex& v = out[i];
      v.position = mvp[0] * p.x + mvp[1] * p.y + mvp[2] * p.z + mvp[3] * p.w;
      if (!lit) {
        // § 2.14.8: vertex colours are clamped to [0, 1] before they are interpolated
        // (NaN becomes 0).
        const glm::vec4& c = color[color_varies ? i : 0];
        const glm::vec4& s = secondary[secondary_varies ? i : 0];
#if defined(__SSE__)
        // clamp_unit four lanes at a time: maxps returns its second operand (0) for NaN
        // and for -0 against +0, as clamp_unit does; the compiler branches per component.
        const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
        const __m128 pc = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(&c.r), zero), one);
        const __m128 ps = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(&s.r), zero), one);
        _mm_storeu_ps(&v.varying[kVaryingColorR], pc);
        _mm_storel_pi(reinterpret_cast<__m64*>(&v.varying[kVaryingSecondaryR]), ps);
        _mm_store_ss(&v.varying[kVaryingSecondaryB], _mm_movehl_ps(ps, ps));
#else
        v.varying[kVaryingColorR] = clamp_unit(c.r);
        v.varying[kVaryingColorG] = clamp_unit(c.g);
        v.varying[kVaryingColorB] = clamp_unit(c.b);
        v.varying[kVaryingColorA] = clamp_unit(c.a);
        v.varying[kVaryingSecondaryR] = clamp_unit(s.r);
        v.varying[kVaryingSecondaryG] = clamp_unit(s.g);
        v.varying[kVaryingSecondaryB] = clamp_unit(s.b);
#endif
      }
      v.point_size = fixed_size;
      if (attenuated) [[unlikely]] {
        const glm::vec4 eye = modelview * p;
        const float d = glm::length(glm::vec3(eye));
        const glm::vec3& a = pt.distance_attenuation;
        const float size = pt.size * std::sqrt(1.0f / (a.x + a.y * d + a.z * d * d));
        v.point_size = std::isfinite(size) ? std::clamp(size, pt.size_min, pt.size_max) : fixed_size;
      }
      v.clip_mask = clip_mask(v, planes);
    }
  };
  const bool color_varies = !lit && batch.color.per_vertex(), secondary_varies = !lit && batch.secondary_color.per_vertex();
  if (color_varies && secondary_varies)
    vertices(std::true_type{}, std::true_type{});
  else if (color_varies)
    vertices(std::true_type{}, std::false_type{});
  else if (secondary_varies)
    vertices(std::false_type{}, std::true_type{});
  else
    vertices(std::false_type{}, std::false_type{});
  if (lit) light_vertices(ctx, constants.lighting, batch, out);
  texcoords_and_fog(ctx, batch, out);
}

}  // namespace mgl::tnl
