#include "tnl/transform.hpp"

#include "state/context.hpp"

namespace mgl::tnl {

void transform(const Context& ctx, const VertexBatch& batch, std::vector<ClipVertex>& out) {
  // Mesa's fixed-function vertex program multiplies by one combined matrix, computed
  // in float; doing the same keeps clip coordinates rounded as its are.
  const glm::mat4 mvp = ctx.transform.projection.top() * ctx.transform.modelview.top();
  const std::size_t n = batch.size();
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec4& p = batch.position[i];
    ClipVertex& v = out[i];
    v.position = mvp[0] * p.x + mvp[1] * p.y + mvp[2] * p.z + mvp[3] * p.w;
    const glm::vec4& c = batch.color[i];
    v.varying[kVaryingColorR] = c.r;
    v.varying[kVaryingColorG] = c.g;
    v.varying[kVaryingColorB] = c.b;
    v.varying[kVaryingColorA] = c.a;
  }
}

}  // namespace mgl::tnl
