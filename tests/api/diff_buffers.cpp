// Differential sequences for the framebuffer's colour buffers (GL 1.5 § 4.2.1, § 4.3.2):
// glDrawBuffer and glReadBuffer with every name GL knows and bad ones, their queries,
// glPushAttrib groups, display lists and glBegin/glEnd; drawing with GL_DRAW_BUFFER
// GL_NONE (depth and stencil still written, no colour) and reading with GL_READ_BUFFER
// GL_NONE (glReadPixels, glCopyTexSubImage, glAccum). Compiled twice like the other
// diff_*.cpp files.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

// Every name glDrawBuffer or glReadBuffer might be given, good and bad.
const GLenum kBufferNames[] = {GL_NONE, GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT, GL_BACK_RIGHT, GL_FRONT,
                               GL_BACK, GL_LEFT, GL_RIGHT, GL_FRONT_AND_BACK, GL_AUX0, GL_AUX1, GL_AUX2, GL_AUX3,
                               GL_AUX3 + 1, 0x8CE0 /* COLOR_ATTACHMENT0 */, 0x8CE7, 0x8CE8, 0x8CFF, 0x8D00,
                               GL_RGBA, GL_DEPTH, 1, 0xFFFF};

void log_buffers(Log& log, const std::string& label) {
  query_all(log, StateVar{(label + " GL_DRAW_BUFFER").c_str(), GL_DRAW_BUFFER, 1});
  query_all(log, StateVar{(label + " GL_READ_BUFFER").c_str(), GL_READ_BUFFER, 1});
}

void draw_quad(float z) {
  glBegin(GL_QUADS);
  glVertex3f(-0.5f, -0.5f, z);
  glVertex3f(0.5f, -0.5f, z);
  glVertex3f(0.5f, 0.5f, z);
  glVertex3f(-0.5f, 0.5f, z);
  glEnd();
}

void log_color_depth_stencil(Log& log, Env& env, const std::string& label) {
  glFinish();
  log_pixels(log, env, label);
  log_depth_stencil(log, env, label);
  err(log, label + " reads");
}

}  // namespace

void buffers_draw_read_state(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  log_buffers(log, "default");
  query_all(log, StateVar{"GL_DOUBLEBUFFER", GL_DOUBLEBUFFER, 1});
  query_all(log, StateVar{"GL_AUX_BUFFERS", GL_AUX_BUFFERS, 1});
  query_all(log, StateVar{"GL_STEREO", GL_STEREO, 1});
  for (GLenum b : kBufferNames) {
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
    glDrawBuffer(b);
    err(log, "glDrawBuffer(" + hex(b) + ")");
    glReadBuffer(b);
    err(log, "glReadBuffer(" + hex(b) + ")");
    log_buffers(log, "after " + hex(b));
  }
  // Groups: the draw buffer is GL_COLOR_BUFFER_BIT's, the read buffer GL_PIXEL_MODE_BIT's.
  glDrawBuffer(GL_BACK);
  glReadBuffer(GL_LEFT);
  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  glPopAttrib();
  log_buffers(log, "pop GL_COLOR_BUFFER_BIT");
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glDrawBuffer(GL_FRONT_AND_BACK);
  glReadBuffer(GL_FRONT);
  glPopAttrib();
  log_buffers(log, "pop GL_PIXEL_MODE_BIT");
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glDrawBuffer(GL_FRONT_LEFT);
  glReadBuffer(GL_BACK_LEFT);
  glPopAttrib();
  log_buffers(log, "pop GL_ALL_ATTRIB_BITS");
  err(log, "push/pop");
  // Display lists compile both (§ 5.4); errors are raised when the list executes.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_RIGHT);
  glReadBuffer(GL_BACK);
  glEndList();
  err(log, "list compiled");
  log_buffers(log, "after compiling");
  glCallList(list);
  err(log, "list executed");
  log_buffers(log, "after executing");
  glDeleteLists(list, 1);
  glBegin(GL_POINTS);
  glDrawBuffer(GL_FRONT);
  err(log, "glDrawBuffer inside glBegin");
  glReadBuffer(GL_FRONT);
  err(log, "glReadBuffer inside glBegin");
  glEnd();
  err(log, "glEnd");
  log_buffers(log, "after glBegin/glEnd");
}

void buffers_draw_read_none(Env& env) {
  Log& log = env.log;
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClearDepth(0.75);
  glClearStencil(3);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 9, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColor3f(1.0f, 0.0f, 0.0f);
  // GL_NONE: depth and stencil written, colour left as cleared; a clear of the colour
  // buffer does nothing, one of depth clears depth.
  glDrawBuffer(GL_NONE);
  draw_quad(0.0f);
  log_color_depth_stencil(log, env, "quad drawn to GL_NONE");
  glClearColor(0.9f, 0.9f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  log_color_depth_stencil(log, env, "colour cleared in GL_NONE");
  // Back to the front: the quad behind the first fails the depth test there.
  glDrawBuffer(GL_BACK);
  glColor3f(0.0f, 1.0f, 0.0f);
  draw_quad(0.25f);
  glDisable(GL_DEPTH_TEST);
  glColor3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(0.0f, -1.0f);
  glVertex2f(-1.0f, 0.0f);
  glEnd();
  log_color_depth_stencil(log, env, "drawn to GL_BACK");
  glDisable(GL_STENCIL_TEST);

  // GL_NONE for reading: colour reads fail, depth and stencil reads do not.
  glReadBuffer(GL_NONE);
  GLubyte px[16] = {};
  glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  err(log, "glReadPixels RGBA from GL_NONE");
  glReadPixels(0, 0, 2, 2, GL_LUMINANCE, GL_FLOAT, px);
  err(log, "glReadPixels LUMINANCE from GL_NONE");
  glReadPixels(0, 0, 2, 2, GL_RGBA, GL_RGBA, px);
  err(log, "glReadPixels bad type from GL_NONE");
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, px);
  err(log, "glReadPixels depth from GL_NONE");
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px);
  err(log, "glReadPixels stencil from GL_NONE");
  log.bytes("read bytes", px, 16);
  // glCopyTexImage from GL_NONE crashes Mesa 22.3.6: spec_test.cpp checks miniGL's answer.
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glReadBuffer(GL_FRONT);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
  err(log, "glCopyTexImage2D from GL_FRONT");
  glReadBuffer(GL_NONE);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
  err(log, "glCopyTexSubImage2D from GL_NONE");
  glDeleteTextures(1, &tex);
  glReadBuffer(GL_FRONT);
  glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  err(log, "glReadPixels from GL_FRONT");
  log.bytes("front bytes", px, 16);
}

namespace {
// The colour buffer by glReadPixels alone: Mesa's OSMesa copies what glAccum's CPU
// writes do into the caller's buffer only at the next draw's flush.
void log_read_pixels(Log& log, Env& env, const std::string& label) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(env.width) * env.height * 4, 0xA5);
  glReadPixels(0, 0, env.width, env.height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  log.bytes(label, px.data(), px.size());
}
}  // namespace

// glAccum reads the read buffer and returns into the draw buffers.
void buffers_accum_none(Env& env) {
  Log& log = env.log;
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  glClearAccum(0.1f, 0.1f, 0.1f, 0.1f);
  glClear(GL_ACCUM_BUFFER_BIT);
  glReadBuffer(GL_NONE);
  glAccum(GL_LOAD, 1.0f);
  err(log, "glAccum LOAD from GL_NONE");
  glAccum(GL_ACCUM, 0.5f);
  err(log, "glAccum ACCUM from GL_NONE");
  glReadBuffer(GL_FRONT);
  glDrawBuffer(GL_NONE);
  glAccum(GL_RETURN, 1.0f);
  err(log, "glAccum RETURN into GL_NONE");
  log_read_pixels(log, env, "after RETURN into GL_NONE");
  glDrawBuffer(GL_FRONT);
  glAccum(GL_RETURN, 1.0f);
  log_read_pixels(log, env, "after RETURN into GL_FRONT");
  glAccum(GL_LOAD, 0.5f);
  glAccum(GL_RETURN, 1.0f);
  log_read_pixels(log, env, "after LOAD and RETURN");
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
