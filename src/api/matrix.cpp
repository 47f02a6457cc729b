// Matrix commands (GL 1.5 § 2.11.2): the current matrix stack selected by
// glMatrixMode, loads, multiplies, the standard transformations and push/pop.
// Matrices are kept in float, as Mesa keeps them, whatever type they were given in.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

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

void load(const glm::mat4& m) {
  if (Context* ctx = api::context_outside_begin_end()) ctx->current_matrix_stack().top() = m;
}

void multiply(const glm::mat4& m) {
  if (Context* ctx = api::context_outside_begin_end()) {
    glm::mat4& top = ctx->current_matrix_stack().top();
    top = top * m;
  }
}

// § 2.11.2: rotation by `angle` degrees about (x, y, z), normalized; a zero axis leaves
// the matrix unchanged, as Mesa does.
void rotate(float angle, float x, float y, float z) {
  const float len = std::sqrt(x * x + y * y + z * z);
  if (!(len > 0.0f) || !std::isfinite(len)) {
    api::context_outside_begin_end();
    return;
  }
  multiply(glm::rotate(glm::mat4(1.0f), glm::radians(angle), glm::vec3(x, y, z) / len));
}

void frustum(double l, double r, double b, double t, double n, double f) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (n <= 0.0 || f <= 0.0 || l == r || b == t || n == f) return record_error(*ctx, GL_INVALID_VALUE);
  glm::dmat4 m(0.0);
  m[0][0] = 2.0 * n / (r - l);
  m[1][1] = 2.0 * n / (t - b);
  m[2][0] = (r + l) / (r - l);
  m[2][1] = (t + b) / (t - b);
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = -1.0;
  m[3][2] = -2.0 * f * n / (f - n);
  glm::mat4& top = ctx->current_matrix_stack().top();
  top = top * glm::mat4(m);
}

void ortho(double l, double r, double b, double t, double n, double f) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (l == r || b == t || n == f) return record_error(*ctx, GL_INVALID_VALUE);
  glm::dmat4 m(1.0);
  m[0][0] = 2.0 / (r - l);
  m[1][1] = 2.0 / (t - b);
  m[2][2] = -2.0 / (f - n);
  m[3][0] = -(r + l) / (r - l);
  m[3][1] = -(t + b) / (t - b);
  m[3][2] = -(f + n) / (f - n);
  glm::mat4& top = ctx->current_matrix_stack().top();
  top = top * glm::mat4(m);
}

}  // namespace

MGLAPI void APIENTRY mglMatrixMode(GLenum mode) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->transform.matrix_mode = mode;
}

MGLAPI void APIENTRY mglLoadIdentity(void) { load(glm::mat4(1.0f)); }
MGLAPI void APIENTRY mglLoadMatrixf(const GLfloat* m) {
  if (m) load(from_column_major(m));
}
MGLAPI void APIENTRY mglLoadMatrixd(const GLdouble* m) {
  if (m) load(from_column_major(m));
}
MGLAPI void APIENTRY mglMultMatrixf(const GLfloat* m) {
  if (m) multiply(from_column_major(m));
}
MGLAPI void APIENTRY mglMultMatrixd(const GLdouble* m) {
  if (m) multiply(from_column_major(m));
}
MGLAPI void APIENTRY mglLoadTransposeMatrixf(const GLfloat* m) {
  if (m) load(from_row_major(m));
}
MGLAPI void APIENTRY mglLoadTransposeMatrixd(const GLdouble* m) {
  if (m) load(from_row_major(m));
}
MGLAPI void APIENTRY mglMultTransposeMatrixf(const GLfloat* m) {
  if (m) multiply(from_row_major(m));
}
MGLAPI void APIENTRY mglMultTransposeMatrixd(const GLdouble* m) {
  if (m) multiply(from_row_major(m));
}

MGLAPI void APIENTRY mglTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  multiply(glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)));
}
MGLAPI void APIENTRY mglTranslated(GLdouble x, GLdouble y, GLdouble z) {
  mglTranslatef(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
MGLAPI void APIENTRY mglScalef(GLfloat x, GLfloat y, GLfloat z) { multiply(glm::scale(glm::mat4(1.0f), glm::vec3(x, y, z))); }
MGLAPI void APIENTRY mglScaled(GLdouble x, GLdouble y, GLdouble z) {
  mglScalef(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
MGLAPI void APIENTRY mglRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) { rotate(angle, x, y, z); }
MGLAPI void APIENTRY mglRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  rotate(static_cast<float>(angle), static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
MGLAPI void APIENTRY mglFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  frustum(l, r, b, t, n, f);
}
MGLAPI void APIENTRY mglOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  ortho(l, r, b, t, n, f);
}

MGLAPI void APIENTRY mglPushMatrix(void) {
  Context* ctx = api::context_outside_begin_end();
  if (ctx && !ctx->current_matrix_stack().push()) record_error(*ctx, GL_STACK_OVERFLOW);
}
MGLAPI void APIENTRY mglPopMatrix(void) {
  Context* ctx = api::context_outside_begin_end();
  if (ctx && !ctx->current_matrix_stack().pop()) record_error(*ctx, GL_STACK_UNDERFLOW);
}
