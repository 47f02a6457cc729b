#include "state/context.hpp"

namespace mgl {

// Every GL call reads it. In the shared library the default (general-dynamic) model
// makes that a call to __tls_get_addr; initial-exec is one %fs-relative load, as Mesa
// does for its current context (it takes a few bytes of the static TLS that glibc
// keeps for libraries loaded later with dlopen).
[[gnu::tls_model("initial-exec")]] constinit thread_local Context* detail::t_current = nullptr;

void set_current_context(Context* ctx) { detail::t_current = ctx; }

MatrixStack& Context::current_matrix_stack() {
  switch (transform.matrix_mode) {
    case GL_PROJECTION: return transform.projection;
    case GL_TEXTURE: return transform.texture[texture.active];
    default: return transform.modelview;
  }
}

}  // namespace mgl
