// GL scenes that draw the textbook cases (textbook_cases.hpp) the way GL rasterizes
// them, compiled for both miniGL and Mesa: lines through pixel centres, convex polygons,
// concave and self-intersecting polygons (as GL_POLYGON, and filled exactly with the
// stencil buffer under either winding rule), and points through a window-to-viewport
// mapping. The batch number comes in SceneParams::seed. Everything drawn is white on
// black, so coverage is all the tests read.
#include <GL/gl.h>

#include "scene.hpp"
#include "textbook_cases.hpp"

namespace {

void pixel_space(const ::mgl::harness::SceneParams& p) {
  glViewport(0, 0, p.width, p.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, p.width, 0, p.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glColor3f(1, 1, 1);
}

void vertex(tbcase::QVertex v) { glVertex2d(tbcase::to_window(v.qx), tbcase::to_window(v.qy)); }

// Every triangle (v0, vi, vi+1) of the polygon's fan. Under a stencil operation that
// counts coverage, the fan's triangles add up to the polygon's winding number at every
// pixel centre: the parts of triangles outside the polygon cancel in pairs.
void fan_triangles(const tbcase::Polygon& poly) {
  glBegin(GL_TRIANGLES);
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    vertex(poly[0]);
    vertex(poly[i]);
    vertex(poly[i + 1]);
  }
  glEnd();
}

void fill_where_stencil_nonzero(const ::mgl::harness::SceneParams& p) {
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_CULL_FACE);
  glStencilFunc(GL_NOTEQUAL, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glRecti(0, 0, p.width, p.height);
  glDisable(GL_STENCIL_TEST);
}

}  // namespace

MGL_SCENE(textbook_lines, "Textbook line cases: one GL_LINES segment per 16x16 cell, between pixel centres") {
  pixel_space(p);
  glBegin(GL_LINES);
  for (const tbcase::Line& l : tbcase::line_batch(p.seed)) {
    glVertex2d(l.x0 + 0.5, l.y0 + 0.5);
    glVertex2d(l.x1 + 0.5, l.y1 + 0.5);
  }
  glEnd();
}

MGL_SCENE(textbook_convex, "Textbook convex polygons as GL_POLYGON, vertices on a quarter-pixel grid") {
  pixel_space(p);
  for (const tbcase::Polygon& poly : tbcase::convex_batch(p.seed)) {
    glBegin(GL_POLYGON);
    for (tbcase::QVertex v : poly) vertex(v);
    glEnd();
  }
}

MGL_SCENE(textbook_free_polygon, "Concave and self-intersecting polygons drawn as GL_POLYGON (GL draws a fan)") {
  pixel_space(p);
  for (const tbcase::Polygon& poly : tbcase::free_batch(p.seed)) {
    glBegin(GL_POLYGON);
    for (tbcase::QVertex v : poly) vertex(v);
    glEnd();
  }
}

MGL_SCENE(textbook_even_odd, "Concave and self-intersecting polygons filled even-odd with GL_INVERT stencil") {
  pixel_space(p);
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  for (const tbcase::Polygon& poly : tbcase::free_batch(p.seed)) fan_triangles(poly);
  fill_where_stencil_nonzero(p);
}

MGL_SCENE(textbook_nonzero, "Concave and self-intersecting polygons filled nonzero: stencil +1 front, -1 back") {
  pixel_space(p);
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glEnable(GL_CULL_FACE);
  const auto pass = [&](GLenum cull, GLenum op) {
    glCullFace(cull);
    glStencilOp(GL_KEEP, GL_KEEP, op);
    for (const tbcase::Polygon& poly : tbcase::free_batch(p.seed)) fan_triangles(poly);
  };
  pass(GL_BACK, GL_INCR_WRAP);  // counter-clockwise triangles wind +1
  pass(GL_FRONT, GL_DECR_WRAP);
  fill_where_stencil_nonzero(p);
}

MGL_SCENE(textbook_viewport_points, "World points through glOrtho(window) and glViewport(viewport): the textbook's mapping") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glViewport(tbcase::kViewport[0], tbcase::kViewport[1], tbcase::kViewport[2], tbcase::kViewport[3]);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(tbcase::kWindow[0], tbcase::kWindow[2], tbcase::kWindow[1], tbcase::kWindow[3], -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1, 1, 1);
  glBegin(GL_POINTS);
  for (const tbcase::WorldPoint& w : tbcase::viewport_points()) glVertex2d(w.x, w.y);
  glEnd();
}

MGL_SCENE(textbook_window_lines_full, "Lines across clipping windows, drawn with the full viewport") {
  pixel_space(p);
  glBegin(GL_LINES);
  for (const tbcase::ClipCase& c : tbcase::clip_batch(p.seed)) {
    glVertex2d(c.line.x0 + 0.5, c.line.y0 + 0.5);
    glVertex2d(c.line.x1 + 0.5, c.line.y1 + 0.5);
  }
  glEnd();
}

MGL_SCENE(textbook_window_lines, "The same lines, each with the viewport set to its clipping window: GL clips them") {
  pixel_space(p);
  for (const tbcase::ClipCase& c : tbcase::clip_batch(p.seed)) {
    glViewport(c.xmin, c.ymin, c.xmax - c.xmin + 1, c.ymax - c.ymin + 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(c.xmin, c.xmax + 1, c.ymin, c.ymax + 1, -1, 1);  // window coordinates in, as in pixel_space
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_LINES);
    glVertex2d(c.line.x0 + 0.5, c.line.y0 + 0.5);
    glVertex2d(c.line.x1 + 0.5, c.line.y1 + 0.5);
    glEnd();
  }
}
