// Differential sequences for occlusion queries (GL 1.5 § 4.1.7, § 6.1.12): every error
// of glGenQueries, glDeleteQueries, glIsQuery, glBeginQuery, glEndQuery, glGetQueryiv and
// glGetQueryObject{i,ui}v, names, display lists, glBegin/glEnd; and the counts of
// GL_SAMPLES_PASSED for draws whose fragments the scissor, polygon stipple, alpha,
// stencil and depth tests kill, with colour writes masked or into GL_NONE, points, wide
// and smooth lines, bitmaps, pixel rectangles (glDrawPixels, glCopyPixels), many small
// triangles over every tile, and a result asked
// for right after glEndQuery (the count of draws still binned must not be partial); the
// names glGenQueries, glGenTextures, glGenLists and glGenBuffers give after 0xFFFFFFFF was used.
// Compiled twice like the other diff_*.cpp files.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

void log_object(Log& log, const std::string& label, GLuint id) {
  GLint iv[2] = {kIntSentinel, kIntSentinel};
  GLuint uv[2] = {0xA5A5A5A5u, 0xA5A5A5A5u};
  // Asked first, availability depends on whether the draws have run yet: llvmpipe's
  // threads may still be at them (miniGL runs them then). After GL_QUERY_RESULT, which
  // waits, it is GL_TRUE on both.
  GLint early = kIntSentinel;
  glGetQueryObjectiv(id, GL_QUERY_RESULT_AVAILABLE, &early);
  err(log, label + " RESULT_AVAILABLE error");
  log.integer(label + " available before the result", early).informative();
  glGetQueryObjectiv(id, GL_QUERY_RESULT, &iv[1]);
  err(log, label + " RESULT error");
  glGetQueryObjectiv(id, GL_QUERY_RESULT_AVAILABLE, &iv[0]);
  log.integers(label + " glGetQueryObjectiv", iv, 2);
  glGetQueryObjectuiv(id, GL_QUERY_RESULT, &uv[1]);
  glGetQueryObjectuiv(id, GL_QUERY_RESULT_AVAILABLE, &uv[0]);
  err(log, label + " glGetQueryObjectuiv error");
  log.integer(label + " uiv available", uv[0]);
  log.integer(label + " uiv result", uv[1]);
}

void log_current(Log& log, const std::string& label) {
  GLint v[2] = {kIntSentinel, kIntSentinel};
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v[0]);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v[1]);
  err(log, label + " glGetQueryiv error");
  log.integers(label + " CURRENT_QUERY, QUERY_COUNTER_BITS", v, 2);
}

// The query's result straight after glEndQuery (glGetQueryObject waits for the draws).
void count(Log& log, const std::string& label, GLuint id, void (*draw)()) {
  glBeginQuery(GL_SAMPLES_PASSED, id);
  draw();
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint n = 0xA5A5A5A5u;
  glGetQueryObjectuiv(id, GL_QUERY_RESULT, &n);
  err(log, label + " error");
  log.integer(label + " samples passed", n);
}

void quad(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

void full_quad() { quad(-1, -1, 1, 1, 0); }

void reset_state() {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_POLYGON_STIPPLE);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_BLEND);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDrawBuffer(GL_FRONT);
  glClearDepth(1.0);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

}  // namespace

void queries_errors(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  log_current(log, "initial");
  GLuint ids[3] = {0, 0, 0};
  glGenQueries(-1, ids);
  err(log, "glGenQueries(-1)");
  glGenQueries(0, ids);
  err(log, "glGenQueries(0)");
  glGenQueries(3, ids);
  err(log, "glGenQueries(3)");
  log.integers("names", reinterpret_cast<const int*>(ids), 3);
  log.integer("glIsQuery(generated, never begun)", glIsQuery(ids[0]));
  log.integer("glIsQuery(0)", glIsQuery(0));
  log.integer("glIsQuery(77)", glIsQuery(77));
  err(log, "glIsQuery");
  log_object(log, "generated, never begun", ids[0]);
  log_object(log, "name 0", 0);
  log_object(log, "name never generated", 77);

  glBeginQuery(GL_RGBA, ids[0]);
  err(log, "glBeginQuery(GL_RGBA)");
  glBeginQuery(0, ids[0]);
  err(log, "glBeginQuery(0)");
  glBeginQuery(GL_SAMPLES_PASSED, 0);
  err(log, "glBeginQuery(id 0)");
  glBeginQuery(GL_SAMPLES_PASSED, ids[0]);
  err(log, "glBeginQuery");
  log.integer("glIsQuery(active)", glIsQuery(ids[0]));
  log_current(log, "active");
  glBeginQuery(GL_SAMPLES_PASSED, ids[1]);
  err(log, "glBeginQuery(another) while active");
  glBeginQuery(GL_SAMPLES_PASSED, ids[0]);
  err(log, "glBeginQuery(same) while active");
  glBeginQuery(GL_SAMPLES_PASSED, 0);
  err(log, "glBeginQuery(id 0) while active");
  glBeginQuery(GL_RGBA, 0);
  err(log, "glBeginQuery(GL_RGBA, 0) while active");
  log_object(log, "active", ids[0]);
  glGetQueryiv(GL_RGBA, GL_CURRENT_QUERY, nullptr);
  err(log, "glGetQueryiv(GL_RGBA)");
  GLint v = kIntSentinel;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_RGBA, &v);
  err(log, "glGetQueryiv(pname GL_RGBA)");
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
  err(log, "glGetQueryiv(pname GL_QUERY_RESULT)");
  log.integer("glGetQueryiv left", v);
  // Not glGet state.
  query_all(log, StateVar{"GL_CURRENT_QUERY by glGet", GL_CURRENT_QUERY, 1});
  query_all(log, StateVar{"GL_QUERY_COUNTER_BITS by glGet", GL_QUERY_COUNTER_BITS, 1});
  // The attribute stacks hold no query state (table 6.37's "-").
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glPopAttrib();
  log_current(log, "after push/pop");
  glEndQuery(GL_RGBA);
  err(log, "glEndQuery(GL_RGBA)");
  glEndQuery(GL_SAMPLES_PASSED);
  err(log, "glEndQuery");
  glEndQuery(GL_SAMPLES_PASSED);
  err(log, "glEndQuery again");
  log_current(log, "ended");
  glFinish();
  log_object(log, "ended, nothing drawn", ids[0]);
  GLint iv = kIntSentinel;
  glGetQueryObjectiv(ids[0], GL_RGBA, &iv);
  err(log, "glGetQueryObjectiv(GL_RGBA)");
  glGetQueryObjectiv(ids[0], GL_CURRENT_QUERY, &iv);
  err(log, "glGetQueryObjectiv(GL_CURRENT_QUERY)");
  glGetQueryObjectiv(ids[0], 0x82EA /* GL_QUERY_TARGET */, &iv);
  err(log, "glGetQueryObjectiv(GL_QUERY_TARGET)");
  log.integer("GL_QUERY_TARGET", iv);

  // glBeginQuery makes a query of a name glGenQueries never returned; names go on after it.
  glBeginQuery(GL_SAMPLES_PASSED, 10);
  err(log, "glBeginQuery(10, never generated)");
  glEndQuery(GL_SAMPLES_PASSED);
  log.integer("glIsQuery(10)", glIsQuery(10));
  GLuint next = 0;
  glGenQueries(1, &next);
  log.integer("next name", next);

  // Deleting: n < 0, names 0 and unknown ignored, an active query ends.
  glDeleteQueries(-1, ids);
  err(log, "glDeleteQueries(-1)");
  const GLuint odd[3] = {0, 12345, ids[2]};
  glDeleteQueries(3, odd);
  err(log, "glDeleteQueries(0, unknown, generated)");
  glBeginQuery(GL_SAMPLES_PASSED, ids[1]);
  full_quad();
  glDeleteQueries(1, &ids[1]);
  err(log, "glDeleteQueries(active)");
  log_current(log, "active deleted");
  glEndQuery(GL_SAMPLES_PASSED);
  err(log, "glEndQuery after deleting the active query");
  log.integer("glIsQuery(deleted)", glIsQuery(ids[1]));
  log_object(log, "deleted", ids[1]);
  glDeleteQueries(1, &ids[0]);
  glBeginQuery(GL_SAMPLES_PASSED, ids[0]);
  err(log, "glBeginQuery(deleted name)");
  glEndQuery(GL_SAMPLES_PASSED);

  // Display lists compile glBeginQuery and glEndQuery; the others run at once.
  const GLuint list = glGenLists(1);
  GLuint in_list = 0;
  glNewList(list, GL_COMPILE);
  glBeginQuery(GL_SAMPLES_PASSED, 20);
  full_quad();
  glEndQuery(GL_SAMPLES_PASSED);
  glGenQueries(1, &in_list);
  glEndList();
  err(log, "list compiled");
  log.integer("glGenQueries while compiling", in_list);
  log.integer("glIsQuery(20) compiled, not run", glIsQuery(20));
  log_current(log, "after compiling");
  glCallList(list);
  err(log, "list called");
  log_object(log, "query of the list", 20);
  glDeleteLists(list, 1);

  glBegin(GL_TRIANGLES);
  GLuint inside = 0;
  glGenQueries(1, &inside);
  err(log, "glGenQueries inside glBegin");
  glBeginQuery(GL_SAMPLES_PASSED, 30);
  err(log, "glBeginQuery inside glBegin");
  log.integer("glIsQuery inside glBegin", glIsQuery(20));
  err(log, "glIsQuery inside glBegin");
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
  err(log, "glGetQueryiv inside glBegin");
  glGetQueryObjectiv(20, GL_QUERY_RESULT, &iv);
  err(log, "glGetQueryObjectiv inside glBegin");
  glEnd();
  err(log, "glEnd");
  log.integer("glIsQuery(30)", glIsQuery(30));

  // Results clamp to the type's range: a 32x32 window cannot overflow, so only check
  // that both forms of one count agree.
  glBeginQuery(GL_SAMPLES_PASSED, 40);
  for (int i = 0; i < 10; ++i) full_quad();
  glEndQuery(GL_SAMPLES_PASSED);
  log_object(log, "ten full quads", 40);
}

void queries_counts(Env& env) {
  Log& log = env.log;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  GLuint q = 0;
  glGenQueries(1, &q);
  reset_state();
  count(log, "nothing drawn", q, [] {});
  count(log, "a clear", q, [] { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); });
  count(log, "full quad", q, full_quad);
  count(log, "triangle", q, [] {
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.9f, -0.8f);
    glVertex2f(0.7f, -0.3f);
    glVertex2f(0.1f, 0.95f);
    glEnd();
  });
  count(log, "quad outside the window", q, [] { quad(1.5f, 1.5f, 2.0f, 2.0f, 0.0f); });

  // Depth: half the window at z 0 in front, then quads behind and in front of it.
  glEnable(GL_DEPTH_TEST);
  count(log, "depth: first quad", q, [] { quad(-1, -1, 0, 1, 0.0f); });
  count(log, "depth: full quad behind", q, [] { quad(-1, -1, 1, 1, 0.5f); });
  count(log, "depth: full quad in front", q, [] { quad(-1, -1, 1, 1, -0.5f); });
  glDepthFunc(GL_EQUAL);
  count(log, "depth: GL_EQUAL", q, [] { quad(-0.5f, -0.5f, 0.5f, 0.5f, -0.5f); });
  glDepthFunc(GL_NEVER);
  count(log, "depth: GL_NEVER", q, full_quad);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_FALSE);
  count(log, "depth: mask off, in front", q, [] { quad(-1, -1, 1, 1, -0.9f); });
  glDepthMask(GL_TRUE);
  // Colour writes off and into GL_NONE still count.
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  count(log, "colour mask off", q, [] { quad(-1, -1, 1, 0.25f, -0.95f); });
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDrawBuffer(GL_NONE);
  count(log, "draw buffer GL_NONE", q, [] { quad(-1, -1, 0.3f, 1, -0.97f); });
  glDrawBuffer(GL_FRONT);
  glDisable(GL_DEPTH_TEST);

  // The alpha test kills fragments of a quad whose alpha runs 0 .. 1 across the window.
  reset_state();
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  auto gradient = [] {
    glBegin(GL_QUADS);
    glColor4f(1, 1, 1, 0);
    glVertex2f(-1, -1);
    glColor4f(1, 1, 1, 1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glColor4f(1, 1, 1, 0);
    glVertex2f(-1, 1);
    glEnd();
    glColor4f(1, 1, 1, 1);
  };
  count(log, "alpha GREATER 0.5", q, gradient);
  glAlphaFunc(GL_LEQUAL, 0.25f);
  count(log, "alpha LEQUAL 0.25", q, gradient);
  glDisable(GL_ALPHA_TEST);

  // Stencil: a triangle writes 1, then a quad passes where the stencil is (not) 1.
  reset_state();
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  count(log, "stencil: writing", q, [] {
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(-1, 1);
    glEnd();
  });
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  count(log, "stencil: EQUAL 1", q, full_quad);
  glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
  count(log, "stencil: NOTEQUAL 1", q, full_quad);
  // With the depth test too: stencil passes, depth fails on part.
  glEnable(GL_DEPTH_TEST);
  quad(-1, -1, 1, 0, -0.5f);
  glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
  count(log, "stencil and depth", q, [] { quad(-1, -1, 1, 1, 0.0f); });
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);

  // Scissor and polygon stipple.
  reset_state();
  glEnable(GL_SCISSOR_TEST);
  glScissor(3, 5, 11, 7);
  count(log, "scissor", q, full_quad);
  glDisable(GL_SCISSOR_TEST);
  GLubyte stipple[128];
  for (int i = 0; i < 128; ++i) stipple[i] = static_cast<GLubyte>(i % 3 == 0 ? 0xAA : 0x3C);
  glPolygonStipple(stipple);
  glEnable(GL_POLYGON_STIPPLE);
  count(log, "polygon stipple", q, full_quad);
  glDisable(GL_POLYGON_STIPPLE);

  // Points, lines, smooth lines (their zero-coverage fragments are written), bitmaps.
  count(log, "points", q, [] {
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 20; ++i) glVertex2f(-0.95f + 0.09f * i, std::sin(0.7f * i) * 0.9f);
    glEnd();
    glPointSize(1.0f);
  });
  count(log, "lines", q, [] {
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    for (int i = 0; i < 10; ++i) {
      glVertex2f(-0.9f + 0.05f * i, -0.9f);
      glVertex2f(0.8f - 0.1f * i, 0.85f);
    }
    glEnd();
    glLineWidth(1.0f);
  });
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  count(log, "smooth lines", q, [] {
    glBegin(GL_LINE_STRIP);
    glVertex2f(-0.8f, -0.7f);
    glVertex2f(0.6f, -0.2f);
    glVertex2f(-0.3f, 0.9f);
    glEnd();
  });
  glDisable(GL_BLEND);
  glDisable(GL_LINE_SMOOTH);
  count(log, "bitmap", q, [] {
    static const GLubyte bits[16] = {0xF0, 0x0F, 0xAA, 0x55, 0xFF, 0x00, 0x81, 0x7E,
                                     0x18, 0x24, 0x42, 0x99, 0xC3, 0x3C, 0x01, 0x80};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2f(-0.5f, -0.5f);
    // Apart: Mesa's bitmap cache ORs overlapping bitmaps of one batch into one texture,
    // so a pixel two of them set is one fragment there, two here (§ 3.7 draws each).
    glBitmap(16, 8, 0, 0, 17, 2, bits);
    glBitmap(16, 8, 0, 0, 0, 0, bits);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  });

  // Pixel rectangles: glDrawPixels of every kind of image (8-bit colour as it is, float
  // colour, colour under the alpha and depth tests, depth, stencil), zoomed, partly
  // outside the window, and glCopyPixels of colour, depth and stencil.
  count(log, "glDrawPixels RGBA/UNSIGNED_BYTE", q, [] {
    std::vector<GLubyte> img(8 * 8 * 4, 200);
    glRasterPos2f(-0.75f, -0.75f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  });
  count(log, "glDrawPixels RGBA/FLOAT, zoomed and partly outside", q, [] {
    std::vector<GLfloat> img(8 * 8 * 4, 0.5f);
    glPixelZoom(1.5f, 2.0f);
    glRasterPos2f(0.5f, 0.25f);
    glDrawPixels(8, 8, GL_RGBA, GL_FLOAT, img.data());
    glPixelZoom(1.0f, 1.0f);
  });
  count(log, "glDrawPixels under the alpha test", q, [] {
    std::vector<GLubyte> img(8 * 8 * 4);
    for (std::size_t i = 0; i < img.size(); ++i) img[i] = GLubyte(i * 7);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glRasterPos2f(-0.5f, 0.0f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    glDisable(GL_ALPHA_TEST);
  });
  count(log, "glDrawPixels DEPTH_COMPONENT", q, [] {
    std::vector<GLfloat> img(4 * 4, 0.5f);
    glRasterPos2f(0.25f, -0.5f);
    glDrawPixels(4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, img.data());
  });
  glEnable(GL_DEPTH_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  quad(-1, -1, 0, 1, -0.5f);
  count(log, "glDrawPixels of colour, half behind the depth", q, [] {
    std::vector<GLubyte> img(16 * 8 * 4, 90);
    glRasterPos2f(-0.5f, -0.25f);
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  });
  count(log, "glCopyPixels GL_DEPTH, half behind the depth", q, [] {
    glRasterPos2f(-0.5f, 0.25f);
    glCopyPixels(0, 0, 16, 6, GL_DEPTH);
  });
  glDisable(GL_DEPTH_TEST);
  count(log, "glDrawPixels STENCIL_INDEX", q, [] {
    // Rows of 5 indices start 8 bytes apart at the default unpack alignment of 4.
    std::vector<GLubyte> img(8 * 3, 7);
    glRasterPos2f(0.0f, 0.5f);
    glDrawPixels(5, 3, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, img.data());
  });
  count(log, "glCopyPixels GL_COLOR", q, [] {
    glRasterPos2f(0.0f, 0.0f);
    glCopyPixels(0, 0, 8, 8, GL_COLOR);
  });
  count(log, "glCopyPixels GL_COLOR, source partly outside", q, [] {
    glRasterPos2f(-0.25f, -0.25f);
    glCopyPixels(-4, 28, 8, 8, GL_COLOR);
  });
  count(log, "glCopyPixels GL_STENCIL", q, [] {
    glRasterPos2f(-1.0f, 0.5f);
    glCopyPixels(0, 0, 6, 4, GL_STENCIL);
  });
  count(log, "glDrawPixels and glBitmap together", q, [] {
    static const GLubyte bits[8] = {0xFF, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xFF};
    std::vector<GLubyte> img(3 * 3 * 4, 250);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2f(0.5f, -0.75f);
    glBitmap(8, 8, 0, 0, 0, 0, bits);
    glDrawPixels(3, 3, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  });

  // Many small triangles over the whole window, some hidden: a count of binned draws.
  glEnable(GL_DEPTH_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  count(log, "many triangles", q, [] {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 600; ++i) {
      const float x = -1.0f + 0.0033f * i, y = std::sin(0.37f * i) * 0.8f, z = std::cos(0.11f * i) * 0.9f;
      glVertex3f(x, y, z);
      glVertex3f(x + 0.35f, y + 0.05f, -z);
      glVertex3f(x + 0.1f, y + 0.3f, z * 0.5f);
    }
    glEnd();
  });
  glDisable(GL_DEPTH_TEST);

  // Two queries in turn, the first read after the second ran.
  GLuint q2 = 0;
  glGenQueries(1, &q2);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  quad(-1, -1, 0, 0, 0);
  glEndQuery(GL_SAMPLES_PASSED);
  glBeginQuery(GL_SAMPLES_PASSED, q2);
  quad(-1, -1, 0.5f, 0.5f, 0);
  glEndQuery(GL_SAMPLES_PASSED);
  log_object(log, "first of two", q);
  log_object(log, "second of two", q2);
  // A query begun again restarts from 0.
  glBeginQuery(GL_SAMPLES_PASSED, q2);
  glEndQuery(GL_SAMPLES_PASSED);
  log_object(log, "begun again", q2);
  GLuint both[2] = {q, q2};
  glDeleteQueries(2, both);
  err(log, "deleted");
  glFinish();
  log_pixels(log, env, "image");
}

// Names after one of the largest: Mesa hands out the block after the largest name ever
// used while it fits below 0xFFFFFFFF, else the first free run from 1.
void object_names_near_max(Env& env) {
  Log& log = env.log;
  auto names = [&](const std::string& label, const GLuint* v) {
    err(log, label + " error");
    log.integers(label, reinterpret_cast<const int*>(v), 3);
  };
  GLuint q[3] = {12345, 12345, 12345};
  glBeginQuery(GL_SAMPLES_PASSED, 0xFFFFFFF0u);
  glEndQuery(GL_SAMPLES_PASSED);
  glGenQueries(3, q);
  names("glGenQueries after query 0xFFFFFFF0", q);
  glBeginQuery(GL_SAMPLES_PASSED, 0xFFFFFFFFu);
  glEndQuery(GL_SAMPLES_PASSED);
  glGenQueries(3, q);
  names("glGenQueries after query 0xFFFFFFFF", q);
  glGenQueries(3, q);
  names("glGenQueries again", q);
  glDeleteQueries(1, &q[1]);
  glGenQueries(1, q);
  names("glGenQueries(1) after deleting one", q);

  GLuint t[3] = {12345, 12345, 12345};
  glBindTexture(GL_TEXTURE_2D, 5);
  glGenTextures(3, t);
  names("glGenTextures after binding texture 5", t);
  glBindTexture(GL_TEXTURE_2D, 0xFFFFFFFFu);
  glGenTextures(3, t);
  names("glGenTextures after binding texture 0xFFFFFFFF", t);
  glBindTexture(GL_TEXTURE_2D, 0);

  GLuint l[3] = {12345, 12345, 12345};
  glNewList(0xFFFFFFFEu, GL_COMPILE);
  glEndList();
  l[0] = glGenLists(2);
  names("glGenLists(2) after list 0xFFFFFFFE", l);
  glNewList(0xFFFFFFFFu, GL_COMPILE);
  glEndList();
  l[0] = glGenLists(2);
  names("glGenLists(2) after list 0xFFFFFFFF", l);
  log.integer("glIsList(first generated + 1)", glIsList(l[0] + 1));

  GLuint b[3] = {12345, 12345, 12345};
  glBindBuffer(GL_ARRAY_BUFFER, 7);
  glGenBuffers(3, b);
  names("glGenBuffers after binding buffer 7", b);
  glBindBuffer(GL_ARRAY_BUFFER, 0xFFFFFFFFu);
  glGenBuffers(3, b);
  names("glGenBuffers after binding buffer 0xFFFFFFFF", b);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
