// The one vertex path's input: a run of object-space vertices with their attributes,
// and the primitive mode that groups them. Immediate mode fills one between glBegin and
// glEnd; vertex arrays and display lists fill the same structure, so everything after
// this point (transform, assembly, clipping, setup, rasterization) is shared.
//
// Attributes are stored as structure-of-arrays so the transform stage streams through
// them; the vectors are reused across batches and never shrink, so a steady frame
// allocates nothing. An attribute that does not vary within the batch is stored once
// (VertexAttribute), as Mesa's vbo module passes attributes not set between glBegin and
// glEnd, and disabled arrays, as current values with stride 0.
#pragma once

#include "state/varyings.hpp"

#include <GL/gl.h>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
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

// v.push_back(x) with the reallocation out of line: the per-vertex commands inline only
// the store (their reallocation paths cost every glVertex a full register save).
template <typename T>
[[gnu::noinline]] void push_back_growing(std::vector<T>& v, const T& x) {
  v.push_back(x);
}
template <typename T>
[[gnu::always_inline]] inline void push_back_fast(std::vector<T>& v, const T& x) {
  if (v.size() == v.capacity()) [[unlikely]]
    return push_back_growing(v, x);
  if (v.size() >= v.capacity()) __builtin_unreachable();
  v.push_back(x);
}

// One attribute of a batch's vertices: either one value every vertex has (constant) or
// a value per vertex. The batch's vertex count is the batch's, not the attribute's: a
// constant attribute stores nothing per vertex. Values are compared bit for bit, so a
// constant is exactly what every vertex would have carried (NaN payloads, -0 included).
template <typename T>
class VertexAttribute {
 public:
  bool per_vertex() const { return per_vertex_; }
  const T& constant() const { return constant_; }  // every vertex's value, unless per_vertex()
  std::vector<T>& values() { return values_; }     // one per vertex, if per_vertex()
  const std::vector<T>& values() const { return values_; }
  const T& operator[](std::size_t i) const { return per_vertex_ ? values_[i] : constant_; }
  // Vertex i's value is base()[i & index_mask()]: a branch-free read in loops.
  const T* base() const { return per_vertex_ ? values_.data() : &constant_; }
  std::size_t index_mask() const { return per_vertex_ ? ~std::size_t{0} : 0; }

  // Every vertex of the batch, stored or to come, has `v`.
  void set_constant(const T& v) {
    per_vertex_ = false;
    values_.clear();
    constant_ = v;
  }
  // The batch holds `n` vertices; those to come have `v`. The attribute becomes per
  // vertex only when `v` differs from the constant.
  void set_next(std::size_t n, const T& v) {
    if (!per_vertex_ && !same(v, constant_)) make_per_vertex(n);
  }
  // Stores the value of each of the `n` vertices the batch holds (once per batch at
  // most: out of line, to keep the per-vertex commands small).
  [[gnu::noinline]] void make_per_vertex(std::size_t n) {
    if (per_vertex_) return;
    values_.assign(n, constant_);
    per_vertex_ = true;
  }
  // The value of the next vertex, once per vertex while per_vertex() (the batch's
  // vertices to come have the constant otherwise).
  [[gnu::always_inline]] void push_back(const T& v) {
    if (per_vertex_) push_back_fast(values_, v);
  }
  // After the batch's `n` vertices, `count` more with `v`.
  void append(std::size_t n, std::size_t count, const T& v) {
    if (n == 0) return set_constant(v);
    if (count == 0 || (!per_vertex_ && same(v, constant_))) return;
    make_per_vertex(n);
    values_.insert(values_.end(), count, v);
  }
  // After the batch's `n` vertices, vertices [begin, end) of `from`.
  void append(std::size_t n, const VertexAttribute& from, std::size_t begin, std::size_t end) {
    if (!from.per_vertex_) return append(n, end - begin, from.constant_);
    make_per_vertex(n);
    values_.insert(values_.end(), from.values_.begin() + static_cast<std::ptrdiff_t>(begin),
                   from.values_.begin() + static_cast<std::ptrdiff_t>(end));
  }
  void truncate(std::size_t n) {
    if (per_vertex_ && n < values_.size()) values_.resize(n);
  }
  // Moves vertices [from, n) to `to` and drops those after them (VertexBatch::keep).
  void keep(std::size_t from, std::size_t to, std::size_t n) {
    if (!per_vertex_) return;
    std::copy(values_.begin() + static_cast<std::ptrdiff_t>(from), values_.begin() + static_cast<std::ptrdiff_t>(n),
              values_.begin() + static_cast<std::ptrdiff_t>(to));
    values_.resize(to + (n - from));
  }
  // No vertices; the constant is left as it is until the next set_constant or append.
  void clear() {
    per_vertex_ = false;
    values_.clear();
  }

  static bool same(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }

 private:
  std::vector<T> values_;
  T constant_{};
  bool per_vertex_ = false;
};

// Calls f(attribute) for each attribute of `b` but the position (VertexBatch below).
#define MGL_FOR_EACH_VERTEX_ATTRIBUTE(b, f) \
  do {                                      \
    f((b).color);                           \
    f((b).secondary_color);                 \
    f((b).normal);                          \
    for (auto& t_ : (b).texcoord) f(t_);    \
    f((b).fog_coord);                       \
    f((b).edge_flag);                       \
  } while (0)

struct VertexBatch {
  GLenum mode = GL_POINTS;
  std::vector<glm::vec4> position;  // object coordinates, always one per vertex
  VertexAttribute<glm::vec4> color;  // primary colour, as current when the vertex was issued
  VertexAttribute<glm::vec4> secondary_color;  // GL 1.4 secondary colour (alpha unused, kept 0 as Mesa)
  VertexAttribute<glm::vec3> normal;    // object-space normal (lighting)
  // Each texture unit's coordinates (s, t, r, q): glTexCoord sets unit 0's,
  // glMultiTexCoord any unit's.
  std::array<VertexAttribute<glm::vec4>, kVaryingTextureUnits> texcoord;
  VertexAttribute<float> fog_coord;     // GL 1.4 fog coordinate
  VertexAttribute<std::uint8_t> edge_flag;  // as given: the list compiler marks unset flags (lists/compiler.hpp)
  std::vector<MaterialChange> material_changes;  // in call order
  // The vertices came through an index list (glDrawElements and its kin). llvmpipe
  // splits indexed quads along the other diagonal (see pipeline/draw.cpp).
  bool indexed = false;
  // A glRect (§ 2.10): a polygon of four vertices that Mesa draws as a quad, so it is
  // split as quads are split (the first vertex still provokes, as § 2.9's polygon).
  bool rect = false;
  // Whether Mesa's fragment program reads the primary (secondary) colour as a varying:
  // the attribute is in the vertex data of Mesa's draw (a colour array, or in immediate
  // mode in its vbo module's vertex format: ImmediateFormat, state/context.hpp). Where
  // it is not, and lighting is off, Mesa's fixed-function fragment program reads the
  // current colour as a constant (ff_fragment_shader.cpp, filter_fp_input_mask), which
  // no interpolation rounds: setup then takes the colour flat (pipeline/draw.cpp).
  // True unless the batch's source says otherwise.
  bool color_varies = true;
  bool secondary_varies = true;
  // When not empty, the primitives' vertices in order, as positions in the attribute
  // arrays above, which then hold each vertex once however often it is used: a shared
  // vertex is transformed and lit once (glDrawElements). Empty: the vertices in order.
  std::vector<std::uint32_t> elements;

  // Vertices stored (transformed and lit).
  std::size_t size() const { return position.size(); }
  // Vertices the primitives are assembled from.
  std::size_t primitive_vertices() const { return elements.empty() ? position.size() : elements.size(); }

  // An empty batch of `mode` whose vertices will have the current values `c`
  // (a CurrentState, state/context.hpp) unless the commands between them change them.
  template <typename Current>
  void start(GLenum m, const Current& c) {
    clear();
    mode = m;
    color.set_constant(c.color);
    secondary_color.set_constant(c.secondary_color);
    normal.set_constant(c.normal);
    for (std::size_t u = 0; u < texcoord.size(); ++u) texcoord[u].set_constant(c.texcoord[u]);
    fog_coord.set_constant(c.fog_coord);
    edge_flag.set_constant(c.edge_flag);
  }
  // The vertices to come have the current values `c`, however they were changed since
  // the last one (glPopAttrib between merged glBegin/glEnd pairs, a list's vertices).
  template <typename Current>
  void follow(const Current& c) {
    const std::size_t n = size();
    color.set_next(n, c.color);
    secondary_color.set_next(n, c.secondary_color);
    normal.set_next(n, c.normal);
    for (std::size_t u = 0; u < texcoord.size(); ++u) texcoord[u].set_next(n, c.texcoord[u]);
    fog_coord.set_next(n, c.fog_coord);
    edge_flag.set_next(n, c.edge_flag);
  }
  // One vertex at `p` with the current values `c`: only the attributes that vary in the
  // batch are stored (the others equal `c` by set_next).
  template <typename Current>
  [[gnu::always_inline]] void append(const glm::vec4& p, const Current& c) {
    push_back_fast(position, p);
    color.push_back(c.color);
    secondary_color.push_back(c.secondary_color);
    normal.push_back(c.normal);
    for (std::size_t u = 0; u < texcoord.size(); ++u) texcoord[u].push_back(c.texcoord[u]);
    fog_coord.push_back(c.fog_coord);
    edge_flag.push_back(c.edge_flag);
  }
  // Appends vertices [begin, end) of `from`.
  void append(const VertexBatch& from, std::size_t begin, std::size_t end) {
    const std::size_t n = size();
    position.insert(position.end(), from.position.begin() + static_cast<std::ptrdiff_t>(begin),
                    from.position.begin() + static_cast<std::ptrdiff_t>(end));
    color.append(n, from.color, begin, end);
    secondary_color.append(n, from.secondary_color, begin, end);
    normal.append(n, from.normal, begin, end);
    for (std::size_t u = 0; u < texcoord.size(); ++u) texcoord[u].append(n, from.texcoord[u], begin, end);
    fog_coord.append(n, from.fog_coord, begin, end);
    edge_flag.append(n, from.edge_flag, begin, end);
  }

  void truncate(std::size_t n) {
    if (n >= size()) return;
    position.resize(n);
    MGL_FOR_EACH_VERTEX_ATTRIBUTE(*this, [n](auto& a) { a.truncate(n); });
  }

  // Keeps vertex 0 if `first`, then the last `last` vertices, and drops the rest: what
  // a strip or fan drawn so far passes on to the vertices that follow.
  void keep(bool first, std::size_t last) {
    const std::size_t n = size(), from = n - std::min(last, n), to = first && from > 0 ? 1 : 0;
    std::copy(position.begin() + static_cast<std::ptrdiff_t>(from), position.end(),
              position.begin() + static_cast<std::ptrdiff_t>(to));
    position.resize(to + (n - from));
    MGL_FOR_EACH_VERTEX_ATTRIBUTE(*this, [=](auto& a) { a.keep(from, to, n); });
  }
  void clear() {
    indexed = false;
    rect = false;
    color_varies = true;
    secondary_varies = true;
    position.clear();
    MGL_FOR_EACH_VERTEX_ATTRIBUTE(*this, [](auto& a) { a.clear(); });
    material_changes.clear();
    elements.clear();
  }
};

}  // namespace mgl
