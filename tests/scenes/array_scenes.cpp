// Vertex arrays and buffer objects (GL 1.5 § 2.8-2.9). Each scene comes in variants that
// draw the same geometry through different paths -- glBegin/glEnd with glColor/glVertex
// ("_immediate"), glDrawArrays, glDrawElements with each index type, glDrawRangeElements,
// glMultiDraw*, glArrayElement, buffer objects, glInterleavedArrays, the instanced draws --
// so that the render tests can require the variants to be bit-identical in miniGL and
// each of them to agree with Mesa.
#define GL_GLEXT_PROTOTYPES  // Mesa's side: the GL 1.5 and extension prototypes of glext.h
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

namespace {

// The ten primitive modes, one per cell of a 5x2 grid, with smooth colours and depth.
struct Mesh {
  std::vector<float> position;  // xyz
  std::vector<float> color;     // rgba
  struct Range {
    GLenum mode;
    int first, count;
  };
  std::vector<Range> ranges;
  int size() const { return static_cast<int>(position.size() / 3); }
};

// Seeds from 10 on replace the GL_QUADS cell by a second GL_TRIANGLES cell: llvmpipe
// splits indexed quads along the other diagonal than quads given in order, so indexed
// quads cannot render what glBegin(GL_QUADS) renders (miniGL follows llvmpipe).
Mesh mode_mesh(const mgl::harness::SceneParams& p) {
  Mesh m;
  Rng rng(p.seed);
  const GLenum quads = p.seed < 10 ? GL_QUADS : GL_TRIANGLES;
  const GLenum modes[] = {GL_POINTS,         GL_LINES,        GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                          GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, quads,         GL_QUAD_STRIP, GL_POLYGON};
  const float cw = static_cast<float>(p.width) / 5.0f, ch = static_cast<float>(p.height) / 2.0f;
  for (int k = 0; k < 10; ++k) {
    const float x0 = cw * static_cast<float>(k % 5), y0 = ch * static_cast<float>(k / 5);
    const int n = modes[k] == GL_POLYGON || modes[k] == GL_TRIANGLE_FAN ? 7 : 12;
    m.ranges.push_back({modes[k], m.size(), n});
    for (int i = 0; i < n; ++i) {
      float x, y;
      if (modes[k] == GL_POLYGON || modes[k] == GL_TRIANGLE_FAN) {
        // A convex fan: the centre (fan only) and points on an arc.
        const float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(n);
        x = 0.5f + 0.45f * std::cos(a);
        y = 0.5f + 0.45f * std::sin(a);
        if (modes[k] == GL_TRIANGLE_FAN && i == 0) x = y = 0.5f;
      } else if (modes[k] == GL_TRIANGLE_STRIP || modes[k] == GL_QUAD_STRIP) {
        x = 0.05f + 0.9f * static_cast<float>(i / 2) / 5.0f;
        y = (i % 2) ? rng.range(0.6f, 0.95f) : rng.range(0.05f, 0.4f);
      } else if (k == 7) {
        // Three convex quads in a row.
        const int q = i / 4, c = i % 4;
        const float qx = 0.05f + 0.3f * static_cast<float>(q);
        const float cx[4] = {0.0f, 0.28f, 0.25f, 0.02f}, cy[4] = {0.1f, 0.15f, 0.9f, 0.8f};
        x = qx + cx[c];
        y = cy[c] + 0.05f * rng.uniform();
      } else {
        x = rng.range(0.05f, 0.95f);
        y = rng.range(0.05f, 0.95f);
      }
      m.position.insert(m.position.end(), {x0 + cw * x, y0 + ch * y, rng.range(-0.9f, 0.9f)});
      m.color.insert(m.color.end(), {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()});
    }
  }
  return m;
}

void mode_state(const mgl::harness::SceneParams& p) {
  pixel_projection(p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glPointSize(3.0f);
  glShadeModel(p.seed % 2 ? GL_SMOOTH : GL_FLAT);  // odd seeds smooth, even flat
}

// A permutation of the mesh's vertices, and the indices that undo it: drawing the
// permuted arrays through the indices issues the mesh's vertices in their order.
struct Shuffled {
  std::vector<float> position, color;
  std::vector<GLuint> indices;  // indices[i]: where vertex i went
};

Shuffled shuffle(const Mesh& m, unsigned seed) {
  const int n = m.size();
  std::vector<int> perm(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) perm[static_cast<std::size_t>(i)] = i;
  Rng rng(seed + 99);
  for (int i = n - 1; i > 0; --i) std::swap(perm[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(rng.below(i + 1))]);
  Shuffled s;
  s.position.resize(m.position.size());
  s.color.resize(m.color.size());
  s.indices.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const std::size_t to = static_cast<std::size_t>(perm[static_cast<std::size_t>(i)]);
    std::memcpy(&s.position[to * 3], &m.position[static_cast<std::size_t>(i) * 3], 3 * sizeof(float));
    std::memcpy(&s.color[to * 4], &m.color[static_cast<std::size_t>(i) * 4], 4 * sizeof(float));
    s.indices[static_cast<std::size_t>(i)] = static_cast<GLuint>(to);
  }
  return s;
}

void enable_arrays(const float* position, const float* color) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, position);
  glColorPointer(4, GL_FLOAT, 0, color);
}

void disable_arrays() {
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
}

template <typename T>
void draw_elements_as(const Shuffled& s, const Mesh::Range& r, GLenum type) {
  std::vector<T> idx(s.indices.begin() + r.first, s.indices.begin() + r.first + r.count);
  glDrawElements(r.mode, r.count, type, idx.data());
}

}  // namespace

MGL_SCENE(arrays_modes_immediate, "Ten primitive modes through glBegin/glEnd (the reference for the array scenes)") {
  mode_state(p);
  const Mesh m = mode_mesh(p);
  for (const Mesh::Range& r : m.ranges) {
    glBegin(r.mode);
    for (int i = r.first; i < r.first + r.count; ++i) {
      glColor4fv(&m.color[static_cast<std::size_t>(i) * 4]);
      glVertex3fv(&m.position[static_cast<std::size_t>(i) * 3]);
    }
    glEnd();
  }
}

MGL_SCENE(arrays_modes_draw_arrays, "Ten primitive modes through glDrawArrays") {
  mode_state(p);
  const Mesh m = mode_mesh(p);
  enable_arrays(m.position.data(), m.color.data());
  for (const Mesh::Range& r : m.ranges) glDrawArrays(r.mode, r.first, r.count);
  disable_arrays();
}

MGL_SCENE(arrays_modes_array_element, "Ten primitive modes through glArrayElement inside glBegin/glEnd") {
  mode_state(p);
  const Mesh m = mode_mesh(p);
  enable_arrays(m.position.data(), m.color.data());
  for (const Mesh::Range& r : m.ranges) {
    glBegin(r.mode);
    for (int i = r.first; i < r.first + r.count; ++i) glArrayElement(i);
    glEnd();
  }
  disable_arrays();
}

MGL_SCENE(arrays_modes_elements_ubyte, "Ten primitive modes through glDrawElements(GL_UNSIGNED_BYTE), shuffled arrays") {
  mode_state(p);
  const Mesh m = mode_mesh(p);
  const Shuffled s = shuffle(m, p.seed);
  enable_arrays(s.position.data(), s.color.data());
  for (const Mesh::Range& r : m.ranges) draw_elements_as<GLubyte>(s, r, GL_UNSIGNED_BYTE);
  disable_arrays();
}

MGL_SCENE(arrays_modes_elements_ushort, "Ten primitive modes through glDrawElements(GL_UNSIGNED_SHORT), shuffled arrays") {
  mode_state(p);
  const Mesh m = mode_mesh(p);
  const Shuffled s = shuffle(m, p.seed);
  enable_arrays(s.position.data(), s.color.data());
  for (const Mesh::Range& r : m.ranges) draw_elements_as<GLushort>(s, r, GL_UNSIGNED_SHORT);
  disable_arrays();
}

MGL_SCENE(arrays_modes_elements_uint, "Ten primitive modes through glDrawElements(GL_UNSIGNED_INT), shuffled arrays") {
  mode_state(p);
  const Mesh m = mode_mesh(p);
  const Shuffled s = shuffle(m, p.seed);
  enable_arrays(s.position.data(), s.color.data());
  for (const Mesh::Range& r : m.ranges) draw_elements_as<GLuint>(s, r, GL_UNSIGNED_INT);
  disable_arrays();
}

MGL_SCENE(arrays_modes_range_elements, "Ten primitive modes through glDrawRangeElements, shuffled arrays") {
  mode_state(p);
  const Mesh m = mode_mesh(p);
  const Shuffled s = shuffle(m, p.seed);
  enable_arrays(s.position.data(), s.color.data());
  for (const Mesh::Range& r : m.ranges)
    glDrawRangeElements(r.mode, 0, static_cast<GLuint>(m.size() - 1), r.count, GL_UNSIGNED_INT, &s.indices[static_cast<std::size_t>(r.first)]);
  disable_arrays();
}

MGL_SCENE(arrays_modes_multi_draw, "Ten primitive modes through glMultiDrawArrays and glMultiDrawElements") {
  mode_state(p);
  const Mesh m = mode_mesh(p);
  const Shuffled s = shuffle(m, p.seed);
  // Even modes from the plain arrays by glMultiDrawArrays (one call per mode, the range
  // split in two where the mode allows it), odd ones by glMultiDrawElements.
  for (std::size_t k = 0; k < m.ranges.size(); ++k) {
    const Mesh::Range& r = m.ranges[k];
    const bool splittable = r.mode == GL_POINTS || r.mode == GL_LINES || r.mode == GL_TRIANGLES || r.mode == GL_QUADS;
    const int half = splittable ? 4 : r.count;  // a multiple of 1, 2, 3 and 4 ... of each splittable mode
    const int cut = r.mode == GL_TRIANGLES ? 6 : half;
    if (k % 2 == 0) {
      enable_arrays(m.position.data(), m.color.data());
      const GLint first[2] = {r.first, r.first + cut};
      const GLsizei count[2] = {cut, r.count - cut};
      glMultiDrawArrays(r.mode, first, count, cut < r.count ? 2 : 1);
    } else {
      enable_arrays(s.position.data(), s.color.data());
      const GLuint* base = &s.indices[static_cast<std::size_t>(r.first)];
      const GLsizei count[2] = {cut, r.count - cut};
      const void* indices[2] = {base, base + cut};
      glMultiDrawElements(r.mode, count, GL_UNSIGNED_INT, indices, cut < r.count ? 2 : 1);
    }
  }
  disable_arrays();
}

MGL_SCENE(arrays_modes_buffer_objects, "Ten primitive modes from buffer objects: arrays and indices at offsets into them") {
  mode_state(p);
  const Mesh m = mode_mesh(p);
  const Shuffled s = shuffle(m, p.seed);
  GLuint buffers[2];
  glGenBuffers(2, buffers);
  // One array buffer holding a 64-byte header, the positions, then the colours;
  // filled by glBufferData, patched by glBufferSubData and through glMapBuffer.
  const GLsizeiptr pos_bytes = static_cast<GLsizeiptr>(s.position.size() * sizeof(float));
  const GLsizeiptr col_bytes = static_cast<GLsizeiptr>(s.color.size() * sizeof(float));
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, 64 + pos_bytes + col_bytes, nullptr, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 64, pos_bytes, s.position.data());
  if (void* map = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY)) {
    std::memcpy(static_cast<char*>(map) + 64 + pos_bytes, s.color.data(), static_cast<std::size_t>(col_bytes));
    glUnmapBuffer(GL_ARRAY_BUFFER);
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, reinterpret_cast<const void*>(std::uintptr_t{64}));
  glColorPointer(4, GL_FLOAT, 0, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(64 + pos_bytes)));
  glBindBuffer(GL_ARRAY_BUFFER, 0);  // the arrays keep the buffer they were given with
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  std::vector<GLushort> idx(s.indices.begin(), s.indices.end());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * 2), idx.data(), GL_STATIC_DRAW);
  for (const Mesh::Range& r : m.ranges)
    glDrawElements(r.mode, r.count, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(r.first) * 2));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  disable_arrays();
  glDeleteBuffers(2, buffers);
}

MGL_SCENE(arrays_modes_instanced, "Ten primitive modes through glDrawArraysInstancedARB / glDrawElementsInstancedARB, 3 instances") {
  mode_state(p);
  glDepthFunc(GL_LEQUAL);  // every instance draws the same fragments again
  const Mesh m = mode_mesh(p);
  const Shuffled s = shuffle(m, p.seed);
  for (std::size_t k = 0; k < m.ranges.size(); ++k) {
    const Mesh::Range& r = m.ranges[k];
    if (k % 2 == 0) {
      enable_arrays(m.position.data(), m.color.data());
      glDrawArraysInstancedARB(r.mode, r.first, r.count, 3);
    } else {
      enable_arrays(s.position.data(), s.color.data());
      glDrawElementsInstancedARB(r.mode, r.count, GL_UNSIGNED_INT, &s.indices[static_cast<std::size_t>(r.first)], 3);
    }
  }
  disable_arrays();
}

MGL_SCENE(arrays_modes_immediate_lequal, "The mode scene through glBegin/glEnd drawn three times with GL_LEQUAL") {
  mode_state(p);
  glDepthFunc(GL_LEQUAL);
  const Mesh m = mode_mesh(p);
  for (const Mesh::Range& r : m.ranges)
    for (int instance = 0; instance < 3; ++instance) {
      glBegin(r.mode);
      for (int i = r.first; i < r.first + r.count; ++i) {
        glColor4fv(&m.color[static_cast<std::size_t>(i) * 4]);
        glVertex3fv(&m.position[static_cast<std::size_t>(i) * 3]);
      }
      glEnd();
    }
}

// --- Errors and robustness --------------------------------------------------------------
// Each call's glGetError is recorded; the test requires the same codes from both sides.
// Calls where miniGL follows the specification and Mesa does not are in the api tests.
#define MGL_RECORD(call) \
  do {                   \
    call;                \
    record(p, static_cast<double>(glGetError())); \
  } while (0)

MGL_SCENE(arrays_errors, "glGetError after every vertex-array and buffer-object call, invalid ones included") {
  clear_to(0.0f, 0.0f, 0.0f);  // it draws nothing: without this the picture is whatever the buffer held
  record(p, static_cast<double>(glGetError()));
  float v[64] = {};
  const GLuint idx[4] = {0, 1, 2, 3};
  constexpr GLenum kBad = 0x1234;
  MGL_RECORD(glVertexPointer(2, GL_FLOAT, 0, v));
  MGL_RECORD(glEnableClientState(GL_VERTEX_ARRAY));
  MGL_RECORD(glDrawArrays(GL_TRIANGLES, -1, 3));
  MGL_RECORD(glDrawArrays(GL_TRIANGLES, 0, -1));
  MGL_RECORD(glDrawArrays(kBad, 0, -1));
  MGL_RECORD(glDrawArrays(kBad, 0, 3));
  MGL_RECORD(glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx));
  MGL_RECORD(glDrawElements(kBad, 3, GL_FLOAT, idx));
  MGL_RECORD(glDrawElements(GL_TRIANGLES, -1, GL_FLOAT, idx));
  MGL_RECORD(glDrawElements(GL_TRIANGLES, 3, GL_BYTE, idx));
  MGL_RECORD(glDrawRangeElements(GL_TRIANGLES, 3, 1, 3, GL_UNSIGNED_INT, idx));
  MGL_RECORD(glDrawRangeElements(GL_TRIANGLES, 3, 1, -3, GL_UNSIGNED_INT, idx));
  MGL_RECORD(glDrawRangeElements(kBad, 3, 1, 3, GL_FLOAT, idx));
  MGL_RECORD(glDrawRangeElements(GL_TRIANGLES, 0, 1, 3, GL_UNSIGNED_INT, idx));
  MGL_RECORD(glDrawRangeElements(GL_TRIANGLES, 0, 3, -1, GL_UNSIGNED_INT, idx));
  MGL_RECORD(glDrawRangeElements(GL_TRIANGLES, 0, 3, 3, GL_SHORT, idx));
  const GLint first[2] = {0, 0};
  const GLsizei count[2] = {3, -1};
  MGL_RECORD(glMultiDrawArrays(GL_TRIANGLES, first, count, 2));
  MGL_RECORD(glMultiDrawArrays(GL_TRIANGLES, first, count, -1));
  MGL_RECORD(glMultiDrawArrays(GL_TRIANGLES, nullptr, nullptr, 0));
  MGL_RECORD(glMultiDrawArrays(kBad, first, count, 1));
  const void* ip[2] = {idx, idx};
  MGL_RECORD(glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, ip, 2));
  MGL_RECORD(glMultiDrawElements(GL_TRIANGLES, count, GL_FLOAT, ip, -1));
  MGL_RECORD(glMultiDrawElements(GL_TRIANGLES, count, GL_FLOAT, ip, 1));
  MGL_RECORD(glDrawArraysInstancedARB(GL_TRIANGLES, 0, 3, -1));
  MGL_RECORD(glDrawArraysInstancedARB(GL_TRIANGLES, 0, -3, 1));
  MGL_RECORD(glDrawArraysInstancedARB(kBad, 0, 3, 1));
  MGL_RECORD(glDrawArraysInstancedARB(GL_TRIANGLES, 0, 3, 0));
  MGL_RECORD(glDrawElementsInstancedARB(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx, -1));
  MGL_RECORD(glDrawElementsInstancedARB(GL_TRIANGLES, 3, kBad, idx, 2));
  MGL_RECORD(glArrayElement(-1));
  MGL_RECORD(glArrayElement(0));
  // Pointers: stride, then type, then size.
  MGL_RECORD(glVertexPointer(1, GL_FLOAT, 0, v));
  MGL_RECORD(glVertexPointer(2, GL_BYTE, 0, v));
  MGL_RECORD(glVertexPointer(1, GL_BYTE, -1, v));
  MGL_RECORD(glVertexPointer(5, GL_BYTE, 0, v));
  MGL_RECORD(glVertexPointer(4, GL_DOUBLE, 7, v));
  MGL_RECORD(glVertexPointer(2, GL_SHORT, 0, v));
  MGL_RECORD(glVertexPointer(3, GL_INT, 0, v));
  MGL_RECORD(glColorPointer(2, GL_FLOAT, 0, v));
  MGL_RECORD(glColorPointer(4, GL_FLOAT, -4, v));
  MGL_RECORD(glColorPointer(3, GL_UNSIGNED_INT, 0, v));
  MGL_RECORD(glColorPointer(4, kBad, 0, v));
  MGL_RECORD(glNormalPointer(GL_UNSIGNED_BYTE, 0, v));
  MGL_RECORD(glNormalPointer(GL_BYTE, 3, v));
  MGL_RECORD(glNormalPointer(GL_FLOAT, -1, v));
  MGL_RECORD(glTexCoordPointer(0, GL_FLOAT, 0, v));
  MGL_RECORD(glTexCoordPointer(1, GL_SHORT, 0, v));
  MGL_RECORD(glTexCoordPointer(4, GL_UNSIGNED_BYTE, 0, v));
  MGL_RECORD(glSecondaryColorPointer(2, GL_FLOAT, 0, v));
  MGL_RECORD(glSecondaryColorPointer(3, GL_UNSIGNED_SHORT, 0, v));
  MGL_RECORD(glSecondaryColorPointer(3, kBad, 0, v));
  MGL_RECORD(glFogCoordPointer(GL_INT, 0, v));
  MGL_RECORD(glFogCoordPointer(GL_DOUBLE, 0, v));
  MGL_RECORD(glFogCoordPointer(GL_FLOAT, -2, v));
  MGL_RECORD(glIndexPointer(GL_BYTE, 0, v));
  MGL_RECORD(glIndexPointer(GL_UNSIGNED_SHORT, 0, v));
  MGL_RECORD(glIndexPointer(GL_UNSIGNED_BYTE, 0, v));
  MGL_RECORD(glEdgeFlagPointer(-1, v));
  MGL_RECORD(glEdgeFlagPointer(1, v));
  MGL_RECORD(glEnableClientState(GL_LIGHTING));
  MGL_RECORD(glDisableClientState(GL_TEXTURE_2D));
  MGL_RECORD(glEnableClientState(GL_EDGE_FLAG_ARRAY));
  MGL_RECORD(glDisableClientState(GL_EDGE_FLAG_ARRAY));
  MGL_RECORD(glClientActiveTexture(GL_TEXTURE0 + 8));
  MGL_RECORD(glClientActiveTexture(GL_TEXTURE0 + 7));
  MGL_RECORD(glClientActiveTexture(GL_TEXTURE0));
  MGL_RECORD(glInterleavedArrays(kBad, 0, v));
  MGL_RECORD(glInterleavedArrays(GL_V2F, -1, v));
  MGL_RECORD(glInterleavedArrays(GL_T2F_C4UB_V3F, 0, v));
  MGL_RECORD(glLockArraysEXT(-1, 2));
  MGL_RECORD(glLockArraysEXT(0, 0));
  MGL_RECORD(glLockArraysEXT(0, 2));
  MGL_RECORD(glLockArraysEXT(0, 2));
  MGL_RECORD(glUnlockArraysEXT());
  MGL_RECORD(glUnlockArraysEXT());
  // Buffer objects.
  GLuint b[2] = {0, 0};
  MGL_RECORD(glGenBuffers(-1, b));
  MGL_RECORD(glGenBuffers(2, b));
  record(p, glIsBuffer(b[0]));
  MGL_RECORD(glBindBuffer(GL_TEXTURE_2D, b[0]));
  MGL_RECORD(glBufferData(GL_ARRAY_BUFFER, 16, v, GL_STATIC_DRAW));
  MGL_RECORD(glBindBuffer(GL_ARRAY_BUFFER, b[0]));
  record(p, glIsBuffer(b[0]));
  MGL_RECORD(glBufferData(GL_ARRAY_BUFFER, -1, v, kBad));
  MGL_RECORD(glBufferData(GL_ARRAY_BUFFER, 16, v, kBad));
  MGL_RECORD(glBufferData(kBad, -1, v, kBad));
  MGL_RECORD(glBufferData(GL_ARRAY_BUFFER, 16, v, GL_DYNAMIC_COPY));
  MGL_RECORD(glBufferSubData(GL_ARRAY_BUFFER, -1, 4, v));
  MGL_RECORD(glBufferSubData(GL_ARRAY_BUFFER, 4, -1, v));
  MGL_RECORD(glBufferSubData(GL_ARRAY_BUFFER, 8, 12, v));
  MGL_RECORD(glBufferSubData(GL_ARRAY_BUFFER, 8, 8, v));
  MGL_RECORD(glBufferSubData(kBad, 8, 8, v));
  MGL_RECORD(glGetBufferSubData(GL_ARRAY_BUFFER, 8, 12, v));
  MGL_RECORD(glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16, v));
  MGL_RECORD(glMapBuffer(GL_ARRAY_BUFFER, kBad));
  MGL_RECORD(glMapBuffer(kBad, kBad));
  MGL_RECORD(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY));
  MGL_RECORD(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY));
  MGL_RECORD(glBufferSubData(GL_ARRAY_BUFFER, 0, 4, v));
  MGL_RECORD(glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, v));
  // Drawing from a mapped buffer: no error in Mesa (the specification says "may").
  MGL_RECORD(glVertexPointer(2, GL_FLOAT, 0, nullptr));
  MGL_RECORD(glDrawArrays(GL_TRIANGLES, 0, 3));
  GLint value = -1;
  MGL_RECORD(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &value));
  record(p, value);
  MGL_RECORD(glGetBufferParameteriv(GL_ARRAY_BUFFER, kBad, &value));
  MGL_RECORD(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &value));
  record(p, value);
  MGL_RECORD(glBufferData(GL_ARRAY_BUFFER, 16, v, GL_STATIC_DRAW));  // unmaps
  MGL_RECORD(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &value));
  record(p, value);
  MGL_RECORD(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &value));
  record(p, value);
  MGL_RECORD(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &value));
  record(p, value);
  MGL_RECORD(glUnmapBuffer(GL_ARRAY_BUFFER));
  MGL_RECORD(glUnmapBuffer(kBad));
  MGL_RECORD(glBufferData(GL_ARRAY_BUFFER, 0, nullptr, GL_STATIC_DRAW));
  MGL_RECORD(record(p, glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY) == nullptr));
  void* ptr = v;
  MGL_RECORD(glGetBufferPointerv(GL_ARRAY_BUFFER, kBad, &ptr));
  MGL_RECORD(glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &ptr));
  record(p, ptr == nullptr);
  MGL_RECORD(glBindBuffer(GL_ARRAY_BUFFER, 0));
  MGL_RECORD(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &value));
  MGL_RECORD(glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &ptr));
  MGL_RECORD(glUnmapBuffer(GL_ARRAY_BUFFER));
  MGL_RECORD(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY));
  MGL_RECORD(glBufferSubData(GL_ARRAY_BUFFER, 0, 0, v));
  MGL_RECORD(glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 77));
  record(p, glIsBuffer(77));
  MGL_RECORD(glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0));
  MGL_RECORD(glDeleteBuffers(-1, b));
  MGL_RECORD(glDeleteBuffers(1, b));
  record(p, glIsBuffer(b[0]));
  MGL_RECORD(glBindBuffer(GL_ARRAY_BUFFER, b[1]));
  MGL_RECORD(glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(std::uintptr_t{8})));
  MGL_RECORD(glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &value));
  record(p, value);
  MGL_RECORD(glDeleteBuffers(1, &b[1]));
  MGL_RECORD(glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &value));
  record(p, value);
  MGL_RECORD(glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &value));
  record(p, value);
  MGL_RECORD(glVertexPointer(2, GL_FLOAT, 0, v));
  MGL_RECORD(glDisableClientState(GL_VERTEX_ARRAY));
  MGL_RECORD(glTexCoord2f(1, 2));
  MGL_RECORD(glMultiTexCoord2f(GL_TEXTURE0 + 9, 1, 2));
  MGL_RECORD(glMultiTexCoord4s(GL_TEXTURE0 + 1, 1, 2, 3, 4));
  MGL_RECORD(glFogCoordf(1));
  GLfloat f[4];
  MGL_RECORD(glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f));
  for (float x : f) record(p, x);
  MGL_RECORD(glGetFloatv(GL_CURRENT_FOG_COORD, f));
  record(p, f[0]);
}

// Reads an array cannot make: elements past the end of a buffer object, an element
// buffer shorter than the count, a null client colour pointer. llvmpipe reads zeros for
// the elements and index 0 for the indices (and draws nothing from an index offset past
// the end); so does miniGL.
MGL_SCENE(arrays_out_of_bounds, "Points whose colours and indices lie past the end of their buffers, and a null colour array") {
  pixel_projection(p.width, p.height);
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPointSize(4.0f);
  glColor4f(1.0f, 1.0f, 0.0f, 1.0f);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  float pos[16][2];
  for (int i = 0; i < 16; ++i) {
    pos[i][0] = w * (static_cast<float>(i) + 0.5f) / 16.0f;
    pos[i][1] = h * 0.5f;
  }
  const float col[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
  GLuint b[2];
  glGenBuffers(2, b);
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof col, col, GL_STATIC_DRAW);
  glColorPointer(4, GL_FLOAT, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, -0.3f * h, 0.0f);
  glDrawArrays(GL_POINTS, 0, 16);  // colours 3.. past the end
  glTranslatef(0.0f, 0.1f * h, 0.0f);
  const GLuint idx[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  glDrawElements(GL_POINTS, 16, GL_UNSIGNED_INT, idx);
  glTranslatef(0.0f, 0.1f * h, 0.0f);
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  glColorPointer(4, GL_FLOAT, 0, reinterpret_cast<const void*>(std::uintptr_t{8}));  // the third straddles the end
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDrawArrays(GL_POINTS, 0, 16);
  glTranslatef(0.0f, 0.1f * h, 0.0f);
  glDisableClientState(GL_COLOR_ARRAY);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  const GLuint e3[3] = {5, 6, 7};
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof e3, e3, GL_STATIC_DRAW);
  glDrawElements(GL_POINTS, 6, GL_UNSIGNED_INT, nullptr);  // indices 3.. read as 0
  glTranslatef(0.0f, 0.1f * h, 0.0f);
  glDrawElements(GL_POINTS, 3, GL_UNSIGNED_INT, reinterpret_cast<const void*>(std::uintptr_t{4}));
  glTranslatef(0.0f, 0.1f * h, 0.0f);
  glDrawElements(GL_POINTS, 3, GL_UNSIGNED_BYTE, reinterpret_cast<const void*>(std::uintptr_t{1000}));  // wholly past: nothing drawn
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glTranslatef(0.0f, 0.1f * h, 0.0f);
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_FLOAT, 0, nullptr);  // a null client array reads as zero
  glDrawArrays(GL_POINTS, 0, 16);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDeleteBuffers(2, b);
}

// --- Every array type and size ------------------------------------------------------------
namespace {

void vertexv(int n, const GLshort* v) { n == 2 ? glVertex2sv(v) : n == 3 ? glVertex3sv(v) : glVertex4sv(v); }
void vertexv(int n, const GLint* v) { n == 2 ? glVertex2iv(v) : n == 3 ? glVertex3iv(v) : glVertex4iv(v); }
void vertexv(int n, const GLfloat* v) { n == 2 ? glVertex2fv(v) : n == 3 ? glVertex3fv(v) : glVertex4fv(v); }
void vertexv(int n, const GLdouble* v) { n == 2 ? glVertex2dv(v) : n == 3 ? glVertex3dv(v) : glVertex4dv(v); }
void colorv(int n, const GLbyte* c) { n == 3 ? glColor3bv(c) : glColor4bv(c); }
void colorv(int n, const GLubyte* c) { n == 3 ? glColor3ubv(c) : glColor4ubv(c); }
void colorv(int n, const GLshort* c) { n == 3 ? glColor3sv(c) : glColor4sv(c); }
void colorv(int n, const GLushort* c) { n == 3 ? glColor3usv(c) : glColor4usv(c); }
void colorv(int n, const GLint* c) { n == 3 ? glColor3iv(c) : glColor4iv(c); }
void colorv(int n, const GLuint* c) { n == 3 ? glColor3uiv(c) : glColor4uiv(c); }
void colorv(int n, const GLfloat* c) { n == 3 ? glColor3fv(c) : glColor4fv(c); }
void colorv(int n, const GLdouble* c) { n == 3 ? glColor3dv(c) : glColor4dv(c); }

// One cell: two triangles whose positions and colours are stored with one array type and
// size each, `pad` bytes between elements.
struct TypedArray {
  GLenum type = GL_FLOAT;
  int size = 0;
  GLsizei stride = 0;  // 0 when tightly packed
  std::vector<std::uint8_t> bytes;  // operator new's alignment suits every type
};

template <typename T>
void put(TypedArray& a, int element, int component, T value) {
  const std::size_t elem = static_cast<std::size_t>(a.size) * sizeof(T);
  const std::size_t stride = a.stride ? static_cast<std::size_t>(a.stride) : elem;
  const std::size_t at = static_cast<std::size_t>(element) * stride + static_cast<std::size_t>(component) * sizeof(T);
  if (a.bytes.size() < at + sizeof(T)) a.bytes.resize(at + sizeof(T) + stride);
  std::memcpy(a.bytes.data() + at, &value, sizeof(T));
}

template <typename T>
const T* get(const TypedArray& a, int element) {
  const std::size_t elem = static_cast<std::size_t>(a.size) * sizeof(T);
  const std::size_t stride = a.stride ? static_cast<std::size_t>(a.stride) : elem;
  return reinterpret_cast<const T*>(a.bytes.data() + static_cast<std::size_t>(element) * stride);
}

constexpr GLenum kVertexTypes[] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
constexpr GLenum kColorTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                  GL_INT,  GL_UNSIGNED_INT,  GL_FLOAT, GL_DOUBLE};

// A colour component of type T from a random unit value. With `mesa_safe`, signed types
// take only their extremes and negative values: there Mesa's array path (c / max) and
// table 2.9's (2c + 1) / (2^n - 1) give the same clamped colour.
template <typename T>
T color_value(Rng& rng, bool mesa_safe) {
  const float u = rng.uniform();
  if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(u * 1.2f - 0.1f);
  } else {
    constexpr double lo = static_cast<double>(std::numeric_limits<T>::min());
    constexpr double hi = static_cast<double>(std::numeric_limits<T>::max());
    if (std::is_signed_v<T> && mesa_safe) return u < 0.4f ? std::numeric_limits<T>::max() : u < 0.7f ? std::numeric_limits<T>::min() : static_cast<T>(-1 - static_cast<int>(u * 100.0f));
    return static_cast<T>(std::floor(lo + (hi - lo) * static_cast<double>(u)));
  }
}

struct TypedCell {
  TypedArray vertex, color;
};

template <typename V>
void fill_vertex(TypedArray& a, int k, float x, float y) {
  // Integer pixel positions, exact in every type; size 4 doubles them and sets w = 2.
  const int w = a.size == 4 ? 2 : 1;
  put<V>(a, k, 0, static_cast<V>(static_cast<int>(x) * w));
  put<V>(a, k, 1, static_cast<V>(static_cast<int>(y) * w));
  if (a.size >= 3) put<V>(a, k, 2, static_cast<V>(0));
  if (a.size == 4) put<V>(a, k, 3, static_cast<V>(w));
}

template <typename C>
void fill_color(TypedArray& a, int k, Rng& rng, bool mesa_safe) {
  for (int i = 0; i < a.size; ++i) put<C>(a, k, i, color_value<C>(rng, mesa_safe));
}

template <typename F>
void with_type(GLenum type, F f) {
  switch (type) {
    case GL_BYTE: return f(GLbyte{});
    case GL_UNSIGNED_BYTE: return f(GLubyte{});
    case GL_SHORT: return f(GLshort{});
    case GL_UNSIGNED_SHORT: return f(GLushort{});
    case GL_INT: return f(GLint{});
    case GL_UNSIGNED_INT: return f(GLuint{});
    case GL_FLOAT: return f(GLfloat{});
    default: return f(GLdouble{});
  }
}

// 48 cells: every vertex type and size (12) and every colour type and size (16), strides
// tight or padded. Seed 1: full value ranges; seed 2: Mesa-safe signed colours.
std::vector<TypedCell> typed_cells(const mgl::harness::SceneParams& p) {
  Rng rng(p.seed);
  std::vector<TypedCell> cells;
  const int cols = 8, rows = 6;
  const float cw = static_cast<float>(p.width) / cols, ch = static_cast<float>(p.height) / rows;
  for (int k = 0; k < cols * rows; ++k) {
    TypedCell c;
    c.vertex.type = kVertexTypes[(k % 12) / 3];
    c.vertex.size = 2 + k % 3;
    // Padded strides stay multiples of 8: the immediate reference reads the same records
    // through glVertex*v / glColor*v, which need aligned pointers.
    c.vertex.stride = (k / 12) % 2 ? static_cast<GLsizei>(c.vertex.size * 8 + 8 * (k % 3)) : 0;
    c.color.type = kColorTypes[(k % 16) / 2];
    c.color.size = 3 + k % 2;
    c.color.stride = (k / 16) % 2 ? static_cast<GLsizei>(c.color.size * 8 + 8) : 0;
    const float x0 = cw * static_cast<float>(k % cols), y0 = ch * static_cast<float>(k / cols);
    const float xs[6] = {0.1f, 0.9f, 0.2f, 0.9f, 0.8f, 0.15f}, ys[6] = {0.1f, 0.2f, 0.9f, 0.2f, 0.95f, 0.85f};
    for (int v = 0; v < 6; ++v) {
      with_type(c.vertex.type, [&](auto t) { fill_vertex<decltype(t)>(c.vertex, v, x0 + cw * xs[v], y0 + ch * ys[v]); });
      with_type(c.color.type, [&](auto t) { fill_color<decltype(t)>(c.color, v, rng, p.seed % 2 == 0); });
    }
    cells.push_back(std::move(c));
  }
  return cells;
}

void typed_state(const mgl::harness::SceneParams& p) {
  pixel_projection(p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace

MGL_SCENE(arrays_types_immediate, "48 cells through glVertex{234}{sifd}v and glColor{34}{b,ub,s,us,i,ui,f,d}v (reference)") {
  typed_state(p);
  for (const TypedCell& c : typed_cells(p)) {
    glBegin(GL_TRIANGLES);
    for (int v = 0; v < 6; ++v) {
      with_type(c.color.type, [&](auto t) { colorv(c.color.size, get<decltype(t)>(c.color, v)); });
      with_type(c.vertex.type, [&](auto t) {
        if constexpr (std::is_same_v<decltype(t), GLshort> || std::is_same_v<decltype(t), GLint> ||
                      std::is_same_v<decltype(t), GLfloat> || std::is_same_v<decltype(t), GLdouble>)
          vertexv(c.vertex.size, get<decltype(t)>(c.vertex, v));
      });
    }
    glEnd();
  }
}

MGL_SCENE(arrays_types_draw_arrays, "48 cells: every vertex and colour array type and size, tight and padded strides, glDrawArrays") {
  typed_state(p);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  for (const TypedCell& c : typed_cells(p)) {
    glVertexPointer(c.vertex.size, c.vertex.type, c.vertex.stride, c.vertex.bytes.data());
    glColorPointer(c.color.size, c.color.type, c.color.stride, c.color.bytes.data());
    glDrawArrays(GL_TRIANGLES, 0, 6);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
}

MGL_SCENE(arrays_types_buffer, "The 48 typed cells from one buffer object, each array at its own offset") {
  typed_state(p);
  const std::vector<TypedCell> cells = typed_cells(p);
  std::vector<std::uint8_t> all;
  std::vector<std::size_t> offsets;
  for (const TypedCell& c : cells) {
    for (const TypedArray* a : {&c.vertex, &c.color}) {
      all.resize((all.size() + 7) / 8 * 8);
      offsets.push_back(all.size());
      all.insert(all.end(), a->bytes.begin(), a->bytes.end());
    }
  }
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(all.size()), all.data(), GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const TypedCell& c = cells[k];
    glVertexPointer(c.vertex.size, c.vertex.type, c.vertex.stride, reinterpret_cast<const void*>(offsets[2 * k]));
    glColorPointer(c.color.size, c.color.type, c.color.stride, reinterpret_cast<const void*>(offsets[2 * k + 1]));
    glDrawArrays(GL_TRIANGLES, 0, 6);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDeleteBuffers(1, &b);
}

// --- glInterleavedArrays -------------------------------------------------------------------
namespace {

struct InterleavedCase {
  GLenum format;
  int t, c, n, v;  // texture coordinate, colour (-4: four unsigned bytes), normal and vertex sizes
};
constexpr InterleavedCase kInterleavedCases[] = {
    {GL_V2F, 0, 0, 0, 2},          {GL_V3F, 0, 0, 0, 3},          {GL_C4UB_V2F, 0, -4, 0, 2},
    {GL_C4UB_V3F, 0, -4, 0, 3},    {GL_C3F_V3F, 0, 3, 0, 3},      {GL_N3F_V3F, 0, 0, 3, 3},
    {GL_C4F_N3F_V3F, 0, 4, 3, 3},  {GL_T2F_V3F, 2, 0, 0, 3},      {GL_T4F_V4F, 4, 0, 0, 4},
    {GL_T2F_C4UB_V3F, 2, -4, 0, 3}, {GL_T2F_C3F_V3F, 2, 3, 0, 3}, {GL_T2F_N3F_V3F, 2, 0, 3, 3},
    {GL_T2F_C4F_N3F_V3F, 2, 4, 3, 3}, {GL_T4F_C4F_N3F_V4F, 4, 4, 3, 4},
};

// The interleaved records of one case: six vertices of two triangles in cell (x0, y0),
// in table 2.5's order (t, c, n, v), `extra` spare floats after each record.
std::vector<float> interleaved_records(const InterleavedCase& f, Rng& rng, float x0, float y0, float cw, float ch, int extra) {
  std::vector<float> out;
  const float xs[6] = {0.1f, 0.9f, 0.2f, 0.9f, 0.8f, 0.15f}, ys[6] = {0.1f, 0.2f, 0.9f, 0.2f, 0.95f, 0.85f};
  for (int v = 0; v < 6; ++v) {
    for (int i = 0; i < f.t; ++i) out.push_back(rng.uniform());
    if (f.c == -4) {
      float packed;
      const GLubyte ub[4] = {static_cast<GLubyte>(rng.below(256)), static_cast<GLubyte>(rng.below(256)),
                             static_cast<GLubyte>(rng.below(256)), static_cast<GLubyte>(rng.below(256))};
      std::memcpy(&packed, ub, 4);
      out.push_back(packed);
    }
    for (int i = 0; i < f.c; ++i) out.push_back(rng.uniform());
    for (int i = 0; i < f.n; ++i) out.push_back(rng.range(-1.0f, 1.0f));
    const float w = f.v == 4 ? 2.0f : 1.0f;
    out.push_back(w * (x0 + cw * xs[v]));
    out.push_back(w * (y0 + ch * ys[v]));
    if (f.v >= 3) out.push_back(0.0f);
    if (f.v == 4) out.push_back(w);
    for (int i = 0; i < extra; ++i) out.push_back(-7.0f);
  }
  return out;
}

template <typename Draw>
void for_each_interleaved(const mgl::harness::SceneParams& p, Draw draw) {
  pixel_projection(p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  Rng rng(p.seed);
  const int cols = 7, rows = 4;
  const float cw = static_cast<float>(p.width) / cols, ch = static_cast<float>(p.height) / rows;
  for (int k = 0; k < 28; ++k) {
    const InterleavedCase& f = kInterleavedCases[k % 14];
    const int extra = k < 14 ? 0 : 2;  // the second row of each case: an explicit, padded stride
    const std::vector<float> rec = interleaved_records(f, rng, cw * static_cast<float>(k % cols),
                                                       ch * static_cast<float>(k / cols), cw, ch, extra);
    // Formats without colour draw in the current colour; after an array draw it is
    // indeterminate (§ 2.8), so it is set again for every cell.
    glColor4f(0.8f, 0.6f, 0.4f, 1.0f);
    draw(f, rec, extra);
  }
}

}  // namespace

MGL_SCENE(arrays_interleaved, "All 14 glInterleavedArrays formats, default and padded strides, glDrawArrays") {
  for_each_interleaved(p, [](const InterleavedCase& f, const std::vector<float>& rec, int extra) {
    const int floats = static_cast<int>(rec.size()) / 6;
    glInterleavedArrays(f.format, extra ? floats * static_cast<int>(sizeof(float)) : 0, rec.data());
    glDrawArrays(GL_TRIANGLES, 0, 6);
  });
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

MGL_SCENE(arrays_interleaved_immediate, "The glInterleavedArrays cells through glTexCoord, glColor, glNormal, glVertex (reference)") {
  for_each_interleaved(p, [](const InterleavedCase& f, const std::vector<float>& rec, int) {
    const std::size_t floats = rec.size() / 6;
    glBegin(GL_TRIANGLES);
    for (std::size_t v = 0; v < 6; ++v) {
      const float* r = &rec[v * floats];
      if (f.t == 2) glTexCoord2fv(r);
      if (f.t == 4) glTexCoord4fv(r);
      r += f.t;
      if (f.c == -4) glColor4ubv(reinterpret_cast<const GLubyte*>(r++));
      if (f.c == 3) glColor3fv(r);
      if (f.c == 4) glColor4fv(r);
      if (f.c > 0) r += f.c;
      if (f.n) glNormal3fv(r);
      r += f.n;
      if (f.v == 2) glVertex2fv(r);
      if (f.v == 3) glVertex3fv(r);
      if (f.v == 4) glVertex4fv(r);
    }
    glEnd();
  });
}
