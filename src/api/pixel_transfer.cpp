// The pixel transfer state of GL 1.5 § 3.6.3 (glPixelTransfer, glPixelMap, § 4.3's
// glPixelZoom) and its queries (glGetPixelMap, § 6.1.3), with Mesa's errors
// (main/pixel.c). The operations themselves are pixel/transfer.hpp's.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace mgl;

namespace {

bool index_map(GLenum map) { return map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S; }

void pixel_transfer(GLenum pname, GLfloat param) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  PixelTransferState& t = ctx->pixel;
  switch (pname) {
    case GL_MAP_COLOR: t.map_color = param != 0.0f; return;
    case GL_MAP_STENCIL: t.map_stencil = param != 0.0f; return;
    // (GLint) of the float, as Mesa converts it (x86-64: out of range gives INT_MIN).
    case GL_INDEX_SHIFT: t.index_shift = param > -2147483648.0f && param < 2147483648.0f ? GLint(param) : INT32_MIN; return;
    case GL_INDEX_OFFSET: t.index_offset = param > -2147483648.0f && param < 2147483648.0f ? GLint(param) : INT32_MIN; return;
    case GL_RED_SCALE: t.scale[0] = param; return;
    case GL_GREEN_SCALE: t.scale[1] = param; return;
    case GL_BLUE_SCALE: t.scale[2] = param; return;
    case GL_ALPHA_SCALE: t.scale[3] = param; return;
    case GL_RED_BIAS: t.bias[0] = param; return;
    case GL_GREEN_BIAS: t.bias[1] = param; return;
    case GL_BLUE_BIAS: t.bias[2] = param; return;
    case GL_ALPHA_BIAS: t.bias[3] = param; return;
    case GL_DEPTH_SCALE: t.depth_scale = param; return;
    case GL_DEPTH_BIAS: t.depth_bias = param; return;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
}

// Mesa's store_pixelmap after its checks: colour maps clamped to [0, 1], S_TO_S rounded
// (roundf), I_TO_I as given.
template <typename T, typename ToFloat>
void pixel_map(GLenum map, GLsizei mapsize, const T* values, ToFloat to_float) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (mapsize < 1 || mapsize > kMaxPixelMapTable) return record_error(*ctx, GL_INVALID_VALUE);
  // The index maps' sizes are powers of two (§ 3.6.3).
  if (map >= GL_PIXEL_MAP_S_TO_S && map <= GL_PIXEL_MAP_I_TO_A && (mapsize & (mapsize - 1)) != 0)
    return record_error(*ctx, GL_INVALID_VALUE);
  if (!values) return;  // Mesa: no pixel unpack buffer, nothing to read
  PixelMap* m = ctx->pixel_maps.find(map);
  if (!m) return record_error(*ctx, GL_INVALID_ENUM);
  m->size = mapsize;
  for (GLsizei i = 0; i < mapsize; ++i) {
    const float v = to_float(values[i], index_map(map));
    m->values[std::size_t(i)] = map == GL_PIXEL_MAP_S_TO_S ? std::round(v)
                                : map == GL_PIXEL_MAP_I_TO_I ? v
                                                             : std::clamp(v, 0.0f, 1.0f);
  }
}

std::size_t copied_entries(GLsizei mapsize) { return std::size_t(std::clamp(mapsize, 0, kMaxPixelMapTable)); }

template <typename T, typename FromMap>
void get_pixel_map(GLenum map, T* values, FromMap from_map) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const PixelMap* m = ctx->pixel_maps.find(map);
  if (!m) return record_error(*ctx, GL_INVALID_ENUM);
  if (!values) return;
  for (GLint i = 0; i < m->size; ++i) values[i] = from_map(m->values[std::size_t(i)], map);
}

}  // namespace

MGLAPI void APIENTRY mglPixelTransferf(GLenum pname, GLfloat param) {
  MGL_COMPILE(mglPixelTransferf, pname, param);
  pixel_transfer(pname, param);
}
MGLAPI void APIENTRY mglPixelTransferi(GLenum pname, GLint param) {
  MGL_COMPILE(mglPixelTransferi, pname, param);
  pixel_transfer(pname, GLfloat(param));
}

MGLAPI void APIENTRY mglPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  MGL_COMPILE(mglPixelZoom, xfactor, yfactor);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  ctx->pixel.zoom_x = xfactor;
  ctx->pixel.zoom_y = yfactor;
}

MGLAPI void APIENTRY mglPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
  MGL_COMPILE(mglPixelMapfv, map, mapsize, lists::copy(values, copied_entries(mapsize)));
  pixel_map(map, mapsize, values, [](GLfloat v, bool) { return v; });
}
MGLAPI void APIENTRY mglPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
  MGL_COMPILE(mglPixelMapuiv, map, mapsize, lists::copy(values, copied_entries(mapsize)));
  // UINT_TO_FLOAT for colour maps (in double, as Mesa's macro), the value for index maps.
  pixel_map(map, mapsize, values,
            [](GLuint v, bool index) { return index ? GLfloat(v) : GLfloat(double(v) * (1.0 / 4294967295.0)); });
}
MGLAPI void APIENTRY mglPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
  MGL_COMPILE(mglPixelMapusv, map, mapsize, lists::copy(values, copied_entries(mapsize)));
  pixel_map(map, mapsize, values,
            [](GLushort v, bool index) { return index ? GLfloat(v) : GLfloat(v) * (1.0f / 65535.0f); });
}

MGLAPI void APIENTRY mglGetPixelMapfv(GLenum map, GLfloat* values) {
  get_pixel_map(map, values, [](GLfloat v, GLenum) { return v; });
}
MGLAPI void APIENTRY mglGetPixelMapuiv(GLenum map, GLuint* values) {
  get_pixel_map(map, values, [](GLfloat v, GLenum m) -> GLuint {
    // § 6.1.3: index maps return their integers. (Mesa copies S_TO_S's float bits and
    // scales I_TO_I as a colour.) Colours: FLOAT_TO_UINT, in double, truncated.
    if (index_map(m)) return v >= 4294967295.0f ? 0xFFFFFFFFu : v > 0.0f ? GLuint(v) : 0u;
    // A NaN entry (glPixelMapfv keeps it): 0, as Mesa's conversion gives on x86-64.
    return !(v > 0.0f) ? 0u : GLuint(double(v) * 4294967295.0);
  });
}
MGLAPI void APIENTRY mglGetPixelMapusv(GLenum map, GLushort* values) {
  get_pixel_map(map, values, [](GLfloat v, GLenum m) -> GLushort {
    // NaN entries (glPixelMapfv keeps them) give 0, as Mesa's conversions do on x86-64.
    if (!(v > 0.0f)) return 0;
    if (index_map(m)) return GLushort(std::min(v, 65535.0f));
    // CLAMPED_FLOAT_TO_USHORT: the clamped value times 65535, rounded (_mesa_lroundevenf).
    const float c = std::min(v, 1.0f) * 65535.0f;
    return GLushort(std::nearbyint(c));
  });
}
