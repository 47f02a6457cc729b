#include "pipeline/validate.hpp"

#include "state/context.hpp"


namespace mgl {

void DerivedStateDeleter::operator()(DerivedState* d) const { delete d; }

void release_images(Context& ctx) {
  ctx.dirty |= dirty::kRaster;
  if (ctx.derived) ctx.derived->setup.state.shade.state.reset();
}

DerivedState& validate(Context& ctx) {
  if (!ctx.derived) [[unlikely]] {
    ctx.derived.reset(new DerivedState);
    ctx.dirty = dirty::kAll;
  }
  DerivedState& d = *ctx.derived;
  const std::uint32_t bits = ctx.dirty;
  if (bits == 0) [[likely]] return d;
  ctx.dirty = 0;
  if (bits & dirty::kTransform) {
    // Mesa analyses the matrices a draw uses, which settles the flags of loaded ones.
    MatrixStack& modelview = ctx.transform.modelview;
    MatrixStack& projection = ctx.transform.projection;
    analyse(modelview.top(), modelview.top_flags());
    analyse(projection.top(), projection.top_flags());
    d.vertex.mvp = projection.top() * modelview.top();
    d.vertex.planes = tnl::ClipPlanes{};
    for (int i = 0; i < kMaxUserClipPlanes; ++i)
      if (ctx.enabled[static_cast<GLenum>(GL_CLIP_PLANE0 + i)]) {
        d.vertex.planes.user_planes |= 1u << i;
        d.vertex.planes.plane[static_cast<std::size_t>(i)] =
            tnl::clip_space_plane(ctx.transform.clip_plane[static_cast<std::size_t>(i)], projection.top(),
                                  projection.top_flags());
      }
  }
  if (bits & (dirty::kTransform | dirty::kLighting | dirty::kRaster)) {
    // Texturing state decides the space lighting works in too (tnl/eye_space.hpp).
    const bool was_eye = d.vertex.normals.eye;
    tnl::derive_texcoords_and_fog(ctx, d.vertex);
    // Unlit draws need no lighting constants; enabling lighting marks every group dirty.
    if (ctx.enabled[GL_LIGHTING] && ((bits & (dirty::kTransform | dirty::kLighting)) || d.vertex.normals.eye != was_eye))
      tnl::derive_lighting(ctx, d.vertex.normals, d.vertex.lighting);
  }
  if (bits & (dirty::kRaster | dirty::kViewport)) {
    setup::derive_setup(ctx, d.setup);
    d.viewport = tnl::ViewportTransform(ctx);
    d.viewport.back_colors = d.setup.two_side;
    d.viewport.coordinates = d.setup.reads_coordinates;
  }
  return d;
}

}  // namespace mgl
