// Triangulation of the monotone regions the sweep leaves (libtess's tessmono.c), and
// the boundary-only reduction.
#include "geom.hpp"
#include "tessellator.hpp"

namespace mgl::glu::tess {
namespace {

// A monotone region (edges counter-clockwise) into triangles: walk the upper and
// lower chains from the right end, forming triangles whenever the chain turns the
// right way, then fan the rest from the leftmost vertex.
void tessellate_mono_region(Mesh* mesh, Face* face) {
  HalfEdge* up = face->an_edge;
  // The half-edge whose origin is the rightmost vertex.
  while (vert_leq(up->dst(), up->org)) up = up->lprev();
  while (vert_leq(up->org, up->dst())) up = up->lnext;
  HalfEdge* lo = up->lprev();

  while (up->lnext != lo) {
    if (vert_leq(up->dst(), lo->org)) {
      // up->dst is on the left: triangles from lo->org are safe.
      while (lo->lnext != up && (edge_goes_left(lo->lnext) || edge_sign(lo->org, lo->dst(), lo->lnext->dst()) <= 0))
        lo = mesh->connect(lo->lnext, lo)->sym;
      lo = lo->lprev();
    } else {
      // lo->org is on the left: counter-clockwise triangles from up->dst.
      while (lo->lnext != up && (edge_goes_right(up->lprev()) || edge_sign(up->dst(), up->org, up->lprev()->org) >= 0))
        up = mesh->connect(up, up->lprev())->sym;
      up = up->lnext;
    }
  }
  // lo->org == up->dst is the leftmost vertex: fan from it.
  while (lo->lnext->lnext != up) lo = mesh->connect(lo->lnext, lo)->sym;
}

}  // namespace

void tessellate_interior(Mesh* mesh) {
  Face* next;
  for (Face* f = mesh->f_head.next; f != &mesh->f_head; f = next) {
    next = f->next;  // the new triangles are not visited again
    if (f->inside) tessellate_mono_region(mesh, f);
  }
}

// Boundary edges (inside on one side only) get winding +-value; the others are
// deleted (keep_only_boundary) or get 0.
void set_winding_number(Mesh* mesh, int value, bool keep_only_boundary) {
  HalfEdge* e_next;
  for (HalfEdge* e = mesh->e_head.next; e != &mesh->e_head; e = e_next) {
    e_next = e->next;
    if (e->rface()->inside != e->lface->inside) {
      e->winding = e->lface->inside ? value : -value;
    } else if (!keep_only_boundary) {
      e->winding = 0;
    } else {
      mesh->remove_edge(e);
    }
  }
}

}  // namespace mgl::glu::tess
