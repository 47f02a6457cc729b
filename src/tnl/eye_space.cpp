#include "tnl/eye_space.hpp"

#include "state/context.hpp"
#include "texture/sample.hpp"

namespace mgl::tnl {

bool needs_eye_coordinates(const Context& ctx) {
  // TEXGEN_NEED_EYE_COORD over the units with an enabled, complete texture.
  for (const TextureUnit& u : ctx.texture.units) {
    bool eye = false;
    for (int c = 0; c < 4; ++c) eye = eye || (u.gen_enabled[std::size_t(c)] && u.gen[std::size_t(c)].mode != GL_OBJECT_LINEAR);
    if (eye && u.enabled_target() && texture::make_view(u)) return true;
  }
  if (ctx.point.distance_attenuation != glm::vec3(1.0f, 0.0f, 0.0f)) return true;
  if (!ctx.enabled[GL_LIGHTING]) return false;
  // Light._NeedEyeCoords: positional lights, a local viewer, and (its "overkill" test)
  // spot lights and the separate specular colour.
  if (ctx.lighting.local_viewer || ctx.lighting.color_control == GL_SEPARATE_SPECULAR_COLOR) return true;
  for (int i = 0; i < kMaxLights; ++i)
    if (ctx.enabled[static_cast<GLenum>(GL_LIGHT0 + i)]) {
      const LightSource& l = ctx.lighting.light[std::size_t(i)];
      if (l.position.w != 0.0f || l.spot_cutoff != 180.0f) return true;
    }
  unsigned flags = ctx.transform.modelview.top_flags();
  analyse(ctx.transform.modelview.top(), flags);
  return !length_preserving(flags);
}

}  // namespace mgl::tnl
