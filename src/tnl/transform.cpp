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

// Texture coordinate generation (§ 2.11.4) as ffvertex_prog.c builds it, from the eye
// position and normal of tnl/eye_space.hpp; the sphere map by build_sphere_texgen's
// steps.
void generate(const TextureUnit& unit, const NormalTransform& normals, const glm::mat4& modelview, bool object_only,
              const glm::vec4& p, const glm::vec3& object_normal, glm::vec4& t) {
  if (object_only) {
    // Object-linear planes read the object position alone: the eye position, normal and
    // reflection below (two square roots and divisions a vertex) are not needed.
    for (int c = 0; c < 4; ++c)
      if (unit.gen_enabled[std::size_t(c)]) t[c] = dot4_last_first(p, unit.gen[std::size_t(c)].object_plane);
    return;
  }
  const glm::vec4 eye = eye_position(modelview, p);
  const glm::vec3 n = normals(object_normal);
  // The unit vector to the vertex and the reflection of it about the normal.
  const glm::vec3 e(eye);
  const glm::vec3 u = e * rsq(dot3_last_first(e, e));
  float d = dot3_last_first(n, u);
  d = d + d;
  const glm::vec3 r = -d * n + u;
  for (int c = 0; c < 4; ++c) {
    if (!unit.gen_enabled[std::size_t(c)]) continue;
    const TexGenCoord& g = unit.gen[std::size_t(c)];
    switch (g.mode) {
      case GL_OBJECT_LINEAR: t[c] = dot4_last_first(p, g.object_plane); break;
      case GL_EYE_LINEAR: t[c] = dot4_last_first(eye, g.eye_plane); break;
      case GL_SPHERE_MAP: {
        if (c > 1) break;
        // r + (0, 0, 1), with r.z's sum reassociated as NIR's optimizer does with a
        // constant (a + b) + 1 -> (a + 1) + b: (-d n.z + 1) + u.z. Measured through
        // GL_FEEDBACK: this gives llvmpipe's s and t at all 1,296 vertices of the
        // texture_texgen sphere, r.z + 1 at 1,119.
        const glm::vec3 v(r.x, r.y, (-d * n.z + 1.0f) + u.z);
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

// Texture coordinates (§ 2.10.2, § 2.11.4) and the fog coordinate (§ 3.10) of the
// vertices, by the stages validation derived (derive_texcoords_and_fog).
void texcoords_and_fog(const Context& ctx, const VertexConstants& k, const VertexBatch& batch,
                       std::vector<ClipVertex>& out) {
  const std::size_t n = batch.size();
  const glm::mat4& modelview = ctx.transform.modelview.top();
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TexCoordStage& stage = k.texcoord[static_cast<std::size_t>(u)];
    const VertexAttribute<glm::vec4>& tc = batch.texcoord[static_cast<std::size_t>(u)];
    const std::size_t first = static_cast<std::size_t>(kVaryingTexCoord0 + 4 * u);
    if (!stage.enabled) {
      // Feedback reports unit 0's coordinates whatever the unit's state: Mesa's
      // fixed-function program then passes them through, without texgen or matrix.
      if (u == 0 && ctx.render_mode.mode == GL_FEEDBACK) {
        for (std::size_t i = 0; i < n; ++i) {
          float* v = &out[i].varying[first];
          v[0] = tc[i].x, v[1] = tc[i].y, v[2] = tc[i].z, v[3] = tc[i].w;
        }
      }
      continue;
    }
    const glm::mat4& m = stage.matrix;
    for (std::size_t i = 0; i < n; ++i) {
      glm::vec4 t = tc[i];
      if (stage.texgen)
        generate(*stage.texgen, k.normals, modelview, stage.object_only, batch.position[i], batch.normal[i], t);
      // The column chain ((s c0 + t c1) + r c2) + q c3, every operation rounded.
      if (!stage.identity) t = ((m[0] * t.x + m[1] * t.y) + m[2] * t.z) + m[3] * t.w;
      float* v = &out[i].varying[first];
      v[0] = t.x, v[1] = t.y, v[2] = t.z, v[3] = t.w;
    }
  }
  switch (k.fog) {
    case FogSource::none: return;
    case FogSource::coordinate:
      // Mesa uses the coordinate's absolute value (ffvertex_prog.c build_fog).
      for (std::size_t i = 0; i < n; ++i) out[i].varying[kVaryingFogCoord] = std::fabs(batch.fog_coord[i]);
      return;
    case FogSource::eye_columns:
      for (std::size_t i = 0; i < n; ++i)
        out[i].varying[kVaryingFogCoord] = std::fabs(eye_position(modelview, batch.position[i]).z);
      return;
    case FogSource::eye_row: {
      // get_eye_position_z: DP4 of the position with the modelview's third row.
      const glm::vec4 row(modelview[0][2], modelview[1][2], modelview[2][2], modelview[3][2]);
      for (std::size_t i = 0; i < n; ++i)
        out[i].varying[kVaryingFogCoord] = std::fabs(dot4_last_first(batch.position[i], row));
      return;
    }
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
  // A constant colour is read at index 0 for every vertex (state/vertex_batch.hpp); the loop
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
  if (lit) light_vertices(ctx, constants.lighting, constants.normals, batch, out);
  texcoords_and_fog(ctx, constants, batch, out);
}

void derive_texcoords_and_fog(const Context& ctx, VertexConstants& k) {
  bool normals = ctx.enabled[GL_LIGHTING];
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnit& unit = ctx.texture.units[static_cast<std::size_t>(u)];
    TexCoordStage& stage = k.texcoord[static_cast<std::size_t>(u)];
    stage = TexCoordStage{};
    if (!unit.enabled_target()) continue;
    stage.enabled = true;
    if (unit.gen_enabled[0] || unit.gen_enabled[1] || unit.gen_enabled[2] || unit.gen_enabled[3]) {
      stage.texgen = &unit;
      for (int c = 0; c < 4; ++c)
        if (unit.gen_enabled[std::size_t(c)] && unit.gen[std::size_t(c)].mode != GL_OBJECT_LINEAR)
          stage.object_only = false;
      normals = normals || !stage.object_only;
    }
    const MatrixStack& stack = ctx.transform.texture[static_cast<std::size_t>(u)];
    unsigned flags = stack.top_flags();
    analyse(stack.top(), flags);
    // Mesa passes the coordinates through unless the matrix's type is not the identity.
    stage.identity = (flags & matrix_flag::kGeometry) == 0;
    stage.matrix = stack.top();
  }
  if (normals) {
    const MatrixStack& mv = ctx.transform.modelview;
    k.normals = NormalTransform(needs_eye_coordinates(ctx), mv.top(), mv.top_flags(), ctx.enabled[GL_NORMALIZE],
                                ctx.enabled[GL_RESCALE_NORMAL]);
  }
  k.fog = FogSource::none;
  if (!ctx.enabled[GL_FOG]) return;
  if (ctx.fog.coord_src == GL_FOG_COORD) {
    k.fog = FogSource::coordinate;
    return;
  }
  // |Ze|: the z of the eye position when lighting computed it (positional lights, a local
  // viewer: build_fog comes after build_lighting), else the third row's dot product.
  bool eye_from_lighting = false;
  if (ctx.enabled[GL_LIGHTING]) {
    eye_from_lighting = ctx.lighting.local_viewer;
    for (int l = 0; l < kMaxLights; ++l)
      if (ctx.enabled[static_cast<GLenum>(GL_LIGHT0 + l)] &&
          ctx.lighting.light[static_cast<std::size_t>(l)].position.w != 0.0f)
        eye_from_lighting = true;
  }
  k.fog = eye_from_lighting ? FogSource::eye_columns : FogSource::eye_row;
}

}  // namespace mgl::tnl
