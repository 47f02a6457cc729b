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
#include "state/matrix_inverse.hpp"
#include "pipeline/validate.hpp"
#include "texture/sample.hpp"
#include "tnl/clip.hpp"
#include "tnl/eye_space.hpp"
#include "util/clamp.hpp"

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

// --- Lighting, texgen and the fog distance of a raster position (§ 2.13), as Mesa's
// rastpos.c computes them on the CPU: plain float, in its operation order, from the
// derived light state light.c keeps (positions, half vectors and spot directions in eye
// or object space as _NeedEyeCoords says, the light-material products). Mesa's own
// departures are kept: the vertex is the object-space position whatever the space of
// the lights, the normal is never normalized, a light attenuated below 1e-3 or outside
// its cone adds nothing, not even its ambient term, and the front material alone
// lights it.

using Vec3 = std::array<float, 3>;

float dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void normalize3(Vec3& v) {  // NORMALIZE_3FV
  float len = dot3(v, v);
  if (len != 0.0f) {
    len = 1.0f / std::sqrt(len);
    v[0] *= len;
    v[1] *= len;
    v[2] *= len;
  }
}

// TRANSFORM_NORMAL: n times the upper 3x3 of column-major m, by rows of m's columns.
Vec3 transform_normal(const glm::mat4& m, const Vec3& n) {
  return {n[0] * m[0][0] + n[1] * m[0][1] + n[2] * m[0][2], n[0] * m[1][0] + n[1] * m[1][1] + n[2] * m[1][2],
          n[0] * m[2][0] + n[1] * m[2][1] + n[2] * m[2][2]};
}

struct RasterLit {
  glm::vec4 color, secondary;
};

RasterLit shade_raster_pos(Context& ctx, const glm::vec4& obj, const Vec3& normal, bool need_eye) {
  const LightingState& ls = ctx.lighting;
  const Material& mat = ls.material[0];
  const glm::mat4& mv = ctx.transform.modelview.top();
  unsigned& mv_flags = ctx.transform.modelview.top_flags();
  const Vec3 eye_z = need_eye ? Vec3{0.0f, 0.0f, 1.0f} : transform_normal(mv, Vec3{0.0f, 0.0f, 1.0f});
  glm::mat4 inv{1.0f};
  if (!need_eye) inv = gl_inverse(mv, mv_flags);
  // _BaseColor: emission + scene ambient * material ambient.
  Vec3 diffuse{mat.emission.r, mat.emission.g, mat.emission.b};
  for (int c = 0; c < 3; ++c) diffuse[std::size_t(c)] += mat.ambient[c] * ls.model_ambient[c];
  const float diffuse_alpha = std::clamp(mat.diffuse.a, 0.0f, 1.0f);
  Vec3 specular{0.0f, 0.0f, 0.0f};
  const Vec3 vertex{obj.x, obj.y, obj.z};
  for (int i = 0; i < kMaxLights; ++i) {
    if (!ctx.enabled[static_cast<GLenum>(GL_LIGHT0 + i)]) continue;
    const LightSource& l = ls.light[std::size_t(i)];
    const bool positional = l.position.w != 0.0f;
    const bool spot = l.spot_cutoff != 180.0f;
    glm::vec4 pos = need_eye ? l.position : transform_point(inv, l.position);
    Vec3 spot_dir{};
    Vec3 vp_inf{}, h_inf{};
    float inf_spot_attenuation = 1.0f;
    if (!positional) {
      vp_inf = {pos.x, pos.y, pos.z};
      normalize3(vp_inf);
      if (!ls.local_viewer) {
        h_inf = {vp_inf[0] + eye_z[0], vp_inf[1] + eye_z[1], vp_inf[2] + eye_z[2]};
        normalize3(h_inf);
      }
    } else {
      const float w_inv = 1.0f / pos.w;
      pos.x *= w_inv;
      pos.y *= w_inv;
      pos.z *= w_inv;
    }
    if (spot) {
      if (need_eye) {
        spot_dir = {l.spot_direction.x, l.spot_direction.y, l.spot_direction.z};
        normalize3(spot_dir);
      } else {
        Vec3 d{l.spot_direction.x, l.spot_direction.y, l.spot_direction.z};
        normalize3(d);
        spot_dir = transform_normal(mv, d);
      }
      normalize3(spot_dir);
      if (!positional) {
        const float pv_dot_dir = -dot3(vp_inf, spot_dir);
        inf_spot_attenuation = pv_dot_dir > l.cos_cutoff ? std::pow(pv_dot_dir, l.spot_exponent) : 0.0f;
      }
    }
    float attenuation = 1.0f;
    Vec3 vp;
    if (!positional) {
      vp = vp_inf;
      attenuation = inf_spot_attenuation;
    } else {
      vp = {pos.x - vertex[0], pos.y - vertex[1], pos.z - vertex[2]};
      const float d = std::sqrt(dot3(vp, vp));
      if (d > 1.0e-6f) {
        const float invd = 1.0f / d;
        for (float& c : vp) c *= invd;
      }
      attenuation = 1.0f / (l.constant_attenuation + d * (l.linear_attenuation + d * l.quadratic_attenuation));
      if (spot) {
        const float pv_dot_dir = -dot3(vp, spot_dir);
        if (pv_dot_dir < l.cos_cutoff) continue;
        attenuation *= std::pow(pv_dot_dir, l.spot_exponent);
      }
    }
    if (attenuation < 1e-3f) continue;
    Vec3 mat_ambient, mat_diffuse, mat_specular;
    for (int c = 0; c < 3; ++c) {
      mat_ambient[std::size_t(c)] = l.ambient[c] * mat.ambient[c];
      mat_diffuse[std::size_t(c)] = l.diffuse[c] * mat.diffuse[c];
      mat_specular[std::size_t(c)] = l.specular[c] * mat.specular[c];
    }
    const float n_dot_vp = dot3(normal, vp);
    if (n_dot_vp < 0.0f) {
      for (int c = 0; c < 3; ++c) diffuse[std::size_t(c)] += attenuation * mat_ambient[std::size_t(c)];
      continue;
    }
    Vec3 diffuse_contrib = mat_ambient;
    for (int c = 0; c < 3; ++c) diffuse_contrib[std::size_t(c)] += n_dot_vp * mat_diffuse[std::size_t(c)];
    Vec3 specular_contrib{0.0f, 0.0f, 0.0f};
    Vec3 h;
    if (ls.local_viewer) {
      Vec3 v = vertex;
      normalize3(v);
      h = {vp[0] - v[0], vp[1] - v[1], vp[2] - v[2]};
      normalize3(h);
    } else if (positional) {
      h = {vp[0] + eye_z[0], vp[1] + eye_z[1], vp[2] + eye_z[2]};
      normalize3(h);
    } else {
      h = h_inf;
    }
    const float n_dot_h = dot3(normal, h);
    if (n_dot_h > 0.0f) {
      const float spec_coef = std::pow(n_dot_h, mat.shininess);
      if (spec_coef > 1.0e-10f) {
        Vec3& target = ls.color_control == GL_SEPARATE_SPECULAR_COLOR ? specular_contrib : diffuse_contrib;
        for (int c = 0; c < 3; ++c) target[std::size_t(c)] += spec_coef * mat_specular[std::size_t(c)];
      }
    }
    for (int c = 0; c < 3; ++c) {
      diffuse[std::size_t(c)] += attenuation * diffuse_contrib[std::size_t(c)];
      specular[std::size_t(c)] += attenuation * specular_contrib[std::size_t(c)];
    }
  }
  const auto sat = clamp_unit_keep_nan;
  return {glm::vec4(sat(diffuse[0]), sat(diffuse[1]), sat(diffuse[2]), sat(diffuse_alpha)),
          glm::vec4(sat(specular[0]), sat(specular[1]), sat(specular[2]), 1.0f)};
}

// compute_texgen: the enabled coordinates of unit u replaced by generated ones.
void raster_texgen(const TextureUnit& unit, const glm::vec4& obj, const glm::vec4& eye, const Vec3& normal,
                   glm::vec4& tc) {
  Vec3 u{eye.x, eye.y, eye.z};
  normalize3(u);
  const float two_nu = 2.0f * dot3(normal, u);
  const float rx = u[0] - normal[0] * two_nu, ry = u[1] - normal[1] * two_nu, rz = u[2] - normal[2] * two_nu;
  const float m = rx * rx + ry * ry + (rz + 1.0f) * (rz + 1.0f);
  const float m_inv = m > 0.0f ? 0.5f * (1.0f / std::sqrt(m)) : 0.0f;
  const float r[3] = {rx, ry, rz};
  const auto dot4 = [](const glm::vec4& a, const glm::vec4& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; };
  for (int c = 0; c < 4; ++c) {
    if (!unit.gen_enabled[std::size_t(c)]) continue;
    const TexGenCoord& g = unit.gen[std::size_t(c)];
    switch (g.mode) {
      case GL_OBJECT_LINEAR: tc[c] = dot4(obj, g.object_plane); break;
      case GL_EYE_LINEAR: tc[c] = dot4(eye, g.eye_plane); break;
      case GL_SPHERE_MAP: if (c < 2) tc[c] = r[c] * m_inv + 0.5f; break;
      case GL_REFLECTION_MAP: if (c < 3) tc[c] = r[c]; break;
      case GL_NORMAL_MAP: if (c < 3) tc[c] = normal[std::size_t(c)]; break;
      default: break;
    }
  }
}

void raster_pos(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  MGL_COMPILE(raster_pos, x, y, z, w);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  RasterPosState& rp = ctx->current.raster;
  const glm::vec4 obj(x, y, z, w);
  const glm::vec4 eye = tnl::eye_position(ctx->transform.modelview.top(), obj);  // TRANSFORM_POINT's order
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
  // § 3.10: the fog coordinate, or the eye distance (Mesa's sqrtf, not |z|).
  rp.distance = ctx->fog.coord_src == GL_FOG_COORD ? ctx->current.fog_coord
                                                   : std::sqrt(eye.x * eye.x + eye.y * eye.y + eye.z * eye.z);
  // Lighting and texgen see the normal in eye space when Mesa's _NeedEyeCoords says so,
  // else the object-space normal with the lights carried into object space.
  const bool lighting = ctx->enabled[GL_LIGHTING];
  const bool need_eye = tnl::needs_eye_coordinates(*ctx);
  const glm::vec3& current_normal = ctx->current.normal;
  Vec3 normal{current_normal.x, current_normal.y, current_normal.z};
  if (need_eye) {
    MatrixStack& mv = ctx->transform.modelview;
    normal = transform_normal(gl_inverse(mv.top(), mv.top_flags()), normal);
  }
  if (lighting) {
    const RasterLit lit = shade_raster_pos(*ctx, obj, normal, need_eye);
    rp.color = lit.color;
    rp.secondary_color = lit.secondary;
  } else {
    // The current colours as they are (Mesa does not clamp them here); the secondary
    // colour's alpha is 1, as Mesa's current attribute holds it (glSecondaryColor has none).
    rp.color = ctx->current.color;
    rp.secondary_color = glm::vec4(glm::vec3(ctx->current.secondary_color), 1.0f);
  }
  rp.index = ctx->current.index;
  // Each unit's current coordinates, generated where texgen is on, through its texture
  // matrix.
  for (std::size_t u = 0; u < kMaxTextureUnits; ++u) {
    glm::vec4 tc = ctx->current.texcoord[u];
    const TextureUnit& unit = ctx->texture.units[u];
    if (unit.gen_enabled[0] || unit.gen_enabled[1] || unit.gen_enabled[2] || unit.gen_enabled[3])
      raster_texgen(unit, obj, eye, normal, tc);
    rp.texcoord[u] = transform_point(ctx->transform.texture[u].top(), tc);
  }
  // § 5.2: a valid raster position is a hit at its window z.
  if (ctx->render_mode.mode == GL_SELECT) ctx->render_mode.select.hit_at(rp.position.z);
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
  if (ctx->render_mode.mode == GL_SELECT) ctx->render_mode.select.hit_at(rp.position.z);
}

constexpr std::size_t kMaxBitmapBits = std::size_t{1} << 28;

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
  const GLenum mode = ctx->render_mode.mode;
  if (mode == GL_FEEDBACK)
    ctx->render_mode.feedback.write_pixel_token(GL_BITMAP_TOKEN, &rp.position[0], &rp.color[0], &rp.texcoord[0][0]);
  if (mode == GL_RENDER && bits && width > 0 && height > 0 && fb.attached()) {
    // Mesa's drawpix.c: the lower left pixel is floor(raster position + 1e-4 - origin).
    constexpr float kEpsilon = 0.0001f;
    const float fx = std::floor(rp.position.x + kEpsilon - xorig), fy = std::floor(rp.position.y + kEpsilon - yorig);
    // The derived state's snapshot and the pixels a point may reach (the drawable and
    // the scissor box), as every draw's.
    const setup::SetupState& derived = validate(*ctx).setup;
    const raster::Rect window = derived.point_slot.clip;
    if (std::fabs(fx) < 1e9f && std::fabs(fy) < 1e9f) {
      const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
      const auto end = [](int origin, GLsizei size, int limit) {
        return static_cast<int>(std::min<std::int64_t>(std::int64_t{origin} + size, limit));
      };
      raster::Rect r{std::max(x0, window.x0), std::max(y0, window.y0), end(x0, width, window.x1),
                     end(y0, height, window.y1)};
      if (r.x0 < r.x1 && r.y0 < r.y1) {
        raster::BitmapCommand cmd;
        cmd.state = derived.state;
        cmd.state.color_sum = false;  // llvmpipe's bitmap quad carries no secondary colour
        if (cmd.state.shade) {
          // Texturing with the raster position's coordinates, as Mesa's bitmap quad is
          // textured, and fog with the fog coordinate 0: llvmpipe runs the current
          // fragment program over the quad, whose vertex shader writes position, colour
          // and one texture coordinate (st_make_passthrough_vertex_shader), and a
          // fragment input no output matches reads 0 (lp_state_derived.c). § 3.10 fogs
          // them with the raster distance (expected-differences.txt, pixel-rectangle-fog).
          auto shade = std::make_shared<fragment::ShadeState>(*cmd.state.shade.state);
          shade->color_sum = false;
          for (int u = 0; u < std::min(kMaxTextureUnits, kVaryingTextureUnits); ++u)
            for (int i = 0; i < 4; ++i)
              cmd.color[kVaryingTexCoord0 + 4 * u + i] = rp.texcoord[static_cast<std::size_t>(u)][i];
          cmd.color[kVaryingFogCoord] = 0.0f;
          cmd.state.shade.state = std::move(shade);
        }
        fragment::derive_choices(cmd.state, ctx->framebuffer);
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
        ctx->bins.add_command_object(r, raster::run_bitmap, false, cmd);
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
  // The bits are unpacked to a byte each: a bitmap beyond 2^28 of them is refused as
  // memory Mesa too would fail to find for its copy, rather than an exception.
  if (sized && data && std::size_t(width) * std::size_t(height) > kMaxBitmapBits)
    return record_error(*ctx, GL_OUT_OF_MEMORY);
  // Between glBegin and glEnd, executed or compiled, the command fails and reads nothing
  // (Mesa's answer): there glPixelStore fails too, so the unpack state is not the one the
  // bits were laid out for (GLUT's glyphs, read past their ends).
  const bool fails = ctx->lists.recording() ? lists::inside_begin_end_while_compiling(*ctx) : ctx->inside_begin_end();
  const std::vector<std::uint8_t> bits = sized && data && !fails ? pixel::unpack_bitmap(ctx->unpack, data, width, height)
                                                                 : std::vector<std::uint8_t>{};
  bitmap(width, height, xorig, yorig, xmove, ymove, sized && data && !fails ? bits.data() : nullptr);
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
