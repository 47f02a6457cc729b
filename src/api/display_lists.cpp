// Display lists (GL 1.5 § 5.4): glNewList/glEndList, glCallList(s), glListBase and the
// name commands. Recording lives in src/lists (record.hpp, compiler.cpp); this file
// owns the lists' lifetime and their execution.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/compiler.hpp"
#include "lists/record.hpp"
#include "util/names.hpp"

#include <cstring>

using namespace mgl;

namespace {

void execute_list(Context& ctx, GLuint name) {
  ListState& L = ctx.lists;
  // Deeper calls are ignored (§ 5.4: "a limit on the nesting level").
  if (L.call_depth >= kMaxListNesting) return;
  const auto it = L.lists.find(name);
  if (it == L.lists.end()) return;
  // Held for the duration: nothing a list executes can delete lists, but keep it sure.
  const std::shared_ptr<DisplayList> list = it->second;
  ++L.call_depth;
  const bool outer_indexed = L.executing_indexed;
  L.executing_indexed = list->indexed;
  for (ListCommand& c : list->commands) {
    switch (c.kind) {
      case ListCommand::Kind::Call: c.call(); break;
      case ListCommand::Kind::Begin: lists::begin_list_primitive(ctx, c.mode); break;
      case ListCommand::Kind::End: lists::end_list_primitive(ctx); break;
      case ListCommand::Kind::Vertices: lists::execute_vertices(ctx, *c.vertices, c.mode, false); break;
      case ListCommand::Kind::Draw: lists::execute_vertices(ctx, *c.vertices, c.mode, true); break;
    }
  }
  L.executing_indexed = outer_indexed;
  --L.call_depth;
}

// Bytes per name of glCallLists' array, or 0 for a type § 5.4 does not list.
std::size_t list_name_size(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: return 2;
    case GL_3_BYTES: return 3;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: return 4;
    default: return 0;
  }
}

// The i-th offset of glCallLists' array (table 5.3 of § 5.4).
GLuint list_offset(GLenum type, const unsigned char* p, GLsizei i) {
  const unsigned char* e = p + static_cast<std::size_t>(i) * list_name_size(type);
  auto load = [e](auto v) {
    std::memcpy(&v, e, sizeof v);
    return v;
  };
  switch (type) {
    case GL_BYTE: return static_cast<GLuint>(load(GLbyte{}));
    case GL_UNSIGNED_BYTE: return e[0];
    case GL_SHORT: return static_cast<GLuint>(load(GLshort{}));
    case GL_UNSIGNED_SHORT: return load(GLushort{});
    case GL_INT: return static_cast<GLuint>(load(GLint{}));
    case GL_UNSIGNED_INT: return load(GLuint{});
    case GL_FLOAT: {
      // Converted to an integer; values that cannot convert name no list.
      const GLfloat f = load(GLfloat{});
      if (!(f > -2147483648.0f && f < 4294967296.0f)) return 0;
      return f < 0.0f ? static_cast<GLuint>(static_cast<GLint>(f)) : static_cast<GLuint>(f);
    }
    case GL_2_BYTES: return (GLuint{e[0]} << 8) | e[1];
    case GL_3_BYTES: return (GLuint{e[0]} << 16) | (GLuint{e[1]} << 8) | e[2];
    case GL_4_BYTES: return (GLuint{e[0]} << 24) | (GLuint{e[1]} << 16) | (GLuint{e[2]} << 8) | e[3];
    default: return 0;
  }
}

}  // namespace

MGLAPI void APIENTRY mglNewList(GLuint list, GLenum mode) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (list == 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return record_error(*ctx, GL_INVALID_ENUM);
  ListState& L = ctx->lists;
  if (L.building) return record_error(*ctx, GL_INVALID_OPERATION);
  // The list is replaced only at glEndList: until then glCallList(list) runs the old one.
  L.building = std::make_shared<DisplayList>();
  lists::start_compilation(*ctx);
  L.index = list;
  L.mode = mode;
}

MGLAPI void APIENTRY mglEndList(void) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  ListState& L = ctx->lists;
  if (!L.building) return record_error(*ctx, GL_INVALID_OPERATION);
  lists::finish_compilation(*ctx);
  L.lists[L.index] = std::move(L.building);
  L.max_name = std::max(L.max_name, L.index);
  L.building.reset();
  L.index = 0;
  L.mode = 0;
}

MGLAPI void APIENTRY mglCallList(GLuint list) {
  if (Context* ctx = current_context(); ctx && ctx->lists.recording()) lists::note_call_list(*ctx);
  MGL_COMPILE(mglCallList, list);
  if (Context* ctx = api::context()) execute_list(*ctx, list);
}

MGLAPI void APIENTRY mglCallLists(GLsizei n, GLenum type, const GLvoid* names) {
  if (Context* ctx = current_context(); ctx && ctx->lists.recording()) lists::note_call_list(*ctx);
  MGL_COMPILE(mglCallLists, n, type, lists::copy_bytes(names, n > 0 ? std::size_t(n) * list_name_size(type) : 0));
  Context* ctx = api::context();
  if (!ctx) return;
  if (list_name_size(type) == 0) return record_error(*ctx, GL_INVALID_ENUM);
  if (n < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (!names) return;
  const auto* bytes = static_cast<const unsigned char*>(names);
  // The base in effect when glCallLists starts applies to all its names, as in Mesa.
  const GLuint base = ctx->lists.base;
  for (GLsizei i = 0; i < n; ++i) execute_list(*ctx, base + list_offset(type, bytes, i));
}

MGLAPI void APIENTRY mglListBase(GLuint base) {
  MGL_COMPILE(mglListBase, base);
  if (Context* ctx = api::context_outside_begin_end()) ctx->lists.base = base;
}

MGLAPI GLuint APIENTRY mglGenLists(GLsizei range) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return 0;
  if (range < 0) {
    record_error(*ctx, GL_INVALID_VALUE);
    return 0;
  }
  ListState& L = ctx->lists;
  if (range == 0) return 0;
  // Names continue after the largest ever used, as Mesa allocates them; each becomes an
  // empty list (glIsList is true for it).
  const GLuint first = free_name_block(L.max_name, GLuint(range), [&](GLuint k) { return L.lists.count(k) != 0; });
  if (first == 0) return 0;
  for (GLsizei i = 0; i < range; ++i) L.lists[first + GLuint(i)] = std::make_shared<DisplayList>();
  L.max_name = std::max(L.max_name, first + GLuint(range) - 1);
  return first;
}

MGLAPI void APIENTRY mglDeleteLists(GLuint list, GLsizei range) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (range < 0) return record_error(*ctx, GL_INVALID_VALUE);
  ListState& L = ctx->lists;
  if (std::size_t(range) > L.lists.size()) {
    std::erase_if(L.lists, [&](const auto& e) { return e.first >= list && e.first - list < GLuint(range); });
    return;
  }
  for (GLuint i = 0; i < GLuint(range) && list + i >= list; ++i) L.lists.erase(list + i);
}

MGLAPI GLboolean APIENTRY mglIsList(GLuint list) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return GL_FALSE;
  return ctx->lists.lists.contains(list) ? GL_TRUE : GL_FALSE;
}
