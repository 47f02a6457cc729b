#include "tnl/viewport.hpp"

#include "state/context.hpp"
#include "util/fma_clones.hpp"

#include <cmath>
#include <cstring>

namespace mgl::tnl {

namespace {
// a * b + c rounded twice (the build passes -ffp-contract=off, so it is never fused).
float mul_add(float a, float b, float c) { return a * b + c; }
}  // namespace

ViewportTransform::ViewportTransform(const Context& ctx) {
  const ViewportState& vp = ctx.viewport;
  const float half_w = 0.5f * static_cast<float>(vp.width);
  const float half_h = 0.5f * static_cast<float>(vp.height);
  const float n = static_cast<float>(vp.depth_near), f = static_cast<float>(vp.depth_far);
  const float half_d = (f - n) * 0.5f;
  scale[0] = half_w;
  translate[0] = half_w + static_cast<float>(vp.x);
  scale[1] = -half_h;
  translate[1] = static_cast<float>(ctx.framebuffer.height()) - (half_h + static_cast<float>(vp.y));
  scale[2] = half_d;
  translate[2] = n + half_d;
}

void ViewportTransform::copy_varyings(const ClipVertex& v, WindowVertex& w) const {
  std::memcpy(w.varying.data(), v.varying.data(), sizeof(float) * kVaryingColorCount);
  if (back_colors)
    std::memcpy(w.varying.data() + kVaryingBackColorR, v.varying.data() + kVaryingBackColorR,
                sizeof(float) * kFaceColorVaryings);
  if (coordinates)
    std::memcpy(w.varying.data() + kVaryingTexCoord0, v.varying.data() + kVaryingTexCoord0,
                sizeof(float) * (kVaryingCount - kVaryingTexCoord0));
}

// Called for every vertex: its fused multiply-adds are instructions, not calls, where
// the CPU has FMA.
MGL_FMA_CLONES WindowVertex ViewportTransform::to_window(const ClipVertex& v) const {
  const float oow = 1.0f / v.position.w;
  WindowVertex w;
  w.x = std::fma(v.position.x * oow, scale[0], translate[0]);
  w.y_down = std::fma(v.position.y * oow, scale[1], translate[1]);
  w.z = std::fma(v.position.z * oow, scale[2], translate[2]);
  w.oow = oow;
  copy_varyings(v, w);
  w.point_size = v.point_size;
  return w;
}

WindowVertex ViewportTransform::to_window_unfused(const ClipVertex& v) const {
  const float oow = 1.0f / v.position.w;
  WindowVertex w;
  w.x = mul_add(v.position.x * oow, scale[0], translate[0]);
  w.y_down = mul_add(v.position.y * oow, scale[1], translate[1]);
  w.z = mul_add(v.position.z * oow, scale[2], translate[2]);
  w.oow = oow;
  copy_varyings(v, w);
  w.point_size = v.point_size;
  return w;
}

}  // namespace mgl::tnl
