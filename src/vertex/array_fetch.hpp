// Vertex-array fetch (GL 1.5 § 2.8): reads array elements into the one vertex path's
// VertexBatch, or into the current values for glArrayElement. Every draw command
// (glDrawArrays, glDrawElements, glDrawRangeElements, the multi and instanced draws)
// fills a batch through ArrayFetch and hands it to pipeline::draw_batch like glEnd does.
//
// Conversions are those of the immediate-mode commands (vertex/convert.hpp), so an
// array renders exactly what the same values given through glVertex/glColor render.
//
// Reads are bounded the way llvmpipe's vertex fetch bounds them: an element that does
// not lie wholly inside its buffer object reads as zero in every component, and so does
// every element of a client array whose pointer is null. Client memory behind a non-null
// pointer has no known size; like Mesa, miniGL trusts the application there.
#pragma once

#include "state/client_arrays.hpp"
#include "state/vertex_batch.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace mgl {

struct CurrentState;

// One enabled array, resolved for reading.
struct ArraySource {
  const std::uint8_t* base = nullptr;  // element 0
  std::size_t stride = 0;              // bytes between elements
  std::uint64_t count = 0;             // elements that may be read; the rest read as zero
  // Converts one element to floats; missing components are left as the caller preset them.
  void (*read)(const std::uint8_t* element, float* out) = nullptr;
  // GL_FLOAT elements: their components (1-4), which are copied as they are.
  int float_components = 0;

  bool valid(std::uint64_t i) const { return i < count; }
  const std::uint8_t* element(std::uint64_t i) const { return base + i * stride; }
};

// The arrays a draw reads, resolved once per draw.
class ArrayFetch {
 public:
  explicit ArrayFetch(const ClientArrayState& arrays);

  // Whether the vertex array is enabled: without it a draw specifies no vertices.
  bool has_vertices() const { return vertex_.read != nullptr; }

  // Appends the vertices of array elements first .. first + count - 1, or of
  // elements[0 .. count - 1], to `batch`, attributes of disabled arrays taken from
  // `current` (§ 2.8: as if glArrayElement(i) were called, except that the current
  // values are not changed). Attribute by attribute, so each array's reader is chosen
  // once per call, not once per vertex.
  void append_range(std::uint64_t first, std::size_t count, const CurrentState& current, VertexBatch& batch) const;
  void append_list(const std::uint32_t* elements, std::size_t count, const CurrentState& current,
                   VertexBatch& batch) const;

  // glArrayElement(i): sets the current values from the enabled attribute arrays; returns
  // the position if the vertex array is enabled (then the caller issues the vertex).
  bool array_element(std::uint64_t i, CurrentState& current, glm::vec4& position) const;

 private:
  template <typename Index>
  void append_many(Index index, std::size_t count, const CurrentState& current, VertexBatch& batch) const;

  ArraySource vertex_, normal_, color_, secondary_color_, fog_coord_, edge_flag_;
  std::array<ArraySource, kMaxTextureUnits> texcoord_;
};

}  // namespace mgl
