// Differential sequences for the framebuffer's colour buffers (GL 1.5 § 4.2.1, § 4.3.2):
// glDrawBuffer and glReadBuffer with every name GL knows and bad ones, their queries,
// glPushAttrib groups, display lists and glBegin/glEnd; drawing with GL_DRAW_BUFFER
// GL_NONE (depth and stencil still written, no colour) and reading with GL_READ_BUFFER
// GL_NONE (glReadPixels, glCopyTexSubImage, glAccum). Compiled twice like the other
// diff_*.cpp files.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <cstdint>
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

// The pieces of "two libraries: GL_FRONT_AND_BACK" (two_libraries_test.cpp): OSMesa's
// contexts have one colour buffer, so Mesa draws the scene twice, into a buffer prepared
// as miniGL's front is and into one prepared as its back, and miniGL once into both.

// Fills the colour buffer with background k (0 or 1: two different ones) and clears
// depth and stencil.
void buffers_prepare(int k, int width, int height) {
  glDisable(GL_SCISSOR_TEST);
  glClearColor(k ? 0.2f : 0.9f, 0.4f, k ? 0.7f : 0.1f, k ? 0.25f : 0.75f);
  glClearDepth(1.0);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, k ? 5 : height / 2, width, 8);
  glClearColor(k ? 1.0f : 0.0f, 0.5f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

void buffers_select(unsigned draw, unsigned read) {
  glDrawBuffer(draw);
  glReadBuffer(read);
}

// Primitives blended with what each buffer holds, at two depths under the stencil test
// with INCR (a fragment tested twice would fail the second time, or count 2), a logic
// op, a scissored clear, glBitmap, glDrawPixels and glCopyPixels (from a region equal
// in every buffer), inside an occlusion query. Returns the query's count.
unsigned buffers_scene(int width, int height) {
  window_projection(width, height);
  GLuint query = 0;
  glGenQueries(1, &query);
  glBeginQuery(GL_SAMPLES_PASSED, query);
  glColor4f(0.1f, 0.8f, 0.3f, 1.0f);
  glRectf(1.25f, 1.25f, 9.75f, 7.75f);  // opaque: the copy's source
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glShadeModel(GL_SMOOTH);
  for (int pass = 0; pass < 2; ++pass) {  // the second at the same depth fails GL_LESS
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.2f, 0.1f, 0.6f);
    glVertex3f(3.3f, 2.2f, 0.2f);
    glColor4f(0.1f, 1.0f, 0.9f, 0.3f);
    glVertex3f(float(width) - 2.6f, 9.4f, 0.2f);
    glColor4f(0.4f, 0.3f, 1.0f, 0.8f);
    glVertex3f(12.1f, float(height) - 3.3f, 0.2f);
    glEnd();
  }
  glColor4f(0.9f, 0.9f, 0.2f, 0.5f);
  glRectf(6.3f, 6.2f, float(width) - 8.6f, float(height) - 12.7f);  // behind in part (z = 0)
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor4f(0.5f, 0.25f, 1.0f, 0.5f);
  glRectf(2.2f, float(height) - 9.3f, 14.4f, float(height) - 1.2f);
  glDisable(GL_COLOR_LOGIC_OP);
  glEnable(GL_SCISSOR_TEST);
  glScissor(width - 7, 0, 7, 6);
  glClearColor(0.3f, 0.3f, 0.9f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  static const GLubyte bits[32] = {0xF0, 0x0F, 0xCC, 0x33, 0xAA, 0x55, 0xFF, 0x00, 0x81, 0x42, 0x24, 0x18,
                                   0x3C, 0x7E, 0xE7, 0xC3, 0xF0, 0x0F, 0xCC, 0x33, 0xAA, 0x55, 0xFF, 0x00,
                                   0x81, 0x42, 0x24, 0x18, 0x3C, 0x7E, 0xE7, 0xC3};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor4f(0.2f, 0.1f, 0.9f, 0.4f);
  glRasterPos2f(float(width) - 20.0f, 3.5f);
  glBitmap(16, 16, 0, 0, 0, 0, bits);
  std::vector<GLubyte> image(8 * 6 * 4);
  for (std::size_t i = 0; i < image.size(); ++i) image[i] = static_cast<GLubyte>(37 * i + 11);
  glWindowPos2i(width / 2, height / 3);
  glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  glWindowPos2i(width - 11, height - 9);
  glCopyPixels(2, 2, 7, 5, GL_COLOR);
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint samples = 0;
  glGetQueryObjectuiv(query, GL_QUERY_RESULT, &samples);
  glDeleteQueries(1, &query);
  return samples;
}

// The read buffer's colour, depth and stencil, tightly packed.
void buffers_read(int width, int height, std::uint8_t* rgba, std::uint32_t* depth, std::uint8_t* stencil) {
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
  glReadPixels(0, 0, width, height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
}


// The pieces of "two libraries: glCopyPixels between the front and the back buffer"
// (two_libraries_test.cpp). OSMesa's contexts are single-buffered, so on Mesa the two
// colour buffers are the two colour attachments of a framebuffer object (front 0, back
// 1) sharing one depth/stencil renderbuffer, selected with glReadBuffer and
// glDrawBuffers: glCopyPixels reads the read buffer and writes every draw buffer there
// as in a window's front and back (GL 1.5 § 4.3.3, ARB_framebuffer_object's § 4.4.2).
// Mesa's framebuffer objects are not y-flipped as its window buffers are, and a
// minifying negative y zoom rounds its texture coordinates apart there: the front copied
// onto itself at zoom (1, -0.6) differs on 112 of 2,867 pixels in the framebuffer object
// and on none in a single-buffered OSMesa window buffer (the same copy, probe of
// 2026-12-24), so the copies here zoom by factors the two orientations agree on.

namespace {

using GenFn = void(APIENTRY*)(GLsizei, GLuint*);
using BindFn = void(APIENTRY*)(GLenum, GLuint);
using StorageFn = void(APIENTRY*)(GLenum, GLenum, GLsizei, GLsizei);
using AttachFn = void(APIENTRY*)(GLenum, GLenum, GLenum, GLuint);
using StatusFn = GLenum(APIENTRY*)(GLenum);
using DrawBuffersFn = void(APIENTRY*)(GLsizei, const GLenum*);
constexpr GLenum kFramebuffer = 0x8D40, kRenderbuffer = 0x8D41, kComplete = 0x8CD5, kAttachment0 = 0x8CE0,
                 kDepthStencilAttachment = 0x821A, kDepth24Stencil8 = 0x88F0;

DrawBuffersFn draw_buffers = nullptr;  // set while the framebuffer object is in use

}  // namespace

// Binds a framebuffer object with two RGBA8 colour renderbuffers and a depth/stencil
// one, the two colour buffers of a double-buffered window (Mesa's side). Returns 1 if
// it is complete.
int buffers_fbo_open(int width, int height) {
  const auto gen_fb = reinterpret_cast<GenFn>(OSMesaGetProcAddress("glGenFramebuffers"));
  const auto gen_rb = reinterpret_cast<GenFn>(OSMesaGetProcAddress("glGenRenderbuffers"));
  const auto bind_fb = reinterpret_cast<BindFn>(OSMesaGetProcAddress("glBindFramebuffer"));
  const auto bind_rb = reinterpret_cast<BindFn>(OSMesaGetProcAddress("glBindRenderbuffer"));
  const auto storage = reinterpret_cast<StorageFn>(OSMesaGetProcAddress("glRenderbufferStorage"));
  const auto attach = reinterpret_cast<AttachFn>(OSMesaGetProcAddress("glFramebufferRenderbuffer"));
  const auto status = reinterpret_cast<StatusFn>(OSMesaGetProcAddress("glCheckFramebufferStatus"));
  draw_buffers = reinterpret_cast<DrawBuffersFn>(OSMesaGetProcAddress("glDrawBuffers"));
  if (!gen_fb || !gen_rb || !bind_fb || !bind_rb || !storage || !attach || !status || !draw_buffers) return 0;
  GLuint fb = 0, rb[3] = {0, 0, 0};
  gen_fb(1, &fb);
  gen_rb(3, rb);
  bind_fb(kFramebuffer, fb);
  for (int i = 0; i < 3; ++i) {
    bind_rb(kRenderbuffer, rb[i]);
    storage(kRenderbuffer, i < 2 ? GL_RGBA8 : kDepth24Stencil8, width, height);
    attach(kFramebuffer, i < 2 ? kAttachment0 + i : kDepthStencilAttachment, kRenderbuffer, rb[i]);
  }
  return status(kFramebuffer) == kComplete ? 1 : 0;
}

// Draws into the front (draw 1), the back (2) or both (3), reads the front (read 0) or
// the back (1): a window's buffers, or with fbo the framebuffer object's attachments.
void buffers_copy_select(int draw, int read, bool fbo) {
  if (!fbo) {
    glDrawBuffer(draw == 3 ? GL_FRONT_AND_BACK : draw == 2 ? GL_BACK : GL_FRONT);
    glReadBuffer(read ? GL_BACK : GL_FRONT);
    return;
  }
  const GLenum both[2] = {kAttachment0, kAttachment0 + 1}, one = kAttachment0 + (draw == 2 ? 1 : 0);
  draw_buffers(draw == 3 ? 2 : 1, draw == 3 ? both : &one);
  glReadBuffer(kAttachment0 + read);
}

// Gives the two buffers different pictures, then makes the first `copies` of these
// copies between them (0 to 4): front to back
// plainly (a blit on Mesa), back to front with negative and fractional zoom, pixel
// transfer scale and bias and blending with the front's own pixels, the front into both
// buffers zoomed up and blended, and the back onto itself overlapping.
void buffers_copy_scene(int width, int height, bool fbo, int copies) {
  window_projection(width, height);
  glShadeModel(GL_SMOOTH);
  for (int k = 0; k < 2; ++k) {
    buffers_copy_select(k + 1, k, fbo);
    buffers_prepare(k, width, height);
    glBegin(GL_TRIANGLES);
    glColor4f(k ? 0.1f : 1.0f, 0.9f, k ? 1.0f : 0.2f, 0.5f);
    glVertex2f(k ? 2.3f : float(width) - 1.7f, 1.4f);
    glColor4f(0.8f, k ? 0.1f : 0.6f, 0.3f, 1.0f);
    glVertex2f(float(width) / 2 + 0.3f, float(height) - 2.2f);
    glColor4f(0.3f, 0.2f, k ? 0.4f : 0.9f, 0.25f);
    glVertex2f(k ? float(width) - 3.1f : 4.6f, float(height) / 3 + 0.4f);
    glEnd();
  }
  if (copies < 1) return;
  buffers_copy_select(2, 0, fbo);
  glWindowPos2i(3, 4);
  glCopyPixels(10, 8, 30, 20, GL_COLOR);
  if (copies < 2) return;
  buffers_copy_select(1, 1, fbo);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glPixelTransferf(GL_ALPHA_SCALE, 0.75f);
  glPixelZoom(-0.8f, 2.0f);
  glWindowPos2i(width - 5, 6);
  glCopyPixels(1, 3, 25, 30, GL_COLOR);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glPixelTransferf(GL_ALPHA_SCALE, 1.0f);
  if (copies < 3) return;
  buffers_copy_select(3, 0, fbo);
  glPixelZoom(2.0f, -2.0f);
  glWindowPos2i(7, height - 3);
  glCopyPixels(width / 2, 2, 14, 17, GL_COLOR);
  glDisable(GL_BLEND);
  glPixelZoom(1.0f, 1.0f);
  if (copies < 4) return;
  buffers_copy_select(2, 1, fbo);
  glWindowPos2i(5, 9);
  glCopyPixels(2, 3, width - 9, height - 14, GL_COLOR);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
