// Transform (GL 1.5 § 2.10-2.11): object coordinates to clip coordinates through the
// combined projection x modelview matrix, and the per-vertex colour (lit or not).
// Output goes into a reused array of ClipVertex.
#pragma once

#include "tnl/clip.hpp"
#include "tnl/clip_vertex.hpp"
#include "tnl/eye_space.hpp"
#include "tnl/lighting.hpp"
#include "state/vertex_batch.hpp"

#include <glm/mat4x4.hpp>

#include <array>
#include <cstdint>

#include <vector>

namespace mgl {
struct Context;
struct TextureUnit;
}

namespace mgl::tnl {

// How the vertex stage makes a texture unit's coordinates (§ 2.10.2, § 2.11.4), as
// Mesa's fixed-function program does for a unit with a texture enabled
// (ffvertex_prog.c build_texture_transform): texgen, then the unit's texture matrix
// unless its type is the identity.
struct TexCoordStage {
  bool enabled = false;  // the unit has a texture enabled: its coordinates are varyings
  const TextureUnit* texgen = nullptr;  // its texgen state, when a coordinate is generated
  bool object_only = true;              // every generated coordinate is OBJECT_LINEAR
  bool identity = true;                 // the texture matrix is passed over
  glm::mat4 matrix{1.0f};
};

// The fog coordinate a vertex carries (§ 3.10), as Mesa's build_fog computes it.
enum class FogSource : std::uint8_t {
  none,         // fog off
  coordinate,   // |glFogCoord|
  eye_columns,  // |Ze| of the eye position lighting computed (its column chain)
  eye_row,      // |Ze| as the modelview's third row dotted with the position
};

// What the vertex stages read of the state, derived at validation
// (pipeline/validate.hpp): the combined projection x modelview matrix, in float as
// Mesa's fixed-function program multiplies by it; the enabled user clip planes in clip
// coordinates, for each vertex's outcode; the normals' way to eye space, while lighting
// or texgen reads normals; the lighting constants, while lighting is on; each unit's
// texture coordinates and the fog coordinate.
struct VertexConstants {
  glm::mat4 mvp{1.0f};
  ClipPlanes planes;
  NormalTransform normals;
  LightingConstants lighting;
  std::array<TexCoordStage, kVaryingTextureUnits> texcoord;
  FogSource fog = FogSource::none;
};

// The parts of `out` that depend on texturing and fog state (dirty::kRaster) beside the
// transform: the texture coordinate stages and the fog source; and the normal
// transform, when lighting or a unit's texgen needs it.
void derive_texcoords_and_fog(const Context& ctx, VertexConstants& out);

void transform(const Context& ctx, const VertexConstants& constants, const VertexBatch& batch,
               std::vector<ClipVertex>& out);

}  // namespace mgl::tnl
