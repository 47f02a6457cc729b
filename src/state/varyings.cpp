#include "state/varyings.hpp"

#include <atomic>
#include <cstdlib>
#include <mutex>

namespace mgl {

VaryingLayout varying_layout(bool flat_shading, bool color_sum, unsigned texture_units, bool fog,
                             unsigned uniform_colors) {
  VaryingLayout l;
  const auto colors = [&](unsigned bit) {
    return flat_shading || (uniform_colors & bit) ? Interpolation::flat : Interpolation::perspective;
  };
  l.slot[l.slot_count++] = {VaryingAttribute::primary_color, kVaryingColorR, 4, colors(1u)};
  if (color_sum) l.slot[l.slot_count++] = {VaryingAttribute::secondary_color, kVaryingSecondaryR, 3, colors(2u)};
  for (int u = 0; u < kVaryingTextureUnits; ++u)
    if (texture_units >> u & 1u)
      l.slot[l.slot_count++] = {VaryingAttribute::texcoord, std::uint8_t(kVaryingTexCoord0 + 4 * u), 4,
                                Interpolation::perspective};
  if (fog) l.slot[l.slot_count++] = {VaryingAttribute::fog_coord, kVaryingFogCoord, 1, Interpolation::perspective};
  std::array<bool, kVaryingCount> held{};
  for (int s = 0; s < l.slot_count; ++s) {
    const VaryingSlot& slot = l.slot[static_cast<std::size_t>(s)];
    for (int k = slot.first; k < slot.first + slot.count; ++k) {
      held[static_cast<std::size_t>(k)] = true;
      if (slot.interpolation == Interpolation::flat) l.flat[static_cast<std::size_t>(l.flat_count++)] = std::uint8_t(k);
      else l.smooth[static_cast<std::size_t>(l.smooth_count++)] = std::uint8_t(k);
    }
  }
  for (int k = 0; k < kVaryingColorCount; ++k)
    if (!held[static_cast<std::size_t>(k)]) l.unused[static_cast<std::size_t>(l.unused_count++)] = std::uint8_t(k);
  bool prefix = l.flat_count == 0;
  for (int j = 0; j < l.smooth_count; ++j) prefix = prefix && l.smooth[static_cast<std::size_t>(j)] == j;
  l.smooth_prefix = prefix ? l.smooth_count : 0;
  return l;
}

std::array<VaryingLayout, kMaxVaryingLayouts> detail::interned_layouts;

namespace {
std::atomic<std::uint32_t> g_layout_count{0};
std::mutex g_layout_mutex;
}  // namespace

std::uint32_t intern(const VaryingLayout& layout) {
  // Readers see a layout before any record names it: the bins hand records to the
  // workers under their own synchronization.
  const std::lock_guard lock(g_layout_mutex);
  const std::uint32_t n = g_layout_count.load(std::memory_order_relaxed);
  for (std::uint32_t i = 0; i < n; ++i)
    if (detail::interned_layouts[i] == layout) return i;
  // Each layout is a combination of a few state bits: running out is a bug.
  if (n == kMaxVaryingLayouts) std::abort();
  detail::interned_layouts[n] = layout;
  g_layout_count.store(n + 1, std::memory_order_release);
  return n;
}

}  // namespace mgl
