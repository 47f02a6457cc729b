// glDrawBuffer and glReadBuffer (GL 1.5 § 4.2.1, § 4.3.2) for the window-system
// framebuffer of an OSMesa or miniGL context: one left colour buffer, no stereo, no aux
// buffers, a back buffer only when the context is double-buffered (miniGL's context API;
// OSMesa's are single-buffered). There the front is the buffer mglMakeCurrent bound and
// the back the framebuffer's own: GL_FRONT draws into and reads the front, GL_BACK the
// back, and GL_FRONT_AND_BACK and GL_LEFT read the front and draw into both (the back
// end runs the commands once per buffer: backend/tiles.hpp).
//
// The errors are Mesa's (main/buffers.c): a name GL knows that selects none of the
// buffers the visual has is GL_INVALID_OPERATION (RIGHT, the AUXi, the FBO colour
// attachments), anything else GL_INVALID_ENUM. A single-buffered context takes BACK for
// FRONT (_mesa_back_to_front_if_single_buffered), and the query reports the name as
// given.
#include "api/context_object.hpp"
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "backend/tiles.hpp"
#include "lists/record.hpp"

using namespace mgl;

namespace {

// The GL_COLOR_ATTACHMENTi names of framebuffer objects (GL 3.0): Mesa knows them here.
constexpr GLenum kColorAttachment0 = 0x8CE0, kColorAttachment31 = 0x8CFF;

enum class Selects { none_of_ours, some, unknown };

// Whether `buffer` names one of the context's buffers (reading and drawing agree here).
Selects classify(GLenum buffer, bool double_buffered) {
  if (!double_buffered) {
    if (buffer == GL_BACK) buffer = GL_FRONT;
    else if (buffer == GL_BACK_LEFT) buffer = GL_FRONT_LEFT;
    else if (buffer == GL_BACK_RIGHT) buffer = GL_FRONT_RIGHT;
  }
  switch (buffer) {
    case GL_FRONT: case GL_LEFT: case GL_FRONT_LEFT: case GL_FRONT_AND_BACK: return Selects::some;
    case GL_BACK: case GL_BACK_LEFT: return double_buffered ? Selects::some : Selects::none_of_ours;
    case GL_RIGHT: case GL_FRONT_RIGHT: case GL_BACK_RIGHT:
    case GL_AUX0: case GL_AUX1: case GL_AUX2: case GL_AUX3: return Selects::none_of_ours;
    default:
      if (buffer >= kColorAttachment0 && buffer <= kColorAttachment31) return Selects::none_of_ours;
      return Selects::unknown;
  }
}

bool select_buffer(Context& ctx, GLenum buffer) {
  if (buffer == GL_NONE) return true;
  switch (classify(buffer, ctx.config.double_buffer)) {
    case Selects::some: return true;
    case Selects::none_of_ours: record_error(ctx, GL_INVALID_OPERATION); return false;
    default: record_error(ctx, GL_INVALID_ENUM); return false;
  }
}

// The names that draw into the front, into the back, or read the front of a
// double-buffered context (LEFT and FRONT_AND_BACK select both, § 4.2.1 table 4.4).
bool draws_front(GLenum b) { return b == GL_FRONT || b == GL_FRONT_LEFT || b == GL_LEFT || b == GL_FRONT_AND_BACK; }
bool draws_back(GLenum b) { return b == GL_BACK || b == GL_BACK_LEFT || b == GL_LEFT || b == GL_FRONT_AND_BACK; }
bool reads_front(GLenum b) { return b == GL_FRONT || b == GL_FRONT_LEFT || b == GL_LEFT || b == GL_FRONT_AND_BACK; }

}  // namespace

namespace mgl::api {

void select_color_buffers(Context& ctx) {
  Framebuffer& fb = ctx.framebuffer;
  if (!fb.has_front()) return;
  const GLenum d = ctx.color_buffer.draw_buffer;
  const bool front = draws_front(d), back = draws_back(d);
  if (front != fb.draws_front() || back != fb.draws_back()) flush(ctx);  // binned work draws where it was meant to
  if (fb.draws_front() && !front)  // the next glFlush still shows the front (mglFrontBufferFunc)
    if (MGLcontext* c = MGLcontext::from(&ctx)) c->front_drawn = true;
  fb.select_color(front, back, reads_front(ctx.read_buffer));
}

}  // namespace mgl::api

// Drawing goes where the framebuffer's colour buffer is: with GL_NONE, fragments update
// depth and stencil but write no colour (fragment::color_write_mask).
MGLAPI void APIENTRY mglDrawBuffer(GLenum buffer) {
  MGL_COMPILE(mglDrawBuffer, buffer);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx || !select_buffer(*ctx, buffer)) return;
  ctx->color_buffer.draw_buffer = buffer;
  api::select_color_buffers(*ctx);
}

// With GL_NONE, colour reads (glReadPixels, glCopyPixels, glCopyTexImage) are
// GL_INVALID_OPERATION and glAccum's LOAD and ACCUM read nothing.
MGLAPI void APIENTRY mglReadBuffer(GLenum buffer) {
  MGL_COMPILE(mglReadBuffer, buffer);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx || !select_buffer(*ctx, buffer)) return;
  ctx->read_buffer = buffer;
  api::select_color_buffers(*ctx);
}
