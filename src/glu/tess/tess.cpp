// The GLU 1.3 tessellator API (§ 5): objects, properties, callbacks, contours,
// vertices, and gluTessEndPolygon's stages (tessellator.hpp); plus GLU 1.1's
// gluBeginPolygon / gluNextContour / gluEndPolygon.
//
// Errors go to the GLU_TESS_ERROR(_DATA) callback as in libGLU: a missing
// gluTessBeginPolygon/Contour or End call is reported and supplied, coordinates
// beyond GLU_TESS_MAX_COORD are clamped (GLU_TESS_COORD_TOO_LARGE), an
// intersection without a combine callback gives GLU_TESS_NEED_COMBINE_CALLBACK
// and no output. Where libGLU has no answer, these do: a NaN coordinate is
// reported as GLU_TESS_COORD_TOO_LARGE and the vertex dropped (libGLU's sweep has
// no order for it); a null location is GLU_INVALID_VALUE; an integer winding rule
// that is not a rule is GLU_INVALID_VALUE (libGLU falls through and sets
// GLU_TESS_BOUNDARY_ONLY instead, a bug).
#include "tessellator.hpp"

#include <cmath>
#include <new>

namespace {

using mgl::glu::tess::Mesh;
using mgl::glu::tess::TessState;
using Tess = GLUtesselator;

void make_dormant(Tess* tess) {
  tess->mesh.reset();
  tess->state = TessState::dormant;
  tess->last_edge = nullptr;
}

void goto_state(Tess* tess, TessState new_state);

void require_state(Tess* tess, TessState s) {
  if (tess->state != s) goto_state(tess, s);
}

void add_vertex(Tess* tess, const double coords[3], void* data) {
  mgl::glu::tess::HalfEdge* e = tess->last_edge;
  if (e == nullptr) {
    // A self-loop: one vertex, one edge.
    e = tess->mesh->make_edge();
    tess->mesh->splice(e, e->sym);
  } else {
    // A new vertex and edge right after e around the left face.
    tess->mesh->split_edge(e);
    e = e->lnext;
  }
  e->org->data = data;
  for (int i = 0; i < 3; ++i) e->org->coords[i] = coords[i];
  // Counter-clockwise contours add +1 to the winding number of their inside.
  e->winding = 1;
  e->sym->winding = -1;
  tess->last_edge = e;
}

void empty_cache(Tess* tess) {
  tess->mesh = std::make_unique<Mesh>();
  for (int i = 0; i < tess->cache_count; ++i) add_vertex(tess, tess->cache[i].coords, tess->cache[i].data);
  tess->cache_count = 0;
  tess->empty_cache = false;
}

bool any_output_callback(const Tess* tess) {
  return tess->begin || tess->end || tess->vertex || tess->edge_flag || tess->begin_data || tess->end_data ||
         tess->vertex_data || tess->edge_flag_data;
}

}  // namespace

extern "C" {

void GLAPIENTRY gluTessBeginPolygon(GLUtesselator* tess, GLvoid* data) {
  if (!tess) return;
  require_state(tess, TessState::dormant);
  tess->state = TessState::in_polygon;
  tess->cache_count = 0;
  tess->empty_cache = false;
  tess->mesh.reset();
  tess->polygon_data = data;
}

void GLAPIENTRY gluTessBeginContour(GLUtesselator* tess) {
  if (!tess) return;
  require_state(tess, TessState::in_polygon);
  tess->state = TessState::in_contour;
  tess->last_edge = nullptr;
  // Only a flag: empty contours (gluNextContour makes them easily) must not count.
  if (tess->cache_count > 0) tess->empty_cache = true;
}

void GLAPIENTRY gluTessEndContour(GLUtesselator* tess) {
  if (!tess) return;
  require_state(tess, TessState::in_contour);
  tess->state = TessState::in_polygon;
}

void GLAPIENTRY gluTessVertex(GLUtesselator* tess, GLdouble* location, GLvoid* data) {
  if (!tess) return;
  if (!location) return tess->call_error(GLU_INVALID_VALUE);
  require_state(tess, TessState::in_contour);
  double clamped[3];
  bool too_large = false;
  for (int i = 0; i < 3; ++i) {
    double x = location[i];
    if (std::isnan(x)) return tess->call_error(GLU_TESS_COORD_TOO_LARGE);
    if (x < -GLU_TESS_MAX_COORD) x = -GLU_TESS_MAX_COORD, too_large = true;
    if (x > GLU_TESS_MAX_COORD) x = GLU_TESS_MAX_COORD, too_large = true;
    clamped[i] = x;
  }
  try {
    if (tess->empty_cache) {
      empty_cache(tess);
      tess->last_edge = nullptr;
    }
    if (too_large) tess->call_error(GLU_TESS_COORD_TOO_LARGE);
    if (!tess->mesh) {
      if (tess->cache_count < mgl::glu::tess::kMaxCache) {
        auto& c = tess->cache[tess->cache_count++];
        for (int i = 0; i < 3; ++i) c.coords[i] = clamped[i];
        c.data = data;
        return;
      }
      empty_cache(tess);
    }
    add_vertex(tess, clamped, data);
  } catch (const std::bad_alloc&) {
    tess->call_error(GLU_OUT_OF_MEMORY);
  }
}

void GLAPIENTRY gluTessEndPolygon(GLUtesselator* tess) {
  if (!tess) return;
  try {
    require_state(tess, TessState::in_polygon);
    tess->state = TessState::dormant;
    if (!tess->mesh) {
      // A single contour, no edge flags: a convex one is a fan, nothing more.
      if (!tess->flag_boundary && mgl::glu::tess::render_cache(tess)) {
        tess->polygon_data = nullptr;
        return;
      }
      empty_cache(tess);
    }
    mgl::glu::tess::project_polygon(tess);
    mgl::glu::tess::compute_interior(tess);
    Mesh* mesh = tess->mesh.get();
    if (!tess->fatal_error) {
      if (tess->boundary_only)
        mgl::glu::tess::set_winding_number(mesh, 1, true);
      else
        mgl::glu::tess::tessellate_interior(mesh);
      if (any_output_callback(tess)) {
        if (tess->boundary_only)
          mgl::glu::tess::render_boundary(tess, mesh);
        else
          mgl::glu::tess::render_mesh(tess, mesh);
      }
    }
  } catch (const std::bad_alloc&) {
    tess->call_error(GLU_OUT_OF_MEMORY);
  }
  tess->mesh.reset();
  tess->pq.reset();
  tess->polygon_data = nullptr;
}

GLUtesselator* GLAPIENTRY gluNewTess(void) { return new (std::nothrow) GLUtesselator; }

void GLAPIENTRY gluDeleteTess(GLUtesselator* tess) {
  if (!tess) return;
  require_state(tess, TessState::dormant);
  delete tess;
}

void GLAPIENTRY gluTessProperty(GLUtesselator* tess, GLenum which, GLdouble data) {
  if (!tess) return;
  switch (which) {
    case GLU_TESS_TOLERANCE:
      if (!(data >= 0.0 && data <= 1.0)) return tess->call_error(GLU_INVALID_VALUE);
      tess->tolerance = data;
      return;
    case GLU_TESS_WINDING_RULE: {
      const GLenum rule = static_cast<GLenum>(data);
      if (!(data >= 0 && data <= 4294967295.0) || rule != data) return tess->call_error(GLU_INVALID_VALUE);
      switch (rule) {
        case GLU_TESS_WINDING_ODD:
        case GLU_TESS_WINDING_NONZERO:
        case GLU_TESS_WINDING_POSITIVE:
        case GLU_TESS_WINDING_NEGATIVE:
        case GLU_TESS_WINDING_ABS_GEQ_TWO: tess->winding_rule = rule; return;
        default: return tess->call_error(GLU_INVALID_VALUE);
      }
    }
    case GLU_TESS_BOUNDARY_ONLY: tess->boundary_only = data != 0; return;
    default: return tess->call_error(GLU_INVALID_ENUM);
  }
}

void GLAPIENTRY gluGetTessProperty(GLUtesselator* tess, GLenum which, GLdouble* data) {
  if (!tess || !data) return;
  switch (which) {
    case GLU_TESS_TOLERANCE: *data = tess->tolerance; break;
    case GLU_TESS_WINDING_RULE: *data = tess->winding_rule; break;
    case GLU_TESS_BOUNDARY_ONLY: *data = tess->boundary_only; break;
    default:
      *data = 0.0;
      tess->call_error(GLU_INVALID_ENUM);
      break;
  }
}

void GLAPIENTRY gluTessNormal(GLUtesselator* tess, GLdouble x, GLdouble y, GLdouble z) {
  if (!tess) return;
  tess->normal[0] = x, tess->normal[1] = y, tess->normal[2] = z;
}

void GLAPIENTRY gluTessCallback(GLUtesselator* tess, GLenum which, _GLUfuncptr fn) {
  if (!tess) return;
  using T = GLUtesselator;
  switch (which) {
    case GLU_TESS_BEGIN: tess->begin = reinterpret_cast<T::BeginFn>(fn); return;
    case GLU_TESS_BEGIN_DATA: tess->begin_data = reinterpret_cast<T::BeginDataFn>(fn); return;
    // With an edge-flag callback every triangle is output on its own (no strips or
    // fans carry edge flags).
    case GLU_TESS_EDGE_FLAG:
      tess->edge_flag = reinterpret_cast<T::EdgeFlagFn>(fn);
      tess->flag_boundary = fn != nullptr;
      return;
    case GLU_TESS_EDGE_FLAG_DATA:
      tess->edge_flag_data = reinterpret_cast<T::EdgeFlagDataFn>(fn);
      tess->flag_boundary = fn != nullptr;
      return;
    case GLU_TESS_VERTEX: tess->vertex = reinterpret_cast<T::VertexFn>(fn); return;
    case GLU_TESS_VERTEX_DATA: tess->vertex_data = reinterpret_cast<T::VertexDataFn>(fn); return;
    case GLU_TESS_END: tess->end = reinterpret_cast<T::EndFn>(fn); return;
    case GLU_TESS_END_DATA: tess->end_data = reinterpret_cast<T::EndDataFn>(fn); return;
    case GLU_TESS_ERROR: tess->error = reinterpret_cast<T::ErrorFn>(fn); return;
    case GLU_TESS_ERROR_DATA: tess->error_data = reinterpret_cast<T::ErrorDataFn>(fn); return;
    case GLU_TESS_COMBINE: tess->combine = reinterpret_cast<T::CombineFn>(fn); return;
    case GLU_TESS_COMBINE_DATA: tess->combine_data = reinterpret_cast<T::CombineDataFn>(fn); return;
    default: return tess->call_error(GLU_INVALID_ENUM);
  }
}

void GLAPIENTRY gluBeginPolygon(GLUtesselator* tess) {
  gluTessBeginPolygon(tess, nullptr);
  gluTessBeginContour(tess);
}

void GLAPIENTRY gluNextContour(GLUtesselator* tess, GLenum /*type: ignored, as GLU 1.2 allows*/) {
  gluTessEndContour(tess);
  gluTessBeginContour(tess);
}

void GLAPIENTRY gluEndPolygon(GLUtesselator* tess) {
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
}

}  // extern "C"

namespace {

// Steps one level at a time towards new_state, reporting each missing call.
void goto_state(Tess* tess, TessState new_state) {
  while (tess->state != new_state) {
    if (tess->state < new_state) {
      if (tess->state == TessState::dormant) {
        tess->call_error(GLU_TESS_MISSING_BEGIN_POLYGON);
        gluTessBeginPolygon(tess, nullptr);
      } else if (tess->state == TessState::in_polygon) {
        tess->call_error(GLU_TESS_MISSING_BEGIN_CONTOUR);
        gluTessBeginContour(tess);
      }
    } else {
      if (tess->state == TessState::in_contour) {
        tess->call_error(GLU_TESS_MISSING_END_CONTOUR);
        gluTessEndContour(tess);
      } else if (tess->state == TessState::in_polygon) {
        tess->call_error(GLU_TESS_MISSING_END_POLYGON);
        make_dormant(tess);  // gluTessEndPolygon would be too much work
      }
    }
  }
}

}  // namespace
