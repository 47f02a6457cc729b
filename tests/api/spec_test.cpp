// miniGL alone, where a differential comparison cannot decide: the GL 1.5 minimums
// miniGL chose on purpose (Mesa's limits are larger), and calls Mesa crashes on (null
// pointers, OSMesa calls without a current context), for which the requirement is no
// crash and a sensible answer. Compiled against miniGL's headers only.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

// A current OSMesa context on an 8x8 buffer for the duration of a test.
struct Current {
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(8 * 8 * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  Current() { REQUIRE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 8, 8) == GL_TRUE); }
  ~Current() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

GLint get_int(GLenum pname) {
  GLint v = -1;
  glGetIntegerv(pname, &v);
  return v;
}

TEST_CASE("spec: matrix stacks have the GL 1.5 minimum depths", "[spec]") {
  Current c;
  CHECK(get_int(GL_MAX_MODELVIEW_STACK_DEPTH) == 32);
  CHECK(get_int(GL_MAX_PROJECTION_STACK_DEPTH) == 2);
  CHECK(get_int(GL_MAX_TEXTURE_STACK_DEPTH) == 2);
  const std::pair<GLenum, int> stacks[] = {{GL_MODELVIEW, 32}, {GL_PROJECTION, 2}, {GL_TEXTURE, 2}};
  for (auto [mode, depth] : stacks) {
    CAPTURE(mode);
    glMatrixMode(mode);
    for (int i = 1; i < depth; ++i) glPushMatrix();
    CHECK(glGetError() == GL_NO_ERROR);
    glPushMatrix();
    CHECK(glGetError() == GL_STACK_OVERFLOW);
    for (int i = 1; i < depth; ++i) glPopMatrix();
    CHECK(glGetError() == GL_NO_ERROR);
    glPopMatrix();
    CHECK(glGetError() == GL_STACK_UNDERFLOW);
  }
  glMatrixMode(GL_MODELVIEW);
}

TEST_CASE("spec: six user clip planes", "[spec]") {
  Current c;
  CHECK(get_int(GL_MAX_CLIP_PLANES) == 6);
  const GLdouble eq[4] = {1, 0, 0, 0};
  glClipPlane(GL_CLIP_PLANE0 + 5, eq);
  CHECK(glGetError() == GL_NO_ERROR);
  glClipPlane(GL_CLIP_PLANE0 + 6, eq);
  CHECK(glGetError() == GL_INVALID_ENUM);
  glEnable(GL_CLIP_PLANE0 + 6);
  CHECK(glGetError() == GL_INVALID_ENUM);
  CHECK(glIsEnabled(GL_CLIP_PLANE0 + 7) == GL_FALSE);
  CHECK(glGetError() == GL_INVALID_ENUM);
  GLdouble out[4] = {};
  glGetClipPlane(GL_CLIP_PLANE0 + 6, out);
  CHECK(glGetError() == GL_INVALID_ENUM);
}

TEST_CASE("spec: version and primitive modes of GL 1.5", "[spec]") {
  Current c;
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  REQUIRE(version);
  CHECK(std::string(version).rfind("1.5", 0) == 0);
  for (GLenum mode : {0xAu, 0xBu, 0xCu, 0xDu, 0xEu}) {  // the adjacency and patch modes of later GL
    CAPTURE(mode);
    glBegin(mode);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION);
  }
}

TEST_CASE("spec: null pointers to vector commands and queries do not crash", "[spec][robustness]") {
  Current c;
  glBegin(GL_TRIANGLES);
  glVertex2fv(nullptr);
  glVertex3fv(nullptr);
  glVertex4fv(nullptr);
  glVertex2dv(nullptr);
  glVertex3iv(nullptr);
  glVertex4sv(nullptr);
  glColor3fv(nullptr);
  glColor4fv(nullptr);
  glColor3ubv(nullptr);
  glColor4dv(nullptr);
  glNormal3fv(nullptr);
  glNormal3dv(nullptr);
  glEdgeFlagv(nullptr);
  glEnd();
  glLoadMatrixf(nullptr);
  glLoadMatrixd(nullptr);
  glMultMatrixf(nullptr);
  glMultMatrixd(nullptr);
  glLoadTransposeMatrixf(nullptr);
  glMultTransposeMatrixd(nullptr);
  glRectfv(nullptr, nullptr);
  const GLfloat one[2] = {1, 1};
  glRectfv(one, nullptr);
  glClipPlane(GL_CLIP_PLANE0, nullptr);
  glGetClipPlane(GL_CLIP_PLANE0, nullptr);
  glGetBooleanv(GL_VIEWPORT, nullptr);
  glGetIntegerv(GL_VIEWPORT, nullptr);
  glGetFloatv(GL_MODELVIEW_MATRIX, nullptr);
  glGetDoublev(GL_DEPTH_RANGE, nullptr);
  glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, nullptr);
  glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, nullptr);
  glPolygonStipple(nullptr);
  glGetPolygonStipple(nullptr);
  const GLenum e = glGetError();
  CHECK((e == GL_NO_ERROR || e == GL_INVALID_VALUE || e == GL_INVALID_OPERATION));
  // The context still works.
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  CHECK(c.buffer[1] == 255);
  CHECK(glGetError() == GL_NO_ERROR);
  // The matrices were not changed by the null loads.
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  CHECK(m[0] == 1.0f);
  CHECK(m[5] == 1.0f);
  CHECK(m[12] == 0.0f);
}

TEST_CASE("spec: glReadPixels at the limits of the coordinate range", "[spec][robustness]") {
  Current c;
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const GLint origins[][2] = {{INT_MAX - 1, INT_MAX - 1}, {INT_MIN, INT_MIN}, {INT_MAX, 0}, {0, INT_MIN + 1}};
  for (const auto& o : origins) {
    CAPTURE(o[0], o[1]);
    std::vector<std::uint8_t> out(3 * 3 * 4 + 16, 0xA5);
    glReadPixels(o[0], o[1], 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    CHECK(glGetError() == GL_NO_ERROR);
    // Nothing of the window is inside: the memory is left alone.
    CHECK(std::all_of(out.begin(), out.end(), [](std::uint8_t b) { return b == 0xA5; }));
  }
  // A rectangle from far outside reaching into the window reads the window's pixels.
  std::vector<std::uint8_t> out(static_cast<std::size_t>(INT16_MAX) * 4, 0xA5);
  glReadPixels(-(INT16_MAX - 4), 0, INT16_MAX, 1, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  CHECK(glGetError() == GL_NO_ERROR);
  const std::uint8_t* last = out.data() + (INT16_MAX - 4) * 4;
  CHECK((last[0] == 0 && last[1] == 0 && last[2] == 255 && last[3] == 255));
}

TEST_CASE("spec: OSMesa calls with null arguments or no current context", "[spec][osmesa][robustness]") {
  REQUIRE(OSMesaGetCurrentContext() == nullptr);
  GLint v = -7;
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  CHECK(v == 0);
  v = -7;
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  CHECK(v == 1);
  OSMesaGetIntegerv(OSMESA_WIDTH, nullptr);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 10);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  CHECK(OSMesaGetProcAddress(nullptr) == nullptr);
  GLint w = -7, h = -7, f = -7;
  void* p = &w;
  CHECK(OSMesaGetColorBuffer(nullptr, &w, &h, &f, &p) == GL_FALSE);
  CHECK((w == 0 && h == 0 && p == nullptr));
  CHECK(OSMesaGetDepthBuffer(nullptr, &w, &h, &f, &p) == GL_FALSE);
  CHECK(OSMesaGetColorBuffer(nullptr, nullptr, nullptr, nullptr, nullptr) == GL_FALSE);
  CHECK(OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 4, 4) == GL_TRUE);  // a release
  OSMesaDestroyContext(nullptr);
  // A NULL attribute list is the empty list.
  OSMesaContext ctx = OSMesaCreateContextAttribs(nullptr, nullptr);
  CHECK(ctx != nullptr);
  std::vector<std::uint8_t> buf(16, 0);
  REQUIRE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 2, 2) == GL_TRUE);
  // Null out-parameters are tolerated for a context with buffers.
  CHECK(OSMesaGetColorBuffer(ctx, nullptr, nullptr, nullptr, nullptr) == GL_TRUE);
  OSMesaGetDepthBuffer(ctx, nullptr, nullptr, nullptr, nullptr);
  // Destroying the current context leaves none current.
  OSMesaDestroyContext(ctx);
  CHECK(OSMesaGetCurrentContext() == nullptr);
  CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("spec: OSMesaGetProcAddress returns miniGL's entry points", "[spec][osmesa]") {
  CHECK(OSMesaGetProcAddress("glClear") == reinterpret_cast<OSMESAproc>(&glClear));
  CHECK(OSMesaGetProcAddress("glBegin") == reinterpret_cast<OSMESAproc>(&glBegin));
  CHECK(OSMesaGetProcAddress("glGetError") == reinterpret_cast<OSMESAproc>(&glGetError));
  CHECK(OSMesaGetProcAddress("OSMesaMakeCurrent") == reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent));
  // Every GL 1.5 command resolves, implemented or not yet (stubs record
  // GL_INVALID_OPERATION), so programs that load entry points at start-up run.
  const char* names[] = {"glAccum", "glBindTexture", "glBufferData", "glCallList", "glDrawArrays",
                         "glFogf", "glLightfv", "glMaterialfv", "glTexImage2D", "glStencilFunc",
                         "glBlendFunc", "glGenQueries", "glMapBuffer", "glWindowPos2f", "glMultiDrawArrays",
                         "glCompressedTexImage2D", "glSampleCoverage", "glActiveTexture", "glSecondaryColor3f"};
  for (const char* name : names) {
    CAPTURE(name);
    CHECK(OSMesaGetProcAddress(name) != nullptr);
  }
  CHECK(OSMesaGetProcAddress("glCreateShader") == nullptr);  // GL 2.0
  CHECK(OSMesaGetProcAddress("glClearX") == nullptr);
}

}  // namespace

TEST_CASE("spec: vertex-array and buffer commands between glBegin and glEnd, and GL 1.5 sizes", "[spec][arrays]") {
  // Mesa records no error for these (tests/render/expected-differences.txt,
  // arrays-begin-end-errors); GL 1.5 section 2.6.3 says GL_INVALID_OPERATION.
  Current c;
  float v[8] = {};
  GLuint b = 0;
  // Each call alone between glBegin and glEnd (glGetError is illegal there too).
  const auto inside = [](auto call) {
    glBegin(GL_TRIANGLES);
    call();
    glEnd();
    return glGetError();
  };
  CHECK(inside([] { glDrawArrays(GL_TRIANGLES, 0, 3); }) == GL_INVALID_OPERATION);
  CHECK(inside([&] { glGenBuffers(1, &b); }) == GL_INVALID_OPERATION);
  CHECK(b == 0);
  CHECK(inside([&] { glVertexPointer(2, GL_FLOAT, 0, v); }) == GL_INVALID_OPERATION);
  CHECK(inside([] { glEnableClientState(GL_VERTEX_ARRAY); }) == GL_INVALID_OPERATION);
  CHECK(inside([&] { glInterleavedArrays(GL_V2F, 0, v); }) == GL_INVALID_OPERATION);
  CHECK(inside([] { glArrayElement(0); }) == GL_NO_ERROR);  // legal inside
  CHECK(glIsEnabled(GL_VERTEX_ARRAY) == GL_FALSE);
  glSecondaryColorPointer(4, GL_FLOAT, 0, v);
  CHECK(glGetError() == GL_INVALID_VALUE);
  glDrawArrays(GL_POLYGON + 1, 0, 3);
  CHECK(glGetError() == GL_INVALID_ENUM);
}

TEST_CASE("spec: arrays Mesa crashes on draw nothing and do not crash", "[spec][arrays][robustness]") {
  Current c;
  float v[8] = {};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, nullptr);  // no element buffer, null indices
  glMultiDrawArrays(GL_TRIANGLES, nullptr, nullptr, 3);
  glMultiDrawElements(GL_TRIANGLES, nullptr, GL_UNSIGNED_INT, nullptr, 3);
  // An offset into a buffer deleted since: the array addresses nothing (Mesa reads the
  // offset as a client address and crashes).
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, 32, v, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(std::uintptr_t{8}));
  glDeleteBuffers(1, &b);
  CHECK(get_int(GL_VERTEX_ARRAY_BUFFER_BINDING) == 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBegin(GL_POINTS);
  glArrayElement(1);
  glEnd();
  // Huge counts and indices from a small buffer object: every read is bounded.
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, 32, v, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDrawArrays(GL_POINTS, 0, 100000);
  const GLuint far_indices[3] = {0xFFFFFFFFu, 0x7FFFFFFFu, 123456789u};
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, far_indices);
  glDrawRangeElements(GL_TRIANGLES, 0, 3, 3, GL_UNSIGNED_INT, far_indices);
  glBindBuffer(GL_ARRAY_BUFFER, b);  // an offset far past the end of the buffer
  glVertexPointer(2, GL_FLOAT, 1 << 30, reinterpret_cast<const void*>(std::uintptr_t{1} << 40));
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDrawArrays(GL_POINTS, 0, 3);
  glDrawArrays(GL_POINTS, INT_MAX - 1, 2);
  glDeleteBuffers(1, &b);
  CHECK(glGetError() == GL_NO_ERROR);
}

// Mesa 22.3.6 prints "Unsupported format/type" and loops for minutes on this read, so
// it is checked here by § 4.3.2: one bit per index, set where the index (after the
// transfer operations) is not 0, from bit SKIP_PIXELS on, MSB first unless LSB_FIRST.
TEST_CASE("spec: glReadPixels of stencil indices as GL_BITMAP", "[spec][readpixels]") {
  Current c;
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(1, 0, 2, 8);  // columns 1 and 2
  glClearStencil(5);
  glClear(GL_STENCIL_BUFFER_BIT);
  glScissor(7, 3, 1, 1);
  glClearStencil(2);
  glClear(GL_STENCIL_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  std::uint8_t out[16];
  std::memset(out, 0xA5, sizeof out);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 2, 8, 2, GL_STENCIL_INDEX, GL_BITMAP, out);
  CHECK(glGetError() == GL_NO_ERROR);
  CHECK(out[0] == 0x60);  // row 2: columns 1 and 2
  CHECK(out[1] == 0x61);  // row 3: and column 7
  CHECK(out[2] == 0xA5);
  // LSB first, skipping 3 bits: the other bits of the bytes keep their values.
  std::memset(out, 0, sizeof out);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
  glReadPixels(0, 3, 8, 1, GL_STENCIL_INDEX, GL_BITMAP, out);
  CHECK(out[0] == ((1u << 4) | (1u << 5)));
  CHECK(out[1] == (1u << 2));
  // Through the index offset: 0 - 2 wraps to 254 (not 0), 5 and 2 to 3 and 0.
  glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelTransferi(GL_INDEX_OFFSET, -2);
  std::memset(out, 0, sizeof out);
  glReadPixels(0, 3, 8, 1, GL_STENCIL_INDEX, GL_BITMAP, out);
  CHECK(out[0] == 0xFE);  // column 0 (254), 1-2 (3), 3-6 (254) set, 7 (0) not
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

// Wider than llvmpipe's largest texture: cut to 16384 columns as Mesa's clamp_size cuts
// it (rows keep their length), no error, nothing read past the rows given.
TEST_CASE("spec: glDrawPixels wider than the largest texture", "[spec][pixels][robustness]") {
  Current c;
  std::vector<std::uint8_t> wide(std::size_t(20000) * 2 * 4, 0x7F);
  glWindowPos2i(0, 0);
  glDrawPixels(20000, 2, GL_RGBA, GL_UNSIGNED_BYTE, wide.data());
  CHECK(glGetError() == GL_NO_ERROR);
  glDrawPixels(20000, 2, GL_LUMINANCE, GL_FLOAT, wide.data());
  CHECK(glGetError() == GL_NO_ERROR);
  std::uint8_t px[4] = {};
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  CHECK(px[3] == 255);  // the luminance image's alpha
}

// Mesa 22.3.6 crashes in glCopyTexImage2D when GL_READ_BUFFER is GL_NONE (it looks at
// the read buffer's format before it checks that there is one); its own check, and
// § 4.3.2, make it GL_INVALID_OPERATION, the texture untouched.
TEST_CASE("spec: glCopyTexImage from GL_READ_BUFFER GL_NONE", "[spec][buffers][robustness]") {
  Current c;
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glReadBuffer(GL_NONE);
  CHECK(glGetError() == GL_NO_ERROR);
  for (GLenum format : {GL_RGBA, GL_RGBA8, GL_LUMINANCE}) {
    CAPTURE(format);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, format, 0, 0, 4, 4, 0);
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, format, 0, 0, 4, 0);
    CHECK(glGetError() == GL_INVALID_OPERATION);
  }
  GLint w = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  CHECK(w == 0);
  // Depth needs no colour read buffer.
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 4, 0);
  CHECK(glGetError() == GL_NO_ERROR);
  glDeleteTextures(1, &tex);
}
