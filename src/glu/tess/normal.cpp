// Projection of the contours onto the sweep plane (libtess's normal.c): the normal is
// gluTessNormal's or, if that is zero, computed from the vertices; the plane's axes
// are two coordinate axes (perpendicular to the normal's longest component), which
// is exact, and with a computed normal the orientation is chosen so that the
// contours' total signed area is not negative.
#include "tessellator.hpp"

namespace mgl::glu::tess {
namespace {

double dot(const double u[3], const double v[3]) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
double abs_of(double x) { return x < 0 ? -x : x; }

int long_axis(const double v[3]) {
  int i = 0;
  if (abs_of(v[1]) > abs_of(v[0])) i = 1;
  if (abs_of(v[2]) > abs_of(v[i])) i = 2;
  return i;
}

// The normal of the largest triangle formed by the two vertices furthest apart along
// one axis and a third.
void compute_normal(GLUtesselator* tess, double norm[3]) {
  Vertex* v_head = &tess->mesh->v_head;
  double max_val[3], min_val[3];
  Vertex *max_vert[3] = {nullptr, nullptr, nullptr}, *min_vert[3] = {nullptr, nullptr, nullptr};
  max_val[0] = max_val[1] = max_val[2] = -2 * GLU_TESS_MAX_COORD;
  min_val[0] = min_val[1] = min_val[2] = 2 * GLU_TESS_MAX_COORD;
  for (Vertex* v = v_head->next; v != v_head; v = v->next)
    for (int i = 0; i < 3; ++i) {
      const double c = v->coords[i];
      if (c < min_val[i]) min_val[i] = c, min_vert[i] = v;
      if (c > max_val[i]) max_val[i] = c, max_vert[i] = v;
    }
  int i = 0;
  if (max_val[1] - min_val[1] > max_val[0] - min_val[0]) i = 1;
  if (max_val[2] - min_val[2] > max_val[i] - min_val[i]) i = 2;
  if (min_val[i] >= max_val[i]) {
    // All vertices are the same: any normal.
    norm[0] = 0, norm[1] = 0, norm[2] = 1;
    return;
  }
  double max_len2 = 0;
  const Vertex* v1 = min_vert[i];
  const Vertex* v2 = max_vert[i];
  double d1[3] = {v1->coords[0] - v2->coords[0], v1->coords[1] - v2->coords[1], v1->coords[2] - v2->coords[2]};
  for (Vertex* v = v_head->next; v != v_head; v = v->next) {
    const double d2[3] = {v->coords[0] - v2->coords[0], v->coords[1] - v2->coords[1], v->coords[2] - v2->coords[2]};
    const double n[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
    const double len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (len2 > max_len2) {
      max_len2 = len2;
      norm[0] = n[0], norm[1] = n[1], norm[2] = n[2];
    }
  }
  if (max_len2 <= 0) {
    // All on one line: any normal perpendicular to it.
    norm[0] = norm[1] = norm[2] = 0;
    norm[long_axis(d1)] = 1;
  }
}

void check_orientation(GLUtesselator* tess) {
  double area = 0;
  Face* f_head = &tess->mesh->f_head;
  for (Face* f = f_head->next; f != f_head; f = f->next) {
    HalfEdge* e = f->an_edge;
    if (e->winding <= 0) continue;
    do {
      area += (e->org->s - e->dst()->s) * (e->org->t + e->dst()->t);
      e = e->lnext;
    } while (e != f->an_edge);
  }
  if (area < 0) {
    // Flip t.
    Vertex* v_head = &tess->mesh->v_head;
    for (Vertex* v = v_head->next; v != v_head; v = v->next) v->t = -v->t;
    for (double& c : tess->t_unit) c = -c;
  }
}

}  // namespace

void project_polygon(GLUtesselator* tess) {
  double norm[3] = {tess->normal[0], tess->normal[1], tess->normal[2]};
  bool computed = false;
  if (norm[0] == 0 && norm[1] == 0 && norm[2] == 0) {
    compute_normal(tess, norm);
    computed = true;
  }
  double* s_unit = tess->s_unit;
  double* t_unit = tess->t_unit;
  const int i = long_axis(norm);
  constexpr double kSUnitX = 1.0, kSUnitY = 0.0;
  s_unit[i] = 0;
  s_unit[(i + 1) % 3] = kSUnitX;
  s_unit[(i + 2) % 3] = kSUnitY;
  t_unit[i] = 0;
  t_unit[(i + 1) % 3] = norm[i] > 0 ? -kSUnitY : kSUnitY;
  t_unit[(i + 2) % 3] = norm[i] > 0 ? kSUnitX : -kSUnitX;
  Vertex* v_head = &tess->mesh->v_head;
  for (Vertex* v = v_head->next; v != v_head; v = v->next) {
    v->s = dot(v->coords, s_unit);
    v->t = dot(v->coords, t_unit);
  }
  if (computed) check_orientation(tess);
}

}  // namespace mgl::glu::tess
