// Differential sequence for the multisample state of GL 1.3 (GL 1.5 § 3.2.1, § 4.1.3,
// table 6.16) with OSMesa's single-sample buffers: the enables, glSampleCoverage's
// clamp, the queries, GL_MULTISAMPLE_BIT, display lists, glBegin/glEnd, and that none of
// it changes what is drawn (GL_SAMPLE_BUFFERS is 0). Compiled twice like the other
// diff_*.cpp files.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

const StateVar kMultisampleVars[] = {
    MGL_STATE_VAR(GL_MULTISAMPLE, 1),           MGL_STATE_VAR(GL_SAMPLE_ALPHA_TO_COVERAGE, 1),
    MGL_STATE_VAR(GL_SAMPLE_ALPHA_TO_ONE, 1),   MGL_STATE_VAR(GL_SAMPLE_COVERAGE, 1),
    MGL_STATE_VAR(GL_SAMPLE_COVERAGE_VALUE, 1), MGL_STATE_VAR(GL_SAMPLE_COVERAGE_INVERT, 1),
    MGL_STATE_VAR(GL_SAMPLE_BUFFERS, 1),        MGL_STATE_VAR(GL_SAMPLES, 1)};

const GLenum kCaps[] = {GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE};

void log_state(Log& log, const std::string& label) {
  for (const StateVar& v : kMultisampleVars) query_all(log, StateVar{(label + " " + v.name).c_str(), v.pname, v.count});
  for (GLenum c : kCaps) log.integer(label + " glIsEnabled(" + hex(c) + ")", glIsEnabled(c));
  err(log, label + " queries");
}

void scene() {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor4f(1.0f, 0.2f, 0.1f, 0.3f);
  glVertex2f(-0.9f, -0.8f);
  glColor4f(0.1f, 1.0f, 0.3f, 0.7f);
  glVertex2f(0.8f, -0.6f);
  glColor4f(0.2f, 0.3f, 1.0f, 0.05f);
  glVertex2f(0.1f, 0.9f);
  glEnd();
  glFinish();
}

}  // namespace

void multisample_state(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  log_state(log, "default");
  for (float v : {-1.0f, 0.0f, 0.25f, 0.5f, 1.0f, 3.0f, std::numeric_limits<float>::infinity(),
                  -std::numeric_limits<float>::infinity()}) {
    glSampleCoverage(v, GL_TRUE);
    err(log, "glSampleCoverage(" + num(v) + ", GL_TRUE)");
    query_all(log, StateVar{("value " + num(v)).c_str(), GL_SAMPLE_COVERAGE_VALUE, 1});
    query_all(log, StateVar{"invert", GL_SAMPLE_COVERAGE_INVERT, 1});
  }
  glSampleCoverage(0.5f, GL_FALSE);
  query_all(log, StateVar{"invert after GL_FALSE", GL_SAMPLE_COVERAGE_INVERT, 1});
  // Mesa keeps the GLboolean as given: 2 reads back as 2 by glGetBooleanv and
  // glGetIntegerv; § 6.1.2 makes any nonzero boolean GL_TRUE (1).
  glSampleCoverage(0.5f, 2);
  {
    GLboolean b = 0xA5;
    GLint i = kIntSentinel;
    glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &b);
    glGetIntegerv(GL_SAMPLE_COVERAGE_INVERT, &i);
    log.integer("invert 2 by glGetBooleanv", b).spec({1});
    log.integer("invert 2 by glGetIntegerv", i).spec({1});
  }
  glSampleCoverage(0.5f, GL_TRUE);
  for (GLenum c : kCaps) {
    glDisable(c);
    err(log, "glDisable(" + hex(c) + ")");
  }
  log_state(log, "all disabled");
  for (GLenum c : kCaps) glEnable(c);
  glSampleCoverage(0.25f, GL_TRUE);
  log_state(log, "all enabled");
  // GL_MULTISAMPLE_BIT holds the enables and the coverage; GL_ENABLE_BIT the enables.
  glPushAttrib(GL_MULTISAMPLE_BIT);
  for (GLenum c : kCaps) glDisable(c);
  glSampleCoverage(0.75f, GL_FALSE);
  glPopAttrib();
  log_state(log, "pop GL_MULTISAMPLE_BIT");
  glPushAttrib(GL_ENABLE_BIT);
  for (GLenum c : kCaps) glDisable(c);
  glSampleCoverage(0.75f, GL_FALSE);
  glPopAttrib();
  log_state(log, "pop GL_ENABLE_BIT");
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glSampleCoverage(0.125f, GL_TRUE);
  glPopAttrib();
  log_state(log, "pop GL_ALL_ATTRIB_BITS");
  // Lists compile glSampleCoverage.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glSampleCoverage(0.375f, GL_FALSE);
  glEndList();
  log_state(log, "compiled");
  glCallList(list);
  log_state(log, "called");
  glDeleteLists(list, 1);
  glBegin(GL_POINTS);
  glSampleCoverage(0.0f, GL_TRUE);
  err(log, "glSampleCoverage inside glBegin");
  glEnd();
  log_state(log, "after glBegin/glEnd");
}

// With one sample per pixel nothing of it takes effect (§ 3.2.1).
void multisample_rendering(Env& env) {
  Log& log = env.log;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  scene();
  log_pixels(log, env, "default state");
  for (GLenum c : kCaps) glEnable(c);
  glSampleCoverage(0.0f, GL_FALSE);
  scene();
  log_pixels(log, env, "alpha to coverage and one, coverage 0");
  glSampleCoverage(0.5f, GL_TRUE);
  scene();
  log_pixels(log, env, "coverage 0.5 inverted");
  glDisable(GL_MULTISAMPLE);
  scene();
  log_pixels(log, env, "GL_MULTISAMPLE off");
  err(log, "drawn");
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
