// Buffer objects (GL 1.5 § 2.9): glGenBuffers, glDeleteBuffers, glIsBuffer,
// glBindBuffer, glBufferData, glBufferSubData, glGetBufferSubData, glMapBuffer,
// glUnmapBuffer, glGetBufferParameteriv, glGetBufferPointerv.
//
// Errors in Mesa's order: the target (GL_INVALID_ENUM), then no buffer bound to it
// (GL_INVALID_OPERATION), then sizes and offsets (GL_INVALID_VALUE), then enums of the
// data (usage: GL_INVALID_ENUM), then the mapped state (GL_INVALID_OPERATION).
// glMapBuffer checks its access before the target, as Mesa does.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "state/buffer_state.hpp"
#include "util/names.hpp"

#include <algorithm>
#include <cstring>
#include <new>
#include <stdexcept>
#include <vector>

using namespace mgl;

namespace {

// The binding point `target` names, or null (GL_INVALID_ENUM recorded).
std::shared_ptr<BufferObject>* binding(Context& ctx, GLenum target) {
  switch (target) {
    case GL_ARRAY_BUFFER: return &ctx.arrays.array_buffer;
    case GL_ELEMENT_ARRAY_BUFFER: return &ctx.arrays.element_array_buffer;
    default: record_error(ctx, GL_INVALID_ENUM); return nullptr;
  }
}

// The buffer bound to `target`, or null with the error recorded.
BufferObject* bound(Context& ctx, GLenum target) {
  std::shared_ptr<BufferObject>* b = binding(ctx, target);
  if (!b) return nullptr;
  if (!*b) record_error(ctx, GL_INVALID_OPERATION);
  return b->get();
}

bool valid_usage(GLenum usage) {
  switch (usage) {
    case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY:
    case GL_STATIC_DRAW: case GL_STATIC_READ: case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY: return true;
    default: return false;
  }
}

void unmap(BufferObject& b) {
  b.mapped = false;
  b.map_pointer = nullptr;
  b.access = GL_READ_WRITE;
}

// glBufferSubData / glGetBufferSubData range checks; false with the error recorded.
bool valid_range(Context& ctx, const BufferObject& b, GLintptr offset, GLsizeiptr size) {
  if (size < 0 || offset < 0 || static_cast<std::uint64_t>(offset) + static_cast<std::uint64_t>(size) > b.size()) {
    record_error(ctx, GL_INVALID_VALUE);
    return false;
  }
  if (b.mapped) {
    record_error(ctx, GL_INVALID_OPERATION);
    return false;
  }
  return true;
}

}  // namespace

MGLAPI void APIENTRY mglGenBuffers(GLsizei n, GLuint* buffers) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (n < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (!buffers) return;
  BufferObjectTable& t = ctx->buffers;
  if (n == 0) return;
  const GLuint first = free_name_block(t.max_name, GLuint(n), [&](GLuint k) { return t.objects.count(k) != 0; });
  if (first == 0) return record_error(*ctx, GL_OUT_OF_MEMORY);
  for (GLsizei i = 0; i < n; ++i) {
    t.objects.emplace(first + GLuint(i), nullptr);
    buffers[i] = first + GLuint(i);
  }
  t.max_name = std::max(t.max_name, first + GLuint(n - 1));
}

MGLAPI void APIENTRY mglDeleteBuffers(GLsizei n, const GLuint* buffers) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (n < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (!buffers) return;
  ClientArrayState& a = ctx->arrays;
  for (GLsizei i = 0; i < n; ++i) {
    if (buffers[i] == 0) continue;  // silently ignored (§ 2.9)
    const auto it = ctx->buffers.objects.find(buffers[i]);
    if (it == ctx->buffers.objects.end()) continue;
    if (const std::shared_ptr<BufferObject> b = it->second) {
      // § 2.9: every binding of the object in this context reverts to zero, the arrays'
      // too; an array's pointer is then an offset into nothing.
      if (a.array_buffer == b) a.array_buffer.reset();
      if (a.element_array_buffer == b) a.element_array_buffer.reset();
      auto detach = [&b](ClientArray& array) {
        if (array.buffer != b) return;
        array.buffer.reset();
        array.detached = true;
      };
      for (ClientArray* array : {&a.vertex, &a.normal, &a.color, &a.secondary_color, &a.index, &a.fog_coord,
                                 &a.edge_flag})
        detach(*array);
      for (ClientArray& t : a.texcoord) detach(t);
      unmap(*b);
    }
    ctx->buffers.objects.erase(it);
  }
}

MGLAPI GLboolean APIENTRY mglIsBuffer(GLuint buffer) {
  Context* ctx = api::context_outside_begin_end();
  // A name only generated names no object yet (as in Mesa).
  return ctx && ctx->buffers.find(buffer) ? GL_TRUE : GL_FALSE;
}

MGLAPI void APIENTRY mglBindBuffer(GLenum target, GLuint buffer) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  std::shared_ptr<BufferObject>* b = binding(*ctx, target);
  if (!b) return;
  if (buffer == 0) return b->reset();
  std::shared_ptr<BufferObject>& object = ctx->buffers.objects[buffer];
  // § 2.9: binding an unused name (or one only generated) creates the object.
  if (!object) object = std::make_shared<BufferObject>(buffer);
  ctx->buffers.max_name = std::max(ctx->buffers.max_name, buffer);
  *b = object;
}

MGLAPI void APIENTRY mglBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  BufferObject* b = bound(*ctx, target);
  if (!b) return;
  if (size < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (!valid_usage(usage)) return record_error(*ctx, GL_INVALID_ENUM);
  // § 2.5: a store that cannot be had is GL_OUT_OF_MEMORY (never an exception through
  // the C entry point); the buffer keeps its old store and mapping.
  std::vector<std::uint8_t> store;
  try {
    store.assign(static_cast<std::size_t>(size), 0);
  } catch (const std::bad_alloc&) {
    return record_error(*ctx, GL_OUT_OF_MEMORY);
  } catch (const std::length_error&) {
    return record_error(*ctx, GL_OUT_OF_MEMORY);
  }
  // A mapped buffer is unmapped first, as Mesa does.
  unmap(*b);
  b->data = std::move(store);
  if (data && size > 0) std::memcpy(b->data.data(), data, static_cast<std::size_t>(size));
  b->usage = usage;
}

MGLAPI void APIENTRY mglBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  BufferObject* b = bound(*ctx, target);
  if (!b || !valid_range(*ctx, *b, offset, size)) return;
  if (data && size > 0) std::memcpy(b->data.data() + offset, data, static_cast<std::size_t>(size));
}

MGLAPI void APIENTRY mglGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  BufferObject* b = bound(*ctx, target);
  if (!b || !valid_range(*ctx, *b, offset, size)) return;
  if (data && size > 0) std::memcpy(data, b->data.data() + offset, static_cast<std::size_t>(size));
}

MGLAPI void* APIENTRY mglMapBuffer(GLenum target, GLenum access) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return nullptr;
  if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE) {
    record_error(*ctx, GL_INVALID_ENUM);
    return nullptr;
  }
  BufferObject* b = bound(*ctx, target);
  if (!b) return nullptr;
  // Already mapped, or nothing to map (Mesa: "buffer size = 0").
  if (b->mapped || b->size() == 0) {
    record_error(*ctx, GL_INVALID_OPERATION);
    return nullptr;
  }
  b->mapped = true;
  b->access = access;
  b->map_pointer = b->data.data();
  return b->map_pointer;
}

MGLAPI GLboolean APIENTRY mglUnmapBuffer(GLenum target) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return GL_FALSE;
  BufferObject* b = bound(*ctx, target);
  if (!b) return GL_FALSE;
  if (!b->mapped) {
    record_error(*ctx, GL_INVALID_OPERATION);
    return GL_FALSE;
  }
  unmap(*b);
  return GL_TRUE;  // the store cannot be corrupted in memory
}

MGLAPI void APIENTRY mglGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const BufferObject* b = bound(*ctx, target);
  if (!b) return;
  GLint value = 0;
  switch (pname) {
    case GL_BUFFER_SIZE: value = static_cast<GLint>(b->size()); break;
    case GL_BUFFER_USAGE: value = static_cast<GLint>(b->usage); break;
    case GL_BUFFER_ACCESS: value = static_cast<GLint>(b->access); break;
    case GL_BUFFER_MAPPED: value = b->mapped ? GL_TRUE : GL_FALSE; break;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
  if (params) *params = value;
}

MGLAPI void APIENTRY mglGetBufferPointerv(GLenum target, GLenum pname, void** params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  // Mesa checks pname before the target.
  if (pname != GL_BUFFER_MAP_POINTER) return record_error(*ctx, GL_INVALID_ENUM);
  const BufferObject* b = bound(*ctx, target);
  if (b && params) *params = b->map_pointer;
}
