// Differential sequences, part 7: robustness. Non-finite and huge coordinates, colours
// and state values, glVertex outside glBegin/glEnd, glReadPixels rectangles reaching
// outside the window. The first requirement is no crash and no hang (the suite also runs
// under ASan and UBSan); where GL leaves the result undefined the entries are only
// informative, and afterwards each sequence checks that ordinary rendering still agrees.
// Compiled twice, against miniGL's headers and Mesa's (see diff_util.hpp). Null
// pointers are miniGL-only (Mesa crashes on them): spec_test.cpp.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

void ortho_window(Env& env) {
  glViewport(0, 0, env.width, env.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, env.width, 0, env.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// Ordinary rendering after the abuse: a pattern every conforming GL draws the same.
void check_still_renders(Env& env, const std::string& label) {
  ortho_window(env);
  glDisable(GL_DEPTH_TEST);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(1, 1, 0, 1);
  glRecti(2, 3, env.width / 2, env.height - 5);
  glFinish();
  log_pixels(env.log, env, label + ": ordinary rendering afterwards");
  err(env.log, label + ": error after ordinary rendering");
}

}  // namespace

void robust_nonfinite_vertices(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  ortho_window(env);
  const float big[] = {kNaN, kInf, -kInf, 1e30f, -1e30f, FLT_MAX, -FLT_MAX, 1e-38f, 3e9f, -3e9f};
  const GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_TRIANGLES, GL_QUADS, GL_POLYGON};
  for (GLenum mode : modes)
    for (float v : big) {
      glClear(GL_COLOR_BUFFER_BIT);
      glBegin(mode);
      glColor3f(1, 0, 0);
      glVertex2f(4, 4);
      glColor3f(0, 1, 0);
      glVertex2f(v, 10);
      glColor3f(0, 0, 1);
      glVertex2f(20, v);
      glVertex4f(10, 20, 0, v);
      glEnd();
      glFinish();
      const std::string what = "mode " + hex(mode) + " with " + num(v);
      err(log, what);
      // Only the triangle is defined and compared: with non-finite vertices the result
      // is undefined, the quad and polygon are not convex (undefined by § 2.6.1), and
      // llvmpipe drops lines with an endpoint beyond about 1e9 (checked against the
      // specification below).
      std::vector<std::uint8_t> px(env.buffer.size(), 0xA5);
      glReadPixels(0, 0, env.width, env.height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
      Entry& e = log.bytes(what + ": pixels", px.data(), px.size());
      if (!std::isfinite(v) || mode != GL_TRIANGLES) e.informative();
      if (mode == GL_LINES && std::isfinite(v) && std::fabs(v) >= 1e9f) {
        // § 3.4 and § 2.12: the segment (4, 4)-(v, 10) is clipped to the window, not
        // dropped; along y = 4 it lights pixels of row 3 or 4 on the side of v.
        int lit = 0;
        for (int y = 3; y <= 4; ++y)
          for (int x = v > 0 ? 6 : 0; x < (v > 0 ? env.width : 3); ++x)
            if (px[(static_cast<std::size_t>(y) * env.width + x) * 4] > 128) ++lit;
        log.flag(what + ": the first segment is drawn", lit > 0).spec({1.0});
      }
    }
  // w = 0 and negative w.
  for (float w : {0.0f, -1.0f, -0.0f, 1e-30f}) {
    glBegin(GL_TRIANGLES);
    glVertex4f(1, 1, 0, w);
    glVertex4f(20, 2, 0, 1);
    glVertex4f(5, 25, 0, 1);
    glEnd();
    err(log, "w = " + num(w));
  }
  // Non-finite colours on a finite triangle.
  glBegin(GL_TRIANGLES);
  glColor4f(kNaN, kInf, -kInf, kNaN);
  glVertex2f(1, 1);
  glColor4f(1e30f, -1e30f, 0.5f, 1);
  glVertex2f(30, 2);
  glColor4f(0.5f, 0.5f, kNaN, 1);
  glVertex2f(10, 30);
  glEnd();
  glFinish();
  err(log, "non-finite colours");
  // Many vertices in one primitive.
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 100000; ++i) glVertex2f(static_cast<float>(i % 31), static_cast<float>((i * 7) % 29));
  glEnd();
  err(log, "100000-vertex strip");
  // Non-finite matrices.
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(kNaN, 0, 0);
  glRecti(0, 0, 10, 10);
  glLoadIdentity();
  glScalef(kInf, kInf, 1);
  glRecti(0, 0, 10, 10);
  glFinish();
  err(log, "non-finite modelview");
  check_still_renders(env, "non-finite vertices");
}

void robust_nonfinite_state(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  // GL 1.5 says "width <= 0" is an error; NaN is not <= 0. Mesa accepts NaN, miniGL
  // rejects it: both are reasonable, so the errors are informative.
  glLineWidth(kNaN);
  err(log, "glLineWidth(NaN)").informative();
  glLineWidth(kInf);
  err(log, "glLineWidth(inf)");
  glPointSize(kNaN);
  err(log, "glPointSize(NaN)").informative();
  glPointSize(kInf);
  err(log, "glPointSize(inf)");
  glLineWidth(1);
  glPointSize(1);
  glClearColor(kNaN, kInf, -kInf, 0.5f);
  err(log, "glClearColor(NaN, inf, -inf)");
  query_float(log, "clear colour from NaN, inf, -inf", GL_COLOR_CLEAR_VALUE, 4).informative();
  glClear(GL_COLOR_BUFFER_BIT);
  err(log, "glClear with a non-finite clear colour");
  glDepthRange(kNaN, kInf);
  err(log, "glDepthRange(NaN, inf)");
  glDepthRange(0, 1);
  glClearDepth(kNaN);
  glClear(GL_DEPTH_BUFFER_BIT);
  err(log, "glClearDepth(NaN)");
  glClearDepth(1);
  glFrustum(kNaN, 1, -1, 1, 1, 2);
  err(log, "glFrustum with NaN").informative();
  glLoadIdentity();
  glOrtho(0, kInf, 0, 1, -1, 1);
  err(log, "glOrtho with inf").informative();
  glLoadIdentity();
  glRotatef(kNaN, 0, 0, 1);
  err(log, "glRotatef(NaN)");
  glLoadIdentity();
  glRotatef(30, kNaN, 0, 1);
  err(log, "glRotatef about a NaN axis");
  glLoadIdentity();
  glRotatef(30, kInf, 0, 0);
  err(log, "glRotatef about an infinite axis");
  glLoadIdentity();
  const GLfloat nan_matrix[16] = {kNaN, 0, 0, 0, 0, kInf, 0, 0, 0, 0, -kInf, 0, 0, 0, 0, 1};
  glLoadMatrixf(nan_matrix);
  glMultMatrixf(nan_matrix);
  err(log, "non-finite glLoadMatrixf/glMultMatrixf");
  glLoadIdentity();
  const GLdouble plane[4] = {kNaN, kInf, 0, 1};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glRecti(0, 0, 8, 8);
  glDisable(GL_CLIP_PLANE0);
  err(log, "non-finite clip plane");
  glViewport(INT_MAX, INT_MIN, INT_MAX, INT_MAX);
  err(log, "glViewport extremes");
  query_int(log, "viewport extremes", GL_VIEWPORT, 4).informative();
  glRecti(0, 0, 8, 8);
  glScissor(INT_MIN, INT_MIN, INT_MAX, INT_MAX);
  err(log, "glScissor extremes");
  glPolygonOffset(kNaN, kInf);
  err(log, "glPolygonOffset non-finite");
  glPolygonOffset(0, 0);
  glPointParameterf(GL_POINT_SIZE_MIN, kNaN);
  err(log, "glPointParameterf(GL_POINT_SIZE_MIN, NaN)").informative();
  glPixelStoref(GL_PACK_ROW_LENGTH, kNaN);
  err(log, "glPixelStoref(GL_PACK_ROW_LENGTH, NaN)").informative();
  glPixelStoref(GL_PACK_ROW_LENGTH, 1e20f);
  err(log, "glPixelStoref(GL_PACK_ROW_LENGTH, 1e20)").informative();
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glScissor(0, 0, env.width, env.height);
  check_still_renders(env, "non-finite state");
}

void robust_vertex_outside_begin_end(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  ortho_window(env);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  // Undefined by GL 1.5 (§ 2.6.3); Mesa records nothing. No primitive may appear.
  glVertex2f(1, 1);
  glVertex3f(20, 1, 0);
  glVertex4f(10, 20, 0, 1);
  const GLfloat v[4] = {2, 2, 0, 1};
  glVertex2fv(v);
  glVertex3fv(v);
  glVertex4fv(v);
  err(log, "glVertex outside glBegin/glEnd").informative();
  glEnd();
  err(log, "glEnd after stray vertices");
  glFinish();
  log_pixels(log, env, "no primitive from stray vertices");
  // Attributes outside Begin/End set the current values.
  glColor4f(0.25f, 0.5f, 0.75f, 1);
  glNormal3f(0, 0, -1);
  glEdgeFlag(GL_FALSE);
  query_float(log, "current colour", GL_CURRENT_COLOR, 4);
  query_float(log, "current normal", GL_CURRENT_NORMAL, 3);
  query_int(log, "current edge flag", GL_EDGE_FLAG, 1);
  glEdgeFlag(GL_TRUE);
  // A primitive with too few vertices draws nothing.
  const GLenum modes[] = {GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
                          GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
  for (GLenum mode : modes) {
    glBegin(mode);
    glVertex2f(3, 3);
    glEnd();
    glBegin(mode);
    glEnd();
    err(log, "one vertex and no vertex in mode " + hex(mode));
  }
  glFinish();
  log_pixels(log, env, "nothing drawn by degenerate primitives");
  check_still_renders(env, "stray vertices");
}

void robust_read_pixels_outside(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  ortho_window(env);
  glClearColor(0.25f, 0.5f, 0.75f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glRecti(0, 0, env.width / 2, env.height / 2);
  glFinish();
  struct Rect {
    GLint x, y;
    GLsizei w, h;
  };
  const Rect rects[] = {{-2, -3, 6, 7},
                        {env.width - 3, env.height - 2, 6, 5},
                        {env.width + 10, 0, 4, 4},
                        {0, -100, 2, 3},
                        {-5, 2, env.width + 10, 1},
                        {-1000, -1000, 2000, 2}};
  // Not here: origins near INT_MAX, where Mesa's clipping overflows and reads outside its
  // own buffer (AddressSanitizer reports it); miniGL's answer is in spec_test.cpp.
  for (const Rect& r : rects) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(r.w) * r.h * 4 + 64, 0xA5);
    glReadPixels(r.x, r.y, r.w, r.h, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    const std::string what = "glReadPixels(" + std::to_string(r.x) + ", " + std::to_string(r.y) + ", " +
                             std::to_string(r.w) + ", " + std::to_string(r.h) + ")";
    err(log, what);
    // Pixels inside the window are defined; those outside are undefined (both leave them).
    std::vector<std::uint8_t> inside_px, outside_px;
    for (GLsizei j = 0; j < r.h; ++j)
      for (GLsizei i = 0; i < r.w; ++i) {
        const long long x = static_cast<long long>(r.x) + i, y = static_cast<long long>(r.y) + j;
        const bool in = x >= 0 && y >= 0 && x < env.width && y < env.height;
        const std::uint8_t* p = out.data() + (static_cast<std::size_t>(j) * r.w + i) * 4;
        (in ? inside_px : outside_px).insert((in ? inside_px : outside_px).end(), p, p + 4);
      }
    log.bytes(what + ": pixels inside the window", inside_px.data(), inside_px.size());
    log.bytes(what + ": pixels outside the window", outside_px.data(), outside_px.size()).informative();
    log.bytes(what + ": bytes after the rectangle untouched", out.data() + out.size() - 64, 64);
  }
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
