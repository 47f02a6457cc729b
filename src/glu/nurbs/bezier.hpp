// NURBS to Bezier conversion, as libGLU's Quilt::toBezier (tobezier.cc) does it: each
// breakpoint's knot is inserted until its multiplicity is order - 1 (Boehm's
// insertion, right to left, with libGLU's factors and float arithmetic), and every
// segment gets its own `order` control points. The control points GL receives through
// glMap1f/glMap2f are these, so their bits must be libGLU's.
#pragma once

#include <vector>

namespace mgl::glu::nurbs {

// One parametric direction: its Bezier segments and how input points map onto them.
struct KnotDirection {
  struct Breakpoint {
    float value;
    int multi;  // multiplicity among the knots of the valid range
    int def;    // order - multi
  };
  int order = 0;
  std::vector<Breakpoint> breaks;  // segments + 1
  std::vector<float> factors;      // insertion factors, in the order insert() uses them
  int first_point = 0;             // the first input control point that matters
  int in_points = 0;               // how many input points the segments use
  int offset = 0;                  // unused leading output points (libGLU's postoffset)
  int segments() const { return static_cast<int>(breaks.size()) - 1; }
  int out_points() const { return segments() * order + offset; }
  bool valid = false;
};

// The Bernstein coefficients of `order` at u in [0, 1], built up order by order as
// libGLU's inPreEvaluate builds them (its float arithmetic, so the same bits).
inline void bernstein(int order, float u, float* c) {
  if (order == 1) {
    c[0] = 1.0f;
    return;
  }
  const float mu = 1 - u;
  c[0] = mu;
  c[1] = u;
  for (int i = 2; i < order; ++i) {
    float old = c[0] * u;
    c[0] = mu * c[0];
    int j = 1;
    for (; j < i; ++j) {
      const float t = old;
      old = c[j] * u;
      c[j] = t + mu * c[j];
    }
    c[j] = old;
  }
}

// libGLU's knot coincidence test (knotvector.h, TOLERANCE 1e-5): one-sided, knots being sorted.
inline bool identical(float x, float y) { return (x - y) < 1.0e-5; }

// Selects the segments of a knot vector (already validated as libGLU validates it).
KnotDirection select_knots(const float* knots, int count, int order);

// Converts the points of one direction in place: p[i * stride + c], i < out_points().
void insert_knots(const KnotDirection& d, float* p, int stride, int ncoords);

// A converted map: libGLU's Quilt.
struct Quilt {
  unsigned type = 0;  // GL map target
  int ncoords = 0;
  bool rational = false;
  KnotDirection dir[2];
  int dims = 1;
  std::vector<float> pts;  // u fastest: point (i, j) at (i + j * dir[0].out_points()) * ncoords
  int ustride() const { return ncoords; }
  int vstride() const { return ncoords * dir[0].out_points(); }
  // The first control point of segment (a, b).
  const float* segment(int a, int b = 0) const {
    int i = (dir[0].offset + a * dir[0].order) * ustride();
    if (dims == 2) i += (dir[1].offset + b * dir[1].order) * vstride();
    return pts.data() + i;
  }
};

// stride in floats between input points; false when the knots leave no segment.
bool make_curve_quilt(Quilt& q, const float* knots, int count, const float* ctl, int stride, int order);
bool make_surface_quilt(Quilt& q, const float* sknots, int scount, const float* tknots, int tcount,
                        const float* ctl, int sstride, int tstride, int sorder, int torder);

}  // namespace mgl::glu::nurbs
