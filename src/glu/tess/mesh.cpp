#include "mesh.hpp"

namespace mgl::glu::tess {
namespace {

// A new edge pair forming its own loop, inserted in the edge list before e_next.
HalfEdge* make_edge_pair(HalfEdge* e_next) {
  auto* pair = new EdgePair;
  HalfEdge* e = &pair->e;
  HalfEdge* e_sym = &pair->sym;
  if (e_next->sym < e_next) e_next = e_next->sym;  // the first of its pair
  HalfEdge* e_prev = e_next->sym->next;
  e_sym->next = e_prev;
  e_prev->sym->next = e;
  e->next = e_next;
  e_next->sym->next = e_sym;
  e->sym = e_sym;
  e->onext = e;
  e->lnext = e_sym;
  e_sym->sym = e;
  e_sym->onext = e_sym;
  e_sym->lnext = e;
  return e;
}

// Guibas and Stolfi's splice: exchanges a->onext and b->onext.
void splice_rings(HalfEdge* a, HalfEdge* b) {
  HalfEdge* a_onext = a->onext;
  HalfEdge* b_onext = b->onext;
  a_onext->sym->lnext = b;
  b_onext->sym->lnext = a;
  a->onext = b_onext;
  b->onext = a_onext;
}

// Makes v the origin of every edge around e_orig; inserts v before v_next.
void make_vertex(Vertex* v, HalfEdge* e_orig, Vertex* v_next) {
  Vertex* v_prev = v_next->prev;
  v->prev = v_prev;
  v_prev->next = v;
  v->next = v_next;
  v_next->prev = v;
  v->an_edge = e_orig;
  v->data = nullptr;
  HalfEdge* e = e_orig;
  do {
    e->org = v;
    e = e->onext;
  } while (e != e_orig);
}

// Makes f the left face of every edge around e_orig; inserts f before f_next and
// gives it f_next's inside flag (the common case is a face split in two).
void make_face(Face* f, HalfEdge* e_orig, Face* f_next) {
  Face* f_prev = f_next->prev;
  f->prev = f_prev;
  f_prev->next = f;
  f->next = f_next;
  f_next->prev = f;
  f->an_edge = e_orig;
  f->trail = nullptr;
  f->marked = false;
  f->inside = f_next->inside;
  HalfEdge* e = e_orig;
  do {
    e->lface = f;
    e = e->lnext;
  } while (e != e_orig);
}

void kill_edge(HalfEdge* e_del) {
  if (e_del->sym < e_del) e_del = e_del->sym;
  HalfEdge* e_next = e_del->next;
  HalfEdge* e_prev = e_del->sym->next;
  e_next->sym->next = e_prev;
  e_prev->sym->next = e_next;
  delete reinterpret_cast<EdgePair*>(e_del);
}

void kill_vertex(Vertex* v_del, Vertex* new_org) {
  HalfEdge* e_start = v_del->an_edge;
  HalfEdge* e = e_start;
  do {
    e->org = new_org;
    e = e->onext;
  } while (e != e_start);
  v_del->next->prev = v_del->prev;
  v_del->prev->next = v_del->next;
  delete v_del;
}

void kill_face(Face* f_del, Face* new_lface) {
  HalfEdge* e_start = f_del->an_edge;
  HalfEdge* e = e_start;
  do {
    e->lface = new_lface;
    e = e->lnext;
  } while (e != e_start);
  f_del->next->prev = f_del->prev;
  f_del->prev->next = f_del->next;
  delete f_del;
}

}  // namespace

Mesh::Mesh() {
  v_head.next = v_head.prev = &v_head;
  f_head.next = f_head.prev = &f_head;
  e_head.next = &e_head;
  e_head.sym = &e_head_sym;
  e_head_sym.next = &e_head_sym;
  e_head_sym.sym = &e_head;
}

Mesh::~Mesh() {
  for (Face* f = f_head.next; f != &f_head;) {
    Face* next = f->next;
    delete f;
    f = next;
  }
  for (Vertex* v = v_head.next; v != &v_head;) {
    Vertex* next = v->next;
    delete v;
    v = next;
  }
  for (HalfEdge* e = e_head.next; e != &e_head;) {
    HalfEdge* next = e->next;
    delete reinterpret_cast<EdgePair*>(e);  // the list holds the first of each pair
    e = next;
  }
}

HalfEdge* Mesh::make_edge() {
  auto* v1 = new Vertex;
  auto* v2 = new Vertex;
  auto* f = new Face;
  HalfEdge* e = make_edge_pair(&e_head);
  make_vertex(v1, e, &v_head);
  make_vertex(v2, e->sym, &v_head);
  make_face(f, e, &f_head);
  return e;
}

void Mesh::splice(HalfEdge* e_org, HalfEdge* e_dst) {
  if (e_org == e_dst) return;
  bool joining_vertices = false, joining_loops = false;
  if (e_dst->org != e_org->org) {
    joining_vertices = true;
    kill_vertex(e_dst->org, e_org->org);
  }
  if (e_dst->lface != e_org->lface) {
    joining_loops = true;
    kill_face(e_dst->lface, e_org->lface);
  }
  splice_rings(e_dst, e_org);
  if (!joining_vertices) {
    // One vertex split in two: the new one is e_dst->org.
    make_vertex(new Vertex, e_dst, e_org->org);
    e_org->org->an_edge = e_org;
  }
  if (!joining_loops) {
    make_face(new Face, e_dst, e_org->lface);
    e_org->lface->an_edge = e_org;
  }
}

void Mesh::remove_edge(HalfEdge* e_del) {
  HalfEdge* e_del_sym = e_del->sym;
  bool joining_loops = false;
  // Disconnect the origin first, leaving a consistent mesh.
  if (e_del->lface != e_del->rface()) {
    joining_loops = true;
    kill_face(e_del->lface, e_del->rface());
  }
  if (e_del->onext == e_del) {
    kill_vertex(e_del->org, nullptr);
  } else {
    e_del->rface()->an_edge = e_del->oprev();
    e_del->org->an_edge = e_del->onext;
    splice_rings(e_del, e_del->oprev());
    if (!joining_loops) make_face(new Face, e_del, e_del->lface);
  }
  // Then the destination.
  if (e_del_sym->onext == e_del_sym) {
    kill_vertex(e_del_sym->org, nullptr);
    kill_face(e_del_sym->lface, nullptr);
  } else {
    e_del->lface->an_edge = e_del_sym->oprev();
    e_del_sym->org->an_edge = e_del_sym->onext;
    splice_rings(e_del_sym, e_del_sym->oprev());
  }
  kill_edge(e_del);
}

HalfEdge* Mesh::add_edge_vertex(HalfEdge* e_org) {
  HalfEdge* e_new = make_edge_pair(e_org);
  HalfEdge* e_new_sym = e_new->sym;
  splice_rings(e_new, e_org->lnext);
  e_new->org = e_org->dst();
  make_vertex(new Vertex, e_new_sym, e_new->org);
  e_new->lface = e_new_sym->lface = e_org->lface;
  return e_new;
}

HalfEdge* Mesh::split_edge(HalfEdge* e_org) {
  HalfEdge* e_new = add_edge_vertex(e_org)->sym;
  // Disconnect e_org from its destination and connect it to e_new->org.
  splice_rings(e_org->sym, e_org->sym->oprev());
  splice_rings(e_org->sym, e_new);
  e_org->sym->org = e_new->org;
  e_new->dst()->an_edge = e_new->sym;  // may have pointed to e_org->sym
  e_new->sym->lface = e_org->rface();
  e_new->winding = e_org->winding;
  e_new->sym->winding = e_org->sym->winding;
  return e_new;
}

HalfEdge* Mesh::connect(HalfEdge* e_org, HalfEdge* e_dst) {
  HalfEdge* e_new = make_edge_pair(e_org);
  HalfEdge* e_new_sym = e_new->sym;
  bool joining_loops = false;
  if (e_dst->lface != e_org->lface) {
    joining_loops = true;
    kill_face(e_dst->lface, e_org->lface);
  }
  splice_rings(e_new, e_org->lnext);
  splice_rings(e_new_sym, e_dst);
  e_new->org = e_org->dst();
  e_new_sym->org = e_dst->org;
  e_new->lface = e_new_sym->lface = e_org->lface;
  e_org->lface->an_edge = e_new_sym;
  if (!joining_loops) make_face(new Face, e_new, e_org->lface);
  return e_new;
}

void Mesh::zap_face(Face* f_zap) {
  HalfEdge* e_start = f_zap->an_edge;
  HalfEdge* e_next = e_start->lnext;
  HalfEdge* e;
  do {
    e = e_next;
    e_next = e->lnext;
    e->lface = nullptr;
    if (e->rface() == nullptr) {
      if (e->onext == e) {
        kill_vertex(e->org, nullptr);
      } else {
        e->org->an_edge = e->onext;
        splice_rings(e, e->oprev());
      }
      HalfEdge* e_sym = e->sym;
      if (e_sym->onext == e_sym) {
        kill_vertex(e_sym->org, nullptr);
      } else {
        e_sym->org->an_edge = e_sym->onext;
        splice_rings(e_sym, e_sym->oprev());
      }
      kill_edge(e);
    }
  } while (e != e_start);
  f_zap->next->prev = f_zap->prev;
  f_zap->prev->next = f_zap->next;
  delete f_zap;
}

}  // namespace mgl::glu::tess
