// Differential sequences, part 1: GL errors and "no state change on error" (GL 1.5
// § 2.5 and the error clauses of each command). Compiled twice, against miniGL's headers
// (MGL_SCENE_SIDE=minigl) and Mesa's (MGL_SCENE_SIDE=mesa); see diff_util.hpp.
// Mesa's gl.h declares GL 1.4 and 1.5 commands only with GL_GLEXT_PROTOTYPES.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

// --- 1. Errors and "no state change on error" ---------------------------------------

void errors_enable(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  // Neither GL 1.5 nor any extension Mesa exposes makes these capabilities.
  const GLenum bad[] = {0, GL_TRIANGLES, GL_RGBA, GL_FRONT, GL_CLIP_PLANE0 + 8, GL_LIGHT0 + 8, 0xFFFF, GL_TEXTURE};
  for (GLenum cap : bad) {
    const std::string c = hex(cap);
    glEnable(cap);
    err(log, "glEnable(" + c + ")");
    glDisable(cap);
    err(log, "glDisable(" + c + ")");
    log.flag("glIsEnabled(" + c + ") returns GL_FALSE", glIsEnabled(cap) == GL_FALSE);
    err(log, "glIsEnabled(" + c + ")");
  }
  // The rejected calls changed no capability.
  log_capabilities(log, "after rejected glEnable");
  // Client-state arrays are glIsEnabled values in GL 1.5 (table 6.7), not glEnable ones.
  const std::pair<GLenum, const char*> arrays[] = {
      {GL_VERTEX_ARRAY, "GL_VERTEX_ARRAY"}, {GL_NORMAL_ARRAY, "GL_NORMAL_ARRAY"},
      {GL_COLOR_ARRAY, "GL_COLOR_ARRAY"}, {GL_INDEX_ARRAY, "GL_INDEX_ARRAY"},
      {GL_TEXTURE_COORD_ARRAY, "GL_TEXTURE_COORD_ARRAY"}, {GL_EDGE_FLAG_ARRAY, "GL_EDGE_FLAG_ARRAY"},
      {GL_FOG_COORD_ARRAY, "GL_FOG_COORD_ARRAY"}, {GL_SECONDARY_COLOR_ARRAY, "GL_SECONDARY_COLOR_ARRAY"}};
  for (const auto& [cap, name] : arrays) {
    // miniGL has no vertex arrays yet: a known gap until they land.
    log.flag(std::string("glIsEnabled(") + name + ")", glIsEnabled(cap) != GL_FALSE).gap();
    err(log, std::string("glIsEnabled(") + name + ")").gap();
  }
  // Valid toggles work after the errors.
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_DITHER);
  err(log, "valid glEnable/glDisable");
  log_capabilities(log, "after valid toggles");
}

void errors_matrix_mode(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const GLenum bad[] = {0, GL_MODELVIEW + 3, GL_TRIANGLES, 0xFFFFFFFFu};
  for (GLenum mode : bad) {
    glMatrixMode(mode);
    err(log, "glMatrixMode(" + hex(mode) + ")");
    query_int(log, "GL_MATRIX_MODE unchanged", GL_MATRIX_MODE, 1);
  }
  glMatrixMode(GL_PROJECTION);
  err(log, "glMatrixMode(GL_PROJECTION)");
  glMatrixMode(0x1703);
  err(log, "glMatrixMode(0x1703) from projection");
  query_int(log, "GL_MATRIX_MODE still projection", GL_MATRIX_MODE, 1);
  glMatrixMode(GL_TEXTURE);
  query_int(log, "GL_MATRIX_MODE texture", GL_MATRIX_MODE, 1);
  glMatrixMode(GL_MODELVIEW);
  err(log, "back to modelview");
}

// Push to the stack's maximum, overflow once, pop to the bottom, underflow once: the
// errors, the depths and the top matrix (unchanged by a failing push or pop).
static void exercise_stack(Log& log, GLenum mode, const char* name, GLenum depth_pname, GLenum max_pname,
                    GLenum matrix_pname) {
  const std::string n = name;
  glMatrixMode(mode);
  GLint max_depth = 0;
  glGetIntegerv(max_pname, &max_depth);
  // GL 1.5 minimums are 32 / 2 / 2; Mesa has 32 / 32 / 10. Only the behaviour at the
  // limit is compared, not the limit.
  log.integer(n + ": maximum depth", max_depth).informative();
  err(log, n + ": query maximum");
  const GLfloat m[16] = {1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9.5f, 0, 10, 11, 12, 1};
  glLoadMatrixf(m);
  int push_errors = 0;
  for (GLint i = 1; i < max_depth && i < 1000; ++i) {
    glPushMatrix();
    if (glGetError() != GL_NO_ERROR) ++push_errors;
  }
  log.integer(n + ": errors while pushing to the maximum", push_errors);
  GLint depth = 0;
  glGetIntegerv(depth_pname, &depth);
  log.flag(n + ": depth reached the maximum", depth == max_depth);
  glTranslatef(1, 2, 3);  // the top now differs from the entry below it
  GLfloat top[16];
  glGetFloatv(matrix_pname, top);
  glPushMatrix();
  err(log, n + ": push beyond the maximum");
  glGetIntegerv(depth_pname, &depth);
  log.flag(n + ": depth unchanged by the overflow", depth == max_depth);
  log_matrix(log, n + ": top unchanged by the overflow", matrix_pname);
  log.floats(n + ": top before the overflow", top, 16);
  glPushMatrix();
  glPushMatrix();
  err(log, n + ": two more overflowing pushes");
  int pop_errors = 0;
  for (GLint i = 1; i < max_depth && i < 1000; ++i) {
    glPopMatrix();
    if (glGetError() != GL_NO_ERROR) ++pop_errors;
  }
  log.integer(n + ": errors while popping to the bottom", pop_errors);
  query_int(log, n + ": depth at the bottom", depth_pname, 1);
  log_matrix(log, n + ": bottom matrix restored", matrix_pname);
  glPopMatrix();
  err(log, n + ": pop below the bottom");
  query_int(log, n + ": depth after the underflow", depth_pname, 1);
  log_matrix(log, n + ": matrix unchanged by the underflow", matrix_pname);
  glMatrixMode(GL_MODELVIEW);
}

void errors_matrix_stacks(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  exercise_stack(log, GL_MODELVIEW, "modelview", GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH,
                 GL_MODELVIEW_MATRIX);
  exercise_stack(log, GL_PROJECTION, "projection", GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH,
                 GL_PROJECTION_MATRIX);
  exercise_stack(log, GL_TEXTURE, "texture", GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH,
                 GL_TEXTURE_MATRIX);
  // The stacks are separate: filling one leaves the others alone.
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  err(log, "projection push");
  query_int(log, "modelview depth while projection pushed", GL_MODELVIEW_STACK_DEPTH, 1);
  query_int(log, "texture depth while projection pushed", GL_TEXTURE_STACK_DEPTH, 1);
  query_int(log, "projection depth", GL_PROJECTION_STACK_DEPTH, 1);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  err(log, "projection pop");
}

void errors_frustum_ortho(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const GLfloat m[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1};
  glLoadMatrixf(m);
  struct Args {
    double l, r, b, t, n, f;
    const char* what;
  };
  const Args frustums[] = {
      {-1, 1, -1, 1, 0, 10, "near 0"},      {-1, 1, -1, 1, -1, 10, "near negative"},
      {-1, 1, -1, 1, 1, 0, "far 0"},        {-1, 1, -1, 1, 1, -5, "far negative"},
      {1, 1, -1, 1, 1, 10, "left == right"}, {-1, 1, 2, 2, 1, 10, "bottom == top"},
      {-1, 1, -1, 1, 3, 3, "near == far"},
  };
  for (const Args& a : frustums) {
    glFrustum(a.l, a.r, a.b, a.t, a.n, a.f);
    err(log, std::string("glFrustum ") + a.what);
    log_matrix(log, std::string("matrix unchanged by glFrustum ") + a.what, GL_MODELVIEW_MATRIX);
  }
  const Args orthos[] = {
      {1, 1, -1, 1, -1, 1, "left == right"},
      {-1, 1, 2, 2, -1, 1, "bottom == top"},
      {-1, 1, -1, 1, 4, 4, "near == far"},
  };
  for (const Args& a : orthos) {
    glOrtho(a.l, a.r, a.b, a.t, a.n, a.f);
    err(log, std::string("glOrtho ") + a.what);
    log_matrix(log, std::string("matrix unchanged by glOrtho ") + a.what, GL_MODELVIEW_MATRIX);
  }
  // Legal extremes: reversed ranges, far < near and a negative near plane for glOrtho.
  glLoadIdentity();
  glOrtho(1, -1, 1, -1, 1, -1);
  err(log, "glOrtho reversed ranges");
  log_matrix(log, "glOrtho reversed ranges", GL_MODELVIEW_MATRIX);
  glLoadIdentity();
  glFrustum(1, -1, 1, -1, 2, 1);
  err(log, "glFrustum far < near");
  log_matrix(log, "glFrustum far < near", GL_MODELVIEW_MATRIX);
}

void errors_begin_end(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const GLenum bad_modes[] = {GL_POLYGON + 6, 0xFFFF, 0x20};
  for (GLenum mode : bad_modes) {
    glBegin(mode);
    err(log, "glBegin(" + hex(mode) + ")");
    // The failed glBegin did not start a primitive: commands outside Begin/End work.
    glViewport(1, 2, 3, 4);
    err(log, "glViewport after the failed glBegin(" + hex(mode) + ")");
    query_int(log, "viewport after the failed glBegin", GL_VIEWPORT, 4);
    glEnd();
    err(log, "glEnd after the failed glBegin(" + hex(mode) + ")");
  }
  // GL_LINES_ADJACENCY (0xA) is not a GL 1.5 primitive; Mesa's GL 4.5 context knows it.
  glBegin(0xA);
  err(log, "glBegin(0xA)").spec({double(GL_INVALID_ENUM)});
  glEnd();
  glGetError();

  glEnd();
  err(log, "glEnd without glBegin");
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glBegin(GL_LINES);
  glVertex2f(1, 0);
  glVertex2f(0, 1);
  glEnd();
  err(log, "nested glBegin (reported after glEnd)");
  glEnd();
  err(log, "glEnd after the nested primitive ended");

  // Every primitive mode is accepted.
  for (GLenum mode = GL_POINTS; mode <= GL_POLYGON; ++mode) {
    glBegin(mode);
    glEnd();
    err(log, "glBegin/glEnd(" + hex(mode) + ")");
  }
  // The first error survives a Begin/End pair and later errors.
  glEnable(0);
  glBegin(GL_POINTS);
  glVertex2f(0, 0);
  glEnd();
  glEnd();
  err(log, "first error kept across glBegin/glEnd");
  err(log, "cleared");
}

// A command illegal between glBegin and glEnd: it records GL_INVALID_OPERATION and has
// no effect; `check` logs the state it would have changed.
template <typename Call, typename Check>
static void inside(Log& log, const std::string& what, Call call, Check check) {
  glBegin(GL_POINTS);
  call();
  glEnd();
  err(log, what + " inside glBegin/glEnd");
  check(what);
}

void errors_inside_begin_end(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glClearColor(0, 1, 0, 1);
  glFinish();
  auto none = [](const std::string&) {};
  inside(log, "glClear", [] { glClear(GL_COLOR_BUFFER_BIT); }, [&](const std::string& w) {
    log_pixels(log, env, w + ": colour buffer unchanged");
  });
  inside(log, "glViewport", [] { glViewport(1, 2, 3, 4); },
         [&](const std::string& w) { query_int(log, w + ": viewport unchanged", GL_VIEWPORT, 4); });
  inside(log, "glScissor", [] { glScissor(1, 2, 3, 4); },
         [&](const std::string& w) { query_int(log, w + ": scissor box unchanged", GL_SCISSOR_BOX, 4); });
  inside(log, "glMatrixMode", [] { glMatrixMode(GL_PROJECTION); },
         [&](const std::string& w) { query_int(log, w + ": matrix mode unchanged", GL_MATRIX_MODE, 1); });
  inside(log, "glEnable", [] { glEnable(GL_CULL_FACE); },
         [&](const std::string& w) { log.flag(w + ": GL_CULL_FACE still off", glIsEnabled(GL_CULL_FACE) != 0); });
  inside(log, "glDisable", [] { glDisable(GL_DITHER); },
         [&](const std::string& w) { log.flag(w + ": GL_DITHER still on", glIsEnabled(GL_DITHER) != 0); });
  inside(log, "glFinish", [] { glFinish(); }, none);
  inside(log, "glFlush", [] { glFlush(); }, none);
  inside(log, "glLoadIdentity", [] { glLoadIdentity(); }, none);
  inside(log, "glTranslatef", [] { glTranslatef(1, 2, 3); },
         [&](const std::string& w) { log_matrix(log, w + ": modelview unchanged", GL_MODELVIEW_MATRIX); });
  inside(log, "glRotatef", [] { glRotatef(30, 0, 0, 1); },
         [&](const std::string& w) { log_matrix(log, w + ": modelview unchanged", GL_MODELVIEW_MATRIX); });
  inside(log, "glScalef", [] { glScalef(2, 2, 2); },
         [&](const std::string& w) { log_matrix(log, w + ": modelview unchanged", GL_MODELVIEW_MATRIX); });
  inside(log, "glOrtho", [] { glOrtho(0, 1, 0, 1, -1, 1); },
         [&](const std::string& w) { log_matrix(log, w + ": modelview unchanged", GL_MODELVIEW_MATRIX); });
  inside(log, "glFrustum", [] { glFrustum(-1, 1, -1, 1, 1, 2); },
         [&](const std::string& w) { log_matrix(log, w + ": modelview unchanged", GL_MODELVIEW_MATRIX); });
  inside(log, "glPushMatrix", [] { glPushMatrix(); },
         [&](const std::string& w) { query_int(log, w + ": depth unchanged", GL_MODELVIEW_STACK_DEPTH, 1); });
  inside(log, "glPopMatrix", [] { glPopMatrix(); },
         [&](const std::string& w) { query_int(log, w + ": depth unchanged", GL_MODELVIEW_STACK_DEPTH, 1); });
  inside(log, "glDepthFunc", [] { glDepthFunc(GL_ALWAYS); },
         [&](const std::string& w) { query_int(log, w + ": unchanged", GL_DEPTH_FUNC, 1); });
  inside(log, "glDepthMask", [] { glDepthMask(GL_FALSE); },
         [&](const std::string& w) { query_int(log, w + ": unchanged", GL_DEPTH_WRITEMASK, 1); });
  inside(log, "glDepthRange", [] { glDepthRange(0.25, 0.5); },
         [&](const std::string& w) { query_float(log, w + ": unchanged", GL_DEPTH_RANGE, 2); });
  inside(log, "glClearDepth", [] { glClearDepth(0.25); },
         [&](const std::string& w) { query_float(log, w + ": unchanged", GL_DEPTH_CLEAR_VALUE, 1); });
  inside(log, "glClearColor", [] { glClearColor(0.5f, 0.5f, 0.5f, 0.5f); },
         [&](const std::string& w) { query_float(log, w + ": unchanged", GL_COLOR_CLEAR_VALUE, 4); });
  inside(log, "glCullFace", [] { glCullFace(GL_FRONT); },
         [&](const std::string& w) { query_int(log, w + ": unchanged", GL_CULL_FACE_MODE, 1); });
  inside(log, "glFrontFace", [] { glFrontFace(GL_CW); },
         [&](const std::string& w) { query_int(log, w + ": unchanged", GL_FRONT_FACE, 1); });
  inside(log, "glPolygonMode", [] { glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); },
         [&](const std::string& w) { query_int(log, w + ": unchanged", GL_POLYGON_MODE, 2); });
  inside(log, "glShadeModel", [] { glShadeModel(GL_FLAT); },
         [&](const std::string& w) { query_int(log, w + ": unchanged", GL_SHADE_MODEL, 1); });
  inside(log, "glHint", [] { glHint(GL_FOG_HINT, GL_NICEST); },
         [&](const std::string& w) { query_int(log, w + ": unchanged", GL_FOG_HINT, 1); });
  inside(log, "glLineWidth", [] { glLineWidth(3); },
         [&](const std::string& w) { query_float(log, w + ": unchanged", GL_LINE_WIDTH, 1); });
  inside(log, "glPointSize", [] { glPointSize(3); },
         [&](const std::string& w) { query_float(log, w + ": unchanged", GL_POINT_SIZE, 1); });
  inside(log, "glLineStipple", [] { glLineStipple(3, 0x0F0F); },
         [&](const std::string& w) { query_int(log, w + ": unchanged", GL_LINE_STIPPLE_PATTERN, 1); });
  inside(log, "glPolygonOffset", [] { glPolygonOffset(1, 2); },
         [&](const std::string& w) { query_float(log, w + ": unchanged", GL_POLYGON_OFFSET_UNITS, 1); });
  inside(log, "glPixelStorei", [] { glPixelStorei(GL_PACK_ALIGNMENT, 1); },
         [&](const std::string& w) { query_int(log, w + ": unchanged", GL_PACK_ALIGNMENT, 1); });
  inside(log, "glClipPlane", [] {
    const GLdouble eq[4] = {1, 2, 3, 4};
    glClipPlane(GL_CLIP_PLANE0, eq);
  }, [&](const std::string& w) { log_clip_plane(log, w + ": plane unchanged", GL_CLIP_PLANE0); });
  inside(log, "glReadPixels", [&] {
    std::uint8_t px[16];
    std::memset(px, 0xA5, sizeof px);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    log.bytes("glReadPixels inside: output untouched", px, sizeof px);
  }, none);
  inside(log, "glGetIntegerv", [&] {
    GLint v[4] = {-7, -7, -7, -7};
    glGetIntegerv(GL_VIEWPORT, v);
    log.integers("glGetIntegerv inside: output untouched", v, 4);
  }, none);
  inside(log, "glGetFloatv", [&] {
    GLfloat v[4] = {-7, -7, -7, -7};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, v);
    log.floats("glGetFloatv inside: output untouched", v, 4);
  }, none);
  inside(log, "glGetBooleanv", [&] {
    GLboolean v[4] = {7, 7, 7, 7};
    glGetBooleanv(GL_DEPTH_WRITEMASK, v);
    log.booleans("glGetBooleanv inside: output untouched", v, 4);
  }, none);
  inside(log, "glGetDoublev", [&] {
    GLdouble v[4] = {-7, -7, -7, -7};
    glGetDoublev(GL_DEPTH_RANGE, v);
    log.doubles("glGetDoublev inside: output untouched", v, 4);
  }, none);
  inside(log, "glIsEnabled", [&] { log.flag("glIsEnabled inside returns GL_FALSE", glIsEnabled(GL_DITHER) == GL_FALSE); },
         none);
  inside(log, "glGetString", [&] { log.flag("glGetString inside returns NULL", glGetString(GL_VENDOR) == nullptr); },
         none);
  inside(log, "glGetError", [&] { log.error("glGetError inside returns", glGetError()); }, none);
  inside(log, "glGetClipPlane", [&] {
    GLdouble eq[4] = {-7, -7, -7, -7};
    glGetClipPlane(GL_CLIP_PLANE0, eq);
    log.doubles("glGetClipPlane inside: output untouched", eq, 4);
  }, none);
  inside(log, "glRectf", [] { glRectf(0, 0, 1, 1); }, none);
  // Legal inside: glVertex, glColor, glNormal, glEdgeFlag.
  glBegin(GL_POINTS);
  glColor4f(0.25f, 0.5f, 0.75f, 1);
  glNormal3f(0, 1, 0);
  glEdgeFlag(GL_FALSE);
  glVertex3f(100, 100, 0);
  glEnd();
  err(log, "glColor/glNormal/glEdgeFlag/glVertex inside glBegin/glEnd");
  query_float(log, "current colour set inside", GL_CURRENT_COLOR, 4);
  query_float(log, "current normal set inside", GL_CURRENT_NORMAL, 3);
  query_int(log, "edge flag set inside", GL_EDGE_FLAG, 1);
}

void errors_viewport_scissor(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glViewport(1, 2, 30, 20);
  glScissor(3, 4, 10, 12);
  err(log, "valid viewport and scissor");
  const GLint bad[][4] = {{0, 0, -1, 10}, {0, 0, 10, -1}, {0, 0, -1, -1}, {5, 5, -100000, 3}};
  for (const auto& b : bad) {
    const std::string a = std::to_string(b[2]) + "x" + std::to_string(b[3]);
    glViewport(b[0], b[1], b[2], b[3]);
    err(log, "glViewport " + a);
    query_int(log, "viewport unchanged by " + a, GL_VIEWPORT, 4);
    glScissor(b[0], b[1], b[2], b[3]);
    err(log, "glScissor " + a);
    query_int(log, "scissor unchanged by " + a, GL_SCISSOR_BOX, 4);
  }
  // Legal: zero size, negative origin, sizes beyond the maximum (clamped for the viewport).
  glViewport(-5, -6, 0, 0);
  err(log, "glViewport zero size, negative origin");
  query_int(log, "viewport zero size, negative origin", GL_VIEWPORT, 4);
  glViewport(0, 0, 100000, 100000);
  err(log, "glViewport huge");
  query_int(log, "viewport huge (clamped to GL_MAX_VIEWPORT_DIMS)", GL_VIEWPORT, 4);
  glScissor(-5, -6, 100000, 0);
  err(log, "glScissor negative origin, huge width");
  query_int(log, "scissor negative origin, huge width", GL_SCISSOR_BOX, 4);
}

void errors_state_enums(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  for (GLenum f : {GLenum(0), GLenum(GL_NEVER - 1), GLenum(GL_ALWAYS + 1), GLenum(GL_LESS | 0x10000)}) {
    glDepthFunc(f);
    err(log, "glDepthFunc(" + hex(f) + ")");
  }
  query_int(log, "GL_DEPTH_FUNC unchanged", GL_DEPTH_FUNC, 1);
  for (GLenum f = GL_NEVER; f <= GL_ALWAYS; ++f) {
    glDepthFunc(f);
    err(log, "glDepthFunc(" + hex(f) + ")");
    query_int(log, "GL_DEPTH_FUNC", GL_DEPTH_FUNC, 1);
  }
  glDepthFunc(GL_LESS);

  for (GLenum m : {GLenum(0), GLenum(GL_FRONT_LEFT), GLenum(GL_LEFT), GLenum(GL_CCW), GLenum(GL_BACK + 0x100)}) {
    glCullFace(m);
    err(log, "glCullFace(" + hex(m) + ")");
  }
  query_int(log, "GL_CULL_FACE_MODE unchanged", GL_CULL_FACE_MODE, 1);
  for (GLenum m : {GLenum(GL_FRONT), GLenum(GL_FRONT_AND_BACK), GLenum(GL_BACK)}) {
    glCullFace(m);
    err(log, "glCullFace(" + hex(m) + ")");
    query_int(log, "GL_CULL_FACE_MODE", GL_CULL_FACE_MODE, 1);
  }

  for (GLenum m : {GLenum(0), GLenum(GL_FRONT), GLenum(GL_CW + 2), GLenum(GL_CCW + 1)}) {
    glFrontFace(m);
    err(log, "glFrontFace(" + hex(m) + ")");
  }
  query_int(log, "GL_FRONT_FACE unchanged", GL_FRONT_FACE, 1);
  glFrontFace(GL_CW);
  err(log, "glFrontFace(GL_CW)");
  query_int(log, "GL_FRONT_FACE", GL_FRONT_FACE, 1);
  glFrontFace(GL_CCW);

  const GLenum bad_faces[] = {0, GL_LEFT, GL_FRONT_LEFT, GL_FILL};
  for (GLenum f : bad_faces) {
    glPolygonMode(f, GL_LINE);
    err(log, "glPolygonMode(" + hex(f) + ", GL_LINE)");
  }
  const GLenum bad_modes[] = {0, GL_TRIANGLES, GL_POINT - 1, GL_FILL + 1, GL_LINES};
  for (GLenum m : bad_modes) {
    glPolygonMode(GL_FRONT_AND_BACK, m);
    err(log, "glPolygonMode(GL_FRONT_AND_BACK, " + hex(m) + ")");
  }
  query_int(log, "GL_POLYGON_MODE unchanged", GL_POLYGON_MODE, 2);
  glPolygonMode(GL_FRONT, GL_LINE);
  query_int(log, "GL_POLYGON_MODE front line", GL_POLYGON_MODE, 2);
  glPolygonMode(GL_BACK, GL_POINT);
  query_int(log, "GL_POLYGON_MODE back point", GL_POLYGON_MODE, 2);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  err(log, "valid glPolygonMode");

  for (GLenum m : {GLenum(0), GLenum(GL_FLAT - 1), GLenum(GL_SMOOTH + 1), GLenum(GL_FILL)}) {
    glShadeModel(m);
    err(log, "glShadeModel(" + hex(m) + ")");
  }
  query_int(log, "GL_SHADE_MODEL unchanged", GL_SHADE_MODEL, 1);
  glShadeModel(GL_FLAT);
  query_int(log, "GL_SHADE_MODEL flat", GL_SHADE_MODEL, 1);
  glShadeModel(GL_SMOOTH);

  for (GLenum t : {GLenum(0), GLenum(GL_FOG), GLenum(GL_LINE_SMOOTH), GLenum(GL_PERSPECTIVE_CORRECTION_HINT - 1)}) {
    glHint(t, GL_NICEST);
    err(log, "glHint(" + hex(t) + ", GL_NICEST)");
  }
  for (GLenum m : {GLenum(0), GLenum(GL_DONT_CARE - 1), GLenum(GL_NICEST + 1), GLenum(GL_TRUE)}) {
    glHint(GL_FOG_HINT, m);
    err(log, "glHint(GL_FOG_HINT, " + hex(m) + ")");
  }
  query_int(log, "GL_FOG_HINT unchanged", GL_FOG_HINT, 1);
  const GLenum hints[] = {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
                          GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT, GL_TEXTURE_COMPRESSION_HINT};
  GLenum mode = GL_FASTEST;
  for (GLenum h : hints) {
    glHint(h, mode);
    err(log, "glHint(" + hex(h) + ", " + hex(mode) + ")");
    query_int(log, "hint " + hex(h), h, 1);
    mode = mode == GL_FASTEST ? GL_NICEST : GL_FASTEST;
  }
}

void errors_clear(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  err(log, "valid glClear");
  glClearColor(0, 0, 1, 1);
  const GLbitfield bad[] = {0x1, GL_COLOR_BUFFER_BIT | 0x80000000u, GL_COLOR_BUFFER_BIT | 0x2, 0xFFFFFFFFu,
                            GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT};
  for (GLbitfield mask : bad) {
    glClear(mask);
    err(log, "glClear(" + hex(mask) + ")");
  }
  glFinish();
  log_pixels(log, env, "colour buffer unchanged by the rejected clears");
  glClear(0);
  err(log, "glClear(0)");
  glClear(GL_ACCUM_BUFFER_BIT);
  err(log, "glClear(GL_ACCUM_BUFFER_BIT) without an accumulation buffer");
  glFinish();
  log_pixels(log, env, "colour buffer unchanged by glClear(0)");
}

// A cleared colour and depth buffer with one pixel, (2, 1), of another colour.
static void read_pixels_setup(Env& env) {
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClearDepth(0.25);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, env.width, 0, env.height, -1, 1);
  glBegin(GL_POINTS);
  glColor4f(1.0f, 0.0f, 0.5f, 0.01f);
  glVertex2f(2.5f, 1.5f);
  glEnd();
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
}

void errors_read_pixels(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  read_pixels_setup(env);
  std::vector<std::uint8_t> out(4096);
  auto read = [&](const std::string& what, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type) {
    std::fill(out.begin(), out.end(), 0xA5);
    glReadPixels(x, y, w, h, format, type, out.data());
    err(log, "glReadPixels " + what);
    log.flag("glReadPixels " + what + ": output untouched",
             std::all_of(out.begin(), out.end(), [](std::uint8_t b) { return b == 0xA5; }));
  };
  read("format 0", 0, 0, 2, 2, 0, GL_UNSIGNED_BYTE);
  read("format GL_TRIANGLES", 0, 0, 2, 2, GL_TRIANGLES, GL_UNSIGNED_BYTE);
  read("format GL_UNSIGNED_BYTE", 0, 0, 2, 2, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE);
  read("type 0", 0, 0, 2, 2, GL_RGBA, 0);
  read("type GL_RGBA", 0, 0, 2, 2, GL_RGBA, GL_RGBA);
  read("type GL_DOUBLE", 0, 0, 2, 2, GL_RGBA, GL_DOUBLE);
  // § 3.6.4: GL_BITMAP is only for colour and stencil indices.
  read("type GL_BITMAP with GL_RGBA", 0, 0, 2, 2, GL_RGBA, GL_BITMAP);
  // § 3.6.4: packed types must match the format's component count.
  read("GL_UNSIGNED_SHORT_5_6_5 with GL_RGBA", 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5);
  read("GL_UNSIGNED_INT_8_8_8_8 with GL_RGB", 0, 0, 2, 2, GL_RGB, GL_UNSIGNED_INT_8_8_8_8);
  read("negative width", 0, 0, -1, 2, GL_RGBA, GL_UNSIGNED_BYTE);
  read("negative height", 0, 0, 2, -1, GL_RGBA, GL_UNSIGNED_BYTE);
  read("zero size", 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE);
  read("negative size and bad format", 0, 0, -1, -1, 0, GL_UNSIGNED_BYTE);
}

// § 4.3.2: GL_COLOR_INDEX in RGBA mode is GL_INVALID_OPERATION (the enum is valid).
// Mesa answers so, after printing "implementation error: Unexpected format 0x1900".
void errors_read_pixels_color_index(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  std::uint8_t out[64];
  std::memset(out, 0xA5, sizeof out);
  glReadPixels(0, 0, 2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, out);
  err(log, "glReadPixels GL_COLOR_INDEX in RGBA mode").spec({double(GL_INVALID_OPERATION)});
  log.bytes("output untouched", out, sizeof out);
}

// Valid reads of every format and type, decoded and compared by value.
void read_pixels_values(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  read_pixels_setup(env);
  std::vector<std::uint8_t> out(4096);
  const std::pair<GLenum, const char*> formats[] = {
      {GL_RGBA, "GL_RGBA"}, {GL_RGB, "GL_RGB"}, {GL_BGRA, "GL_BGRA"}, {GL_BGR, "GL_BGR"}, {GL_RED, "GL_RED"},
      {GL_GREEN, "GL_GREEN"}, {GL_BLUE, "GL_BLUE"}, {GL_ALPHA, "GL_ALPHA"}, {GL_LUMINANCE, "GL_LUMINANCE"},
      {GL_LUMINANCE_ALPHA, "GL_LUMINANCE_ALPHA"}};
  const std::pair<GLenum, const char*> types[] = {{GL_UNSIGNED_BYTE, "GL_UNSIGNED_BYTE"},
                                                  {GL_BYTE, "GL_BYTE"},
                                                  {GL_UNSIGNED_SHORT, "GL_UNSIGNED_SHORT"},
                                                  {GL_SHORT, "GL_SHORT"},
                                                  {GL_UNSIGNED_INT, "GL_UNSIGNED_INT"},
                                                  {GL_INT, "GL_INT"},
                                                  {GL_FLOAT, "GL_FLOAT"}};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (const auto& [format, fname] : formats)
    for (const auto& [type, tname] : types) {
      std::fill(out.begin(), out.end(), 0xA5);
      // Pixels (1, 1) and (2, 1), and the value after them to catch overruns.
      glReadPixels(1, 1, 2, 1, format, type, out.data());
      const std::string what = std::string(fname) + "/" + tname;
      err(log, "glReadPixels " + what);
      const int ncomp = format == GL_RGBA || format == GL_BGRA ? 4
                        : format == GL_RGB || format == GL_BGR ? 3
                        : format == GL_LUMINANCE_ALPHA         ? 2
                                                               : 1;
      const bool luminance = format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA;
      if (luminance && (type == GL_UNSIGNED_INT || type == GL_INT)) {
        // § 4.3.2 clamps L = R + G + B to [0, 1] (1.2 and 1.5 here) before the
        // conversion; Mesa converts it unclamped and overflows.
        Entry& e = log_typed(log, "glReadPixels " + what + " luminance", out.data(), type, 2 * ncomp);
        std::vector<double> lum, rest;
        for (int k = 0; k < 2 * ncomp; ++k) (k % ncomp == 0 ? lum : rest).push_back(e.values[k]);
        e.values = lum;
        e.spec({type == GL_UNSIGNED_INT ? 4294967295.0 : 2147483647.0, type == GL_UNSIGNED_INT ? 4294967295.0 : 2147483647.0});
        if (!rest.empty()) {
          Entry& r = log.integer("glReadPixels " + what + " alpha", 0);
          r.values = rest;
        }
        continue;
      }
      log_typed(log, "glReadPixels " + what + " values", out.data(), type, 2 * ncomp + 1);
    }
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  // Packed types.
  std::fill(out.begin(), out.end(), 0xA5);
  glReadPixels(0, 0, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, out.data());
  err(log, "glReadPixels GL_RGB/GL_UNSIGNED_SHORT_5_6_5");
  log_typed(log, "glReadPixels GL_RGB/GL_UNSIGNED_SHORT_5_6_5 values", out.data(), GL_UNSIGNED_SHORT, 4);
  std::fill(out.begin(), out.end(), 0xA5);
  glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, out.data());
  err(log, "glReadPixels GL_RGBA/GL_UNSIGNED_INT_8_8_8_8_REV");
  log_typed(log, "glReadPixels GL_RGBA/GL_UNSIGNED_INT_8_8_8_8_REV values", out.data(), GL_UNSIGNED_INT, 4);
  // Depth reads of the depth buffer cleared to 0.25.
  for (const auto& [type, tname] : types) {
    std::fill(out.begin(), out.end(), 0xA5);
    glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, type, out.data());
    err(log, std::string("glReadPixels GL_DEPTH_COMPONENT/") + tname);
    log_typed(log, std::string("glReadPixels GL_DEPTH_COMPONENT/") + tname + " values", out.data(), type, 3);
  }
  std::fill(out.begin(), out.end(), 0xA5);
  glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out.data());
  err(log, "glReadPixels GL_STENCIL_INDEX");
  log.bytes("glReadPixels GL_STENCIL_INDEX bytes", out.data(), 4);
}

void errors_read_pixels_no_depth(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  std::uint8_t out[64];
  std::memset(out, 0xA5, sizeof out);
  glReadPixels(0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, out);
  err(log, "glReadPixels GL_DEPTH_COMPONENT without a depth buffer");
  log.bytes("output untouched", out, sizeof out);
  glReadPixels(0, 0, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
  err(log, "glReadPixels GL_STENCIL_INDEX without a stencil buffer");
  log.bytes("output untouched", out, sizeof out);
  query_int(log, "GL_DEPTH_BITS", GL_DEPTH_BITS, 1);
  query_int(log, "GL_STENCIL_BITS", GL_STENCIL_BITS, 1);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  err(log, "glClear of absent depth and stencil buffers");
}

void errors_pixel_store(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  for (GLenum pname : {GLenum(GL_PACK_ALIGNMENT), GLenum(GL_UNPACK_ALIGNMENT)}) {
    for (GLint a : {0, 3, 5, 16, -1, 6}) {
      glPixelStorei(pname, a);
      err(log, "glPixelStorei(" + hex(pname) + ", " + std::to_string(a) + ")");
    }
    query_int(log, "alignment unchanged", pname, 1);
    for (GLint a : {1, 2, 8, 4}) {
      glPixelStorei(pname, a);
      err(log, "glPixelStorei(" + hex(pname) + ", " + std::to_string(a) + ")");
      query_int(log, "alignment", pname, 1);
    }
    glPixelStoref(pname, 2.0f);
    err(log, "glPixelStoref alignment 2.0");
    query_int(log, "alignment from glPixelStoref", pname, 1);
    glPixelStorei(pname, 4);
  }
  const GLenum negatives[] = {GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS, GL_UNPACK_ROW_LENGTH,
                              GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS, GL_PACK_IMAGE_HEIGHT,
                              GL_UNPACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES, GL_UNPACK_SKIP_IMAGES};
  for (GLenum pname : negatives) {
    glPixelStorei(pname, -1);
    err(log, "glPixelStorei(" + hex(pname) + ", -1)");
    query_int(log, "unchanged " + hex(pname), pname, 1);
    glPixelStorei(pname, 7);
    err(log, "glPixelStorei(" + hex(pname) + ", 7)");
    query_int(log, "set " + hex(pname), pname, 1);
    glPixelStorei(pname, 0);
  }
  for (GLenum pname : {GLenum(0), GLenum(GL_PACK_ALIGNMENT + 1), GLenum(GL_RGBA), GLenum(GL_PACK_SWAP_BYTES - 1)}) {
    glPixelStorei(pname, 1);
    err(log, "glPixelStorei(" + hex(pname) + ", 1)");
  }
  for (GLenum pname : {GLenum(GL_PACK_SWAP_BYTES), GLenum(GL_PACK_LSB_FIRST), GLenum(GL_UNPACK_SWAP_BYTES),
                       GLenum(GL_UNPACK_LSB_FIRST)}) {
    glPixelStorei(pname, 5);
    err(log, "glPixelStorei(" + hex(pname) + ", 5)");
    query_int(log, "boolean " + hex(pname), pname, 1);
    glPixelStoref(pname, 0.0f);
    query_int(log, "boolean cleared " + hex(pname), pname, 1);
  }
  glPixelStoref(GL_PACK_ROW_LENGTH, 2.6f);
  err(log, "glPixelStoref(GL_PACK_ROW_LENGTH, 2.6)");
  query_int(log, "row length from 2.6", GL_PACK_ROW_LENGTH, 1);
}

void errors_get_string(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  for (GLenum name : {GLenum(0), GLenum(GL_EXTENSIONS + 1), GLenum(GL_VENDOR - 1), GLenum(GL_RGBA)}) {
    log.flag("glGetString(" + hex(name) + ") is NULL", glGetString(name) == nullptr);
    err(log, "glGetString(" + hex(name) + ")");
  }
  const std::pair<GLenum, const char*> names[] = {
      {GL_VENDOR, "GL_VENDOR"}, {GL_RENDERER, "GL_RENDERER"}, {GL_VERSION, "GL_VERSION"}, {GL_EXTENSIONS, "GL_EXTENSIONS"}};
  for (const auto& [name, label] : names) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    log.flag(std::string(label) + " is a non-empty string", s && *s);
    err(log, std::string("glGetString(") + label + ")");
    log.text(label, s).informative();
  }
  // GL_VERSION starts "<major>.<minor>"; miniGL is 1.5, Mesa's compatibility context 4.x.
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  log.flag("GL_VERSION begins with a digit, a dot and a digit",
           v && v[0] >= '1' && v[0] <= '9' && v[1] == '.' && v[2] >= '0' && v[2] <= '9');
}

void errors_line_point(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glLineWidth(2.5f);
  glPointSize(4.5f);
  for (float w : {0.0f, -1.0f, -0.0f, -std::numeric_limits<float>::infinity()}) {
    glLineWidth(w);
    err(log, "glLineWidth(" + num(w) + ")");
    query_float(log, "line width unchanged", GL_LINE_WIDTH, 1);
    glPointSize(w);
    err(log, "glPointSize(" + num(w) + ")");
    query_float(log, "point size unchanged", GL_POINT_SIZE, 1);
  }
  for (float w : {0.001f, 1.0f, 300.0f, 1e20f}) {
    glLineWidth(w);
    err(log, "glLineWidth(" + num(w) + ")");
    query_float(log, "line width (stored unclamped)", GL_LINE_WIDTH, 1);
    glPointSize(w);
    err(log, "glPointSize(" + num(w) + ")");
    query_float(log, "point size (stored unclamped)", GL_POINT_SIZE, 1);
  }
  glLineStipple(0, 0x1234);
  err(log, "glLineStipple(0, ...) is clamped, not an error");
  query_int(log, "line stipple repeat clamped up", GL_LINE_STIPPLE_REPEAT, 1);
  glLineStipple(1000, 0x4321);
  query_int(log, "line stipple repeat clamped down", GL_LINE_STIPPLE_REPEAT, 1);
  query_int(log, "line stipple pattern", GL_LINE_STIPPLE_PATTERN, 1);
  const GLfloat neg = -1.0f;
  glPointParameterf(GL_POINT_SIZE_MIN, neg);
  err(log, "glPointParameterf(GL_POINT_SIZE_MIN, -1)");
  glPointParameterf(GL_POINT_SIZE_MAX, neg);
  err(log, "glPointParameterf(GL_POINT_SIZE_MAX, -1)");
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, neg);
  err(log, "glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -1)");
  glPointParameterf(0, 1.0f);
  err(log, "glPointParameterf(0, 1)");
  glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
  glPointParameterf(GL_POINT_SIZE_MAX, 9.0f);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 3.0f);
  const GLfloat att[3] = {1.0f, 0.5f, 0.25f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
  err(log, "valid glPointParameter");
  query_float(log, "GL_POINT_SIZE_MIN", GL_POINT_SIZE_MIN, 1);
  query_float(log, "GL_POINT_SIZE_MAX", GL_POINT_SIZE_MAX, 1);
  query_float(log, "GL_POINT_FADE_THRESHOLD_SIZE", GL_POINT_FADE_THRESHOLD_SIZE, 1);
  query_float(log, "GL_POINT_DISTANCE_ATTENUATION", GL_POINT_DISTANCE_ATTENUATION, 3);
}

void errors_clip_plane(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const GLdouble eq[4] = {1, 2, 3, 4};
  for (GLenum plane : {GLenum(GL_CLIP_PLANE0 - 1), GLenum(GL_CLIP_PLANE0 + 8), GLenum(0), GLenum(GL_CLIP_PLANE0 + 0x100)}) {
    glClipPlane(plane, eq);
    err(log, "glClipPlane(" + hex(plane) + ")");
    GLdouble out[4] = {-7, -7, -7, -7};
    glGetClipPlane(plane, out);
    err(log, "glGetClipPlane(" + hex(plane) + ")");
    log.doubles("glGetClipPlane(" + hex(plane) + ") output untouched", out, 4);
  }
  for (int i = 0; i < 6; ++i) {
    const GLenum plane = GL_CLIP_PLANE0 + i;
    log_clip_plane(log, "default plane " + std::to_string(i), plane);
  }
  // Planes are stored in eye coordinates: the modelview at glClipPlane time applies.
  glTranslatef(1, 2, 3);
  glScalef(2, 2, 2);
  for (int i = 0; i < 6; ++i) {
    const GLdouble e[4] = {1.0 + i, -2.0, 0.5 * i, 4.0};
    glClipPlane(GL_CLIP_PLANE0 + i, e);
    err(log, "glClipPlane(" + std::to_string(i) + ")");
  }
  glLoadIdentity();
  for (int i = 0; i < 6; ++i) log_clip_plane(log, "plane " + std::to_string(i) + " in eye coordinates", GL_CLIP_PLANE0 + i);
  // Planes 6 and 7: beyond the GL 1.5 minimum that miniGL provides, within Mesa's 8.
  glClipPlane(GL_CLIP_PLANE0 + 6, eq);
  err(log, "glClipPlane(GL_CLIP_PLANE6)").informative();
  glEnable(GL_CLIP_PLANE0 + 6);
  err(log, "glEnable(GL_CLIP_PLANE6)").informative();
  for (int i = 0; i < 6; ++i) {
    glEnable(GL_CLIP_PLANE0 + i);
    log.flag("GL_CLIP_PLANE" + std::to_string(i) + " enabled", glIsEnabled(GL_CLIP_PLANE0 + i) != 0);
  }
  err(log, "enabling planes 0-5");
}

// GL 1.5 § 2.5: the first error is kept until glGetError; the failing commands have
// no effect, the valid ones between them do.
void errors_first_kept(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glEnable(0);            // GL_INVALID_ENUM
  glViewport(0, 0, -1, -1);  // GL_INVALID_VALUE
  glDepthFunc(GL_GREATER);   // valid
  glPopMatrix();             // GL_STACK_UNDERFLOW
  glEnd();                   // GL_INVALID_OPERATION
  err(log, "first of four errors");
  err(log, "cleared by the previous glGetError");
  query_int(log, "the valid command between the errors took effect", GL_DEPTH_FUNC, 1);
  glPopMatrix();
  glEnable(0);
  err(log, "stack underflow before invalid enum");
  glLineWidth(-1);
  glEnd();
  err(log, "invalid value before invalid operation");
  err(log, "no error left");
  // Queries with a bad pname are errors too, and leave their output alone.
  GLint iv[4] = {-7, -7, -7, -7};
  glGetIntegerv(0, iv);
  err(log, "glGetIntegerv(0)");
  log.integers("glGetIntegerv(0) output untouched", iv, 4);
  GLfloat fv[4] = {-7, -7, -7, -7};
  glGetFloatv(0xFFFF, fv);
  err(log, "glGetFloatv(0xFFFF)");
  log.floats("glGetFloatv(0xFFFF) output untouched", fv, 4);
  GLboolean bv[4] = {7, 7, 7, 7};
  glGetBooleanv(GL_TRIANGLES, bv);
  err(log, "glGetBooleanv(GL_TRIANGLES)");
  log.booleans("glGetBooleanv(GL_TRIANGLES) output untouched", bv, 4);
  GLdouble dv[4] = {-7, -7, -7, -7};
  glGetDoublev(GL_RGBA, dv);
  err(log, "glGetDoublev(GL_RGBA)");
  log.doubles("glGetDoublev(GL_RGBA) output untouched", dv, 4);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
