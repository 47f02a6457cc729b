// Lighting state (GL 1.5 § 2.14, table 6.9-6.10): the eight light sources, the light
// model, the front and back materials and colour material. Positions and spot
// directions are stored in eye coordinates, as the specification defines them (they
// are transformed by the modelview current when glLight is called).
#pragma once

#include <GL/gl.h>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>

namespace mgl {

inline constexpr int kMaxLights = 8;
inline constexpr float kMaxShininess = 128.0f;
inline constexpr float kMaxSpotExponent = 128.0f;

struct LightSource {
  glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 diffuse{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};  // eye coordinates
  glm::vec3 spot_direction{0.0f, 0.0f, -1.0f};  // eye coordinates
  float spot_exponent = 0.0f;
  float spot_cutoff = 180.0f;
  float cos_cutoff = -1.0f;  // derived: cos(spot_cutoff), used when spot_cutoff != 180
  float constant_attenuation = 1.0f;
  float linear_attenuation = 0.0f;
  float quadratic_attenuation = 0.0f;
};

// Material properties in the order of Mesa's attribute bits, so that a face and a
// property make one bit index: bit = property * 2 + face.
enum MaterialProperty : int {
  kMaterialEmission = 0,
  kMaterialAmbient,
  kMaterialDiffuse,
  kMaterialSpecular,
  kMaterialShininess,
  kMaterialIndexes,  // colour-index lighting's indexes: stored and queried only
  kMaterialPropertyCount
};

struct Material {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
  glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
  float shininess = 0.0f;
  glm::vec3 color_indexes{0.0f, 1.0f, 1.0f};

  glm::vec4& color(int property) {
    switch (property) {
      case kMaterialEmission: return emission;
      case kMaterialAmbient: return ambient;
      case kMaterialDiffuse: return diffuse;
      default: return specular;
    }
  }
};

// Bit (property * 2 + face) of a material mask; face 0 is front, 1 back.
constexpr unsigned material_bit(int property, int face) { return 1u << (property * 2 + face); }
constexpr unsigned kFrontMaterialBits = 0x555u;
constexpr unsigned kBackMaterialBits = 0xAAAu;

// Sets the properties of `mask` to `value` (shininess from x, indexes from xyz).
inline void set_material(std::array<Material, 2>& material, unsigned mask, const glm::vec4& value) {
  for (int face = 0; face < 2; ++face) {
    Material& m = material[static_cast<std::size_t>(face)];
    for (int p = kMaterialEmission; p <= kMaterialSpecular; ++p)
      if (mask & material_bit(p, face)) m.color(p) = value;
    if (mask & material_bit(kMaterialShininess, face)) m.shininess = value.x;
    if (mask & material_bit(kMaterialIndexes, face)) m.color_indexes = glm::vec3(value);
  }
}

struct LightingState {
  GLenum shade_model = GL_SMOOTH;
  std::array<LightSource, kMaxLights> light;
  glm::vec4 model_ambient{0.2f, 0.2f, 0.2f, 1.0f};
  bool local_viewer = false;
  bool two_side = false;
  GLenum color_control = GL_SINGLE_COLOR;
  std::array<Material, 2> material;  // front, back
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;
  unsigned color_material_mask = material_bit(kMaterialAmbient, 0) | material_bit(kMaterialAmbient, 1) |
                                 material_bit(kMaterialDiffuse, 0) | material_bit(kMaterialDiffuse, 1);

  LightingState() {
    light[0].diffuse = glm::vec4(1.0f);
    light[0].specular = glm::vec4(1.0f);
  }
};

// Colour material (§ 2.14.3): the tracked properties take the current colour.
inline void track_color_material(LightingState& ls, const glm::vec4& color) {
  set_material(ls.material, ls.color_material_mask, color);
}

}  // namespace mgl
