// The capabilities of glEnable / glDisable / glIsEnabled (GL 1.5 § 6.1.3 and the state
// tables). Every GL 1.5 capability is accepted and remembered, so programs that enable
// a feature before miniGL implements it still run and query consistently; the pipeline
// reads the ones it implements from here, the single place where they live. The
// texture enables (TEXTURE_1D .. CUBE_MAP, TEXTURE_GEN_S .. Q) belong to each texture
// unit and live there (state/texture_state.hpp).
#pragma once

#include <GL/gl.h>

#include <array>
#include <optional>

namespace mgl {

// GL_CLIP_PLANE0 .. GL_CLIP_PLANE5 below (GL_MAX_CLIP_PLANES).
inline constexpr int kMaxUserClipPlanes = 6;

// clang-format off
#define MGL_CAPABILITIES(X)                                                              \
  X(GL_ALPHA_TEST, false) X(GL_AUTO_NORMAL, false) X(GL_BLEND, false)                    \
  X(GL_CLIP_PLANE0, false) X(GL_CLIP_PLANE1, false) X(GL_CLIP_PLANE2, false)             \
  X(GL_CLIP_PLANE3, false) X(GL_CLIP_PLANE4, false) X(GL_CLIP_PLANE5, false)             \
  X(GL_COLOR_LOGIC_OP, false) X(GL_COLOR_MATERIAL, false) X(GL_COLOR_SUM, false)         \
  X(GL_CULL_FACE, false) X(GL_DEPTH_TEST, false) X(GL_DITHER, true) X(GL_FOG, false)     \
  X(GL_INDEX_LOGIC_OP, false)                                                            \
  X(GL_LIGHT0, false) X(GL_LIGHT1, false) X(GL_LIGHT2, false) X(GL_LIGHT3, false)        \
  X(GL_LIGHT4, false) X(GL_LIGHT5, false) X(GL_LIGHT6, false) X(GL_LIGHT7, false)        \
  X(GL_LIGHTING, false) X(GL_LINE_SMOOTH, false) X(GL_LINE_STIPPLE, false)               \
  X(GL_MAP1_COLOR_4, false) X(GL_MAP1_INDEX, false) X(GL_MAP1_NORMAL, false)             \
  X(GL_MAP1_TEXTURE_COORD_1, false) X(GL_MAP1_TEXTURE_COORD_2, false)                    \
  X(GL_MAP1_TEXTURE_COORD_3, false) X(GL_MAP1_TEXTURE_COORD_4, false)                    \
  X(GL_MAP1_VERTEX_3, false) X(GL_MAP1_VERTEX_4, false)                                  \
  X(GL_MAP2_COLOR_4, false) X(GL_MAP2_INDEX, false) X(GL_MAP2_NORMAL, false)             \
  X(GL_MAP2_TEXTURE_COORD_1, false) X(GL_MAP2_TEXTURE_COORD_2, false)                    \
  X(GL_MAP2_TEXTURE_COORD_3, false) X(GL_MAP2_TEXTURE_COORD_4, false)                    \
  X(GL_MAP2_VERTEX_3, false) X(GL_MAP2_VERTEX_4, false)                                  \
  X(GL_MULTISAMPLE, true) X(GL_NORMALIZE, false) X(GL_POINT_SMOOTH, false)               \
  X(GL_POLYGON_OFFSET_FILL, false) X(GL_POLYGON_OFFSET_LINE, false)                      \
  X(GL_POLYGON_OFFSET_POINT, false) X(GL_POLYGON_SMOOTH, false)                          \
  X(GL_POLYGON_STIPPLE, false) X(GL_RESCALE_NORMAL, false)                               \
  X(GL_SAMPLE_ALPHA_TO_COVERAGE, false) X(GL_SAMPLE_ALPHA_TO_ONE, false)                 \
  X(GL_SAMPLE_COVERAGE, false) X(GL_SCISSOR_TEST, false) X(GL_STENCIL_TEST, false)
// clang-format on

class Capabilities {
 public:
  Capabilities() {
    std::size_t i = 0;
#define MGL_CAP_DEFAULT(name, initial) enabled_[i++] = initial;
    MGL_CAPABILITIES(MGL_CAP_DEFAULT)
#undef MGL_CAP_DEFAULT
  }

  // Index of a capability, or nothing if `cap` is not one (GL_INVALID_ENUM). A switch,
  // not a chain of comparisons: it compiles to a table or a binary search, and a constant
  // `cap` (the per-vertex GL_COLOR_MATERIAL check of glColor) folds to a constant index.
  // Folding needs the switch inlined, which GCC's size heuristics refuse for 60 cases
  // (it stayed a call, 2-5% of immediate-mode profiles): hence always_inline.
  [[gnu::always_inline]] static constexpr std::optional<std::size_t> index(GLenum cap) {
    switch (cap) {
#define MGL_CAP_CASE(name, initial) \
  case name: return kIndex_##name;
      MGL_CAPABILITIES(MGL_CAP_CASE)
#undef MGL_CAP_CASE
      default: return std::nullopt;
    }
  }

  [[gnu::always_inline]] bool operator[](GLenum cap) const {
    const auto i = index(cap);
    return i && enabled_[*i];
  }
  bool set(GLenum cap, bool on) {
    const auto i = index(cap);
    if (!i) return false;
    enabled_[*i] = on;
    return true;
  }

 private:
  enum : std::size_t {
#define MGL_CAP_ENUMERATOR(name, initial) kIndex_##name,
    MGL_CAPABILITIES(MGL_CAP_ENUMERATOR)
#undef MGL_CAP_ENUMERATOR
  };
#define MGL_CAP_COUNT(name, initial) +1
  std::array<bool, 0 MGL_CAPABILITIES(MGL_CAP_COUNT)> enabled_{};
#undef MGL_CAP_COUNT
};

}  // namespace mgl
