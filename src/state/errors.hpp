// GL error recording (GL 1.5 § 2.5). The first error since the last glGetError wins,
// as in Mesa; later ones are dropped. Set MINIGL_DEBUG=1 to log every error with
// the entry point that raised it.
#pragma once

#include <GL/gl.h>

#include <source_location>

namespace mgl {

struct Context;

#ifdef __cpp_lib_source_location
using SourceLocation = std::source_location;
#else
// Clang 14 with libstdc++ 12 (the fuzzing build, tests/fuzz) has no std::source_location:
// the same fields from the builtins it is made of.
struct SourceLocation {
  static constexpr SourceLocation current(const char* file = __builtin_FILE(), const char* function = __builtin_FUNCTION(),
                                          unsigned line = __builtin_LINE()) noexcept {
    return {file, function, line};
  }
  constexpr const char* file_name() const noexcept { return file_; }
  constexpr const char* function_name() const noexcept { return function_; }
  constexpr unsigned line() const noexcept { return line_; }
  const char* file_;
  const char* function_;
  unsigned line_;
};
#endif

void record_error(Context& ctx, GLenum error, SourceLocation where = SourceLocation::current());

// Whether MINIGL_DEBUG asks for errors and unimplemented calls to be logged.
bool debug_enabled();

}  // namespace mgl
