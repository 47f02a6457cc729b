// The inverse of a GL matrix as Mesa computes it (main/math m_matrix.c), to the last
// bit: Mesa sorts a matrix into a type and inverts each type its own way, in float.
// Plane equations (glClipPlane, and Mesa's clip-space user planes) go through these
// inverses, and a plane that differs in its last bit moves the cut a clipper makes.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace mgl {

// Mesa's inverse of m. The type is found from m's entries, as Mesa's
// analyse_from_scratch does (Mesa follows the flags of the commands that built the
// matrix where it has them; both agree on the usual rotations, translations, scales and
// projections). A singular matrix gives the identity, as in Mesa.
glm::mat4 gl_inverse(const glm::mat4& m);

// The row vector v times m (Mesa's _mesa_transform_vector, its sum order): how a plane
// equation is carried through an inverse.
inline glm::vec4 row_times(const glm::vec4& v, const glm::mat4& m) {
  glm::vec4 u;
  for (int j = 0; j < 4; ++j) u[j] = v[0] * m[j][0] + v[1] * m[j][1] + v[2] * m[j][2] + v[3] * m[j][3];
  return u;
}

}  // namespace mgl
