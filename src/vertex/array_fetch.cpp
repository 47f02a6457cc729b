#include "vertex/array_fetch.hpp"

#include "state/buffer_state.hpp"
#include "state/context.hpp"
#include "vertex/convert.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <type_traits>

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
  if (a.type == GL_FLOAT && s.read) s.float_components = a.size;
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
  if (edge_flag_.read) {
    edge_flag_.read = &read_edge_flag;
    edge_flag_.float_components = 0;
  }
  for (int u = 0; u < kMaxTextureUnits; ++u) texcoord_[static_cast<std::size_t>(u)] = resolve(a.texcoord[static_cast<std::size_t>(u)], false);
}

namespace {

// The element indices of a draw: a range of the arrays, or an index list.
struct Range {
  std::uint64_t first;
  std::uint64_t operator()(std::size_t k) const { return first + k; }
};
struct List {
  const std::uint32_t* element;
  std::uint64_t operator()(std::size_t k) const { return element[k]; }
};

glm::vec4 as_vec4(const float* v) { return glm::vec4(v[0], v[1], v[2], v[3]); }

// Attribute `out[k]` for k < count from element index(k) of a float array of N
// components, over `defaults` (components the array does not give), as read() gives it;
// `convert` turns the four floats into the attribute.
template <int N, typename T, typename Index, typename Convert>
void fetch_floats(const ArraySource& s, Index index, std::size_t count, const float (&defaults)[4], T* out,
                  Convert convert) {
  const auto element = [&](const std::uint8_t* p) {
    float v[4] = {defaults[0], defaults[1], defaults[2], defaults[3]};
    std::memcpy(v, p, N * sizeof(float));
    return convert(v);
  };
  constexpr float kZero[4] = {};
  if constexpr (std::is_same_v<Index, Range>) {
    // The elements in bounds are a prefix of the range: walked by pointer, unchecked.
    const std::uint64_t first = index.first;
    const std::size_t valid = s.count > first ? static_cast<std::size_t>(std::min<std::uint64_t>(count, s.count - first)) : 0;
    const std::uint8_t* p = valid ? s.element(first) : nullptr;
    for (std::size_t k = 0; k < valid; ++k, p += s.stride) out[k] = element(p);
    if (valid < count) std::fill(out + valid, out + count, convert(kZero));
  } else {
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint64_t i = index(k);
      out[k] = s.valid(i) ? element(s.element(i)) : convert(kZero);
    }
  }
}

// The same for any array, through its reader.
template <typename T, typename Index, typename Convert>
void fetch_attribute(const ArraySource& s, Index index, std::size_t count, const float (&defaults)[4], T* out,
                     Convert convert) {
  switch (s.float_components) {
    case 1: return fetch_floats<1>(s, index, count, defaults, out, convert);
    case 2: return fetch_floats<2>(s, index, count, defaults, out, convert);
    case 3: return fetch_floats<3>(s, index, count, defaults, out, convert);
    case 4: return fetch_floats<4>(s, index, count, defaults, out, convert);
    default: break;
  }
  for (std::size_t k = 0; k < count; ++k) {
    float v[4] = {defaults[0], defaults[1], defaults[2], defaults[3]};
    read(s, index(k), v);
    out[k] = convert(v);
  }
}

constexpr float kDefault0001[4] = {0.0f, 0.0f, 0.0f, 1.0f};
constexpr float kDefault0000[4] = {0.0f, 0.0f, 0.0f, 0.0f};

}  // namespace

template <typename Index>
void ArrayFetch::append_many(Index index, std::size_t count, const CurrentState& c, VertexBatch& b) const {
  const std::size_t base = b.size();
  const auto vec4 = [](const float* v) { return as_vec4(v); };
  b.position.resize(base + count);
  fetch_attribute(vertex_, index, count, kDefault0001, b.position.data() + base, vec4);
  // The attribute of every vertex: from its array, or the current value, stored once
  // (a disabled array is the current value with stride 0).
  const auto attribute = [&](const ArraySource& s, auto& out, const float (&defaults)[4], const auto& current,
                             auto convert) {
    if (!s.read) return out.append(base, count, current);
    out.make_per_vertex(base);
    out.values().resize(base + count);
    fetch_attribute(s, index, count, defaults, out.values().data() + base, convert);
  };
  attribute(color_, b.color, kDefault0001, c.color, vec4);
  attribute(secondary_color_, b.secondary_color, kDefault0001, c.secondary_color, vec4);
  attribute(normal_, b.normal, kDefault0000, c.normal, [](const float* v) { return glm::vec3(v[0], v[1], v[2]); });
  for (int u = 0; u < kMaxTextureUnits; ++u)
    attribute(texcoord_[static_cast<std::size_t>(u)], b.texcoord[static_cast<std::size_t>(u)], kDefault0001, c.texcoord[static_cast<std::size_t>(u)], vec4);
  attribute(fog_coord_, b.fog_coord, kDefault0000, c.fog_coord, [](const float* v) { return v[0]; });
  attribute(edge_flag_, b.edge_flag, kDefault0000, static_cast<std::uint8_t>(c.edge_flag ? 1 : 0),
            [](const float* v) { return static_cast<std::uint8_t>(v[0] != 0.0f ? 1 : 0); });
}

void ArrayFetch::append_range(std::uint64_t first, std::size_t count, const CurrentState& c, VertexBatch& b) const {
  append_many(Range{first}, count, c, b);
}

void ArrayFetch::append_list(const std::uint32_t* elements, std::size_t count, const CurrentState& c,
                             VertexBatch& b) const {
  append_many(List{elements}, count, c, b);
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
