// The textbook's 2D viewing: its window-to-viewport example, point clipping, its three
// Cohen-Sutherland examples and its midpoint-subdivision table, reproduced exactly; then
// properties over random segments (Cohen-Sutherland against a parametric clipper, the
// midpoint clipper against Cohen-Sutherland).
#include "test_util.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

using tbtest::collect;

TEST_CASE("Window to viewport: the textbook's example", "[textbook][viewport]") {
  // Window (2,3)-(6,8) onto viewport (1,2)-(4,5): sx = (4-1)/(6-2) = 3/4,
  // sy = (5-2)/(8-3) = 3/5.
  const MGLtbRect window{2, 3, 6, 8};
  const MGLtbRect viewport{1, 2, 4, 5};
  MGLtbWindowViewport map{};
  REQUIRE(mgltbWindowToViewport(&window, &viewport, &map) == 1);
  CHECK(map.sx == 3.0 / 4.0);
  CHECK(map.sy == 3.0 / 5.0);
  CHECK(map.tx == 1.0 - 2.0 * 0.75);
  CHECK(map.ty == 2.0 - 3.0 * (3.0 / 5.0));
  // Corners onto corners, the centre onto the centre: "the same relative placement".
  const auto at = [&](double x, double y) { return mgltbMapPoint(&map, MGLtbVec2{x, y}); };
  CHECK(at(2, 3).x == 1.0);
  CHECK(at(2, 3).y == 2.0);
  CHECK(at(6, 8).x == 4.0);
  CHECK(at(6, 8).y == Approx(5.0).epsilon(1e-15));
  CHECK(at(4, 5.5).x == 2.5);
  CHECK(at(4, 5.5).y == Approx(3.5).epsilon(1e-15));
  // The two forms of the map agree.
  for (double x : {2.0, 3.3, 6.0, 10.0})
    for (double y : {3.0, 4.1, 8.0, -1.0}) {
      CHECK(at(x, y).x == Approx(map.sx * x + map.tx).margin(1e-12));
      CHECK(at(x, y).y == Approx(map.sy * y + map.ty).margin(1e-12));
    }
}

TEST_CASE("GL's viewport transformation is a window-to-viewport map from NDC", "[textbook][viewport]") {
  // GL 1.5 § 2.11.1: xw = (px / 2) xd + ox with ox = x + w/2, px = w: the window
  // (-1,-1)-(1,1) of normalized device coordinates onto the viewport rectangle.
  const MGLtbRect ndc{-1, -1, 1, 1};
  const int x = 40, y = 80, w = 120, h = 120;
  const MGLtbRect viewport{double(x), double(y), double(x + w), double(y + h)};
  MGLtbWindowViewport map{};
  REQUIRE(mgltbWindowToViewport(&ndc, &viewport, &map) == 1);
  CHECK(map.sx == w / 2.0);
  CHECK(map.tx == x + w / 2.0);
  CHECK(map.sy == h / 2.0);
  CHECK(map.ty == y + h / 2.0);
  const MGLtbRect flat{0, 0, 0, 1};
  CHECK(mgltbWindowToViewport(&flat, &viewport, &map) == 0);
  CHECK(mgltbWindowToViewport(nullptr, &viewport, &map) == 0);
}

TEST_CASE("Point clipping and region codes", "[textbook][clip]") {
  const MGLtbRect w{5, 5, 20, 15};
  CHECK(mgltbClipPoint(&w, 5, 5) == 1);  // the boundary is inside
  CHECK(mgltbClipPoint(&w, 20, 15) == 1);
  CHECK(mgltbClipPoint(&w, 12, 10) == 1);
  CHECK(mgltbClipPoint(&w, 4.999, 10) == 0);
  CHECK(mgltbClipPoint(&w, 12, 15.001) == 0);
  CHECK(mgltbClipPoint(nullptr, 0, 0) == -1);
  CHECK(mgltbRegionCode(&w, 3, 7) == 0x1);   // 0001
  CHECK(mgltbRegionCode(&w, 15, 20) == 0x8); // 1000
  CHECK(mgltbRegionCode(&w, 25, 2) == (MGLTB_CODE_RIGHT | MGLTB_CODE_BOTTOM));
  CHECK(mgltbRegionCode(&w, 0, 30) == (MGLTB_CODE_LEFT | MGLTB_CODE_TOP));
}

namespace {

std::vector<MGLtbCohenSutherlandStep> cs_trace(const MGLtbRect& w, const MGLtbSegment& s) {
  return collect<MGLtbCohenSutherlandStep>(
      [&](MGLtbCohenSutherlandStep* b, int c) { return mgltbClipLineCohenSutherlandTrace(&w, &s, b, c); });
}

}  // namespace

TEST_CASE("Cohen-Sutherland: the textbook's first example, totally visible", "[textbook][clip]") {
  // Window A(5,5) B(15,5) C(15,20) D(5,20); P(7,7), Q(12,18): both codes 0000.
  const MGLtbRect w{5, 5, 15, 20};
  const MGLtbSegment pq{7, 7, 12, 18};
  MGLtbSegment out{};
  REQUIRE(mgltbClipLineCohenSutherland(&w, &pq, &out) == 1);
  CHECK((out.x0 == 7 && out.y0 == 7 && out.x1 == 12 && out.y1 == 18));
  const auto trace = cs_trace(w, pq);
  REQUIRE(trace.size() == 1);
  CHECK(trace[0].code0 == 0);
  CHECK(trace[0].code1 == 0);
  CHECK(trace[0].action == MGLTB_CS_ACCEPT);
}

TEST_CASE("Cohen-Sutherland: the textbook's second example, totally invisible", "[textbook][clip]") {
  // P(3,10), Q(3,20): codes 0001 and 0001, logical AND 0001.
  const MGLtbRect w{5, 5, 15, 20};
  const MGLtbSegment pq{3, 10, 3, 20};
  MGLtbSegment out{-1, -1, -1, -1};
  REQUIRE(mgltbClipLineCohenSutherland(&w, &pq, &out) == 0);
  CHECK(out.x0 == -1);  // untouched
  const auto trace = cs_trace(w, pq);
  REQUIRE(trace.size() == 1);
  CHECK(trace[0].code0 == 0x1);
  CHECK(trace[0].code1 == 0x1);
  CHECK((trace[0].code0 & trace[0].code1) == 0x1);
  CHECK(trace[0].action == MGLTB_CS_REJECT);
}

TEST_CASE("Cohen-Sutherland: the textbook's third example, partially visible", "[textbook][clip]") {
  // Window A(5,5) B(20,5) C(20,15) D(5,15); P(3,7), Q(15,20): codes 0001 and 1000, AND
  // 0000. The line 13x - 12y = -45 meets x = 5 at y = 110/12 = 9.16 (accepted) and
  // y = 15 at x = 135/13 = 10.38 (accepted); x = 20 at y = 305/12 = 25.41 and y = 5 at
  // x = 15/13 = 1.15 are outside. Visible: (5, 9) to (10, 15), rounded.
  const MGLtbRect w{5, 5, 20, 15};
  const MGLtbSegment pq{3, 7, 15, 20};
  MGLtbSegment out{};
  REQUIRE(mgltbClipLineCohenSutherland(&w, &pq, &out) == 1);
  CHECK(out.x0 == 5.0);
  CHECK(out.y0 == Approx(110.0 / 12.0).epsilon(1e-14));
  CHECK(out.x1 == Approx(135.0 / 13.0).epsilon(1e-14));
  CHECK(out.y1 == 15.0);
  CHECK(std::lround(out.x0) == 5);
  CHECK(std::lround(out.y0) == 9);
  CHECK(std::lround(out.x1) == 10);
  CHECK(std::lround(out.y1) == 15);
  CHECK(13 * out.x0 - 12 * out.y0 == Approx(-45).epsilon(1e-13));
  CHECK(13 * out.x1 - 12 * out.y1 == Approx(-45).epsilon(1e-13));
  // The other two intersections the textbook rejects.
  CHECK(mgltbClipPoint(&w, 20, 305.0 / 12.0) == 0);
  CHECK(mgltbClipPoint(&w, 15.0 / 13.0, 5) == 0);

  const auto trace = cs_trace(w, pq);
  REQUIRE(trace.size() == 3);
  CHECK(trace[0].code0 == 0x1);
  CHECK(trace[0].code1 == 0x8);
  CHECK((trace[0].code0 & trace[0].code1) == 0);
  CHECK(trace[0].action == MGLTB_CS_CLIP);
  CHECK(trace[0].endpoint == 0);
  CHECK(trace[0].boundary == MGLTB_CODE_LEFT);
  CHECK(trace[1].code0 == 0);
  CHECK(trace[1].code1 == 0x8);
  CHECK(trace[1].endpoint == 1);
  CHECK(trace[1].boundary == MGLTB_CODE_TOP);
  CHECK(trace[2].action == MGLTB_CS_ACCEPT);
}

namespace {

// Liang-Barsky in long double: the parametric clipper GL's own line clipping resembles.
bool parametric_clip(const MGLtbRect& w, const MGLtbSegment& s, long double& t0, long double& t1) {
  t0 = 0;
  t1 = 1;
  const long double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  const long double p[4] = {-dx, dx, -dy, dy};
  const long double q[4] = {s.x0 - w.xmin, w.xmax - s.x0, s.y0 - w.ymin, w.ymax - s.y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const long double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

}  // namespace

TEST_CASE("Cohen-Sutherland against a parametric clipper on random segments", "[textbook][clip]") {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> coord(-30, 50);
  int visible = 0, invisible = 0, degenerate = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    int a = coord(rng), b = coord(rng), c = coord(rng), d = coord(rng);
    const MGLtbRect w{double(std::min(a, b)), double(std::min(c, d)), double(std::max(a, b) + 1),
                      double(std::max(c, d) + 1)};
    const MGLtbSegment s{double(coord(rng)), double(coord(rng)), double(coord(rng)), double(coord(rng))};
    CAPTURE(w.xmin, w.ymin, w.xmax, w.ymax, s.x0, s.y0, s.x1, s.y1);
    long double t0, t1;
    const bool expect = parametric_clip(w, s, t0, t1);
    MGLtbSegment out{};
    const int got = mgltbClipLineCohenSutherland(&w, &s, &out);
    REQUIRE(got >= 0);
    if (expect && t1 - t0 < 1e-9L) {
      ++degenerate;  // touches a corner: either answer is a rounding away
      continue;
    }
    REQUIRE(got == (expect ? 1 : 0));
    if (!got) {
      ++invisible;
      continue;
    }
    ++visible;
    const long double ex0 = s.x0 + t0 * (s.x1 - s.x0), ey0 = s.y0 + t0 * (s.y1 - s.y0);
    const long double ex1 = s.x0 + t1 * (s.x1 - s.x0), ey1 = s.y0 + t1 * (s.y1 - s.y0);
    CHECK(std::fabs(out.x0 - ex0) < 1e-9L);
    CHECK(std::fabs(out.y0 - ey0) < 1e-9L);
    CHECK(std::fabs(out.x1 - ex1) < 1e-9L);
    CHECK(std::fabs(out.y1 - ey1) < 1e-9L);
    for (const auto& [x, y, ox, oy] : {std::tuple{out.x0, out.y0, s.x0, s.y0}, std::tuple{out.x1, out.y1, s.x1, s.y1}}) {
      // Inside the window, and either the original end point or on the boundary.
      CHECK(mgltbClipPoint(&w, x, y) == 1);
      const bool moved = x != ox || y != oy;
      if (moved) CHECK((x == w.xmin || x == w.xmax || y == w.ymin || y == w.ymax));
      // On the original line.
      const double cross = (s.x1 - s.x0) * (y - s.y0) - (s.y1 - s.y0) * (x - s.x0);
      CHECK(std::fabs(cross) < 1e-9 * (1 + std::hypot(s.x1 - s.x0, s.y1 - s.y0)));
    }
  }
  WARN("Cohen-Sutherland vs parametric: " << visible << " visible, " << invisible << " invisible, " << degenerate
                                          << " touching a corner (not compared)");
}

namespace {

std::vector<MGLtbMidpointStep> midpoint_trace(const MGLtbIRect& w, const MGLtbISegment& s) {
  return collect<MGLtbMidpointStep>(
      [&](MGLtbMidpointStep* b, int c) { return mgltbClipLineMidpointTrace(&w, &s, b, c); });
}

}  // namespace

TEST_CASE("Midpoint subdivision reproduces the textbook's table", "[textbook][clip][midpoint]") {
  // Window (0,0)-(40,40) (the textbook writes C(40,0) for C(40,40)); P(-10,20), Q(50,10):
  // codes 0001 and 0010, AND 0000.
  //   P         Q         Pm        Comment
  //   (-10,20)  (50,10)   (20,15)   Save PPm and continue with PmQ
  //   (20,15)   (50,10)   (35,12)   Continue with PmQ, as PPm is totally visible
  //   (35,12)   (50,10)   (42,11)   Continue with PPm, as PmQ is totally invisible
  //   (35,12)   (42,11)   (38,11)   Continue with PmQ
  //   (38,11)   (42,11)   (40,11)   Success: the intersection with the right edge
  //   (-10,20)  (20,15)   (5,17)    Recall saved PPm, continue with PPm, as PmQ is totally visible
  //   (-10,20)  (5,17)    (-2,18)   Continue with PmQ, as PPm is totally invisible
  //   (-2,18)   (5,17)    (1,17)    Continue with PPm, as PmQ is totally visible
  //   (-2,18)   (1,17)    (0,17)    Success: the intersection with the left edge
  // Visible: (0,17) to (40,11).
  const MGLtbIRect w{0, 0, 40, 40};
  const MGLtbISegment pq{-10, 20, 50, 10};
  const int expected[9][7] = {
      {-10, 20, 50, 10, 20, 15, MGLTB_MID_SAVE_FIRST_HALF}, {20, 15, 50, 10, 35, 12, MGLTB_MID_SECOND_HALF},
      {35, 12, 50, 10, 42, 11, MGLTB_MID_FIRST_HALF},       {35, 12, 42, 11, 38, 11, MGLTB_MID_SECOND_HALF},
      {38, 11, 42, 11, 40, 11, MGLTB_MID_SUCCESS},          {-10, 20, 20, 15, 5, 17, MGLTB_MID_FIRST_HALF},
      {-10, 20, 5, 17, -2, 18, MGLTB_MID_SECOND_HALF},      {-2, 18, 5, 17, 1, 17, MGLTB_MID_FIRST_HALF},
      {-2, 18, 1, 17, 0, 17, MGLTB_MID_SUCCESS},
  };
  const auto trace = midpoint_trace(w, pq);
  REQUIRE(trace.size() == 9);
  for (std::size_t i = 0; i < trace.size(); ++i) {
    CAPTURE(i);
    const MGLtbMidpointStep& s = trace[i];
    CHECK(s.px == expected[i][0]);
    CHECK(s.py == expected[i][1]);
    CHECK(s.qx == expected[i][2]);
    CHECK(s.qy == expected[i][3]);
    CHECK(s.mx == expected[i][4]);
    CHECK(s.my == expected[i][5]);
    CHECK(s.action == expected[i][6]);
  }
  MGLtbISegment out{};
  REQUIRE(mgltbClipLineMidpoint(&w, &pq, &out) == 1);
  CHECK((out.x0 == 0 && out.y0 == 17 && out.x1 == 40 && out.y1 == 11));
  // The exact intersections: y = 20 - 10/60 * 10 = 18.33 at x = 0 and 11.67 at x = 40;
  // the integer procedure lands within a pixel of them.
  const MGLtbRect wd{0, 0, 40, 40};
  const MGLtbSegment pqd{-10, 20, 50, 10};
  MGLtbSegment exact{};
  REQUIRE(mgltbClipLineCohenSutherland(&wd, &pqd, &exact) == 1);
  CHECK(exact.y0 == Approx(55.0 / 3.0));
  CHECK(exact.y1 == Approx(35.0 / 3.0));
}

TEST_CASE("Midpoint subdivision: trivial cases and the API", "[textbook][clip][midpoint]") {
  const MGLtbIRect w{0, 0, 40, 40};
  MGLtbISegment out{};
  const MGLtbISegment inside{1, 2, 30, 39};
  CHECK(mgltbClipLineMidpoint(&w, &inside, &out) == 1);
  CHECK((out.x0 == 1 && out.y0 == 2 && out.x1 == 30 && out.y1 == 39));
  CHECK(mgltbClipLineMidpointTrace(&w, &inside, nullptr, 0) == 0);  // no subdivision needed
  const MGLtbISegment left{-5, 0, -1, 40};
  CHECK(mgltbClipLineMidpoint(&w, &left, &out) == 0);
  const MGLtbISegment corner_miss{-10, 45, 10, 65};  // passes 15 units outside the top-left corner
  CHECK(mgltbClipLineMidpoint(&w, &corner_miss, &out) == 0);
  const MGLtbIRect bad{5, 0, 4, 10};
  CHECK(mgltbClipLineMidpoint(&bad, &inside, &out) == -1);
  CHECK(mgltbClipLineMidpoint(&w, nullptr, &out) == -1);
}

namespace {

// How far the segment passes outside the window: the least margin by which the window
// must grow for the segment to touch it (0 if it already does), to 1/1024.
double miss_distance(const MGLtbRect& w, const MGLtbSegment& s) {
  MGLtbSegment out{};
  if (mgltbClipLineCohenSutherland(&w, &s, &out) == 1) return 0.0;
  double lo = 0.0, hi = 64.0;
  while (hi - lo > 1.0 / 1024) {
    const double e = (lo + hi) / 2;
    const MGLtbRect grown{w.xmin - e, w.ymin - e, w.xmax + e, w.ymax + e};
    (mgltbClipLineCohenSutherland(&grown, &s, &out) == 1 ? hi : lo) = e;
  }
  return hi;
}

}  // namespace

TEST_CASE("Midpoint subdivision against Cohen-Sutherland on random segments", "[textbook][clip][midpoint]") {
  // The integer procedure truncates every midpoint toward zero, so the points it finds
  // wander off the line by up to about a pixel: it can accept a segment that passes just
  // outside the window, reject one that just grazes it, and, where the line meets the
  // boundary at a shallow angle, end several pixels along the boundary from the exact
  // intersection (a sideways error of a fraction of a pixel, divided by the sine of the
  // crossing angle). These are properties of the procedure, reported here, not limits
  // it must meet; what must hold is that every end point it returns is visible.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> coord(-60, 100);
  const MGLtbIRect w{0, 0, 40, 40};
  const MGLtbRect wd{0, 0, 40, 40};
  double worst_end = 0, worst_off_line = 0, worst_false_accept = 0, worst_false_reject = 0;
  int both_visible = 0, both_invisible = 0, false_accepts = 0, false_rejects = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const MGLtbISegment s{coord(rng), coord(rng), coord(rng), coord(rng)};
    CAPTURE(s.x0, s.y0, s.x1, s.y1);
    const MGLtbSegment sd{double(s.x0), double(s.y0), double(s.x1), double(s.y1)};
    MGLtbSegment exact{};
    const int cs = mgltbClipLineCohenSutherland(&wd, &sd, &exact);
    MGLtbISegment got{};
    const int mid = mgltbClipLineMidpoint(&w, &s, &got);
    REQUIRE(mid >= 0);
    if (mid) {
      // Whatever it returns is visible.
      CHECK(mgltbRegionCode(&wd, got.x0, got.y0) == 0);
      CHECK(mgltbRegionCode(&wd, got.x1, got.y1) == 0);
    }
    if (mid && cs) {
      ++both_visible;
      worst_end = std::max({worst_end, std::hypot(got.x0 - exact.x0, got.y0 - exact.y0),
                            std::hypot(got.x1 - exact.x1, got.y1 - exact.y1)});
      const double dx = sd.x1 - sd.x0, dy = sd.y1 - sd.y0, length = std::hypot(dx, dy);
      for (const auto& [x, y] : {std::pair{got.x0, got.y0}, std::pair{got.x1, got.y1}})
        worst_off_line = std::max(worst_off_line, std::fabs(dx * (y - sd.y0) - dy * (x - sd.x0)) / length);
    } else if (mid) {
      ++false_accepts;
      worst_false_accept = std::max(worst_false_accept, miss_distance(wd, sd));
    } else if (cs) {
      ++false_rejects;
      worst_false_reject = std::max(worst_false_reject, std::hypot(exact.x1 - exact.x0, exact.y1 - exact.y0));
    } else {
      ++both_invisible;
    }
  }
  WARN("midpoint vs Cohen-Sutherland over 20000 segments: " << both_visible << " visible to both (end points up to "
       << worst_off_line << " off the line, up to " << worst_end << " from the exact ones), " << both_invisible << " invisible to both, " << false_accepts
       << " accepted though they miss by up to " << worst_false_accept << ", " << false_rejects
       << " rejected though up to " << worst_false_reject << " long inside");
}
