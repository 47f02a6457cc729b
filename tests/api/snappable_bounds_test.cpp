// Setup's whole-triangle bounds and sub-pixel cull (setup/fixed_point.hpp): the SSE2
// path that every x86-64 build runs and the scalar path of other targets must give the
// same answer (snappable or not; then the bounds and whether a pixel centre may be
// inside), over random triangles of every size and position and over extreme corners:
// NaN, infinities, the limits of snapping (1e6) and of the exact test (8192), halves,
// signed zeros and denormals.
#include "setup/fixed_point.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <random>
#include <vector>

using namespace mgl;
using namespace mgl::setup;

namespace {

struct Answer {
  bool snappable = false;
  raster::Rect bounds{0, 0, 0, 0};
  bool may_hold_centre = false;
  bool operator==(const Answer& o) const {
    return snappable == o.snappable &&
           (!snappable || (may_hold_centre == o.may_hold_centre && bounds.x0 == o.bounds.x0 &&
                           bounds.y0 == o.bounds.y0 && bounds.x1 == o.bounds.x1 && bounds.y1 == o.bounds.y1));
  }
};

WindowVertex corner(float x, float y) {
  WindowVertex v{};
  v.x = x;
  v.y_down = y;
  return v;
}

template <typename F>
Answer ask(F f, const WindowVertex (&v)[3], int height) {
  Answer a;
  a.snappable = f(v[0], v[1], v[2], height, a.bounds, a.may_hold_centre);
  return a;
}

#if defined(__x86_64__) && defined(__SSE2__)
// Both paths on one triangle; the count of disagreements (the first few reported).
int disagreements(const WindowVertex (&v)[3], int height) {
  static int reported = 0;
  const Answer s = ask(snappable_bounds_scalar, v, height), q = ask(snappable_bounds_sse2, v, height);
  if (s == q) return 0;
  if (++reported > 8) return 1;
  UNSCOPED_INFO(std::setprecision(9) << "corners (" << v[0].x << ", " << v[0].y_down << ") (" << v[1].x << ", " << v[1].y_down << ") ("
                            << v[2].x << ", " << v[2].y_down << "): scalar " << s.snappable << " "
                            << s.may_hold_centre << " [" << s.bounds.x0 << ", " << s.bounds.y0 << ", " << s.bounds.x1
                            << ", " << s.bounds.y1 << "], sse2 " << q.snappable << " " << q.may_hold_centre << " ["
                            << q.bounds.x0 << ", " << q.bounds.y0 << ", " << q.bounds.x1 << ", " << q.bounds.y1 << "]");
  return 1;
}
#endif

}  // namespace

TEST_CASE("snappable bounds: the scalar path gives the SSE2 path's answers", "[setup]") {
#if !(defined(__x86_64__) && defined(__SSE2__))
  WARN("no SSE2 path on this target: nothing to compare");
#else
  std::mt19937 rng(20261224);
  const auto uniform = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
  constexpr float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> extremes = {0.0f,         -0.0f,        0.5f,        -0.5f,       1.0f,
                                       0.49999997f,  0.50000006f,  1.5f,        255.5f,      256.0f,
                                       511.99998f,   8191.5f,      8191.999f,   8192.0f,     -8192.0f,
                                       8192.001f,    -8191.999f,   999999.94f,  1.0e6f,      -1.0e6f,
                                       -999999.94f,  1.0e7f,       3.0e38f,     -3.0e38f,    inf,
                                       -inf,         nan,          -nan,        1.0e-40f,    -1.0e-40f,
                                       2147483520.0f, -2147483648.0f, 16777216.0f, 0.00390625f, 0.50390625f};
  int bad = 0, snapped = 0, culled = 0;
  // Random triangles: a corner anywhere within a scale (a pixel to far beyond the
  // snappable range), the others near it (sub-pixel meshes) or anywhere.
  const float scales[] = {4.0f, 600.0f, 2000.0f, 9000.0f, 1.2e6f};
  for (int i = 0; i < 200000; ++i) {
    const float scale = scales[i % 5];
    const float spread = (i / 5) % 3 == 0 ? 0.75f : (i / 5) % 3 == 1 ? 4.0f : scale;
    const float x = uniform(-scale, scale), y = uniform(-scale, scale);
    const WindowVertex v[3] = {corner(x, y), corner(x + uniform(-spread, spread), y + uniform(-spread, spread)),
                               corner(x + uniform(-spread, spread), y + uniform(-spread, spread))};
    bad += disagreements(v, 1080);
    Answer a = ask(snappable_bounds_sse2, v, 1080);
    snapped += a.snappable;
    culled += a.snappable && !a.may_hold_centre;
  }
  // Every pair of extreme values in each coordinate, beside an ordinary corner.
  for (const float p : extremes)
    for (const float q : extremes) {
      const WindowVertex v[3] = {corner(p, q), corner(q + 0.25f, 3.0f), corner(10.0f, p * 0.5f)};
      bad += disagreements(v, 512);
      const WindowVertex w[3] = {corner(p, p), corner(q, q), corner(p, q)};
      bad += disagreements(w, 512);
    }
  // Sub-pixel triangles at every 1/64 offset around the pixel-centre grid (the widened
  // test's edges), at a small and a large coordinate.
  for (const float base : {0.0f, 7000.0f, 8191.0f})
    for (int i = 0; i < 64; ++i)
      for (int j = 0; j < 64; ++j) {
        const float x = base + static_cast<float>(i) / 64.0f, y = base + static_cast<float>(j) / 64.0f;
        const WindowVertex v[3] = {corner(x, y), corner(x + 0.1f, y), corner(x, y + 0.1f)};
        bad += disagreements(v, 1024);
      }
  CHECK(bad == 0);
  // The random triangles reach both outcomes of the cull and of snapping.
  CHECK(snapped > 100000);
  CHECK(culled > 10000);
  CHECK(snapped < 200000);
#endif
}
