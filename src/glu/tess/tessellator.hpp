// The state of one GLU tessellator object (GLU 1.3 § 5) and the stages of
// gluTessEndPolygon, which follow SGI's libtess so that the triangles, their order and
// the vertices of each (and the combine callbacks) are those Debian's libGLU gives:
//   1. project the contours onto a plane (normal.cpp),
//   2. sweep a line across them, splitting edges at intersections and merging
//      coincident vertices, and classify the regions by winding number (sweep.cpp),
//   3. cut each interior region, which the sweep leaves monotone, into triangles
//      (mono.cpp),
//   4. group the triangles into fans and strips, or output the boundary (render.cpp).
// A single contour of up to 100 vertices that is convex is output as one fan without
// any of this, as libtess does (render.cpp).
#pragma once

#include <GL/gl.h>
#include <GL/glu.h>

#include "mesh.hpp"
#include "priority_queue.hpp"

#include <memory>

namespace mgl::glu::tess {

struct DictNode {
  ActiveRegion* key = nullptr;
  DictNode* next = nullptr;
  DictNode* prev = nullptr;
};

// For each pair of adjacent edges crossing the sweep line, the region between them.
struct ActiveRegion {
  HalfEdge* e_up = nullptr;  // upper edge, directed right to left
  DictNode* node_up = nullptr;
  int winding_number = 0;
  bool inside = false;
  bool sentinel = false;        // the fake edges at t = +-infinity
  bool dirty = false;           // upper or lower edge changed, intersection not checked yet
  bool fix_upper_edge = false;  // a temporary edge for a vertex with no right-going edges
};

inline ActiveRegion* region_below(const ActiveRegion* r) { return r->node_up->prev->key; }
inline ActiveRegion* region_above(const ActiveRegion* r) { return r->node_up->next->key; }

enum class TessState { dormant, in_polygon, in_contour };

constexpr int kMaxCache = 100;

struct CachedVertex {
  double coords[3];
  void* data;
};

}  // namespace mgl::glu::tess

struct GLUtesselator {
  using BeginFn = void(GLAPIENTRY*)(GLenum);
  using BeginDataFn = void(GLAPIENTRY*)(GLenum, void*);
  using EdgeFlagFn = void(GLAPIENTRY*)(GLboolean);
  using EdgeFlagDataFn = void(GLAPIENTRY*)(GLboolean, void*);
  using VertexFn = void(GLAPIENTRY*)(void*);
  using VertexDataFn = void(GLAPIENTRY*)(void*, void*);
  using EndFn = void(GLAPIENTRY*)(void);
  using EndDataFn = void(GLAPIENTRY*)(void*);
  using ErrorFn = void(GLAPIENTRY*)(GLenum);
  using ErrorDataFn = void(GLAPIENTRY*)(GLenum, void*);
  using CombineFn = void(GLAPIENTRY*)(GLdouble[3], void*[4], GLfloat[4], void**);
  using CombineDataFn = void(GLAPIENTRY*)(GLdouble[3], void*[4], GLfloat[4], void**, void*);

  mgl::glu::tess::TessState state = mgl::glu::tess::TessState::dormant;
  mgl::glu::tess::HalfEdge* last_edge = nullptr;  // last_edge->org is the latest vertex
  std::unique_ptr<mgl::glu::tess::Mesh> mesh;

  double normal[3] = {0, 0, 0};  // gluTessNormal; all zero: computed
  double s_unit[3] = {0, 0, 0}, t_unit[3] = {0, 0, 0};

  double tolerance = 0.0;  // kept and reported; libtess merges only coincident vertices
  GLenum winding_rule = GLU_TESS_WINDING_ODD;
  bool boundary_only = false;
  bool fatal_error = false;  // an intersection needed the combine callback, which is missing

  // The sweep: the edge dictionary (a sorted list, head is a dummy) and the events.
  mgl::glu::tess::DictNode dict_head;
  std::unique_ptr<mgl::glu::tess::EventQueue> pq;
  mgl::glu::tess::Vertex* event = nullptr;

  bool flag_boundary = false;  // an edge-flag callback is set: separate triangles only
  mgl::glu::tess::Face* lonely_triangles = nullptr;

  // Vertices of a single contour, kept until it is known whether the quick path applies.
  bool empty_cache = false;
  int cache_count = 0;
  mgl::glu::tess::CachedVertex cache[mgl::glu::tess::kMaxCache];

  BeginFn begin = nullptr;
  BeginDataFn begin_data = nullptr;
  EdgeFlagFn edge_flag = nullptr;
  EdgeFlagDataFn edge_flag_data = nullptr;
  VertexFn vertex = nullptr;
  VertexDataFn vertex_data = nullptr;
  EndFn end = nullptr;
  EndDataFn end_data = nullptr;
  ErrorFn error = nullptr;
  ErrorDataFn error_data = nullptr;
  CombineFn combine = nullptr;
  CombineDataFn combine_data = nullptr;
  void* polygon_data = nullptr;

  // The _DATA form wins when both are set, as in libtess.
  void call_begin(GLenum type) {
    if (begin_data) begin_data(type, polygon_data);
    else if (begin) begin(type);
  }
  void call_vertex(void* data) {
    if (vertex_data) vertex_data(data, polygon_data);
    else if (vertex) vertex(data);
  }
  void call_edge_flag(GLboolean flag) {
    if (edge_flag_data) edge_flag_data(flag, polygon_data);
    else if (edge_flag) edge_flag(flag);
  }
  void call_end() {
    if (end_data) end_data(polygon_data);
    else if (end) end();
  }
  void call_error(GLenum e) {
    if (error_data) error_data(e, polygon_data);
    else if (error) error(e);
  }
  void call_combine(GLdouble coords[3], void* data[4], GLfloat weight[4], void** out) {
    if (combine_data) combine_data(coords, data, weight, out, polygon_data);
    else if (combine) combine(coords, data, weight, out);
  }
};

namespace mgl::glu::tess {

// The stages of gluTessEndPolygon (see the top of this file).
void project_polygon(GLUtesselator* tess);
void compute_interior(GLUtesselator* tess);
void tessellate_interior(Mesh* mesh);
void set_winding_number(Mesh* mesh, int value, bool keep_only_boundary);
void render_mesh(GLUtesselator* tess, Mesh* mesh);
void render_boundary(GLUtesselator* tess, Mesh* mesh);
// The quick path for a single cached contour; false if it does not apply.
bool render_cache(GLUtesselator* tess);

}  // namespace mgl::glu::tess
