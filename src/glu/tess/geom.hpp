// The sweep plane's geometric predicates, in libtess's arithmetic: vertices ordered by
// s then t (VertLeq), signed distances from an edge computed so that they stay
// accurate when the vertex is near an end, and the intersection of two edges found
// by interpolating between the two middle vertices of each ordering.
#pragma once

#include "mesh.hpp"

namespace mgl::glu::tess {

inline bool vert_eq(const Vertex* u, const Vertex* v) { return u->s == v->s && u->t == v->t; }
inline bool vert_leq(const Vertex* u, const Vertex* v) { return u->s < v->s || (u->s == v->s && u->t <= v->t); }
// The same with s and t exchanged.
inline bool trans_leq(const Vertex* u, const Vertex* v) { return u->t < v->t || (u->t == v->t && u->s <= v->s); }

inline bool edge_goes_left(const HalfEdge* e) { return vert_leq(e->dst(), e->org); }
inline bool edge_goes_right(const HalfEdge* e) { return vert_leq(e->org, e->dst()); }

inline double abs_of(double x) { return x < 0 ? -x : x; }
inline double vert_l1_dist(const Vertex* u, const Vertex* v) { return abs_of(u->s - v->s) + abs_of(u->t - v->t); }

// For u <= v <= w: the signed distance of v above the edge uw, at v's s.
double edge_eval(const Vertex* u, const Vertex* v, const Vertex* w);
// A number of the sign of edge_eval, cheaper.
double edge_sign(const Vertex* u, const Vertex* v, const Vertex* w);
double trans_eval(const Vertex* u, const Vertex* v, const Vertex* w);
double trans_sign(const Vertex* u, const Vertex* v, const Vertex* w);
// Sets v's s and t to the intersection of the edges o1-d1 and o2-d2.
void edge_intersect(const Vertex* o1, const Vertex* d1, const Vertex* o2, const Vertex* d2, Vertex* v);

}  // namespace mgl::glu::tess
