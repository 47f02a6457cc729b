// Regression tests of what the fuzzers found (docs/reliability.md, "Findings"), each
// written out as plain calls; the suite's ASan build turns a read outside the exactly
// sized arrays into a failure. The inputs that found them are in tests/fuzz/corpus
// (finding-*), replayed by the "fuzz: corpus replay" test.
#include <catch2/catch.hpp>

#include <GL/gl.h>
#include <minigl/minigl.h>

#include <cmath>
#include <memory>
#include <algorithm>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define MGL_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MGL_ASAN 1
#endif
#endif

namespace {
struct Current {
  MGLcontext* ctx = mglCreateContext(nullptr);
  std::vector<unsigned char> pixels = std::vector<unsigned char>(16 * 16 * 4);
  Current() { REQUIRE((ctx && mglMakeCurrent(ctx, pixels.data(), 16, 16))); }
  ~Current() {
    mglMakeCurrent(nullptr, nullptr, 0, 0);
    mglDestroyContext(ctx);
  }
};
}  // namespace

// Finding 1: a display list compiling glMaterialiv or glLightModeliv with a name that is
// not a parameter copied no values, and executing it converted four (one) of them.
TEST_CASE("reliability: finding 1, compiled glMaterialiv/glLightModeliv with a bad name", "[reliability][findings]") {
  Current c;
  const auto one = std::make_unique<GLint[]>(1);  // exactly one value: ASan sees any read past it
  one[0] = 7;
  glNewList(1, GL_COMPILE_AND_EXECUTE);
  glMaterialiv(GL_FRONT, 0x1D2A, one.get());
  glLightModeliv(0x1D2A, one.get());
  glEndList();
  CHECK(glGetError() == GL_INVALID_ENUM);
  glCallList(1);
  CHECK(glGetError() == GL_INVALID_ENUM);
  // Outside a list the same calls read nothing either.
  glMaterialiv(GL_FRONT, 0x1D2A, one.get());
  CHECK(glGetError() == GL_INVALID_ENUM);
}

// Findings 2 and 3 (extremes_test.cpp): glBufferData of 2^46 bytes and a 16384 x 16384
// context under a 1 GiB address-space limit threw std::bad_alloc through the C API; they
// are GL_OUT_OF_MEMORY and a refusing mglMakeCurrent now.
TEST_CASE("reliability: findings 2 and 3, allocations that fail", "[reliability][findings]") {
#ifdef MGL_ASAN
  WARN("not under ASan: its operator new aborts where it would throw");
  return;
#endif
  Current c;
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(1) << 46, nullptr, GL_STATIC_DRAW);
  CHECK(glGetError() == GL_OUT_OF_MEMORY);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(~0ull >> 1), nullptr, GL_STATIC_DRAW);
  CHECK(glGetError() == GL_OUT_OF_MEMORY);
  glDeleteBuffers(1, &b);
}

// Finding 4 (CI's bounded fuzz run): a zero-size glTexImage compiled into a display list
// copied its pixels with memcpy into the empty copy's null data (undefined behaviour,
// UBSan's nonnull-attribute check), for every row of a 0 x N image.
TEST_CASE("reliability: finding 4, a zero-size texture image compiled into a list", "[reliability][findings]") {
  Current c;
  const unsigned char texel[4] = {1, 2, 3, 4};
  glNewList(1, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 4, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glEndList();
  CHECK(glGetError() == GL_NO_ERROR);
  glCallList(1);
  glGetError();  // the sub-image's error (no level 0 of that size) is not the point
  GLint width = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
  CHECK(width == 0);
}

// Finding 5 (CI's bounded minigl_fuzz run, seed 1): glGetMaterialiv of a NaN colour
// converted NaN to GLint (undefined behaviour, UBSan's float-cast-overflow check); GL
// 1.5 § 6.1.2 leaves the value open, miniGL answers 0.
TEST_CASE("reliability: finding 5, integer queries of NaN colours", "[reliability][findings]") {
  Current c;
  const GLfloat nan4[4] = {NAN, NAN, NAN, NAN};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, nan4);
  glLightfv(GL_LIGHT0, GL_AMBIENT, nan4);
  const auto zeros = [](const GLint* v) { return v[0] == 0 && v[1] == 0 && v[2] == 0 && v[3] == 0; };
  GLint v[4] = {-1, -1, -1, -1};
  glGetMaterialiv(GL_FRONT, GL_DIFFUSE, v);
  CHECK(zeros(v));
  std::fill_n(v, 4, -1);
  glGetLightiv(GL_LIGHT0, GL_AMBIENT, v);
  CHECK(zeros(v));
  std::fill_n(v, 4, -1);
  glClearColor(NAN, NAN, NAN, NAN);
  glGetIntegerv(GL_COLOR_CLEAR_VALUE, v);
  CHECK(zeros(v));
  CHECK(glGetError() == GL_NO_ERROR);
}

// Found in review: glClear of the accumulation buffer converted a NaN clear value (which
// glClearAccum keeps, as Mesa does) to an integer and subtracted from it: undefined
// behaviour, which UBSan reports. Now x86-64's wrapping arithmetic, Mesa's result.
TEST_CASE("reliability: a NaN accumulation clear value", "[reliability][findings]") {
  MGLconfig config;
  mglDefaultConfig(&config);
  config.accum_bits = 16;
  MGLcontext* ctx = mglCreateContext(&config);
  REQUIRE(ctx);
  std::vector<unsigned char> pixels(16 * 16 * 4, 7);
  REQUIRE(mglMakeCurrent(ctx, pixels.data(), 16, 16));
  glClearAccum(NAN, NAN, NAN, NAN);
  glClear(GL_ACCUM_BUFFER_BIT);
  glAccum(GL_RETURN, 1.0f);
  glFinish();
  CHECK(glGetError() == GL_NO_ERROR);
  mglMakeCurrent(nullptr, nullptr, 0, 0);
  mglDestroyContext(ctx);
}

// Finding 6 (CI's bounded minigl_fuzz run, seed 1): glDrawElements compiled between a
// compiled glBegin and glEnd read its indices, here from an element-array-buffer offset
// with no buffer bound: client address 0x1d8. The draw is an error where it runs
// (§ 2.8), so while compiling there it reads nothing.
TEST_CASE("reliability: finding 6, array draws compiled between glBegin and glEnd", "[reliability][findings]") {
  Current c;
  const GLfloat vertices[] = {0, 0, 1, 0, 0, 1};
  glVertexPointer(2, GL_FLOAT, 0, vertices);
  glEnableClientState(GL_VERTEX_ARRAY);
  const void* offset = reinterpret_cast<const void*>(0x1d8);  // no buffer bound: a bad client pointer
  // Mesa 22.3.6 answers the same (with a valid pointer).
  glNewList(1, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, offset);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnd();
  glEndList();
  CHECK(glGetError() == GL_NO_ERROR);
  glCallList(1);
  CHECK(glGetError() == GL_INVALID_OPERATION);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// Finding 10 (the 30-minute minigl_fuzz run): glFogf(GL_FOG_MODE, -1.5e9) converted the
// float to GLenum directly, undefined for a value outside the type (UBSan
// float-cast-overflow). Such a value names no enum: GL_INVALID_ENUM, the mode unchanged,
// as Mesa answers ((GLenum)(GLint) of it is no mode either). UBSan fails the suite's
// sanitizer build on the old conversion.
TEST_CASE("reliability: finding 10, fog enums given as floats outside GLint", "[reliability][findings]") {
  Current c;
  const GLfloat bad[] = {-1.539e9f, 1e30f, -1e30f, 4e9f, INFINITY, -INFINITY, NAN};
  for (GLfloat v : bad) {
    glFogf(GL_FOG_MODE, v);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glFogfv(GL_FOG_COORD_SRC, &v);
    CHECK(glGetError() == GL_INVALID_ENUM);
  }
  GLint mode = 0, src = 0;
  glGetIntegerv(GL_FOG_MODE, &mode);
  glGetIntegerv(GL_FOG_COORD_SRC, &src);
  CHECK(mode == GL_EXP);
  CHECK(src == GL_FRAGMENT_DEPTH);
  glFogf(GL_FOG_MODE, static_cast<GLfloat>(GL_LINEAR));  // in range: the enum it names
  CHECK(glGetError() == GL_NO_ERROR);
  glGetIntegerv(GL_FOG_MODE, &mode);
  CHECK(mode == GL_LINEAR);
}

// Finding 13 (minigl_fuzz's glut operation): glutBitmapString between glBegin and glEnd.
// GLUT sets the unpack state for its glyphs, but there glPixelStorei fails, and glBitmap,
// which fails there too, still unpacked its bits under the program's state (here rows
// skipped far past the one byte given). It reads nothing now, executed or compiled, as
// Mesa answers: GL_INVALID_OPERATION.
TEST_CASE("reliability: finding 13, glBitmap between glBegin and glEnd reads nothing", "[reliability][findings]") {
  Current c;
  const auto one = std::make_unique<GLubyte[]>(1);
  one[0] = 0xFF;
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1 << 30);  // a read there faults, sanitizer or not
  glRasterPos2i(0, 0);
  GLfloat before[4] = {}, after[4] = {};
  glGetFloatv(GL_CURRENT_RASTER_POSITION, before);
  glBegin(GL_POINTS);
  glBitmap(8, 8, 0, 0, 1, 0, one.get());
  glEnd();
  CHECK(glGetError() == GL_INVALID_OPERATION);
  glNewList(1, GL_COMPILE);
  glBegin(GL_POINTS);
  glBitmap(8, 8, 0, 0, 1, 0, one.get());
  glEnd();
  glEndList();
  CHECK(glGetError() == GL_NO_ERROR);
  glCallList(1);
  CHECK(glGetError() == GL_INVALID_OPERATION);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, after);
  CHECK(after[0] == before[0]);  // the raster position did not move
}
