// Differential sequence for the per-fragment tests, the logic op and the colour-index
// commands of an RGBA context (GL 1.5 § 4.1.4, § 4.1.5, § 4.1.10, § 4.2.2): every
// accepted value, rejected enums with no state change, the stencil reference's clamp
// and the masks as given, glPushAttrib groups, display lists, and the commands between
// glBegin and glEnd. Compiled twice like the other diff_*.cpp files.
#include <GL/gl.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <string>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

const StateVar kFragmentVars[] = {
    MGL_STATE_VAR(GL_ALPHA_TEST, 1),          MGL_STATE_VAR(GL_ALPHA_TEST_FUNC, 1),
    MGL_STATE_VAR(GL_ALPHA_TEST_REF, 1),      MGL_STATE_VAR(GL_STENCIL_TEST, 1),
    MGL_STATE_VAR(GL_STENCIL_FUNC, 1),        MGL_STATE_VAR(GL_STENCIL_REF, 1),
    MGL_STATE_VAR(GL_STENCIL_VALUE_MASK, 1),  MGL_STATE_VAR(GL_STENCIL_FAIL, 1),
    MGL_STATE_VAR(GL_STENCIL_PASS_DEPTH_FAIL, 1), MGL_STATE_VAR(GL_STENCIL_PASS_DEPTH_PASS, 1),
    MGL_STATE_VAR(GL_STENCIL_WRITEMASK, 1),   MGL_STATE_VAR(GL_STENCIL_CLEAR_VALUE, 1),
    MGL_STATE_VAR(GL_COLOR_LOGIC_OP, 1),      MGL_STATE_VAR(GL_INDEX_LOGIC_OP, 1),
    MGL_STATE_VAR(GL_LOGIC_OP_MODE, 1),       MGL_STATE_VAR(GL_DITHER, 1),
    MGL_STATE_VAR(GL_INDEX_WRITEMASK, 1),     MGL_STATE_VAR(GL_INDEX_CLEAR_VALUE, 1),
    MGL_STATE_VAR(GL_CURRENT_INDEX, 1),       MGL_STATE_VAR(GL_ACCUM_CLEAR_VALUE, 4)};

// One value by every glGet, under a label made at run time.
void query(Log& log, const std::string& label, GLenum pname) { query_all(log, StateVar{label.c_str(), pname, 1}); }

void log_state(Log& log) {
  for (const StateVar& v : kFragmentVars) query_all(log, v);
}

const GLenum kFunctions[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
const GLenum kOps[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
const GLenum kBad[] = {0, GL_NEVER - 1, GL_ALWAYS + 1, GL_RGBA, GL_CLEAR - 1, GL_SET + 1, 0xFFFF};

}  // namespace

void fragment_state(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  log_state(log);

  for (GLenum f : kFunctions) {
    glAlphaFunc(f, 0.25f);
    err(log, "glAlphaFunc(" + hex(f) + ")");
    query(log, "GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC);
    glStencilFunc(f, 7, 0x3C);
    err(log, "glStencilFunc(" + hex(f) + ")");
    query(log, "GL_STENCIL_FUNC", GL_STENCIL_FUNC);
  }
  for (float ref : {-0.5f, 0.0f, 0.5f, 0.5035f, 1.0f, 2.0f}) {
    glAlphaFunc(GL_GREATER, ref);
    query(log, "GL_ALPHA_TEST_REF " + std::to_string(ref), GL_ALPHA_TEST_REF);
  }
  // The reference is clamped to the stencil range when queried; the masks are as given.
  for (GLint ref : {-5, 0, 1, 255, 256, 100000}) {
    glStencilFunc(GL_LESS, ref, 0xFFFFFFFFu);
    query(log, "GL_STENCIL_REF " + std::to_string(ref), GL_STENCIL_REF);
    query(log, "GL_STENCIL_VALUE_MASK", GL_STENCIL_VALUE_MASK);
  }
  for (GLenum a : kOps)
    for (GLenum b : kOps) {
      glStencilOp(a, b, kOps[(a + b) % 8]);
      err(log, "glStencilOp(" + hex(a) + ", " + hex(b) + ")");
    }
  log_state(log);
  for (GLuint m : {0u, 0x12u, 0xFFu, 0x1FFu, 0xFFFFFFFFu}) {
    glStencilMask(m);
    glIndexMask(m);
    query(log, "GL_STENCIL_WRITEMASK", GL_STENCIL_WRITEMASK);
    query(log, "GL_INDEX_WRITEMASK", GL_INDEX_WRITEMASK);
  }
  for (GLint c : {0, 1, 255, 256, -1}) {
    glClearStencil(c);
    query(log, "GL_STENCIL_CLEAR_VALUE " + std::to_string(c), GL_STENCIL_CLEAR_VALUE);
  }
  for (float c : {0.0f, 1.0f, 2.7f, 300.5f}) {
    glClearIndex(c);
    query(log, "GL_INDEX_CLEAR_VALUE " + std::to_string(c), GL_INDEX_CLEAR_VALUE);
  }
  for (GLenum op = GL_CLEAR; op <= GL_SET; ++op) {
    glLogicOp(op);
    err(log, "glLogicOp(" + hex(op) + ")");
    query(log, "GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE);
  }
  glIndexi(7);
  query(log, "GL_CURRENT_INDEX glIndexi", GL_CURRENT_INDEX);
  const GLubyte ub = 200;
  glIndexubv(&ub);
  query(log, "GL_CURRENT_INDEX glIndexubv", GL_CURRENT_INDEX);
  glIndexd(-3.5);
  query(log, "GL_CURRENT_INDEX glIndexd", GL_CURRENT_INDEX);
  for (GLenum cap : {GLenum(GL_ALPHA_TEST), GLenum(GL_STENCIL_TEST), GLenum(GL_COLOR_LOGIC_OP), GLenum(GL_INDEX_LOGIC_OP)})
    glEnable(cap);
  glDisable(GL_DITHER);
  err(log, "enables");
  log_state(log);

  // glClearAccum clamps to [-1, 1]; glAccum without an accumulation buffer (this
  // context has none) is INVALID_OPERATION, after the op's INVALID_ENUM.
  // (Negative values by glGetFloatv only: Mesa's integer conversion of negative
  // normalized values departs from § 6.1.2, see "state: glGet conversions ...".)
  glClearAccum(-2.0f, 0.25f, 1.5f, -0.5f);
  err(log, "glClearAccum");
  GLfloat accum_clear[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, accum_clear);
  log.floats("GL_ACCUM_CLEAR_VALUE clamped, glGetFloatv", accum_clear, 4);
  glClearAccum(0.0f, 0.25f, 1.5f, 0.5f);
  for (GLenum op : {GLenum(GL_ACCUM), GLenum(GL_LOAD), GLenum(GL_RETURN), GLenum(GL_MULT), GLenum(GL_ADD), GLenum(0),
                    GLenum(GL_ACCUM + 0x10), GLenum(GL_RGBA)}) {
    glAccum(op, 0.5f);
    err(log, "glAccum(" + hex(op) + ")");
  }
  glClear(GL_ACCUM_BUFFER_BIT);
  err(log, "glClear(GL_ACCUM_BUFFER_BIT) without the buffer");
  // Rejected values change nothing.
  for (GLenum b : kBad) {
    glAlphaFunc(b, 0.75f);
    err(log, "glAlphaFunc(" + hex(b) + ")");
    glStencilFunc(b, 3, 3);
    err(log, "glStencilFunc(" + hex(b) + ")");
    glStencilOp(b, GL_KEEP, GL_KEEP);
    err(log, "glStencilOp(" + hex(b) + ", ..)");
    glStencilOp(GL_KEEP, b, GL_KEEP);
    err(log, "glStencilOp(.., " + hex(b) + ", ..)");
    glStencilOp(GL_KEEP, GL_KEEP, b);
    err(log, "glStencilOp(.., .., " + hex(b) + ")");
    glLogicOp(b);
    err(log, "glLogicOp(" + hex(b) + ")");
  }
  log_state(log);

  // glPushAttrib: the stencil state with GL_STENCIL_BUFFER_BIT, the alpha test, logic op
  // and index state with GL_COLOR_BUFFER_BIT, the current index with GL_CURRENT_BIT.
  glPushAttrib(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT | GL_ACCUM_BUFFER_BIT);
  glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
  glAlphaFunc(GL_LESS, 0.125f);
  glStencilFunc(GL_EQUAL, 9, 0xF0);
  glStencilOp(GL_INVERT, GL_INCR, GL_DECR_WRAP);
  glStencilMask(0x0F);
  glClearStencil(33);
  glLogicOp(GL_NAND);
  glIndexMask(5);
  glClearIndex(9);
  glIndexf(4);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_STENCIL_TEST);
  log_state(log);
  glPopAttrib();
  err(log, "glPopAttrib");
  log_state(log);
  glPushAttrib(GL_STENCIL_BUFFER_BIT);
  glAlphaFunc(GL_NOTEQUAL, 0.875f);
  glStencilFunc(GL_GEQUAL, 200, 0x0F);
  glPopAttrib();
  log_state(log);

  // Display lists compile all of them; under GL_COMPILE nothing changes until glCallList.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glAlphaFunc(GL_EQUAL, 0.375f);
  glStencilFunc(GL_NOTEQUAL, 77, 0x7F);
  glStencilOp(GL_ZERO, GL_REPLACE, GL_INCR_WRAP);
  glStencilMask(0xAA);
  glClearStencil(12);
  glLogicOp(GL_OR_REVERSE);
  glIndexMask(0x33);
  glIndexs(11);
  glLogicOp(0x1234);  // compiled, fails when executed
  glEndList();
  err(log, "list compiled");
  log_state(log);
  glCallList(list);
  err(log, "list executed");
  log_state(log);
  glDeleteLists(list, 1);
  // Mesa's list replays glClearIndex(3) as glClearIndex(1077936128.0f): the float's bits
  // read as an integer (save_ClearIndex / OPCODE_CLEAR_INDEX). GL 1.5 § 5.4 replays it.
  glClearIndex(0);
  const GLuint index_list = glGenLists(1);
  glNewList(index_list, GL_COMPILE);
  glClearIndex(3);
  glEndList();
  glCallList(index_list);
  GLint clear_index = -1;
  glGetIntegerv(GL_INDEX_CLEAR_VALUE, &clear_index);
  log.integers("GL_INDEX_CLEAR_VALUE after a listed glClearIndex(3)", &clear_index, 1).spec({3.0});
  glDeleteLists(index_list, 1);
  glClearIndex(0);

  // Between glBegin and glEnd they are errors (glIndex is a vertex attribute and legal).
  glBegin(GL_POINTS);
  glAlphaFunc(GL_ALWAYS, 0.0f);
  glEnd();
  err(log, "glAlphaFunc inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glEnd();
  err(log, "glStencilFunc inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glEnd();
  err(log, "glStencilOp inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glStencilMask(0xFF);
  glEnd();
  err(log, "glStencilMask inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glClearStencil(0);
  glEnd();
  err(log, "glClearStencil inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glLogicOp(GL_COPY);
  glEnd();
  err(log, "glLogicOp inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glIndexMask(0);
  glEnd();
  err(log, "glIndexMask inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glClearIndex(1);
  glEnd();
  err(log, "glClearIndex inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glAccum(GL_ACCUM, 1.0f);
  glEnd();
  err(log, "glAccum inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glClearAccum(1, 1, 1, 1);
  glEnd();
  err(log, "glClearAccum inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glIndexf(2.5f);
  glEnd();
  err(log, "glIndexf inside glBegin/glEnd");
  log_state(log);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
