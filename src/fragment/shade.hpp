// The fragment's colour before the per-fragment operations, in the specification's
// order: texture application (GL 1.5 § 3.8.13, every unit in turn), the colour sum
// (§ 3.9), fog (§ 3.10). Mesa's state tracker compiles this fixed-function state into a
// fragment shader (ff_fragment_shader.cpp) that llvmpipe runs in float: the arithmetic
// here is that shader's, operation for operation, with llvmpipe's samplers
// (texture/sample.hpp) and its exp2 polynomial.
//
// Draws with texturing or fog carry a ShadeState in their raster state; the walks call
// shade() on each covered fragment before coverage and the per-fragment operations.
#pragma once

#include "fragment/interpolants.hpp"
#include "state/texture_state.hpp"
#include "texture/sample.hpp"

#include <GL/gl.h>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <memory>

namespace mgl {
struct Context;
}

namespace mgl::fragment {

// One unit's combiner as Mesa derives it (texstate.c calculate_derived_texenv turns the
// legacy modes into combiners; GL_COMBINE states its own).
struct Combiner {
  GLenum mode_rgb = GL_MODULATE, mode_alpha = GL_MODULATE;
  std::array<GLenum, 3> source_rgb{}, source_alpha{};
  std::array<GLenum, 3> operand_rgb{}, operand_alpha{};
  int shift_rgb = 0, shift_alpha = 0;  // log2 of RGB_SCALE, ALPHA_SCALE
  bool operator==(const Combiner&) const = default;
};

struct ShadeUnit {
  bool enabled = false;  // a complete texture is enabled on the unit
  texture::SamplerView view;
  Combiner combiner;
  glm::vec4 env_color{0.0f};
  bool operator==(const ShadeUnit&) const = default;
};

struct ShadeState {
  std::uint32_t layout = 0;  // the draw's interned varying layout (state/varyings.hpp)
  int units = 0;             // units up to the last enabled one
  std::array<ShadeUnit, kMaxTextureUnits> unit{};
  bool color_sum = false;
  bool fog = false;
  GLenum fog_mode = GL_EXP;
  // gl_FogParamsOptimizedMESA (prog_statevars.c): -1/(end-start), end/(end-start),
  // density/ln 2, density/sqrt(ln 2).
  std::array<float, 4> fog_params{};
  glm::vec4 fog_color{0.0f};
  // Derived with the layout (derive_lanes), for the span walks' shading
  // (fragment/shade_lanes.inl), which would otherwise derive them for every primitive:
  // whether every enabled unit samples in lanes (a 2D RGBA8/RGBX8 image with
  // interpolated coordinates) and fog is interpolated; each unit's combiner is
  // GL_MODULATE of the texture and the previous colour; every enabled unit's is; each
  // colour's kind (0 not in the layout, 1 flat, 2 interpolated).
  bool lanes = false;
  bool all_modulate = false;
  std::array<bool, kMaxTextureUnits> modulate{};
  std::array<std::uint8_t, 7> color_kind{};
  bool operator==(const ShadeState&) const = default;
};

// Fills the derived fields above from the rest and `layout`: called once the layout is
// interned (setup::derive_setup, at validation).
void derive_lanes(ShadeState& s);

// The shading a context's state asks for, or null when neither texturing nor fog is on
// (then the walks' colour path applies the colour sum itself). `color_sum` is the § 3.9
// decision the caller made.
std::shared_ptr<ShadeState> shade_state(const Context& ctx, bool color_sum);

// The texture units whose coordinates a shading reads (bit u: unit u), for the layout.
unsigned sampled_units(const ShadeState& s);

// Whether the shading reads the fragment's colours (the primary colour through the
// units' combiners, or the secondary colour of the colour sum): the fragment shader Mesa
// generates keeps only the inputs its result depends on, and llvmpipe splits flat-shaded
// quads otherwise only when a constant-interpolated input is left (pipeline/draw.cpp).
bool reads_colors(const ShadeState& s);

// Evaluates the fragment at pixel (x, row r of llvmpipe's y-down grid, `height` rows) of
// a primitive with interpolants `in`: `values` holds its varyings (perspective-divided,
// as the walk computed them); on return values[0..3] hold its colour, unclamped.
void shade(const ShadeState& s, const Interpolants& in, int x, int r, float* values);

// The varyings of the pixel at (x, r) from the planes: interpolated varyings divided by
// the interpolated 1/w, flat ones as they are (the walks of shaded draws use this).
void interpolate(const ShadeState& s, const Interpolants& in, float fx, float fr, float* values);

}  // namespace mgl::fragment
