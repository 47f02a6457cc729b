// The back end's snapshot of the per-fragment tests and the logic op, from the context:
// what Mesa's state tracker hands llvmpipe (st_atom_depth.c, st_atom_blend.c).
#pragma once

#include "fragment/raster_state.hpp"
#include "state/context.hpp"
#include "surface/framebuffer.hpp"

#include <algorithm>

namespace mgl::fragment {

inline void snapshot_fragment_tests(const Context& ctx, RasterState& s) {
  s.alpha.enabled = ctx.enabled[GL_ALPHA_TEST] && ctx.alpha_test.func != GL_ALWAYS;
  s.alpha.func = ctx.alpha_test.func;
  s.alpha.ref = float_to_unorm<8>(ctx.alpha_test.ref);
  // The test exists only with stencil bits; ALWAYS with every operation KEEP is no test.
  const StencilState& st = ctx.stencil;
  s.stencil.enabled = ctx.enabled[GL_STENCIL_TEST] && ctx.framebuffer.has_stencil() &&
                      !(st.func == GL_ALWAYS && st.fail == GL_KEEP && st.zfail == GL_KEEP && st.zpass == GL_KEEP);
  if (s.stencil.enabled) {
    s.stencil.func = st.func;
    s.stencil.ref = static_cast<std::uint32_t>(std::clamp(st.ref, 0, 0xFF));
    s.stencil.value_mask = st.value_mask & 0xFFu;
    s.stencil.write_mask = st.write_mask & 0xFFu;
    s.stencil.fail = st.fail;
    s.stencil.zfail = st.zfail;
    s.stencil.zpass = st.zpass;
  }
  // § 4.1.10: with the logic op on, blending is not performed.
  s.logic_op = ctx.enabled[GL_COLOR_LOGIC_OP] && ctx.logic_op.op != GL_COPY;
  s.logic_op_mode = ctx.logic_op.op;
  if (ctx.enabled[GL_COLOR_LOGIC_OP]) s.blend.enabled = false;
}

}  // namespace mgl::fragment
