#include "state/texture_state.hpp"

#include "state/context.hpp"
#include "state/state_query.hpp"

namespace mgl {

std::optional<TextureTarget> texture_target(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D: return TextureTarget::t1D;
    case GL_TEXTURE_2D: return TextureTarget::t2D;
    case GL_TEXTURE_3D: return TextureTarget::t3D;
    case GL_TEXTURE_CUBE_MAP: return TextureTarget::cube;
    default: return std::nullopt;
  }
}

GLenum target_enum(TextureTarget t) {
  constexpr GLenum kEnums[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
  return kEnums[std::size_t(t)];
}

TextureState::TextureState() {
  for (int t = 0; t < kTextureTargets; ++t) {
    defaults[std::size_t(t)] = std::make_shared<TextureObject>(0);
    defaults[std::size_t(t)]->target = TextureTarget(t);
    proxies[std::size_t(t)] = std::make_shared<TextureObject>(0);
    proxies[std::size_t(t)]->target = TextureTarget(t);
  }
  for (TextureUnit& u : units) {
    u.bound = defaults;
    // Table 6.19: S's object and eye planes are (1 0 0 0), T's (0 1 0 0), R's and Q's zero.
    u.gen[0].object_plane = u.gen[0].eye_plane = glm::vec4(1, 0, 0, 0);
    u.gen[1].object_plane = u.gen[1].eye_plane = glm::vec4(0, 1, 0, 0);
  }
}

namespace {

// The flag of the active unit that `cap` names, or null.
template <typename Unit>
auto* capability_flag(Unit& u, GLenum cap) {
  switch (cap) {
    case GL_TEXTURE_1D: return &u.enabled[0];
    case GL_TEXTURE_2D: return &u.enabled[1];
    case GL_TEXTURE_3D: return &u.enabled[2];
    case GL_TEXTURE_CUBE_MAP: return &u.enabled[3];
    case GL_TEXTURE_GEN_S: return &u.gen_enabled[0];
    case GL_TEXTURE_GEN_T: return &u.gen_enabled[1];
    case GL_TEXTURE_GEN_R: return &u.gen_enabled[2];
    case GL_TEXTURE_GEN_Q: return &u.gen_enabled[3];
    default: return static_cast<decltype(&u.enabled[0])>(nullptr);
  }
}

}  // namespace

bool set_texture_capability(TextureState& s, GLenum cap, bool on) {
  bool* flag = capability_flag(s.unit(), cap);
  if (!flag) return false;
  *flag = on;
  return true;
}

std::optional<bool> texture_capability(const TextureState& s, GLenum cap) {
  const bool* flag = capability_flag(s.unit(), cap);
  if (!flag) return std::nullopt;
  return *flag;
}

bool query_texture_state(const Context& ctx, GLenum pname, StateValue& out) {
  using K = StateValue::Kind;
  const TextureState& s = ctx.texture;
  auto one = [&](K kind, double v) {
    out.kind = kind;
    out.push(v);
    return true;
  };
  if (const auto on = texture_capability(s, pname)) return one(K::Boolean, *on ? 1.0 : 0.0);
  const auto binding = [&](TextureTarget t) { return one(K::Integer, double(s.unit().bound[std::size_t(t)]->name)); };
  switch (pname) {
    case GL_ACTIVE_TEXTURE: return one(K::Integer, double(GL_TEXTURE0 + s.active));
    case GL_TEXTURE_BINDING_1D: return binding(TextureTarget::t1D);
    case GL_TEXTURE_BINDING_2D: return binding(TextureTarget::t2D);
    case GL_TEXTURE_BINDING_3D: return binding(TextureTarget::t3D);
    case GL_TEXTURE_BINDING_CUBE_MAP: return binding(TextureTarget::cube);
    case GL_MAX_TEXTURE_SIZE: return one(K::Integer, kMaxTextureSize);
    case GL_MAX_3D_TEXTURE_SIZE: return one(K::Integer, kMax3DTextureSize);
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE: return one(K::Integer, kMaxCubeMapTextureSize);
    case GL_MAX_TEXTURE_LOD_BIAS: return one(K::Float, kMaxTextureLodBias);
    // GL_NUM_COMPRESSED_TEXTURE_FORMATS and GL_COMPRESSED_TEXTURE_FORMATS are the texture
    // stage's table of formats (texture/compressed.hpp), answered by glGet (api/state.cpp).
    default: return false;
  }
}

}  // namespace mgl
