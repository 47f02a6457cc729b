// Lighting (GL 1.5 § 2.14.1-2.14.3): the colours of a batch's vertices from their
// normals, the light sources, the light model and the materials, computed as Mesa's
// fixed-function vertex program computes them on llvmpipe (see lighting.cpp).
#pragma once

#include "state/lighting_state.hpp"
#include "tnl/clip_vertex.hpp"
#include "tnl/eye_space.hpp"
#include "state/vertex_batch.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace mgl {
struct Context;
}

namespace mgl::tnl {

// What a light contributes that does not depend on the vertex.
struct LightTerms {
  bool positional = false;
  bool spot = false;
  bool attenuated = false;   // distance attenuation (positional lights only)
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

// The lighting state derived once per change of the lights, the light model, the
// materials or the modelview (pipeline/validate.hpp), computed on the CPU in float as
// Mesa's state code computes its constants: what every batch lit under it shares.
struct LightingConstants {
  std::array<Material, 2> material;
  unsigned tracked = 0;  // the properties GL_COLOR_MATERIAL tracks
  bool two_side = false, separate = false, local_viewer = false, need_eye_position = false;
  bool shininess_zero = true;  // of the materials as they stand (a batch may change them)
  std::array<glm::vec3, 2> scene{};
  std::array<LightTerms, kMaxLights> lights{};
  int light_count = 0;
};

// The constants of the context's state as it stands.
// `normals` says the space (eye or object) lighting works in.
void derive_lighting(const Context& ctx, const NormalTransform& normals, LightingConstants& out);

// Writes the lit front colours (primary, and secondary under
// GL_SEPARATE_SPECULAR_COLOR) of every vertex of `batch` into `out`, and the back
// colours too under two-sided lighting; clamped to [0, 1]. `out` already holds the
// batch's clip positions. `normals` take the normals to eye space (VertexConstants).
void light_vertices(const Context& ctx, const LightingConstants& constants, const NormalTransform& normals,
                    const VertexBatch& batch, std::vector<ClipVertex>& out);

// pow(x, y) as llvmpipe computes it: exp2(y * log2(x)) with gallivm's polynomial
// approximations, and 0 for x == 0.
float llvmpipe_pow(float x, float y);

}  // namespace mgl::tnl
