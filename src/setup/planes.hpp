// Interpolation planes as llvmpipe sets them up (lp_setup_tri.c), and the varying
// layout's planes of every record that carries a primitive's varyings: the planes are
// computed where a record is expanded, with the same loops for every record kind.
#pragma once

#include "raster/primitives.hpp"
#include "setup/fixed_point.hpp"
#include "state/varyings.hpp"

#include <cstdint>

namespace mgl::setup {

inline fragment::Plane constant_plane(float a) { return fragment::Plane{a, 0.0f, 0.0f}; }

// The records below name their varying layout (state/varyings.hpp) in the bits of
// their flags from kLayoutShift on, and its smooth_prefix (0 if above 15) in the four
// from kPrefixShift: the workers expand the common layouts without looking them up.
constexpr int kPrefixShift = 4, kLayoutShift = 8;
inline std::uint32_t layout_flags(std::uint32_t index, const VaryingLayout& layout) {
  const std::uint32_t prefix = layout.smooth_prefix < 16 ? static_cast<std::uint32_t>(layout.smooth_prefix) : 0u;
  return index << kLayoutShift | prefix << kPrefixShift;
}
static_assert(kMaxVaryingLayouts <= (1u << (32 - kLayoutShift)), "a layout index fits the flags");

// llvmpipe's interpolation planes of a triangle (lp_setup_tri.c), in float on the
// unsnapped positions of its (rotated) vertices, in llvmpipe's operation order.
class PlaneSetup {
 public:
  PlaneSetup(float x0, float y0, float x1, float y1, float x2, float y2) {
    const float dx01 = x0 - x1, dy01 = y0 - y1;
    const float dx20 = x2 - x0, dy20 = y2 - y0;
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    dy20_ooa_ = dy20 * ooa, dy01_ooa_ = dy01 * ooa, dx20_ooa_ = dx20 * ooa, dx01_ooa_ = dx01 * ooa;
    x0c_ = x0 - 0.5f, y0c_ = y0 - 0.5f;
  }
  fragment::Plane operator()(float a0, float a1, float a2) const {
    const float da01 = a0 - a1, da20 = a2 - a0;
    fragment::Plane pl;
    pl.dadx = da01 * dy20_ooa_ - da20 * dy01_ooa_;
    pl.dady = da20 * dx01_ooa_ - da01 * dx20_ooa_;
    pl.a0 = a0 - (pl.dadx * x0c_ + pl.dady * y0c_);
    return pl;
  }

 private:
  float dy20_ooa_, dy01_ooa_, dx20_ooa_, dx01_ooa_, x0c_, y0c_;
};

// The planes of a layout's varyings, for every record that carries a triangle's
// varyings to its setup: flat(j) is the j-th flat varying's value (the provoking
// vertex's), smooth(j, i) the j-th interpolated varying's at vertex i, whose 1/w is
// oow[i] (perspective-correct planes of value/w). The varyings no slot holds get
// constant zero planes. Inline, so that each record gets its own loops (the workers
// run them per tile).
template <int N, class Smooth>
[[gnu::always_inline]] inline void prefix_planes(const PlaneSetup& plane, const float oow[3], Smooth&& smooth,
                                                 fragment::Interpolants& in) {
  for (int k = 0; k < N; ++k) in.varying[k] = plane(smooth(k, 0) * oow[0], smooth(k, 1) * oow[1], smooth(k, 2) * oow[2]);
  for (int k = N; k < kVaryingColorCount; ++k) in.varying[k] = constant_plane(0.0f);
}

// `prefix` is the layout's smooth_prefix, or 0 to take the general loops.
template <class Flat, class Smooth>
[[gnu::always_inline]] inline void layout_planes(int prefix, const VaryingLayout& layout, const PlaneSetup& plane,
                                                 const float oow[3], Flat&& flat, Smooth&& smooth,
                                                 fragment::Interpolants& in) {
  // The common layouts, unrolled: the primary colour, with the secondary or without.
  if (prefix == kVaryingColorA + 1) return prefix_planes<kVaryingColorA + 1>(plane, oow, smooth, in);
  if (prefix == kVaryingSecondaryB + 1) return prefix_planes<kVaryingSecondaryB + 1>(plane, oow, smooth, in);
  for (int j = 0; j < layout.unused_count; ++j) in.varying[layout.unused[j]] = constant_plane(0.0f);
  for (int j = 0; j < layout.flat_count; ++j) in.varying[layout.flat[j]] = constant_plane(flat(j));
  for (int j = 0; j < layout.smooth_count; ++j)
    in.varying[layout.smooth[j]] = plane(smooth(j, 0) * oow[0], smooth(j, 1) * oow[1], smooth(j, 2) * oow[2]);
}

// The edges, bounds and interpolation planes of a triangle with nonzero snapped `area`,
// as llvmpipe sets it up (a clockwise triangle is rotated first). `coord`, if given,
// holds the four-component coverage coordinate of each vertex (antialias.hpp) and
// fills prim.coverage's planes; the coverage kind is the caller's to set.
// The varyings follow `layout` (state/varyings.hpp): flat ones from v[0], the others
// perspective-correct; those no slot holds get constant zero planes.
void triangle_primitive(const WindowVertex* const v[3], const FixedCorner p[3], std::int64_t area, int height,
                        const VaryingLayout& layout, const std::array<float, 4>* coord,
                        raster::EdgePrimitive& prim);

}  // namespace mgl::setup
