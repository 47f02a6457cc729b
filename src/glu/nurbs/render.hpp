// Drawing converted NURBS through GL's evaluators, as libGLU's renderer does in
// GLU_NURBS_RENDERER mode: per Bezier segment (or patch) glMap1f/glMap2f and
// glEnable of each map, then what libGLU evaluates with them, all inside
// glPushAttrib(GL_EVAL_BIT): for curves a grid and a mesh whose sample counts come
// from libGLU's sampling rules (internals/curve.cc); for surfaces a grid per patch
// under GLU_DOMAIN_DISTANCE, otherwise libGLU's slicer for the rectangular patch
// (border fans of glEvalCoord2f around an inner grid), GLU_OUTLINE_PATCH's border
// strips, or, where libGLU subdivides or trims, grids of its density (trim.hpp).
// With Callbacks the same points go to GLU_NURBS_TESSELLATOR mode's callbacks.
#pragma once

#include <GL/gl.h>

#include <vector>

#include "bezier.hpp"
#include "trim.hpp"

namespace mgl::glu::nurbs {

// The evaluator machine libGLU's GLU_NURBS_TESSELLATOR mode gives a GL map target
// (0 vertex, 1 normal, 2 colour or index, 3 texture coordinates; GL_MAP1_* and GL_MAP2_*
// alike), with its component count in k.
int map_kind(unsigned type, int& k);

// libGLU's sampling methods (N_* in nurbsconsts.h).
enum class Method { PathLength, ParametricError, DomainDistance, ObjectPathLength, ObjectParametricError };

// What libGLU's vertex-map descriptions (Mapdesc) hold: the other maps are neither
// sampled nor culled.
struct Sampling {
  Method method = Method::PathLength;
  float pixel_tolerance = 50.0f;
  float error_tolerance = 0.5f;  // GLU_PARAMETRIC_TOLERANCE: surfaces only, as in libGLU
  float s_steps = 100.0f, t_steps = 100.0f;
  bool culling = false;
  float smat[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};  // to pixels (x, y) and w
  float cmat[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};  // to clip coordinates
  // The untrimmed surface shortcut: set once GLU_DOMAIN_DISTANCE has been chosen, and
  // never cleared (libGLU's is_domain_distance_sampling), with GLU_U_STEP/GLU_V_STEP.
  bool domain_shortcut = false;
  float u_rate = 100.0f, v_rate = 100.0f;
};

// libGLU's loadSamplingMatrix/loadCullingMatrix from modelview x projection.
void load_matrices(Sampling& s, const float model[16], const float projection[16], const int viewport[4]);

enum class Display { Fill, OutlinePolygon, OutlinePatch };

// GLU_NURBS_TESSELLATOR mode's callbacks (GLU 1.3): the _DATA form wins when both are
// set, as in libGLU.
struct Callbacks {
  using Fn = void(GLAPIENTRY*)();
  Fn fn[12] = {};  // GLU_NURBS_BEGIN .. GLU_NURBS_END_DATA
  void* data = nullptr;
  void begin(unsigned type) const;
  void vertex(const float* v) const { emit(1, v); }
  void normal(const float* v) const { emit(2, v); }
  void color(const float* v) const { emit(3, v); }
  void texcoord(const float* v) const { emit(4, v); }
  void end() const;
  void emit(int which, const float* v) const;
};

// `quilts` in the order gluNurbsCurve/gluNurbsSurface gave them; with `tess`, the
// evaluated points go to its callbacks instead of GL's evaluators.
void draw_curve(const Sampling& s, const std::vector<Quilt>& quilts, const Callbacks* tess = nullptr);
// `trims`: the surface's trims as given (none: the whole surface).
void draw_surface(const Sampling& s, Display display, const std::vector<Quilt>& quilts,
                  const std::vector<Trim>& trims = {}, const Callbacks* tess = nullptr);

}  // namespace mgl::glu::nurbs
