#include "tnl/transform.hpp"

#include "state/context.hpp"
#include "tnl/lighting.hpp"
#include "util/clamp.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#if defined(__SSE__)
#include <immintrin.h>
#endif

namespace mgl::tnl {

void transform(const Context& ctx, const VertexBatch& batch, const ClipPlanes& planes, std::vector<ClipVertex>& out) {
  // Mesa's fixed-function vertex program multiplies by one combined matrix, computed
  // in float; doing the same keeps clip coordinates rounded as its are.
  const glm::mat4& modelview = ctx.transform.modelview.top();
  const glm::mat4 mvp = ctx.transform.projection.top() * modelview;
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
  if (lit) light_vertices(ctx, batch, out);
}

}  // namespace mgl::tnl
