// A vertex in window coordinates, after perspective division and the viewport
// transform (GL 1.5 § 2.11.1). The rasterizer follows llvmpipe, which works in
// gallium's y-down window space, so each vertex carries both its GL (y-up) window
// position and the y-down one (`y_down`) computed exactly as Mesa's viewport does;
// snapping and interpolation use the latter so that rounding matches.
#pragma once

#include "state/varyings.hpp"

#include <array>

namespace mgl {

struct WindowVertex {
  float x;       // GL window x
  float y_down;  // window y measured from the top of the drawable
  float z;       // window depth in [0, 1] after glDepthRange
  float oow;     // 1 / w_clip, for perspective-correct interpolation
  std::array<float, kClipVaryingCount> varying;  // back colours until setup picks a face
  float point_size;
};

}  // namespace mgl
