// Differential sequences, part 9: the client vertex-array state (GL 1.5 table 6.8) by
// every glGet and glGetPointerv, and glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) with
// buffer objects bound, changed and deleted while pushed. Compiled twice, against
// miniGL's headers and Mesa's; see diff_util.hpp.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

// Client memory the arrays point into; pointers are logged as offsets from it, so both
// sides (each with its own copy) log the same numbers.
alignas(16) unsigned char kData[4096];

// No primitive mode (Mesa accepts GL_LINES_ADJACENCY and its kin, the values after GL_POLYGON).
constexpr GLenum kBadMode = 0x0020;

#ifndef MGL_VAR
#endif

const std::vector<StateVar>& array_state_vars() {
  static const std::vector<StateVar> vars = {
      MGL_STATE_VAR(GL_CLIENT_ACTIVE_TEXTURE, 1),
      MGL_STATE_VAR(GL_VERTEX_ARRAY, 1), MGL_STATE_VAR(GL_VERTEX_ARRAY_SIZE, 1), MGL_STATE_VAR(GL_VERTEX_ARRAY_TYPE, 1),
      MGL_STATE_VAR(GL_VERTEX_ARRAY_STRIDE, 1), MGL_STATE_VAR(GL_VERTEX_ARRAY_BUFFER_BINDING, 1),
      MGL_STATE_VAR(GL_NORMAL_ARRAY, 1), MGL_STATE_VAR(GL_NORMAL_ARRAY_TYPE, 1), MGL_STATE_VAR(GL_NORMAL_ARRAY_STRIDE, 1),
      MGL_STATE_VAR(GL_NORMAL_ARRAY_BUFFER_BINDING, 1),
      MGL_STATE_VAR(GL_COLOR_ARRAY, 1), MGL_STATE_VAR(GL_COLOR_ARRAY_SIZE, 1), MGL_STATE_VAR(GL_COLOR_ARRAY_TYPE, 1),
      MGL_STATE_VAR(GL_COLOR_ARRAY_STRIDE, 1), MGL_STATE_VAR(GL_COLOR_ARRAY_BUFFER_BINDING, 1),
      MGL_STATE_VAR(GL_SECONDARY_COLOR_ARRAY, 1), MGL_STATE_VAR(GL_SECONDARY_COLOR_ARRAY_SIZE, 1),
      MGL_STATE_VAR(GL_SECONDARY_COLOR_ARRAY_TYPE, 1), MGL_STATE_VAR(GL_SECONDARY_COLOR_ARRAY_STRIDE, 1),
      MGL_STATE_VAR(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, 1),
      MGL_STATE_VAR(GL_INDEX_ARRAY, 1), MGL_STATE_VAR(GL_INDEX_ARRAY_TYPE, 1), MGL_STATE_VAR(GL_INDEX_ARRAY_STRIDE, 1),
      MGL_STATE_VAR(GL_INDEX_ARRAY_BUFFER_BINDING, 1),
      MGL_STATE_VAR(GL_FOG_COORD_ARRAY, 1), MGL_STATE_VAR(GL_FOG_COORD_ARRAY_TYPE, 1), MGL_STATE_VAR(GL_FOG_COORD_ARRAY_STRIDE, 1),
      MGL_STATE_VAR(GL_FOG_COORD_ARRAY_BUFFER_BINDING, 1),
      MGL_STATE_VAR(GL_EDGE_FLAG_ARRAY, 1), MGL_STATE_VAR(GL_EDGE_FLAG_ARRAY_STRIDE, 1),
      MGL_STATE_VAR(GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, 1),
      MGL_STATE_VAR(GL_TEXTURE_COORD_ARRAY, 1), MGL_STATE_VAR(GL_TEXTURE_COORD_ARRAY_SIZE, 1),
      MGL_STATE_VAR(GL_TEXTURE_COORD_ARRAY_TYPE, 1), MGL_STATE_VAR(GL_TEXTURE_COORD_ARRAY_STRIDE, 1),
      MGL_STATE_VAR(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 1),
      MGL_STATE_VAR(GL_ARRAY_BUFFER_BINDING, 1), MGL_STATE_VAR(GL_ELEMENT_ARRAY_BUFFER_BINDING, 1),
      MGL_STATE_VAR(GL_ARRAY_ELEMENT_LOCK_FIRST_EXT, 1), MGL_STATE_VAR(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT, 1),
  };
  return vars;
}

// A pointer as glGetPointerv returns it: an offset into kData, or (a buffer offset, or
// null) its value; and whether glGetPointerv wrote it.
void log_pointer(Log& log, const std::string& label, GLenum pname) {
  void* sentinel = &kData[4095];
  void* p = sentinel;
  glGetPointerv(pname, &p);
  const auto v = reinterpret_cast<std::uintptr_t>(p), base = reinterpret_cast<std::uintptr_t>(kData);
  if (p == sentinel)
    log.text(label, "unwritten");
  else if (v >= base && v < base + sizeof kData)
    log.integer(label + " (offset into the client data)", static_cast<long long>(v - base));
  else
    log.integer(label, static_cast<long long>(v));
  err(log, label + " error");
}

constexpr std::pair<GLenum, const char*> kPointers[] = {
    {GL_VERTEX_ARRAY_POINTER, "GL_VERTEX_ARRAY_POINTER"},
    {GL_NORMAL_ARRAY_POINTER, "GL_NORMAL_ARRAY_POINTER"},
    {GL_COLOR_ARRAY_POINTER, "GL_COLOR_ARRAY_POINTER"},
    {GL_SECONDARY_COLOR_ARRAY_POINTER, "GL_SECONDARY_COLOR_ARRAY_POINTER"},
    {GL_INDEX_ARRAY_POINTER, "GL_INDEX_ARRAY_POINTER"},
    {GL_FOG_COORD_ARRAY_POINTER, "GL_FOG_COORD_ARRAY_POINTER"},
    {GL_EDGE_FLAG_ARRAY_POINTER, "GL_EDGE_FLAG_ARRAY_POINTER"},
    {GL_TEXTURE_COORD_ARRAY_POINTER, "GL_TEXTURE_COORD_ARRAY_POINTER"},
    {GL_FEEDBACK_BUFFER_POINTER, "GL_FEEDBACK_BUFFER_POINTER"},
    {GL_SELECTION_BUFFER_POINTER, "GL_SELECTION_BUFFER_POINTER"},
};

// Every array's state, each texture unit's coordinate array (through the client active
// texture, which is restored), every pointer, and the buffer names in use.
void array_state(Log& log, const std::string& label) {
  for (const StateVar& v : array_state_vars()) {
    StateVar named = v;
    const std::string name = label + " " + v.name;
    named.name = name.c_str();
    query_all(log, named);
  }
  for (const auto& [pname, name] : kPointers) log_pointer(log, label + " " + name, pname);
  GLint active = 0;
  glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &active);
  for (int unit = 0; unit < 4; ++unit) {
    const std::string u = label + " unit " + std::to_string(unit);
    glClientActiveTexture(GL_TEXTURE0 + unit);
    log.flag(u + " glIsEnabled(GL_TEXTURE_COORD_ARRAY)", glIsEnabled(GL_TEXTURE_COORD_ARRAY) != GL_FALSE);
    query_int(log, u + " GL_TEXTURE_COORD_ARRAY_SIZE", GL_TEXTURE_COORD_ARRAY_SIZE, 1);
    query_int(log, u + " GL_TEXTURE_COORD_ARRAY_TYPE", GL_TEXTURE_COORD_ARRAY_TYPE, 1);
    query_int(log, u + " GL_TEXTURE_COORD_ARRAY_STRIDE", GL_TEXTURE_COORD_ARRAY_STRIDE, 1);
    query_int(log, u + " GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING", GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 1);
    log_pointer(log, u + " GL_TEXTURE_COORD_ARRAY_POINTER", GL_TEXTURE_COORD_ARRAY_POINTER);
  }
  glClientActiveTexture(static_cast<GLenum>(active));
  for (GLuint b = 1; b <= 4; ++b) log.flag(label + " glIsBuffer(" + std::to_string(b) + ")", glIsBuffer(b) != GL_FALSE);
  static const GLenum caps[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                                GL_INDEX_ARRAY,  GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_TEXTURE_COORD_ARRAY};
  for (GLenum cap : caps) log.flag(label + " glIsEnabled(" + hex(cap) + ")", glIsEnabled(cap) != GL_FALSE);
  err(log, label + " array queries");
}

// Every array given a non-default pointer (into kData, or offsets into the buffer bound
// to GL_ARRAY_BUFFER then), size, type and stride, and enabled; texture units 0 and 2.
void set_arrays(GLsizei stride_offset) {
  glVertexPointer(3, GL_SHORT, 8 + stride_offset, kData + 16);
  glNormalPointer(GL_BYTE, 4 + stride_offset, kData + 32);
  glColorPointer(3, GL_UNSIGNED_BYTE, 12 + stride_offset, kData + 48);
  glSecondaryColorPointer(3, GL_FLOAT, 16 + stride_offset, kData + 64);
  glIndexPointer(GL_SHORT, 2 + stride_offset, kData + 80);
  glFogCoordPointer(GL_DOUBLE, 8 + stride_offset, kData + 96);
  glEdgeFlagPointer(1 + stride_offset, kData + 112);
  glClientActiveTexture(GL_TEXTURE2);
  glTexCoordPointer(2, GL_INT, 20 + stride_offset, kData + 128);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  glTexCoordPointer(1, GL_DOUBLE, 24 + stride_offset, kData + 144);
  static const GLenum caps[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                                GL_INDEX_ARRAY,  GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_TEXTURE_COORD_ARRAY};
  for (GLenum cap : caps) glEnableClientState(cap);
}

// The GL 1.5 initial array state (table 6.8).
void default_arrays() {
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glVertexPointer(4, GL_FLOAT, 0, nullptr);
  glNormalPointer(GL_FLOAT, 0, nullptr);
  glColorPointer(4, GL_FLOAT, 0, nullptr);
  glSecondaryColorPointer(3, GL_FLOAT, 0, nullptr);
  glIndexPointer(GL_FLOAT, 0, nullptr);
  glFogCoordPointer(GL_FLOAT, 0, nullptr);
  glEdgeFlagPointer(0, nullptr);
  for (int unit = 0; unit < 4; ++unit) {
    glClientActiveTexture(GL_TEXTURE0 + unit);
    glTexCoordPointer(4, GL_FLOAT, 0, nullptr);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  glClientActiveTexture(GL_TEXTURE0);
  static const GLenum caps[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                                GL_INDEX_ARRAY,  GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY};
  for (GLenum cap : caps) glDisableClientState(cap);
}

}  // namespace

void arrays_state_queries(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  array_state(log, "default");
  // Bad names: glGetPointerv records GL_INVALID_ENUM and writes nothing.
  log_pointer(log, "glGetPointerv(GL_VERTEX_ARRAY_SIZE)", GL_VERTEX_ARRAY_SIZE);
  log_pointer(log, "glGetPointerv(0)", 0);
  set_arrays(0);
  err(log, "set_arrays");
  array_state(log, "client arrays");
  // Offsets into buffer objects: each array keeps the buffer bound when it was given.
  GLuint buffers[3] = {0, 0, 0};
  glGenBuffers(3, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, 256, nullptr, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(std::uintptr_t{24}));
  glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ARRAY_BUFFER, 256, nullptr, GL_STATIC_DRAW);
  glColorPointer(4, GL_UNSIGNED_BYTE, 4, reinterpret_cast<const void*>(std::uintptr_t{8}));
  glClientActiveTexture(GL_TEXTURE2);
  glTexCoordPointer(3, GL_SHORT, 0, reinterpret_cast<const void*>(std::uintptr_t{40}));
  glClientActiveTexture(GL_TEXTURE0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
  glLockArraysEXT(1, 3);
  err(log, "arrays in buffers");
  array_state(log, "arrays in buffers");
  // Deleting a buffer unbinds it from its arrays and targets; their pointers stay.
  glDeleteBuffers(1, &buffers[1]);
  err(log, "glDeleteBuffers");
  array_state(log, "after deleting a buffer");
  glUnlockArraysEXT();
  glDeleteBuffers(3, buffers);
  default_arrays();
  err(log, "default_arrays");
  array_state(log, "back to the defaults");
}

// glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) saves the whole of table 6.8 and
// glPopClientAttrib restores it; GL_CLIENT_PIXEL_STORE_BIT leaves it alone.
void arrays_push_pop(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  GLuint buffers[3] = {0, 0, 0};
  glGenBuffers(3, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  set_arrays(0);
  glNormalPointer(GL_SHORT, 0, reinterpret_cast<const void*>(std::uintptr_t{12}));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
  glClientActiveTexture(GL_TEXTURE1);
  glLockArraysEXT(2, 5);
  err(log, "setup");
  array_state(log, "before the push");
  const std::pair<GLbitfield, const char*> masks[] = {{GL_CLIENT_VERTEX_ARRAY_BIT, "GL_CLIENT_VERTEX_ARRAY_BIT"},
                                                      {GL_CLIENT_PIXEL_STORE_BIT, "GL_CLIENT_PIXEL_STORE_BIT"},
                                                      {GL_CLIENT_ALL_ATTRIB_BITS, "GL_CLIENT_ALL_ATTRIB_BITS"}};
  for (const auto& [mask, name] : masks) {
    MGL_CALL(log, glPushClientAttrib(mask));
    // Everything changed: pointers, strides, enables, the bindings, the active texture
    // and the lock.
    glUnlockArraysEXT();
    glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ARRAY_BUFFER, 64, nullptr, GL_STATIC_DRAW);
    set_arrays(4);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORD_ARRAY);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glClientActiveTexture(GL_TEXTURE3);
    glLockArraysEXT(0, 9);
    err(log, std::string("changes under ") + name);
    array_state(log, std::string("under ") + name);
    MGL_CALL(log, glPopClientAttrib());
    array_state(log, std::string("after popping ") + name);
    // Back to the state before the push for the next mask.
    glUnlockArraysEXT();
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    set_arrays(0);
    glNormalPointer(GL_SHORT, 0, reinterpret_cast<const void*>(std::uintptr_t{12}));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
    glClientActiveTexture(GL_TEXTURE1);
    glLockArraysEXT(2, 5);
  }
  // Nested: the inner pop restores the inner level, the outer pop the outer one.
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glVertexPointer(2, GL_INT, 0, kData + 200);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  glVertexPointer(4, GL_DOUBLE, 0, kData + 300);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopClientAttrib();
  err(log, "nested: inner pop");
  array_state(log, "nested: after the inner pop");
  glPopClientAttrib();
  err(log, "nested: outer pop");
  array_state(log, "nested: after the outer pop");
  glUnlockArraysEXT();
  glDeleteBuffers(3, buffers);
  default_arrays();
  err(log, "at the end");
}

// Buffers deleted while pushed: the arrays get back the (deleted) objects they pointed
// into, with their names; the bindings are restored by name, which makes the name a
// new, empty buffer (glIsBuffer true again). Drawing from the restored arrays reads the
// deleted buffers' data.
void arrays_push_pop_deleted_buffers(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glViewport(0, 0, env.width, env.height);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // One triangle over most of the window, its positions in buffer 1, its colours in
  // buffer 2, its indices in buffer 3.
  const GLfloat positions[6] = {-0.9f, -0.85f, 0.8f, -0.7f, -0.1f, 0.9f};
  const GLubyte colors[12] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
  const GLubyte indices[3] = {0, 1, 2};
  const GLuint buffers[3] = {1, 2, 3};
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof positions, positions, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ARRAY_BUFFER, sizeof colors, colors, GL_STATIC_DRAW);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  err(log, "setup");
  array_state(log, "before the push");
  MGL_CALL(log, glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT));
  glDeleteBuffers(3, buffers);
  err(log, "glDeleteBuffers while pushed");
  array_state(log, "deleted while pushed");
  MGL_CALL(log, glPopClientAttrib());
  array_state(log, "after the pop");
  GLint size = -1;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  log.integer("GL_BUFFER_SIZE of the array buffer after the pop", size);
  glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  log.integer("GL_BUFFER_SIZE of the element array buffer after the pop", size);
  err(log, "buffer sizes");
  // The arrays read the deleted buffers' data.
  glDrawArrays(GL_TRIANGLES, 0, 3);
  err(log, "glDrawArrays from the restored arrays");
  glFinish();
  log_pixels(log, env, "drawn from the restored arrays");
  glDeleteBuffers(3, buffers);
  default_arrays();
  err(log, "at the end");
}


// Every array draw compiled into a list (§ 5.4: the arrays and indices are read when
// the list is compiled): drawn by glCallList after the arrays changed, against the same
// draws made directly from the arrays as they were; invalid arguments at compile time
// and when the list runs, under GL_COMPILE and GL_COMPILE_AND_EXECUTE; the instanced
// draws; glArrayElement outside glBegin/glEnd.
void arrays_in_lists(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glViewport(0, 0, env.width, env.height);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  // 12 vertices: four triangles over the window, colours per vertex.
  GLfloat pos[24], col[48];
  for (int k = 0; k < 12; ++k) {
    const float t = static_cast<float>(k) / 12.0f;
    pos[2 * k] = -0.9f + 1.7f * t + (k % 3 == 1 ? 0.12f : 0.0f);
    pos[2 * k + 1] = (k % 3 == 2 ? 0.85f : -0.8f) + 0.05f * t;
    col[4 * k] = t, col[4 * k + 1] = 1.0f - t, col[4 * k + 2] = k % 2 ? 1.0f : 0.25f, col[4 * k + 3] = 1.0f;
  }
  GLfloat saved_pos[24], saved_col[48];
  std::memcpy(saved_pos, pos, sizeof pos);
  std::memcpy(saved_col, col, sizeof col);
  const GLint firsts[3] = {0, 6, 3};
  const GLsizei counts[3] = {3, 6, 0};
  const GLubyte ub[6] = {0, 1, 2, 9, 10, 11};
  const GLushort us[6] = {3, 4, 5, 6, 7, 8};
  const GLuint ui[3] = {11, 5, 0};
  const GLvoid* multi[2] = {ub, ub + 3};
  const GLsizei multi_counts[2] = {3, 3};
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glColorPointer(4, GL_FLOAT, 0, col);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  struct Draw {
    const char* name;
    void (*draw)(const GLint*, const GLsizei*, const GLubyte*, const GLushort*, const GLuint*, const GLvoid* const*,
                 const GLsizei*);
  };
  const Draw draws[] = {
      {"glDrawRangeElements", [](const GLint*, const GLsizei*, const GLubyte* b, const GLushort* s, const GLuint*,
                                  const GLvoid* const*, const GLsizei*) {
         glDrawRangeElements(GL_TRIANGLES, 0, 11, 6, GL_UNSIGNED_BYTE, b);
         glDrawRangeElements(GL_TRIANGLE_STRIP, 3, 8, 6, GL_UNSIGNED_SHORT, s);
       }},
      {"glMultiDrawArrays", [](const GLint* f, const GLsizei* c, const GLubyte*, const GLushort*, const GLuint*,
                                const GLvoid* const*, const GLsizei*) { glMultiDrawArrays(GL_TRIANGLES, f, c, 3); }},
      {"glMultiDrawElements", [](const GLint*, const GLsizei*, const GLubyte*, const GLushort*, const GLuint* i,
                                  const GLvoid* const* m, const GLsizei* mc) {
         glMultiDrawElements(GL_TRIANGLES, mc, GL_UNSIGNED_BYTE, m, 2);
         glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, i);
       }},
      {"glArrayElement inside glBegin/glEnd", [](const GLint*, const GLsizei*, const GLubyte*, const GLushort*,
                                                  const GLuint*, const GLvoid* const*, const GLsizei*) {
         glBegin(GL_TRIANGLE_FAN);
         for (GLint k : {0, 4, 8, 11}) glArrayElement(k);
         glEnd();
       }},
  };
  for (const Draw& d : draws) {
    // Directly, from the arrays as they are.
    glClear(GL_COLOR_BUFFER_BIT);
    d.draw(firsts, counts, ub, us, ui, multi, multi_counts);
    err(log, std::string(d.name) + " directly");
    glFinish();
    log_pixels(log, env, std::string(d.name) + " directly");
    for (GLenum mode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE}) {
      const std::string m = mode == GL_COMPILE ? " GL_COMPILE" : " GL_COMPILE_AND_EXECUTE";
      glClear(GL_COLOR_BUFFER_BIT);
      glNewList(1, mode);
      d.draw(firsts, counts, ub, us, ui, multi, multi_counts);
      err(log, std::string(d.name) + m + " compiling");
      glEndList();
      glFinish();
      log_pixels(log, env, std::string(d.name) + m + " while compiling");
      // The arrays change; the list keeps what it read.
      for (GLfloat& x : pos) x *= 0.5f;
      for (GLfloat& c : col) c = 1.0f - c;
      glClear(GL_COLOR_BUFFER_BIT);
      glCallList(1);
      err(log, std::string(d.name) + m + " glCallList");
      glFinish();
      log_pixels(log, env, std::string(d.name) + m + " from the list");
      std::memcpy(pos, saved_pos, sizeof pos);
      std::memcpy(col, saved_col, sizeof col);
    }
  }
  // Invalid arguments: the error at compile time, and when the list runs.
  const GLint bad_first[2] = {0, 3};
  const GLsizei bad_counts[2] = {3, -1};
  const GLsizei bad_multi_counts[2] = {3, -2};
  struct Bad {
    const char* name;
    void (*call)(const GLint*, const GLsizei*, const GLsizei*, const GLubyte*, const GLvoid* const*);
  };
  const Bad bads[] = {
      {"glDrawRangeElements bad mode", [](const GLint*, const GLsizei*, const GLsizei*, const GLubyte* b,
                                          const GLvoid* const*) { glDrawRangeElements(kBadMode, 0, 11, 3, GL_UNSIGNED_BYTE, b); }},
      {"glDrawRangeElements negative count", [](const GLint*, const GLsizei*, const GLsizei*, const GLubyte* b,
                                                const GLvoid* const*) { glDrawRangeElements(GL_TRIANGLES, 0, 11, -3, GL_UNSIGNED_BYTE, b); }},
      {"glDrawRangeElements bad type", [](const GLint*, const GLsizei*, const GLsizei*, const GLubyte* b,
                                          const GLvoid* const*) { glDrawRangeElements(GL_TRIANGLES, 0, 11, 3, GL_FLOAT, b); }},
      {"glDrawRangeElements end < start", [](const GLint*, const GLsizei*, const GLsizei*, const GLubyte* b,
                                             const GLvoid* const*) { glDrawRangeElements(GL_TRIANGLES, 5, 4, 3, GL_UNSIGNED_BYTE, b); }},
      {"glMultiDrawArrays bad mode", [](const GLint* f, const GLsizei*, const GLsizei*, const GLubyte*,
                                        const GLvoid* const*) {
         const GLsizei c[2] = {3, 3};
         glMultiDrawArrays(kBadMode, f, c, 2);
       }},
      {"glMultiDrawArrays negative primcount", [](const GLint* f, const GLsizei* c, const GLsizei*, const GLubyte*,
                                                  const GLvoid* const*) { glMultiDrawArrays(GL_TRIANGLES, f, c, -1); }},
      {"glMultiDrawArrays a negative count", [](const GLint* f, const GLsizei* c, const GLsizei*, const GLubyte*,
                                                const GLvoid* const*) { glMultiDrawArrays(GL_TRIANGLES, f, c, 2); }},
      {"glMultiDrawElements bad mode", [](const GLint*, const GLsizei*, const GLsizei*, const GLubyte*,
                                          const GLvoid* const* m) {
         const GLsizei c[2] = {3, 3};
         glMultiDrawElements(kBadMode, c, GL_UNSIGNED_BYTE, m, 2);
       }},
      {"glMultiDrawElements bad type", [](const GLint*, const GLsizei*, const GLsizei*, const GLubyte*,
                                          const GLvoid* const* m) {
         const GLsizei c[2] = {3, 3};
         glMultiDrawElements(GL_TRIANGLES, c, GL_DOUBLE, m, 2);
       }},
      {"glMultiDrawElements a negative count", [](const GLint*, const GLsizei*, const GLsizei* mc, const GLubyte*,
                                                  const GLvoid* const* m) { glMultiDrawElements(GL_TRIANGLES, mc, GL_UNSIGNED_BYTE, m, 2); }},
      {"glMultiDrawElements negative primcount", [](const GLint*, const GLsizei*, const GLsizei*, const GLubyte*,
                                                    const GLvoid* const* m) {
         const GLsizei c[2] = {3, 3};
         glMultiDrawElements(GL_TRIANGLES, c, GL_UNSIGNED_BYTE, m, -1);
       }},
      {"glDrawArraysInstancedARB", [](const GLint*, const GLsizei*, const GLsizei*, const GLubyte*,
                                      const GLvoid* const*) { glDrawArraysInstancedARB(GL_TRIANGLES, 0, 6, 2); }},
      {"glDrawElementsInstancedARB", [](const GLint*, const GLsizei*, const GLsizei*, const GLubyte* b,
                                        const GLvoid* const*) { glDrawElementsInstancedARB(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, b, 2); }},
      {"glDrawArraysInstancedARB bad mode", [](const GLint*, const GLsizei*, const GLsizei*, const GLubyte*,
                                               const GLvoid* const*) { glDrawArraysInstancedARB(kBadMode, 0, 6, 2); }},
  };
  for (const Bad& b : bads) {
    for (GLenum mode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE}) {
      const std::string m = mode == GL_COMPILE ? " GL_COMPILE" : " GL_COMPILE_AND_EXECUTE";
      glClear(GL_COLOR_BUFFER_BIT);
      glNewList(1, mode);
      b.call(bad_first, bad_counts, bad_multi_counts, ub, multi);
      // Mesa compiles a glDrawElements of a bad type as GL_INVALID_VALUE; GL 1.5 § 2.8
      // says GL_INVALID_ENUM.
      const bool bad_type = std::string(b.name) == "glMultiDrawElements bad type";
      Entry& compiled = err(log, std::string(b.name) + m + " compiling");
      if (bad_type && mode == GL_COMPILE_AND_EXECUTE) compiled.spec({double(GL_INVALID_ENUM)});
      glEndList();
      err(log, std::string(b.name) + m + " glEndList");
      glFinish();
      log_pixels(log, env, std::string(b.name) + m + " while compiling");
      glClear(GL_COLOR_BUFFER_BIT);
      glCallList(1);
      Entry& called = err(log, std::string(b.name) + m + " glCallList");
      if (bad_type) called.spec({double(GL_INVALID_ENUM)});
      glFinish();
      log_pixels(log, env, std::string(b.name) + m + " from the list");
    }
  }
  // glArrayElement outside glBegin/glEnd sets the current values from the arrays: in a
  // list, from the arrays as they were at compile time.
  glNormalPointer(GL_FLOAT, 0, pos);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (GLenum mode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE}) {
    const std::string m = mode == GL_COMPILE ? " GL_COMPILE" : " GL_COMPILE_AND_EXECUTE";
    glColor4f(0.5f, 0.5f, 0.5f, 0.5f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glNewList(1, mode);
    glArrayElement(5);
    glEndList();
    err(log, "glArrayElement outside glBegin/glEnd" + m + " compiling");
    query_float(log, "GL_CURRENT_COLOR after compiling" + m, GL_CURRENT_COLOR, 4);
    query_float(log, "GL_CURRENT_NORMAL after compiling" + m, GL_CURRENT_NORMAL, 3);
    for (GLfloat& c : col) c = 0.125f;
    for (GLfloat& x : pos) x = 0.75f;
    glColor4f(0.5f, 0.5f, 0.5f, 0.5f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glCallList(1);
    err(log, "glArrayElement outside glBegin/glEnd" + m + " glCallList");
    query_float(log, "GL_CURRENT_COLOR after glCallList" + m, GL_CURRENT_COLOR, 4);
    query_float(log, "GL_CURRENT_NORMAL after glCallList" + m, GL_CURRENT_NORMAL, 3);
    std::memcpy(pos, saved_pos, sizeof pos);
    std::memcpy(col, saved_col, sizeof col);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDeleteLists(1, 1);
  default_arrays();
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glNormal3f(0.0f, 0.0f, 1.0f);
  err(log, "at the end");
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
