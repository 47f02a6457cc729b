// Output of the tessellation (libtess's render.c): the interior triangles grouped
// greedily into the largest fan or strip through each unvisited triangle, leftover
// triangles together as GL_TRIANGLES; with an edge-flag callback, every triangle
// separately with its boundary edges flagged; with GLU_TESS_BOUNDARY_ONLY, one line
// loop per interior region. And the quick path for a single convex contour.
#include "tessellator.hpp"

namespace mgl::glu::tess {
namespace {

using Tess = GLUtesselator;

enum class Kind { triangle, fan, strip };

// A candidate primitive: how many triangles, where it starts.
struct FaceCount {
  long size;
  HalfEdge* e_start;
  Kind kind;
};

bool marked(const Face* f) { return !f->inside || f->marked; }
void add_to_trail(Face* f, Face*& trail) {
  f->trail = trail;
  trail = f;
  f->marked = true;
}
void free_trail(Face* trail) {
  while (trail != nullptr) {
    trail->marked = false;
    trail = trail->trail;
  }
}

// The fan around e_orig->org through e_orig->lface, as far as it goes both ways.
FaceCount maximum_fan(HalfEdge* e_orig) {
  FaceCount fc{0, nullptr, Kind::fan};
  Face* trail = nullptr;
  HalfEdge* e;
  for (e = e_orig; !marked(e->lface); e = e->onext) {
    add_to_trail(e->lface, trail);
    ++fc.size;
  }
  for (e = e_orig; !marked(e->rface()); e = e->oprev()) {
    add_to_trail(e->rface(), trail);
    ++fc.size;
  }
  fc.e_start = e;
  free_trail(trail);
  return fc;
}

// The strip through e_orig->org, e_orig->dst, e_orig->lnext->dst. To keep every
// triangle counter-clockwise one side must have an even count; if both are odd, one
// is shortened.
FaceCount maximum_strip(HalfEdge* e_orig) {
  FaceCount fc{0, nullptr, Kind::strip};
  long head_size = 0, tail_size = 0;
  Face* trail = nullptr;
  HalfEdge* e;
  for (e = e_orig; !marked(e->lface); ++tail_size, e = e->onext) {
    add_to_trail(e->lface, trail);
    ++tail_size;
    e = e->dprev();
    if (marked(e->lface)) break;
    add_to_trail(e->lface, trail);
  }
  HalfEdge* e_tail = e;
  for (e = e_orig; !marked(e->rface()); ++head_size, e = e->dnext()) {
    add_to_trail(e->rface(), trail);
    ++head_size;
    e = e->oprev();
    if (marked(e->rface())) break;
    add_to_trail(e->rface(), trail);
  }
  HalfEdge* e_head = e;
  fc.size = tail_size + head_size;
  if ((tail_size & 1) == 0) {
    fc.e_start = e_tail->sym;
  } else if ((head_size & 1) == 0) {
    fc.e_start = e_head;
  } else {
    --fc.size;  // start from e_head to keep e_orig->lface
    fc.e_start = e_head->onext;
  }
  free_trail(trail);
  return fc;
}

void render_fan(Tess* tess, HalfEdge* e) {
  tess->call_begin(GL_TRIANGLE_FAN);
  tess->call_vertex(e->org->data);
  tess->call_vertex(e->dst()->data);
  while (!marked(e->lface)) {
    e->lface->marked = true;
    e = e->onext;
    tess->call_vertex(e->dst()->data);
  }
  tess->call_end();
}

void render_strip(Tess* tess, HalfEdge* e) {
  tess->call_begin(GL_TRIANGLE_STRIP);
  tess->call_vertex(e->org->data);
  tess->call_vertex(e->dst()->data);
  while (!marked(e->lface)) {
    e->lface->marked = true;
    e = e->dprev();
    tess->call_vertex(e->org->data);
    if (marked(e->lface)) break;
    e->lface->marked = true;
    e = e->onext;
    tess->call_vertex(e->dst()->data);
  }
  tess->call_end();
}

void render_maximum_face_group(Tess* tess, Face* f_orig) {
  HalfEdge* e = f_orig->an_edge;
  FaceCount max{1, e, Kind::triangle};
  if (!tess->flag_boundary) {
    for (HalfEdge* start : {e, e->lnext, e->lprev()}) {
      const FaceCount fan = maximum_fan(start);
      if (fan.size > max.size) max = fan;
    }
    for (HalfEdge* start : {e, e->lnext, e->lprev()}) {
      const FaceCount strip = maximum_strip(start);
      if (strip.size > max.size) max = strip;
    }
  }
  switch (max.kind) {
    case Kind::triangle: add_to_trail(max.e_start->lface, tess->lonely_triangles); break;
    case Kind::fan: render_fan(tess, max.e_start); break;
    case Kind::strip: render_strip(tess, max.e_start); break;
  }
}

void render_lonely_triangles(Tess* tess, Face* f) {
  int edge_state = -1;  // forces an edge flag before the first vertex
  tess->call_begin(GL_TRIANGLES);
  for (; f != nullptr; f = f->trail) {
    HalfEdge* e = f->an_edge;
    do {
      if (tess->flag_boundary) {
        // The flag is TRUE before the first vertex of each boundary edge.
        const int new_state = !e->rface()->inside;
        if (edge_state != new_state) {
          edge_state = new_state;
          tess->call_edge_flag(static_cast<GLboolean>(edge_state));
        }
      }
      tess->call_vertex(e->org->data);
      e = e->lnext;
    } while (e != f->an_edge);
  }
  tess->call_end();
}

constexpr int kSignInconsistent = 2;

// With check false, the sum-of-triangles normal of the cached contour (back-facing
// fan triangles subtracted, so a bow tie still gets a sensible normal); with check
// true, the fan triangles' common orientation against norm: 1, -1, 0 (all
// degenerate) or kSignInconsistent.
int cache_normal(Tess* tess, double norm[3], bool check) {
  const CachedVertex* v0 = tess->cache;
  const CachedVertex* vn = v0 + tess->cache_count;
  int sign = 0;
  if (!check) norm[0] = norm[1] = norm[2] = 0.0;
  const CachedVertex* vc = v0 + 1;
  double xc = vc->coords[0] - v0->coords[0];
  double yc = vc->coords[1] - v0->coords[1];
  double zc = vc->coords[2] - v0->coords[2];
  while (++vc < vn) {
    const double xp = xc, yp = yc, zp = zc;
    xc = vc->coords[0] - v0->coords[0];
    yc = vc->coords[1] - v0->coords[1];
    zc = vc->coords[2] - v0->coords[2];
    const double n[3] = {yp * zc - zp * yc, zp * xc - xp * zc, xp * yc - yp * xc};
    const double d = n[0] * norm[0] + n[1] * norm[1] + n[2] * norm[2];
    if (!check) {
      if (d >= 0) {
        norm[0] += n[0], norm[1] += n[1], norm[2] += n[2];
      } else {
        norm[0] -= n[0], norm[1] -= n[1], norm[2] -= n[2];
      }
    } else if (d != 0) {
      if (d > 0) {
        if (sign < 0) return kSignInconsistent;
        sign = 1;
      } else {
        if (sign > 0) return kSignInconsistent;
        sign = -1;
      }
    }
  }
  return sign;
}

}  // namespace

void render_mesh(GLUtesselator* tess, Mesh* mesh) {
  tess->lonely_triangles = nullptr;
  for (Face* f = mesh->f_head.next; f != &mesh->f_head; f = f->next) f->marked = false;
  for (Face* f = mesh->f_head.next; f != &mesh->f_head; f = f->next)
    if (f->inside && !f->marked) render_maximum_face_group(tess, f);
  if (tess->lonely_triangles != nullptr) {
    render_lonely_triangles(tess, tess->lonely_triangles);
    tess->lonely_triangles = nullptr;
  }
}

void render_boundary(GLUtesselator* tess, Mesh* mesh) {
  for (Face* f = mesh->f_head.next; f != &mesh->f_head; f = f->next) {
    if (!f->inside) continue;
    tess->call_begin(GL_LINE_LOOP);
    HalfEdge* e = f->an_edge;
    do {
      tess->call_vertex(e->org->data);
      e = e->lnext;
    } while (e != f->an_edge);
    tess->call_end();
  }
}

bool render_cache(GLUtesselator* tess) {
  if (tess->cache_count < 3) return true;  // degenerate: no output
  double norm[3] = {tess->normal[0], tess->normal[1], tess->normal[2]};
  if (norm[0] == 0 && norm[1] == 0 && norm[2] == 0) cache_normal(tess, norm, false);
  const int sign = cache_normal(tess, norm, true);
  if (sign == kSignInconsistent) return false;  // not convex: the full algorithm
  if (sign == 0) return true;                   // all triangles degenerate
  switch (tess->winding_rule) {
    case GLU_TESS_WINDING_POSITIVE:
      if (sign < 0) return true;
      break;
    case GLU_TESS_WINDING_NEGATIVE:
      if (sign > 0) return true;
      break;
    case GLU_TESS_WINDING_ABS_GEQ_TWO: return true;
    default: break;
  }
  tess->call_begin(tess->boundary_only ? GL_LINE_LOOP : tess->cache_count > 3 ? GL_TRIANGLE_FAN : GL_TRIANGLES);
  const CachedVertex* v0 = tess->cache;
  const CachedVertex* vn = v0 + tess->cache_count;
  tess->call_vertex(v0->data);
  if (sign > 0) {
    for (const CachedVertex* vc = v0 + 1; vc < vn; ++vc) tess->call_vertex(vc->data);
  } else {
    for (const CachedVertex* vc = vn - 1; vc > v0; --vc) tess->call_vertex(vc->data);
  }
  tess->call_end();
  return true;
}

}  // namespace mgl::glu::tess
