// Differential sequences of the render modes (GL 1.5 § 5.2, § 5.3): selection hit
// records and feedback buffers, compared value for value with Mesa's (feedback floats
// within 1e-4), and the errors and state of glRenderMode, glSelectBuffer, the name
// stack, glFeedbackBuffer and glPassThrough. Compiled twice (diff_util.hpp).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "diff_util.hpp"

#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

constexpr GLuint kSelectSentinel = 0xDEADBEEFu;
constexpr GLfloat kFeedbackSentinel = -7777.0f;
constexpr double kFeedbackTolerance = 1e-4;

// A selection run: `draw` between glRenderMode(GL_SELECT) and glRenderMode(GL_RENDER),
// the hit count and the whole buffer logged.
// `spec_count`, when given, is the value the specification asks for where Mesa departs
// from it: glRenderMode's result is checked against it and the buffer only reported.
template <typename Draw>
void select_run(Log& log, const std::string& label, int size, Draw draw, const std::vector<double>* spec_count = nullptr) {
  std::vector<GLuint> buf(static_cast<std::size_t>(size) + 8, kSelectSentinel);
  glSelectBuffer(size, buf.data());
  glRenderMode(GL_SELECT);
  draw();
  const GLint hits = glRenderMode(GL_RENDER);
  err(log, label + ": errors");
  // (Each entry's rule is set before the next entry is added: the log may move them.)
  Entry& n = log.integer(label + ": hits", hits);
  if (spec_count) n.spec(*spec_count);
  Entry& b = log_typed(log, label + ": buffer", buf.data(), GL_UNSIGNED_INT, static_cast<int>(buf.size()));
  if (spec_count) b.informative();
}

template <typename Draw>
void feedback_run(Log& log, const std::string& label, GLenum type, int size, Draw draw,
                  const std::vector<double>* spec_count = nullptr) {
  std::vector<GLfloat> buf(static_cast<std::size_t>(size) + 8, kFeedbackSentinel);
  glFeedbackBuffer(size, type, buf.data());
  glRenderMode(GL_FEEDBACK);
  draw();
  const GLint count = glRenderMode(GL_RENDER);
  err(log, label + ": errors");
  Entry& n = log.integer(label + ": values", count);
  if (spec_count) n.spec(*spec_count);
  Entry& b = log.floats(label + ": buffer", buf.data(), static_cast<int>(buf.size())).within(kFeedbackTolerance);
  if (spec_count) b.informative();
}

void perspective_view() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glRotatef(20.0f, 1.0f, 0.3f, 0.0f);
}

// Three named quads at different depths, overlapping (hidden surfaces still hit).
void named_quads() {
  glInitNames();
  glPushName(0);
  for (int i = 0; i < 3; ++i) {
    glLoadName(static_cast<GLuint>(10 + i));
    const float z = -0.6f + 0.5f * static_cast<float>(i);
    glBegin(GL_QUADS);
    glVertex3f(-0.5f + 0.2f * i, -0.5f, z);
    glVertex3f(0.5f + 0.2f * i, -0.5f, z + 0.1f);
    glVertex3f(0.5f + 0.2f * i, 0.5f, z);
    glVertex3f(-0.5f + 0.2f * i, 0.5f, z - 0.2f);
    glEnd();
  }
}

}  // namespace

void render_mode_errors(Env& env) {
  Log& log = env.log;
  query_int(log, "GL_RENDER_MODE default", GL_RENDER_MODE, 1);
  query_int(log, "GL_NAME_STACK_DEPTH default", GL_NAME_STACK_DEPTH, 1);
  query_int(log, "GL_SELECTION_BUFFER_SIZE default", GL_SELECTION_BUFFER_SIZE, 1);
  query_int(log, "GL_FEEDBACK_BUFFER_SIZE default", GL_FEEDBACK_BUFFER_SIZE, 1);
  query_int(log, "GL_FEEDBACK_BUFFER_TYPE default", GL_FEEDBACK_BUFFER_TYPE, 1);
  // Name-stack commands outside GL_SELECT are ignored.
  MGL_CALL(log, glPushName(3));
  MGL_CALL(log, glPopName());
  MGL_CALL(log, glLoadName(3));
  MGL_CALL(log, glInitNames());
  MGL_CALL(log, glPassThrough(1.0f));
  query_int(log, "depth after ignored pushes", GL_NAME_STACK_DEPTH, 1);
  log.integer("glRenderMode(bad)", glRenderMode(GL_POINT));
  err(log, "glRenderMode(bad) error");
  // Without a buffer: an error, and the mode changes all the same (Mesa and § 5.2).
  log.integer("glRenderMode(GL_SELECT) without a buffer", glRenderMode(GL_SELECT));
  err(log, "glRenderMode(GL_SELECT) without a buffer: error");
  query_int(log, "GL_RENDER_MODE after it", GL_RENDER_MODE, 1);
  log.integer("back to GL_RENDER", glRenderMode(GL_RENDER));
  err(log, "back to GL_RENDER: error");
  log.integer("glRenderMode(GL_FEEDBACK) without a buffer", glRenderMode(GL_FEEDBACK));
  err(log, "glRenderMode(GL_FEEDBACK) without a buffer: error");
  log.integer("back to GL_RENDER from feedback", glRenderMode(GL_RENDER));
  err(log, "back from feedback: error");

  GLuint sel[64];
  MGL_CALL(log, glSelectBuffer(-1, sel));
  MGL_CALL(log, glSelectBuffer(64, sel));
  query_int(log, "GL_SELECTION_BUFFER_SIZE", GL_SELECTION_BUFFER_SIZE, 1);
  log.integer("enter GL_SELECT", glRenderMode(GL_SELECT));
  err(log, "enter GL_SELECT: error");
  MGL_CALL(log, glSelectBuffer(64, sel));
  MGL_CALL(log, glPopName());
  MGL_CALL(log, glLoadName(1));
  for (int i = 0; i < 64; ++i) glPushName(static_cast<GLuint>(i));
  err(log, "64 pushes");
  query_int(log, "GL_NAME_STACK_DEPTH full", GL_NAME_STACK_DEPTH, 1);
  MGL_CALL(log, glPushName(99));
  query_int(log, "GL_MAX_NAME_STACK_DEPTH", GL_MAX_NAME_STACK_DEPTH, 1);
  MGL_CALL(log, glLoadName(7));
  MGL_CALL(log, glPopName());
  query_int(log, "GL_NAME_STACK_DEPTH after a pop", GL_NAME_STACK_DEPTH, 1);
  MGL_CALL(log, glInitNames());
  query_int(log, "GL_NAME_STACK_DEPTH after glInitNames", GL_NAME_STACK_DEPTH, 1);
  glBegin(GL_POINTS);
  MGL_CALL(log, glPushName(1));
  MGL_CALL(log, glRenderMode(GL_RENDER));
  glEnd();
  err(log, "glEnd");
  log.integer("leave GL_SELECT (no hits)", glRenderMode(GL_RENDER));
  query_int(log, "GL_NAME_STACK_DEPTH after GL_SELECT", GL_NAME_STACK_DEPTH, 1);

  GLfloat fb[64];
  MGL_CALL(log, glFeedbackBuffer(-1, GL_3D, fb));
  MGL_CALL(log, glFeedbackBuffer(8, GL_COLOR, fb));
  MGL_CALL(log, glFeedbackBuffer(8, GL_3D, nullptr));
  query_int(log, "GL_FEEDBACK_BUFFER_SIZE after a null buffer", GL_FEEDBACK_BUFFER_SIZE, 1);
  MGL_CALL(log, glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, fb));
  query_int(log, "GL_FEEDBACK_BUFFER_SIZE", GL_FEEDBACK_BUFFER_SIZE, 1);
  query_int(log, "GL_FEEDBACK_BUFFER_TYPE", GL_FEEDBACK_BUFFER_TYPE, 1);
  log.integer("enter GL_FEEDBACK", glRenderMode(GL_FEEDBACK));
  MGL_CALL(log, glFeedbackBuffer(64, GL_3D, fb));
  query_int(log, "GL_RENDER_MODE in feedback", GL_RENDER_MODE, 1);
  MGL_CALL(log, glPassThrough(2.5f));
  log.integer("leave GL_FEEDBACK", glRenderMode(GL_RENDER));
  log.floats("pass-through values", fb, 2);
  void* p = nullptr;
  glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
  log.flag("GL_FEEDBACK_BUFFER_POINTER is the buffer", p == fb);
  glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
  log.flag("GL_SELECTION_BUFFER_POINTER is the buffer", p == sel);
  err(log, "end");
}

void select_hits(Env& env) {
  Log& log = env.log;
  perspective_view();
  select_run(log, "three named quads", 64, named_quads);
  // Nested names, points, lines, a triangle partly outside the view volume, one wholly
  // outside (no hit), a point on the far plane (depth 1.0).
  select_run(log, "nested names and clipping", 128, [] {
    glInitNames();
    glPushName(1);
    glPushName(2);
    glBegin(GL_POINTS);
    glVertex3f(0.1f, 0.2f, 0.3f);
    glVertex3f(-0.3f, 0.1f, -0.4f);
    glEnd();
    glLoadName(3);
    glBegin(GL_LINES);
    glVertex3f(-0.9f, -0.2f, 0.5f);
    glVertex3f(5.0f, 0.4f, -0.5f);
    glEnd();
    glPopName();
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0.0f);
    glVertex3f(4.0f, -0.5f, 2.5f);
    glVertex3f(0.0f, 0.5f, -1.0f);
    glEnd();
    glPushName(4);
    glBegin(GL_TRIANGLES);
    glVertex3f(20.0f, 20.0f, 0.0f);
    glVertex3f(21.0f, 20.0f, 0.0f);
    glVertex3f(20.0f, 21.0f, 0.0f);
    glEnd();
    glLoadName(5);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 1.0f);
    glVertex3f(0.2f, 0.0f, -1.0f);
    glEnd();
    glLoadName(6);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 0.5f);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
  });
  // Culling: the back face drops, a front face under GL_FRONT culling drops.
  glEnable(GL_CULL_FACE);
  select_run(log, "culled faces", 64, [] {
    glInitNames();
    glPushName(1);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0.0f);
    glVertex3f(0.0f, 0.5f, 0.0f);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glEnd();
    glLoadName(2);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0.2f);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glVertex3f(0.0f, 0.5f, 0.1f);
    glEnd();
    glCullFace(GL_FRONT);
    glLoadName(3);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0.2f);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glVertex3f(0.0f, 0.5f, 0.1f);
    glEnd();
    glLoadName(4);
    glBegin(GL_TRIANGLES);  // zero area: back-facing, kept under GL_FRONT culling
    glVertex3f(-0.5f, -0.5f, 0.2f);
    glVertex3f(0.5f, 0.5f, 0.0f);
    glVertex3f(0.0f, 0.0f, 0.1f);
    glEnd();
    glCullFace(GL_BACK);
  });
  glDisable(GL_CULL_FACE);
  // Polygon mode GL_POINT: the corners hit.
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  select_run(log, "polygon mode GL_POINT", 64, named_quads);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  select_run(log, "polygon mode GL_LINE", 64, named_quads);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  // Polygon offset moves the depths of filled polygons.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(4.0f, 100.0f);
  select_run(log, "polygon offset", 64, named_quads);
  glDisable(GL_POLYGON_OFFSET_FILL);
  // Overflow: the buffer holds less than the records; glRenderMode returns -1.
  select_run(log, "overflow", 7, named_quads);
  select_run(log, "exactly full", 15, named_quads);
  // The commands compiled into a display list.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  named_quads();
  glPopName();
  glPushName(77);
  glBegin(GL_LINE_LOOP);
  glVertex3f(-0.2f, -0.2f, 0.3f);
  glVertex3f(0.2f, -0.2f, 0.3f);
  glVertex3f(0.0f, 0.3f, 0.3f);
  glEnd();
  glEndList();
  select_run(log, "in a display list", 64, [list] { glCallList(list); });
  glDeleteLists(list, 1);
  // Vertex arrays and many primitives per name.
  select_run(log, "a vertex array draw", 64, [] {
    static const GLfloat v[] = {-0.8f, -0.8f, 0.5f, 0.8f, -0.8f, -0.5f, 0.8f, 0.8f, 0.0f, -0.8f, 0.8f, 0.2f};
    static const GLubyte idx[] = {0, 1, 2, 0, 2, 3};
    glInitNames();
    glPushName(9);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, v);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
    glDisableClientState(GL_VERTEX_ARRAY);
  });
  err(log, "end");
}

namespace {

// Every primitive mode, smooth coloured, some of it outside the view volume.
void all_modes() {
  const GLenum modes[] = {GL_POINTS,         GL_LINES,         GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                          GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,      GL_QUAD_STRIP, GL_POLYGON};
  for (GLenum m : modes) {
    glPassThrough(static_cast<GLfloat>(m));
    glBegin(m);
    for (int i = 0; i < 8; ++i) {
      const float a = 0.7f * static_cast<float>(i);
      glColor4f(0.1f * i, 1.0f - 0.1f * i, 0.5f, 0.25f + 0.05f * i);
      const float r = (i & 1) ? 0.6f : 1.3f;
      glVertex3f(r * std::cos(a), r * std::sin(a) * 0.8f, 0.3f * std::sin(2.0f * a));
    }
    glEnd();
  }
}

}  // namespace

void feedback_buffers(Env& env) {
  Log& log = env.log;
  perspective_view();
  const GLenum types[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
  const char* names[] = {"GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE"};
  glTexCoord4f(0.25f, 0.5f, 0.75f, 1.0f);
  for (int t = 0; t < 5; ++t) feedback_run(log, std::string("every mode, ") + names[t], types[t], 2400, all_modes);
  glShadeModel(GL_FLAT);
  feedback_run(log, "flat shading", GL_3D_COLOR, 1600, all_modes);
  glShadeModel(GL_SMOOTH);
  // Polygon modes: line outlines with GL_LINE_RESET_TOKEN, corners, edge flags.
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  feedback_run(log, "polygon modes LINE/POINT", GL_3D_COLOR, 2400, all_modes);
  glShadeModel(GL_FLAT);
  feedback_run(log, "polygon modes, flat", GL_3D_COLOR, 2400, all_modes);
  glShadeModel(GL_SMOOTH);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  // Culling and the front face.
  glEnable(GL_CULL_FACE);
  feedback_run(log, "back faces culled", GL_3D, 1600, all_modes);
  glFrontFace(GL_CW);
  glCullFace(GL_FRONT);
  feedback_run(log, "clockwise front faces culled", GL_3D, 1600, all_modes);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  glDisable(GL_CULL_FACE);
  // Two-sided lighting: back faces report the back colour.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat back[] = {0.9f, 0.2f, 0.1f, 0.7f};
  glMaterialfv(GL_BACK, GL_DIFFUSE, back);
  glNormal3f(0.0f, 0.0f, 1.0f);
  feedback_run(log, "two-sided lighting", GL_3D_COLOR, 2400, all_modes);
  glDisable(GL_LIGHTING);
  // Polygon offset.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(3.0f, 50.0f);
  feedback_run(log, "polygon offset", GL_3D, 1600, all_modes);
  glDisable(GL_POLYGON_OFFSET_FILL);
  // User clip plane and a viewport that is not the whole drawable.
  const GLdouble plane[] = {1.0, 0.5, 0.0, 0.2};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glViewport(5, 3, 40, 30);
  glDepthRange(0.2, 0.9);
  feedback_run(log, "clip plane, viewport and depth range", GL_4D_COLOR_TEXTURE, 3200, all_modes);
  glDisable(GL_CLIP_PLANE0);
  // Overflow and exactly full.
  feedback_run(log, "overflow", GL_3D, 50, all_modes);
  glViewport(0, 0, env.width, env.height);
  glDepthRange(0.0, 1.0);
  // A display list with pass-through tokens.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPassThrough(42.0f);
  all_modes();
  glEndList();
  feedback_run(log, "in a display list", GL_3D_COLOR, 2400, [list] { glCallList(list); });
  glDeleteLists(list, 1);
  err(log, "end");
}

// Edge flags under polygon modes GL_LINE and GL_POINT (§ 2.6.2, § 3.5.4): only the
// flagged edges (corners) are fed back or hit. Mesa 22.3.6 loses every primitive of a
// draw with glEdgeFlag in it once the polygon mode is not GL_FILL (its draw module
// reads no edge flag in these modes: a feedback buffer stays empty, and later draws of
// the context lose primitives too), so the counts are checked against the
// specification and the buffers only reported. Last in its own context for that reason.
// glClear and glAccum write no pixels in selection or feedback (§ 5.2, 5.3; found in
// review: miniGL cleared), nor does a draw; the colour buffer afterwards is compared.
void render_mode_pixels(Env& env) {
  Log& log = env.log;
  glClearColor(0.8f, 0.2f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const auto clear_and_draw = [](float g) {
    glClearColor(0.1f, g, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_RETURN, 1.0f);
    glBegin(GL_TRIANGLES);  // (not glRect: Mesa splits it as quads, rect-flat-provoking-vertex)
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(0.0f, 0.5f);
    glEnd();
  };
  select_run(log, "glClear, glAccum and a triangle in selection", 64, [&] {
    glInitNames();
    glPushName(1);
    clear_and_draw(0.9f);
  });
  feedback_run(log, "glClear, glAccum and a triangle in feedback", GL_2D, 64, [&] { clear_and_draw(0.6f); });
  glFinish();
  log_pixels(log, env, "colour buffer after selection and feedback");
  clear_and_draw(0.4f);
  glFinish();
  err(log, "the same in GL_RENDER: errors");
  log_pixels(log, env, "colour buffer after the same in GL_RENDER");
}

void render_mode_edge_flags(Env& env) {
  Log& log = env.log;
  perspective_view();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  // Triangle 1: only the edge from its second vertex; triangle 2: none (no hit); the
  // polygon in GL_POINT mode: every corner.
  const std::vector<double> hits = {2};
  select_run(log, "selection with edge flags", 64, [] {
    glInitNames();
    glPushName(1);
    glBegin(GL_TRIANGLES);
    glEdgeFlag(GL_FALSE);
    glVertex3f(-0.5f, -0.5f, 0.9f);
    glEdgeFlag(GL_TRUE);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glEdgeFlag(GL_FALSE);
    glVertex3f(0.0f, 0.5f, -0.3f);
    glEnd();
    glLoadName(2);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0.9f);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glVertex3f(0.0f, 0.5f, -0.3f);
    glEnd();
    glEdgeFlag(GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glLoadName(3);
    glBegin(GL_POLYGON);
    glVertex3f(-0.5f, -0.5f, 0.4f);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glVertex3f(0.6f, 0.5f, -0.3f);
    glVertex3f(-0.4f, 0.6f, 0.1f);
    glEnd();
  }, &hits);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  // The quad's edge from its second vertex is off (3 lines), the polygon's too (4 lines
  // of its 5): 7 lines of 7 values in GL_3D.
  const std::vector<double> values = {49};
  feedback_run(log, "feedback with edge flags", GL_3D, 400, [] {
    glBegin(GL_QUADS);
    glEdgeFlag(GL_TRUE);
    glVertex3f(-0.5f, -0.5f, 0.0f);
    glEdgeFlag(GL_FALSE);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glEdgeFlag(GL_TRUE);
    glVertex3f(0.5f, 0.5f, 0.0f);
    glVertex3f(-0.5f, 0.5f, 0.0f);
    glEnd();
    glBegin(GL_POLYGON);
    glVertex3f(-0.5f, -0.5f, 0.5f);
    glEdgeFlag(GL_FALSE);
    glVertex3f(0.5f, -0.5f, 0.5f);
    glEdgeFlag(GL_TRUE);
    glVertex3f(0.7f, 0.2f, 0.5f);
    glVertex3f(0.5f, 0.5f, 0.5f);
    glVertex3f(-0.5f, 0.5f, 0.5f);
    glEnd();
  }, &values);
  err(log, "end");
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {
const GLubyte kBitmapBits[8] = {0xF0, 0x0F, 0xAA, 0x55, 0xFF, 0x00, 0x81, 0x7E};
}  // namespace

// Raster positions and bitmaps in the render modes (§ 5.2, § 5.3): a valid glRasterPos
// or glWindowPos is a hit at its z, an invalid one is nothing; glBitmap records no hit
// and writes GL_BITMAP_TOKEN with the raster position, colour and unit 0's coordinates
// in feedback, then moves the position as in GL_RENDER.
void render_modes_raster_pos(Env& env) {
  Log& log = env.log;
  perspective_view();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  select_run(log, "select: raster positions", 64, [] {
    glInitNames();
    glPushName(1);
    glRasterPos3f(0.1f, 0.2f, 0.3f);
    glLoadName(2);
    glRasterPos3f(0.0f, 0.0f, -20.0f);  // behind the far plane: invalid, no hit
    glLoadName(3);
    glRasterPos3f(-0.4f, 0.1f, 0.9f);
    glRasterPos3f(0.4f, -0.2f, -1.5f);
    glLoadName(4);
    glWindowPos3f(5.0f, 6.0f, 0.25f);
    glWindowPos3f(7.0f, 6.0f, 0.75f);
    glLoadName(5);
    glBitmap(8, 8, 0.0f, 0.0f, 3.0f, 1.0f, kBitmapBits);  // no hit
    glLoadName(6);
  });
  for (GLenum type : {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE}) {
    feedback_run(log, "feedback: bitmaps, type " + hex(type), type, 200, [] {
      glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
      glTexCoord4f(0.5f, 0.25f, 0.125f, 2.0f);
      glRasterPos3f(0.1f, 0.2f, 0.3f);
      glBitmap(8, 8, 1.5f, 0.5f, 3.0f, -2.0f, kBitmapBits);
      glBitmap(0, 0, 0.0f, 0.0f, 4.0f, 1.0f, nullptr);
      glColor4f(1.0f, 0.0f, 0.0f, 1.0f);  // the raster colour stays
      glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, kBitmapBits);
      glPassThrough(99.0f);
      glRasterPos3f(0.0f, 0.0f, -20.0f);  // invalid: no token
      glBitmap(8, 8, 0.0f, 0.0f, 1.0f, 1.0f, kBitmapBits);
      glWindowPos2f(3.0f, 4.0f);
      glBitmap(8, 8, 0.0f, 0.0f, 1.0f, 1.0f, kBitmapBits);
    });
    query_float(log, "raster position after feedback", GL_CURRENT_RASTER_POSITION, 4);
  }
  // glDrawPixels' token whatever the size, glCopyPixels' only for a copy of some size,
  // neither at an invalid raster position; nothing drawn, no hit in selection.
  static const GLubyte kImage[4 * 4 * 4] = {255, 0, 0, 255, 0, 255, 0, 255};
  for (GLenum type : {GL_2D, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE}) {
    feedback_run(log, "feedback: pixel rectangles, type " + hex(type), type, 200, [] {
      glColor4f(0.3f, 0.5f, 0.7f, 0.9f);
      glTexCoord4f(0.25f, 0.5f, 0.75f, 1.0f);
      glRasterPos3f(0.2f, -0.1f, 0.4f);
      glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, kImage);
      glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, kImage);
      glCopyPixels(0, 0, 4, 4, GL_COLOR);
      glCopyPixels(0, 0, 0, 4, GL_COLOR);
      glPassThrough(7.0f);
      glRasterPos3f(0.0f, 0.0f, -20.0f);  // invalid: no token
      glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, kImage);
      glCopyPixels(0, 0, 4, 4, GL_DEPTH);
    });
  }
  select_run(log, "selection: pixel rectangles", 64, [] {
    glInitNames();
    glPushName(9);
    glRasterPos3f(0.2f, -0.1f, 0.4f);  // the hit
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, kImage);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
  });
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

// Each vertex's own texture coordinates in feedback, interpolated where the clipper
// cuts: unit 0 disabled passes them through (no texture matrix), enabled with a texture
// applies texgen and the texture matrix.
void feedback_texcoords(Env& env) {
  Log& log = env.log;
  perspective_view();
  auto triangles = [] {
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-0.5f, -0.5f, 0.0f);
    glTexCoord3f(1.0f, 0.5f, 0.25f);
    glVertex3f(0.5f, -0.4f, 0.2f);
    glTexCoord4f(0.5f, 1.0f, 0.0f, 2.0f);
    glVertex3f(0.0f, 0.6f, -0.1f);
    // Across the left edge: cut, the coordinates interpolated.
    glTexCoord2f(0.0f, 1.0f);
    glVertex3f(-3.0f, 0.0f, 0.0f);
    glTexCoord2f(1.0f, 1.0f);
    glVertex3f(0.2f, 0.1f, 0.0f);
    glTexCoord2f(0.5f, 0.0f);
    glVertex3f(0.0f, -0.3f, 0.5f);
    glEnd();
    glBegin(GL_LINES);
    glTexCoord1f(0.75f);
    glVertex3f(-0.2f, 0.3f, 0.0f);
    glTexCoord2f(0.25f, 0.5f);
    glVertex3f(5.0f, 0.3f, 0.0f);
    glEnd();
    glBegin(GL_POINTS);
    glTexCoord4f(9.0f, 8.0f, 7.0f, 6.0f);
    glVertex3f(0.1f, 0.1f, 0.1f);
    glEnd();
  };
  feedback_run(log, "feedback: texture coordinates, unit 0 disabled", GL_4D_COLOR_TEXTURE, 400, triangles);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glScalef(2.0f, 3.0f, 1.0f);
  glTranslatef(0.5f, 0.0f, 0.0f);
  glMatrixMode(GL_MODELVIEW);
  feedback_run(log, "feedback: texture matrix, unit 0 disabled", GL_3D_COLOR_TEXTURE, 400, triangles);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const GLubyte texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  feedback_run(log, "feedback: texture matrix, unit 0 textured", GL_3D_COLOR_TEXTURE, 400, triangles);
  const GLfloat plane[4] = {0.5f, 0.25f, 0.0f, 0.125f};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
  glEnable(GL_TEXTURE_GEN_S);
  feedback_run(log, "feedback: texgen and matrix, unit 0 textured", GL_4D_COLOR_TEXTURE, 400, triangles);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &tex);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
