// Rasterization state (GL 1.5 § 3.3-3.5) and the clipping and scissor state that
// bounds it (§ 2.12, § 4.1.2): points, lines, polygons, user clip planes, scissor box.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "pixel/bitmap.hpp"
#include "state/matrix_inverse.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

using namespace mgl;

namespace {

bool is_face(GLenum f) { return f == GL_FRONT || f == GL_BACK || f == GL_FRONT_AND_BACK; }

}  // namespace

// --- Points (§ 3.3) ---

MGLAPI void APIENTRY mglPointSize(GLfloat size) {
  MGL_COMPILE(mglPointSize, size);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (!(size > 0.0f)) return record_error(*ctx, GL_INVALID_VALUE);
  ctx->point.size = size;
}

namespace {
void point_parameter(GLenum pname, const GLfloat* v, bool vector_call) {
  MGL_COMPILE(point_parameter, pname, lists::copy(v, pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1), vector_call);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx || !v) return;
  PointState& p = ctx->point;
  switch (pname) {
    case GL_POINT_SIZE_MIN:
    case GL_POINT_SIZE_MAX:
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (!(v[0] >= 0.0f)) return record_error(*ctx, GL_INVALID_VALUE);
      (pname == GL_POINT_SIZE_MIN ? p.size_min : pname == GL_POINT_SIZE_MAX ? p.size_max : p.fade_threshold) = v[0];
      return;
    case GL_POINT_DISTANCE_ATTENUATION:
      if (!vector_call) return record_error(*ctx, GL_INVALID_ENUM);
      p.distance_attenuation = glm::vec3(v[0], v[1], v[2]);
      return;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
}
}  // namespace

MGLAPI void APIENTRY mglPointParameterf(GLenum pname, GLfloat param) { point_parameter(pname, &param, false); }
MGLAPI void APIENTRY mglPointParameterfv(GLenum pname, const GLfloat* params) { point_parameter(pname, params, true); }
MGLAPI void APIENTRY mglPointParameteri(GLenum pname, GLint param) {
  const GLfloat f = static_cast<GLfloat>(param);
  point_parameter(pname, &f, false);
}
MGLAPI void APIENTRY mglPointParameteriv(GLenum pname, const GLint* params) {
  if (!params) return;
  const GLfloat f[3] = {static_cast<GLfloat>(params[0]),
                        pname == GL_POINT_DISTANCE_ATTENUATION ? static_cast<GLfloat>(params[1]) : 0.0f,
                        pname == GL_POINT_DISTANCE_ATTENUATION ? static_cast<GLfloat>(params[2]) : 0.0f};
  point_parameter(pname, f, true);
}

// --- Lines (§ 3.4) ---

MGLAPI void APIENTRY mglLineWidth(GLfloat width) {
  MGL_COMPILE(mglLineWidth, width);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (!(width > 0.0f)) return record_error(*ctx, GL_INVALID_VALUE);
  ctx->line.width = width;
}

MGLAPI void APIENTRY mglLineStipple(GLint factor, GLushort pattern) {
  MGL_COMPILE(mglLineStipple, factor, pattern);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  ctx->line.stipple_repeat = std::clamp(factor, 1, 256);  // § 3.4.2: clamped, not an error
  ctx->line.stipple_pattern = pattern;
}

// --- Polygons (§ 3.5) ---

MGLAPI void APIENTRY mglCullFace(GLenum mode) {
  MGL_COMPILE(mglCullFace, mode);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (!is_face(mode)) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->polygon.cull_face = mode;
}

MGLAPI void APIENTRY mglFrontFace(GLenum mode) {
  MGL_COMPILE(mglFrontFace, mode);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (mode != GL_CW && mode != GL_CCW) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->polygon.front_face = mode;
}

MGLAPI void APIENTRY mglPolygonMode(GLenum face, GLenum mode) {
  MGL_COMPILE(mglPolygonMode, face, mode);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (!is_face(face) || (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL))
    return record_error(*ctx, GL_INVALID_ENUM);
  if (face != GL_BACK) ctx->polygon.front_mode = mode;
  if (face != GL_FRONT) ctx->polygon.back_mode = mode;
}

MGLAPI void APIENTRY mglShadeModel(GLenum mode) {
  MGL_COMPILE(mglShadeModel, mode);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (mode != GL_FLAT && mode != GL_SMOOTH) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->lighting.shade_model = mode;
}

MGLAPI void APIENTRY mglPolygonOffset(GLfloat factor, GLfloat units) {
  MGL_COMPILE(mglPolygonOffset, factor, units);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  ctx->polygon.offset_factor = factor;
  ctx->polygon.offset_units = units;
}

namespace {
// The 32x32 stipple as stored (rows bottom first, MSB leftmost) from a bitmap laid out
// by the unpack state `ps`.
std::array<GLubyte, 128> unpack_stipple(const PixelStoreState& ps, const GLubyte* mask) {
  std::array<GLubyte, 128> bits{};
  const std::vector<std::uint8_t> pixels = pixel::unpack_bitmap(ps, mask, 32, 32);
  for (int row = 0; row < 32; ++row)
    for (int col = 0; col < 32; ++col)
      if (pixels[static_cast<std::size_t>(row * 32 + col)])
        bits[static_cast<std::size_t>(row * 4 + col / 8)] |= static_cast<GLubyte>(0x80u >> (col % 8));
  return bits;
}

void set_polygon_stipple(const GLubyte* bits) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (ctx && bits) std::copy_n(bits, 128, ctx->polygon.stipple.begin());
}
}  // namespace

MGLAPI void APIENTRY mglPolygonStipple(const GLubyte* mask) {
  Context* ctx = api::context();
  if (!ctx) return;
  // § 5.4: a compiled glPolygonStipple unpacks its bitmap when it is compiled.
  const std::array<GLubyte, 128> bits = mask ? unpack_stipple(ctx->unpack, mask) : std::array<GLubyte, 128>{};
  MGL_COMPILE(set_polygon_stipple, lists::copy(mask ? bits.data() : nullptr, 128));
  set_polygon_stipple(mask ? bits.data() : nullptr);
}

MGLAPI void APIENTRY mglGetPolygonStipple(GLubyte* mask) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || !mask) return;
  std::array<std::uint8_t, 32 * 32> bits{};
  for (std::size_t i = 0; i < bits.size(); ++i)
    bits[i] = (ctx->polygon.stipple[i / 8] >> (7 - i % 8)) & 1u;
  pixel::pack_bitmap(ctx->pack, bits.data(), 32, 32, mask);
}

// --- User clip planes (§ 2.12) ---

MGLAPI void APIENTRY mglClipPlane(GLenum plane, const GLdouble* equation) {
  MGL_COMPILE(mglClipPlane, plane, lists::copy(equation, 4));
  Context* ctx = api::context_changing(dirty::kTransform);
  if (!ctx) return;
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return record_error(*ctx, GL_INVALID_ENUM);
  if (!equation) return;
  // The plane is kept in eye coordinates: (p1 p2 p3 p4) M^-1 for the current modelview,
  // with Mesa's inverse (glGetClipPlane returns it, and the clipper cuts by it).
  const glm::vec4 p(static_cast<float>(equation[0]), static_cast<float>(equation[1]),
                    static_cast<float>(equation[2]), static_cast<float>(equation[3]));
  MatrixStack& mv = ctx->transform.modelview;
  ctx->transform.clip_plane[plane - GL_CLIP_PLANE0] = row_times(p, gl_inverse(mv.top(), mv.top_flags()));
}

MGLAPI void APIENTRY mglGetClipPlane(GLenum plane, GLdouble* equation) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return record_error(*ctx, GL_INVALID_ENUM);
  if (!equation) return;
  const glm::vec4& p = ctx->transform.clip_plane[plane - GL_CLIP_PLANE0];
  for (int i = 0; i < 4; ++i) equation[i] = p[i];
}

// --- Scissor (§ 4.1.2) ---

MGLAPI void APIENTRY mglScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  MGL_COMPILE(mglScissor, x, y, width, height);
  Context* ctx = api::context_changing(dirty::kViewport);
  if (!ctx) return;
  if (width < 0 || height < 0) return record_error(*ctx, GL_INVALID_VALUE);
  ctx->scissor = ScissorState{x, y, width, height};
}
