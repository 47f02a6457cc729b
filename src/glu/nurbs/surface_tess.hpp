// GLU_NURBS_TESSELLATOR mode for surfaces, as libGLU's OpenGLSurfaceEvaluator does it
// with output_triangles set: each patch's maps gathered into a "bezierPatchMesh"
// (a new one whenever a kind of map repeats), the strips of domain points recorded into
// it, and at gluEndSurface every mesh, the newest first, evaluated by libGLU's own
// evaluator (insurfeval.cc: Bernstein coefficients with derivatives, the normal from
// their cross product unless a normal map is given) into the GLU_NURBS_* callbacks.
#pragma once

#include <GL/gl.h>

#include <vector>

#include "bezier.hpp"

namespace mgl::glu::nurbs {

struct Callbacks;

class SurfaceTess {
 public:
  SurfaceTess(const Callbacks& cb, bool auto_normal) : cb_(cb), auto_normal_(auto_normal) {}
  // A map of the current patch (libGLU's map2f): segment (a, b) of q.
  void put(const Quilt& q, int a, int b);
  // libGLU's mapgrid2f and the strips of mapmesh2f over it.
  void grid(int nu, float u0, float u1, int nv, float v0, float v1);
  void mesh(int umin, int umax, int vmin, int vmax);
  void begin(GLenum type);
  void coord(float u, float v);
  void end();
  // endmap2f: everything to the callbacks.
  void finish();

 private:
  struct Strip {
    GLenum type;
    std::vector<float> uv;
  };
  struct Mesh {
    const Quilt* map[4] = {};  // vertex, normal, colour, texture coordinates
    int a[4] = {}, b[4] = {};
    std::vector<Strip> strips;
  };
  const Callbacks& cb_;
  bool auto_normal_;
  std::vector<Mesh> meshes_;  // in creation order; libGLU's list runs the other way
  int nu_ = 0, nv_ = 0;
  float u0_ = 0, u1_ = 0, v0_ = 0, v1_ = 0;
  bool open_ = false;
  long points_ = 0;
};

// Where a surface's domain points go: GL's evaluators (glEvalCoord2f, glMapGrid2d,
// glEvalMesh2), or with `tess` GLU_NURBS_TESSELLATOR mode's recorder. One walk of the
// domain serves both modes.
struct DomainSink {
  SurfaceTess* tess = nullptr;
  void begin(GLenum type) const;
  void coord(float u, float v) const;
  void end() const;
  void grid(int nu, float u0, float u1, int nv, float v0, float v1) const;
  // The recorder lays its strips as libGLU's mapmesh2f does, whatever `mode`.
  void mesh(GLenum mode, int i1, int i2, int j1, int j2) const;
};

}  // namespace mgl::glu::nurbs
