// The context API of <minigl/minigl.h>, the thread-local current context, and GL error
// recording shared by all entry points.
#include <minigl/minigl.h>

#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "api/context_object.hpp"
#include "backend/tiles.hpp"
#include "backend/workers.hpp"
#include "lists/record.hpp"
#include "state/context.hpp"
#include "state/errors.hpp"
#include "surface/png.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

namespace mgl {

namespace api {
// Process-wide, for MGL_UNIMPLEMENTED_CALLS: the fuzzers tell a gap from a wrong error.
std::atomic<int> g_unimplemented_calls{0};

void unimplemented(const char* gl_name) {
  g_unimplemented_calls.fetch_add(1, std::memory_order_relaxed);
  if (debug_enabled()) std::fprintf(stderr, "miniGL: %s is not implemented yet\n", gl_name);
  if (Context* ctx = current_context()) record_error(*ctx, GL_INVALID_OPERATION);
}

bool compile_unimplemented(const char* gl_name) {
  Context* ctx = current_context();
  if (!ctx || !ctx->lists.recording()) return false;
  lists::store(*ctx, [gl_name] { unimplemented(gl_name); }, lists::Role::command);
  return true;
}
}  // namespace api

Context::Context(const SurfaceConfig& config)
    : config(config),
      own_bins(std::make_unique<backend::TileBins>(framebuffer)),
      bins(*own_bins) {
  // § 4.2.1 and § 4.3.2: the back buffer where there is one, else the front.
  color_buffer.draw_buffer = read_buffer = config.double_buffer ? GL_BACK : GL_FRONT;
}

Context::~Context() = default;

bool bind_drawable(MGLcontext* c, void* buffer, int width, int height) {
  if (width <= 0 || height <= 0 || width > kMaxViewportDim || height > kMaxViewportDim) return false;
  Context& ctx = c->gl;
  mgl::api::flush(ctx);  // pending work belongs to the buffer bound so far
  ctx.dirty = mgl::dirty::kAll;  // the drawable decides the viewport transform and the snapshot
  c->front = buffer;
  c->width = width;
  c->height = height;
  try {
    if (ctx.config.double_buffer) {
      // The back is the framebuffer's own buffer, the front the bound one (or another of
      // its own).
      ctx.framebuffer.attach(ctx.config, nullptr, width, height, 0, true);
      ctx.framebuffer.attach_front(buffer, c->row_length, c->y_up);
    } else if (c->present) {
      // The bound buffer holds another format: rendering goes to the framebuffer's own.
      ctx.framebuffer.attach(ctx.config, nullptr, width, height, 0, true);
    } else {
      ctx.framebuffer.attach(ctx.config, buffer, width, height, c->row_length, c->y_up);
    }
  } catch (const std::bad_alloc&) {
    // Buffers that do not fit in memory: a refusal, never an exception through the C
    // API. The context is left without a drawable, usable again at a size that fits.
    ctx.framebuffer.attach(ctx.config, nullptr, 0, 0, 0, true);
    c->front = nullptr;
    c->width = c->height = 0;
    return false;
  }
  mgl::api::select_color_buffers(ctx);
  if (!ctx.ever_current) {
    // GL 1.5 § 2.11.1 and § 4.1.2: viewport and scissor box start as the whole window.
    ctx.viewport.width = width;
    ctx.viewport.height = height;
    ctx.scissor.width = width;
    ctx.scissor.height = height;
    ctx.ever_current = true;
  }
  return true;
}

}  // namespace mgl

using mgl::Context;

extern "C" {

MGL_CONTEXT_API void mglDefaultConfig(MGLconfig* config) {
  if (!config) return;
  config->depth_bits = 24;
  config->stencil_bits = 8;
  config->accum_bits = 0;
  config->double_buffer = 0;
}

MGL_CONTEXT_API MGLcontext* mglCreateContext(const MGLconfig* config) {
  MGLconfig cfg;
  mglDefaultConfig(&cfg);
  if (config) cfg = *config;
  const int d = cfg.depth_bits;
  if (d != 0 && d != 16 && d != 24 && d != 32) return nullptr;
  if (cfg.stencil_bits != 0 && cfg.stencil_bits != 8) return nullptr;
  if (cfg.accum_bits != 0 && cfg.accum_bits != 16) return nullptr;
  mgl::SurfaceConfig sc;
  sc.depth_bits = d;
  sc.stencil_bits = cfg.stencil_bits;
  sc.accum_bits = cfg.accum_bits;
  sc.double_buffer = cfg.double_buffer != 0;
  try {
    return new MGLcontext(sc);
  } catch (const std::bad_alloc&) {
    return nullptr;  // out of memory: no context, no exception through the C API
  }
}

MGL_CONTEXT_API void mglDestroyContext(MGLcontext* ctx) {
  if (!ctx) return;
  mgl::api::flush(ctx->gl);  // the caller's buffer receives what was drawn
  if (mgl::current_context() == &ctx->gl) mgl::set_current_context(nullptr);
  delete ctx;
}

MGL_CONTEXT_API int mglMakeCurrent(MGLcontext* ctx, void* buffer, int width, int height) {
  // Releasing or switching contexts completes the old one's rendering.
  if (Context* old = mgl::current_context(); old && old != (ctx ? &ctx->gl : nullptr)) mgl::api::flush(*old);
  if (!ctx) {
    mgl::set_current_context(nullptr);
    return 1;
  }
  if (!mgl::bind_drawable(ctx, buffer, width, height)) {
    // Refused sizes leave the old drawable bound (and the context current); a context
    // that lost its drawable to an allocation failure is not left current.
    if (mgl::current_context() == &ctx->gl && !ctx->gl.framebuffer.attached()) mgl::set_current_context(nullptr);
    return 0;
  }
  mgl::set_current_context(&ctx->gl);
  return 1;
}

MGL_CONTEXT_API MGLcontext* mglGetCurrentContext(void) {
  Context* c = mgl::current_context();
  return c ? MGLcontext::from(c) : nullptr;
}

MGL_CONTEXT_API int mglContextPixelStore(MGLcontext* ctx, int pname, int value) {
  if (!ctx) return 0;
  switch (pname) {
    case MGL_ROW_LENGTH:
      if (value < 0) return 0;
      ctx->row_length = value;
      break;
    case MGL_Y_UP: ctx->y_up = value != 0; break;
    default: return 0;
  }
  if (ctx->width > 0) mgl::bind_drawable(ctx, ctx->front, ctx->width, ctx->height);
  return 1;
}

MGL_CONTEXT_API int mglSetThreads(MGLcontext* ctx, int threads) {
  if (threads < 0) return 0;
  if (!ctx) {
    mgl::backend::set_default_thread_count(threads);
    return 1;
  }
  mgl::api::flush(ctx->gl);
  ctx->gl.bins.set_threads(threads);
  return 1;
}

MGL_CONTEXT_API int mglGetContextInfo(MGLcontext* ctx, int pname, int* value) {
  if (!ctx || !value) return 0;
  const mgl::SurfaceConfig& c = ctx->gl.config;
  switch (pname) {
    case MGL_WIDTH: *value = ctx->width; return 1;
    case MGL_HEIGHT: *value = ctx->height; return 1;
    case MGL_DEPTH_BITS: *value = c.depth_bits; return 1;
    case MGL_STENCIL_BITS: *value = c.stencil_bits; return 1;
    case MGL_ACCUM_BITS: *value = c.accum_bits; return 1;
    case MGL_DOUBLE_BUFFER: *value = c.double_buffer ? 1 : 0; return 1;
    case MGL_ROW_LENGTH: *value = ctx->row_length; return 1;
    case MGL_Y_UP: *value = ctx->y_up ? 1 : 0; return 1;
    case MGL_THREADS: *value = ctx->gl.bins.threads(); return 1;
    case MGL_UNIMPLEMENTED_CALLS: *value = mgl::api::g_unimplemented_calls.load(std::memory_order_relaxed); return 1;
    default: return 0;
  }
}

MGL_CONTEXT_API int mglReadColor(MGLcontext* ctx, unsigned char* rgba) {
  if (!ctx || !rgba || !ctx->gl.framebuffer.attached()) return 0;
  mgl::api::flush(ctx->gl);
  mgl::Framebuffer& fb = ctx->gl.framebuffer;
  const std::size_t row_bytes = static_cast<std::size_t>(fb.width()) * 4;
  for (int y = 0; y < fb.height(); ++y)
    std::memcpy(rgba + static_cast<std::size_t>(y) * row_bytes, fb.read_row(y), row_bytes);
  return 1;
}

MGL_CONTEXT_API int mglReadDepth(MGLcontext* ctx, unsigned int* depth) {
  if (!ctx || !depth || !ctx->gl.framebuffer.attached() || !ctx->gl.framebuffer.has_depth()) return 0;
  mgl::api::flush(ctx->gl);
  mgl::Framebuffer& fb = ctx->gl.framebuffer;
  const double scale = 4294967295.0 / static_cast<double>(fb.depth_max());
  for (int y = 0; y < fb.height(); ++y) {
    const std::uint32_t* row = fb.depth_row(y);
    for (int x = 0; x < fb.width(); ++x)
      depth[static_cast<std::size_t>(y) * fb.width() + x] = static_cast<unsigned>(row[x] * scale + 0.5);
  }
  return 1;
}

MGL_CONTEXT_API int mglWritePNG(MGLcontext* ctx, const char* path) {
  if (!ctx || !ctx->gl.framebuffer.attached()) return 0;
  std::vector<unsigned char> rgba(static_cast<std::size_t>(ctx->width) * ctx->height * 4);
  if (!mglReadColor(ctx, rgba.data())) return 0;
  return mgl::write_png(path, ctx->width, ctx->height, rgba.data(), true) ? 1 : 0;
}

MGL_CONTEXT_API void mglFrontBufferFunc(MGLcontext* ctx, MGLfrontfunc fn, void* data) {
  if (!ctx) return;
  ctx->front_flushed = fn;
  ctx->front_flushed_data = data;
  ctx->front_drawn = false;
}

MGL_CONTEXT_API void mglSwapBuffers(MGLcontext* ctx) {
  if (!ctx || !ctx->gl.config.double_buffer || !ctx->gl.framebuffer.attached()) return;
  mgl::api::flush(ctx->gl);
  ctx->gl.framebuffer.copy_back_to_front();
}

}  // extern "C"
