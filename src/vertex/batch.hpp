// The one vertex path's input: a run of object-space vertices with their attributes,
// and the primitive mode that groups them. Immediate mode fills one between glBegin and
// glEnd; vertex arrays and display lists fill the same structure, so everything after
// this point (transform, assembly, clipping, setup, rasterization) is shared.
//
// Attributes are stored as structure-of-arrays so the transform stage streams through
// them; the vectors are reused across batches and never shrink, so a steady frame
// allocates nothing.
#pragma once

#include <GL/gl.h>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace mgl {

// A glMaterial call between glBegin and glEnd (GL 1.5 § 2.14.3): from vertex `vertex` of
// the batch on, the material properties in `mask` (bits of material_bit() in
// state/lighting_state.hpp) take `value` (shininess in x).
struct MaterialChange {
  std::uint32_t vertex;
  std::uint32_t mask;
  glm::vec4 value;
};

struct VertexBatch {
  GLenum mode = GL_POINTS;
  std::vector<glm::vec4> position;  // object coordinates
  std::vector<glm::vec4> color;     // primary colour, as current when the vertex was issued
  std::vector<glm::vec4> secondary_color;  // GL 1.4 secondary colour (alpha unused, kept 0 as Mesa)
  std::vector<glm::vec3> normal;    // object-space normal (lighting, issue #6)
  std::vector<glm::vec4> texcoord;  // texture unit 0's coordinates (s, t, r, q)
  std::vector<float> fog_coord;     // GL 1.4 fog coordinate
  std::vector<std::uint8_t> edge_flag;
  std::vector<MaterialChange> material_changes;  // in call order

  std::size_t size() const { return position.size(); }
  void clear() {
    position.clear();
    color.clear();
    secondary_color.clear();
    normal.clear();
    texcoord.clear();
    fog_coord.clear();
    edge_flag.clear();
    material_changes.clear();
  }
};

}  // namespace mgl
