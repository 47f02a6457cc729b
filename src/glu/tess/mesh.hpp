// The tessellator's planar subdivision: a half-edge mesh in the style of Guibas and
// Stolfi's quad-edge structure, as SGI's libtess builds it. Every half-edge has a
// twin (sym) in the opposite direction, an origin vertex and a left face; onext
// turns counter-clockwise around the origin, lnext counter-clockwise around the
// left face. Vertices, faces and edges also sit on circular lists whose order
// decides the order of the output, so every operation keeps libtess's list order.
#pragma once

namespace mgl::glu::tess {

struct HalfEdge;
struct ActiveRegion;

struct Vertex {
  Vertex* next = nullptr;
  Vertex* prev = nullptr;
  HalfEdge* an_edge = nullptr;  // a half-edge with this origin
  void* data = nullptr;         // the client's data (gluTessVertex)
  double coords[3] = {0, 0, 0};
  double s = 0, t = 0;  // projection onto the sweep plane
  long pq_handle = 0;
};

struct Face {
  Face* next = nullptr;
  Face* prev = nullptr;
  HalfEdge* an_edge = nullptr;  // a half-edge with this left face
  Face* trail = nullptr;        // stack used while grouping triangles into strips and fans
  bool marked = false;
  bool inside = false;  // in the polygon's interior
};

struct HalfEdge {
  HalfEdge* next = nullptr;  // the edge list (the previous edge is sym->next)
  HalfEdge* sym = nullptr;
  HalfEdge* onext = nullptr;
  HalfEdge* lnext = nullptr;
  Vertex* org = nullptr;
  Face* lface = nullptr;
  ActiveRegion* active_region = nullptr;  // the sweep region this edge is the upper edge of
  int winding = 0;  // change in winding number from the right face to the left face

  Vertex* dst() const { return sym->org; }
  Face* rface() const { return sym->lface; }
  HalfEdge* oprev() const { return sym->lnext; }
  HalfEdge* lprev() const { return onext->sym; }
  HalfEdge* dprev() const { return lnext->sym; }
  HalfEdge* rprev() const { return sym->onext; }
  HalfEdge* dnext() const { return rprev()->sym; }
  HalfEdge* rnext() const { return oprev()->sym; }
};

// Half-edges are made in pairs; the first of a pair has the lower address.
struct EdgePair {
  HalfEdge e, sym;
};

struct Mesh {
  Vertex v_head;  // list heads (dummies)
  Face f_head;
  HalfEdge e_head;  // must precede e_head_sym (pairs are ordered by address)
  HalfEdge e_head_sym;

  Mesh();
  ~Mesh();
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;

  // One edge, two vertices and a loop (face) of its own.
  HalfEdge* make_edge();
  // Splices the origin rings and face loops of two half-edges (joins or splits
  // vertices and faces as needed).
  void splice(HalfEdge* e_org, HalfEdge* e_dst);
  // Removes an edge, joining or splitting faces, deleting isolated vertices.
  void remove_edge(HalfEdge* e_del);
  // A new edge from e_org->dst to a new vertex, in e_org's left face.
  HalfEdge* add_edge_vertex(HalfEdge* e_org);
  // Splits e_org into e_org and a new edge at a new vertex; returns the new edge.
  HalfEdge* split_edge(HalfEdge* e_org);
  // A new edge from e_org->dst to e_dst->org; splits or joins faces.
  HalfEdge* connect(HalfEdge* e_org, HalfEdge* e_dst);
  // Destroys a face, and the edges whose other face is also gone.
  void zap_face(Face* f);
};

}  // namespace mgl::glu::tess
