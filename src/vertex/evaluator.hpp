// Bezier evaluation for the evaluators (GL 1.5 § 5.1) in Mesa's float arithmetic
// (math/m_eval.c), operation for operation, so that evaluated vertices, and the
// surfaces drawn from them, round as Mesa's do: Horner's scheme with the binomial
// coefficients built up incrementally for points, and de Casteljau's construction
// (point and both partial derivatives) when GL_AUTO_NORMAL needs the derivatives.
#pragma once

#include "state/eval_state.hpp"

namespace mgl::eval {

inline constexpr int kMaxComponents = 4;

// A curve of `order` control points of `dim` floats each, at t in [0, 1].
void horner_curve(const float* cp, float* out, float t, int dim, int order);

// A surface of uorder x vorder control points (v varying fastest) at (u, v).
void horner_surface(const float* cp, float* out, float u, float v, int dim, int uorder, int vorder);

// The point and its unscaled partial derivatives along u and v.
void de_casteljau_surface(const float* cp, float* out, float* du, float* dv, float u, float v, int dim, int uorder,
                          int vorder);

}  // namespace mgl::eval
