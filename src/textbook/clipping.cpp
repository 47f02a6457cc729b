// The textbook's 2D viewing (include/minigl/textbook.h): the window-to-viewport
// mapping, region codes and point clipping, Cohen-Sutherland line clipping in double,
// and midpoint-subdivision clipping in integers. Each clipper is one run that reports
// its passes, so the trace functions show exactly what the clipping functions did.
#include "textbook/sink.hpp"

#include <cstdint>

namespace mgl::textbook {

unsigned region_code(const MGLtbRect& w, double x, double y) {
  unsigned code = 0;
  if (x < w.xmin) code |= MGLTB_CODE_LEFT;
  else if (x > w.xmax) code |= MGLTB_CODE_RIGHT;
  if (y < w.ymin) code |= MGLTB_CODE_BOTTOM;
  else if (y > w.ymax) code |= MGLTB_CODE_TOP;
  return code;
}

// A clipped end point is interpolated from itself towards the other end point, so the
// coordinate it keeps moves monotonically onto the window: a corner case cannot bounce
// between two boundaries. Each pass fixes one boundary of one end point for good, so
// eight passes plus the verdict bound the loop; the cap is only a guard.
template <class Emit>
int cohen_sutherland(const MGLtbRect& w, MGLtbSegment s, MGLtbSegment* out, Emit&& emit) {
  constexpr int kMaxPasses = 16;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    const unsigned c0 = region_code(w, s.x0, s.y0);
    const unsigned c1 = region_code(w, s.x1, s.y1);
    if ((c0 | c1) == 0) {
      emit(MGLtbCohenSutherlandStep{c0, c1, MGLTB_CS_ACCEPT, -1, 0, 0.0, 0.0});
      if (out) *out = s;
      return 1;
    }
    if ((c0 & c1) != 0) {
      emit(MGLtbCohenSutherlandStep{c0, c1, MGLTB_CS_REJECT, -1, 0, 0.0, 0.0});
      return 0;
    }
    const int e = c0 ? 0 : 1;
    const unsigned code = e ? c1 : c0;
    const unsigned boundary = code & (~code + 1u);  // lowest set bit: left, right, bottom, top
    double& xe = e ? s.x1 : s.x0;
    double& ye = e ? s.y1 : s.y0;
    const double xo = e ? s.x0 : s.x1;
    const double yo = e ? s.y0 : s.y1;
    // The other end point lies inside this boundary (else code0 AND code1 != 0), so the
    // denominators below are nonzero.
    if (boundary == MGLTB_CODE_LEFT || boundary == MGLTB_CODE_RIGHT) {
      const double xb = boundary == MGLTB_CODE_LEFT ? w.xmin : w.xmax;
      ye = ye + (yo - ye) * (xb - xe) / (xo - xe);
      xe = xb;
    } else {
      const double yb = boundary == MGLTB_CODE_BOTTOM ? w.ymin : w.ymax;
      xe = xe + (xo - xe) * (yb - ye) / (yo - ye);
      ye = yb;
    }
    emit(MGLtbCohenSutherlandStep{c0, c1, MGLTB_CS_CLIP, e, boundary, xe, ye});
  }
  emit(MGLtbCohenSutherlandStep{region_code(w, s.x0, s.y0), region_code(w, s.x1, s.y1), MGLTB_CS_REJECT, -1, 0,
                                0.0, 0.0});
  return 0;
}

namespace {

unsigned icode(const MGLtbIRect& w, int x, int y) {
  return region_code(MGLtbRect{double(w.xmin), double(w.ymin), double(w.xmax), double(w.ymax)}, x, y);
}

struct IPoint {
  int x, y;
  bool operator==(const IPoint&) const = default;
};

// The textbook's midpoint, (x1 + x2) / 2 in C integer division: it truncates toward
// zero, which is how its table gets (-2, 18) from (-10, 20) and (5, 17).
IPoint midpoint(IPoint a, IPoint b) {
  return {static_cast<int>((std::int64_t{a.x} + b.x) / 2), static_cast<int>((std::int64_t{a.y} + b.y) / 2)};
}

bool on_violated_boundary(const MGLtbIRect& w, IPoint m, unsigned outside_code) {
  return ((outside_code & MGLTB_CODE_LEFT) && m.x == w.xmin) || ((outside_code & MGLTB_CODE_RIGHT) && m.x == w.xmax) ||
         ((outside_code & MGLTB_CODE_BOTTOM) && m.y == w.ymin) || ((outside_code & MGLTB_CODE_TOP) && m.y == w.ymax);
}

}  // namespace

// The visible integer point farthest from the visible end `in` towards the invisible
// end `out`. The rows name the segment in the textbook's (P, Q) order: for the far end
// (P visible, Q outside) P = in; for the near end (P outside, Q visible) P = out.
template <class Emit>
IPoint bisect_to_boundary(const MGLtbIRect& w, IPoint in, IPoint out, bool in_is_p, Emit&& emit) {
  const unsigned out_code = icode(w, out.x, out.y);
  for (;;) {
    const IPoint p = in_is_p ? in : out;
    const IPoint q = in_is_p ? out : in;
    const IPoint m = midpoint(p, q);
    const auto row = [&](int action) { emit(MGLtbMidpointStep{p.x, p.y, q.x, q.y, m.x, m.y, action}); };
    if (m == p || m == q) {
      row(MGLTB_MID_ADJACENT);
      return in;
    }
    const bool visible = icode(w, m.x, m.y) == 0;
    if (visible && on_violated_boundary(w, m, out_code)) {
      row(MGLTB_MID_SUCCESS);
      return m;
    }
    // A visible midpoint replaces the visible end, an invisible one the invisible end.
    const bool replaces_p = visible == in_is_p;
    row(replaces_p ? MGLTB_MID_SECOND_HALF : MGLTB_MID_FIRST_HALF);
    (visible ? in : out) = m;
  }
}

template <class Emit>
int midpoint_clip(const MGLtbIRect& w, const MGLtbISegment& seg, MGLtbISegment* result, Emit&& emit) {
  IPoint p{seg.x0, seg.y0};
  IPoint q{seg.x1, seg.y1};
  const unsigned cp = icode(w, p.x, p.y);
  const unsigned cq = icode(w, q.x, q.y);
  if ((cp | cq) == 0) {
    if (result) *result = seg;
    return 1;
  }
  if ((cp & cq) != 0) return 0;

  // A visible point of the segment to start both searches from, with the half towards
  // P saved for the near end.
  IPoint near_p = p;  // the P end of the saved half
  IPoint visible = p;
  if (cp != 0 && cq != 0) {
    for (;;) {
      const IPoint m = midpoint(p, q);
      const auto row = [&](int action) { emit(MGLtbMidpointStep{p.x, p.y, q.x, q.y, m.x, m.y, action}); };
      const unsigned ap = icode(w, p.x, p.y);
      const unsigned aq = icode(w, q.x, q.y);
      if ((ap & aq) != 0 || m == p || m == q) {
        row(MGLTB_MID_INVISIBLE);
        return 0;
      }
      const unsigned cm = icode(w, m.x, m.y);
      if (cm == 0) {
        row(MGLTB_MID_SAVE_FIRST_HALF);
        near_p = p;
        visible = m;
        break;
      }
      // m is outside some boundary; the visible part, if any, lies towards the end that
      // is inside it. The ends cannot both be inside it (m lies between them), and if
      // two of m's boundaries point to different halves nothing is visible.
      int side = 0;  // -1: towards P, +1: towards Q
      bool contradiction = false;
      for (unsigned bit = 1; bit <= MGLTB_CODE_TOP; bit <<= 1) {
        if (!(cm & bit)) continue;
        const int s = (ap & bit) ? +1 : -1;
        if (side != 0 && s != side) contradiction = true;
        side = s;
      }
      if (contradiction) {
        row(MGLTB_MID_INVISIBLE);
        return 0;
      }
      row(side > 0 ? MGLTB_MID_SECOND_HALF : MGLTB_MID_FIRST_HALF);
      (side > 0 ? p : q) = m;
    }
  } else if (cp != 0) {
    visible = q;
  }

  const IPoint far_end = cq == 0 ? IPoint{seg.x1, seg.y1} : bisect_to_boundary(w, visible, IPoint{seg.x1, seg.y1}, true, emit);
  const IPoint near_end = cp == 0 ? IPoint{seg.x0, seg.y0} : bisect_to_boundary(w, visible, near_p, false, emit);
  if (result) *result = MGLtbISegment{near_end.x, near_end.y, far_end.x, far_end.y};
  return 1;
}

}  // namespace mgl::textbook

using namespace mgl::textbook;

namespace {

bool valid_rect(const MGLtbRect* w) {
  return w && in_limit(w->xmin) && in_limit(w->ymin) && in_limit(w->xmax) && in_limit(w->ymax) && w->xmin <= w->xmax &&
         w->ymin <= w->ymax;
}

bool valid_irect(const MGLtbIRect* w) {
  return w && in_limit(w->xmin) && in_limit(w->ymin) && in_limit(w->xmax) && in_limit(w->ymax) && w->xmin <= w->xmax &&
         w->ymin <= w->ymax;
}

bool valid_segment(const MGLtbSegment* s) {
  return s && in_limit(s->x0) && in_limit(s->y0) && in_limit(s->x1) && in_limit(s->y1);
}

bool valid_isegment(const MGLtbISegment* s) {
  return s && in_limit(s->x0) && in_limit(s->y0) && in_limit(s->x1) && in_limit(s->y1);
}

bool finite_rect(const MGLtbRect* r) {
  return r && std::isfinite(r->xmin) && std::isfinite(r->ymin) && std::isfinite(r->xmax) && std::isfinite(r->ymax);
}

}  // namespace

extern "C" {

MGLTB_API int mgltbWindowToViewport(const MGLtbRect* window, const MGLtbRect* viewport, MGLtbWindowViewport* out) {
  if (!finite_rect(window) || !finite_rect(viewport) || !out) return 0;
  const double ww = window->xmax - window->xmin;
  const double wh = window->ymax - window->ymin;
  if (ww == 0.0 || wh == 0.0) return 0;
  MGLtbWindowViewport map{};
  map.sx = (viewport->xmax - viewport->xmin) / ww;
  map.sy = (viewport->ymax - viewport->ymin) / wh;
  map.tx = viewport->xmin - window->xmin * map.sx;
  map.ty = viewport->ymin - window->ymin * map.sy;
  map.xwmin = window->xmin;
  map.ywmin = window->ymin;
  map.xvmin = viewport->xmin;
  map.yvmin = viewport->ymin;
  *out = map;
  return 1;
}

MGLTB_API MGLtbVec2 mgltbMapPoint(const MGLtbWindowViewport* map, MGLtbVec2 p) {
  if (!map) return MGLtbVec2{0.0, 0.0};
  return MGLtbVec2{map->xvmin + (p.x - map->xwmin) * map->sx, map->yvmin + (p.y - map->ywmin) * map->sy};
}

MGLTB_API unsigned mgltbRegionCode(const MGLtbRect* window, double x, double y) {
  return window ? region_code(*window, x, y) : 0u;
}

MGLTB_API int mgltbClipPoint(const MGLtbRect* window, double x, double y) {
  if (!window) return -1;
  return region_code(*window, x, y) == 0 ? 1 : 0;
}

MGLTB_API int mgltbClipLineCohenSutherland(const MGLtbRect* window, const MGLtbSegment* in, MGLtbSegment* out) {
  if (!valid_rect(window) || !valid_segment(in)) return -1;
  return cohen_sutherland(*window, *in, out, [](const MGLtbCohenSutherlandStep&) {});
}

MGLTB_API int mgltbClipLineCohenSutherlandTrace(const MGLtbRect* window, const MGLtbSegment* in,
                                                MGLtbCohenSutherlandStep* steps, int capacity) {
  if (!valid_rect(window) || !valid_segment(in) || !valid_buffer(steps, capacity)) return -1;
  Sink<MGLtbCohenSutherlandStep> sink(steps, capacity);
  cohen_sutherland(*window, *in, nullptr, [&](const MGLtbCohenSutherlandStep& s) { sink.push(s); });
  return sink.result();
}

MGLTB_API int mgltbClipLineMidpoint(const MGLtbIRect* window, const MGLtbISegment* in, MGLtbISegment* out) {
  if (!valid_irect(window) || !valid_isegment(in)) return -1;
  return midpoint_clip(*window, *in, out, [](const MGLtbMidpointStep&) {});
}

MGLTB_API int mgltbClipLineMidpointTrace(const MGLtbIRect* window, const MGLtbISegment* in, MGLtbMidpointStep* steps,
                                         int capacity) {
  if (!valid_irect(window) || !valid_isegment(in) || !valid_buffer(steps, capacity)) return -1;
  Sink<MGLtbMidpointStep> sink(steps, capacity);
  midpoint_clip(*window, *in, nullptr, [&](const MGLtbMidpointStep& s) { sink.push(s); });
  return sink.result();
}

}  // extern "C"
