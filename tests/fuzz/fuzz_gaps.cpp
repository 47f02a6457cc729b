// miniGL's count of calls that reached a feature it does not implement yet
// (MGL_UNIMPLEMENTED_CALLS): the differential check excuses those operations. Apart from
// the decoder so that no GL header of either side is needed here.
#include <minigl/minigl.h>

#include "fuzz_stream.hpp"

namespace mgl::fuzz {
int minigl_unimplemented_calls() {
  int n = 0;
  MGLcontext* ctx = mglGetCurrentContext();
  return ctx && mglGetContextInfo(ctx, MGL_UNIMPLEMENTED_CALLS, &n) ? n : 0;
}
}  // namespace mgl::fuzz
