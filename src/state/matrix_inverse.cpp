#include "state/matrix_inverse.hpp"

#include <cmath>
#include <utility>

namespace mgl {

namespace {

using namespace matrix_flag;

enum class Kind { general, identity, no_rot_3d, perspective, two_d, no_rot_2d, three_d };

// Entry at row r, column c.
float at(const glm::mat4& m, int r, int c) { return m[c][r]; }
float& at(glm::mat4& m, int r, int c) { return m[c][r]; }

float sq(float x) { return x * x; }
float dot3(const glm::vec4& a, const glm::vec4& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
float dot2(const glm::vec4& a, const glm::vec4& b) { return a[0] * b[0] + a[1] * b[1]; }

// The type and geometry flags of m from its entries alone (analyse_from_scratch).
std::pair<Kind, unsigned> from_scratch(const glm::mat4& m) {
  auto zero = [&](int i) { return m[i / 4][i % 4] == 0.0f; };
  auto one = [&](int i) { return m[i / 4][i % 4] == 1.0f; };
  auto zeros = [&](std::initializer_list<int> is) {
    for (int i : is)
      if (!zero(i)) return false;
    return true;
  };
  unsigned flags = zeros({12, 13, 14}) ? 0u : kTranslation;
  const bool last_row_affine = zeros({3, 7, 11}) && one(15);
  const bool z_plain = zeros({2, 6, 14}) && one(10) && last_row_affine;  // z passes through
  const float eps = sq(1e-6f);
  if (one(0) && one(5) && one(10) && one(15) && zeros({1, 2, 3, 4, 6, 7, 8, 9, 11, 12, 13, 14}))
    return {Kind::identity, flags};
  if (z_plain && zeros({1, 4, 8, 9})) {
    if (!(one(0) && one(5))) flags |= kGeneralScale;
    return {Kind::no_rot_2d, flags};
  }
  if (z_plain && zeros({8, 9})) {
    const float mm = dot2(m[0], m[0]), m4m4 = dot2(m[1], m[1]), mm4 = dot2(m[0], m[1]);
    if (sq(mm - 1) > eps || sq(m4m4 - 1) > eps) flags |= kGeneralScale;
    flags |= sq(mm4) > eps ? kGeneral3D : kRotation;
    return {Kind::two_d, flags};
  }
  if (last_row_affine && zeros({1, 2, 4, 6, 8, 9})) {
    if (sq(m[0][0] - m[1][1]) < eps && sq(m[0][0] - m[2][2]) < eps) {
      if (sq(m[0][0] - 1.0f) > eps) flags |= kUniformScale;
    } else {
      flags |= kGeneralScale;
    }
    return {Kind::no_rot_3d, flags};
  }
  if (last_row_affine) {
    const float c1 = dot3(m[0], m[0]), c2 = dot3(m[1], m[1]), c3 = dot3(m[2], m[2]);
    const float d1 = dot3(m[0], m[1]);
    if (sq(c1 - c2) < eps && sq(c1 - c3) < eps) {
      if (sq(c1 - 1.0f) > eps) flags |= kUniformScale;
    } else {
      flags |= kGeneralScale;
    }
    if (sq(d1) < eps) {
      // Is the third column the cross product of the first two?
      const glm::vec4 &a = m[0], &b = m[1];
      const glm::vec4 r(a[1] * b[2] - a[2] * b[1] - m[2][0], a[2] * b[0] - a[0] * b[2] - m[2][1],
                        a[0] * b[1] - a[1] * b[0] - m[2][2], 0.0f);
      flags |= dot3(r, r) < eps ? kRotation : kGeneral3D;
    } else {
      flags |= kGeneral3D;
    }
    return {Kind::three_d, flags};
  }
  if (zeros({1, 2, 3, 4, 6, 7, 12, 13, 15}) && m[2][3] == -1.0f) return {Kind::perspective, flags | kGeneral};
  return {Kind::general, flags | kGeneral};
}

// The type of m given accurate flags (analyse_from_flags).
Kind from_flags(const glm::mat4& m, unsigned flags) {
  const auto only = [&](unsigned allowed) { return (flags & kGeometry & ~allowed) == 0; };
  const auto e = [&](int i) { return m[i / 4][i % 4]; };
  if (only(0)) return Kind::identity;
  if (only(kTranslation | kUniformScale | kGeneralScale))
    return e(10) == 1.0f && e(14) == 0.0f ? Kind::no_rot_2d : Kind::no_rot_3d;
  if (only(kRotation | kTranslation | kUniformScale | kGeneralScale | kGeneral3D))
    return e(8) == 0.0f && e(9) == 0.0f && e(2) == 0.0f && e(6) == 0.0f && e(10) == 1.0f && e(14) == 0.0f
               ? Kind::two_d
               : Kind::three_d;
  if (e(4) == 0.0f && e(12) == 0.0f && e(1) == 0.0f && e(13) == 0.0f && e(2) == 0.0f && e(6) == 0.0f &&
      e(3) == 0.0f && e(7) == 0.0f && e(11) == -1.0f && e(15) == 0.0f)
    return Kind::perspective;
  return Kind::general;
}

// The type of m, updating its flags where the entries decide them.
Kind kind_of(const glm::mat4& m, unsigned& flags) {
  if (flags & kDirtyType) {
    if (!(flags & kDirtyFlags)) return from_flags(m, flags);
    const auto [kind, geometry] = from_scratch(m);
    flags = (flags & ~kGeometry) | geometry;
    return kind;
  }
  return (flags & kIdentityType) ? Kind::identity : from_flags(m, flags);
}

// Gaussian elimination with partial pivoting on [m | I], rows swapped upwards from the
// bottom, in Mesa's order of operations; false for a singular matrix.
bool invert_general(const glm::mat4& m, glm::mat4& out) {
  float rows[4][8];
  float* r[4] = {rows[0], rows[1], rows[2], rows[3]};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      r[i][j] = at(m, i, j);
      r[i][4 + j] = i == j ? 1.0f : 0.0f;
    }
  for (int k = 0; k < 3; ++k) {
    for (int i = 3; i > k; --i)
      if (std::fabs(r[i][k]) > std::fabs(r[i - 1][k])) std::swap(r[i], r[i - 1]);
    if (r[k][k] == 0.0f) return false;
    float f[4];
    for (int i = k + 1; i < 4; ++i) f[i] = r[i][k] / r[k][k];
    for (int j = k + 1; j < 8; ++j) {
      const float s = r[k][j];
      // The last elimination subtracts every column; the others skip zero multiples
      // of the identity's columns (which keeps the sign of a zero as Mesa does).
      if (k < 2 && j >= 4 && s == 0.0f) continue;
      for (int i = k + 1; i < 4; ++i) r[i][j] -= f[i] * s;
    }
  }
  if (r[3][3] == 0.0f) return false;
  const float s3 = 1.0f / r[3][3];
  for (int j = 4; j < 8; ++j) r[3][j] *= s3;
  // Back substitution: row k from row k + 1, then row k + 1 taken out of the rows above.
  for (int k = 2; k >= 0; --k) {
    const float mk = r[k][k + 1];
    const float s = 1.0f / r[k][k];
    for (int j = 4; j < 8; ++j) r[k][j] = s * (r[k][j] - r[k + 1][j] * mk);
    for (int i = 0; i < k; ++i) {
      const float mi = r[i][k + 1];
      for (int j = 4; j < 8; ++j) r[i][j] -= r[k + 1][j] * mi;
    }
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) at(out, i, j) = r[i][4 + j];
  return true;
}

// The translation column of an affine inverse whose upper 3x3 is already in `out`.
void inverse_translation(const glm::mat4& in, glm::mat4& out) {
  for (int i = 0; i < 3; ++i)
    at(out, i, 3) = -(at(in, 0, 3) * at(out, i, 0) + at(in, 1, 3) * at(out, i, 1) + at(in, 2, 3) * at(out, i, 2));
}

// A general affine matrix: the adjugate of the upper 3x3 over its determinant, whose
// six products are summed positives first, then negatives.
bool invert_3d_general(const glm::mat4& in, glm::mat4& out) {
  auto e = [&](int r, int c) { return at(in, r, c); };
  float pos = 0.0f, neg = 0.0f;
  const float t[6] = {e(0, 0) * e(1, 1) * e(2, 2),  e(1, 0) * e(2, 1) * e(0, 2),  e(2, 0) * e(0, 1) * e(1, 2),
                      -e(2, 0) * e(1, 1) * e(0, 2), -e(1, 0) * e(0, 1) * e(2, 2), -e(0, 0) * e(2, 1) * e(1, 2)};
  for (float x : t) (x >= 0.0f ? pos : neg) += x;
  float det = pos + neg;
  if (std::fabs(det) < 1e-25f) return false;
  det = 1.0f / det;
  out = glm::mat4(1.0f);
  at(out, 0, 0) = (e(1, 1) * e(2, 2) - e(2, 1) * e(1, 2)) * det;
  at(out, 0, 1) = -(e(0, 1) * e(2, 2) - e(2, 1) * e(0, 2)) * det;
  at(out, 0, 2) = (e(0, 1) * e(1, 2) - e(1, 1) * e(0, 2)) * det;
  at(out, 1, 0) = -(e(1, 0) * e(2, 2) - e(2, 0) * e(1, 2)) * det;
  at(out, 1, 1) = (e(0, 0) * e(2, 2) - e(2, 0) * e(0, 2)) * det;
  at(out, 1, 2) = -(e(0, 0) * e(1, 2) - e(1, 0) * e(0, 2)) * det;
  at(out, 2, 0) = (e(1, 0) * e(2, 1) - e(2, 0) * e(1, 1)) * det;
  at(out, 2, 1) = -(e(0, 0) * e(2, 1) - e(2, 0) * e(0, 1)) * det;
  at(out, 2, 2) = (e(0, 0) * e(1, 1) - e(1, 0) * e(0, 1)) * det;
  inverse_translation(in, out);
  return true;
}

// An affine matrix: rotations (and uniform scales) are transposed (and scaled).
bool invert_3d(const glm::mat4& in, unsigned flags, glm::mat4& out) {
  if (flags & kGeometry & ~(kRotation | kTranslation | kUniformScale)) return invert_3d_general(in, out);
  out = glm::mat4(1.0f);
  if (flags & kUniformScale) {
    float scale = at(in, 0, 0) * at(in, 0, 0) + at(in, 0, 1) * at(in, 0, 1) + at(in, 0, 2) * at(in, 0, 2);
    if (scale == 0.0f) return false;
    scale = 1.0f / scale;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) at(out, j, i) = scale * at(in, i, j);
  } else if (flags & kRotation) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) at(out, j, i) = at(in, i, j);
  } else {  // a translation alone
    for (int i = 0; i < 3; ++i) at(out, i, 3) = -at(in, i, 3);
    return true;
  }
  if (flags & kTranslation) inverse_translation(in, out);
  return true;
}

// Scales and translations: reciprocals on the diagonal.
bool invert_no_rot(const glm::mat4& in, unsigned flags, int dims, glm::mat4& out) {
  for (int i = 0; i < dims; ++i)
    if (at(in, i, i) == 0.0f) return false;
  out = glm::mat4(1.0f);
  for (int i = 0; i < dims; ++i) at(out, i, i) = 1.0f / at(in, i, i);
  if (flags & kTranslation)
    for (int i = 0; i < dims; ++i) at(out, i, 3) = -(at(in, i, 3) * at(out, i, i));
  return true;
}

bool invert(Kind kind, const glm::mat4& m, unsigned flags, glm::mat4& out) {
  out = glm::mat4(1.0f);
  switch (kind) {
    case Kind::identity: return true;
    case Kind::general:
    case Kind::perspective: return invert_general(m, out);
    case Kind::no_rot_3d: return invert_no_rot(m, flags, 3, out);
    case Kind::no_rot_2d: return invert_no_rot(m, flags, 2, out);
    case Kind::two_d:
    case Kind::three_d: return invert_3d(m, flags, out);
  }
  return true;
}

}  // namespace

glm::mat4 gl_inverse(const glm::mat4& m, unsigned& flags) {
  const Kind kind = kind_of(m, flags);
  glm::mat4 out;
  const bool ok = invert(kind, m, flags, out);
  if (flags & kDirtyInverse) flags = ok ? flags & ~kSingular : flags | kSingular;
  flags &= ~kDirty;
  return ok ? out : glm::mat4(1.0f);
}

void analyse(const glm::mat4& m, unsigned& flags) {
  if (flags & (kDirtyType | kDirtyInverse)) gl_inverse(m, flags);
  flags &= ~kDirty;
}

}  // namespace mgl
