// The current raster position (GL 1.5 § 2.13): glRasterPos* transforms a point as a
// vertex is transformed and keeps it with its attributes when it lies in the view
// volume; glWindowPos* (GL 1.4) sets it in window coordinates. glBitmap (§ 3.7) draws at
// it and moves it. The arithmetic is Mesa's rastpos.c and drawpix.c, on the CPU in float
// without fused multiply-adds; the bitmap is drawn by a tile command (raster/bitmap.hpp).
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "fragment/shade.hpp"
#include "lists/record.hpp"
#include "pixel/bitmap.hpp"
#include "raster/bitmap.hpp"
#include "setup/setup.hpp"
#include "tnl/clip.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

using namespace mgl;

namespace {

template <typename T>
GLfloat f(T v) {
  return static_cast<GLfloat>(v);
}

// m * v as Mesa's TRANSFORM_POINT: each row summed left to right, nothing fused.
glm::vec4 transform_point(const glm::mat4& m, const glm::vec4& v) {
  glm::vec4 r;
  for (int i = 0; i < 4; ++i) r[i] = m[0][i] * v.x + m[1][i] * v.y + m[2][i] * v.z + m[3][i] * v.w;
  return r;
}

void raster_pos(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  MGL_COMPILE(raster_pos, x, y, z, w);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  RasterPosState& rp = ctx->current.raster;
  const glm::vec4 obj(x, y, z, w);
  const glm::vec4 eye = transform_point(ctx->transform.modelview.top(), obj);
  MatrixStack& projection = ctx->transform.projection;
  const glm::vec4 clip = transform_point(projection.top(), eye);
  // § 2.13: valid only inside the view volume (its boundary included) and every
  // enabled user clip plane's half-space.
  rp.valid = !(clip.z < -clip.w) && !(clip.z > clip.w) && !(clip.x > clip.w || clip.x < -clip.w ||
                                                             clip.y > clip.w || clip.y < -clip.w);
  for (int i = 0; i < kMaxUserClipPlanes && rp.valid; ++i)
    if (ctx->enabled[static_cast<GLenum>(GL_CLIP_PLANE0 + i)]) {
      const glm::vec4 q = tnl::clip_space_plane(ctx->transform.clip_plane[static_cast<std::size_t>(i)], projection.top(),
                                           projection.top_flags());
      if (tnl::user_plane_distance(q, clip) < 0.0f) rp.valid = false;
    }
  if (!rp.valid) return;
  const float d = clip.w == 0.0f ? 1.0f : 1.0f / clip.w;
  const ViewportState& vp = ctx->viewport;
  const float half_w = 0.5f * static_cast<float>(vp.width), half_h = 0.5f * static_cast<float>(vp.height);
  // Mesa keeps the depth range in float and computes these two in double from it.
  const double n = static_cast<float>(vp.depth_near), fr = static_cast<float>(vp.depth_far);
  const auto scale_z = static_cast<float>(0.5 * (fr - n));
  const auto translate_z = static_cast<float>(0.5 * (n + fr));
  rp.position = glm::vec4((clip.x * d) * half_w + (half_w + static_cast<float>(vp.x)),
                          (clip.y * d) * half_h + (half_h + static_cast<float>(vp.y)),
                          (clip.z * d) * scale_z + translate_z, clip.w);
  rp.distance = std::sqrt(eye.x * eye.x + eye.y * eye.y + eye.z * eye.z);
  // Lighting off: the current colours as they are (Mesa does not clamp them here).
  rp.color = ctx->current.color;
  rp.secondary_color = ctx->current.secondary_color;
  rp.index = ctx->current.index;
  // The current texture coordinates through each unit's texture matrix (texgen is not
  // applied to raster positions yet).
  for (std::size_t u = 0; u < kMaxTextureUnits; ++u)
    rp.texcoord[u] = transform_point(ctx->transform.texture[u].top(), ctx->current.texcoord[u]);
}

void window_pos(GLfloat x, GLfloat y, GLfloat z) {
  MGL_COMPILE(window_pos, x, y, z);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  RasterPosState& rp = ctx->current.raster;
  const ViewportState& vp = ctx->viewport;
  // z mapped onto the depth range in float, where Mesa keeps the range.
  const float n = static_cast<float>(vp.depth_near), fr = static_cast<float>(vp.depth_far);
  rp.position = glm::vec4(x, y, std::clamp(z, 0.0f, 1.0f) * (fr - n) + n, 1.0f);
  rp.valid = true;
  rp.distance = 0.0f;
  const auto clamp4 = [](const glm::vec4& c) { return glm::clamp(c, glm::vec4(0.0f), glm::vec4(1.0f)); };
  rp.color = clamp4(ctx->current.color);
  rp.secondary_color = clamp4(ctx->current.secondary_color);
  rp.index = ctx->current.index;
  for (int u = 0; u < kMaxTextureUnits; ++u) rp.texcoord[static_cast<std::size_t>(u)] = ctx->current.texcoord[static_cast<std::size_t>(u)];
}

// glBitmap with its bits already unpacked (at compile time in a list, § 5.4).
void bitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove,
            const std::uint8_t* bits) {
  MGL_COMPILE(bitmap, width, height, xorig, yorig, xmove, ymove,
              lists::copy(bits, bits && width > 0 && height > 0 ? std::size_t(width) * std::size_t(height) : 0));
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (width < 0 || height < 0) return record_error(*ctx, GL_INVALID_VALUE);
  RasterPosState& rp = ctx->current.raster;
  if (!rp.valid) return;
  Framebuffer& fb = ctx->framebuffer;
  if (bits && width > 0 && height > 0 && fb.attached()) {
    // Mesa's drawpix.c: the lower left pixel is floor(raster position + 1e-4 - origin).
    constexpr float kEpsilon = 0.0001f;
    const float fx = std::floor(rp.position.x + kEpsilon - xorig), fy = std::floor(rp.position.y + kEpsilon - yorig);
    const raster::Rect window = setup::window_rect(*ctx, false);
    if (std::fabs(fx) < 1e9f && std::fabs(fy) < 1e9f) {
      const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
      raster::Rect r{std::max(x0, window.x0), std::max(y0, window.y0), std::min(x0 + width, window.x1),
                     std::min(y0 + height, window.y1)};
      if (r.x0 < r.x1 && r.y0 < r.y1) {
        raster::BitmapCommand cmd;
        cmd.state = setup::Setup(*ctx).state();
        cmd.state.color_sum = false;  // llvmpipe's bitmap quad carries no secondary colour
        if (cmd.state.shade) {
          // Texturing with the raster position's coordinates, as Mesa's bitmap quad is
          // textured; fog stays off as before (bitmaps are drawn unfogged).
          auto shade = std::make_shared<fragment::ShadeState>(*cmd.state.shade.state);
          shade->fog = false;
          shade->color_sum = false;
          if (shade->units > 0) {
            for (int u = 0; u < std::min(kMaxTextureUnits, kVaryingTextureUnits); ++u)
              for (int i = 0; i < 4; ++i)
                cmd.color[kVaryingTexCoord0 + 4 * u + i] = rp.texcoord[static_cast<std::size_t>(u)][i];
            cmd.state.shade.state = std::move(shade);
          } else {
            cmd.state.shade.state.reset();
          }
        }
        cmd.x0 = x0;
        cmd.y0 = y0;
        cmd.width = width;
        // The quad's z goes to normalized coordinates and back through a 0.5/0.5 viewport,
        // the second step fused in the draw module's generated code.
        cmd.z = std::fma(rp.position.z * 2.0f - 1.0f, 0.5f, 0.5f);
        for (int k = 0; k < 4; ++k) cmd.color[k] = rp.color[k];
        const std::size_t bytes = std::size_t(width) * std::size_t(height);
        void* payload = ctx->bins.add_payload(bytes);
        std::memcpy(payload, bits, bytes);
        cmd.bits = static_cast<const std::uint8_t*>(payload);
        ctx->bins.add_command(r, sizeof cmd, raster::run_bitmap, false,
                              [&](void* body) { new (body) raster::BitmapCommand(cmd); });
      }
    }
  }
  rp.position.x += xmove;
  rp.position.y += ymove;
}

}  // namespace

MGLAPI void APIENTRY mglBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                               GLfloat ymove, const GLubyte* data) {
  Context* ctx = api::context();
  if (!ctx) return;
  const bool sized = width > 0 && height > 0;
  const std::vector<std::uint8_t> bits = sized ? pixel::unpack_bitmap(ctx->unpack, data, width, height)
                                               : std::vector<std::uint8_t>{};
  bitmap(width, height, xorig, yorig, xmove, ymove, sized && data ? bits.data() : nullptr);
}

MGLAPI void APIENTRY mglRasterPos2f(GLfloat x, GLfloat y) { raster_pos(x, y, 0.0f, 1.0f); }
MGLAPI void APIENTRY mglRasterPos2d(GLdouble x, GLdouble y) { raster_pos(f(x), f(y), 0.0f, 1.0f); }
MGLAPI void APIENTRY mglRasterPos2i(GLint x, GLint y) { raster_pos(f(x), f(y), 0.0f, 1.0f); }
MGLAPI void APIENTRY mglRasterPos2s(GLshort x, GLshort y) { raster_pos(f(x), f(y), 0.0f, 1.0f); }
MGLAPI void APIENTRY mglRasterPos3f(GLfloat x, GLfloat y, GLfloat z) { raster_pos(x, y, z, 1.0f); }
MGLAPI void APIENTRY mglRasterPos3d(GLdouble x, GLdouble y, GLdouble z) { raster_pos(f(x), f(y), f(z), 1.0f); }
MGLAPI void APIENTRY mglRasterPos3i(GLint x, GLint y, GLint z) { raster_pos(f(x), f(y), f(z), 1.0f); }
MGLAPI void APIENTRY mglRasterPos3s(GLshort x, GLshort y, GLshort z) { raster_pos(f(x), f(y), f(z), 1.0f); }
MGLAPI void APIENTRY mglRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { raster_pos(x, y, z, w); }
MGLAPI void APIENTRY mglRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  raster_pos(f(x), f(y), f(z), f(w));
}
MGLAPI void APIENTRY mglRasterPos4i(GLint x, GLint y, GLint z, GLint w) { raster_pos(f(x), f(y), f(z), f(w)); }
MGLAPI void APIENTRY mglRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w) { raster_pos(f(x), f(y), f(z), f(w)); }
MGLAPI void APIENTRY mglRasterPos2fv(const GLfloat* v) {
  if (v) raster_pos(v[0], v[1], 0.0f, 1.0f);
}
MGLAPI void APIENTRY mglRasterPos2dv(const GLdouble* v) {
  if (v) raster_pos(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
MGLAPI void APIENTRY mglRasterPos2iv(const GLint* v) {
  if (v) raster_pos(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
MGLAPI void APIENTRY mglRasterPos2sv(const GLshort* v) {
  if (v) raster_pos(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
MGLAPI void APIENTRY mglRasterPos3fv(const GLfloat* v) {
  if (v) raster_pos(v[0], v[1], v[2], 1.0f);
}
MGLAPI void APIENTRY mglRasterPos3dv(const GLdouble* v) {
  if (v) raster_pos(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
MGLAPI void APIENTRY mglRasterPos3iv(const GLint* v) {
  if (v) raster_pos(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
MGLAPI void APIENTRY mglRasterPos3sv(const GLshort* v) {
  if (v) raster_pos(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
MGLAPI void APIENTRY mglRasterPos4fv(const GLfloat* v) {
  if (v) raster_pos(v[0], v[1], v[2], v[3]);
}
MGLAPI void APIENTRY mglRasterPos4dv(const GLdouble* v) {
  if (v) raster_pos(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
MGLAPI void APIENTRY mglRasterPos4iv(const GLint* v) {
  if (v) raster_pos(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
MGLAPI void APIENTRY mglRasterPos4sv(const GLshort* v) {
  if (v) raster_pos(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}

MGLAPI void APIENTRY mglWindowPos2f(GLfloat x, GLfloat y) { window_pos(x, y, 0.0f); }
MGLAPI void APIENTRY mglWindowPos2d(GLdouble x, GLdouble y) { window_pos(f(x), f(y), 0.0f); }
MGLAPI void APIENTRY mglWindowPos2i(GLint x, GLint y) { window_pos(f(x), f(y), 0.0f); }
MGLAPI void APIENTRY mglWindowPos2s(GLshort x, GLshort y) { window_pos(f(x), f(y), 0.0f); }
MGLAPI void APIENTRY mglWindowPos3f(GLfloat x, GLfloat y, GLfloat z) { window_pos(x, y, z); }
MGLAPI void APIENTRY mglWindowPos3d(GLdouble x, GLdouble y, GLdouble z) { window_pos(f(x), f(y), f(z)); }
MGLAPI void APIENTRY mglWindowPos3i(GLint x, GLint y, GLint z) { window_pos(f(x), f(y), f(z)); }
MGLAPI void APIENTRY mglWindowPos3s(GLshort x, GLshort y, GLshort z) { window_pos(f(x), f(y), f(z)); }
MGLAPI void APIENTRY mglWindowPos2fv(const GLfloat* v) {
  if (v) window_pos(v[0], v[1], 0.0f);
}
MGLAPI void APIENTRY mglWindowPos2dv(const GLdouble* v) {
  if (v) window_pos(f(v[0]), f(v[1]), 0.0f);
}
MGLAPI void APIENTRY mglWindowPos2iv(const GLint* v) {
  if (v) window_pos(f(v[0]), f(v[1]), 0.0f);
}
MGLAPI void APIENTRY mglWindowPos2sv(const GLshort* v) {
  if (v) window_pos(f(v[0]), f(v[1]), 0.0f);
}
MGLAPI void APIENTRY mglWindowPos3fv(const GLfloat* v) {
  if (v) window_pos(v[0], v[1], v[2]);
}
MGLAPI void APIENTRY mglWindowPos3dv(const GLdouble* v) {
  if (v) window_pos(f(v[0]), f(v[1]), f(v[2]));
}
MGLAPI void APIENTRY mglWindowPos3iv(const GLint* v) {
  if (v) window_pos(f(v[0]), f(v[1]), f(v[2]));
}
MGLAPI void APIENTRY mglWindowPos3sv(const GLshort* v) {
  if (v) window_pos(f(v[0]), f(v[1]), f(v[2]));
}
