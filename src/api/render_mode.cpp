// Render modes (GL 1.5 § 5.2, § 5.3): glRenderMode, selection (glSelectBuffer and the
// name stack) and feedback (glFeedbackBuffer, glPassThrough). The primitives reach
// setup/feedback.cpp, the sink the vertex path hands them to outside GL_RENDER; the
// hit records are written here, when the name stack changes, as Mesa's feedback.c
// writes them.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"

#include <cstdint>

using namespace mgl;

namespace {

// Window depth in [0, 1] as a hit record holds it: Mesa's (GLuint)(4294967296.0f * z),
// truncated. z = 1 gives 2^32, beyond GLuint; Mesa's conversion (x86-64: through a
// 64-bit integer) keeps the low 32 bits, 0.
GLuint hit_depth(float z) {
  const float scaled = 4294967296.0f * z;
  if (!(scaled > -9.0e18f && scaled < 9.0e18f)) return 0;
  return static_cast<GLuint>(static_cast<std::uint64_t>(static_cast<std::int64_t>(scaled)));
}

// Mesa's update_hit_record: a hit since the last record writes one, with the stack as
// it is before the command that changes it.
void write_hit_record(SelectionState& s) {
  if (!s.hit) return;
  s.write(static_cast<GLuint>(s.depth));
  s.write(hit_depth(s.min_z));
  s.write(hit_depth(s.max_z));
  for (int i = 0; i < s.depth; ++i) s.write(s.names[static_cast<std::size_t>(i)]);
  s.hit = false;
  s.min_z = 1.0f;
  s.max_z = -1.0f;
  ++s.hits;
}

void empty_name_stack(SelectionState& s) {
  s.depth = 0;
  s.hit = false;
  s.min_z = 1.0f;
  s.max_z = 0.0f;
}

// The context for a name-stack command: these are ignored outside GL_SELECT, where
// Mesa neither draws what is pending nor reports anything.
Context* selecting_context() {
  Context* ctx = api::context();
  if (!ctx) return nullptr;
  if (ctx->inside_begin_end()) {
    record_error(*ctx, GL_INVALID_OPERATION);
    return nullptr;
  }
  if (ctx->render_mode.mode != GL_SELECT) return nullptr;
  if (ctx->batch_pending) pipeline::draw_pending_vertices(*ctx);
  return ctx;
}

}  // namespace

MGLAPI GLint APIENTRY mglRenderMode(GLenum mode) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return 0;
  RenderModeState& rm = ctx->render_mode;
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    record_error(*ctx, GL_INVALID_ENUM);
    return 0;
  }
  GLint result = 0;
  switch (rm.mode) {
    case GL_SELECT: {
      SelectionState& s = rm.select;
      write_hit_record(s);
      result = s.count > s.size ? -1 : s.hits;
      s.count = 0;
      s.hits = 0;
      empty_name_stack(s);
      break;
    }
    case GL_FEEDBACK: {
      FeedbackState& f = rm.feedback;
      result = f.count > f.size ? -1 : static_cast<GLint>(f.count);
      f.count = 0;
      break;
    }
    default: break;
  }
  // § 5.2: entering a mode without its buffer is an error; Mesa switches all the same.
  if ((mode == GL_SELECT && rm.select.size == 0) || (mode == GL_FEEDBACK && rm.feedback.size == 0))
    record_error(*ctx, GL_INVALID_OPERATION);
  rm.mode = mode;
  return result;
}

MGLAPI void APIENTRY mglSelectBuffer(GLsizei size, GLuint* buffer) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (size < 0) return record_error(*ctx, GL_INVALID_VALUE);
  SelectionState& s = ctx->render_mode.select;
  if (ctx->render_mode.mode == GL_SELECT) return record_error(*ctx, GL_INVALID_OPERATION);
  s.buffer = buffer;
  s.size = static_cast<std::size_t>(size);
  s.count = 0;
  s.hit = false;
  s.min_z = 1.0f;
  s.max_z = 0.0f;
}

MGLAPI void APIENTRY mglFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  FeedbackState& f = ctx->render_mode.feedback;
  if (ctx->render_mode.mode == GL_FEEDBACK) return record_error(*ctx, GL_INVALID_OPERATION);
  if (size < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (!buffer && size > 0) {
    f.size = 0;
    return record_error(*ctx, GL_INVALID_VALUE);
  }
  switch (type) {
    case GL_2D:
    case GL_3D:
    case GL_3D_COLOR:
    case GL_3D_COLOR_TEXTURE:
    case GL_4D_COLOR_TEXTURE: break;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
  f.type = type;
  f.size = static_cast<std::size_t>(size);
  f.buffer = buffer;
  f.count = 0;
}

MGLAPI void APIENTRY mglPassThrough(GLfloat token) {
  MGL_COMPILE(mglPassThrough, token);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || ctx->render_mode.mode != GL_FEEDBACK) return;
  ctx->render_mode.feedback.write(static_cast<GLfloat>(GL_PASS_THROUGH_TOKEN));
  ctx->render_mode.feedback.write(token);
}

MGLAPI void APIENTRY mglInitNames(void) {
  MGL_COMPILE(mglInitNames);
  Context* ctx = selecting_context();
  if (!ctx) return;
  SelectionState& s = ctx->render_mode.select;
  write_hit_record(s);
  empty_name_stack(s);
}

MGLAPI void APIENTRY mglLoadName(GLuint name) {
  MGL_COMPILE(mglLoadName, name);
  Context* ctx = selecting_context();
  if (!ctx) return;
  SelectionState& s = ctx->render_mode.select;
  if (s.depth == 0) return record_error(*ctx, GL_INVALID_OPERATION);
  write_hit_record(s);
  s.names[static_cast<std::size_t>(s.depth - 1)] = name;
}

MGLAPI void APIENTRY mglPushName(GLuint name) {
  MGL_COMPILE(mglPushName, name);
  Context* ctx = selecting_context();
  if (!ctx) return;
  SelectionState& s = ctx->render_mode.select;
  if (s.depth >= kMaxNameStackDepth) return record_error(*ctx, GL_STACK_OVERFLOW);
  write_hit_record(s);
  s.names[static_cast<std::size_t>(s.depth++)] = name;
}

MGLAPI void APIENTRY mglPopName(void) {
  MGL_COMPILE(mglPopName);
  Context* ctx = selecting_context();
  if (!ctx) return;
  SelectionState& s = ctx->render_mode.select;
  if (s.depth == 0) return record_error(*ctx, GL_STACK_UNDERFLOW);
  write_hit_record(s);
  --s.depth;
}
