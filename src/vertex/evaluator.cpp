#include "vertex/evaluator.hpp"

#include <array>

namespace mgl::eval {

namespace {

// 1/i in float, as Mesa tabulates it.
const std::array<float, kMaxOrder> kInverse = [] {
  std::array<float, kMaxOrder> t{};
  for (int i = 1; i < kMaxOrder; ++i) t[static_cast<std::size_t>(i)] = 1.0f / static_cast<float>(i);
  return t;
}();

}  // namespace

// out = sum of C(n-1, i) s^(n-1-i) t^i P_i by Horner's rule in s: the coefficient is
// multiplied by (n - i) / i step by step, t^i by repeated multiplication.
void horner_curve(const float* cp, float* out, float t, int dim, int order) {
  if (order < 2) {
    for (int k = 0; k < dim; ++k) out[k] = cp[k];
    return;
  }
  float coefficient = static_cast<float>(order - 1);
  const float s = 1.0f - t;
  for (int k = 0; k < dim; ++k) out[k] = s * cp[k] + coefficient * t * cp[dim + k];
  float power = t * t;
  const float* p = cp + 2 * dim;
  for (int i = 2; i < order; ++i, power *= t, p += dim) {
    coefficient *= static_cast<float>(order - i);
    coefficient *= kInverse[static_cast<std::size_t>(i)];
    for (int k = 0; k < dim; ++k) out[k] = s * out[k] + coefficient * power * p[k];
  }
}

// The lower order is evaluated first: along u for each column when vorder > uorder (a
// curve in v remains), along v for each row otherwise (a curve in u remains).
void horner_surface(const float* cp, float* out, float u, float v, int dim, int uorder, int vorder) {
  float curve[kMaxOrder * kMaxComponents];
  const int row = vorder * dim;  // floats from one u index to the next
  if (vorder > uorder) {
    if (uorder < 2) return horner_curve(cp, out, v, dim, vorder);
    // Each column j: the curve of u through cp[i][j], i = 0 .. uorder-1, at u.
    for (int j = 0; j < vorder; ++j) {
      const float* q = cp + j * dim;
      float* c = curve + j * dim;
      float coefficient = static_cast<float>(uorder - 1);
      const float s = 1.0f - u;
      for (int k = 0; k < dim; ++k) c[k] = s * q[k] + coefficient * u * q[row + k];
      float power = u * u;
      q += 2 * row;
      for (int i = 2; i < uorder; ++i, power *= u, q += row) {
        coefficient *= static_cast<float>(uorder - i);
        coefficient *= kInverse[static_cast<std::size_t>(i)];
        for (int k = 0; k < dim; ++k) c[k] = s * c[k] + coefficient * power * q[k];
      }
    }
    return horner_curve(curve, out, v, dim, vorder);
  }
  if (vorder < 2) return horner_curve(cp, out, u, dim, uorder);
  for (int i = 0; i < uorder; ++i) horner_curve(cp + i * row, curve + i * dim, v, dim, vorder);
  horner_curve(curve, out, u, dim, uorder);
}

// Mesa's _math_de_casteljau_surf with its branches: orders below 3 (bilinear, or linear
// steps along the longer direction), equal orders, and uorder < vorder or vorder <
// uorder (bilinear steps down to the lower order, then linear ones). Mesa runs it one
// component at a time; here the components are the lanes of a vec4, each computed by
// the same operations in the same order, so every lane rounds as Mesa's loop does.
// The working array d[i][j] has vorder columns.
void de_casteljau_surface(const float* cp, float* out, float* du, float* dv, float u, float v, int dim, int uorder,
                          int vorder) {
  // A GCC vector: each operation is one SSE instruction on the four lanes.
  typedef float V __attribute__((vector_size(16)));
  V c[kMaxOrder * kMaxOrder];
  V d[kMaxOrder * kMaxOrder];
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j) {
      const float* q = cp + (i * vorder + j) * dim;
      V x = {0.0f, 0.0f, 0.0f, 0.0f};
      for (int k = 0; k < dim; ++k) x[k] = q[k];
      c[i * vorder + j] = x;
    }
  const float us = 1.0f - u, vs = 1.0f - v;
  const int lower = uorder < vorder ? uorder : vorder;
  // Mesa reads a second row or column of an order-1 map (past its points): zeros here.
  const V zero = {0.0f, 0.0f, 0.0f, 0.0f};
  auto P = [&](int i, int j) -> const V& { return i < uorder && j < vorder ? c[i * vorder + j] : zero; };
  auto D = [&](int i, int j) -> V& { return d[i * vorder + j]; };
  V o, ou, ov;

  if (lower < 3) {
    if (uorder == vorder) {  // both 2 (or both 1)
      ou = vs * (P(1, 0) - P(0, 0)) + v * (P(1, 1) - P(0, 1));
      ov = us * (P(0, 1) - P(0, 0)) + u * (P(1, 1) - P(1, 0));
      o = us * (vs * P(0, 0) + v * P(0, 1)) + u * (vs * P(1, 0) + v * P(1, 1));
    } else if (lower == uorder) {
      D(1, 0) = P(1, 0) - P(0, 0);
      D(0, 0) = us * P(0, 0) + u * P(1, 0);
      for (int j = 0; j < vorder - 1; ++j) {
        D(1, j + 1) = P(1, j + 1) - P(0, j + 1);
        D(1, j) = vs * D(1, j) + v * D(1, j + 1);
        D(0, j + 1) = us * P(0, j + 1) + u * P(1, j + 1);
        D(0, j) = vs * D(0, j) + v * D(0, j + 1);
      }
      for (int h = lower; h < vorder - 1; ++h)
        for (int j = 0; j < vorder - h; ++j) {
          D(1, j) = vs * D(1, j) + v * D(1, j + 1);
          D(0, j) = vs * D(0, j) + v * D(0, j + 1);
        }
      ov = D(0, 1) - D(0, 0);
      ou = vs * D(1, 0) + v * D(1, 1);
      o = vs * D(0, 0) + v * D(0, 1);
    } else {  // lower == vorder
      D(0, 1) = P(0, 1) - P(0, 0);
      D(0, 0) = vs * P(0, 0) + v * P(0, 1);
      for (int i = 0; i < uorder - 1; ++i) {
        D(i + 1, 1) = P(i + 1, 1) - P(i + 1, 0);
        D(i, 1) = us * D(i, 1) + u * D(i + 1, 1);
        D(i + 1, 0) = vs * P(i + 1, 0) + v * P(i + 1, 1);
        D(i, 0) = us * D(i, 0) + u * D(i + 1, 0);
      }
      for (int h = lower; h < uorder - 1; ++h)
        for (int i = 0; i < uorder - h; ++i) {
          D(i, 1) = us * D(i, 1) + u * D(i + 1, 1);
          D(i, 0) = us * D(i, 0) + u * D(i + 1, 0);
        }
      ou = D(1, 0) - D(0, 0);
      ov = us * D(0, 1) + u * D(1, 1);
      o = us * D(0, 0) + u * D(1, 0);
    }
  } else {
    // Both orders 3 or more: bilinear steps until the lower order is down to 2.
    for (int i = 0; i < uorder - 1; ++i) {
      D(i, 0) = us * P(i, 0) + u * P(i + 1, 0);
      for (int j = 0; j < vorder - 1; ++j) {
        D(i, j + 1) = us * P(i, j + 1) + u * P(i + 1, j + 1);
        D(i, j) = vs * D(i, j) + v * D(i, j + 1);
      }
    }
    for (int h = 2; h < lower - 1; ++h)
      for (int i = 0; i < uorder - h; ++i) {
        D(i, 0) = us * D(i, 0) + u * D(i + 1, 0);
        for (int j = 0; j < vorder - h; ++j) {
          D(i, j + 1) = us * D(i, j + 1) + u * D(i + 1, j + 1);
          D(i, j) = vs * D(i, j) + v * D(i, j + 1);
        }
      }
    if (uorder == vorder) {
      ou = vs * (D(1, 0) - D(0, 0)) + v * (D(1, 1) - D(0, 1));
      ov = us * (D(0, 1) - D(0, 0)) + u * (D(1, 1) - D(1, 0));
      o = us * (vs * D(0, 0) + v * D(0, 1)) + u * (vs * D(1, 0) + v * D(1, 1));
    } else if (lower == uorder) {
      D(2, 0) = D(1, 0) - D(0, 0);
      D(0, 0) = us * D(0, 0) + u * D(1, 0);
      for (int j = 0; j < vorder - 1; ++j) {
        D(2, j + 1) = D(1, j + 1) - D(0, j + 1);
        D(2, j) = vs * D(2, j) + v * D(2, j + 1);
        D(0, j + 1) = us * D(0, j + 1) + u * D(1, j + 1);
        D(0, j) = vs * D(0, j) + v * D(0, j + 1);
      }
      for (int h = lower; h < vorder - 1; ++h)
        for (int j = 0; j < vorder - h; ++j) {
          D(2, j) = vs * D(2, j) + v * D(2, j + 1);
          D(0, j) = vs * D(0, j) + v * D(0, j + 1);
        }
      ov = D(0, 1) - D(0, 0);
      ou = vs * D(2, 0) + v * D(2, 1);
      o = vs * D(0, 0) + v * D(0, 1);
    } else {  // lower == vorder
      D(0, 2) = D(0, 1) - D(0, 0);
      D(0, 0) = vs * D(0, 0) + v * D(0, 1);
      for (int i = 0; i < uorder - 1; ++i) {
        D(i + 1, 2) = D(i + 1, 1) - D(i + 1, 0);
        D(i, 2) = us * D(i, 2) + u * D(i + 1, 2);
        D(i + 1, 0) = vs * D(i + 1, 0) + v * D(i + 1, 1);
        D(i, 0) = us * D(i, 0) + u * D(i + 1, 0);
      }
      for (int h = lower; h < uorder - 1; ++h)
        for (int i = 0; i < uorder - h; ++i) {
          D(i, 2) = us * D(i, 2) + u * D(i + 1, 2);
          D(i, 0) = us * D(i, 0) + u * D(i + 1, 0);
        }
      ou = D(1, 0) - D(0, 0);
      ov = us * D(0, 2) + u * D(1, 2);
      o = us * D(0, 0) + u * D(1, 0);
    }
  }
  for (int k = 0; k < dim; ++k) {
    out[k] = o[k];
    du[k] = ou[k];
    dv[k] = ov[k];
  }
}

}  // namespace mgl::eval
