#include "state/errors.hpp"

#include "state/context.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace mgl {

bool debug_enabled() {
  static const bool enabled = [] {
    const char* v = std::getenv("MINIGL_DEBUG");
    return v && *v && std::strcmp(v, "0") != 0;
  }();
  return enabled;
}

namespace {

const char* error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error";
  }
}
}  // namespace

void record_error(Context& ctx, GLenum error, SourceLocation where) {
  if (debug_enabled())
    std::fprintf(stderr, "miniGL: %s in %s (%s:%u)\n", error_name(error), where.function_name(), where.file_name(),
                 static_cast<unsigned>(where.line()));
  if (ctx.error == GL_NO_ERROR) ctx.error = error;
}

}  // namespace mgl
