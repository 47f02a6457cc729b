// The commands that draw from the vertex arrays (GL 1.5 § 2.8): glArrayElement,
// glDrawArrays, glDrawElements, glDrawRangeElements, glMultiDrawArrays,
// glMultiDrawElements, glInterleavedArrays, and the instanced draws of
// GL_ARB_draw_instanced. Each fills the context's VertexBatch from the arrays
// (vertex/array_fetch.hpp) and hands it to pipeline::draw_batch, exactly as glEnd does.
//
// Errors are checked in Mesa's order: a negative count (or primitive count) first
// (GL_INVALID_VALUE), then the mode and the index type (GL_INVALID_ENUM). Like Mesa,
// a draw from a mapped buffer is not an error (§ 2.9 says such a command "may" raise
// GL_INVALID_OPERATION); it reads the store as it is.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "state/buffer_state.hpp"
#include "pipeline/draw.hpp"
#include "vertex/array_fetch.hpp"

#include <algorithm>
#include <cstring>

using namespace mgl;

namespace {

// A draw goes down the vertex path in pieces of at most this many vertices, cut as
// immediate mode cuts its own (pipeline::piece_carry), so the batch and its transformed
// vertices stay in the cache: the 1,020 vertices of immediate mode's pieces, whose clip
// and window coordinates (about 150 KB) fit in L2. Pieces of 6,120 (1 MB) were about 2 %
// slower on the triangles_arrays workload at 512x512 (minigl-profile, 7 pairs).
constexpr std::size_t kArrayPieceVertices = pipeline::kPieceVertices;

// Calls piece(with_first, from, to) for each piece of a draw of `count` vertices of
// `mode`: the piece is vertex 0 if `with_first`, then vertices [from, to). Besides the
// modes pipeline::piece_carry keeps whole, quads not from an index list are split according
// to the whole batch (pipeline/draw.cpp) and instanced draws draw every primitive of an
// instance before the next one starts: those stay in one piece too.
template <typename Piece>
void for_each_piece(const Context& ctx, GLenum mode, std::size_t count, bool indexed, GLsizei instances,
                    Piece&& piece) {
  const pipeline::PieceCarry carry = pipeline::piece_carry(mode, ctx.enabled[GL_LINE_STIPPLE]);
  const bool split = carry.split && !(mode == GL_QUADS && !indexed);
  if (instances != 1 || !split || count <= kArrayPieceVertices) return piece(false, 0, count);
  for (std::size_t from = 0;;) {
    const bool with_first = carry.keep_first && from > 0;
    const std::size_t to = std::min(count, from + kArrayPieceVertices - (with_first ? 1 : 0));
    piece(with_first, from, to);
    if (to == count) return;
    from = to - carry.keep_last;
  }
}

// Draws the vertices of array elements first .. first + count - 1, or, with `elements`,
// of elements[0] .. elements[count - 1] (an index list), `instances` times
// (ARB_draw_instanced without shaders: each instance is the same geometry).
void draw(Context& ctx, GLenum mode, std::uint64_t first, const GLuint* elements, std::size_t count,
          GLsizei instances) {
  const ArrayFetch fetch(ctx.arrays);
  // Without the vertex array no vertex is specified (§ 2.8), so nothing is drawn.
  if (!fetch.has_vertices() || count == 0 || instances <= 0) return;
  VertexBatch& b = ctx.batch;
  const bool indexed = elements != nullptr;
  for_each_piece(ctx, mode, count, indexed, instances, [&](bool with_first, std::size_t from, std::size_t to) {
    b.clear();
    b.mode = mode;
    b.indexed = indexed;
    b.color_varies = ctx.arrays.color.enabled;
    b.secondary_varies = ctx.arrays.secondary_color.enabled;
    if (indexed) {
      if (with_first) fetch.append_list(elements, 1, ctx.current, b);
      fetch.append_list(elements + from, to - from, ctx.current, b);
    } else {
      if (with_first) fetch.append_range(first, 1, ctx.current, b);
      fetch.append_range(first + from, to - from, ctx.current, b);
    }
    for (GLsizei i = 0; i < instances; ++i) pipeline::draw_batch(ctx, b);
  });
  b.clear();
}

// For each array element an index list names, its vertex in the batch being filled:
// valid where its stamp holds the current generation. Per thread, reused. The stamp and
// the slot side by side: one cache line per element looked up.
struct ElementSlots {
  struct Entry {
    std::uint32_t stamp = 0, slot = 0;
  };
  std::vector<Entry> entry;
  std::uint32_t generation = 0;
  std::vector<std::uint32_t> unique;  // the piece's elements, each once, in slot order

  // Forgets every element (a new piece); `max_index` is the largest index to come.
  void start(std::size_t max_index) {
    if (entry.size() <= max_index) entry.resize(max_index + 1);
    if (++generation == 0) {
      std::fill(entry.begin(), entry.end(), Entry{});
      generation = 1;
    }
  }
};

ElementSlots& element_slots() {
  static thread_local ElementSlots slots;
  return slots;
}

// Draws the vertices of array elements idx[0] .. idx[count - 1] as an indexed batch:
// each element a piece uses is fetched, transformed and lit once however many indices
// name it, which gives the same floats as fetching it for every index (fetch, transform
// and lighting are functions of the element alone: arrays carry no glMaterial calls).
// Index lists spread over a range much wider than they are long go the way of
// glDrawArrays, one vertex per index, to keep the bookkeeping in proportion to the draw.
void draw_indexed(Context& ctx, GLenum mode, const GLuint* idx, std::size_t count, GLsizei instances) {
  GLuint max_index = 0;
  for (std::size_t k = 0; k < count; ++k) max_index = std::max(max_index, idx[k]);
  if (max_index > std::max<std::size_t>(std::size_t{1} << 16, 4 * count))
    return draw(ctx, mode, 0, idx, count, instances);
  const ArrayFetch fetch(ctx.arrays);
  if (!fetch.has_vertices() || count == 0 || instances <= 0) return;
  VertexBatch& b = ctx.batch;
  ElementSlots& slots = element_slots();
  for_each_piece(ctx, mode, count, true, instances, [&](bool with_first, std::size_t from, std::size_t to) {
    b.clear();
    b.mode = mode;
    b.indexed = true;
    b.color_varies = ctx.arrays.color.enabled;
    b.secondary_varies = ctx.arrays.secondary_color.enabled;
    slots.start(max_index);
    // At most one new element per index: the lists are written through pointers.
    const std::size_t n = to - from + (with_first ? 1 : 0);
    slots.unique.resize(n);
    b.elements.resize(n);
    std::uint32_t* unique = slots.unique.data();
    std::uint32_t* out = b.elements.data();
    std::uint32_t used = 0;
    const std::uint32_t generation = slots.generation;
    ElementSlots::Entry* const entry = slots.entry.data();
    const auto use = [&](GLuint i) {
      ElementSlots::Entry& e = entry[i];
      if (e.stamp != generation) {
        e.stamp = generation;
        e.slot = used;
        unique[used++] = i;
      }
      *out++ = e.slot;
    };
    if (with_first) use(idx[0]);
    for (std::size_t k = from; k < to; ++k) use(idx[k]);
    slots.unique.resize(used);
    fetch.append_list(slots.unique.data(), slots.unique.size(), ctx.current, b);
    for (GLsizei i = 0; i < instances; ++i) pipeline::draw_batch(ctx, b);
  });
  b.clear();
}

void draw_arrays(Context& ctx, GLenum mode, GLint first, GLsizei count, GLsizei instances = 1) {
  // Mesa accepts a negative first without an error (GL 1.5 names none); there is no
  // element before the first, so nothing is drawn.
  if (first < 0) return;
  draw(ctx, mode, static_cast<std::uint64_t>(first), nullptr, static_cast<std::size_t>(count), instances);
}

bool valid_index_type(GLenum type) {
  return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
}

template <typename T>
void read_indices(const std::uint8_t* p, std::size_t count, std::vector<GLuint>& out) {
  for (std::size_t k = 0; k < count; ++k) {
    T v;
    std::memcpy(&v, p + k * sizeof(T), sizeof(T));
    out[k] = v;
  }
}

// Reads `count` indices of `type` from `indices` into ctx.element_indices: client memory,
// or, with an element array buffer bound, an offset into it. Indices past the end of the
// buffer read as 0, as llvmpipe reads them; an offset at or past the end draws nothing,
// as in Mesa. False if there is nothing to draw.
bool gather_indices(Context& ctx, GLsizei count, GLenum type, const void* indices) {
  std::vector<GLuint>& out = ctx.element_indices;
  const std::size_t n = static_cast<std::size_t>(count);
  out.resize(n);
  const std::size_t size = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
  const std::uint8_t* p = nullptr;
  std::size_t available = n;
  if (const auto& buffer = ctx.arrays.element_array_buffer) {
    const std::uint64_t offset = reinterpret_cast<std::uintptr_t>(indices);
    if (offset >= buffer->size()) return false;
    p = buffer->data.data() + offset;
    available = std::min<std::uint64_t>(n, (buffer->size() - offset) / size);
  } else {
    // Mesa dereferences a null index pointer and crashes; miniGL draws nothing.
    if (!indices) return false;
    p = static_cast<const std::uint8_t*>(indices);
  }
  switch (type) {
    case GL_UNSIGNED_BYTE: read_indices<GLubyte>(p, available, out); break;
    case GL_UNSIGNED_SHORT: read_indices<GLushort>(p, available, out); break;
    default: read_indices<GLuint>(p, available, out); break;
  }
  std::fill(out.begin() + static_cast<std::ptrdiff_t>(available), out.end(), 0u);
  return true;
}

// GL_UNSIGNED_INT indices that lie aligned and whole in client memory or the element
// array buffer, where the draw reads them without a copy (as gather_indices would have
// read them); null otherwise. mesh_1m's 3,000,000 indices cost 30 M instructions a frame
// to copy.
const GLuint* indices_in_place(const Context& ctx, GLsizei count, GLenum type, const void* indices) {
  if (type != GL_UNSIGNED_INT) return nullptr;
  const std::uint8_t* p = static_cast<const std::uint8_t*>(indices);
  if (const auto& buffer = ctx.arrays.element_array_buffer) {
    const std::uint64_t offset = reinterpret_cast<std::uintptr_t>(indices);
    if (offset >= buffer->size() || (buffer->size() - offset) / sizeof(GLuint) < static_cast<std::uint64_t>(count))
      return nullptr;
    p = buffer->data.data() + offset;
  }
  if (!p || reinterpret_cast<std::uintptr_t>(p) % alignof(GLuint) != 0) return nullptr;
  return reinterpret_cast<const GLuint*>(p);
}

void draw_elements(Context& ctx, GLenum mode, GLsizei count, GLenum type, const void* indices, GLsizei instances = 1) {
  if (count == 0) return;
  if (const GLuint* in_place = indices_in_place(ctx, count, type, indices))
    return draw_indexed(ctx, mode, in_place, static_cast<std::size_t>(count), instances);
  if (!gather_indices(ctx, count, type, indices)) return;
  draw_indexed(ctx, mode, ctx.element_indices.data(), static_cast<std::size_t>(count), instances);
}

// Checks shared by every draw; false (with the error recorded) if the draw must not run.
bool validate_draw(Context& ctx, GLenum mode, GLsizei count, GLsizei instances = 1) {
  if (count < 0 || instances < 0) {
    record_error(ctx, GL_INVALID_VALUE);
    return false;
  }
  if (!api::valid_primitive_mode(mode)) {
    record_error(ctx, GL_INVALID_ENUM);
    return false;
  }
  return true;
}

bool validate_elements(Context& ctx, GLenum mode, GLsizei count, GLenum type, GLsizei instances = 1) {
  if (!validate_draw(ctx, mode, count, instances)) return false;
  if (!valid_index_type(type)) {
    record_error(ctx, GL_INVALID_ENUM);
    return false;
  }
  return true;
}

}  // namespace

MGLAPI void APIENTRY mglArrayElement(GLint i) {
  if (lists::record_array_element(i)) return;
  MGL_COMPILE_VERTEX(mglArrayElement, i);
  Context* ctx = api::context();
  // Mesa records no error for a negative index (GL 1.5 names none) and ignores it.
  if (!ctx || i < 0) return;
  glm::vec4 position;
  const bool has_vertex = ArrayFetch(ctx->arrays).array_element(static_cast<std::uint64_t>(i), ctx->current, position);
  // As glColor does (§ 2.14.3), the colour array's value drives GL_COLOR_MATERIAL.
  if (ctx->arrays.color.enabled && ctx->enabled[GL_COLOR_MATERIAL]) {
    track_color_material(ctx->lighting, ctx->current.color);
    ctx->dirty |= dirty::kLighting;
  }
  // Mesa's glArrayElement issues the arrays' attribute commands.
  if (ctx->arrays.color.enabled && !ctx->immediate_format.color) api::add_to_immediate_format(*ctx, false);
  if (ctx->arrays.secondary_color.enabled && !ctx->immediate_format.secondary) api::add_to_immediate_format(*ctx, true);
  if (!ctx->inside_begin_end()) return;
  ctx->batch.follow(ctx->current);  // the arrays' values from this vertex on
  // The vertex, as glVertex would issue it: outside glBegin/glEnd it is ignored.
  if (has_vertex) api::emit_vertex(*ctx, position);
}

MGLAPI void APIENTRY mglDrawArrays(GLenum mode, GLint first, GLsizei count) {
  if (count >= 0 && first >= 0 && api::valid_primitive_mode(mode) &&
      lists::record_array_draw(mode, static_cast<std::size_t>(count), [first](std::size_t k) { return first + std::int64_t(k); }))
    return;
  MGL_COMPILE(mglDrawArrays, mode, first, count);
  Context* ctx = api::context_outside_begin_end();
  if (ctx && validate_draw(*ctx, mode, count)) draw_arrays(*ctx, mode, first, count);
}

MGLAPI void APIENTRY mglDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  if (Context* ctx = current_context(); ctx && ctx->lists.recording()) {
    // The indices are read now too (from client memory or the element array buffer).
    if (count >= 0 && api::valid_primitive_mode(mode) && valid_index_type(type) &&
        !lists::inside_begin_end_while_compiling(*ctx)) {
      if (count > 0 && gather_indices(*ctx, count, type, indices)) {
        const std::vector<GLuint> idx = ctx->element_indices;
        lists::record_array_draw(mode, idx.size(), [&idx](std::size_t k) { return std::int64_t{idx[k]}; });
      }
      return;
    }
    MGL_COMPILE(mglDrawElements, mode, count, type, lists::copy_bytes(nullptr, 0));  // fails when executed
  }
  Context* ctx = api::context_outside_begin_end();
  if (ctx && validate_elements(*ctx, mode, count, type)) draw_elements(*ctx, mode, count, type, indices);
}

// While a list is being compiled, the draws below compile as the glDrawArrays and
// glDrawElements they make (§ 5.4), which read the arrays now; with invalid arguments
// they are compiled as they are, to fail when the list runs.
bool recording() {
  const Context* ctx = current_context();
  return ctx && ctx->lists.recording();
}

MGLAPI void APIENTRY mglDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                          const void* indices) {
  if (recording()) {
    if (end >= start && count >= 0 && api::valid_primitive_mode(mode) && valid_index_type(type))
      return mglDrawElements(mode, count, type, indices);
    MGL_COMPILE(mglDrawRangeElements, mode, start, end, count, type, lists::copy_bytes(nullptr, 0));
  }
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (end < start) return record_error(*ctx, GL_INVALID_VALUE);
  // The range is a promise the application makes; indices outside it are read like
  // any other (their effect is undefined, § 2.8).
  if (validate_elements(*ctx, mode, count, type)) draw_elements(*ctx, mode, count, type, indices);
}

MGLAPI void APIENTRY mglMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei primcount) {
  if (recording()) {
    const std::size_t n = primcount > 0 && first && count ? std::size_t(primcount) : 0;
    bool valid = primcount >= 0 && api::valid_primitive_mode(mode);
    for (std::size_t i = 0; i < n; ++i) valid = valid && count[i] >= 0;
    if (valid) {
      for (std::size_t i = 0; i < n; ++i)
        if (count[i] > 0) mglDrawArrays(mode, first[i], count[i]);
      return;
    }
    MGL_COMPILE(mglMultiDrawArrays, mode, lists::copy(first, n), lists::copy(count, n), primcount);
  }
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (primcount < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (primcount == 0) return;
  if (!first || !count) return;
  // Every draw is validated before any is made (as Mesa does): one bad count draws nothing.
  for (GLsizei i = 0; i < primcount; ++i)
    if (!validate_draw(*ctx, mode, count[i])) return;
  for (GLsizei i = 0; i < primcount; ++i) draw_arrays(*ctx, mode, first[i], count[i]);
}

MGLAPI void APIENTRY mglMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                                          GLsizei primcount) {
  if (recording()) {
    // Compiled as the loop of § 2.8 that defines it, as Mesa compiles it: each
    // glDrawElements with a positive count, with its own errors.
    for (GLsizei i = 0; i < primcount && count && indices; ++i)
      if (count[i] > 0) mglDrawElements(mode, count[i], type, indices[i]);
    return;
  }
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (primcount < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (primcount == 0 || !count || !indices) return;
  for (GLsizei i = 0; i < primcount; ++i)
    if (!validate_elements(*ctx, mode, count[i], type)) return;
  for (GLsizei i = 0; i < primcount; ++i) draw_elements(*ctx, mode, count[i], type, indices[i]);
}

// Mesa does not compile the instanced draws: during compilation they are an error at
// once (GL_INVALID_OPERATION) and draw nothing; miniGL does the same.
MGLAPI void APIENTRY mglDrawArraysInstancedARB(GLenum mode, GLint first, GLsizei count, GLsizei primcount) {
  if (recording()) return record_error(*current_context(), GL_INVALID_OPERATION);
  Context* ctx = api::context_outside_begin_end();
  if (ctx && validate_draw(*ctx, mode, count, primcount)) draw_arrays(*ctx, mode, first, count, primcount);
}

MGLAPI void APIENTRY mglDrawElementsInstancedARB(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                                 GLsizei primcount) {
  if (recording()) return record_error(*current_context(), GL_INVALID_OPERATION);
  Context* ctx = api::context_outside_begin_end();
  if (ctx && validate_elements(*ctx, mode, count, type, primcount))
    draw_elements(*ctx, mode, count, type, indices, primcount);
}
