// Differential sequence for blending and the colour mask (GL 1.5 § 4.1.7, § 4.2.2):
// defaults, every accepted factor and equation, rejected enums with no state change,
// glBlendColor clamping, glColorMask, and the commands between glBegin and glEnd.
// Compiled twice like the other diff_*.cpp files.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <string>

// Mesa exports EXT_blend_equation_separate's command only under its GL 2.0 name; miniGL's
// GL 1.5 header has only the extension's.
#ifdef GL_VERSION_2_0
#define glBlendEquationSeparateEXT glBlendEquationSeparate
#endif

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

const StateVar kBlendVars[] = {
    MGL_STATE_VAR(GL_BLEND, 1),          MGL_STATE_VAR(GL_BLEND_SRC, 1),       MGL_STATE_VAR(GL_BLEND_DST, 1),
    MGL_STATE_VAR(GL_BLEND_SRC_RGB, 1),  MGL_STATE_VAR(GL_BLEND_DST_RGB, 1),   MGL_STATE_VAR(GL_BLEND_SRC_ALPHA, 1),
    MGL_STATE_VAR(GL_BLEND_DST_ALPHA, 1), MGL_STATE_VAR(GL_BLEND_EQUATION, 1), MGL_STATE_VAR(GL_BLEND_EQUATION_ALPHA_EXT, 1),
    MGL_STATE_VAR(GL_BLEND_COLOR, 4),
    MGL_STATE_VAR(GL_COLOR_WRITEMASK, 4)};

void log_blend_state(Log& log) {
  for (const StateVar& v : kBlendVars) query_all(log, v);
}

const GLenum kFactors[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
                           GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                           GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
                           GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA};

}  // namespace

void blend_state(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  log_blend_state(log);

  for (GLenum s : kFactors)
    for (GLenum d : kFactors) {
      glBlendFunc(s, d);
      err(log, "glBlendFunc(" + hex(s) + ", " + hex(d) + ")");
    }
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE_MINUS_SRC_ALPHA);
  err(log, "glBlendFunc(GL_SRC_ALPHA_SATURATE, ...)");
  log_blend_state(log);
  glBlendFuncSeparate(GL_DST_COLOR, GL_SRC_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_DST_ALPHA);
  err(log, "glBlendFuncSeparate");
  log_blend_state(log);

  // Rejected factors change nothing. (SRC_ALPHA_SATURATE as a destination factor is not
  // tried: GL 1.5 rejects it, Mesa accepts it through ARB_blend_func_extended.)
  const GLenum bad[] = {0, GL_SRC_ALPHA + 0x10, GL_FUNC_ADD, GL_RGBA, 0xFFFF};
  for (GLenum b : bad) {
    glBlendFunc(b, GL_ONE);
    err(log, "glBlendFunc(" + hex(b) + ", GL_ONE)");
    glBlendFunc(GL_ONE, b);
    err(log, "glBlendFunc(GL_ONE, " + hex(b) + ")");
    glBlendFuncSeparate(GL_ONE, GL_ONE, b, GL_ONE);
    err(log, "glBlendFuncSeparate(.., " + hex(b) + ", ..)");
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, b);
    err(log, "glBlendFuncSeparate(.., .., " + hex(b) + ")");
    glBlendEquation(b);
    err(log, "glBlendEquation(" + hex(b) + ")");
    glBlendEquationSeparateEXT(b, GL_MIN);
    err(log, "glBlendEquationSeparateEXT(" + hex(b) + ", GL_MIN)");
    glBlendEquationSeparateEXT(GL_MAX, b);
    err(log, "glBlendEquationSeparateEXT(GL_MAX, " + hex(b) + ")");
  }
  log_blend_state(log);

  for (GLenum e : {GLenum(GL_FUNC_SUBTRACT), GLenum(GL_FUNC_REVERSE_SUBTRACT), GLenum(GL_MIN), GLenum(GL_MAX),
                   GLenum(GL_FUNC_ADD)}) {
    glBlendEquation(e);
    err(log, "glBlendEquation(" + hex(e) + ")");
    query_int(log, "GL_BLEND_EQUATION", GL_BLEND_EQUATION, 1);
  }

  const GLenum equations[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
  for (GLenum rgb : equations)
    for (GLenum alpha : equations) {
      glBlendEquationSeparateEXT(rgb, alpha);
      err(log, "glBlendEquationSeparateEXT(" + hex(rgb) + ", " + hex(alpha) + ")");
      query_int(log, "GL_BLEND_EQUATION", GL_BLEND_EQUATION, 1);
      query_int(log, "GL_BLEND_EQUATION_ALPHA_EXT", GL_BLEND_EQUATION_ALPHA_EXT, 1);
    }
  glBlendEquationSeparateEXT(GL_MIN, GL_FUNC_SUBTRACT);
  glBlendEquation(GL_MAX);  // sets both
  query_int(log, "GL_BLEND_EQUATION_ALPHA_EXT after glBlendEquation", GL_BLEND_EQUATION_ALPHA_EXT, 1);
  glBlendEquation(GL_FUNC_ADD);

  // glBlendColor clamps to [0, 1] (GL 1.5, fixed-point colour buffer).
  glBlendColor(-0.5f, 0.25f, 1.5f, 0.75f);
  err(log, "glBlendColor");
  log_blend_state(log);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glEnable(GL_BLEND);
  err(log, "glColorMask, glEnable(GL_BLEND)");
  log_blend_state(log);

  // Between glBegin and glEnd every one of them is an error and changes nothing.
  glBegin(GL_POINTS);
  glBlendFunc(GL_ONE, GL_ONE);
  glEnd();
  err(log, "glBlendFunc inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  glEnd();
  err(log, "glBlendFuncSeparate inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glBlendEquation(GL_MIN);
  glEnd();
  err(log, "glBlendEquation inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glBlendEquationSeparateEXT(GL_MIN, GL_MAX);
  glEnd();
  err(log, "glBlendEquationSeparateEXT inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glBlendColor(1, 1, 1, 1);
  glEnd();
  err(log, "glBlendColor inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnd();
  err(log, "glColorMask inside glBegin/glEnd");
  log_blend_state(log);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
