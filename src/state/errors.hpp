// GL error recording (GL 1.5 § 2.5). The first error since the last glGetError wins,
// as in Mesa; later ones are dropped. Set MINIGL_DEBUG=1 to log every error with
// the entry point that raised it.
#pragma once

#include <GL/gl.h>

#include <source_location>

namespace mgl {

struct Context;

void record_error(Context& ctx, GLenum error,
                  std::source_location where = std::source_location::current());

}  // namespace mgl
