#include "raster/pixels.hpp"

#include "fragment/fragment_ops.hpp"
#include "fragment/shade.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace mgl::raster {

namespace {

// The texel under the centre of pixel p, along an axis whose image starts at `origin`
// and spans `n` texels `zoom` pixels each: llvmpipe's nearest sample floor(s n) of the
// interpolated s = (p + 1/2 - origin) / (n zoom), clamped to the edge.
int texel(int p, int origin, float zoom, int n) {
  const double s = (double(p) + 0.5 - double(origin)) / double(zoom);
  const int i = int(std::floor(s));
  return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

// Whether the fragment operations of `s` reduce to a plain write of every channel.
bool plain_write(const fragment::RasterState& s, const Framebuffer& fb) {
  return !(s.depth_test && fb.has_depth()) && !s.stencil.enabled && !s.alpha.enabled && !s.blend.enabled &&
         !s.logic_op && s.color_write_mask == 0xFFFFFFFFu;
}

}  // namespace

void run_draw_pixels(const void* body, Framebuffer& fb, const Rect& r) {
  const auto& c = *static_cast<const DrawPixelsCommand*>(body);
  const int px0 = std::max(r.x0, c.covered.x0), px1 = std::min(r.x1, c.covered.x1);
  const int py0 = std::max(r.y0, c.covered.y0), py1 = std::min(r.y1, c.covered.y1);
  if (px0 >= px1 || py0 >= py1) return;
  thread_local std::vector<int> columns;
  columns.resize(std::size_t(px1 - px0));
  for (int px = px0; px < px1; ++px) columns[std::size_t(px - px0)] = texel(px, c.x, c.zoom_x, c.width);
  const bool plain = c.kind == DrawPixelsCommand::Kind::color && c.rgba8 && (c.raw || (!c.state.shade && plain_write(c.state, fb)));
  float varyings[kVaryingCount];
  std::memcpy(varyings, c.color, sizeof varyings);
  const fragment::ShadeState* shading = c.kind == DrawPixelsCommand::Kind::color ? c.state.shade.state.get() : nullptr;
  fragment::Interpolants planes{};
  if (shading) {
    planes.oow.a0 = 1.0f;
    for (int k = 0; k < 4; ++k) planes.varying[std::size_t(kVaryingTexCoord0 + k)].a0 = c.texcoord[k];
  }
  // The fragments that pass, for an active occlusion query (§ 4.1.7): the plain and
  // stencil writes pass every one.
  std::uint64_t passed = 0;
  if (c.state.samples_passed && (plain || c.kind == DrawPixelsCommand::Kind::stencil))
    passed = std::uint64_t(px1 - px0) * std::uint64_t(py1 - py0);
  for (int py = py0; py < py1; ++py) {
    const std::size_t row = std::size_t(texel(py, c.y, c.zoom_y, c.height)) * std::size_t(c.width);
    if (plain) {
      std::uint32_t* dst = fb.color_row(py);
      const std::uint32_t* src = c.rgba8 + row;
      if (c.zoom_x == 1.0f)
        std::memcpy(dst + px0, src + columns[0], std::size_t(px1 - px0) * 4);
      else
        for (int px = px0; px < px1; ++px) dst[px] = src[columns[std::size_t(px - px0)]];
      continue;
    }
    for (int px = px0; px < px1; ++px) {
      const std::size_t t = row + std::size_t(columns[std::size_t(px - px0)]);
      switch (c.kind) {
        case DrawPixelsCommand::Kind::color:
          if (c.rgba8) {
            const std::uint32_t v = c.rgba8[t];
            for (int k = 0; k < 4; ++k) varyings[k] = float((v >> (8 * k)) & 0xFF) * (1.0f / 255.0f);
          } else {
            std::memcpy(varyings, c.rgba + 4 * t, 4 * sizeof(float));
          }
          if (shading) {
            float v[kVaryingCount] = {};
            std::memcpy(v, varyings, 4 * sizeof(float));
            for (int k = 0; k < 4; ++k) v[kVaryingTexCoord0 + k] = c.texcoord[k];
            fragment::shade(*shading, planes, px, fb.height() - 1 - py, v);
            passed += fragment::write_fragment(c.state, fb, px, py, c.z, v);
            break;
          }
          passed += fragment::write_fragment(c.state, fb, px, py, c.z, varyings);
          break;
        case DrawPixelsCommand::Kind::depth:
          passed += fragment::write_fragment(c.state, fb, px, py, c.depth[t], varyings);
          break;
        case DrawPixelsCommand::Kind::stencil: {
          std::uint8_t* sp = fb.stencil_row(py) + px;
          *sp = std::uint8_t((c.stencil[t] & c.stencil_write_mask) | (*sp & ~c.stencil_write_mask));
          break;
        }
      }
    }
  }
  if (std::atomic<std::uint64_t>* counter = fragment::samples_counter(c.state); counter && passed)
    counter->fetch_add(passed, std::memory_order_relaxed);
}

}  // namespace mgl::raster
