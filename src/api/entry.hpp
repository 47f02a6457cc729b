// Helpers every entry point uses to find its context and validate the calling
// situation. With no current context a GL command does nothing (and queries return
// zero), as in Mesa.
#pragma once

#include "backend/tiles.hpp"
#include "pipeline/draw.hpp"
#include "state/context.hpp"
#include "state/errors.hpp"

#include <source_location>

namespace mgl::api {

// Between glBegin and glEnd: one vertex at `position` with the current attributes, as
// glVertex and glArrayElement issue it (api/begin_end.cpp).
void emit_vertex(Context& ctx, const glm::vec4& position);

// glColor or glSecondaryColor (`secondary`) of an attribute not yet in Mesa's
// immediate-mode vertex format (ImmediateFormat, state/context.hpp) adds it.
[[gnu::noinline]] void add_to_immediate_format(Context& ctx, bool secondary);

// Everything drawn so far reaches the framebuffer: pending vertices are drawn and the
// tile bins flushed. Every read or rebinding of the framebuffer goes through here.
inline void flush(Context& ctx) {
  if (ctx.batch_pending) pipeline::draw_pending_vertices(ctx);
  ctx.bins.flush();
}

// Points the framebuffer's drawing and reading at the colour buffers GL_DRAW_BUFFER and
// GL_READ_BUFFER name (api/buffers.cpp), flushing first when that changes them.
void select_color_buffers(Context& ctx);

// The current context for a command that is legal anywhere (inside glBegin/glEnd too).
inline Context* context() { return current_context(); }

// The current context for a command that is illegal between glBegin and glEnd
// (GL 1.5 § 2.6.3): there it records GL_INVALID_OPERATION and returns null.
inline Context* context_outside_begin_end(SourceLocation where = SourceLocation::current()) {
  Context* ctx = current_context();
  if (ctx && ctx->inside_begin_end()) {
    record_error(*ctx, GL_INVALID_OPERATION, where);
    return nullptr;
  }
  if (ctx && ctx->batch_pending) pipeline::draw_pending_vertices(*ctx);
  // Mesa's FLUSH_VERTICES after stored vertices drops its immediate-mode vertex format.
  if (ctx && ctx->immediate_format.stored) ctx->immediate_format.reset();
  return ctx;
}

// context_outside_begin_end() for a command that changes the state of the attribute
// `groups` (state/dirty.hpp): validation derives them again before the next draw. The
// vertices pending are drawn first, under the state they were given with.
inline Context* context_changing(std::uint32_t groups, SourceLocation where = SourceLocation::current()) {
  Context* ctx = context_outside_begin_end(where);
  if (ctx) ctx->dirty |= groups;
  return ctx;
}

// The primitive modes of glBegin and the array draws (table 2.2's POINTS .. POLYGON).
inline bool valid_primitive_mode(GLenum mode) { return mode <= GL_POLYGON; }

}  // namespace mgl::api
