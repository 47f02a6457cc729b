// State-setting commands of the core pipeline and the generic queries (GL 1.5 § 6.1):
// glEnable/glDisable/glIsEnabled, glGetError, glGet{Boolean,Integer,Float,Double}v,
// glGetString, and the rasterization, depth and viewport state they report.
#include "api/context_object.hpp"
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "state/state_query.hpp"
#include "texture/compressed.hpp"
#include "util/clamp.hpp"

#include <algorithm>
#include <cmath>

using namespace mgl;

namespace {

bool is_comparison_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

// The compressed formats glCompressedTexImage accepts and Mesa lists, in its order
// (texture/compressed.hpp): a table of the texture stage, which the state sits below.
bool query_compressed_formats(GLenum pname, StateValue& v) {
  if (pname != GL_NUM_COMPRESSED_TEXTURE_FORMATS && pname != GL_COMPRESSED_TEXTURE_FORMATS) return false;
  v.kind = StateValue::Kind::Integer;
  int n = 0;
  for (const CompressedFormat& f : compressed_formats())
    if (f.listed) {
      if (pname == GL_COMPRESSED_TEXTURE_FORMATS) v.push(double(f.internal_format));
      ++n;
    }
  if (pname == GL_NUM_COMPRESSED_TEXTURE_FORMATS) v.push(double(n));
  return true;
}

template <typename T>
void get_values(GLenum pname, T* out) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || !out) return;
  StateValue v;
  if (!query_compressed_formats(pname, v) && !query_state(*ctx, pname, v)) return record_error(*ctx, GL_INVALID_ENUM);
  for (int i = 0; i < v.count; ++i) out[i] = v.as<T>(i);
}

}  // namespace

MGLAPI void APIENTRY mglEnable(GLenum cap) {
  MGL_COMPILE(mglEnable, cap);
  Context* ctx = api::context_changing(dirty::kAll);
  if (!ctx) return;
  if (set_texture_capability(ctx->texture, cap, true)) return;
  if (!ctx->enabled.set(cap, true)) return record_error(*ctx, GL_INVALID_ENUM);
  if (cap == GL_COLOR_MATERIAL) track_color_material(ctx->lighting, ctx->current.color);
}
MGLAPI void APIENTRY mglDisable(GLenum cap) {
  MGL_COMPILE(mglDisable, cap);
  Context* ctx = api::context_changing(dirty::kAll);
  if (ctx && !set_texture_capability(ctx->texture, cap, false) && !ctx->enabled.set(cap, false))
    record_error(*ctx, GL_INVALID_ENUM);
}
MGLAPI GLboolean APIENTRY mglIsEnabled(GLenum cap) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return GL_FALSE;
  if (const auto on = texture_capability(ctx->texture, cap)) return *on ? GL_TRUE : GL_FALSE;
  if (!Capabilities::index(cap)) {
    // The client arrays are capabilities of glIsEnabled too (table 6.8).
    if (const ClientArray* array = ctx->arrays.array_for_capability(cap)) return array->enabled ? GL_TRUE : GL_FALSE;
    record_error(*ctx, GL_INVALID_ENUM);
    return GL_FALSE;
  }
  return ctx->enabled[cap] ? GL_TRUE : GL_FALSE;
}

MGLAPI GLenum APIENTRY mglGetError(void) {
  Context* ctx = api::context();
  if (!ctx) return GL_NO_ERROR;
  // § 2.5: inside glBegin/glEnd this is itself an error, reported by the next call.
  if (ctx->inside_begin_end()) {
    record_error(*ctx, GL_INVALID_OPERATION);
    return GL_NO_ERROR;
  }
  const GLenum e = ctx->error;
  ctx->error = GL_NO_ERROR;
  return e;
}

MGLAPI void APIENTRY mglGetBooleanv(GLenum pname, GLboolean* params) { get_values(pname, params); }
MGLAPI void APIENTRY mglGetIntegerv(GLenum pname, GLint* params) { get_values(pname, params); }
MGLAPI void APIENTRY mglGetFloatv(GLenum pname, GLfloat* params) { get_values(pname, params); }
MGLAPI void APIENTRY mglGetDoublev(GLenum pname, GLdouble* params) { get_values(pname, params); }

MGLAPI const GLubyte* APIENTRY mglGetString(GLenum name) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return nullptr;
  const char* s = nullptr;
  switch (name) {
    case GL_VENDOR: s = "miniGL project"; break;
    case GL_RENDERER: s = "miniGL software rasterizer"; break;
    case GL_VERSION: s = "1.5 miniGL 0.1"; break;
    case GL_EXTENSIONS: s = kExtensionString; break;
    default: record_error(*ctx, GL_INVALID_ENUM); return nullptr;
  }
  return reinterpret_cast<const GLubyte*>(s);
}

MGLAPI void APIENTRY mglHint(GLenum target, GLenum mode) {
  MGL_COMPILE(mglHint, target, mode);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) return record_error(*ctx, GL_INVALID_ENUM);
  HintState& h = ctx->hints;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: h.perspective_correction = mode; break;
    case GL_POINT_SMOOTH_HINT: h.point_smooth = mode; break;
    case GL_LINE_SMOOTH_HINT: h.line_smooth = mode; break;
    case GL_POLYGON_SMOOTH_HINT: h.polygon_smooth = mode; break;
    case GL_FOG_HINT: h.fog = mode; break;
    case GL_GENERATE_MIPMAP_HINT: h.generate_mipmap = mode; break;
    case GL_TEXTURE_COMPRESSION_HINT: h.texture_compression = mode; break;
    default: record_error(*ctx, GL_INVALID_ENUM);
  }
}

// Both complete the deferred rendering: with the rasterization done on the calling
// thread's flush, glFlush cannot promise less than glFinish without a thread of its own.
MGLAPI void APIENTRY mglFlush(void) {
  if (Context* ctx = api::context_outside_begin_end()) {
    api::flush(*ctx);
    mgl::present(*ctx);
  }
}
MGLAPI void APIENTRY mglFinish(void) {
  if (Context* ctx = api::context_outside_begin_end()) {
    api::flush(*ctx);
    mgl::present(*ctx);
  }
}

// --- Viewport and depth range (§ 2.11.1) ---

MGLAPI void APIENTRY mglViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  MGL_COMPILE(mglViewport, x, y, width, height);
  Context* ctx = api::context_changing(dirty::kViewport);
  if (!ctx) return;
  if (width < 0 || height < 0) return record_error(*ctx, GL_INVALID_VALUE);
  ctx->viewport.x = x;
  ctx->viewport.y = y;
  // Silently clamped to the implementation's maximum, as the specification allows.
  ctx->viewport.width = std::min<GLsizei>(width, kMaxViewportDim);
  ctx->viewport.height = std::min<GLsizei>(height, kMaxViewportDim);
}

MGLAPI void APIENTRY mglDepthRange(GLclampd near_val, GLclampd far_val) {
  MGL_COMPILE(mglDepthRange, near_val, far_val);
  Context* ctx = api::context_changing(dirty::kViewport);
  if (!ctx) return;
  // Kept in float, as Mesa keeps it (glGetDoublev shows it) and as setup uses it.
  ctx->viewport.depth_near = static_cast<float>(std::clamp(near_val, 0.0, 1.0));
  ctx->viewport.depth_far = static_cast<float>(std::clamp(far_val, 0.0, 1.0));
}

// --- Depth buffer (§ 4.1.5, § 4.2.2) ---

MGLAPI void APIENTRY mglDepthFunc(GLenum func) {
  MGL_COMPILE(mglDepthFunc, func);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (!is_comparison_func(func)) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->depth.func = func;
}

MGLAPI void APIENTRY mglDepthMask(GLboolean flag) {
  MGL_COMPILE(mglDepthMask, flag);
  if (Context* ctx = api::context_changing(dirty::kRaster)) ctx->depth.write_mask = flag != GL_FALSE;
}

MGLAPI void APIENTRY mglClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  MGL_COMPILE(mglClearColor, r, g, b, a);
  if (Context* ctx = api::context_outside_begin_end())
    ctx->color_buffer.clear_color = glm::vec4(clamp_unit(r), clamp_unit(g), clamp_unit(b), clamp_unit(a));
}

MGLAPI void APIENTRY mglClearDepth(GLclampd depth) {
  MGL_COMPILE(mglClearDepth, depth);
  if (Context* ctx = api::context_outside_begin_end()) ctx->depth.clear = std::clamp(depth, 0.0, 1.0);
}
