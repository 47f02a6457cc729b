#include "geom.hpp"

#include <utility>

namespace mgl::glu::tess {

double edge_eval(const Vertex* u, const Vertex* v, const Vertex* w) {
  const double gap_l = v->s - u->s;
  const double gap_r = w->s - v->s;
  if (gap_l + gap_r > 0) {
    if (gap_l < gap_r) return (v->t - u->t) + (u->t - w->t) * (gap_l / (gap_l + gap_r));
    return (v->t - w->t) + (w->t - u->t) * (gap_r / (gap_l + gap_r));
  }
  return 0;  // a vertical edge
}

double edge_sign(const Vertex* u, const Vertex* v, const Vertex* w) {
  const double gap_l = v->s - u->s;
  const double gap_r = w->s - v->s;
  if (gap_l + gap_r > 0) return (v->t - w->t) * gap_l + (v->t - u->t) * gap_r;
  return 0;
}

double trans_eval(const Vertex* u, const Vertex* v, const Vertex* w) {
  const double gap_l = v->t - u->t;
  const double gap_r = w->t - v->t;
  if (gap_l + gap_r > 0) {
    if (gap_l < gap_r) return (v->s - u->s) + (u->s - w->s) * (gap_l / (gap_l + gap_r));
    return (v->s - w->s) + (w->s - u->s) * (gap_r / (gap_l + gap_r));
  }
  return 0;
}

double trans_sign(const Vertex* u, const Vertex* v, const Vertex* w) {
  const double gap_l = v->t - u->t;
  const double gap_r = w->t - v->t;
  if (gap_l + gap_r > 0) return (v->s - w->s) * gap_l + (v->s - u->s) * gap_r;
  return 0;
}

namespace {

// (b*x + a*y) / (a + b) with negative weights taken as 0, computed so that the
// result lies between x and y.
double interpolate(double a, double x, double b, double y) {
  a = a < 0 ? 0 : a;
  b = b < 0 ? 0 : b;
  if (a <= b) {
    if (b == 0) return (x + y) / 2;
    return x + (y - x) * (a / (a + b));
  }
  return y + (x - y) * (b / (a + b));
}

}  // namespace

void edge_intersect(const Vertex* o1, const Vertex* d1, const Vertex* o2, const Vertex* d2, Vertex* v) {
  // s from the two middle vertices in the s ordering, t likewise in the t ordering.
  if (!vert_leq(o1, d1)) std::swap(o1, d1);
  if (!vert_leq(o2, d2)) std::swap(o2, d2);
  if (!vert_leq(o1, o2)) {
    std::swap(o1, o2);
    std::swap(d1, d2);
  }
  if (!vert_leq(o2, d1)) {
    v->s = (o2->s + d1->s) / 2;  // no intersection, strictly: the best we can do
  } else if (vert_leq(d1, d2)) {
    double z1 = edge_eval(o1, o2, d1);
    double z2 = edge_eval(o2, d1, d2);
    if (z1 + z2 < 0) z1 = -z1, z2 = -z2;
    v->s = interpolate(z1, o2->s, z2, d1->s);
  } else {
    double z1 = edge_sign(o1, o2, d1);
    double z2 = -edge_sign(o1, d2, d1);
    if (z1 + z2 < 0) z1 = -z1, z2 = -z2;
    v->s = interpolate(z1, o2->s, z2, d2->s);
  }

  if (!trans_leq(o1, d1)) std::swap(o1, d1);
  if (!trans_leq(o2, d2)) std::swap(o2, d2);
  if (!trans_leq(o1, o2)) {
    std::swap(o1, o2);
    std::swap(d1, d2);
  }
  if (!trans_leq(o2, d1)) {
    v->t = (o2->t + d1->t) / 2;
  } else if (trans_leq(d1, d2)) {
    double z1 = trans_eval(o1, o2, d1);
    double z2 = trans_eval(o2, d1, d2);
    if (z1 + z2 < 0) z1 = -z1, z2 = -z2;
    v->t = interpolate(z1, o2->t, z2, d1->t);
  } else {
    double z1 = trans_sign(o1, o2, d1);
    double z2 = -trans_sign(o1, d2, d1);
    if (z1 + z2 < 0) z1 = -z1, z2 = -z2;
    v->t = interpolate(z1, o2->t, z2, d2->t);
  }
}

}  // namespace mgl::glu::tess
