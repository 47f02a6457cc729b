// Trimmed NURBS surfaces. libGLU tessellates a trimmed patch's domain itself (its
// slicer and monotone triangulation); this is a simpler scheme with the same region:
// the patch's sample grid, cells wholly inside the trim region drawn as quads, cells
// crossed by a trim loop cut by GLU's polygon tessellator (the cell, counted once,
// with the loops; GLU_TESS_WINDING_ABS_GEQ_TWO keeps the cell's part where the loops
// wind once or more), every domain point evaluated by glEvalCoord2f (or, in
// GLU_NURBS_TESSELLATOR mode, recorded for the callbacks).
#pragma once

#include <array>
#include <vector>

#include "bezier.hpp"
#include "surface_tess.hpp"

namespace mgl::glu::nurbs {

using TrimLoop = std::vector<std::array<float, 2>>;  // closed: the last point equals the first

// A trim as given (gluBeginTrim .. gluEndTrim): its curves in order, NURBS curves kept
// as converted maps until gluEndSurface knows the rate libGLU samples them at.
struct TrimCurve {
  bool is_nurbs = false;
  Quilt nurbs;   // GLU_MAP1_TRIM_2/3 through gluNurbsCurve
  TrimLoop pwl;  // gluPwlCurve's points
};
using Trim = std::vector<TrimCurve>;

// Appends gluPwlCurve's points to `loop` (consecutive duplicates and non-finite points
// dropped).
void append_pwl(TrimLoop& loop, const float* data, int count, int stride, bool rational);

// The closed loops of `trims` (each closed if the user did not close it; fewer than
// three points: none), NURBS curves sampled as libGLU's ArcTessellator samples them
// (tessellateNonlinear: per Bezier segment (int)(size / (rate / velocity)) equal steps
// of the power basis in float; every point kept, as Debian's libGLU reports them,
// though arctess.cc's thinning reads as if it dropped close ones) at `rate`, libGLU's
// geo_stepsize (trim_rate in render.cpp).
std::vector<TrimLoop> trim_loops(const std::vector<Trim>& trims, float rate);

// The loops with points closer than `eps` (in u and v) to the last one kept dropped,
// each loop's last point kept: what the filled surface needs of libGLU's dense
// trimming-curve points (a few per grid cell, not hundreds).
std::vector<TrimLoop> thin_loops(const std::vector<TrimLoop>& loops, float eps);

// Whether the trim region holds the whole of [u0, u1] x [v0, v1]: no loop passes through
// its interior, and the loops wind once or more there.
bool covers_patch(const std::vector<TrimLoop>& loops, float u0, float u1, float v0, float v1);

// The bounding box (u0, u1, v0, v1) of the trim region's part in [u0, u1] x [v0, v1]:
// the loop points inside, where the loops cross the rectangle's sides, the corners the
// region holds. False where the region misses the rectangle.
bool region_box(const std::vector<TrimLoop>& loops, float u0, float u1, float v0, float v1, float box[4]);

// The trim region's part in [u0, u1] x [v0, v1] in libGLU's pieces: split in u at the
// points where the region is not monotone in v (Subdivider::findIrregularS and
// monosplitInS), each connected part its loops (its border first, then its holes).
// libGLU slices each piece with a grid over the piece's own bounding box.
// The split lines carry points at `v_rate`, the patch's interior v step.
// `split_at` receives the split values; `whole` leaves the region unsplit (its
// connected parts).
std::vector<std::vector<TrimLoop>> region_pieces(const std::vector<TrimLoop>& loops, float u0, float u1, float v0,
                                                 float v1, float v_rate, std::vector<float>* split_at = nullptr,
                                                 bool whole = false);

// Where libGLU's monotone split in u crosses an edge of the region's border strictly
// inside it, the split leaves a loop of zero area in the domain, (end, crossing,
// start), which libGLU triangulates and draws first: a sliver on the surface between
// the edge's chord and the crossing's point. The splits in libGLU's order
// (monosplitInS: the middle break point first), each crossing in the region's order;
// the split lines u = cut, or v = cut where `param` is 1 (a sampling split).
std::vector<std::array<std::array<float, 2>, 3>> split_crossings(const std::vector<std::vector<TrimLoop>>& region,
                                                                 const std::vector<float>& cuts, int param = 0);

// The runs of the side at `fixed` (u = fixed unless along_u) from a to b inside the
// region, each at libGLU's side steps of `rate` (ArcTessellator::pwl_left and its kin:
// 1 + (int)(length / rate) equal steps from the low end), leaving out where a loop runs
// along the side.
std::vector<std::vector<float>> side_runs(float fixed, bool along_u, float a, float b, float rate,
                                          const std::vector<TrimLoop>& loops);

// Inserts `points` (ascending) into the piece's edges along the side at `fixed`, as
// libGLU's cut arcs between patches carry the side steps.
void add_side_points(std::vector<TrimLoop>& piece, float fixed, bool along_u, const std::vector<float>& points);

// A piece narrower than two grid steps, which libGLU triangulates without a grid
// (Slicer::slice_new's monoTriangulationFunBackend): its loops through the polygon
// tessellator, each point through glEvalCoord2f.
void draw_trimmed_polygon(const std::vector<TrimLoop>& loops, const DomainSink& out);

// Where a loop runs along the side at `fixed` (u = fixed unless along_u) from a to b:
// the side's ends and the loop's points between them, ascending, in `out`; false if no
// loop does.
bool trim_side_points(const std::vector<TrimLoop>& loops, float fixed, bool along_u, float a, float b,
                      std::vector<float>& out);

// Draws [u0, u1] x [v0, v1] (its maps loaded) as an nu x nv grid cut by the loops.
void draw_trimmed_patch(float u0, float u1, float v0, float v1, int nu, int nv, const std::vector<TrimLoop>& loops,
                        const DomainSink& out);

// GLU_OUTLINE_PATCH of a trimmed patch: the loops' parts inside the patch, as line strips.
void outline_trimmed_patch(float u0, float u1, float v0, float v1, const std::vector<TrimLoop>& loops,
                           const DomainSink& out);

// The parts inside the trim region of a patch side from a to b (a < b) at `fixed`
// (u = fixed unless along_u): libGLU outlines the cuts between patches too, each piece
// between the loops' crossings in steps of at most `rate`, drawn from b to a when
// `downwards` (the patch's right and bottom sides).
void outline_side_inside(float fixed, bool along_u, float a, float b, float rate, bool downwards,
                         const std::vector<TrimLoop>& loops, const DomainSink& out);

}  // namespace mgl::glu::nurbs
