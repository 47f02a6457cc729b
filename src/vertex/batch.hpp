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

#include <algorithm>
#include <cstddef>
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
  // The vertices came through an index list (glDrawElements and its kin). llvmpipe
  // splits indexed quads along the other diagonal (see tnl/assemble.cpp).
  bool indexed = false;
  // When not empty, the primitives' vertices in order, as positions in the attribute
  // arrays above, which then hold each vertex once however often it is used: a shared
  // vertex is transformed and lit once (glDrawElements). Empty: the vertices in order.
  std::vector<std::uint32_t> elements;

  // Vertices stored (transformed and lit).
  std::size_t size() const { return position.size(); }
  // Vertices the primitives are assembled from.
  std::size_t primitive_vertices() const { return elements.empty() ? position.size() : elements.size(); }

  [[gnu::always_inline]] void append(const glm::vec4& p, const glm::vec4& c, const glm::vec4& secondary, const glm::vec3& n,
              const glm::vec4& tex, float fog, std::uint8_t edge) {
    position.push_back(p);
    color.push_back(c);
    secondary_color.push_back(secondary);
    normal.push_back(n);
    texcoord.push_back(tex);
    fog_coord.push_back(fog);
    edge_flag.push_back(edge);  // as given: the list compiler marks unset flags (lists/compiler.hpp)
  }

  void truncate(std::size_t n) {
    if (n >= size()) return;
    position.resize(n);
    color.resize(n);
    secondary_color.resize(n);
    normal.resize(n);
    texcoord.resize(n);
    fog_coord.resize(n);
    edge_flag.resize(n);
  }

  // Keeps vertex 0 if `first`, then the last `last` vertices, and drops the rest: what
  // a strip or fan drawn so far passes on to the vertices that follow.
  void keep(bool first, std::size_t last) {
    const std::size_t n = size(), from = n - std::min(last, n), to = first && from > 0 ? 1 : 0;
    const auto move = [&](auto& v) {
      std::copy(v.begin() + static_cast<std::ptrdiff_t>(from), v.end(), v.begin() + static_cast<std::ptrdiff_t>(to));
      v.resize(to + (n - from));
    };
    move(position);
    move(color);
    move(secondary_color);
    move(normal);
    move(texcoord);
    move(fog_coord);
    move(edge_flag);
  }
  void clear() {
    indexed = false;
    position.clear();
    color.clear();
    secondary_color.clear();
    normal.clear();
    texcoord.clear();
    fog_coord.clear();
    edge_flag.clear();
    material_changes.clear();
    elements.clear();
  }
};

}  // namespace mgl
