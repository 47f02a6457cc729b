// The textbook algorithms beside GL: the same lines, polygons and points rendered by
// miniGL and by Mesa (llvmpipe) in this run, through the scenes of textbook_scenes.cpp,
// and compared pixel for pixel with what the textbook API computes.
#include "harness.hpp"
#include "test_util.hpp"
#include "textbook_cases.hpp"

#include <cmath>
#include <map>
#include <sstream>

using mgl::harness::Image;
using mgl::harness::Side;
using tbtest::PixelSet;

namespace {

const char* name(Side side) { return side == Side::minigl ? "miniGL" : "Mesa"; }

Image render(Side side, const char* scene, unsigned batch) {
  mgl::harness::SceneParams params;
  params.width = tbcase::kImage;
  params.height = tbcase::kImage;
  params.seed = batch;
  Image image;
  REQUIRE(mgl::harness::render(side, scene, params, mgl::harness::RenderConfig{}, image));
  REQUIRE(image.gl_error == 0);
  return image;
}

// Pixels drawn white over the black background.
PixelSet coverage(const Image& image) {
  PixelSet s;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
      if (p[0] | p[1] | p[2]) s.insert({x, y});
    }
  return s;
}

PixelSet within(const PixelSet& s, int x0, int y0, int size) {
  PixelSet out;
  for (const auto& p : s)
    if (p.first >= x0 && p.first < x0 + size && p.second >= y0 && p.second < y0 + size) out.insert(p);
  return out;
}

std::vector<MGLtbVec2> window_coords(const tbcase::Polygon& poly) {
  std::vector<MGLtbVec2> v;
  for (tbcase::QVertex q : poly) v.push_back({tbcase::to_window(q.qx), tbcase::to_window(q.qy)});
  return v;
}

std::vector<MGLtbBresenhamStep> collect_bresenham_table(const tbcase::Line& l) {
  return tbtest::collect<MGLtbBresenhamStep>(
      [&](MGLtbBresenhamStep* b, int c) { return mgltbLineBresenhamTable(l.x0, l.y0, l.x1, l.y1, b, c); });
}

std::string describe(const PixelSet& s) {
  std::ostringstream out;
  for (const auto& [x, y] : s) out << " (" << x << "," << y << ")";
  return out.str();
}

}  // namespace

TEST_CASE("GL lines differ from Bresenham only at the last pixel and at ties", "[textbook][gl][lines]") {
  // A GL line between pixel centres (diamond-exit rule, GL 1.5 § 3.4.1) draws the first
  // centre's pixel but not the last one's, whose diamond it enters and never leaves: per
  // major-axis column from the first end point (inclusive) to the last (exclusive)
  // exactly one pixel, the one whose centre is nearest the line, as in Bresenham. Where the line passes exactly
  // half-way between two centres (p_k == 0) the choice is the implementation's: llvmpipe
  // rasterizes the line as a one-pixel-wide quad and moves one of its ends by half a
  // pixel along the line for the diamond-exit rule; that end's minor coordinate is
  // snapped to 1/256 pixel, which can tilt the quad by up to 1/512 pixel and push every
  // tie of the line to one side.
  for (Side side : {Side::minigl, Side::mesa}) {
    CAPTURE(name(side));
    int lines = 0, identical = 0;
    std::size_t pixels = 0, last_pixels = 0, ties = 0, ties_broken_differently = 0, untilted_ties = 0;
    for (unsigned batch = 0; batch < tbcase::kLineBatches; ++batch) {
      const PixelSet gl = coverage(render(side, "textbook_lines", batch));
      const auto cases = tbcase::line_batch(batch);
      std::size_t cell_pixels = 0;
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const tbcase::Line l = cases[i];
        CAPTURE(batch, i, l.x0, l.y0, l.x1, l.y1);
        const int ox = static_cast<int>(i % tbcase::kLineCells) * tbcase::kLineCell;
        const int oy = static_cast<int>(i / tbcase::kLineCells) * tbcase::kLineCell;
        const PixelSet g = within(gl, ox, oy, tbcase::kLineCell);
        cell_pixels += g.size();
        const auto table = collect_bresenham_table(l);
        const bool x_major = std::abs(l.x1 - l.x0) >= std::abs(l.y1 - l.y0);
        const auto major = [x_major](int x, int y) { return x_major ? x : y; };
        // GL's pixel in each major column, if any.
        std::map<int, std::vector<int>> columns;
        for (const auto& [x, y] : g) columns[major(x, y)].push_back(x_major ? y : x);
        ++lines;
        std::size_t expected_columns = 0;
        bool same = true;
        for (std::size_t k = 0; k < table.size(); ++k) {
          const MGLtbBresenhamStep& row = table[k];
          const bool is_end = row.x == l.x1 && row.y == l.y1;
          const int m = major(row.x, row.y);
          const int minor = x_major ? row.y : row.x;
          if (is_end) {
            ++last_pixels;
            CHECK(columns.count(m) == 0);  // the last end point's pixel is never drawn
            continue;
          }
          ++expected_columns;
          REQUIRE(columns.count(m) == 1);
          REQUIRE(columns[m].size() == 1);  // one pixel per column
          const int got = columns[m][0];
          // Row k's pixel is tied when the previous row's decision p_{k-1} was 0.
          const bool tie = k > 0 && table[k - 1].p == 0;
          if (tie) {
            ++ties;
            // Bresenham stepped the minor axis here (p >= 0); the other candidate did not.
            const int other = x_major ? table[k - 1].y : table[k - 1].x;
            CHECK((got == minor || got == other));
            const int d_major = std::abs(x_major ? l.x1 - l.x0 : l.y1 - l.y0);
            const int d_minor = std::abs(x_major ? l.y1 - l.y0 : l.x1 - l.x0);
            if ((128 * d_minor) % d_major == 0) {
              // The quad does not tilt (half a pixel along the line moves the minor
              // coordinate by a multiple of 1/256), so the fill rule alone breaks the
              // tie: the centre counts as just right of (x-major) or just above
              // (y-major) where it is, which is Bresenham's choice for x-major lines
              // and the left pixel for y-major ones.
              ++untilted_ties;
              CHECK(got == (x_major ? minor : std::min(minor, other)));
            }
            if (got != minor) {
              ++ties_broken_differently;
              same = false;
            }
          } else {
            CHECK(got == minor);
            same = same && got == minor;
          }
        }
        CHECK(columns.size() == expected_columns);
        pixels += expected_columns;
        if (same) ++identical;
      }
      CHECK(cell_pixels == gl.size());  // nothing drawn outside the cells
    }
    WARN(name(side) << ": " << lines << " GL lines, " << pixels << " pixels; " << last_pixels
                    << " Bresenham end pixels GL leaves out; " << ties << " tied columns, " << ties_broken_differently
                    << " broken the other way (" << untilted_ties << " ties on untilted quads, all by the fill rule); "
                    << identical << " lines equal to Bresenham minus its last pixel");
  }
}

TEST_CASE("GL_POLYGON of convex polygons covers exactly the scan-line fill", "[textbook][gl][fill]") {
  for (Side side : {Side::minigl, Side::mesa}) {
    std::size_t pixels = 0, differing = 0;
    for (unsigned batch = 0; batch < tbcase::kConvexBatches; ++batch) {
      const PixelSet gl = coverage(render(side, "textbook_convex", batch));
      PixelSet fill;
      for (const auto& poly : tbcase::convex_batch(batch))
        for (const auto& p : tbtest::to_set(tbtest::fill(window_coords(poly), MGLTB_EVEN_ODD))) fill.insert(p);
      pixels += fill.size();
      const auto only_fill = tbtest::minus(fill, gl), only_gl = tbtest::minus(gl, fill);
      differing += only_fill.size() + only_gl.size();
      CAPTURE(name(side), batch);
      CHECK(describe(only_fill) == "");
      CHECK(describe(only_gl) == "");
    }
    WARN(name(side) << ": convex GL_POLYGON vs scan-line fill, " << pixels << " pixels, " << differing << " differ");
  }
}

TEST_CASE("Mesa's stencil-counted fans equal the scan-line fill under both rules", "[textbook][gl][fill]") {
  const std::initializer_list<std::pair<const char*, int>> cases = {{"textbook_even_odd", MGLTB_EVEN_ODD},
                                                                     {"textbook_nonzero", MGLTB_NONZERO}};
  for (const auto& [scene, rule] : cases) {
    std::size_t pixels = 0, differing = 0;
    for (unsigned batch = 0; batch < tbcase::kFreeBatches; ++batch) {
      const PixelSet gl = coverage(render(Side::mesa, scene, batch));
      PixelSet fill;
      for (const auto& poly : tbcase::free_batch(batch))
        for (const auto& p : tbtest::to_set(tbtest::fill(window_coords(poly), rule))) fill.insert(p);
      pixels += fill.size();
      const auto only_fill = tbtest::minus(fill, gl), only_gl = tbtest::minus(gl, fill);
      differing += only_fill.size() + only_gl.size();
      CAPTURE(scene, batch);
      CHECK(describe(only_fill) == "");
      CHECK(describe(only_gl) == "");
    }
    WARN("Mesa " << scene << " vs scan-line fill: " << pixels << " pixels, " << differing << " differ");
  }
}

TEST_CASE("GL_POLYGON of a concave polygon draws the union of its fan", "[textbook][gl][fill]") {
  for (Side side : {Side::minigl, Side::mesa}) {
    std::size_t fan_pixels = 0, differing = 0, even_odd_differences = 0;
    for (unsigned batch = 0; batch < tbcase::kFreeBatches; ++batch) {
      const PixelSet gl = coverage(render(side, "textbook_free_polygon", batch));
      PixelSet fan, even_odd;
      for (const auto& poly : tbcase::free_batch(batch)) {
        const auto v = window_coords(poly);
        for (std::size_t i = 1; i + 1 < v.size(); ++i)
          for (const auto& p : tbtest::to_set(tbtest::fill({v[0], v[i], v[i + 1]}, MGLTB_NONZERO))) fan.insert(p);
        for (const auto& p : tbtest::to_set(tbtest::fill(v, MGLTB_EVEN_ODD))) even_odd.insert(p);
      }
      fan_pixels += fan.size();
      const auto only_fan = tbtest::minus(fan, gl), only_gl = tbtest::minus(gl, fan);
      differing += only_fan.size() + only_gl.size();
      even_odd_differences += tbtest::minus(even_odd, gl).size() + tbtest::minus(gl, even_odd).size();
      CAPTURE(name(side), batch);
      CHECK(describe(only_fan) == "");
      CHECK(describe(only_gl) == "");
    }
    WARN(name(side) << ": GL_POLYGON of concave polygons vs union of fan triangles, " << fan_pixels << " pixels, "
                    << differing << " differ; vs even-odd fill " << even_odd_differences << " differ");
  }
}

TEST_CASE("Points through glOrtho and glViewport land where the window-to-viewport map sends them",
          "[textbook][gl][viewport]") {
  const MGLtbRect window{tbcase::kWindow[0], tbcase::kWindow[1], tbcase::kWindow[2], tbcase::kWindow[3]};
  const MGLtbRect viewport{double(tbcase::kViewport[0]), double(tbcase::kViewport[1]),
                           double(tbcase::kViewport[0] + tbcase::kViewport[2]),
                           double(tbcase::kViewport[1] + tbcase::kViewport[3])};
  MGLtbWindowViewport map{};
  REQUIRE(mgltbWindowToViewport(&window, &viewport, &map) == 1);
  // GL draws a point in the pixel containing its window position. Positions within
  // 1/64 pixel of a pixel edge are left out: float arithmetic in GL may put them either side.
  PixelSet expected, either;
  int clipped = 0;
  for (const auto& w : tbcase::viewport_points()) {
    if (!mgltbClipPoint(&window, w.x, w.y)) {
      ++clipped;
      continue;
    }
    const MGLtbVec2 v = mgltbMapPoint(&map, MGLtbVec2{w.x, w.y});
    const double fx = v.x - std::floor(v.x), fy = v.y - std::floor(v.y);
    const int px = static_cast<int>(std::floor(v.x)), py = static_cast<int>(std::floor(v.y));
    if (fx < 1.0 / 64 || fx > 63.0 / 64 || fy < 1.0 / 64 || fy > 63.0 / 64) {
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) either.insert({px + dx, py + dy});
    } else {
      expected.insert({px, py});
    }
  }
  REQUIRE(clipped > 0);
  for (Side side : {Side::minigl, Side::mesa}) {
    CAPTURE(name(side));
    const PixelSet gl = coverage(render(side, "textbook_viewport_points", 0));
    CHECK(describe(tbtest::minus(expected, gl)) == "");
    PixelSet unexpected;
    for (const auto& p : tbtest::minus(gl, expected))
      if (!either.count(p)) unexpected.insert(p);
    CHECK(describe(unexpected) == "");
    WARN(name(side) << ": " << gl.size() << " point pixels, " << expected.size() << " predicted exactly, "
                    << clipped << " world points clipped by both");
  }
}

namespace {

// Whether pixel p is one of the two candidates of a tied column of the line (x0,y0)-(x1,y1):
// a column where the exact line passes half-way between two pixel centres.
bool at_tie(const tbcase::Line& l, std::pair<int, int> p) {
  const auto table = collect_bresenham_table(l);
  const bool x_major = std::abs(l.x1 - l.x0) >= std::abs(l.y1 - l.y0);
  for (std::size_t k = 1; k < table.size(); ++k) {
    if ((x_major ? table[k].x : table[k].y) != (x_major ? p.first : p.second)) continue;
    if (table[k - 1].p != 0) return false;
    const int minor = x_major ? p.second : p.first;
    return minor == (x_major ? table[k].y : table[k].x) || minor == (x_major ? table[k - 1].y : table[k - 1].x);
  }
  return false;
}

// GL clips in clip space, before the division by w, against the view volume that the
// viewport maps onto the window's pixels. The line's pixels are the unclipped line's
// pixels inside the window -- rasterize, then clip every pixel as the textbook clips
// points -- except at ties, which the cut line's quad may break the other way.
void check_clipped_lines(Side side) {
  std::size_t inside = 0, outside = 0, tie_changes = 0, textbook_pixels = 0, textbook_only = 0, gl_only = 0;
  for (unsigned batch = 0; batch < tbcase::kClipBatches; ++batch) {
    const PixelSet full = coverage(render(side, "textbook_window_lines_full", batch));
    const PixelSet clipped = coverage(render(side, "textbook_window_lines", batch));
    const auto cases = tbcase::clip_batch(batch);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const tbcase::ClipCase& c = cases[i];
      CAPTURE(batch, i, c.line.x0, c.line.y0, c.line.x1, c.line.y1);
      const int ox = static_cast<int>(i % tbcase::kClipCells) * tbcase::kClipCell;
      const int oy = static_cast<int>(i / tbcase::kClipCells) * tbcase::kClipCell;
      const MGLtbRect window{double(c.xmin), double(c.ymin), double(c.xmax), double(c.ymax)};
      PixelSet expected, outside_window;
      for (const auto& p : within(full, ox, oy, tbcase::kClipCell))
        if (mgltbClipPoint(&window, p.first, p.second)) expected.insert(p);
      PixelSet got;
      for (const auto& p : within(clipped, ox, oy, tbcase::kClipCell))
        (mgltbClipPoint(&window, p.first, p.second) ? got : outside_window).insert(p);
      inside += got.size();
      outside += outside_window.size();
      CHECK(describe(outside_window) == "");
      PixelSet not_at_ties;
      for (const PixelSet& diff : {tbtest::minus(expected, got), tbtest::minus(got, expected)})
        for (const auto& p : diff) {
          if (at_tie(c.line, p)) ++tie_changes;
          else not_at_ties.insert(p);
        }
      CHECK(describe(not_at_ties) == "");

      // The textbook's order instead: clip the segment (Cohen-Sutherland, in window
      // space), round its end points, draw it (Bresenham). Measured, not asserted.
      const MGLtbSegment seg{double(c.line.x0), double(c.line.y0), double(c.line.x1), double(c.line.y1)};
      MGLtbSegment cut{};
      PixelSet textbook;
      if (mgltbClipLineCohenSutherland(&window, &seg, &cut) == 1)
        textbook = tbtest::to_set(tbtest::bresenham(static_cast<int>(std::lround(cut.x0)), static_cast<int>(std::lround(cut.y0)),
                                                    static_cast<int>(std::lround(cut.x1)), static_cast<int>(std::lround(cut.y1))));
      textbook_pixels += textbook.size();
      textbook_only += tbtest::minus(textbook, got).size();
      gl_only += tbtest::minus(got, textbook).size();
    }
  }
  WARN(name(side) << ": lines clipped by their viewports: " << inside << " pixels inside the windows, " << outside
                  << " outside; " << tie_changes << " pixels moved at ties. Clip-round-draw instead: " << textbook_pixels
                  << " pixels, " << textbook_only << " of them not GL's, " << gl_only << " of GL's missing");
}

}  // namespace

TEST_CASE("Mesa clips lines to the viewport: the whole line's pixels inside the window", "[textbook][gl][clip]") {
  check_clipped_lines(Side::mesa);
}

TEST_CASE("miniGL clips lines to the viewport: the whole line's pixels inside the window",
          "[textbook][gl][clip]") {
  check_clipped_lines(Side::minigl);
}
