// The per-fragment stages of GL 1.5 § 4.1 shared by every walk (fragment/stages.inl),
// in mgl::fragment for the general walk (fragment_ops.hpp).
#pragma once

#include "fragment/raster_state.hpp"

#include <GL/gl.h>

#include <cstdint>

namespace mgl::fragment {
#define MGL_STAGE [[gnu::always_inline]] inline
#include "fragment/stages.inl"
}  // namespace mgl::fragment
