// Immediate mode (GL 1.5 § 2.6-2.7): glBegin/glEnd and the per-vertex commands, glRect.
// Each glVertex captures the current attributes into the context's vertex batch, which
// goes to the one vertex path (pipeline::draw_batch) in pieces of at most kPieceVertices:
// the batch and its transformed vertices stay in the cache and a long glBegin/glEnd
// needs no memory in proportion to its length. A finished pair of independent
// primitives stays pending so that the next pair of the same mode joins it, as Mesa's
// vbo module merges them (pipeline/draw.hpp).
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "pipeline/draw.hpp"
#include "vertex/convert.hpp"

#include <limits>

using namespace mgl;

namespace {

// Vertices per primitive of the modes whose primitives share no vertex (those Mesa
// merges across glBegin/glEnd pairs), else 0.
std::size_t independent_size(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return 1;
    case GL_LINES: return 2;
    case GL_TRIANGLES: return 3;
    case GL_QUADS: return 4;
    default: return 0;
  }
}

// The batch holds a multiple of kPieceVertices: draw it as a piece where the mode allows.
// Vertices carried over would be lit again in the next piece, so a batch with glMaterial
// calls in it stays whole.
[[gnu::noinline]] void batch_full(Context& ctx) {
  if (!ctx.batch.material_changes.empty()) return;
  const pipeline::PieceCarry carry = pipeline::piece_carry(ctx.batch.mode, ctx.enabled[GL_LINE_STIPPLE]);
  if (!carry.split) return;
  pipeline::draw_batch(ctx, ctx.batch);
  ctx.batch.keep(carry.keep_first, carry.keep_last);
}

void vertex(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  MGL_COMPILE_VERTEX(vertex, x, y, z, w);
  Context* ctx = api::context();
  // Outside glBegin/glEnd a vertex is undefined behaviour (§ 2.6.3); it is ignored.
  if (!ctx || !ctx->inside_begin_end()) return;
  api::emit_vertex(*ctx, glm::vec4(x, y, z, w));
}

template <typename T>
GLfloat to_float(T v) {
  return static_cast<GLfloat>(v);
}

void color(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  MGL_COMPILE_VERTEX(color, r, g, b, a);
  Context* ctx = api::context();
  if (!ctx) return;
  ctx->current.color = glm::vec4(r, g, b, a);
  if (!ctx->immediate_format.color) [[unlikely]]
    api::add_to_immediate_format(*ctx, false);
  if (ctx->inside_begin_end()) ctx->batch.color.set_next(ctx->batch.size(), ctx->current.color);
  // § 2.14.3: under GL_COLOR_MATERIAL the tracked material properties follow the colour.
  if (ctx->enabled[GL_COLOR_MATERIAL]) {
    track_color_material(ctx->lighting, ctx->current.color);
    ctx->dirty |= dirty::kLighting;
  }
}

template <typename T>
void color3(T r, T g, T b) {
  color(color_component(r), color_component(g), color_component(b), 1.0f);
}
template <typename T>
void color4(T r, T g, T b, T a) {
  color(color_component(r), color_component(g), color_component(b), color_component(a));
}

template <typename T>
void rect(T x1, T y1, T x2, T y2) {
  MGL_COMPILE(rect<T>, x1, y1, x2, y2);
  // § 2.10: exactly Begin(POLYGON), the four corners counter-clockwise, End; split as
  // Mesa splits the quad it makes of it, through an index buffer in a list
  // (lists/compiler.hpp, ListState::executing_indexed).
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  mglBegin(GL_POLYGON);
  ctx->batch.rect = true;
  ctx->batch.indexed = ctx->lists.executing_indexed;
  vertex(to_float(x1), to_float(y1), 0.0f, 1.0f);
  vertex(to_float(x2), to_float(y1), 0.0f, 1.0f);
  vertex(to_float(x2), to_float(y2), 0.0f, 1.0f);
  vertex(to_float(x1), to_float(y2), 0.0f, 1.0f);
  mglEnd();
}

}  // namespace

MGLAPI void APIENTRY mglBegin(GLenum mode) {
  if (lists::record_begin(mode)) return;
  Context* ctx = api::context();
  if (!ctx) return;
  if (ctx->inside_begin_end()) return record_error(*ctx, GL_INVALID_OPERATION);
  if (!api::valid_primitive_mode(mode)) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->begin_mode = mode;
  ImmediateFormat& format = ctx->immediate_format;
  // Mesa's heuristic: attributes given outside glBegin/glEnd with no vertex after them
  // become current values, not vertex data.
  if ((format.color || format.secondary) && !format.position) format.reset();
  VertexBatch& b = ctx->batch;
  if (ctx->batch_pending) {
    if (b.mode == mode) {
      ctx->batch_pending = false;
      b.follow(ctx->current);  // the current values may have changed since glEnd
      b.color_varies = b.color_varies || format.color;
      b.secondary_varies = b.secondary_varies || format.secondary;
      format.pair_start = b.size();
      return;  // the pending batch goes on
    }
    pipeline::draw_pending_vertices(*ctx);
  }
  b.start(mode, ctx->current);
  b.color_varies = format.color;
  b.secondary_varies = format.secondary;
  format.pair_start = 0;
}

MGLAPI void APIENTRY mglEnd(void) {
  if (lists::record_end()) return;
  Context* ctx = api::context();
  if (!ctx) return;
  if (!ctx->inside_begin_end()) return record_error(*ctx, GL_INVALID_OPERATION);
  ctx->begin_mode = kOutsideBeginEnd;
  VertexBatch& b = ctx->batch;
  ImmediateFormat& format = ctx->immediate_format;
  if (b.size() > format.pair_start) {
    format.position = format.stored = true;
    format.stored_vertices += b.size() - format.pair_start;
  }
  // A batch with glMaterial calls in it is drawn now: the material must be current after
  // glEnd.
  if (const std::size_t size = independent_size(b.mode); size && b.material_changes.empty()) {
    b.truncate(b.size() - b.size() % size);  // an incomplete last primitive is dropped
    ctx->batch_pending = b.size() > 0;
    return;
  }
  pipeline::draw_pending_vertices(*ctx);
}

void api::add_to_immediate_format(Context& ctx, bool secondary) {
  ImmediateFormat& format = ctx.immediate_format;
  if (!ctx.inside_begin_end()) {
    // A new attribute draws the vertices stored so far in the old format (Mesa's
    // vbo_exec_wrap_upgrade_vertex), and after more than 8 of them starts a new one.
    if (ctx.batch_pending) pipeline::draw_pending_vertices(ctx);
    if (format.position && format.stored_vertices > 8) {
      const bool stored = format.stored;
      format.reset();
      format.stored = stored;
    }
  } else {
    VertexBatch& b = ctx.batch;
    // Mesa draws the vertices stored so far in the old format, and goes on with the
    // incomplete primitive's: so do the modes whose primitives share no vertex.
    const std::size_t k = independent_size(b.mode), n = b.size();
    if (k && n >= k && b.material_changes.empty() && !ctx.lists.compiling_vertices) {
      pipeline::draw_leading_vertices(ctx, n - n % k);
      format.pair_start = 0;
    }
    (secondary ? b.secondary_varies : b.color_varies) = true;
  }
  format.stored_vertices = 0;
  (secondary ? format.secondary : format.color) = true;
}

void api::emit_vertex(Context& ctx, const glm::vec4& position) {
  VertexBatch& b = ctx.batch;
  const CurrentState& c = ctx.current;
  b.append(position, c);
  if (b.size() >= pipeline::kPieceVertices && b.size() % pipeline::kPieceVertices == 0 && !ctx.lists.compiling_vertices) [[unlikely]]
    batch_full(ctx);
}

// glVertex{234}{sifd}[v]
#define MGL_VERTEX_VARIANTS(suffix, T)                                                                      \
  MGLAPI void APIENTRY mglVertex2##suffix(T x, T y) { vertex(to_float(x), to_float(y), 0.0f, 1.0f); }       \
  MGLAPI void APIENTRY mglVertex3##suffix(T x, T y, T z) { vertex(to_float(x), to_float(y), to_float(z), 1.0f); } \
  MGLAPI void APIENTRY mglVertex4##suffix(T x, T y, T z, T w) {                                             \
    vertex(to_float(x), to_float(y), to_float(z), to_float(w));                                             \
  }                                                                                                         \
  MGLAPI void APIENTRY mglVertex2##suffix##v(const T* v) {                                                  \
    if (v) vertex(to_float(v[0]), to_float(v[1]), 0.0f, 1.0f);                                              \
  }                                                                                                         \
  MGLAPI void APIENTRY mglVertex3##suffix##v(const T* v) {                                                  \
    if (v) vertex(to_float(v[0]), to_float(v[1]), to_float(v[2]), 1.0f);                                    \
  }                                                                                                         \
  MGLAPI void APIENTRY mglVertex4##suffix##v(const T* v) {                                                  \
    if (v) vertex(to_float(v[0]), to_float(v[1]), to_float(v[2]), to_float(v[3]));                          \
  }
MGL_VERTEX_VARIANTS(s, GLshort)
MGL_VERTEX_VARIANTS(i, GLint)
MGL_VERTEX_VARIANTS(f, GLfloat)
MGL_VERTEX_VARIANTS(d, GLdouble)
#undef MGL_VERTEX_VARIANTS

// glColor{34}{b,s,i,f,d,ub,us,ui}[v]
#define MGL_COLOR_VARIANTS(suffix, T)                                                                       \
  MGLAPI void APIENTRY mglColor3##suffix(T r, T g, T b) { color3<T>(r, g, b); }                             \
  MGLAPI void APIENTRY mglColor4##suffix(T r, T g, T b, T a) { color4<T>(r, g, b, a); }                     \
  MGLAPI void APIENTRY mglColor3##suffix##v(const T* v) {                                                   \
    if (v) color3<T>(v[0], v[1], v[2]);                                                                     \
  }                                                                                                         \
  MGLAPI void APIENTRY mglColor4##suffix##v(const T* v) {                                                   \
    if (v) color4<T>(v[0], v[1], v[2], v[3]);                                                               \
  }
MGL_COLOR_VARIANTS(b, GLbyte)
MGL_COLOR_VARIANTS(s, GLshort)
MGL_COLOR_VARIANTS(i, GLint)
MGL_COLOR_VARIANTS(f, GLfloat)
MGL_COLOR_VARIANTS(d, GLdouble)
MGL_COLOR_VARIANTS(ub, GLubyte)
MGL_COLOR_VARIANTS(us, GLushort)
MGL_COLOR_VARIANTS(ui, GLuint)
#undef MGL_COLOR_VARIANTS

MGLAPI void APIENTRY mglEdgeFlag(GLboolean flag) {
  MGL_COMPILE_VERTEX(mglEdgeFlag, flag);
  Context* ctx = api::context();
  if (!ctx) return;
  ctx->current.edge_flag = flag != GL_FALSE;
  if (ctx->inside_begin_end()) ctx->batch.edge_flag.set_next(ctx->batch.size(), ctx->current.edge_flag);
}
MGLAPI void APIENTRY mglEdgeFlagv(const GLboolean* flag) {
  if (flag) mglEdgeFlag(*flag);
}

// glRect{sifd}[v]
#define MGL_RECT_VARIANTS(suffix, T)                                                                        \
  MGLAPI void APIENTRY mglRect##suffix(T x1, T y1, T x2, T y2) { rect<T>(x1, y1, x2, y2); }                  \
  MGLAPI void APIENTRY mglRect##suffix##v(const T* v1, const T* v2) {                                       \
    if (v1 && v2) rect<T>(v1[0], v1[1], v2[0], v2[1]);                                                      \
  }
MGL_RECT_VARIANTS(s, GLshort)
MGL_RECT_VARIANTS(i, GLint)
MGL_RECT_VARIANTS(f, GLfloat)
MGL_RECT_VARIANTS(d, GLdouble)
#undef MGL_RECT_VARIANTS
