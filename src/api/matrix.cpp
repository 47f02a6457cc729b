// Matrix commands (GL 1.5 § 2.11.2): the current matrix stack selected by
// glMatrixMode, loads, multiplies, the standard transformations and push/pop.
// Matrices are kept in float, as Mesa keeps them, whatever type they were given in.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>

using namespace mgl;

namespace {

template <typename T>
glm::mat4 from_column_major(const T* m) {
  glm::mat4 r;
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) r[c][row] = static_cast<float>(m[c * 4 + row]);
  return r;
}

template <typename T>
glm::mat4 from_row_major(const T* m) {
  return glm::transpose(from_column_major(m));
}

// Loading the matrix already there changes nothing, its flags included (as in Mesa).
void load(const glm::mat4& m) {
  Context* ctx = api::context_changing(dirty::kTransform);
  if (!ctx) return;
  MatrixStack& stack = ctx->current_matrix_stack();
  if (std::memcmp(&stack.top(), &m, sizeof m) == 0) return;
  stack.top() = m;
  stack.top_flags() = matrix_flag::after_load(stack.top_flags());
}

// Multiplies the current matrix by m; `flag` is what m is (Mesa's MAT_FLAG_*), 0 for a
// glMultMatrix matrix, whose kind Mesa finds from the product's entries.
void multiply(const glm::mat4& m, unsigned flag = 0) {
  if (Context* ctx = api::context_changing(dirty::kTransform)) {
    MatrixStack& stack = ctx->current_matrix_stack();
    stack.top() = stack.top() * m;
    unsigned& f = stack.top_flags();
    f = flag ? matrix_flag::after(f, flag) : matrix_flag::after_mult_matrix(f);
  }
}

// The matrices of glRotate, glFrustum and glOrtho are built in float with the operation
// order of Mesa's m_matrix.c, so that vertex positions round as Mesa's do; in small
// or steep triangles a one-ulp difference in a vertex shows up in the depth buffer.

// § 2.11.2: rotation by `angle` degrees about (x, y, z), normalized. A zero axis
// leaves the matrix unchanged, as in Mesa.
void rotate(float angle, float x, float y, float z) {
  Context* ctx = api::context_changing(dirty::kTransform);
  if (!ctx) return;
  // Mesa passes the double-precision radians to sinf/cosf, so they are rounded to float first.
  const float radians = static_cast<float>(static_cast<double>(angle) * M_PI / 180.0);
  const float s = std::sin(radians), c = std::cos(radians);
  glm::mat4 m(1.0f);  // m[column][row]
  const auto M = [&m](int row, int col) -> float& { return m[col][row]; };
  bool done = false;
  if (x == 0.0f && y == 0.0f) {
    if (z == 0.0f) return;
    // Rotation about the z axis only: the entries are exactly c and s.
    M(0, 0) = c;
    M(1, 1) = c;
    if (z < 0.0f) M(0, 1) = s, M(1, 0) = -s;
    else M(0, 1) = -s, M(1, 0) = s;
    done = true;
  } else if (x == 0.0f && z == 0.0f) {
    M(0, 0) = c;
    M(2, 2) = c;
    if (y < 0.0f) M(0, 2) = -s, M(2, 0) = s;
    else M(0, 2) = s, M(2, 0) = -s;
    done = true;
  } else if (y == 0.0f && z == 0.0f) {
    M(1, 1) = c;
    M(2, 2) = c;
    if (x < 0.0f) M(1, 2) = s, M(2, 1) = -s;
    else M(1, 2) = -s, M(2, 1) = s;
    done = true;
  }
  if (!done) {
    const float mag = std::sqrt(x * x + y * y + z * z);
    if (!(mag > 1.0e-4f) || !std::isfinite(mag)) return;
    x /= mag, y /= mag, z /= mag;
    const float xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, zx = z * x;
    const float xs = x * s, ys = y * s, zs = z * s, one_c = 1.0f - c;
    M(0, 0) = (one_c * xx) + c, M(0, 1) = (one_c * xy) - zs, M(0, 2) = (one_c * zx) + ys;
    M(1, 0) = (one_c * xy) + zs, M(1, 1) = (one_c * yy) + c, M(1, 2) = (one_c * yz) - xs;
    M(2, 0) = (one_c * zx) - ys, M(2, 1) = (one_c * yz) + xs, M(2, 2) = (one_c * zz) + c;
  }
  if (angle == 0.0f) return;  // Mesa leaves the matrix (and its flags) alone
  MatrixStack& stack = ctx->current_matrix_stack();
  stack.top() = stack.top() * m;
  stack.top_flags() = matrix_flag::after(stack.top_flags(), matrix_flag::kRotation);
}

void frustum(double l, double r, double b, double t, double n, double f) {
  Context* ctx = api::context_changing(dirty::kTransform);
  if (!ctx) return;
  if (n <= 0.0 || f <= 0.0 || l == r || b == t || n == f) return record_error(*ctx, GL_INVALID_VALUE);
  const float left = static_cast<float>(l), right = static_cast<float>(r), bottom = static_cast<float>(b);
  const float top_ = static_cast<float>(t), nearval = static_cast<float>(n), farval = static_cast<float>(f);
  glm::mat4 m(0.0f);
  const auto M = [&m](int row, int col) -> float& { return m[col][row]; };
  M(0, 0) = (2.0f * nearval) / (right - left);
  M(0, 2) = (right + left) / (right - left);
  M(1, 1) = (2.0f * nearval) / (top_ - bottom);
  M(1, 2) = (top_ + bottom) / (top_ - bottom);
  M(2, 2) = -(farval + nearval) / (farval - nearval);
  M(2, 3) = -(2.0f * farval * nearval) / (farval - nearval);
  M(3, 2) = -1.0f;
  MatrixStack& stack = ctx->current_matrix_stack();
  stack.top() = stack.top() * m;
  stack.top_flags() = matrix_flag::after(stack.top_flags(), matrix_flag::kPerspective);
}

void ortho(double l, double r, double b, double t, double n, double f) {
  Context* ctx = api::context_changing(dirty::kTransform);
  if (!ctx) return;
  if (l == r || b == t || n == f) return record_error(*ctx, GL_INVALID_VALUE);
  const float left = static_cast<float>(l), right = static_cast<float>(r), bottom = static_cast<float>(b);
  const float top_ = static_cast<float>(t), nearval = static_cast<float>(n), farval = static_cast<float>(f);
  glm::mat4 m(1.0f);
  const auto M = [&m](int row, int col) -> float& { return m[col][row]; };
  M(0, 0) = 2.0f / (right - left);
  M(0, 3) = -(right + left) / (right - left);
  M(1, 1) = 2.0f / (top_ - bottom);
  M(1, 3) = -(top_ + bottom) / (top_ - bottom);
  M(2, 2) = -2.0f / (farval - nearval);
  M(2, 3) = -(farval + nearval) / (farval - nearval);
  MatrixStack& stack = ctx->current_matrix_stack();
  stack.top() = stack.top() * m;
  stack.top_flags() =
      matrix_flag::after(stack.top_flags(), matrix_flag::kGeneralScale | matrix_flag::kTranslation);
}

}  // namespace

MGLAPI void APIENTRY mglMatrixMode(GLenum mode) {
  MGL_COMPILE(mglMatrixMode, mode);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->transform.matrix_mode = mode;
}

MGLAPI void APIENTRY mglLoadIdentity(void) {
  MGL_COMPILE(mglLoadIdentity);
  Context* ctx = api::context_changing(dirty::kTransform);
  if (!ctx) return;
  MatrixStack& stack = ctx->current_matrix_stack();
  stack.top() = glm::mat4(1.0f);
  stack.top_flags() = matrix_flag::after_load_identity(stack.top_flags());
}
MGLAPI void APIENTRY mglLoadMatrixf(const GLfloat* m) {
  MGL_COMPILE(mglLoadMatrixf, lists::copy(m, 16));
  if (m) load(from_column_major(m));
}
MGLAPI void APIENTRY mglLoadMatrixd(const GLdouble* m) {
  MGL_COMPILE(mglLoadMatrixd, lists::copy(m, 16));
  if (m) load(from_column_major(m));
}
MGLAPI void APIENTRY mglMultMatrixf(const GLfloat* m) {
  MGL_COMPILE(mglMultMatrixf, lists::copy(m, 16));
  if (m) multiply(from_column_major(m));
}
MGLAPI void APIENTRY mglMultMatrixd(const GLdouble* m) {
  MGL_COMPILE(mglMultMatrixd, lists::copy(m, 16));
  if (m) multiply(from_column_major(m));
}
MGLAPI void APIENTRY mglLoadTransposeMatrixf(const GLfloat* m) {
  MGL_COMPILE(mglLoadTransposeMatrixf, lists::copy(m, 16));
  if (m) load(from_row_major(m));
}
MGLAPI void APIENTRY mglLoadTransposeMatrixd(const GLdouble* m) {
  MGL_COMPILE(mglLoadTransposeMatrixd, lists::copy(m, 16));
  if (m) load(from_row_major(m));
}
MGLAPI void APIENTRY mglMultTransposeMatrixf(const GLfloat* m) {
  MGL_COMPILE(mglMultTransposeMatrixf, lists::copy(m, 16));
  if (m) multiply(from_row_major(m));
}
MGLAPI void APIENTRY mglMultTransposeMatrixd(const GLdouble* m) {
  MGL_COMPILE(mglMultTransposeMatrixd, lists::copy(m, 16));
  if (m) multiply(from_row_major(m));
}

MGLAPI void APIENTRY mglTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  MGL_COMPILE(mglTranslatef, x, y, z);
  multiply(glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)), matrix_flag::kTranslation);
}
MGLAPI void APIENTRY mglTranslated(GLdouble x, GLdouble y, GLdouble z) {
  mglTranslatef(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
MGLAPI void APIENTRY mglScalef(GLfloat x, GLfloat y, GLfloat z) {
  MGL_COMPILE(mglScalef, x, y, z);
  const bool uniform = std::fabs(x - y) < 1e-8f && std::fabs(x - z) < 1e-8f;
  multiply(glm::scale(glm::mat4(1.0f), glm::vec3(x, y, z)),
           uniform ? matrix_flag::kUniformScale : matrix_flag::kGeneralScale);
}
MGLAPI void APIENTRY mglScaled(GLdouble x, GLdouble y, GLdouble z) {
  mglScalef(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
MGLAPI void APIENTRY mglRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  MGL_COMPILE(mglRotatef, angle, x, y, z);
  rotate(angle, x, y, z);
}
MGLAPI void APIENTRY mglRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  MGL_COMPILE(mglRotated, angle, x, y, z);
  rotate(static_cast<float>(angle), static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
MGLAPI void APIENTRY mglFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  MGL_COMPILE(mglFrustum, l, r, b, t, n, f);
  frustum(l, r, b, t, n, f);
}
MGLAPI void APIENTRY mglOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  MGL_COMPILE(mglOrtho, l, r, b, t, n, f);
  ortho(l, r, b, t, n, f);
}

MGLAPI void APIENTRY mglPushMatrix(void) {
  MGL_COMPILE(mglPushMatrix);
  Context* ctx = api::context_changing(dirty::kTransform);
  if (ctx && !ctx->current_matrix_stack().push()) record_error(*ctx, GL_STACK_OVERFLOW);
}
MGLAPI void APIENTRY mglPopMatrix(void) {
  MGL_COMPILE(mglPopMatrix);
  Context* ctx = api::context_changing(dirty::kTransform);
  if (ctx && !ctx->current_matrix_stack().pop()) record_error(*ctx, GL_STACK_UNDERFLOW);
}
