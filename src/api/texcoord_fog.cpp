// The current texture coordinates and fog coordinate (GL 1.5 § 2.7): glTexCoord*,
// glMultiTexCoord*, glFogCoord*. They only set current values; each glVertex carries
// them into the vertex batch (unit 0's texture coordinates, the fog coordinate), where
// texturing and fog will read them. Display lists compile them (§ 5.4).
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"

using namespace mgl;

namespace {

template <typename T>
GLfloat f(T v) {
  return static_cast<GLfloat>(v);
}

void texcoord(GLenum unit, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  // Unit 0 is a vertex attribute of the compiled batches (lists/compiler.hpp); the other
  // units are recorded as calls, replayed in their place.
  if (lists::record(unit == GL_TEXTURE0 ? lists::Role::vertex : lists::Role::command, texcoord, unit, s, t, r, q))
    return;
  Context* ctx = api::context();
  if (!ctx) return;
  // No error for a unit beyond the implementation's: the specification names none, and
  // Mesa records none either.
  const GLuint u = unit - GL_TEXTURE0;
  if (u >= static_cast<GLuint>(kMaxTextureUnits)) return;
  ctx->current.texcoord[u] = glm::vec4(s, t, r, q);
  // The batch open stores the vertices' values from the first that differs (vertex/batch.hpp).
  if (u == 0 && ctx->inside_begin_end()) ctx->batch.texcoord.set_next(ctx->batch.size(), ctx->current.texcoord[0]);
}

void fog_coord(GLfloat c) {
  MGL_COMPILE_VERTEX(fog_coord, c);
  Context* ctx = api::context();
  if (!ctx) return;
  ctx->current.fog_coord = c;
  if (ctx->inside_begin_end()) ctx->batch.fog_coord.set_next(ctx->batch.size(), ctx->current.fog_coord);
}

}  // namespace

// glTexCoord{1234}{sifd}[v] and glMultiTexCoord{1234}{sifd}[v]: missing t and r are 0, q is 1.
#define MGL_TEXCOORD_VARIANTS(suffix, T)                                                                          \
  MGLAPI void APIENTRY mglTexCoord1##suffix(T s) { texcoord(GL_TEXTURE0, f(s), 0.0f, 0.0f, 1.0f); }                 \
  MGLAPI void APIENTRY mglTexCoord2##suffix(T s, T t) { texcoord(GL_TEXTURE0, f(s), f(t), 0.0f, 1.0f); }            \
  MGLAPI void APIENTRY mglTexCoord3##suffix(T s, T t, T r) { texcoord(GL_TEXTURE0, f(s), f(t), f(r), 1.0f); }       \
  MGLAPI void APIENTRY mglTexCoord4##suffix(T s, T t, T r, T q) { texcoord(GL_TEXTURE0, f(s), f(t), f(r), f(q)); }  \
  MGLAPI void APIENTRY mglTexCoord1##suffix##v(const T* v) {                                                        \
    if (v) texcoord(GL_TEXTURE0, f(v[0]), 0.0f, 0.0f, 1.0f);                                                        \
  }                                                                                                               \
  MGLAPI void APIENTRY mglTexCoord2##suffix##v(const T* v) {                                                        \
    if (v) texcoord(GL_TEXTURE0, f(v[0]), f(v[1]), 0.0f, 1.0f);                                                     \
  }                                                                                                               \
  MGLAPI void APIENTRY mglTexCoord3##suffix##v(const T* v) {                                                        \
    if (v) texcoord(GL_TEXTURE0, f(v[0]), f(v[1]), f(v[2]), 1.0f);                                                  \
  }                                                                                                               \
  MGLAPI void APIENTRY mglTexCoord4##suffix##v(const T* v) {                                                        \
    if (v) texcoord(GL_TEXTURE0, f(v[0]), f(v[1]), f(v[2]), f(v[3]));                                               \
  }                                                                                                               \
  MGLAPI void APIENTRY mglMultiTexCoord1##suffix(GLenum u, T s) { texcoord(u, f(s), 0.0f, 0.0f, 1.0f); }            \
  MGLAPI void APIENTRY mglMultiTexCoord2##suffix(GLenum u, T s, T t) { texcoord(u, f(s), f(t), 0.0f, 1.0f); }       \
  MGLAPI void APIENTRY mglMultiTexCoord3##suffix(GLenum u, T s, T t, T r) { texcoord(u, f(s), f(t), f(r), 1.0f); }  \
  MGLAPI void APIENTRY mglMultiTexCoord4##suffix(GLenum u, T s, T t, T r, T q) {                                    \
    texcoord(u, f(s), f(t), f(r), f(q));                                                                          \
  }                                                                                                               \
  MGLAPI void APIENTRY mglMultiTexCoord1##suffix##v(GLenum u, const T* v) {                                         \
    if (v) texcoord(u, f(v[0]), 0.0f, 0.0f, 1.0f);                                                                \
  }                                                                                                               \
  MGLAPI void APIENTRY mglMultiTexCoord2##suffix##v(GLenum u, const T* v) {                                         \
    if (v) texcoord(u, f(v[0]), f(v[1]), 0.0f, 1.0f);                                                             \
  }                                                                                                               \
  MGLAPI void APIENTRY mglMultiTexCoord3##suffix##v(GLenum u, const T* v) {                                         \
    if (v) texcoord(u, f(v[0]), f(v[1]), f(v[2]), 1.0f);                                                          \
  }                                                                                                               \
  MGLAPI void APIENTRY mglMultiTexCoord4##suffix##v(GLenum u, const T* v) {                                         \
    if (v) texcoord(u, f(v[0]), f(v[1]), f(v[2]), f(v[3]));                                                       \
  }
MGL_TEXCOORD_VARIANTS(s, GLshort)
MGL_TEXCOORD_VARIANTS(i, GLint)
MGL_TEXCOORD_VARIANTS(f, GLfloat)
MGL_TEXCOORD_VARIANTS(d, GLdouble)
#undef MGL_TEXCOORD_VARIANTS

MGLAPI void APIENTRY mglFogCoordf(GLfloat c) { fog_coord(c); }
MGLAPI void APIENTRY mglFogCoordd(GLdouble c) { fog_coord(f(c)); }
MGLAPI void APIENTRY mglFogCoordfv(const GLfloat* c) {
  if (c) fog_coord(*c);
}
MGLAPI void APIENTRY mglFogCoorddv(const GLdouble* c) {
  if (c) fog_coord(f(*c));
}
