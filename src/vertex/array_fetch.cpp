#include "vertex/array_fetch.hpp"

#include "state/buffer_objects.hpp"
#include "state/context.hpp"
#include "vertex/convert.hpp"

#include <cstring>
#include <limits>

namespace mgl {

namespace {

// Reads N components of type T; `Normalized` applies table 2.9 (colours, normals).
template <typename T, int N, bool Normalized>
void read_components(const std::uint8_t* p, float* out) {
  for (int k = 0; k < N; ++k) {
    T v;
    std::memcpy(&v, p + static_cast<std::size_t>(k) * sizeof(T), sizeof(T));  // any alignment
    if constexpr (Normalized)
      out[k] = color_component(v);
    else
      out[k] = static_cast<float>(v);
  }
}

template <typename T, bool Normalized>
auto reader_for_size(GLint size) -> void (*)(const std::uint8_t*, float*) {
  switch (size) {
    case 1: return &read_components<T, 1, Normalized>;
    case 2: return &read_components<T, 2, Normalized>;
    case 3: return &read_components<T, 3, Normalized>;
    case 4: return &read_components<T, 4, Normalized>;
    default: return nullptr;
  }
}

template <bool Normalized>
auto reader(GLenum type, GLint size) -> void (*)(const std::uint8_t*, float*) {
  switch (type) {
    case GL_BYTE: return reader_for_size<GLbyte, Normalized>(size);
    case GL_UNSIGNED_BYTE: return reader_for_size<GLubyte, Normalized>(size);
    case GL_SHORT: return reader_for_size<GLshort, Normalized>(size);
    case GL_UNSIGNED_SHORT: return reader_for_size<GLushort, Normalized>(size);
    case GL_INT: return reader_for_size<GLint, Normalized>(size);
    case GL_UNSIGNED_INT: return reader_for_size<GLuint, Normalized>(size);
    case GL_FLOAT: return reader_for_size<GLfloat, false>(size);
    case GL_DOUBLE: return reader_for_size<GLdouble, false>(size);
    default: return nullptr;
  }
}

void read_edge_flag(const std::uint8_t* p, float* out) { out[0] = *p != 0 ? 1.0f : 0.0f; }

ArraySource resolve(const ClientArray& a, bool normalized) {
  ArraySource s;
  if (!a.enabled) return s;
  s.read = normalized ? reader<true>(a.type, a.size) : reader<false>(a.type, a.size);
  const std::size_t element = a.element_size();
  s.stride = a.effective_stride();
  if (a.buffer) {
    // `pointer` is an offset into the buffer: only elements wholly inside it are read.
    const std::uint64_t offset = reinterpret_cast<std::uintptr_t>(a.pointer);
    const std::uint64_t size = a.buffer->size();
    if (offset <= size && element <= size - offset) {
      s.base = a.buffer->data.data() + offset;
      s.count = (size - offset - element) / s.stride + 1;
    }
  } else if (a.pointer && !a.detached) {
    s.base = static_cast<const std::uint8_t*>(a.pointer);
    s.count = std::numeric_limits<std::uint64_t>::max();
  }
  // A null client pointer, or an offset into a buffer since deleted: every element
  // reads as zero (llvmpipe does the same for a null pointer).
  return s;
}

// Reads element i of `s` over `out`'s defaults; an element out of bounds is all zero.
inline void read(const ArraySource& s, std::uint64_t i, float* out) {
  if (s.valid(i))
    s.read(s.element(i), out);
  else
    out[0] = out[1] = out[2] = out[3] = 0.0f;
}

glm::vec4 read4(const ArraySource& s, std::uint64_t i, glm::vec4 defaults) {
  float v[4] = {defaults.x, defaults.y, defaults.z, defaults.w};
  read(s, i, v);
  return glm::vec4(v[0], v[1], v[2], v[3]);
}

}  // namespace

ArrayFetch::ArrayFetch(const ClientArrayState& a)
    : vertex_(resolve(a.vertex, false)),
      normal_(resolve(a.normal, true)),
      color_(resolve(a.color, true)),
      secondary_color_(resolve(a.secondary_color, true)),
      fog_coord_(resolve(a.fog_coord, false)),
      edge_flag_(resolve(a.edge_flag, false)) {
  if (edge_flag_.read) edge_flag_.read = &read_edge_flag;
  for (int u = 0; u < kMaxTextureUnits; ++u) texcoord_[static_cast<std::size_t>(u)] = resolve(a.texcoord[static_cast<std::size_t>(u)], false);
}

void ArrayFetch::append(std::uint64_t i, const CurrentState& c, VertexBatch& b) const {
  b.position.push_back(read4(vertex_, i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  b.color.push_back(color_.read ? read4(color_, i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)) : c.color);
  b.secondary_color.push_back(secondary_color_.read ? read4(secondary_color_, i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f))
                                                   : c.secondary_color);
  if (normal_.read) {
    const glm::vec4 n = read4(normal_, i, glm::vec4(0.0f));
    b.normal.emplace_back(n.x, n.y, n.z);
  } else {
    b.normal.push_back(c.normal);
  }
  b.texcoord.push_back(texcoord_[0].read ? read4(texcoord_[0], i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)) : c.texcoord[0]);
  b.fog_coord.push_back(fog_coord_.read ? read4(fog_coord_, i, glm::vec4(0.0f)).x : c.fog_coord);
  b.edge_flag.push_back(edge_flag_.read ? (read4(edge_flag_, i, glm::vec4(0.0f)).x != 0.0f ? 1 : 0)
                                        : (c.edge_flag ? 1 : 0));
}

bool ArrayFetch::array_element(std::uint64_t i, CurrentState& c, glm::vec4& position) const {
  if (color_.read) c.color = read4(color_, i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  if (secondary_color_.read) c.secondary_color = read4(secondary_color_, i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  if (normal_.read) c.normal = glm::vec3(read4(normal_, i, glm::vec4(0.0f)));
  for (std::size_t u = 0; u < texcoord_.size(); ++u)
    if (texcoord_[u].read) c.texcoord[u] = read4(texcoord_[u], i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  if (fog_coord_.read) c.fog_coord = read4(fog_coord_, i, glm::vec4(0.0f)).x;
  if (edge_flag_.read) c.edge_flag = read4(edge_flag_, i, glm::vec4(0.0f)).x != 0.0f;
  if (!vertex_.read) return false;
  position = read4(vertex_, i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  return true;
}

}  // namespace mgl
