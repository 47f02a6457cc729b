// Buffer objects (GL 1.5 § 2.9, table 6.9): the objects glGenBuffers names and
// glBufferData fills. The context owns the name table; bindings and vertex arrays hold
// shared references (state/client_arrays.hpp), so an object lives as long as anything
// still refers to it.
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace mgl {

struct BufferObject {
  explicit BufferObject(GLuint name) : name(name) {}

  GLuint name;
  std::vector<std::uint8_t> data;  // GL_BUFFER_SIZE bytes
  GLenum usage = GL_STATIC_DRAW;
  GLenum access = GL_READ_WRITE;
  bool mapped = false;
  void* map_pointer = nullptr;  // GL_BUFFER_MAP_POINTER

  std::size_t size() const { return data.size(); }
};

// Names in use (§ 2.9: glGenBuffers marks names used; glBindBuffer of an unused name
// creates the object) and the objects behind them.
struct BufferObjectTable {
  std::unordered_map<GLuint, std::shared_ptr<BufferObject>> objects;  // a name marked by glGenBuffers maps to null
  GLuint max_name = 0;  // the largest name ever used: glGenBuffers continues after it, as Mesa

  // The object `name` names, or null (name 0, unused names, names only generated).
  std::shared_ptr<BufferObject> find(GLuint name) const {
    const auto it = objects.find(name);
    return it == objects.end() ? nullptr : it->second;
  }
};

}  // namespace mgl
