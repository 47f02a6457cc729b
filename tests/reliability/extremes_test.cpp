// Extremes: non-finite and huge coordinates, colours, normals, texture coordinates and
// matrix entries; singular matrices; the largest, zero-size and negative viewports and
// scissors; ten million vertices in one glBegin/glEnd; element indices past the arrays
// of a buffer object; a 16384x16384 context; allocations that cannot be satisfied. Each
// case must end without a crash or a hang, with the error GL 1.5 gives (none, or the
// one named), and the suite's ASan build watches every read. Every case prints one line
// "[extreme] case: result" (docs/reliability.md lists them).
#include <catch2/catch.hpp>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <minigl/minigl.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MGL_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define MGL_SANITIZED 1
#endif
#endif

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kSize = 64;

struct Fixture {
  MGLcontext* ctx = mglCreateContext(nullptr);
  std::vector<std::uint8_t> color = std::vector<std::uint8_t>(kSize * kSize * 4);
  Fixture() {
    REQUIRE(ctx);
    REQUIRE(mglMakeCurrent(ctx, color.data(), kSize, kSize));
    reset();
  }
  ~Fixture() {
    mglMakeCurrent(nullptr, nullptr, 0, 0);
    mglDestroyContext(ctx);
  }
  static void reset() {
    glViewport(0, 0, kSize, kSize);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  // Pixels that are not the clear colour, after glFinish.
  int drawn() {
    glFinish();
    int n = 0;
    for (std::size_t i = 0; i < color.size(); i += 4)
      n += color[i] | color[i + 1] | color[i + 2] | color[i + 3] ? 1 : 0;
    return n;
  }
};

const char* error_name(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "?";
  }
}

// One case: draws, reports, checks the error.
void report(const std::string& what, GLenum error, int drawn, GLenum expected = GL_NO_ERROR) {
  std::printf("[extreme] %s: %s, %d pixels drawn\n", what.c_str(), error_name(error), drawn);
  INFO(what);
  CHECK(error == expected);
}

void triangle(float x, float y, float z) {
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, 0);
  glVertex3f(0.5f, -0.5f, 0);
  glVertex3f(x, y, z);
  glEnd();
}

}  // namespace

TEST_CASE("reliability: non-finite and huge values", "[reliability][extremes]") {
  Fixture f;
  const std::pair<const char*, float> values[] = {{"NaN", kNaN}, {"+Inf", kInf}, {"-Inf", -kInf},
                                                  {"1e30", 1e30f}, {"-1e30", -1e30f}};
  for (const auto& [name, v] : values) {
    const std::string n = name;
    Fixture::reset();
    triangle(v, 0.5f, 0);
    report("triangle vertex x = " + n, glGetError(), f.drawn());
    Fixture::reset();
    glBegin(GL_LINES);
    glVertex2f(0, 0);
    glVertex4f(0.5f, 0.5f, 0, v);
    glEnd();
    report("line vertex w = " + n, glGetError(), f.drawn());
    Fixture::reset();
    glPointSize(4);
    glBegin(GL_POINTS);
    glVertex3f(0, v, 0);
    glEnd();
    glPointSize(1);
    report("point vertex y = " + n, glGetError(), f.drawn());
    Fixture::reset();
    glColor4f(v, 0.5f, v, 1);
    triangle(0, 0.5f, 0);
    glColor4f(1, 1, 1, 1);
    report("colour (" + n + ", 0.5, " + n + ", 1)", glGetError(), f.drawn());
    Fixture::reset();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glNormal3f(v, 0, v);
    triangle(0, 0.5f, 0);
    glDisable(GL_NORMALIZE);
    glNormal3f(0, 0, 1);
    report("lit normal (" + n + ", 0, " + n + ") normalized", glGetError(), f.drawn());
    Fixture::reset();
    glTexCoord4f(v, v, 0, v);
    triangle(0, 0.5f, 0);
    report("texture coordinates (" + n + ", " + n + ", 0, " + n + ")", glGetError(), f.drawn());
    // Sampled: the 8-bit bilinear path rounds s * size * 256 to an integer (found in
    // review: a signed overflow there for huge and NaN coordinates).
    for (const GLenum wrap : {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT}) {
      for (const GLint size : {4, 2}) {
        Fixture::reset();
        const GLubyte texels[16 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};  // 4x4 RGBA
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        for (GLint level = 1; (size >> level) > 0; ++level)
          glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, size >> level, size >> level, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                       texels);
        // The 4x4 texture mipmapped (the level of detail from NaN derivatives), the 2x2 not.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, size == 4 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
        glEnable(GL_TEXTURE_2D);
        glTexCoord4f(v, v, 0, 1);
        triangle(0, 0.5f, 0);
        glDisable(GL_TEXTURE_2D);
        report("sampled " + std::to_string(size) + "x" + std::to_string(size) + " texture, wrap " +
                   std::to_string(wrap) + ", coordinates (" + n + ", " + n + ")",
               glGetError(), f.drawn());
      }
    }
    Fixture::reset();
    GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    m[5] = v;
    m[12] = v;
    glLoadMatrixf(m);
    triangle(0, 0.5f, 0);
    report("modelview entries [5] and [12] = " + n, glGetError(), f.drawn());
    Fixture::reset();
    glMatrixMode(GL_PROJECTION);
    m[5] = 1;
    m[12] = 0;
    m[15] = v;
    glLoadMatrixf(m);
    glMatrixMode(GL_MODELVIEW);
    triangle(0, 0.5f, 0);
    report("projection entry [15] = " + n, glGetError(), f.drawn());
  }
  // Singular matrices: everything collapses to a point (or w = 0), nothing divides by zero.
  Fixture::reset();
  glScalef(0, 0, 0);
  triangle(0, 0.5f, 0);
  report("glScalef(0, 0, 0)", glGetError(), f.drawn());
  Fixture::reset();
  glMatrixMode(GL_PROJECTION);
  const GLfloat zero[16] = {};
  glLoadMatrixf(zero);
  glMatrixMode(GL_MODELVIEW);
  triangle(0, 0.5f, 0);
  report("all-zero projection (w = 0)", glGetError(), f.drawn());
  Fixture::reset();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  const GLfloat rank1[16] = {1, 1, 1, 0, 1, 1, 1, 0, 1, 1, 1, 0, 0, 0, 0, 1};
  glLoadMatrixf(rank1);  // its inverse (for normals) does not exist
  glNormal3f(0, 0, 1);
  triangle(0, 0.5f, 0);
  report("lit triangle under a rank-1 modelview", glGetError(), f.drawn());
}

TEST_CASE("reliability: viewports and scissors at their limits", "[reliability][extremes]") {
  Fixture f;
  GLint max_dims[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_dims);
  std::printf("[extreme] GL_MAX_VIEWPORT_DIMS: %d x %d\n", max_dims[0], max_dims[1]);
  CHECK(max_dims[0] >= kSize);
  struct Case {
    const char* what;
    GLint x, y;
    GLsizei w, h;
    GLenum error;
  };
  const Case viewports[] = {
      {"viewport GL_MAX_VIEWPORT_DIMS", 0, 0, max_dims[0], max_dims[1], GL_NO_ERROR},
      {"viewport at -MAX/2 of MAX", -max_dims[0] / 2, -max_dims[1] / 2, max_dims[0], max_dims[1], GL_NO_ERROR},
      {"viewport 2^31-1 (clamped to the maximum)", 0, 0, 0x7FFFFFFF, 0x7FFFFFFF, GL_NO_ERROR},
      {"viewport 0 x 0", 10, 10, 0, 0, GL_NO_ERROR},
      {"viewport 1 x 1", 10, 10, 1, 1, GL_NO_ERROR},
      {"viewport -1 wide", 0, 0, -1, 10, GL_INVALID_VALUE},
      {"viewport at (2^31-1, 2^31-1)", 0x7FFFFFFF, 0x7FFFFFFF, 10, 10, GL_NO_ERROR},
  };
  for (const Case& c : viewports) {
    Fixture::reset();
    glViewport(c.x, c.y, c.w, c.h);
    const GLenum e = glGetError();
    triangle(0, 0.9f, 0);
    glLineWidth(8);
    glBegin(GL_LINE_LOOP);
    glVertex2f(-1, -1);
    glVertex2f(1, 1);
    glVertex2f(1, -1);
    glEnd();
    glLineWidth(1);
    report(c.what, e, f.drawn(), c.error);
  }
  const Case scissors[] = {
      {"scissor 0 x 0", 5, 5, 0, 0, GL_NO_ERROR},
      {"scissor 2^31-1 wide at (-2^31, 0)", -0x7FFFFFFF - 1, 0, 0x7FFFFFFF, 0x7FFFFFFF, GL_NO_ERROR},
      {"scissor -5 high", 0, 0, 5, -5, GL_INVALID_VALUE},
  };
  for (const Case& c : scissors) {
    Fixture::reset();
    glScissor(c.x, c.y, c.w, c.h);
    const GLenum e = glGetError();
    glEnable(GL_SCISSOR_TEST);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    triangle(0, 0.9f, 0);
    report(c.what, e, f.drawn(), c.error);
    glScissor(0, 0, kSize, kSize);
  }
}

TEST_CASE("reliability: ten million vertices in one glBegin/glEnd", "[reliability][extremes]") {
  Fixture f;
  glPointSize(1);
  glBegin(GL_POINTS);
  // Outside the view volume but for every millionth: the batch must stay bounded.
  for (int i = 0; i < 10000000; ++i) glVertex2f(i % 1000000 == 0 ? 0.0f : 3.0f, 0);
  glEnd();
  report("10,000,000 points in one glBegin/glEnd (10 inside the view)", glGetError(), f.drawn());
}

// Found in review: glEvalMesh looped on GLint indices (i2 = INT_MAX never ended) and
// sized its rows from i2 - i1 + 1 (overflow, then a 4-billion-vertex allocation); a
// compiled glMap sized its copy from an order and stride glMap then rejects.
TEST_CASE("reliability: evaluator grids and maps of extreme sizes", "[reliability][extremes]") {
  Fixture f;
  const GLfloat points[2 * 4] = {-0.5f, -0.5f, 0, 1, 0.5f, 0.5f, 0, 1};
  glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 2, points);
  glEnable(GL_MAP1_VERTEX_4);
  glMapGrid1f(2, 0, 1);
  glEvalMesh1(GL_LINE, 0, INT_MAX);
  report("glEvalMesh1(GL_LINE, 0, INT_MAX)", glGetError(), f.drawn(), GL_OUT_OF_MEMORY);
  glEvalMesh1(GL_POINT, INT_MIN, INT_MAX);
  report("glEvalMesh1(GL_POINT, INT_MIN, INT_MAX)", glGetError(), f.drawn(), GL_OUT_OF_MEMORY);
  glEvalMesh1(GL_LINE, 0, 2);
  report("glEvalMesh1(GL_LINE, 0, 2)", glGetError(), f.drawn());
  const GLfloat patch[2 * 2 * 3] = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, -0.5f, 0.5f, 0, 0.5f, 0.5f, 0};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, patch);
  glEnable(GL_MAP2_VERTEX_3);
  glMapGrid2f(2, 0, 1, 2, 0, 1);
  for (const GLenum mode : {GL_POINT, GL_LINE, GL_FILL}) {
    glEvalMesh2(mode, INT_MIN, INT_MAX, 0, 1);
    report("glEvalMesh2(" + std::to_string(mode) + ", INT_MIN, INT_MAX, 0, 1)", glGetError(), f.drawn(),
           GL_OUT_OF_MEMORY);
    glEvalMesh2(mode, 0, 65536, 0, 65536);
    report("glEvalMesh2(" + std::to_string(mode) + ", 0, 65536, 0, 65536)", glGetError(), f.drawn(),
           GL_OUT_OF_MEMORY);
  }
  glEvalMesh2(GL_FILL, 0, 2, 0, 2);
  report("glEvalMesh2(GL_FILL, 0, 2, 0, 2)", glGetError(), f.drawn());
  // Compiled with orders and strides glMap rejects: nothing is read past the 8 floats
  // (before, the copy read (order - 1) * stride floats, with the product overflowing).
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 1 << 20, points);
  glMap1f(GL_MAP1_VERTEX_4, 0, 1, 1 << 30, 1 << 20, points);
  glMap1f(GL_MAP1_VERTEX_4, 0, 1, 1, 2, points);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 1 << 20, 0, 1, 6, 2, patch);
  glEndList();
  report("glMap1f/glMap2f compiled with huge or short orders and strides", glGetError(), f.drawn());
  glCallList(list);
  report("the list called: its glMap calls rejected", glGetError(), f.drawn(), GL_INVALID_VALUE);
  glDeleteLists(list, 1);
}

// Found in review: glBitmap unpacked width * height bytes whatever the size (an
// exception through the C API for 65536 x 65536), and its window rectangle added the
// width to the origin in int.
TEST_CASE("reliability: glBitmap of extreme sizes and positions", "[reliability][extremes]") {
  Fixture f;
  const GLubyte one[4] = {0xFF, 0xFF, 0xFF, 0xFF};
  glWindowPos2f(4, 4);
  glBitmap(65536, 65536, 0, 0, 0, 0, one);
  report("glBitmap(65536, 65536, ...)", glGetError(), f.drawn(), GL_OUT_OF_MEMORY);
  glBitmap(65536, 65536, 0, 0, 1, 0, nullptr);
  report("glBitmap(65536, 65536, ...) of no bits", glGetError(), f.drawn());
  glWindowPos2f(2.0e9f, 4);
  glBitmap(8, 1, 0, 0, 0, 0, one);
  report("glBitmap at window x = 2e9", glGetError(), f.drawn());
  glWindowPos2f(4, 4);
  glBitmap(8, 1, 0, 0, 0, 0, one);
  report("glBitmap(8, 1) at (4, 4)", glGetError(), f.drawn());
  CHECK(f.drawn() == 8);
}

// Found in review: a NaN reaching the colour maps (an infinite scale times 0, a NaN
// bias) indexed the map at INT_MIN in glReadPixels.
TEST_CASE("reliability: pixel rectangles through non-finite transfers", "[reliability][extremes]") {
  Fixture f;
  const std::pair<GLenum, float> transfers[] = {{GL_RED_SCALE, kInf},  {GL_RED_SCALE, -kInf}, {GL_GREEN_SCALE, kNaN},
                                                {GL_BLUE_BIAS, kNaN},  {GL_ALPHA_BIAS, kInf}, {GL_RED_BIAS, -1e30f}};
  const GLfloat map[4] = {0.25f, kNaN, kInf, 0.75f};
  for (const bool nan_map : {false, true}) {
    if (nan_map)
      for (GLenum m = GL_PIXEL_MAP_R_TO_R; m <= GL_PIXEL_MAP_A_TO_A; ++m) glPixelMapfv(m, 4, map);
    for (const auto& [pname, v] : transfers) {
      const std::string what = std::string(nan_map ? "maps of NaN and Inf, " : "") + "pixel transfer " +
                               std::to_string(pname) + " = " + std::to_string(v) + ", GL_MAP_COLOR";
      Fixture::reset();
      glPixelTransferf(pname, v);
      glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
      GLfloat px[16];
      glReadPixels(0, 0, 2, 2, GL_RGBA, GL_FLOAT, px);
      report("glReadPixels, " + what, glGetError(), f.drawn());
      const GLfloat image[16] = {kNaN, kInf, -kInf, 0.5f, 1e30f, -1e30f, kNaN, 1, 0, 0, 0, 0, 1, 1, 1, 1};
      glWindowPos2i(4, 4);
      glDrawPixels(2, 2, GL_RGBA, GL_FLOAT, image);
      report("glDrawPixels of NaN and Inf, " + what, glGetError(), f.drawn());
      glCopyPixels(0, 0, 8, 8, GL_COLOR);
      report("glCopyPixels, " + what, glGetError(), f.drawn());
      glPixelTransferf(pname, pname == GL_RED_SCALE || pname == GL_GREEN_SCALE ? 1.0f : 0.0f);
      glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    }
  }
  // Without NaN maps, a NaN looks up entry 0 of the default one-entry maps: 0.
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, map);
  glPixelTransferf(GL_RED_SCALE, kInf);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  GLfloat px[4] = {-1, -1, -1, -1};
  Fixture::reset();
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
  CHECK(px[0] == 0.25f);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
}

// Found in review: glCopyPixels of more than 2^28 pixels returned silently, where
// glBitmap (and glDrawPixels, whose images stop at 16384 x 16384) record
// GL_OUT_OF_MEMORY: one rule now.
TEST_CASE("reliability: glCopyPixels beyond the largest image", "[reliability][extremes]") {
  Fixture f;
  glWindowPos2i(0, 0);
  glCopyPixels(0, 0, 65536, 65536, GL_COLOR);
  report("glCopyPixels of 65536 x 65536", glGetError(), f.drawn(), GL_OUT_OF_MEMORY);
  glCopyPixels(-16384, 0, 16385, 16384, GL_COLOR);
  report("glCopyPixels of 16385 x 16384", glGetError(), f.drawn(), GL_OUT_OF_MEMORY);
  glCopyPixels(0, 0, 8, 8, GL_COLOR);
  report("glCopyPixels of 8 x 8 after them", glGetError(), f.drawn());
}

// Found in review: the skips glReadPixels advances by the part of the rectangle left of
// or below the buffer were added in int (an overflow for a skip near INT_MAX), and NaN
// entries of the pixel maps were converted to integers by glGetPixelMapu{s,i}v.
TEST_CASE("reliability: pixel rectangles with huge skips and NaN map entries", "[reliability][extremes]") {
  Fixture f;
  GLubyte px[64] = {};
  glPixelStorei(GL_PACK_SKIP_PIXELS, 2000000000);
  glPixelStorei(GL_PACK_SKIP_ROWS, 2000000000);
  glReadPixels(-2000000000, -2000000000, 100, 100, GL_RGBA, GL_UNSIGNED_BYTE, px);
  report("glReadPixels at (-2e9, -2e9) with skips of 2e9", glGetError(), f.drawn());
  glReadPixels(INT_MIN, INT_MIN, INT_MAX, INT_MAX, GL_RGBA, GL_UNSIGNED_BYTE, px);
  report("glReadPixels at (INT_MIN, INT_MIN), INT_MAX wide, with skips of 2e9", glGetError(), f.drawn());
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, INT_MAX);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, INT_MAX);
  glWindowPos2i(-1000000000, 4);
  glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  report("glDrawPixels of 0 x 0 under skips of INT_MAX", glGetError(), f.drawn());
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);

  const GLfloat nan_map[4] = {kNaN, 0.5f, kNaN, kInf};
  for (const GLenum m : {GLenum(GL_PIXEL_MAP_I_TO_I), GLenum(GL_PIXEL_MAP_S_TO_S), GLenum(GL_PIXEL_MAP_I_TO_R),
                         GLenum(GL_PIXEL_MAP_R_TO_R)}) {
    glPixelMapfv(m, 4, nan_map);
    GLuint ui[4] = {7, 7, 7, 7};
    GLushort us[4] = {7, 7, 7, 7};
    glGetPixelMapuiv(m, ui);
    glGetPixelMapusv(m, us);
    const std::string what = "glGetPixelMapu{i,s}v of NaN entries, map " + std::to_string(m);
    report(what, glGetError(), f.drawn());
    INFO(what);
    CHECK(ui[0] == 0);
    CHECK(us[0] == 0);
    CHECK(ui[2] == 0);
    CHECK(us[2] == 0);
  }
}

TEST_CASE("reliability: element indices past a buffer object's arrays", "[reliability][extremes]") {
  Fixture f;
  GLuint buffers[2];
  glGenBuffers(2, buffers);
  const GLfloat vertices[] = {-0.5f, -0.5f, 0.5f, -0.5f, 0, 0.5f};
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glEnableClientState(GL_VERTEX_ARRAY);
  const GLuint indices[] = {0, 1, 2, 3, 1000000000u, 2, 0, 1, 0xFFFFFFFFu};
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
  glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_INT, nullptr);
  report("glDrawElements, 3 triangles of which 2 index past the 3 vertices", glGetError(), f.drawn());
  // Offsets past the buffer's end.
  Fixture::reset();
  glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(std::uintptr_t(1) << 40));
  glDrawArrays(GL_TRIANGLES, 0, 3);
  report("glDrawArrays with the vertex offset 2^40 in a 24-byte buffer", glGetError(), f.drawn());
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDeleteBuffers(2, buffers);
}

TEST_CASE("reliability: the largest context and allocations that fail", "[reliability][extremes]") {
  // 16384 x 16384 is GL_MAX_VIEWPORT_DIMS; its buffers (2 GiB) are mapped, not touched,
  // so a scissored clear and one triangle cost only the pages they write.
  MGLcontext* ctx = mglCreateContext(nullptr);
  REQUIRE(ctx);
  const int ok = mglMakeCurrent(ctx, nullptr, 16384, 16384);
  std::printf("[extreme] 16384 x 16384 context (own buffers): mglMakeCurrent returns %d\n", ok);
  if (ok) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(8000, 8000, 64, 64);
    glViewport(8000, 8000, 64, 64);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    triangle(0, 0.5f, 0);
    GLubyte px[4] = {};
    glReadPixels(8032, 8030, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    std::printf("[extreme] 16384 x 16384 context: pixel (8032, 8030) inside the triangle = %d %d %d %d, %s\n", px[0], px[1], px[2], px[3],
                error_name(glGetError()));
    CHECK(px[0] == 255);
  }
  const int too_big = mglMakeCurrent(ctx, nullptr, 16385, 16);
  std::printf("[extreme] 16385 x 16 context: mglMakeCurrent returns %d\n", too_big);
  CHECK(too_big == 0);
  mglMakeCurrent(nullptr, nullptr, 0, 0);
  mglDestroyContext(ctx);

#ifndef MGL_SANITIZED
  // Buffer objects larger than any memory: GL_OUT_OF_MEMORY, the buffer unchanged. Not
  // under ASan, whose operator new aborts where it would throw.
  Fixture f;
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_STATIC_DRAW);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(1) << 46, nullptr, GL_STATIC_DRAW);
  const GLenum e = glGetError();
  GLint size = -1;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  std::printf("[extreme] glBufferData of 2^46 bytes: %s, GL_BUFFER_SIZE %d\n", error_name(e), size);
  CHECK(e == GL_OUT_OF_MEMORY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDeleteBuffers(1, &buffer);

  // Where memory does not allow: the same context in a process limited to 1 GiB of
  // address space gets a clear refusal (mglMakeCurrent 0), never a crash. In a child, as
  // the limit is the process's.
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const rlimit limit{std::size_t(1) << 30, std::size_t(1) << 30};
    setrlimit(RLIMIT_AS, &limit);
    MGLcontext* c = mglCreateContext(nullptr);
    const int r = c ? mglMakeCurrent(c, nullptr, 16384, 16384) : -1;
    int code = r == 0 ? 0 : 1;
    if (c && r == 0) {
      // The context is still usable at a size that fits.
      std::vector<std::uint8_t> small(16 * 16 * 4);
      code = mglMakeCurrent(c, small.data(), 16, 16) ? 0 : 2;
    }
    _exit(code);
  }
  int status = 0;
  waitpid(child, &status, 0);
  std::printf("[extreme] 16384 x 16384 context under a 1 GiB address-space limit: %s\n",
              WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "mglMakeCurrent returns 0, the context stays usable"
              : WIFSIGNALED(status)                          ? "crashed"
                                                             : "did not refuse");
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
#endif
}
