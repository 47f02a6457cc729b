// The varyings: the attributes of a vertex that the rasterizer interpolates, their slots
// in the flat float array that transform fills and clipping interpolates
// (tnl/clip_vertex.hpp), setup turns into planes (raster/primitives.hpp) and the
// fragment stages read; and a draw's varying layout, which of those slots its
// primitives carry and how each is interpolated (GL 1.5 § 2.14.7, § 3.5.1). The layout
// is built at validation (pipeline/validate.cpp); setup's records hold the active
// varyings only, in the layout's order, and the workers expand them with the same
// layout: a layout is interned once and named by a small index that a record can carry.
#pragma once

#include <array>
#include <cstdint>

namespace mgl {

// Texture units whose coordinates are varyings (GL_MAX_TEXTURE_UNITS, as Mesa's OSMesa
// reports it; state/client_arrays.hpp checks the two agree).
inline constexpr int kVaryingTextureUnits = 8;

// Varying slots. The first kVaryingCount reach the rasterizer; the back-facing colours
// of two-sided lighting follow them, carried through clipping until setup knows the
// facing and puts them in the front slots (as llvmpipe's setup does). A draw's varying
// layout (below) names the slots it carries: the colours, the coordinates
// (s, t, r, q) of each enabled texture unit, the fog coordinate when fog is on.
enum Varying : int {
  kVaryingColorR = 0,
  kVaryingColorG,
  kVaryingColorB,
  kVaryingColorA,
  kVaryingSecondaryR,  // GL 1.4 secondary colour (alpha has no use, § 3.9)
  kVaryingSecondaryG,
  kVaryingSecondaryB,
  kVaryingColorCount,  // the colour slots, which flat shading affects (§ 2.14.7)
  kVaryingTexCoord0 = kVaryingColorCount,  // unit u's s, t, r, q at kVaryingTexCoord0 + 4u
  kVaryingFogCoord = kVaryingTexCoord0 + 4 * kVaryingTextureUnits,  // eye distance or glFogCoord (§ 3.10)
  kVaryingCount,
  kVaryingBackColorR = kVaryingCount,
  kVaryingBackColorG,
  kVaryingBackColorB,
  kVaryingBackColorA,
  kVaryingBackSecondaryR,
  kVaryingBackSecondaryG,
  kVaryingBackSecondaryB,
  kClipVaryingCount
};
// The colour slots (primary and secondary) that have back counterparts, and how far
// after its front slot each back slot is.
inline constexpr int kFaceColorVaryings = kVaryingSecondaryB + 1;
inline constexpr int kBackVaryingOffset = kVaryingBackColorR - kVaryingColorR;
static_assert(kBackVaryingOffset + kFaceColorVaryings == kClipVaryingCount, "one back slot per colour slot");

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
// `uniform_colors` (bit 0 primary, bit 1 secondary) makes a colour flat under GL_SMOOTH
// too: the colours Mesa's fragment program reads as constants (VertexBatch::color_varies).
VaryingLayout varying_layout(bool flat_shading, bool color_sum, unsigned texture_units = 0, bool fog = false,
                             unsigned uniform_colors = 0);

// Interning: the index of an equal layout, added if new (few layouts ever exist, one per
// combination of the state above), and the layout of an index. Thread-safe; a layout
// never moves or changes once interned.
inline constexpr std::uint32_t kMaxVaryingLayouts = 256;
std::uint32_t intern(const VaryingLayout& layout);
namespace detail {
extern std::array<VaryingLayout, kMaxVaryingLayouts> interned_layouts;
}
// Inline: the workers look a layout up for every record they expand.
inline const VaryingLayout& interned_varying_layout(std::uint32_t index) { return detail::interned_layouts[index]; }

}  // namespace mgl
