// The current texture coordinates and fog coordinate (GL 1.5 § 2.7): glTexCoord*,
// glMultiTexCoord*, glFogCoord*. They only set current values; each glVertex carries
// them into the vertex batch, where transform reads them. Display lists compile them
// (§ 5.4). glFog* set the fog state.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"

#include <algorithm>

using namespace mgl;

namespace {

template <typename T>
GLfloat f(T v) {
  return static_cast<GLfloat>(v);
}

void texcoord(GLenum unit, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  // Every unit's coordinates are vertex attributes of the compiled batches (lists/compiler.hpp).
  if (lists::record(lists::Role::vertex, texcoord, unit, s, t, r, q)) return;
  Context* ctx = api::context();
  if (!ctx) return;
  // No error for a unit beyond the implementation's: the specification names none, and
  // Mesa records none either.
  const GLuint u = unit - GL_TEXTURE0;  // enums: GL_TEXTURE0 .. GL_TEXTURE31
  if (u >= static_cast<GLuint>(kMaxTextureUnits)) return;
  ctx->current.texcoord[u] = glm::vec4(s, t, r, q);
  // The batch open stores the vertices' values from the first that differs (state/vertex_batch.hpp).
  if (ctx->inside_begin_end()) ctx->batch.texcoord[u].set_next(ctx->batch.size(), ctx->current.texcoord[u]);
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

// glFog (GL 1.5 § 3.10): the fog state, read by the fragment stage (fragment/shade.hpp).
namespace {

// The values a fog parameter takes: 4 for the colour, 1 for the others, 0 for a name
// that is none (GL_INVALID_ENUM).
int fog_param_count(GLenum pname) {
  switch (pname) {
    case GL_FOG_MODE:
    case GL_FOG_DENSITY:
    case GL_FOG_START:
    case GL_FOG_END:
    case GL_FOG_INDEX:
    case GL_FOG_COORD_SRC: return 1;
    case GL_FOG_COLOR: return 4;
    default: return 0;
  }
}
std::size_t fog_copy_count(GLenum pname) { return static_cast<std::size_t>(fog_param_count(pname)); }

// Mesa's INT_TO_FLOAT for colours given as integers.
GLfloat int_color(GLint i) { return static_cast<GLfloat>((2.0f * float(i) + 1.0f) * (1.0f / 4294967294.0)); }

// An enum given as a float (GL_FOG_MODE, GL_FOG_COORD_SRC): truncated to an integer as
// Mesa's (GLenum)(GLint) conversion does; NaN and values outside GLint name no enum
// (0 is neither a fog mode nor a coordinate source). Converting those directly is
// undefined behaviour (minigl_fuzz, UBSan float-cast-overflow).
GLenum float_enum(GLfloat v) {
  if (!(v > -2147483649.0 && v < 2147483648.0)) return 0;
  return static_cast<GLenum>(static_cast<GLint>(v));
}

void fog(GLenum pname, const GLfloat* p) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (fog_param_count(pname) == 0) return record_error(*ctx, GL_INVALID_ENUM);
  if (!p) return;
  FogState& f = ctx->fog;
  switch (pname) {
    case GL_FOG_MODE: {
      const GLenum m = float_enum(p[0]);
      if (m != GL_LINEAR && m != GL_EXP && m != GL_EXP2) return record_error(*ctx, GL_INVALID_ENUM);
      f.mode = m;
      break;
    }
    case GL_FOG_DENSITY:
      if (p[0] < 0.0f) return record_error(*ctx, GL_INVALID_VALUE);
      f.density = p[0];
      break;
    case GL_FOG_START: f.start = p[0]; break;
    case GL_FOG_END: f.end = p[0]; break;
    case GL_FOG_INDEX: f.index = p[0]; break;
    case GL_FOG_COORD_SRC: {
      const GLenum s = float_enum(p[0]);
      if (s != GL_FOG_COORD && s != GL_FRAGMENT_DEPTH) return record_error(*ctx, GL_INVALID_ENUM);
      f.coord_src = s;
      break;
    }
    case GL_FOG_COLOR:
      for (int k = 0; k < 4; ++k) f.color[k] = std::clamp(p[k], 0.0f, 1.0f);
      break;
  }
}

void fog_scalar(GLenum pname, GLfloat param) {
  // The scalar forms take single-valued parameters only.
  if (fog_param_count(pname) > 1) {
    if (Context* ctx = api::context_changing(dirty::kRaster)) record_error(*ctx, GL_INVALID_ENUM);
    return;
  }
  fog(pname, &param);
}

}  // namespace

MGLAPI void APIENTRY mglFogf(GLenum pname, GLfloat param) {
  MGL_COMPILE(mglFogf, pname, param);
  fog_scalar(pname, param);
}
MGLAPI void APIENTRY mglFogi(GLenum pname, GLint param) {
  MGL_COMPILE(mglFogi, pname, param);
  fog_scalar(pname, static_cast<GLfloat>(param));
}
MGLAPI void APIENTRY mglFogfv(GLenum pname, const GLfloat* params) {
  MGL_COMPILE(mglFogfv, pname, lists::copy(params, fog_copy_count(pname)));
  fog(pname, params);
}
MGLAPI void APIENTRY mglFogiv(GLenum pname, const GLint* params) {
  MGL_COMPILE(mglFogiv, pname, lists::copy(params, fog_copy_count(pname)));
  GLfloat f[4] = {0, 0, 0, 0};
  const int n = fog_param_count(pname);
  if (params)
    for (int i = 0; i < n; ++i) f[i] = pname == GL_FOG_COLOR ? int_color(params[i]) : static_cast<GLfloat>(params[i]);
  fog(pname, params ? f : nullptr);
}
