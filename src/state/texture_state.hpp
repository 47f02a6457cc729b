// Texture objects and texture units (GL 1.5 § 3.8, tables 6.19-6.22): the objects
// glGenTextures names and glTexImage fills, the per-unit bindings, enables,
// environments and coordinate generation. The context owns the name table; bindings
// hold shared references, so an object deleted while a binding or an attribute frame
// still holds it stays alive there.
#pragma once

#include "state/client_arrays.hpp"  // kMaxTextureUnits

#include <GL/gl.h>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>

namespace mgl {

// One stored level of one face (texture/image.hpp). The state holds images by shared
// reference only; what an image is belongs to the texture stage that samples it.
struct TextureImage;

// Implementation limits, as Mesa's llvmpipe reports them (GL_MAX_TEXTURE_SIZE and kin).
inline constexpr int kMaxTextureSize = 16384;
inline constexpr int kMax3DTextureSize = 2048;
inline constexpr int kMaxCubeMapTextureSize = 16384;
inline constexpr int kMaxTextureLevels = 15;  // log2(kMaxTextureSize) + 1
inline constexpr float kMaxTextureLodBias = 16.0f;

// The four texture targets, in § 3.8.15's order of increasing precedence.
enum class TextureTarget : std::uint8_t { t1D, t2D, t3D, cube };
inline constexpr int kTextureTargets = 4;
std::optional<TextureTarget> texture_target(GLenum target);  // GL_TEXTURE_1D .. GL_TEXTURE_CUBE_MAP
GLenum target_enum(TextureTarget t);

// Sampler and level state of an object (table 6.20).
struct TextureParams {
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR;
  GLenum mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, wrap_r = GL_REPEAT;
  glm::vec4 border_color{0.0f};  // clamped to [0, 1] when specified
  GLfloat min_lod = -1000.0f, max_lod = 1000.0f;
  GLint base_level = 0, max_level = 1000;
  GLfloat lod_bias = 0.0f;
  GLfloat priority = 1.0f;
  GLenum compare_mode = GL_NONE;
  GLenum compare_func = GL_LEQUAL;
  GLenum depth_texture_mode = GL_LUMINANCE;
  bool generate_mipmap = false;
};

struct TextureObject {
  explicit TextureObject(GLuint name) : name(name) {}

  GLuint name;
  std::optional<TextureTarget> target;  // fixed by the first glBindTexture
  TextureParams params;
  // Levels of each face (one face but for cube maps, +X -X +Y -Y +Z -Z). Each image is
  // immutable once stored: glTexImage and glTexSubImage store new versions, so a draw
  // that holds a version keeps sampling what it was given (texture/image.hpp).
  std::array<std::array<std::shared_ptr<const TextureImage>, kMaxTextureLevels>, 6> images{};
};

// glTexGen state of one coordinate (table 6.19).
struct TexGenCoord {
  GLenum mode = GL_EYE_LINEAR;
  glm::vec4 object_plane{0.0f};
  glm::vec4 eye_plane{0.0f};  // in eye coordinates: the plane given times the inverse modelview
};

// glTexEnv state (table 6.21).
struct TextureEnv {
  GLenum mode = GL_MODULATE;
  glm::vec4 color{0.0f};  // TEXTURE_ENV_COLOR, clamped to [0, 1]
  GLenum combine_rgb = GL_MODULATE, combine_alpha = GL_MODULATE;
  std::array<GLenum, 3> source_rgb{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> source_alpha{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> operand_rgb{GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  std::array<GLenum, 3> operand_alpha{GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  GLint rgb_scale = 1, alpha_scale = 1;
  GLfloat lod_bias = 0.0f;  // TEXTURE_FILTER_CONTROL's TEXTURE_LOD_BIAS
  bool operator==(const TextureEnv&) const = default;
};

struct TextureUnit {
  std::array<std::shared_ptr<TextureObject>, kTextureTargets> bound{};
  std::array<bool, kTextureTargets> enabled{};  // TEXTURE_1D .. TEXTURE_CUBE_MAP
  std::array<bool, 4> gen_enabled{};             // TEXTURE_GEN_S .. Q
  std::array<TexGenCoord, 4> gen{};
  TextureEnv env;

  // § 3.8.15: the enabled target of highest precedence (cube map, 3D, 2D, 1D), or none.
  std::optional<TextureTarget> enabled_target() const {
    for (int t = kTextureTargets - 1; t >= 0; --t)
      if (enabled[std::size_t(t)]) return TextureTarget(t);
    return std::nullopt;
  }
};

// The server side of texturing: names, objects, the default objects (name 0) and the
// units. The client active unit lives with the arrays (state/client_arrays.hpp).
struct TextureState {
  TextureState();

  std::unordered_map<GLuint, std::shared_ptr<TextureObject>> objects;  // generated, unbound names map to null
  GLuint max_name = 0;  // names come after the highest ever used, as Mesa's (no reuse)
  std::array<std::shared_ptr<TextureObject>, kTextureTargets> defaults;
  // The proxy targets' state (§ 3.8.1): images without texels, or none where the last
  // proxy query failed.
  std::array<std::shared_ptr<TextureObject>, kTextureTargets> proxies;
  std::array<TextureUnit, kMaxTextureUnits> units;
  GLuint active = 0;  // ACTIVE_TEXTURE - TEXTURE0

  TextureUnit& unit() { return units[active]; }
  const TextureUnit& unit() const { return units[active]; }
  // The object bound to `t` on the active unit (never null: name 0 is an object).
  TextureObject& bound(TextureTarget t) { return *units[active].bound[std::size_t(t)]; }
};

// The per-unit capabilities of glEnable (TEXTURE_1D .. CUBE_MAP, TEXTURE_GEN_S .. Q), on
// the active unit: set returns false and get nothing when `cap` is not one of them.
bool set_texture_capability(TextureState& s, GLenum cap, bool on);
std::optional<bool> texture_capability(const TextureState& s, GLenum cap);

}  // namespace mgl
