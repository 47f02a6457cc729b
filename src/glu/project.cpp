// The matrix helpers of GLU 1.3 (§ 4 of the GLU 1.3 specification): viewing and
// projection matrices multiplied onto the current matrix, and the object/window
// mappings. The arithmetic follows SGI's libGLU (Debian's libGLU 9.0.2) operation by
// operation and in its precisions (gluLookAt in float, the rest in double), so that the
// matrices a program gets from miniGL's GLU are those it gets from Debian's, bit for
// bit, given a GL that multiplies them the same way.
#include <GL/gl.h>
#include <GL/glu.h>

#include <cmath>

namespace {

constexpr double kPi = 3.14159265358979323846;

// libGLU normalizes in float, with the square root taken in double.
void normalize(float v[3]) {
  const float r = static_cast<float>(std::sqrt(static_cast<double>(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])));
  if (r == 0.0f) return;
  v[0] /= r;
  v[1] /= r;
  v[2] /= r;
}

void cross(const float a[3], const float b[3], float out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// out = matrix * in, for a column-major matrix.
void transform_point(const GLdouble m[16], const double in[4], double out[4]) {
  for (int i = 0; i < 4; ++i)
    out[i] = in[0] * m[0 * 4 + i] + in[1] * m[1 * 4 + i] + in[2] * m[2 * 4 + i] + in[3] * m[3 * 4 + i];
}

// r = a * b in libGLU's index order (row-major reading of column-major data, which
// gives model-then-projection for gluUnProject: r = proj * model as GL composes them).
void multiply(const GLdouble a[16], const GLdouble b[16], double r[16]) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r[i * 4 + j] = a[i * 4 + 0] * b[0 * 4 + j] + a[i * 4 + 1] * b[1 * 4 + j] + a[i * 4 + 2] * b[2 * 4 + j] +
                     a[i * 4 + 3] * b[3 * 4 + j];
}

// The cofactor inverse libGLU uses (MESA's __gluInvertMatrixd): every cofactor as a
// sum of six triple products in this order, then one division by the determinant.
bool invert(const double m[16], double out[16]) {
  double inv[16];
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] +
           m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] -
           m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] +
           m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] -
            m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] -
           m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] +
           m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] -
           m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] +
            m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] +
           m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] -
           m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] +
            m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] -
            m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] -
           m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] +
           m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] -
            m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] +
            m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  double det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  if (det == 0) return false;
  det = 1.0 / det;
  for (int i = 0; i < 16; ++i) out[i] = inv[i] * det;
  return true;
}

}  // namespace

extern "C" {

void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
  glOrtho(left, right, bottom, top, -1, 1);
}

void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar) {
  const double radians = fovy / 2 * kPi / 180;
  const double deltaZ = zFar - zNear;
  const double sine = std::sin(radians);
  // A degenerate frustum leaves the matrix alone, as libGLU does (GLU defines no error).
  if (deltaZ == 0 || sine == 0 || aspect == 0) return;
  const double cotangent = std::cos(radians) / sine;
  GLdouble m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  m[0] = cotangent / aspect;
  m[5] = cotangent;
  m[10] = -(zFar + zNear) / deltaZ;
  m[11] = -1;
  m[14] = -2 * zNear * zFar / deltaZ;
  m[15] = 0;
  glMultMatrixd(m);
}

void GLAPIENTRY gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX, GLdouble centerY,
                          GLdouble centerZ, GLdouble upX, GLdouble upY, GLdouble upZ) {
  float forward[3] = {static_cast<float>(centerX - eyeX), static_cast<float>(centerY - eyeY),
                      static_cast<float>(centerZ - eyeZ)};
  float up[3] = {static_cast<float>(upX), static_cast<float>(upY), static_cast<float>(upZ)};
  float side[3];
  normalize(forward);
  cross(forward, up, side);  // side = forward x up
  normalize(side);
  cross(side, forward, up);  // up = side x forward
  const GLfloat m[16] = {side[0], up[0], -forward[0], 0, side[1], up[1], -forward[1], 0,
                         side[2], up[2], -forward[2], 0, 0,       0,     0,           1};
  glMultMatrixf(m);
  glTranslated(-eyeX, -eyeY, -eyeZ);
}

void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY, GLint* viewport) {
  if (viewport == nullptr || !(delX > 0) || !(delY > 0)) return;
  glTranslatef(static_cast<GLfloat>((viewport[2] - 2 * (x - viewport[0])) / delX),
               static_cast<GLfloat>((viewport[3] - 2 * (y - viewport[1])) / delY), 0);
  glScalef(static_cast<GLfloat>(viewport[2] / delX), static_cast<GLfloat>(viewport[3] / delY), 1.0f);
}

GLint GLAPIENTRY gluProject(GLdouble objX, GLdouble objY, GLdouble objZ, const GLdouble* model, const GLdouble* proj,
                            const GLint* view, GLdouble* winX, GLdouble* winY, GLdouble* winZ) {
  if (!model || !proj || !view || !winX || !winY || !winZ) return GL_FALSE;
  double in[4] = {objX, objY, objZ, 1.0};
  double out[4];
  transform_point(model, in, out);
  transform_point(proj, out, in);
  if (in[3] == 0.0) return GL_FALSE;
  for (int i = 0; i < 3; ++i) in[i] /= in[3];
  for (int i = 0; i < 3; ++i) in[i] = in[i] * 0.5 + 0.5;  // to [0, 1]
  *winX = in[0] * view[2] + view[0];
  *winY = in[1] * view[3] + view[1];
  *winZ = in[2];
  return GL_TRUE;
}

GLint GLAPIENTRY gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ, const GLdouble* model, const GLdouble* proj,
                              const GLint* view, GLdouble* objX, GLdouble* objY, GLdouble* objZ) {
  if (!model || !proj || !view || !objX || !objY || !objZ) return GL_FALSE;
  double m[16];
  multiply(model, proj, m);
  if (!invert(m, m)) return GL_FALSE;
  double in[4] = {(winX - view[0]) / view[2], (winY - view[1]) / view[3], winZ, 1.0};
  for (int i = 0; i < 3; ++i) in[i] = in[i] * 2 - 1;  // to [-1, 1]
  double out[4];
  transform_point(m, in, out);
  if (out[3] == 0.0) return GL_FALSE;
  *objX = out[0] / out[3];
  *objY = out[1] / out[3];
  *objZ = out[2] / out[3];
  return GL_TRUE;
}

GLint GLAPIENTRY gluUnProject4(GLdouble winX, GLdouble winY, GLdouble winZ, GLdouble clipW, const GLdouble* model,
                               const GLdouble* proj, const GLint* view, GLdouble nearVal, GLdouble farVal,
                               GLdouble* objX, GLdouble* objY, GLdouble* objZ, GLdouble* objW) {
  if (!model || !proj || !view || !objX || !objY || !objZ || !objW) return GL_FALSE;
  double m[16];
  multiply(model, proj, m);
  if (!invert(m, m)) return GL_FALSE;
  double in[4] = {(winX - view[0]) / view[2], (winY - view[1]) / view[3], (winZ - nearVal) / (farVal - nearVal),
                  clipW};
  for (int i = 0; i < 3; ++i) in[i] = in[i] * 2 - 1;
  double out[4];
  transform_point(m, in, out);
  if (out[3] == 0.0) return GL_FALSE;
  *objX = out[0];
  *objY = out[1];
  *objZ = out[2];
  *objW = out[3];
  return GL_TRUE;
}

}  // extern "C"
