// The inverse of a GL matrix as Mesa computes it (math/m_matrix.c), to the last bit:
// Mesa sorts a matrix into a type, from the flags of the commands that built it or from
// its entries, and inverts each type its own way, in float.
// Plane equations (glClipPlane, and Mesa's clip-space user planes) go through these
// inverses, and a plane that differs in its last bit moves the cut a clipper makes.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace mgl {

// Mesa's matrix flags (m_matrix.c MAT_FLAG_*, MAT_DIRTY_*): what the commands that
// built a matrix say about it, which decides how Mesa inverts it. They are sticky:
// glLoadIdentity keeps them, so a scale after a rotation that was loaded away still
// takes Mesa's general affine inverse. kIdentityType marks glLoadIdentity's clean
// identity (Mesa's type MATRIX_IDENTITY with nothing dirty).
namespace matrix_flag {
inline constexpr unsigned kGeneral = 0x1, kRotation = 0x2, kTranslation = 0x4, kUniformScale = 0x8,
                          kGeneralScale = 0x10, kGeneral3D = 0x20, kPerspective = 0x40, kSingular = 0x80;
inline constexpr unsigned kGeometry = 0xFF;
inline constexpr unsigned kDirtyType = 0x100, kDirtyFlags = 0x200, kDirtyInverse = 0x400;
inline constexpr unsigned kDirty = kDirtyType | kDirtyFlags | kDirtyInverse;
inline constexpr unsigned kIdentityType = 0x800;
// What a command does to the flags of the matrix it changes.
inline unsigned after_load_identity(unsigned f) { return (f & kGeometry) | kIdentityType; }
inline unsigned after_load(unsigned) { return kGeneral | kDirty; }
inline unsigned after_mult_matrix(unsigned f) { return (f & kGeometry) | kGeneral | kDirty; }
inline unsigned after(unsigned f, unsigned flag) { return (f & (kGeometry | kDirty)) | flag | kDirtyType | kDirtyInverse; }
}  // namespace matrix_flag

// Brings `flags` up to date for m as Mesa's _math_matrix_analyse does where it analyses
// a matrix (at a draw, glPushMatrix, glClipPlane): from the entries when a load or
// glMultMatrix left them unknown; kSingular from the inversion.
void analyse(const glm::mat4& m, unsigned& flags);

// Mesa's inverse of m, whose flags are `flags` (analysed first); a singular matrix
// gives the identity, as in Mesa.
glm::mat4 gl_inverse(const glm::mat4& m, unsigned& flags);

// The row vector v times m (Mesa's _mesa_transform_vector, its sum order): how a plane
// equation is carried through an inverse.
inline glm::vec4 row_times(const glm::vec4& v, const glm::mat4& m) {
  glm::vec4 u;
  for (int j = 0; j < 4; ++j) u[j] = v[0] * m[j][0] + v[1] * m[j][1] + v[2] * m[j][2] + v[3] * m[j][3];
  return u;
}

}  // namespace mgl
