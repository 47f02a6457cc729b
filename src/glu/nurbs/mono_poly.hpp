// libGLU's triangulation of one loop of a trimmed patch's region (SGI libnurbs'
// Slicer::slice_new and the nurbtess library under it: sampleMonoPoly, the sampleComp*
// family, the monotone triangulations and their reflex chains). The pixels of a lit
// trimmed surface depend on the exact triangles, so this follows libGLU's decisions
// step by step: the same fans of domain points in the same order, then the grid's
// inner cells row by row (Slicer::evalRBArray).
#pragma once

#include "surface_tess.hpp"
#include "trim.hpp"

namespace mgl::glu::nurbs {

// Slices one closed loop (counter-clockwise around the region, in libGLU's v-monotone
// pieces) with the steps du and dv: over the loop's bounding box a grid of
// 3 + (int)(width / du) u lines and 2 + (int)(height / dv) v lines, the band between the
// grid's inner points and the loop in triangle fans, the inner cells through one
// glMapGrid2d (v from the top) and glEvalMesh2 rows; a loop less than two steps across
// without a grid (monoTriangulationFunBackend). `ulinear`/`vlinear`: the patch is of
// order 2 in u/v. The loop's points are the fans' vertices, exactly.
void slice_loop(const TrimLoop& loop, float du, float dv, bool ulinear, bool vlinear, const DomainSink& out);

// Slicer's triangulateRectGen for the rectangle [lo, hi] (an untrimmed patch, or a
// rectangular piece of a trimmed one): nu x nv inner lines at even spacing, fans between
// each border side's points and the nearest inner line (OpenGLSurfaceEvaluator's
// evalUStrip and evalVStrip), the inner lines as one grid meshed in `mode`. The sides
// from their counter-clockwise starts: top u from hi to lo, bottom u from lo to hi,
// left v from hi to lo, right v from lo to hi. nu, nv >= 1.
void rect_gen(const float lo[2], const float hi[2], const std::vector<float>& top, const std::vector<float>& bottom,
              const std::vector<float>& left, const std::vector<float>& right, int nu, int nv, GLenum mode,
              const DomainSink& out);

}  // namespace mgl::glu::nurbs
