// The varying layout (state/varyings.hpp) and flat shading's copy (§ 2.14.7), miniGL
// alone: every varying is held by exactly one slot or is unused, flat slots only under
// GL_FLAT, the common layouts keep their unrolled prefix, and interning gives one index
// per distinct layout.
#include "state/varyings.hpp"
#include "tnl/clip_vertex.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <set>

using namespace mgl;

TEST_CASE("varying layout: slots, interpolation and the unused varyings", "[layout]") {
  for (const bool flat : {false, true}) {
    for (const bool color_sum : {false, true}) {
      INFO("flat " << flat << " color_sum " << color_sum);
      const VaryingLayout l = varying_layout(flat, color_sum);
      std::multiset<int> seen;
      for (int j = 0; j < l.flat_count; ++j) seen.insert(l.flat[j]);
      for (int j = 0; j < l.smooth_count; ++j) seen.insert(l.smooth[j]);
      for (int j = 0; j < l.unused_count; ++j) seen.insert(l.unused[j]);
      // Every colour varying is held or unused (the walks read unused colours as zero).
      CHECK(seen.size() == std::size_t(kVaryingColorCount));
      CHECK(std::set<int>(seen.begin(), seen.end()).size() == std::size_t(kVaryingColorCount));
      const int held = kVaryingColorA + 1 + (color_sum ? kVaryingSecondaryB + 1 - kVaryingSecondaryR : 0);
      CHECK(l.count() == held);
      CHECK(l.flat_count == (flat ? held : 0));
      CHECK(l.smooth_prefix == (flat ? 0 : held));
      // Without the colour sum the walks never read the secondary colour.
      for (int j = 0; j < l.unused_count; ++j) CHECK((l.unused[j] >= kVaryingSecondaryR && !color_sum));
      CHECK(interned_varying_layout(intern(l)) == l);
      CHECK(intern(l) == intern(varying_layout(flat, color_sum)));
    }
  }
  CHECK(intern(varying_layout(false, false)) != intern(varying_layout(true, false)));
}

TEST_CASE("varying layout: texture coordinates and fog are perspective-correct under GL_FLAT", "[layout]") {
  for (const unsigned units : {1u, 0x5u, 0xFFu}) {
    for (const bool fog : {false, true}) {
      INFO("units " << units << " fog " << fog);
      const VaryingLayout l = varying_layout(true, false, units, fog);
      std::set<int> smooth(l.smooth.begin(), l.smooth.begin() + l.smooth_count);
      for (int u = 0; u < kVaryingTextureUnits; ++u)
        for (int c = 0; c < 4; ++c) CHECK(smooth.count(kVaryingTexCoord0 + 4 * u + c) == ((units >> u) & 1u));
      CHECK(smooth.count(kVaryingFogCoord) == (fog ? 1u : 0u));
      CHECK(l.flat_count == kVaryingColorA + 1);
      CHECK(l.smooth_count == 4 * std::popcount(units) + (fog ? 1 : 0));
      CHECK(intern(l) != intern(varying_layout(true, false)));
    }
  }
}

TEST_CASE("varying layout: colours Mesa reads as constants are flat under GL_SMOOTH", "[layout]") {
  for (const unsigned uniform : {1u, 2u, 3u}) {
    INFO("uniform " << uniform);
    const VaryingLayout l = varying_layout(false, true, 0x1u, true, uniform);
    std::set<int> flat(l.flat.begin(), l.flat.begin() + l.flat_count);
    for (int k = kVaryingColorR; k <= kVaryingColorA; ++k) CHECK(flat.count(k) == (uniform & 1u));
    for (int k = kVaryingSecondaryR; k <= kVaryingSecondaryB; ++k) CHECK(flat.count(k) == (uniform >> 1 & 1u));
    CHECK(l.count() == 4 + 3 + 4 + 1);  // texture coordinates and fog stay perspective-correct
    CHECK(l.smooth_count == 4 + 1 + ((uniform & 1u) ? 0 : 4) + ((uniform & 2u) ? 0 : 3));
  }
  CHECK(varying_layout(true, true, 0, false, 3) == varying_layout(true, true));
}

TEST_CASE("flat shading copies the provoking vertex's colours, front and back, only", "[layout]") {
  std::array<float, kClipVaryingCount> to{}, from{};
  for (int k = 0; k < kClipVaryingCount; ++k) from[std::size_t(k)] = float(k + 1);
  copy_colors(to, from);
  for (int k = 0; k < kFaceColorVaryings; ++k) {
    CHECK(to[std::size_t(kVaryingColorR + k)] == from[std::size_t(kVaryingColorR + k)]);
    CHECK(to[std::size_t(kVaryingBackColorR + k)] == from[std::size_t(kVaryingBackColorR + k)]);
  }
}
