// State derived at validation, before a draw's vertices go down the pipeline: what the
// stages would otherwise re-derive from the live context for every piece of a draw.
// Entry points mark the attribute groups they change (state/dirty.hpp); validate()
// recomputes the derived values of the dirty groups only, so that the pieces of a draw,
// and the draws between two state changes, share one DerivedState.
//
// The varying layout: which of ClipVertex's varying slots a draw's primitives carry to
// the rasterizer and how each is interpolated (GL 1.5 § 2.14.7, § 3.5.1). Setup's
// records hold the active varyings only, in the layout's order, and the workers expand
// them with the same layout: a layout is interned once and named by a small index that
// a record can carry.
#pragma once

#include "setup/setup.hpp"
#include "state/dirty.hpp"
#include "tnl/clip.hpp"
#include "tnl/clip_vertex.hpp"
#include "tnl/lighting.hpp"

#include <glm/mat4x4.hpp>

#include <array>
#include <cstdint>

namespace mgl {

struct Context;

enum class Interpolation : std::uint8_t {
  flat,         // the provoking vertex's value (flat shading of colours, § 2.14.7)
  perspective,  // planes of value/w, divided by the interpolated 1/w (§ 3.5.1)
};

enum class VaryingAttribute : std::uint8_t { primary_color, secondary_color, texcoord, fog_coord };

struct VaryingSlot {
  VaryingAttribute attribute;
  std::uint8_t first;  // its first varying index (tnl/clip_vertex.hpp)
  std::uint8_t count;
  Interpolation interpolation;
  bool operator==(const VaryingSlot&) const = default;
};

struct VaryingLayout {
  std::array<VaryingSlot, 3 + kVaryingTextureUnits> slot{};
  int slot_count = 0;
  // The slots flattened into varying indices, flat ones and interpolated ones apart
  // (the loops of setup and of the workers run over these), and the varyings no slot
  // holds among the colours: the walks read the colours they do not use as constant
  // zero planes; they read the other varyings only when the layout holds them.
  std::array<std::uint8_t, kVaryingCount> flat{}, smooth{}, unused{};
  int flat_count = 0, smooth_count = 0, unused_count = 0;
  // The common layouts hold only interpolated varyings, the first ones: then this is
  // their count (else 0), and setup's loops take an unrolled path for it.
  int smooth_prefix = 0;

  int count() const { return flat_count + smooth_count; }
  bool operator==(const VaryingLayout&) const = default;
};

// The layout of a draw: the primary colour always; the secondary colour when the colour
// sum adds it (§ 3.9), since the walks read it only then; colours flat under GL_FLAT;
// the texture coordinates of the units in `texture_units` (bit u: unit u samples) and
// the fog coordinate when `fog`, perspective-correct whatever the shade model.
VaryingLayout varying_layout(bool flat_shading, bool color_sum, unsigned texture_units = 0, bool fog = false);

// Interning: the index of an equal layout, added if new (few layouts ever exist, one per
// combination of the state above), and the layout of an index. Thread-safe; a layout
// never moves or changes once interned.
inline constexpr std::uint32_t kMaxVaryingLayouts = 64;
std::uint32_t intern(const VaryingLayout& layout);
namespace detail {
extern std::array<VaryingLayout, kMaxVaryingLayouts> interned_layouts;
}
// Inline: the workers look a layout up for every record they expand.
inline const VaryingLayout& interned_varying_layout(std::uint32_t index) { return detail::interned_layouts[index]; }

// What the stages read of the state, derived from it.
struct DerivedState {
  // dirty::kTransform: the combined projection x modelview matrix, in float as Mesa's
  // fixed-function program multiplies by it, and the enabled user clip planes in clip
  // coordinates (tnl/clip.hpp).
  glm::mat4 mvp{1.0f};
  tnl::ClipPlanes planes;
  // dirty::kLighting and kTransform, while lighting is on.
  tnl::LightingConstants lighting;
  // dirty::kRaster and kViewport: setup's parameters, the RasterState snapshot (with the
  // fragment key's state and the texture and fog state) and the varying layout.
  setup::SetupState setup;
};

// The derived state of the context's state as it stands: recomputes the dirty groups.
// Called before every draw (tnl::draw_batch, glBitmap, glDrawPixels); the same object
// until the context is destroyed.
DerivedState& validate(Context& ctx);

// Drops the derived state's references to texture images (marking it dirty): called
// before a texture image is modified in place, which it is only when nothing but its
// object holds it (texture/image.hpp), and when textures are deleted.
void release_images(Context& ctx);

}  // namespace mgl
