// Eye space (GL 1.5 § 2.10.3, § 2.11.3): a vertex's eye coordinates and its eye-space
// normal, computed once here for lighting, texture coordinate generation, the fog
// distance and the raster position, as Mesa computes them once per vertex
// (ffvertex_prog.c: get_eye_position and get_transformed_normal, shared by every stage
// of its fixed-function program) with llvmpipe's roundings:
//
// - the position by the modelview's columns in turn, ((c0 x + c1 y) + c2 z) + c3 w,
//   each MAD a multiply then an add (llvmpipe lowers ffma); rastpos.c's TRANSFORM_POINT
//   sums the same products in the same order on the CPU;
// - the normal by the rows of Mesa's inverse of the modelview (state/matrix_inverse.hpp),
//   each DP3 summed from its last product ((z + y) + x: nir_lower_alu_width's
//   reduction), then GL_NORMALIZE as n * rsq(n . n) with rsq = 1 / sqrt|x| (gallivm
//   divides), or GL_RESCALE_NORMAL by 1 / |third row of the inverse| unless the
//   modelview only rotates and translates (Mesa's _ModelViewInvScale is then 1).
#pragma once

#include "state/matrix_inverse.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cmath>

namespace mgl {
struct Context;
}

namespace mgl::tnl {

// Mesa's _NeedEyeCoords (light.c, _mesa_update_tnl_spaces): whether its fixed-function
// program lights and generates coordinates in eye space. Otherwise (lighting by
// directional, non-spot lights only under a modelview that only rotates and translates,
// no local viewer, no separate specular colour, no texgen reading eye space, no point
// attenuation) it lights in object space: the normal as given, the lights carried into
// object space by the inverse modelview. rastpos.c follows the same flag.
bool needs_eye_coordinates(const Context& ctx);

// DP3 and DP4 as NIR lowers them for llvmpipe: the products summed from the last.
inline float dot3_last_first(const glm::vec3& a, const glm::vec3& b) { return (a.z * b.z + a.y * b.y) + a.x * b.x; }
inline float dot4_last_first(const glm::vec4& a, const glm::vec4& b) {
  return ((a.w * b.w + a.z * b.z) + a.y * b.y) + a.x * b.x;
}
// llvmpipe's RSQ: a square root, then a true division.
inline float rsq(float x) { return 1.0f / std::sqrt(std::fabs(x)); }

// Mesa's _math_matrix_is_length_preserving: built of rotations and translations only.
inline bool length_preserving(unsigned flags) {
  using namespace matrix_flag;
  return (flags & kGeometry & ~(kRotation | kTranslation)) == 0;
}

// Eye coordinates of object position p under modelview m.
inline glm::vec4 eye_position(const glm::mat4& m, const glm::vec4& p) {
  return ((m[0] * p.x + m[1] * p.y) + m[2] * p.z) + m[3] * p.w;
}

// The normal's way to the space lighting and texgen work in, derived once per modelview
// and normal state.
struct NormalTransform {
  bool eye = true;          // eye space (needs_eye_coordinates), else object space
  glm::mat4 inverse{1.0f};  // Mesa's inverse of the modelview: its rows transform normals
  bool normalize = false;   // GL_NORMALIZE
  float rescale = 1.0f;     // GL_RESCALE_NORMAL's factor, 1 when it changes nothing
  bool rescaled = false;

  NormalTransform() = default;
  // `modelview` with its Mesa type flags (analysed), and the two enables. In object
  // space the normal is only normalized (Mesa's rescale factor is then 1).
  NormalTransform(bool eye_space, const glm::mat4& modelview, unsigned flags, bool normalize_enabled,
                  bool rescale_enabled)
      : eye(eye_space), inverse(gl_inverse(modelview, flags)), normalize(normalize_enabled) {
    if (normalize || !rescale_enabled || !eye || length_preserving(flags)) return;
    float f = inverse[0][2] * inverse[0][2] + inverse[1][2] * inverse[1][2] + inverse[2][2] * inverse[2][2];
    if (f < 1e-12f) f = 1.0f;
    rescale = 1.0f / std::sqrt(f);
    rescaled = true;
  }

  // The normal by the inverse's rows (in eye space), before normalizing or rescaling.
  glm::vec3 rows(const glm::vec3& n) const {
    if (!eye) return n;
    return {dot3_last_first(n, glm::vec3(inverse[0])), dot3_last_first(n, glm::vec3(inverse[1])),
            dot3_last_first(n, glm::vec3(inverse[2]))};
  }
  glm::vec3 operator()(const glm::vec3& n) const {
    const glm::vec3 e = rows(n);
    if (normalize) return e * rsq(dot3_last_first(e, e));
    if (rescaled) return e * rescale;
    return e;
  }
};

}  // namespace mgl::tnl
