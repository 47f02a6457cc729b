// Helpers every entry point uses to find its context and validate the calling
// situation. With no current context a GL command does nothing (and queries return
// zero), as in Mesa.
#pragma once

#include "state/context.hpp"
#include "state/errors.hpp"

#include <source_location>

namespace mgl::api {

// The current context for a command that is legal anywhere (inside glBegin/glEnd too).
inline Context* context() { return current_context(); }

// The current context for a command that is illegal between glBegin and glEnd
// (GL 1.5 § 2.6.3): there it records GL_INVALID_OPERATION and returns null.
inline Context* context_outside_begin_end(std::source_location where = std::source_location::current()) {
  Context* ctx = current_context();
  if (ctx && ctx->inside_begin_end()) {
    record_error(*ctx, GL_INVALID_OPERATION, where);
    return nullptr;
  }
  return ctx;
}

// The primitive modes of glBegin and the array draws (table 2.2's POINTS .. POLYGON).
inline bool valid_primitive_mode(GLenum mode) { return mode <= GL_POLYGON; }

}  // namespace mgl::api
