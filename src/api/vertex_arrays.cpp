// Vertex-array state (GL 1.5 § 2.8): glXxxPointer, glEnableClientState /
// glDisableClientState, glClientActiveTexture, glGetPointerv, glLockArraysEXT /
// glUnlockArraysEXT (GL_EXT_compiled_vertex_array). The draw commands that read the
// arrays are in api/draw_arrays.cpp.
//
// Errors follow the specification in Mesa's order: a negative stride is checked first
// (GL_INVALID_VALUE), then the type (GL_INVALID_ENUM), then the size (GL_INVALID_VALUE).
// Every one of these commands is illegal between glBegin and glEnd (§ 2.6.3), as in Mesa.
// Table 2.4 of the specification gives the sizes and types each array accepts.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"

#include <initializer_list>

using namespace mgl;

namespace {

bool one_of(GLenum v, std::initializer_list<GLenum> list) {
  for (GLenum x : list)
    if (x == v) return true;
  return false;
}

// Validates and stores one glXxxPointer call into `array`.
void set_pointer(Context& ctx, ClientArray& array, GLint size, GLenum type, GLsizei stride, const void* pointer,
                 std::initializer_list<GLint> sizes, std::initializer_list<GLenum> types) {
  if (stride < 0) return record_error(ctx, GL_INVALID_VALUE);
  if (!one_of(type, types)) return record_error(ctx, GL_INVALID_ENUM);
  bool size_ok = false;
  for (GLint s : sizes) size_ok = size_ok || s == size;
  if (!size_ok) return record_error(ctx, GL_INVALID_VALUE);
  array.size = size;
  array.type = type;
  array.stride = stride;
  array.pointer = pointer;
  // § 2.9.1: the array buffer binding in effect is captured with the pointer.
  array.buffer = ctx.arrays.array_buffer;
  array.detached = false;
}

void set_client_state(GLenum cap, bool on) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  ClientArray* array = ctx->arrays.array_for_capability(cap);
  if (!array) return record_error(*ctx, GL_INVALID_ENUM);
  array->enabled = on;
}

}  // namespace

MGLAPI void APIENTRY mglVertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  if (Context* ctx = api::context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.vertex, size, type, stride, pointer, {2, 3, 4},
                {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}

MGLAPI void APIENTRY mglNormalPointer(GLenum type, GLsizei stride, const void* pointer) {
  if (Context* ctx = api::context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.normal, 3, type, stride, pointer, {3},
                {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}

MGLAPI void APIENTRY mglColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  if (Context* ctx = api::context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.color, size, type, stride, pointer, {3, 4},
                {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT,
                 GL_DOUBLE});
}

MGLAPI void APIENTRY mglSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  // GL 1.5 allows size 3 only; Mesa also accepts 4 (a later version's rule).
  if (Context* ctx = api::context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.secondary_color, size, type, stride, pointer, {3},
                {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT,
                 GL_DOUBLE});
}

MGLAPI void APIENTRY mglIndexPointer(GLenum type, GLsizei stride, const void* pointer) {
  // Accepted and stored; colour-index arrays have no effect in RGBA mode (§ 2.8).
  if (Context* ctx = api::context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.index, 1, type, stride, pointer, {1},
                {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}

MGLAPI void APIENTRY mglTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  if (Context* ctx = api::context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.active_texcoord(), size, type, stride, pointer, {1, 2, 3, 4},
                {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}

MGLAPI void APIENTRY mglFogCoordPointer(GLenum type, GLsizei stride, const void* pointer) {
  if (Context* ctx = api::context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.fog_coord, 1, type, stride, pointer, {1}, {GL_FLOAT, GL_DOUBLE});
}

MGLAPI void APIENTRY mglEdgeFlagPointer(GLsizei stride, const void* pointer) {
  if (Context* ctx = api::context_outside_begin_end())
    set_pointer(*ctx, ctx->arrays.edge_flag, 1, GL_UNSIGNED_BYTE, stride, pointer, {1}, {GL_UNSIGNED_BYTE});
}

MGLAPI void APIENTRY mglEnableClientState(GLenum cap) { set_client_state(cap, true); }
MGLAPI void APIENTRY mglDisableClientState(GLenum cap) { set_client_state(cap, false); }

MGLAPI void APIENTRY mglClientActiveTexture(GLenum texture) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + kMaxTextureUnits) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->arrays.client_active_texture = texture;
}

MGLAPI void APIENTRY mglGetPointerv(GLenum pname, void** params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || !params) return;
  ClientArrayState& a = ctx->arrays;
  const ClientArray* array = nullptr;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: array = &a.vertex; break;
    case GL_NORMAL_ARRAY_POINTER: array = &a.normal; break;
    case GL_COLOR_ARRAY_POINTER: array = &a.color; break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: array = &a.secondary_color; break;
    case GL_INDEX_ARRAY_POINTER: array = &a.index; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: array = &a.active_texcoord(); break;
    case GL_FOG_COORD_ARRAY_POINTER: array = &a.fog_coord; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: array = &a.edge_flag; break;
    case GL_FEEDBACK_BUFFER_POINTER: *params = ctx->render_mode.feedback.buffer; return;
    case GL_SELECTION_BUFFER_POINTER: *params = ctx->render_mode.select.buffer; return;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
  *params = const_cast<void*>(array->pointer);
}

MGLAPI void APIENTRY mglLockArraysEXT(GLint first, GLsizei count) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (first < 0 || count <= 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (ctx->arrays.lock_count != 0) return record_error(*ctx, GL_INVALID_OPERATION);
  ctx->arrays.lock_first = first;
  ctx->arrays.lock_count = count;
}

MGLAPI void APIENTRY mglUnlockArraysEXT(void) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (ctx->arrays.lock_count == 0) return record_error(*ctx, GL_INVALID_OPERATION);
  ctx->arrays.lock_first = 0;
  ctx->arrays.lock_count = 0;
}

namespace {

// One row of table 2.5: which arrays a glInterleavedArrays format enables, their sizes,
// and the offsets (in multiples of the float size f) inside one element.
struct InterleavedFormat {
  GLenum format;
  bool texcoord, color, normal;
  GLint st, sc, sv;  // texture coordinate, colour and vertex sizes
  GLenum tc;         // colour type
  int pc, pn, pv, s;  // colour, normal and vertex offsets and the stride, in units of f (c: 4 bytes of ubyte colour = 1f)
};

constexpr InterleavedFormat kInterleaved[] = {
    {GL_V2F, false, false, false, 0, 0, 2, 0, 0, 0, 0, 2},
    {GL_V3F, false, false, false, 0, 0, 3, 0, 0, 0, 0, 3},
    {GL_C4UB_V2F, false, true, false, 0, 4, 2, GL_UNSIGNED_BYTE, 0, 0, 1, 3},
    {GL_C4UB_V3F, false, true, false, 0, 4, 3, GL_UNSIGNED_BYTE, 0, 0, 1, 4},
    {GL_C3F_V3F, false, true, false, 0, 3, 3, GL_FLOAT, 0, 0, 3, 6},
    {GL_N3F_V3F, false, false, true, 0, 0, 3, 0, 0, 0, 3, 6},
    {GL_C4F_N3F_V3F, false, true, true, 0, 4, 3, GL_FLOAT, 0, 4, 7, 10},
    {GL_T2F_V3F, true, false, false, 2, 0, 3, 0, 0, 0, 2, 5},
    {GL_T4F_V4F, true, false, false, 4, 0, 4, 0, 0, 0, 4, 8},
    {GL_T2F_C4UB_V3F, true, true, false, 2, 4, 3, GL_UNSIGNED_BYTE, 2, 0, 3, 6},
    {GL_T2F_C3F_V3F, true, true, false, 2, 3, 3, GL_FLOAT, 2, 0, 5, 8},
    {GL_T2F_N3F_V3F, true, false, true, 2, 0, 3, 0, 0, 2, 5, 8},
    {GL_T2F_C4F_N3F_V3F, true, true, true, 2, 4, 3, GL_FLOAT, 2, 6, 9, 12},
    {GL_T4F_C4F_N3F_V4F, true, true, true, 4, 4, 4, GL_FLOAT, 4, 8, 11, 15},
};

}  // namespace

// § 2.8: the format's arrays set up with glXxxPointer and enabled, the others disabled,
// pointers offset from `pointer` (an offset into the bound array buffer if there is one).
// Like Mesa, the secondary colour and fog coordinate arrays are left as they are.
MGLAPI void APIENTRY mglInterleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (stride < 0) return record_error(*ctx, GL_INVALID_VALUE);
  const InterleavedFormat* f = nullptr;
  for (const InterleavedFormat& x : kInterleaved)
    if (x.format == format) f = &x;
  if (!f) return record_error(*ctx, GL_INVALID_ENUM);
  constexpr int kF = sizeof(GLfloat);
  const GLsizei s = stride != 0 ? stride : f->s * kF;
  const auto at = [pointer](int units) {
    return static_cast<const void*>(static_cast<const char*>(pointer) + static_cast<std::ptrdiff_t>(units) * kF);
  };
  ClientArrayState& a = ctx->arrays;
  a.edge_flag.enabled = false;
  a.index.enabled = false;
  ClientArray& tex = a.active_texcoord();
  tex.enabled = f->texcoord;
  if (f->texcoord) set_pointer(*ctx, tex, f->st, GL_FLOAT, s, at(0), {f->st}, {GL_FLOAT});
  a.color.enabled = f->color;
  if (f->color) set_pointer(*ctx, a.color, f->sc, f->tc, s, at(f->pc), {f->sc}, {f->tc});
  a.normal.enabled = f->normal;
  if (f->normal) set_pointer(*ctx, a.normal, 3, GL_FLOAT, s, at(f->pn), {3}, {GL_FLOAT});
  a.vertex.enabled = true;
  set_pointer(*ctx, a.vertex, f->sv, GL_FLOAT, s, at(f->pv), {f->sv}, {GL_FLOAT});
}
