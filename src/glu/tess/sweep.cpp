// The sweep (libtess's sweep.c, followed step for step so that the subdivision, and
// therefore the triangles, are libGLU's). A line sweeps the projected contours from
// small to large s; the edge dictionary holds the edges crossing it, ordered from
// bottom to top, and the regions between them carry winding numbers. At each vertex
// event, edges ending there close regions (which become faces marked inside or
// outside by the winding rule), edges starting there open new ones, and neighbouring
// edges are tested for intersections, which become new vertices (combine callback).
// Every region left behind is monotone, ready for mono.cpp.
#include "geom.hpp"
#include "tessellator.hpp"

#include <climits>

namespace mgl::glu::tess {
namespace {

using Tess = GLUtesselator;

void add_winding(HalfEdge* dst, const HalfEdge* src) {
  dst->winding += src->winding;
  dst->sym->winding += src->sym->winding;
}

void sweep_event(Tess* tess, Vertex* v_event);
void walk_dirty_regions(Tess* tess, ActiveRegion* reg_up);
bool check_for_right_splice(Tess* tess, ActiveRegion* reg_up);

// --- the edge dictionary: a sorted doubly linked list ---

// The order of the dictionary: is reg1's upper edge below or at reg2's at the event?
bool edge_leq(Tess* tess, const ActiveRegion* reg1, const ActiveRegion* reg2) {
  const Vertex* event = tess->event;
  const HalfEdge* e1 = reg1->e_up;
  const HalfEdge* e2 = reg2->e_up;
  if (e1->dst() == event) {
    if (e2->dst() == event) {
      // Both meet at the event, right of the sweep line: by slope.
      if (vert_leq(e1->org, e2->org)) return edge_sign(e2->dst(), e1->org, e2->org) <= 0;
      return edge_sign(e1->dst(), e2->org, e1->org) >= 0;
    }
    return edge_sign(e2->dst(), event, e2->org) <= 0;
  }
  if (e2->dst() == event) return edge_sign(e1->dst(), event, e1->org) >= 0;
  // The general case: signed distances from e1 and e2 to the event.
  const double t1 = edge_eval(e1->dst(), event, e1->org);
  const double t2 = edge_eval(e2->dst(), event, e2->org);
  return t1 >= t2;
}

DictNode* dict_insert_before(Tess* tess, DictNode* node, ActiveRegion* key) {
  do node = node->prev;
  while (node->key != nullptr && !edge_leq(tess, node->key, key));
  auto* n = new DictNode;
  n->key = key;
  n->next = node->next;
  node->next->prev = n;
  n->prev = node;
  node->next = n;
  return n;
}

void dict_delete(DictNode* node) {
  node->next->prev = node->prev;
  node->prev->next = node->next;
  delete node;
}

DictNode* dict_search(Tess* tess, const ActiveRegion* key) {
  DictNode* node = &tess->dict_head;
  do node = node->next;
  while (node->key != nullptr && !edge_leq(tess, key, node->key));
  return node;
}

// --- regions ---

void delete_region(ActiveRegion* reg) {
  reg->e_up->active_region = nullptr;
  dict_delete(reg->node_up);
  delete reg;
}

// Replaces a temporary upper edge by a real one.
void fix_upper_edge(Tess* tess, ActiveRegion* reg, HalfEdge* new_edge) {
  tess->mesh->remove_edge(reg->e_up);
  reg->fix_upper_edge = false;
  reg->e_up = new_edge;
  new_edge->active_region = reg;
}

// The region above the uppermost edge with the same origin.
ActiveRegion* top_left_region(Tess* tess, ActiveRegion* reg) {
  const Vertex* org = reg->e_up->org;
  do reg = region_above(reg);
  while (reg->e_up->org == org);
  // A temporary edge from connect_right_vertex above it is fixed now.
  if (reg->fix_upper_edge) {
    HalfEdge* e = tess->mesh->connect(region_below(reg)->e_up->sym, reg->e_up->lnext);
    fix_upper_edge(tess, reg, e);
    reg = region_above(reg);
  }
  return reg;
}

ActiveRegion* top_right_region(ActiveRegion* reg) {
  const Vertex* dst = reg->e_up->dst();
  do reg = region_above(reg);
  while (reg->e_up->dst() == dst);
  return reg;
}

ActiveRegion* add_region_below(Tess* tess, ActiveRegion* reg_above, HalfEdge* e_new_up) {
  auto* reg = new ActiveRegion;
  reg->e_up = e_new_up;
  reg->node_up = dict_insert_before(tess, reg_above->node_up, reg);
  reg->fix_upper_edge = false;
  reg->sentinel = false;
  reg->dirty = false;
  e_new_up->active_region = reg;
  return reg;
}

bool is_winding_inside(const Tess* tess, int n) {
  switch (tess->winding_rule) {
    case GLU_TESS_WINDING_ODD: return (n & 1) != 0;
    case GLU_TESS_WINDING_NONZERO: return n != 0;
    case GLU_TESS_WINDING_POSITIVE: return n > 0;
    case GLU_TESS_WINDING_NEGATIVE: return n < 0;
    case GLU_TESS_WINDING_ABS_GEQ_TWO: return n >= 2 || n <= -2;
    default: return false;
  }
}

void compute_winding(Tess* tess, ActiveRegion* reg) {
  reg->winding_number = region_above(reg)->winding_number + reg->e_up->winding;
  reg->inside = is_winding_inside(tess, reg->winding_number);
}

// The region is closed: its face gets the region's inside flag.
void finish_region(ActiveRegion* reg) {
  HalfEdge* e = reg->e_up;
  Face* f = e->lface;
  f->inside = reg->inside;
  f->an_edge = e;  // helps mono.cpp find the rightmost vertex
  delete_region(reg);
}

// Finishes the regions from reg_first up to (not including) reg_last (null: as far as
// the edges share reg_first's origin), relinking the mesh to the dictionary's order.
// Returns the lowest left-going edge.
HalfEdge* finish_left_regions(Tess* tess, ActiveRegion* reg_first, ActiveRegion* reg_last) {
  ActiveRegion* reg_prev = reg_first;
  HalfEdge* e_prev = reg_first->e_up;
  while (reg_prev != reg_last) {
    reg_prev->fix_upper_edge = false;
    ActiveRegion* reg = region_below(reg_prev);
    HalfEdge* e = reg->e_up;
    if (e->org != e_prev->org) {
      if (!reg->fix_upper_edge) {
        finish_region(reg_prev);
        break;
      }
      e = tess->mesh->connect(e_prev->lprev(), e->sym);
      fix_upper_edge(tess, reg, e);
    }
    if (e_prev->onext != e) {
      tess->mesh->splice(e->oprev(), e);
      tess->mesh->splice(e_prev, e);
    }
    finish_region(reg_prev);  // may change reg->e_up
    e_prev = reg->e_up;
    reg_prev = reg;
  }
  return e_prev;
}

// Adds the right-going edges e_first .. e_last (exclusive, around their origin) below
// reg_up, computes the new regions' winding numbers and relinks the mesh.
void add_right_edges(Tess* tess, ActiveRegion* reg_up, HalfEdge* e_first, HalfEdge* e_last, HalfEdge* e_top_left,
                     bool clean_up) {
  HalfEdge* e = e_first;
  do {
    add_region_below(tess, reg_up, e->sym);
    e = e->onext;
  } while (e != e_last);

  if (e_top_left == nullptr) e_top_left = region_below(reg_up)->e_up->rprev();
  ActiveRegion* reg_prev = reg_up;
  HalfEdge* e_prev = e_top_left;
  bool first_time = true;
  ActiveRegion* reg;
  for (;;) {
    reg = region_below(reg_prev);
    e = reg->e_up->sym;
    if (e->org != e_prev->org) break;
    if (e->onext != e_prev) {
      tess->mesh->splice(e->oprev(), e);
      tess->mesh->splice(e_prev->oprev(), e);
    }
    reg->winding_number = reg_prev->winding_number - e->winding;
    reg->inside = is_winding_inside(tess, reg->winding_number);
    // Two outgoing edges of the same slope are merged before any intersection test.
    reg_prev->dirty = true;
    if (!first_time && check_for_right_splice(tess, reg_prev)) {
      add_winding(e, e_prev);
      delete_region(reg_prev);
      tess->mesh->remove_edge(e_prev);
    }
    first_time = false;
    reg_prev = reg;
    e_prev = e;
  }
  reg_prev->dirty = true;
  if (clean_up) walk_dirty_regions(tess, reg_prev);
}

void call_combine(Tess* tess, Vertex* isect, void* data[4], GLfloat weights[4], bool needed) {
  GLdouble coords[3] = {isect->coords[0], isect->coords[1], isect->coords[2]};  // the callback may change them
  isect->data = nullptr;
  tess->call_combine(coords, data, weights, &isect->data);
  if (isect->data == nullptr) {
    if (!needed) {
      isect->data = data[0];
    } else if (!tess->fatal_error) {
      tess->call_error(GLU_TESS_NEED_COMBINE_CALLBACK);
      tess->fatal_error = true;
    }
  }
}

// Merges e2->org into e1->org (at the same position).
void splice_merge_vertices(Tess* tess, HalfEdge* e1, HalfEdge* e2) {
  void* data[4] = {e1->org->data, e2->org->data, nullptr, nullptr};
  GLfloat weights[4] = {0.5f, 0.5f, 0.0f, 0.0f};
  call_combine(tess, e1->org, data, weights, false);
  tess->mesh->splice(e1, e2);
}

// The weights of org and dst at isect by L1 distance, and their contribution to its
// coordinates.
void vertex_weights(Vertex* isect, const Vertex* org, const Vertex* dst, GLfloat* weights) {
  const double t1 = vert_l1_dist(org, isect);
  const double t2 = vert_l1_dist(dst, isect);
  weights[0] = static_cast<GLfloat>(0.5 * t2 / (t1 + t2));
  weights[1] = static_cast<GLfloat>(0.5 * t1 / (t1 + t2));
  for (int i = 0; i < 3; ++i) isect->coords[i] += weights[0] * org->coords[i] + weights[1] * dst->coords[i];
}

void get_intersect_data(Tess* tess, Vertex* isect, Vertex* org_up, Vertex* dst_up, Vertex* org_lo, Vertex* dst_lo) {
  void* data[4] = {org_up->data, dst_up->data, org_lo->data, dst_lo->data};
  GLfloat weights[4];
  isect->coords[0] = isect->coords[1] = isect->coords[2] = 0;
  vertex_weights(isect, org_up, dst_up, &weights[0]);
  vertex_weights(isect, org_lo, dst_lo, &weights[2]);
  call_combine(tess, isect, data, weights, true);
}

// Checks the order of the two regions' upper edges at their right (origin) ends and
// splices when one origin lies on the other edge. True if the mesh changed.
bool check_for_right_splice(Tess* tess, ActiveRegion* reg_up) {
  ActiveRegion* reg_lo = region_below(reg_up);
  HalfEdge* e_up = reg_up->e_up;
  HalfEdge* e_lo = reg_lo->e_up;
  if (vert_leq(e_up->org, e_lo->org)) {
    if (edge_sign(e_lo->dst(), e_up->org, e_lo->org) > 0) return false;
    // e_up->org appears to be below e_lo.
    if (!vert_eq(e_up->org, e_lo->org)) {
      tess->mesh->split_edge(e_lo->sym);
      tess->mesh->splice(e_up, e_lo->oprev());
      reg_up->dirty = reg_lo->dirty = true;
    } else if (e_up->org != e_lo->org) {
      tess->pq->remove(e_up->org->pq_handle);
      splice_merge_vertices(tess, e_lo->oprev(), e_up);
    }
  } else {
    if (edge_sign(e_up->dst(), e_lo->org, e_up->org) < 0) return false;
    // e_lo->org appears to be above e_up.
    region_above(reg_up)->dirty = reg_up->dirty = true;
    tess->mesh->split_edge(e_up->sym);
    tess->mesh->splice(e_lo->oprev(), e_up);
  }
  return true;
}

// The same at the left (destination) ends.
bool check_for_left_splice(Tess* tess, ActiveRegion* reg_up) {
  ActiveRegion* reg_lo = region_below(reg_up);
  HalfEdge* e_up = reg_up->e_up;
  HalfEdge* e_lo = reg_lo->e_up;
  if (vert_leq(e_up->dst(), e_lo->dst())) {
    if (edge_sign(e_up->dst(), e_lo->dst(), e_up->org) < 0) return false;
    // e_lo->dst is above e_up.
    region_above(reg_up)->dirty = reg_up->dirty = true;
    HalfEdge* e = tess->mesh->split_edge(e_up);
    tess->mesh->splice(e_lo->sym, e);
    e->lface->inside = reg_up->inside;
  } else {
    if (edge_sign(e_lo->dst(), e_up->dst(), e_lo->org) > 0) return false;
    // e_up->dst is below e_lo.
    reg_up->dirty = reg_lo->dirty = true;
    HalfEdge* e = tess->mesh->split_edge(e_lo);
    tess->mesh->splice(e_up->lnext, e_lo->sym);
    e->rface()->inside = reg_up->inside;
  }
  return true;
}

// Tests the upper edges of reg_up and the region below for an intersection right of
// the sweep line and, if there is one, splits both there. True if it had to call
// walk_dirty_regions itself.
bool check_for_intersect(Tess* tess, ActiveRegion* reg_up) {
  ActiveRegion* reg_lo = region_below(reg_up);
  HalfEdge* e_up = reg_up->e_up;
  HalfEdge* e_lo = reg_lo->e_up;
  Vertex* org_up = e_up->org;
  Vertex* org_lo = e_lo->org;
  Vertex* dst_up = e_up->dst();
  Vertex* dst_lo = e_lo->dst();

  if (org_up == org_lo) return false;  // the right ends are the same
  const double t_min_up = org_up->t <= dst_up->t ? org_up->t : dst_up->t;
  const double t_max_lo = org_lo->t >= dst_lo->t ? org_lo->t : dst_lo->t;
  if (t_min_up > t_max_lo) return false;  // the t ranges do not overlap
  if (vert_leq(org_up, org_lo)) {
    if (edge_sign(dst_lo, org_up, org_lo) > 0) return false;
  } else {
    if (edge_sign(dst_up, org_lo, org_up) < 0) return false;
  }

  // The edges intersect, at least marginally.
  Vertex isect;
  edge_intersect(dst_up, org_up, dst_lo, org_lo, &isect);
  if (vert_leq(&isect, tess->event)) {
    // Slightly left of the sweep line through rounding: use the event itself.
    isect.s = tess->event->s;
    isect.t = tess->event->t;
  }
  // Right of the rightmost origin (rare): clamp, or degenerate inputs get slow.
  Vertex* org_min = vert_leq(org_up, org_lo) ? org_up : org_lo;
  if (vert_leq(org_min, &isect)) {
    isect.s = org_min->s;
    isect.t = org_min->t;
  }

  if (vert_eq(&isect, org_up) || vert_eq(&isect, org_lo)) {
    // At one of the right ends.
    check_for_right_splice(tess, reg_up);
    return false;
  }

  if ((!vert_eq(dst_up, tess->event) && edge_sign(dst_up, tess->event, &isect) >= 0) ||
      (!vert_eq(dst_lo, tess->event) && edge_sign(dst_lo, tess->event, &isect) <= 0)) {
    // The new upper or lower edge would pass on the wrong side of the event, or
    // through it (rounding in the intersection).
    if (dst_lo == tess->event) {
      // Splice dst_lo into e_up and process the new regions.
      tess->mesh->split_edge(e_up->sym);
      tess->mesh->splice(e_lo->sym, e_up);
      reg_up = top_left_region(tess, reg_up);
      e_up = region_below(reg_up)->e_up;
      finish_left_regions(tess, region_below(reg_up), reg_lo);
      add_right_edges(tess, reg_up, e_up->oprev(), e_up, e_up, true);
      return true;
    }
    if (dst_up == tess->event) {
      // Splice dst_up into e_lo and process the new regions.
      tess->mesh->split_edge(e_lo->sym);
      tess->mesh->splice(e_up->lnext, e_lo->oprev());
      reg_lo = reg_up;
      reg_up = top_right_region(reg_up);
      HalfEdge* e = region_below(reg_up)->e_up->rprev();
      reg_lo->e_up = e_lo->oprev();
      e_lo = finish_left_regions(tess, reg_lo, nullptr);
      add_right_edges(tess, reg_up, e_lo->onext, e_up->rprev(), e, true);
      return true;
    }
    // Called from connect_right_vertex: split an edge that passes on the wrong side
    // of the event and let connect_right_vertex splice it.
    if (edge_sign(dst_up, tess->event, &isect) >= 0) {
      region_above(reg_up)->dirty = reg_up->dirty = true;
      tess->mesh->split_edge(e_up->sym);
      e_up->org->s = tess->event->s;
      e_up->org->t = tess->event->t;
    }
    if (edge_sign(dst_lo, tess->event, &isect) <= 0) {
      reg_up->dirty = reg_lo->dirty = true;
      tess->mesh->split_edge(e_lo->sym);
      e_lo->org->s = tess->event->s;
      e_lo->org->t = tess->event->t;
    }
    return false;
  }

  // The general case: split both edges and splice them at a new vertex.
  tess->mesh->split_edge(e_up->sym);
  tess->mesh->split_edge(e_lo->sym);
  tess->mesh->splice(e_lo->oprev(), e_up);
  e_up->org->s = isect.s;
  e_up->org->t = isect.t;
  e_up->org->pq_handle = tess->pq->insert(e_up->org);
  get_intersect_data(tess, e_up->org, org_up, dst_up, org_lo, dst_lo);
  region_above(reg_up)->dirty = reg_up->dirty = reg_lo->dirty = true;
  return false;
}

// Restores the dictionary's invariants for every dirty region, from the bottom up.
void walk_dirty_regions(Tess* tess, ActiveRegion* reg_up) {
  ActiveRegion* reg_lo = region_below(reg_up);
  for (;;) {
    while (reg_lo->dirty) {
      reg_up = reg_lo;
      reg_lo = region_below(reg_lo);
    }
    if (!reg_up->dirty) {
      reg_lo = reg_up;
      reg_up = region_above(reg_up);
      if (reg_up == nullptr || !reg_up->dirty) return;
    }
    reg_up->dirty = false;
    HalfEdge* e_up = reg_up->e_up;
    HalfEdge* e_lo = reg_lo->e_up;

    if (e_up->dst() != e_lo->dst()) {
      if (check_for_left_splice(tess, reg_up)) {
        // A temporary edge is no longer needed.
        if (reg_lo->fix_upper_edge) {
          delete_region(reg_lo);
          tess->mesh->remove_edge(e_lo);
          reg_lo = region_below(reg_up);
          e_lo = reg_lo->e_up;
        } else if (reg_up->fix_upper_edge) {
          delete_region(reg_up);
          tess->mesh->remove_edge(e_up);
          reg_up = region_above(reg_lo);
          e_up = reg_up->e_up;
        }
      }
    }
    if (e_up->org != e_lo->org) {
      if (e_up->dst() != e_lo->dst() && !reg_up->fix_upper_edge && !reg_lo->fix_upper_edge &&
          (e_up->dst() == tess->event || e_lo->dst() == tess->event)) {
        if (check_for_intersect(tess, reg_up)) return;  // it walked the regions itself
      } else {
        check_for_right_splice(tess, reg_up);
      }
    }
    if (e_up->org == e_lo->org && e_up->dst() == e_lo->dst()) {
      // A degenerate loop of two edges.
      add_winding(e_lo, e_up);
      delete_region(reg_up);
      tess->mesh->remove_edge(e_up);
      reg_up = region_above(reg_lo);
    }
  }
}

// The event has no right-going edges: connect it to a vertex to its right with a
// temporary edge, so that the region above and below stays monotone.
void connect_right_vertex(Tess* tess, ActiveRegion* reg_up, HalfEdge* e_bottom_left) {
  HalfEdge* e_top_left = e_bottom_left->onext;
  ActiveRegion* reg_lo = region_below(reg_up);
  HalfEdge* e_up = reg_up->e_up;
  HalfEdge* e_lo = reg_lo->e_up;
  bool degenerate = false;

  if (e_up->dst() != e_lo->dst()) check_for_intersect(tess, reg_up);

  // The upper or lower edge may now pass through the event.
  if (vert_eq(e_up->org, tess->event)) {
    tess->mesh->splice(e_top_left->oprev(), e_up);
    reg_up = top_left_region(tess, reg_up);
    e_top_left = region_below(reg_up)->e_up;
    finish_left_regions(tess, region_below(reg_up), reg_lo);
    degenerate = true;
  }
  if (vert_eq(e_lo->org, tess->event)) {
    tess->mesh->splice(e_bottom_left, e_lo->oprev());
    e_bottom_left = finish_left_regions(tess, reg_lo, nullptr);
    degenerate = true;
  }
  if (degenerate) {
    add_right_edges(tess, reg_up, e_bottom_left->onext, e_top_left, e_top_left, true);
    return;
  }

  // Connect to the nearer of e_lo->org and e_up->org.
  HalfEdge* e_new = vert_leq(e_lo->org, e_up->org) ? e_lo->oprev() : e_up;
  e_new = tess->mesh->connect(e_bottom_left->lprev(), e_new);
  // No clean-up yet, or e_new might go before it is marked temporary.
  add_right_edges(tess, reg_up, e_new, e_new->onext, e_new->onext, false);
  e_new->sym->active_region->fix_upper_edge = true;
  walk_dirty_regions(tess, reg_up);
}

// The event lies on an edge of the dictionary (the tolerance is zero, so only this
// case of libtess's three can occur): split the edge there and process again.
void connect_left_degenerate(Tess* tess, ActiveRegion* reg_up, Vertex* v_event) {
  HalfEdge* e = reg_up->e_up;
  if (vert_eq(e->org, v_event)) {
    // Unreachable with zero tolerance (coincident vertices are merged first).
    splice_merge_vertices(tess, e, v_event->an_edge);
    return;
  }
  if (!vert_eq(e->dst(), v_event)) {
    tess->mesh->split_edge(e->sym);
    if (reg_up->fix_upper_edge) {
      // A temporary edge: delete the unused part.
      tess->mesh->remove_edge(e->onext);
      reg_up->fix_upper_edge = false;
    }
    tess->mesh->splice(v_event->an_edge, e);
    sweep_event(tess, v_event);
    return;
  }
  // Unreachable with zero tolerance: v_event coincides with e->dst, processed already.
  reg_up = top_right_region(reg_up);
  ActiveRegion* reg = region_below(reg_up);
  HalfEdge* e_top_right = reg->e_up->sym;
  HalfEdge* e_top_left = e_top_right->onext;
  HalfEdge* e_last = e_top_left;
  if (reg->fix_upper_edge) {
    delete_region(reg);
    tess->mesh->remove_edge(e_top_right);
    e_top_right = e_top_left->oprev();
  }
  tess->mesh->splice(v_event->an_edge, e_top_right);
  if (!edge_goes_left(e_top_left)) e_top_left = nullptr;
  add_right_edges(tess, reg_up, e_top_right->onext, e_last, e_top_left, true);
}

// An event with only right-going edges, touching no processed edge.
void connect_left_vertex(Tess* tess, Vertex* v_event) {
  ActiveRegion tmp;
  tmp.e_up = v_event->an_edge->sym;
  ActiveRegion* reg_up = dict_search(tess, &tmp)->key;
  ActiveRegion* reg_lo = region_below(reg_up);
  HalfEdge* e_up = reg_up->e_up;
  HalfEdge* e_lo = reg_lo->e_up;

  if (edge_sign(e_up->dst(), v_event, e_up->org) == 0) {
    connect_left_degenerate(tess, reg_up, v_event);
    return;
  }

  // Connect the event to the rightmost processed vertex of either chain.
  ActiveRegion* reg = vert_leq(e_lo->dst(), e_up->dst()) ? reg_up : reg_lo;
  if (reg_up->inside || reg->fix_upper_edge) {
    HalfEdge* e_new;
    if (reg == reg_up) {
      e_new = tess->mesh->connect(v_event->an_edge->sym, e_up->lnext);
    } else {
      e_new = tess->mesh->connect(e_lo->dnext(), v_event->an_edge)->sym;
    }
    if (reg->fix_upper_edge) {
      fix_upper_edge(tess, reg, e_new);
    } else {
      compute_winding(tess, add_region_below(tess, reg_up, e_new));
    }
    sweep_event(tess, v_event);
  } else {
    // Outside the polygon: no need to connect the vertex to the rest.
    add_right_edges(tess, reg_up, v_event->an_edge, v_event->an_edge, nullptr, true);
  }
}

void sweep_event(Tess* tess, Vertex* v_event) {
  tess->event = v_event;
  // Is the event the right end of an edge in the dictionary already?
  HalfEdge* e = v_event->an_edge;
  while (e->active_region == nullptr) {
    e = e->onext;
    if (e == v_event->an_edge) {
      connect_left_vertex(tess, v_event);  // all edges go right
      return;
    }
  }
  // Finish the regions the event closes (its left-going edges) ...
  ActiveRegion* reg_up = top_left_region(tess, e->active_region);
  ActiveRegion* reg = region_below(reg_up);
  HalfEdge* e_top_left = reg->e_up;
  HalfEdge* e_bottom_left = finish_left_regions(tess, reg, nullptr);
  // ... then add its right-going edges.
  if (e_bottom_left->onext == e_top_left) {
    connect_right_vertex(tess, reg_up, e_bottom_left);
  } else {
    add_right_edges(tess, reg_up, e_bottom_left->onext, e_top_left, e_top_left, true);
  }
}

// Beyond any coordinate gluTessVertex lets through.
constexpr double kSentinel = 4 * GLU_TESS_MAX_COORD;

void add_sentinel(Tess* tess, double t) {
  auto* reg = new ActiveRegion;
  HalfEdge* e = tess->mesh->make_edge();
  e->org->s = kSentinel;
  e->org->t = t;
  e->dst()->s = -kSentinel;
  e->dst()->t = t;
  tess->event = e->dst();
  reg->e_up = e;
  reg->winding_number = 0;
  reg->inside = false;
  reg->fix_upper_edge = false;
  reg->sentinel = true;
  reg->dirty = false;
  reg->node_up = dict_insert_before(tess, &tess->dict_head, reg);
}

void init_edge_dict(Tess* tess) {
  tess->dict_head.key = nullptr;
  tess->dict_head.next = tess->dict_head.prev = &tess->dict_head;
  add_sentinel(tess, -kSentinel);
  add_sentinel(tess, kSentinel);
}

void done_edge_dict(Tess* tess) {
  // What is left: the two sentinels and at most one temporary edge.
  while (ActiveRegion* reg = tess->dict_head.next->key) delete_region(reg);
}

// Zero-length edges and contours of one or two edges go before the sweep.
void remove_degenerate_edges(Tess* tess) {
  HalfEdge* e_head = &tess->mesh->e_head;
  HalfEdge* e_next;
  for (HalfEdge* e = e_head->next; e != e_head; e = e_next) {
    e_next = e->next;
    HalfEdge* e_lnext = e->lnext;
    if (vert_eq(e->org, e->dst()) && e->lnext->lnext != e) {
      // Zero length, in a contour of at least three edges.
      splice_merge_vertices(tess, e_lnext, e);  // deletes e->org
      tess->mesh->remove_edge(e);                // e is a self-loop
      e = e_lnext;
      e_lnext = e->lnext;
    }
    if (e_lnext->lnext == e) {
      // A contour of one or two edges.
      if (e_lnext != e) {
        if (e_lnext == e_next || e_lnext == e_next->sym) e_next = e_next->next;
        tess->mesh->remove_edge(e_lnext);
      }
      if (e == e_next || e == e_next->sym) e_next = e_next->next;
      tess->mesh->remove_edge(e);
    }
  }
}

void init_priority_queue(Tess* tess) {
  tess->pq = std::make_unique<EventQueue>();
  Vertex* v_head = &tess->mesh->v_head;
  for (Vertex* v = v_head->next; v != v_head; v = v->next) v->pq_handle = tess->pq->insert(v);
  tess->pq->init();
}

// Faces of two edges left by the sweep are removed, their winding kept.
void remove_degenerate_faces(Mesh* mesh) {
  Face* f_next;
  for (Face* f = mesh->f_head.next; f != &mesh->f_head; f = f_next) {
    f_next = f->next;
    HalfEdge* e = f->an_edge;
    if (e->lnext->lnext == e) {
      add_winding(e->onext, e);
      mesh->remove_edge(e);
    }
  }
}

}  // namespace

void compute_interior(GLUtesselator* tess) {
  tess->fatal_error = false;
  remove_degenerate_edges(tess);
  init_priority_queue(tess);
  init_edge_dict(tess);
  while (Vertex* v = tess->pq->extract_min()) {
    for (;;) {
      Vertex* v_next = tess->pq->minimum();
      if (v_next == nullptr || !vert_eq(v_next, v)) break;
      // Vertices at exactly the same position are merged before the event, so that
      // identical edges of different contours are split identically.
      v_next = tess->pq->extract_min();
      splice_merge_vertices(tess, v->an_edge, v_next->an_edge);
    }
    sweep_event(tess, v);
  }
  tess->event = tess->dict_head.next->key->e_up->org;
  done_edge_dict(tess);
  tess->pq.reset();
  remove_degenerate_faces(tess->mesh.get());
}

}  // namespace mgl::glu::tess
