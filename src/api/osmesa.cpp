// The OSMesa API (<GL/osmesa.h>) over miniGL's contexts: the same handle type as the
// context API, with OSMesa's defaults and its ways of failing.
#include <GL/osmesa.h>
#include <minigl/minigl.h>

#include "api/entry.hpp"
#include "api/context_object.hpp"
#include "api/proc_address.hpp"

#include <array>
#include <cstdint>
#include <cstring>

namespace {

// The buffers OSMesa (Mesa 22.3) gives for a request, as measured by tests/api: depth
// rounds down to 16 or 24 bits (below 16 there is none); a stencil request needs the
// packed 24-bit depth / 8-bit stencil format.
int depth_bits_for(GLint requested, GLint stencil) {
  if (requested >= 24) return 24;
  if (requested >= 16) return stencil > 0 ? 24 : 16;
  return 0;
}

bool known_format(GLenum format) {
  switch (format) {
    case OSMESA_RGBA: case OSMESA_BGRA: case OSMESA_ARGB: case OSMESA_RGB: case OSMESA_BGR: case OSMESA_RGB_565:
      return true;
    default: return false;
  }
}

// The format/type pairs Mesa 22.3's OSMesaMakeCurrent accepts (osmesa_choose_format):
// RGBA, BGRA, ARGB and RGB with unsigned bytes, shorts or floats; RGB_565 with
// GL_UNSIGNED_SHORT_5_6_5; OSMESA_BGR with nothing (Mesa has no such format).
bool accepted(GLenum format, GLenum type) {
  if (format == OSMESA_RGB_565) return type == GL_UNSIGNED_SHORT_5_6_5;
  if (format == OSMESA_BGR) return false;
  return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_FLOAT;
}

// The caller's buffer in its own format, from miniGL's RGBA8 framebuffer. Where the
// pixel's channels go is Mesa's choice: with shorts and floats BGRA and ARGB are
// stored in RGBA order (Mesa picks R16G16B16A16 / R32G32B32A32 for all three), and
// RGB_565 packs red into the high bits, each channel the top bits of its 8-bit value
// (as llvmpipe converts: a green of 51 is 12, not round(51 * 63 / 255) = 13). Shorts
// and floats carry the 8-bit values miniGL renders (c * 257, c / 255): Mesa renders
// at 16 and 32 bits, so colours between the 8-bit steps differ.
// Stores through memcpy: the caller's buffer need not be aligned for its pixel type.
template <typename T>
void store(unsigned char* dst, std::size_t index, T value) {
  std::memcpy(dst + index * sizeof(T), &value, sizeof(T));
}

// One row of RGBA8 pixels (as uint32, red in the low byte) into the caller's format.
// Each loop is branch-free per pixel so that the compiler vectorizes it.
void convert_row(const std::uint32_t* src, unsigned char* dst, int n, GLenum format, GLenum type) {
  if (type == GL_UNSIGNED_BYTE && format != OSMESA_RGB) {
    if (format == OSMESA_BGRA) {
      for (int x = 0; x < n; ++x) {
        const std::uint32_t p = src[x];
        store<std::uint32_t>(dst, x, (p & 0xFF00FF00u) | ((p >> 16) & 0xFFu) | ((p & 0xFFu) << 16));
      }
    } else {  // OSMESA_ARGB: bytes a, r, g, b
      for (int x = 0; x < n; ++x) store<std::uint32_t>(dst, x, (src[x] >> 24) | (src[x] << 8));
    }
    return;
  }
  const int channels = format == OSMESA_RGB ? 3 : 4;
  if (type == GL_UNSIGNED_BYTE) {  // OSMESA_RGB
    for (int x = 0; x < n; ++x) std::memcpy(dst + 3 * x, &src[x], 3);
  } else if (format == OSMESA_RGB_565) {
    for (int x = 0; x < n; ++x) {
      const std::uint32_t p = src[x];
      store<std::uint16_t>(dst, x,
                           static_cast<std::uint16_t>(((p >> 3) & 0x1Fu) << 11 | ((p >> 10) & 0x3Fu) << 5 |
                                                      ((p >> 19) & 0x1Fu)));
    }
  } else if (type == GL_UNSIGNED_SHORT) {
    for (int x = 0; x < n; ++x)
      for (int i = 0; i < channels; ++i)
        store<std::uint16_t>(dst, static_cast<std::size_t>(x) * channels + i,
                             static_cast<std::uint16_t>(((src[x] >> (8 * i)) & 0xFFu) * 257u));
  } else {  // GL_FLOAT
    static const auto kUnit = [] {
      std::array<float, 256> t{};
      for (int v = 0; v < 256; ++v) t[v] = static_cast<float>(v) / 255.0f;
      return t;
    }();
    for (int x = 0; x < n; ++x)
      for (int i = 0; i < channels; ++i)
        store<float>(dst, static_cast<std::size_t>(x) * channels + i, kUnit[(src[x] >> (8 * i)) & 0xFFu]);
  }
}

void present_converted(MGLcontext* c) {
  const mgl::Framebuffer& fb = c->gl.framebuffer;
  const int w = fb.width(), h = fb.height();
  const int row_pixels = c->row_length > 0 ? c->row_length : c->width;
  const GLenum format = c->osmesa_format, type = c->osmesa_type;
  const int channels = format == OSMESA_RGB ? 3 : format == OSMESA_RGB_565 ? 1 : 4;
  const std::size_t channel_size = type == GL_FLOAT ? 4 : type == GL_UNSIGNED_BYTE ? 1 : 2;
  const std::size_t pixel_size = channels * channel_size;
  auto* base = static_cast<unsigned char*>(c->front);
  for (int y = 0; y < h; ++y)
    convert_row(fb.color_row(y), base + static_cast<std::size_t>(c->y_up ? y : h - 1 - y) * row_pixels * pixel_size,
                w, format, type);
}

bool direct(GLenum format, GLenum type) { return format == OSMESA_RGBA && type == GL_UNSIGNED_BYTE; }

OSMesaContext create(GLenum format, GLint depth, GLint stencil, GLint accum) {
  // Every format creates a context, as in Mesa; OSMesaMakeCurrent decides with the type.
  if (!known_format(format)) return nullptr;
  if (depth < 0 || stencil < 0 || accum < 0) return nullptr;
  MGLconfig cfg;
  cfg.depth_bits = depth_bits_for(depth, stencil);
  cfg.stencil_bits = stencil > 0 ? 8 : 0;
  cfg.accum_bits = accum > 0 ? 16 : 0;
  cfg.double_buffer = 0;
  MGLcontext* c = mglCreateContext(&cfg);
  if (c) c->osmesa_format = format;
  return c;
}

struct OsmesaProc {
  const char* name;
  OSMESAproc address;
};

}  // namespace

extern "C" {

MGL_EXPORT OSMesaContext mglOSMesaCreateContext(GLenum format, OSMesaContext) {
  // Mesa 22.3's defaults: 24-bit depth, 8-bit stencil, no accumulation.
  return create(format, 24, 8, 0);
}

MGL_EXPORT OSMesaContext mglOSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                   GLint accumBits, OSMesaContext) {
  return create(format, depthBits, stencilBits, accumBits);
}

MGL_EXPORT OSMesaContext mglOSMesaCreateContextAttribs(const int* attribList, OSMesaContext) {
  GLenum format = OSMESA_RGBA;
  // Mesa defaults every size the list leaves out to 0.
  int depth = 0, stencil = 0, accum = 0, profile = OSMESA_COMPAT_PROFILE, major = 1, minor = 0;
  for (const int* a = attribList; a && a[0]; a += 2) {
    switch (a[0]) {
      case OSMESA_FORMAT: format = static_cast<GLenum>(a[1]); break;
      case OSMESA_DEPTH_BITS: depth = a[1]; break;
      case OSMESA_STENCIL_BITS: stencil = a[1]; break;
      case OSMESA_ACCUM_BITS: accum = a[1]; break;
      case OSMESA_PROFILE: profile = a[1]; break;
      case OSMESA_CONTEXT_MAJOR_VERSION: major = a[1]; break;
      case OSMESA_CONTEXT_MINOR_VERSION: minor = a[1]; break;
      default: return nullptr;  // unknown attribute, as OSMesa
    }
  }
  // Only the compatibility profile, and only versions miniGL provides.
  if (profile != OSMESA_COMPAT_PROFILE) return nullptr;
  if (major < 1 || major > 1 || minor < 0 || minor > 5) return nullptr;
  return create(format, depth, stencil, accum);
}

MGL_EXPORT void mglOSMesaDestroyContext(OSMesaContext ctx) { mglDestroyContext(ctx); }

MGL_EXPORT GLboolean mglOSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                          GLsizei height) {
  if (!ctx && !buffer) {
    mglMakeCurrent(nullptr, nullptr, 0, 0);
    return GL_TRUE;
  }
  if (!ctx || !buffer || !accepted(ctx->osmesa_format, type)) return GL_FALSE;
  const GLenum old_type = ctx->osmesa_type;
  void (*const old_present)(MGLcontext*) = ctx->present;
  ctx->osmesa_type = type;
  ctx->present = direct(ctx->osmesa_format, type) ? nullptr : &present_converted;
  if (mglMakeCurrent(ctx, buffer, width, height)) return GL_TRUE;
  ctx->osmesa_type = old_type;  // a failed call changes nothing
  ctx->present = old_present;
  return GL_FALSE;
}

MGL_EXPORT OSMesaContext mglOSMesaGetCurrentContext(void) { return mglGetCurrentContext(); }

MGL_EXPORT void mglOSMesaPixelStore(GLint pname, GLint value) {
  MGLcontext* ctx = mglGetCurrentContext();
  if (!ctx) return;
  if (pname == OSMESA_ROW_LENGTH) mglContextPixelStore(ctx, MGL_ROW_LENGTH, value);
  else if (pname == OSMESA_Y_UP) mglContextPixelStore(ctx, MGL_Y_UP, value);
}

MGL_EXPORT void mglOSMesaGetIntegerv(GLint pname, GLint* value) {
  MGLcontext* ctx = mglGetCurrentContext();
  if (!value) return;
  switch (pname) {
    case OSMESA_WIDTH: *value = ctx ? ctx->width : 0; return;
    case OSMESA_HEIGHT: *value = ctx ? ctx->height : 0; return;
    case OSMESA_FORMAT: *value = ctx ? static_cast<GLint>(ctx->osmesa_format) : OSMESA_RGBA; return;
    case OSMESA_TYPE: *value = ctx ? static_cast<GLint>(ctx->osmesa_type) : GL_UNSIGNED_BYTE; return;
    case OSMESA_ROW_LENGTH: *value = ctx ? ctx->row_length : 0; return;
    case OSMESA_Y_UP: *value = ctx ? (ctx->y_up ? 1 : 0) : 1; return;
    case OSMESA_MAX_WIDTH:
    case OSMESA_MAX_HEIGHT: *value = mgl::kMaxViewportDim; return;
    default: return;
  }
}

MGL_EXPORT GLboolean mglOSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* bytesPerValue,
                                             void** buffer) {
  if (!c || !c->gl.framebuffer.attached() || !c->gl.framebuffer.has_depth()) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (bytesPerValue) *bytesPerValue = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  mgl::api::flush(c->gl);  // the caller reads the buffer next
  mgl::Framebuffer& fb = c->gl.framebuffer;
  if (width) *width = fb.width();
  if (height) *height = fb.height();
  if (fb.depth_bits() == 16) {
    // Mesa's Z16 buffer: two bytes a value. A copy, as Mesa's is (it reads its depth
    // texture into memory of its own at each call).
    const std::size_t n = static_cast<std::size_t>(fb.width()) * fb.height();
    c->depth16.resize(n);
    const std::uint32_t* z = fb.depth_data();
    for (std::size_t i = 0; i < n; ++i) c->depth16[i] = static_cast<std::uint16_t>(z[i]);
    if (bytesPerValue) *bytesPerValue = 2;
    if (buffer) *buffer = c->depth16.data();
    return GL_TRUE;
  }
  if (bytesPerValue) *bytesPerValue = 4;  // one uint32 per pixel, the value in its low depth_bits
  if (buffer) *buffer = fb.depth_data();
  return GL_TRUE;
}

MGL_EXPORT GLboolean mglOSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* format,
                                             void** buffer) {
  if (!c || !c->gl.framebuffer.attached()) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (format) *format = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  mgl::api::flush(c->gl);  // the caller reads the buffer next
  if (c->present && c->front) c->present(c);
  if (width) *width = c->width;
  if (height) *height = c->height;
  if (format) *format = static_cast<GLint>(c->osmesa_format);
  if (buffer) *buffer = c->present ? c->front : c->gl.framebuffer.color_base();
  return GL_TRUE;
}

MGL_EXPORT void mglOSMesaColorClamp(GLboolean) {
  // Colours are always clamped: miniGL's only colour buffer format is RGBA8.
}

MGL_EXPORT OSMESAproc mglOSMesaGetProcAddress(const char* funcName) {
  if (!funcName) return nullptr;
  static const OsmesaProc kOsmesaProcs[] = {
      {"OSMesaColorClamp", reinterpret_cast<OSMESAproc>(&mglOSMesaColorClamp)},
      {"OSMesaCreateContext", reinterpret_cast<OSMESAproc>(&mglOSMesaCreateContext)},
      {"OSMesaCreateContextAttribs", reinterpret_cast<OSMESAproc>(&mglOSMesaCreateContextAttribs)},
      {"OSMesaCreateContextExt", reinterpret_cast<OSMESAproc>(&mglOSMesaCreateContextExt)},
      {"OSMesaDestroyContext", reinterpret_cast<OSMESAproc>(&mglOSMesaDestroyContext)},
      {"OSMesaGetColorBuffer", reinterpret_cast<OSMESAproc>(&mglOSMesaGetColorBuffer)},
      {"OSMesaGetCurrentContext", reinterpret_cast<OSMESAproc>(&mglOSMesaGetCurrentContext)},
      {"OSMesaGetDepthBuffer", reinterpret_cast<OSMESAproc>(&mglOSMesaGetDepthBuffer)},
      {"OSMesaGetIntegerv", reinterpret_cast<OSMESAproc>(&mglOSMesaGetIntegerv)},
      {"OSMesaGetProcAddress", reinterpret_cast<OSMESAproc>(&mglOSMesaGetProcAddress)},
      {"OSMesaMakeCurrent", reinterpret_cast<OSMESAproc>(&mglOSMesaMakeCurrent)},
      {"OSMesaPixelStore", reinterpret_cast<OSMESAproc>(&mglOSMesaPixelStore)},
  };
  for (const OsmesaProc& p : kOsmesaProcs)
    if (std::strcmp(p.name, funcName) == 0) return p.address;
  return reinterpret_cast<OSMESAproc>(mgl::api::lookup_proc(funcName));
}

}  // extern "C"
