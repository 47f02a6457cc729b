#include "gl_recorder.hpp"

#include <cstring>
#include <sstream>

namespace mgl::glu_test {
Recording* g_recording = nullptr;
namespace {


std::uint64_t bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
std::uint64_t bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}
[[maybe_unused]] std::uint64_t bits(int i) { return static_cast<std::uint32_t>(i); }
std::uint64_t bits(unsigned i) { return i; }

template <class... A>
void record(const char* name, bool mgl, A... a) {
  if (g_recording) g_recording->calls.push_back(Call{name, mgl, {bits(a)...}, {}});
}

void record_matrix(const char* name, bool mgl, const double* m) {
  if (!g_recording) return;
  Call c{name, mgl, {}, {}};
  for (int i = 0; i < 16; ++i) c.args.push_back(bits(m[i]));
  g_recording->calls.push_back(std::move(c));
}
void record_matrix(const char* name, bool mgl, const float* m) {
  if (!g_recording) return;
  Call c{name, mgl, {}, {}};
  for (int i = 0; i < 16; ++i) c.args.push_back(bits(m[i]));
  g_recording->calls.push_back(std::move(c));
}

// The bytes a glTexImage call uses: each row's pixels (not its padding), rows at
// the current unpack alignment and row length, images at the image height, after the
// skips, for the formats and types GLU hands over.
std::vector<std::uint8_t> image_bytes(const std::uint8_t* p, int w, int h, int d, unsigned format, unsigned type) {
  int components = 1;
  switch (format) {
    case 0x1907: case 0x80E0: components = 3; break;  // RGB, BGR
    case 0x1908: case 0x80E1: components = 4; break;  // RGBA, BGRA
    case 0x190A: components = 2; break;               // LUMINANCE_ALPHA
    default: break;
  }
  int size = 4;
  switch (type) {
    case 0x1400: case 0x1401: size = 1; break;  // BYTE, UNSIGNED_BYTE
    case 0x1402: case 0x1403: size = 2; break;  // SHORT, UNSIGNED_SHORT
    case 0x8032: case 0x8362: size = 1, components = 1; break;  // 3_3_2, 2_3_3_REV
    case 0x8363: case 0x8364: case 0x8033: case 0x8365: case 0x8034: case 0x8366: size = 2, components = 1; break;
    case 0x8035: case 0x8367: case 0x8036: case 0x8368: size = 4, components = 1; break;
    default: break;
  }
  const int* u = g_recording->unpack;
  const int groups = u[1] > 0 ? u[1] : w;
  const std::size_t group = static_cast<std::size_t>(components) * size;
  const std::size_t used = static_cast<std::size_t>(w) * group;
  std::size_t row = static_cast<std::size_t>(groups) * group;
  const std::size_t align = static_cast<std::size_t>(u[0] > 0 ? u[0] : 1);
  row = (row + align - 1) / align * align;
  const std::size_t image = row * static_cast<std::size_t>(u[7] > 0 ? u[7] : h);
  const std::uint8_t* start = p + static_cast<std::size_t>(u[6]) * image + static_cast<std::size_t>(u[2]) * row +
                              static_cast<std::size_t>(u[3]) * group;
  std::vector<std::uint8_t> out;
  for (int i = 0; i < d; ++i)
    for (int r = 0; r < h; ++r) {
      const std::uint8_t* q = start + i * image + r * row;
      out.insert(out.end(), q, q + used);
    }
  return out;
}

void record_tex_image(const char* name, bool mgl, unsigned target, int level, int internal, int w, int h, int d,
                      unsigned format, unsigned type, const void* pixels) {
  if (!g_recording) return;
  const bool proxy = target == 0x8063 || target == 0x8064 || target == 0x8070 || target == 0x851B;
  if (proxy) {
    // Fits when every side is within the maximum (level 1 of the size asked for);
    // volumes against GL_MAX_3D_TEXTURE_SIZE.
    const int m = target == 0x8070 ? g_recording->max_texture_size / 4 : g_recording->max_texture_size;
    g_recording->proxy_width = (w <= m / 2 && h <= m / 2 && d <= m / 2) ? w : 0;
  }
  Call c{name, mgl, {bits(target), bits(level), bits(internal), bits(w), bits(h), bits(d), bits(format), bits(type)},
         {}};
  for (int i = 0; i < 4; ++i) c.args.push_back(bits(g_recording->unpack[i]));
  c.args.push_back(bits(g_recording->unpack[5]));
  c.args.push_back(bits(g_recording->unpack[6]));
  c.args.push_back(bits(g_recording->unpack[7]));
  if (pixels && !proxy) {
    c.data = image_bytes(static_cast<const std::uint8_t*>(pixels), w, h, d, format, type);
  }
  g_recording->calls.push_back(std::move(c));
}

int* store_field(unsigned pname) {
  switch (pname) {
    case 0x0CF5: return &g_recording->unpack[0];  // UNPACK_ALIGNMENT
    case 0x0CF2: return &g_recording->unpack[1];  // UNPACK_ROW_LENGTH
    case 0x0CF3: return &g_recording->unpack[2];  // UNPACK_SKIP_ROWS
    case 0x0CF4: return &g_recording->unpack[3];  // UNPACK_SKIP_PIXELS
    case 0x0CF1: return &g_recording->unpack[4];  // UNPACK_LSB_FIRST
    case 0x0CF0: return &g_recording->unpack[5];  // UNPACK_SWAP_BYTES
    case 0x806D: return &g_recording->unpack[6];  // UNPACK_SKIP_IMAGES
    case 0x806E: return &g_recording->unpack[7];  // UNPACK_IMAGE_HEIGHT
    case 0x0D05: return &g_recording->pack[0];
    case 0x0D02: return &g_recording->pack[1];
    case 0x0D03: return &g_recording->pack[2];
    case 0x0D04: return &g_recording->pack[3];
    case 0x0D01: return &g_recording->pack[4];
    case 0x0D00: return &g_recording->pack[5];
    case 0x806B: return &g_recording->pack[6];
    case 0x806C: return &g_recording->pack[7];
    default: return nullptr;
  }
}

void pixel_store(const char* name, bool mgl, unsigned pname, int value) {
  if (!g_recording) return;
  if (int* f = store_field(pname)) *f = value;
  record(name, mgl, pname, value);
}

void get_integer(unsigned pname, int* out) {
  if (!g_recording || !out) return;
  if (pname == 0x0D33) *out = g_recording->max_texture_size;  // MAX_TEXTURE_SIZE
  else if (pname == 0x8073) *out = g_recording->max_texture_size / 4;  // MAX_3D_TEXTURE_SIZE
  else if (pname == 0x0BA2) std::memcpy(out, g_recording->viewport, sizeof g_recording->viewport);  // VIEWPORT
  else if (pname == 0x0B40) out[0] = g_recording->polygon_mode[0], out[1] = g_recording->polygon_mode[1];
  else if (int* f = store_field(pname)) *out = *f;
  else *out = 0;
}

void get_float(unsigned pname, float* out) {
  if (!g_recording || !out) return;
  if (pname == 0x0BA6) std::memcpy(out, g_recording->modelview, 64);        // MODELVIEW_MATRIX
  else if (pname == 0x0BA7) std::memcpy(out, g_recording->projection, 64);  // PROJECTION_MATRIX
  else *out = 0;
}

// An evaluator map with its control points (each point's first `size` floats).
void record_map(const char* name, bool mgl, std::vector<std::uint64_t> args, const float* p, int size, int ui,
                int uo, int vi, int vo) {
  if (!g_recording) return;
  Call c{name, mgl, std::move(args), {}};
  for (int j = 0; j < vo; ++j)
    for (int i = 0; i < uo; ++i) {
      const auto* b = reinterpret_cast<const std::uint8_t*>(p + i * ui + j * vi);
      c.data.insert(c.data.end(), b, b + size * sizeof(float));
    }
  g_recording->calls.push_back(std::move(c));
}

}  // namespace

bool Call::operator==(const Call& o) const {
  return std::strcmp(name, o.name) == 0 && args == o.args && data == o.data;
}

void record_into(Recording* r) { g_recording = r; }

std::string describe(const Call& c) {
  std::ostringstream s;
  s << (c.mgl ? "m" : "") << c.name << "(";
  for (std::size_t i = 0; i < c.args.size(); ++i) {
    if (i) s << ", ";
    const std::uint64_t v = c.args[i];
    if (v >> 32) {
      double d;
      std::memcpy(&d, &v, 8);
      s << d;
    } else {
      float f;
      const std::uint32_t u = static_cast<std::uint32_t>(v);
      std::memcpy(&f, &u, 4);
      s << "0x" << std::hex << u << std::dec << "/" << f;
    }
  }
  s << ")";
  if (!c.data.empty()) s << " + " << c.data.size() << " bytes";
  return s.str();
}

std::size_t first_difference(const std::vector<Call>& a, const std::vector<Call>& b, std::string& why) {
  const std::size_t n = a.size() < b.size() ? a.size() : b.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!(a[i] == b[i])) {
      why = "call " + std::to_string(i) + ": " + describe(a[i]) + " vs " + describe(b[i]);
      const auto& x = a[i].data;
      const auto& y = b[i].data;
      std::size_t k = 0;
      while (k < x.size() && k < y.size() && x[k] == y[k]) ++k;
      if (k < x.size() && k < y.size()) {
        std::ostringstream s;
        s << "; first differing byte " << k << ":";
        for (std::size_t j = k - k % 4; j < k - k % 4 + 8 && j < x.size() && j < y.size(); ++j)
          s << " " << std::hex << int(x[j]) << "/" << int(y[j]);
        why += s.str();
      }
      return i;
    }
  if (a.size() != b.size()) {
    why = "lengths " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
    return n;
  }
  why.clear();
  return a.size();
}

}  // namespace mgl::glu_test


// The GL commands the GLU functions under test call, once per name.
// Exported (the build hides symbols by default) so that the GLU libraries bind to them.
#define RECORDER extern "C" __attribute__((visibility("default")))
#define MGL_RECORD_BOTH(ret, name, params, ...)                       \
  RECORDER ret gl##name params { record(#name, false, __VA_ARGS__); } \
  RECORDER ret mgl##name params { record(#name, true, __VA_ARGS__); }

namespace mgl::glu_test {
MGL_RECORD_BOTH(void, Begin, (unsigned mode), mode)
MGL_RECORD_BOTH(void, Vertex3f, (float x, float y, float z), x, y, z)
MGL_RECORD_BOTH(void, Normal3f, (float x, float y, float z), x, y, z)
MGL_RECORD_BOTH(void, TexCoord2f, (float s, float t), s, t)
MGL_RECORD_BOTH(void, Translated, (double x, double y, double z), x, y, z)
MGL_RECORD_BOTH(void, Translatef, (float x, float y, float z), x, y, z)
MGL_RECORD_BOTH(void, Scalef, (float x, float y, float z), x, y, z)
MGL_RECORD_BOTH(void, PushAttrib, (unsigned mask), mask)
MGL_RECORD_BOTH(void, Enable, (unsigned cap), cap)
MGL_RECORD_BOTH(void, Disable, (unsigned cap), cap)
MGL_RECORD_BOTH(void, MapGrid1f, (int n, float u1, float u2), n, u1, u2)
MGL_RECORD_BOTH(void, MapGrid2f, (int n, float u1, float u2, int m, float v1, float v2), n, u1, u2, m, v1, v2)
MGL_RECORD_BOTH(void, MapGrid2d, (int n, double u1, double u2, int m, double v1, double v2), n, u1, u2, m, v1, v2)
MGL_RECORD_BOTH(void, EvalMesh1, (unsigned mode, int i1, int i2), mode, i1, i2)
MGL_RECORD_BOTH(void, EvalMesh2, (unsigned mode, int i1, int i2, int j1, int j2), mode, i1, i2, j1, j2)
MGL_RECORD_BOTH(void, EvalPoint1, (int i), i)
MGL_RECORD_BOTH(void, EvalPoint2, (int i, int j), i, j)
MGL_RECORD_BOTH(void, EvalCoord1f, (float u), u)
MGL_RECORD_BOTH(void, EvalCoord2f, (float u, float v), u, v)
MGL_RECORD_BOTH(void, PolygonMode, (unsigned face, unsigned mode), face, mode)
MGL_RECORD_BOTH(void, Ortho, (double l, double r, double b, double t, double n, double f), l, r, b, t, n, f)
}  // namespace mgl::glu_test

RECORDER void glPopAttrib() { mgl::glu_test::record("PopAttrib", false); }
RECORDER void mglPopAttrib() { mgl::glu_test::record("PopAttrib", true); }
RECORDER void glGetFloatv(unsigned p, float* v) { mgl::glu_test::get_float(p, v); }
RECORDER void mglGetFloatv(unsigned p, float* v) { mgl::glu_test::get_float(p, v); }
#define MGL_RECORD_MAP1(prefix, is_mgl)                                                                   \
  RECORDER void prefix##Map1f(unsigned t, float u1, float u2, int stride, int order, const float* p) { \
    mgl::glu_test::record_map("Map1f", is_mgl, {t, bits(u1), bits(u2), bits(stride), bits(order)}, p,    \
                              stride, stride, order, 0, 1);                                            \
  }
#define MGL_RECORD_MAP2(prefix, is_mgl)                                                                  \
  RECORDER void prefix##Map2f(unsigned t, float u1, float u2, int us, int uo, float v1, float v2,    \
                              int vs, int vo, const float* p) {                                      \
    mgl::glu_test::record_map("Map2f", is_mgl,                                                           \
                              {t, bits(u1), bits(u2), bits(us), bits(uo), bits(v1), bits(v2), bits(vs), \
                               bits(vo)},                                                             \
                              p, us, us, uo, vs, vo);                                                 \
  }
namespace mgl::glu_test {
MGL_RECORD_MAP1(gl, false)
MGL_RECORD_MAP1(mgl, true)
MGL_RECORD_MAP2(gl, false)
MGL_RECORD_MAP2(mgl, true)
}  // namespace mgl::glu_test
RECORDER void glEnd() { mgl::glu_test::record("End", false); }
RECORDER void mglEnd() { mgl::glu_test::record("End", true); }
RECORDER void glMultMatrixd(const double* m) { mgl::glu_test::record_matrix("MultMatrixd", false, m); }
RECORDER void mglMultMatrixd(const double* m) { mgl::glu_test::record_matrix("MultMatrixd", true, m); }
RECORDER void glMultMatrixf(const float* m) { mgl::glu_test::record_matrix("MultMatrixf", false, m); }
RECORDER void mglMultMatrixf(const float* m) { mgl::glu_test::record_matrix("MultMatrixf", true, m); }

RECORDER void glPixelStorei(unsigned p, int v) { mgl::glu_test::pixel_store("PixelStorei", false, p, v); }
RECORDER void mglPixelStorei(unsigned p, int v) { mgl::glu_test::pixel_store("PixelStorei", true, p, v); }
RECORDER void glGetIntegerv(unsigned p, int* v) { mgl::glu_test::get_integer(p, v); }
RECORDER void mglGetIntegerv(unsigned p, int* v) { mgl::glu_test::get_integer(p, v); }
RECORDER const unsigned char* glGetString(unsigned) { return reinterpret_cast<const unsigned char*>("1.5 recorder"); }
RECORDER const unsigned char* mglGetString(unsigned) { return reinterpret_cast<const unsigned char*>("1.5 recorder"); }
RECORDER void glGetTexLevelParameteriv(unsigned, int, unsigned, int* v) {
  *v = mgl::glu_test::g_recording ? mgl::glu_test::g_recording->proxy_width : 0;
}
RECORDER void mglGetTexLevelParameteriv(unsigned, int, unsigned, int* v) {
  *v = mgl::glu_test::g_recording ? mgl::glu_test::g_recording->proxy_width : 0;
}
RECORDER void glTexImage1D(unsigned t, int l, int i, int w, int, unsigned f, unsigned ty, const void* p) {
  mgl::glu_test::record_tex_image("TexImage1D", false, t, l, i, w, 1, 1, f, ty, p);
}
RECORDER void mglTexImage1D(unsigned t, int l, int i, int w, int, unsigned f, unsigned ty, const void* p) {
  mgl::glu_test::record_tex_image("TexImage1D", true, t, l, i, w, 1, 1, f, ty, p);
}
RECORDER void glTexImage2D(unsigned t, int l, int i, int w, int h, int, unsigned f, unsigned ty, const void* p) {
  mgl::glu_test::record_tex_image("TexImage2D", false, t, l, i, w, h, 1, f, ty, p);
}
RECORDER void mglTexImage2D(unsigned t, int l, int i, int w, int h, int, unsigned f, unsigned ty, const void* p) {
  mgl::glu_test::record_tex_image("TexImage2D", true, t, l, i, w, h, 1, f, ty, p);
}
RECORDER void glTexImage3D(unsigned t, int l, int i, int w, int h, int d, int, unsigned f, unsigned ty,
                           const void* p) {
  mgl::glu_test::record_tex_image("TexImage3D", false, t, l, i, w, h, d, f, ty, p);
}
RECORDER void mglTexImage3D(unsigned t, int l, int i, int w, int h, int d, int, unsigned f, unsigned ty,
                            const void* p) {
  mgl::glu_test::record_tex_image("TexImage3D", true, t, l, i, w, h, d, f, ty, p);
}
