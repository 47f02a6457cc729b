// Client vertex-array state (GL 1.5 § 2.8-2.9, table 6.8): one ClientArray per array,
// the client active texture selector, the buffer bindings of the array and element
// targets, and the GL_EXT_compiled_vertex_array lock. All of it is client state: it is
// what glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) saves and glPopClientAttrib
// restores, so the whole group is one copyable value.
//
// Buffer objects themselves (their names and stores) are server state and live in
// state/buffer_state.hpp; an array or a binding holds a reference to the object, so a
// buffer deleted while a pushed client attribute still names it stays alive until that
// reference is dropped, and a later glGenBuffers that reuses its name never aliases it.
#pragma once

#include "state/varyings.hpp"

#include <GL/gl.h>

#include <array>
#include <cstddef>
#include <memory>

namespace mgl {

struct BufferObject;

// Texture units whose coordinates the arrays and glMultiTexCoord address (GL_MAX_TEXTURE_UNITS,
// as Mesa's llvmpipe reports it).
inline constexpr int kMaxTextureUnits = kVaryingTextureUnits;  // state/varyings.hpp

// One vertex array: glXxxPointer's arguments, the buffer bound to GL_ARRAY_BUFFER when it
// was given (then `pointer` is an offset into that buffer), and glEnableClientState's flag.
struct ClientArray {
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;  // as given: 0 means tightly packed (element_size())
  const void* pointer = nullptr;
  bool enabled = false;
  std::shared_ptr<BufferObject> buffer;  // null: `pointer` addresses client memory
  // `pointer` is an offset into a buffer since deleted (§ 2.9: the binding reverted to
  // zero); it addresses nothing, and the array reads as zero.
  bool detached = false;

  ClientArray() = default;
  ClientArray(GLint size, GLenum type) : size(size), type(type) {}

  // Bytes of one element: `size` components of `type`.
  std::size_t element_size() const;
  // Bytes from one element to the next (§ 2.8: a zero stride means tightly packed).
  std::size_t effective_stride() const { return stride != 0 ? static_cast<std::size_t>(stride) : element_size(); }
};

// Bytes of one component of an array type (0 for types no array accepts).
std::size_t array_type_size(GLenum type);

inline std::size_t ClientArray::element_size() const { return static_cast<std::size_t>(size) * array_type_size(type); }

struct ClientArrayState {
  // Initial sizes and types of table 6.8.
  ClientArray vertex{4, GL_FLOAT};
  ClientArray normal{3, GL_FLOAT};
  ClientArray color{4, GL_FLOAT};
  ClientArray secondary_color{3, GL_FLOAT};
  ClientArray index{1, GL_FLOAT};
  ClientArray fog_coord{1, GL_FLOAT};
  ClientArray edge_flag{1, GL_UNSIGNED_BYTE};  // GLboolean elements
  std::array<ClientArray, kMaxTextureUnits> texcoord{};  // each {4, GL_FLOAT}

  GLenum client_active_texture = GL_TEXTURE0;
  std::shared_ptr<BufferObject> array_buffer;          // GL_ARRAY_BUFFER_BINDING
  std::shared_ptr<BufferObject> element_array_buffer;  // GL_ELEMENT_ARRAY_BUFFER_BINDING

  // glLockArraysEXT: the locked range (count 0: unlocked). Locking promises the arrays do
  // not change; miniGL fetches on every draw anyway, so the lock only affects queries and errors.
  GLint lock_first = 0;
  GLsizei lock_count = 0;

  ClientArray& active_texcoord() { return texcoord[client_active_texture - GL_TEXTURE0]; }
  const ClientArray& active_texcoord() const { return texcoord[client_active_texture - GL_TEXTURE0]; }

  // The array glEnableClientState / glIsEnabled name by `cap` (GL_TEXTURE_COORD_ARRAY: the
  // client active unit's), or null if `cap` names none.
  ClientArray* array_for_capability(GLenum cap);
  const ClientArray* array_for_capability(GLenum cap) const {
    return const_cast<ClientArrayState*>(this)->array_for_capability(cap);
  }
};

inline ClientArray* ClientArrayState::array_for_capability(GLenum cap) {
  switch (cap) {
    case GL_VERTEX_ARRAY: return &vertex;
    case GL_NORMAL_ARRAY: return &normal;
    case GL_COLOR_ARRAY: return &color;
    case GL_SECONDARY_COLOR_ARRAY: return &secondary_color;
    case GL_INDEX_ARRAY: return &index;
    case GL_FOG_COORD_ARRAY: return &fog_coord;
    case GL_EDGE_FLAG_ARRAY: return &edge_flag;
    case GL_TEXTURE_COORD_ARRAY: return &active_texcoord();
    default: return nullptr;
  }
}

inline std::size_t array_type_size(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT: return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

}  // namespace mgl
