// Tests of miniGL's own context API (<minigl/minigl.h>): configurations, the caller's
// and internal colour buffers, the row-length and y-up layouts, reading colour and
// depth back, PNG output, double buffering and contexts on several threads.
//
// The expected images are patterns whose every pixel the GL specification decides (edges
// on pixel boundaries, no ties), so the bytes can be predicted exactly; the thread tests
// also compare with Mesa rendering the same scenes in the same run.
#include <GL/gl.h>
#include <minigl/minigl.h>

#include "api_log.hpp"

#include <catch2/catch.hpp>
#include <png.h>

#include <algorithm>
#include <array>
#include <barrier>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace {

using Pixel = std::array<std::uint8_t, 4>;
constexpr Pixel kRed{255, 0, 0, 255};
constexpr Pixel kGreen{0, 255, 0, 255};
constexpr Pixel kBlue{0, 0, 255, 128};

struct ContextDeleter {
  void operator()(MGLcontext* c) const { mglDestroyContext(c); }
};
using Context = std::unique_ptr<MGLcontext, ContextDeleter>;

Context make_context(int depth = 24, int stencil = 8, int accum = 0, int double_buffer = 0) {
  MGLconfig cfg{depth, stencil, accum, double_buffer};
  return Context(mglCreateContext(&cfg));
}

// Red everywhere, a green block over the bottom-left quarter of the width and height / 4
// of the rows, and a blue one over the top-right: asymmetric in x and y, so layouts show.
void draw_pattern(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(0, 1, 0, 1);
  glRecti(0, 0, w / 2, h / 4);
  glColor4f(0, 0, 1, 128.0f / 255.0f);
  glRecti(3 * w / 4, 3 * h / 4, w, h);
  glFinish();
}

// The pattern's pixel at GL window coordinates (x, y), y counted from the bottom.
Pixel pattern_at(int x, int y, int w, int h) {
  if (x < w / 2 && y < h / 4) return kGreen;
  if (x >= 3 * w / 4 && y >= 3 * h / 4) return kBlue;
  return kRed;
}

Pixel pixel(const std::uint8_t* p) { return {p[0], p[1], p[2], p[3]}; }

// Counts the pixels of a buffer of `row_length`-pixel rows that differ from the pattern;
// with y_up false, memory row 0 is the top row.
int pattern_mismatches(const std::uint8_t* buf, int w, int h, int row_length, bool y_up) {
  int bad = 0;
  for (int row = 0; row < h; ++row) {
    const int y = y_up ? row : h - 1 - row;
    for (int x = 0; x < w; ++x)
      if (pixel(buf + (static_cast<std::size_t>(row) * row_length + x) * 4) != pattern_at(x, y, w, h)) ++bad;
  }
  return bad;
}

TEST_CASE("context: default configuration", "[context]") {
  MGLconfig cfg{-1, -1, -1, -1};
  mglDefaultConfig(&cfg);
  CHECK(cfg.depth_bits == 24);
  CHECK(cfg.stencil_bits == 8);
  CHECK(cfg.accum_bits == 0);
  CHECK(cfg.double_buffer == 0);
  mglDefaultConfig(nullptr);  // tolerated
  Context c(mglCreateContext(nullptr));
  REQUIRE(c);
  int v = -1;
  CHECK(mglGetContextInfo(c.get(), MGL_DEPTH_BITS, &v) == 1);
  CHECK(v == 24);
  CHECK(mglGetContextInfo(c.get(), MGL_STENCIL_BITS, &v) == 1);
  CHECK(v == 8);
}

TEST_CASE("context: every supported configuration creates and renders", "[context]") {
  int tried = 0;
  for (int depth : {0, 16, 24, 32})
    for (int stencil : {0, 8})
      for (int accum : {0, 16})
        for (int db : {0, 1}) {
          CAPTURE(depth, stencil, accum, db);
          Context c = make_context(depth, stencil, accum, db);
          REQUIRE(c);
          ++tried;
          int v = -1;
          CHECK((mglGetContextInfo(c.get(), MGL_DEPTH_BITS, &v) == 1 && v == depth));
          CHECK((mglGetContextInfo(c.get(), MGL_STENCIL_BITS, &v) == 1 && v == stencil));
          CHECK((mglGetContextInfo(c.get(), MGL_ACCUM_BITS, &v) == 1 && v == accum));
          CHECK((mglGetContextInfo(c.get(), MGL_DOUBLE_BUFFER, &v) == 1 && v == db));
          REQUIRE(mglMakeCurrent(c.get(), nullptr, 16, 12) == 1);
          GLint bits = -1;
          glGetIntegerv(GL_DEPTH_BITS, &bits);
          CHECK(bits == depth);
          glGetIntegerv(GL_STENCIL_BITS, &bits);
          CHECK(bits == stencil);
          glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
          CHECK(bits == accum);
          GLboolean dbl = 7;
          glGetBooleanv(GL_DOUBLEBUFFER, &dbl);
          CHECK(dbl == (db ? GL_TRUE : GL_FALSE));
          draw_pattern(16, 12);
          std::vector<std::uint8_t> rgba(16 * 12 * 4);
          REQUIRE(mglReadColor(c.get(), rgba.data()) == 1);
          CHECK(pattern_mismatches(rgba.data(), 16, 12, 16, true) == 0);
          std::vector<unsigned> depth_values(16 * 12, 7);
          if (depth > 0) {
            glClearDepth(1.0);
            glClear(GL_DEPTH_BUFFER_BIT);
            CHECK(mglReadDepth(c.get(), depth_values.data()) == 1);
            CHECK(depth_values[0] == 0xFFFFFFFFu);
          } else {
            CHECK(mglReadDepth(c.get(), depth_values.data()) == 0);
            float z = -1;
            glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
            CHECK(glGetError() == GL_INVALID_OPERATION);
          }
          CHECK(glGetError() == GL_NO_ERROR);
          mglMakeCurrent(nullptr, nullptr, 0, 0);
        }
  CHECK(tried == 32);
}

TEST_CASE("context: unsupported configurations fail cleanly", "[context]") {
  const MGLconfig bad[] = {{8, 8, 0, 0},  {15, 8, 0, 0}, {25, 8, 0, 0}, {64, 8, 0, 0}, {-1, 8, 0, 0},
                           {24, 1, 0, 0}, {24, 4, 0, 0}, {24, 16, 0, 0}, {24, -8, 0, 0}, {24, 8, 8, 0},
                           {24, 8, 32, 0}, {24, 8, -16, 0}};
  for (const MGLconfig& cfg : bad) {
    CAPTURE(cfg.depth_bits, cfg.stencil_bits, cfg.accum_bits);
    MGLcontext* c = mglCreateContext(&cfg);
    CHECK(c == nullptr);
    mglDestroyContext(c);  // NULL is tolerated
  }
  // A failed creation leaves the current context alone.
  Context ok = make_context();
  REQUIRE(mglMakeCurrent(ok.get(), nullptr, 4, 4) == 1);
  CHECK(mglCreateContext(&bad[0]) == nullptr);
  CHECK(mglGetCurrentContext() == ok.get());
  mglMakeCurrent(nullptr, nullptr, 0, 0);
}

TEST_CASE("context: drawable sizes", "[context]") {
  Context c = make_context();
  REQUIRE(c);
  for (auto [w, h] : std::initializer_list<std::pair<int, int>>{{0, 4}, {4, 0}, {-1, 4}, {4, -3}, {16385, 4}, {4, 16385}}) {
    CAPTURE(w, h);
    CHECK(mglMakeCurrent(c.get(), nullptr, w, h) == 0);
    CHECK(mglGetCurrentContext() == nullptr);
  }
  REQUIRE(mglMakeCurrent(c.get(), nullptr, 1, 1) == 1);
  int v = 0;
  CHECK((mglGetContextInfo(c.get(), MGL_WIDTH, &v) == 1 && v == 1));
  // A failing MakeCurrent leaves the context current with its old drawable.
  CHECK(mglMakeCurrent(c.get(), nullptr, 0, 0) == 0);
  CHECK(mglGetCurrentContext() == c.get());
  CHECK((mglGetContextInfo(c.get(), MGL_WIDTH, &v) == 1 && v == 1));
  CHECK(mglGetContextInfo(c.get(), 0x9999, &v) == 0);
  CHECK(mglGetContextInfo(c.get(), MGL_WIDTH, nullptr) == 0);
  CHECK(mglGetContextInfo(nullptr, MGL_WIDTH, &v) == 0);
  // The largest size works.
  REQUIRE(mglMakeCurrent(c.get(), nullptr, 16384, 1) == 1);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  std::uint8_t px[4] = {};
  glReadPixels(16383, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  CHECK(pixel(px) == kGreen);
  mglMakeCurrent(nullptr, nullptr, 0, 0);
}

TEST_CASE("context: the caller's buffer and the internal one", "[context]") {
  const int w = 20, h = 12;
  SECTION("caller's buffer, rendered into directly") {
    Context c = make_context();
    std::vector<std::uint8_t> buf(w * h * 4, 0xEE);
    REQUIRE(mglMakeCurrent(c.get(), buf.data(), w, h) == 1);
    draw_pattern(w, h);
    CHECK(pattern_mismatches(buf.data(), w, h, w, true) == 0);
    std::vector<std::uint8_t> read(w * h * 4);
    REQUIRE(mglReadColor(c.get(), read.data()) == 1);
    CHECK(read == buf);
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }
  SECTION("internal buffer") {
    Context c = make_context();
    REQUIRE(mglMakeCurrent(c.get(), nullptr, w, h) == 1);
    draw_pattern(w, h);
    std::vector<std::uint8_t> read(w * h * 4);
    REQUIRE(mglReadColor(c.get(), read.data()) == 1);
    CHECK(pattern_mismatches(read.data(), w, h, w, true) == 0);
    std::vector<std::uint8_t> via_gl(w * h * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, via_gl.data());
    CHECK(via_gl == read);
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }
  SECTION("switching from the internal buffer to the caller's keeps state") {
    Context c = make_context();
    REQUIRE(mglMakeCurrent(c.get(), nullptr, w, h) == 1);
    glClearColor(0, 0, 1, 1);
    std::vector<std::uint8_t> buf(w * h * 4, 0xEE);
    REQUIRE(mglMakeCurrent(c.get(), buf.data(), w, h) == 1);
    GLfloat cc[4] = {};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    CHECK(cc[2] == 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(pixel(buf.data()) == Pixel{0, 0, 255, 255});
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }
  SECTION("reading a context that has no drawable fails") {
    Context c = make_context();
    std::vector<std::uint8_t> read(16);
    std::vector<unsigned> depth(4);
    CHECK(mglReadColor(c.get(), read.data()) == 0);
    CHECK(mglReadDepth(c.get(), depth.data()) == 0);
    CHECK(mglReadColor(nullptr, read.data()) == 0);
    CHECK(mglWritePNG(c.get(), "never-written.png") == 0);
  }
}

TEST_CASE("context: MGL_ROW_LENGTH and MGL_Y_UP layouts", "[context]") {
  const int w = 13, h = 9;
  for (int pad : {0, 5})
    for (int y_up : {1, 0}) {
      CAPTURE(pad, y_up);
      const int row_length = w + pad;
      Context c = make_context();
      REQUIRE(c);
      std::vector<std::uint8_t> buf(static_cast<std::size_t>(row_length) * h * 4, 0xEE);
      if (pad) REQUIRE(mglContextPixelStore(c.get(), MGL_ROW_LENGTH, row_length) == 1);
      REQUIRE(mglContextPixelStore(c.get(), MGL_Y_UP, y_up) == 1);
      REQUIRE(mglMakeCurrent(c.get(), buf.data(), w, h) == 1);
      int v = -1;
      CHECK((mglGetContextInfo(c.get(), MGL_ROW_LENGTH, &v) == 1 && v == (pad ? row_length : 0)));
      CHECK((mglGetContextInfo(c.get(), MGL_Y_UP, &v) == 1 && v == y_up));
      draw_pattern(w, h);
      CHECK(pattern_mismatches(buf.data(), w, h, row_length, y_up != 0) == 0);
      // The padding between rows is never written.
      int padding_written = 0;
      for (int row = 0; row < h; ++row)
        for (int x = w; x < row_length; ++x)
          for (int k = 0; k < 4; ++k)
            if (buf[(static_cast<std::size_t>(row) * row_length + x) * 4 + k] != 0xEE) ++padding_written;
      CHECK(padding_written == 0);
      // mglReadColor and glReadPixels give bottom-up, unpadded rows whatever the layout.
      std::vector<std::uint8_t> read(w * h * 4), via_gl(w * h * 4);
      REQUIRE(mglReadColor(c.get(), read.data()) == 1);
      CHECK(pattern_mismatches(read.data(), w, h, w, true) == 0);
      glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, via_gl.data());
      CHECK(via_gl == read);
      mglMakeCurrent(nullptr, nullptr, 0, 0);
    }
}

TEST_CASE("context: pixel store changed while current", "[context]") {
  const int w = 8, h = 6;
  Context c = make_context();
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(w + 3) * h * 4, 0xEE);
  REQUIRE(mglMakeCurrent(c.get(), buf.data(), w, h) == 1);
  REQUIRE(mglContextPixelStore(c.get(), MGL_Y_UP, 0) == 1);
  REQUIRE(mglContextPixelStore(c.get(), MGL_ROW_LENGTH, w + 3) == 1);
  draw_pattern(w, h);
  CHECK(pattern_mismatches(buf.data(), w, h, w + 3, false) == 0);
  CHECK(mglContextPixelStore(c.get(), MGL_ROW_LENGTH, -1) == 0);
  CHECK(mglContextPixelStore(c.get(), 0x9999, 1) == 0);
  CHECK(mglContextPixelStore(nullptr, MGL_Y_UP, 1) == 0);
  int v = 0;
  CHECK((mglGetContextInfo(c.get(), MGL_ROW_LENGTH, &v) == 1 && v == w + 3));
  mglMakeCurrent(nullptr, nullptr, 0, 0);
}

TEST_CASE("context: mglReadDepth", "[context]") {
  const int w = 8, h = 4;
  for (int depth : {16, 24, 32}) {
    CAPTURE(depth);
    Context c = make_context(depth, 0);
    REQUIRE(mglMakeCurrent(c.get(), nullptr, w, h) == 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    // Window depth 0 (the near plane, z = +1 in eye space under glOrtho) on the left half.
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 1);
    glVertex3f(4, 0, 1);
    glVertex3f(4, 4, 1);
    glVertex3f(0, 4, 1);
    glEnd();
    std::vector<unsigned> z(w * h, 7);
    REQUIRE(mglReadDepth(c.get(), z.data()) == 1);
    int bad = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (z[y * w + x] != (x < 4 ? 0u : 0xFFFFFFFFu)) ++bad;
    CHECK(bad == 0);
    // The same values through glReadPixels.
    std::vector<GLuint> via_gl(w * h, 7);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, via_gl.data());
    CHECK(std::vector<unsigned>(via_gl.begin(), via_gl.end()) == z);
    CHECK(glGetError() == GL_NO_ERROR);
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }
}

// Reads a PNG with libpng's simplified API as RGBA8, top row first.
bool read_png(const std::string& path, int& w, int& h, std::vector<std::uint8_t>& rgba) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
  image.format = PNG_FORMAT_RGBA;
  rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr)) {
    png_image_free(&image);
    return false;
  }
  w = static_cast<int>(image.width);
  h = static_cast<int>(image.height);
  return true;
}

TEST_CASE("context: mglWritePNG", "[context]") {
  const int w = 17, h = 11;
  const auto dir = std::filesystem::temp_directory_path();
  for (int y_up : {1, 0}) {
    CAPTURE(y_up);
    Context c = make_context();
    std::vector<std::uint8_t> buf(w * h * 4);
    REQUIRE(mglContextPixelStore(c.get(), MGL_Y_UP, y_up) == 1);
    REQUIRE(mglMakeCurrent(c.get(), buf.data(), w, h) == 1);
    draw_pattern(w, h);
    const std::string path =
        (dir / ("minigl-api-test-" + std::to_string(::getpid()) + "-" + std::to_string(y_up) + ".png")).string();
    REQUIRE(mglWritePNG(c.get(), path.c_str()) == 1);
    int pw = 0, ph = 0;
    std::vector<std::uint8_t> png;
    const bool read = read_png(path, pw, ph, png);
    std::filesystem::remove(path);
    REQUIRE(read);
    CHECK(pw == w);
    CHECK(ph == h);
    // Top row first, as images are viewed: the green block is at the bottom of the picture.
    CHECK(pattern_mismatches(png.data(), w, h, w, false) == 0);
    CHECK(mglWritePNG(c.get(), (dir / "no-such-dir-minigl" / "x.png").string().c_str()) == 0);
    CHECK(mglWritePNG(nullptr, path.c_str()) == 0);
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }
}

TEST_CASE("context: mglSwapBuffers", "[context]") {
  const int w = 10, h = 8;
  for (int y_up : {1, 0}) {
    CAPTURE(y_up);
    Context c = make_context(24, 8, 0, 1);
    REQUIRE(c);
    const int row_length = w + 2;
    std::vector<std::uint8_t> front(static_cast<std::size_t>(row_length) * h * 4, 0xEE);
    REQUIRE(mglContextPixelStore(c.get(), MGL_ROW_LENGTH, row_length) == 1);
    REQUIRE(mglContextPixelStore(c.get(), MGL_Y_UP, y_up) == 1);
    REQUIRE(mglMakeCurrent(c.get(), front.data(), w, h) == 1);
    draw_pattern(w, h);
    // Rendering went to the back buffer: the bound (front) buffer is untouched.
    CHECK(std::all_of(front.begin(), front.end(), [](std::uint8_t b) { return b == 0xEE; }));
    std::vector<std::uint8_t> back(w * h * 4);
    REQUIRE(mglReadColor(c.get(), back.data()) == 1);
    CHECK(pattern_mismatches(back.data(), w, h, w, true) == 0);
    mglSwapBuffers(c.get());
    CHECK(pattern_mismatches(front.data(), w, h, row_length, y_up != 0) == 0);
    int padding_written = 0;
    for (int row = 0; row < h; ++row)
      for (int x = w * 4; x < row_length * 4; ++x)
        if (front[static_cast<std::size_t>(row) * row_length * 4 + x] != 0xEE) ++padding_written;
    CHECK(padding_written == 0);
    // The next frame again leaves the front alone until the swap.
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(pattern_mismatches(front.data(), w, h, row_length, y_up != 0) == 0);
    mglSwapBuffers(c.get());
    CHECK(pixel(front.data()) == Pixel{0, 0, 0, 0});
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }
  SECTION("single-buffered: a no-op") {
    Context c = make_context();
    std::vector<std::uint8_t> buf(w * h * 4, 0xEE);
    REQUIRE(mglMakeCurrent(c.get(), buf.data(), w, h) == 1);
    draw_pattern(w, h);
    const auto before = buf;
    mglSwapBuffers(c.get());
    CHECK(buf == before);
    mglSwapBuffers(nullptr);
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }
}

// mglFrontBufferFunc: a double-buffered context calls it at glFlush and glFinish while
// the front is a draw buffer, or once after it stopped being one, with the front's
// pixels complete in the bound buffer; never for drawing into the back alone.
TEST_CASE("context: mglFrontBufferFunc at glFlush and glFinish of front-buffer drawing", "[context][buffers]") {
  const int w = 12, h = 9;
  struct Seen {
    int calls = 0;
    std::vector<std::uint8_t>* front = nullptr;
    std::vector<std::uint8_t> at_call;
  } seen;
  const auto record = [](MGLcontext*, void* data) {
    auto* s = static_cast<Seen*>(data);
    ++s->calls;
    s->at_call = *s->front;
  };
  Context c = make_context(24, 8, 0, 1);
  REQUIRE(c);
  std::vector<std::uint8_t> front(static_cast<std::size_t>(w) * h * 4, 0xEE);
  seen.front = &front;
  REQUIRE(mglMakeCurrent(c.get(), front.data(), w, h) == 1);
  mglFrontBufferFunc(c.get(), record, &seen);
  draw_pattern(w, h);  // into the back, ending in glFinish
  glFlush();
  CHECK(seen.calls == 0);
  glDrawBuffer(GL_FRONT);
  draw_pattern(w, h);
  CHECK(seen.calls == 1);
  CHECK(pattern_mismatches(seen.at_call.data(), w, h, w, true) == 0);
  glDrawBuffer(GL_BACK);  // drawn since the last call: one more
  glFlush();
  glFlush();
  CHECK(seen.calls == 2);
  glDrawBuffer(GL_FRONT_AND_BACK);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
  CHECK(seen.calls == 3);
  CHECK(pixel(seen.at_call.data()) == Pixel{0, 0, 255, 255});
  mglFrontBufferFunc(c.get(), nullptr, nullptr);
  glFinish();
  CHECK(seen.calls == 3);
  mglMakeCurrent(nullptr, nullptr, 0, 0);
  // A single-buffered context has no separate front: no calls.
  Context single = make_context();
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(w) * h * 4, 0);
  REQUIRE(mglMakeCurrent(single.get(), buf.data(), w, h) == 1);
  mglFrontBufferFunc(single.get(), record, &seen);
  glDrawBuffer(GL_FRONT);
  draw_pattern(w, h);
  CHECK(seen.calls == 3);
  mglFrontBufferFunc(nullptr, record, &seen);
  mglMakeCurrent(nullptr, nullptr, 0, 0);
}

// § 4.2.1, § 4.3.2 for a double-buffered context: the back buffer is the default, and
// the names Mesa's buffers.c accepts for a double-buffered, non-stereo visual.
TEST_CASE("context: glDrawBuffer and glReadBuffer of single- and double-buffered contexts", "[context][buffers]") {
  for (int double_buffer : {0, 1}) {
    CAPTURE(double_buffer);
    Context c = make_context(24, 8, 0, double_buffer);
    REQUIRE(c);
    REQUIRE(mglMakeCurrent(c.get(), nullptr, 4, 4) == 1);
    GLint v = 0;
    glGetIntegerv(GL_DRAW_BUFFER, &v);
    CHECK(v == (double_buffer ? GL_BACK : GL_FRONT));
    glGetIntegerv(GL_READ_BUFFER, &v);
    CHECK(v == (double_buffer ? GL_BACK : GL_FRONT));
    GLboolean db = GL_FALSE;
    glGetBooleanv(GL_DOUBLEBUFFER, &db);
    CHECK(db == (double_buffer ? GL_TRUE : GL_FALSE));
    for (GLenum ok : {GL_FRONT, GL_BACK, GL_LEFT, GL_FRONT_LEFT, GL_BACK_LEFT, GL_FRONT_AND_BACK, GL_NONE}) {
      CAPTURE(ok);
      glDrawBuffer(ok);
      glReadBuffer(ok);
      CHECK(glGetError() == GL_NO_ERROR);
      glGetIntegerv(GL_DRAW_BUFFER, &v);
      CHECK(v == static_cast<GLint>(ok));
    }
    for (GLenum bad : {GL_RIGHT, GL_FRONT_RIGHT, GL_BACK_RIGHT, GL_AUX0, GL_AUX3}) {
      CAPTURE(bad);
      glDrawBuffer(bad);
      CHECK(glGetError() == GL_INVALID_OPERATION);
      glReadBuffer(bad);
      CHECK(glGetError() == GL_INVALID_OPERATION);
    }
    glDrawBuffer(GL_RGBA);
    CHECK(glGetError() == GL_INVALID_ENUM);
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }
}

// The front of a double-buffered context (§ 4.2.1, § 4.3.2): OSMesa's contexts are
// single-buffered, so these check the specification's behaviour directly.
namespace {

// Every pixel of a w x h colour buffer of `row_length`-pixel rows equal to `p`.
bool all_pixels(const std::uint8_t* buf, int w, int h, int row_length, Pixel p) {
  for (int row = 0; row < h; ++row)
    for (int x = 0; x < w; ++x)
      if (pixel(buf + (static_cast<std::size_t>(row) * row_length + x) * 4) != p) return false;
  return true;
}

Pixel read_pixel(int x, int y) {
  Pixel p{};
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
  return p;
}

void clear_to(Pixel p) {
  glClearColor(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace

TEST_CASE("context: drawing into and reading the front of a double-buffered context", "[context][buffers]") {
  const int w = 8, h = 6;
  const Pixel kWhite{255, 255, 255, 255}, kBlack{0, 0, 0, 0};
  for (int y_up : {1, 0}) {
    CAPTURE(y_up);
    Context c = make_context(24, 8, 16, 1);
    REQUIRE(c);
    const int row_length = w + 2;
    std::vector<std::uint8_t> front(static_cast<std::size_t>(row_length) * h * 4, 0xEE);
    REQUIRE(mglContextPixelStore(c.get(), MGL_ROW_LENGTH, row_length) == 1);
    REQUIRE(mglContextPixelStore(c.get(), MGL_Y_UP, y_up) == 1);
    REQUIRE(mglMakeCurrent(c.get(), front.data(), w, h) == 1);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, w, 0, h, -1, 1);
    const auto front_at = [&](int x, int y) {
      const int row = y_up ? y : h - 1 - y;
      return pixel(front.data() + (static_cast<std::size_t>(row) * row_length + x) * 4);
    };
    const auto padding_intact = [&] {
      for (int row = 0; row < h; ++row)
        for (int x = w * 4; x < row_length * 4; ++x)
          if (front[static_cast<std::size_t>(row) * row_length * 4 + x] != 0xEE) return false;
      return true;
    };
    clear_to(kRed);  // the back (GL_BACK is the default)
    // Drawn before glDrawBuffer changes, binned: it must land in the back.
    glColor4f(0, 1, 0, 1);
    glRecti(0, 0, 2, 2);
    glDrawBuffer(GL_FRONT);
    clear_to(kBlue);
    glColor4f(1, 1, 1, 1);
    glRecti(4, 3, 6, 5);
    glFinish();
    // The front is the bound buffer, drawn into at once; its padding stays.
    CHECK(front_at(0, 0) == kBlue);
    CHECK(front_at(4, 3) == kWhite);
    CHECK(front_at(6, 5) == kBlue);
    CHECK(padding_intact());
    // glReadBuffer picks which one glReadPixels and mglReadColor read.
    CHECK(read_pixel(0, 0) == kGreen);  // GL_BACK, the default
    CHECK(read_pixel(4, 3) == kRed);
    glReadBuffer(GL_FRONT);
    CHECK(read_pixel(0, 0) == kBlue);
    CHECK(read_pixel(4, 3) == kWhite);
    std::vector<std::uint8_t> rgba(w * h * 4);
    REQUIRE(mglReadColor(c.get(), rgba.data()) == 1);
    CHECK(pixel(rgba.data() + (3 * w + 4) * 4) == kWhite);
    glReadBuffer(GL_BACK);
    REQUIRE(mglReadColor(c.get(), rgba.data()) == 1);
    CHECK(pixel(rgba.data() + (3 * w + 4) * 4) == kRed);
    // glCopyPixels from the front into the back, glCopyTexSubImage2D and glAccum(GL_LOAD)
    // reading the front.
    glReadBuffer(GL_FRONT);
    glDrawBuffer(GL_BACK);
    glWindowPos2i(0, 3);
    glCopyPixels(4, 3, 2, 2, GL_COLOR);
    CHECK(glGetError() == GL_NO_ERROR);
    glReadBuffer(GL_BACK);
    CHECK(read_pixel(0, 3) == kWhite);
    CHECK(read_pixel(1, 4) == kWhite);
    CHECK(read_pixel(2, 3) == kRed);
    glReadBuffer(GL_FRONT);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 3, 3, 2, 2);  // blue, white / blue, white
    std::array<std::uint8_t, 16> texels{};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    CHECK(pixel(texels.data()) == kBlue);
    CHECK(pixel(texels.data() + 4) == kWhite);
    glDeleteTextures(1, &tex);
    glAccum(GL_LOAD, 1.0f);
    glReadBuffer(GL_BACK);
    glAccum(GL_RETURN, 1.0f);  // into the back: the front's pixels
    CHECK(read_pixel(4, 3) == kWhite);
    CHECK(read_pixel(0, 0) == kBlue);
    CHECK(glGetError() == GL_NO_ERROR);
    // GL_FRONT_AND_BACK clears both; glPopAttrib restores where drawing goes.
    glDrawBuffer(GL_FRONT_AND_BACK);
    clear_to(kBlack);
    glFinish();
    CHECK(all_pixels(front.data(), w, h, row_length, kBlack));
    CHECK(padding_intact());
    CHECK(read_pixel(2, 2) == kBlack);
    // glAccum(GL_RETURN) writes each buffer drawn into (Mesa's accum.c loops over them).
    glClearAccum(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    CHECK(all_pixels(front.data(), w, h, row_length, kGreen));
    CHECK(read_pixel(2, 2) == kGreen);
    CHECK(padding_intact());
    clear_to(kBlack);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_FRONT);
    glPopAttrib();
    GLint v = 0;
    glGetIntegerv(GL_DRAW_BUFFER, &v);
    CHECK(v == GL_FRONT_AND_BACK);
    glDrawBuffer(GL_FRONT);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_BACK);
    glPopAttrib();
    clear_to(kGreen);  // the front again
    glFinish();
    CHECK(all_pixels(front.data(), w, h, row_length, kGreen));
    CHECK(read_pixel(2, 2) == kBlack);  // GL_BACK
    // The swap copies the back to the front and leaves the back as it was.
    glDrawBuffer(GL_BACK);
    glColor4f(1, 1, 1, 1);
    glRecti(1, 1, 3, 2);
    mglSwapBuffers(c.get());
    CHECK(front_at(1, 1) == kWhite);
    CHECK(front_at(0, 0) == kBlack);
    CHECK(padding_intact());
    CHECK(read_pixel(1, 1) == kWhite);
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }
  SECTION("a front of the context's own") {
    Context c = make_context(24, 8, 0, 1);
    REQUIRE(c);
    REQUIRE(mglMakeCurrent(c.get(), nullptr, w, h) == 1);
    clear_to(kRed);
    glDrawBuffer(GL_FRONT);
    clear_to(kBlue);
    glReadBuffer(GL_FRONT);
    CHECK(read_pixel(3, 3) == kBlue);
    // Kept when the context is bound again at the same size.
    mglMakeCurrent(nullptr, nullptr, 0, 0);
    REQUIRE(mglMakeCurrent(c.get(), nullptr, w, h) == 1);
    CHECK(read_pixel(3, 3) == kBlue);
    mglSwapBuffers(c.get());
    CHECK(read_pixel(3, 3) == kRed);
    glReadBuffer(GL_BACK);
    CHECK(read_pixel(3, 3) == kRed);
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }
}

TEST_CASE("context: current context per thread", "[context][threads]") {
  Context a = make_context(), b = make_context();
  REQUIRE(mglMakeCurrent(a.get(), nullptr, 4, 4) == 1);
  MGLcontext* seen_in_thread_before = reinterpret_cast<MGLcontext*>(1);
  MGLcontext* seen_in_thread_after = nullptr;
  int thread_made_current = 0;
  std::thread t([&] {
    seen_in_thread_before = mglGetCurrentContext();
    thread_made_current = mglMakeCurrent(b.get(), nullptr, 4, 4);
    seen_in_thread_after = mglGetCurrentContext();
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  });
  t.join();
  CHECK(seen_in_thread_before == nullptr);
  CHECK(thread_made_current == 1);
  CHECK(seen_in_thread_after == b.get());
  CHECK(mglGetCurrentContext() == a.get());
  mglMakeCurrent(nullptr, nullptr, 0, 0);
  CHECK(mglGetCurrentContext() == nullptr);
}

TEST_CASE("context: destroying the current context leaves none current", "[context]") {
  MGLconfig cfg;
  mglDefaultConfig(&cfg);
  MGLcontext* c = mglCreateContext(&cfg);
  REQUIRE(c);
  REQUIRE(mglMakeCurrent(c, nullptr, 8, 8) == 1);
  glClearColor(1, 0, 0, 1);
  mglDestroyContext(c);
  CHECK(mglGetCurrentContext() == nullptr);
  // GL calls without a context do nothing and do not crash.
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glEnd();
  GLint v[4] = {-7, -7, -7, -7};
  glGetIntegerv(GL_VIEWPORT, v);
  CHECK(v[0] == -7);
  CHECK(glGetError() == GL_NO_ERROR);
  CHECK(glGetString(GL_VERSION) == nullptr);
  CHECK(glIsEnabled(GL_DITHER) == GL_FALSE);
  // Destroying a context that is not current leaves the current one alone.
  Context keep = make_context();
  MGLcontext* other = mglCreateContext(&cfg);
  REQUIRE(mglMakeCurrent(keep.get(), nullptr, 2, 2) == 1);
  mglDestroyContext(other);
  CHECK(mglGetCurrentContext() == keep.get());
  mglMakeCurrent(nullptr, nullptr, 0, 0);
}

// Several contexts current at once on different threads, each drawing a differential
// scene and the pattern at its own size; every result must equal the same scene drawn
// on the main thread alone (the two-library test compares those scenes with Mesa).
// Catch2 assertions are not thread-safe, so the threads only record and the main
// thread checks.
TEST_CASE("context: contexts rendering on several threads at once", "[context][threads]") {
  constexpr int kThreads = 4;
  struct Job {
    int w, h, scene;
    std::vector<std::uint8_t> scene_pixels, pattern_pixels;
    bool current_ok = false, still_current = false;
  };
  std::vector<Job> jobs;
  for (int i = 0; i < kThreads; ++i) jobs.push_back({24 + 8 * i, 20 + 4 * i, i % mgl::apitest::minigl::scene_count(), {}, {}});

  // References on the main thread.
  std::vector<std::vector<std::uint8_t>> ref(kThreads);
  for (int i = 0; i < kThreads; ++i) {
    Context c = make_context();
    ref[i].resize(static_cast<std::size_t>(jobs[i].w) * jobs[i].h * 4);
    REQUIRE(mglMakeCurrent(c.get(), ref[i].data(), jobs[i].w, jobs[i].h) == 1);
    mgl::apitest::minigl::draw_scene(jobs[i].scene, jobs[i].w, jobs[i].h);
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  }

  std::barrier sync(kThreads);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i)
    threads.emplace_back([&, i] {
      Job& j = jobs[i];
      Context c = make_context();
      j.scene_pixels.assign(static_cast<std::size_t>(j.w) * j.h * 4, 0);
      j.current_ok = c && mglMakeCurrent(c.get(), j.scene_pixels.data(), j.w, j.h) == 1;
      sync.arrive_and_wait();  // all contexts current at once
      for (int repeat = 0; repeat < 3 && j.current_ok; ++repeat) {
        mgl::apitest::minigl::draw_scene(j.scene, j.w, j.h);
        sync.arrive_and_wait();
      }
      if (!j.current_ok) {
        for (int repeat = 0; repeat < 3; ++repeat) sync.arrive_and_wait();
        return;
      }
      j.still_current = mglGetCurrentContext() == c.get();
      j.pattern_pixels.resize(j.scene_pixels.size());
      j.still_current = j.still_current && mglMakeCurrent(c.get(), j.pattern_pixels.data(), j.w, j.h) == 1;
      draw_pattern(j.w, j.h);
      mglMakeCurrent(nullptr, nullptr, 0, 0);
    });
  for (auto& t : threads) t.join();

  for (int i = 0; i < kThreads; ++i) {
    CAPTURE(i, jobs[i].w, jobs[i].h, jobs[i].scene);
    CHECK(jobs[i].current_ok);
    CHECK(jobs[i].still_current);
    CHECK(jobs[i].scene_pixels == ref[i]);
    CHECK(pattern_mismatches(jobs[i].pattern_pixels.data(), jobs[i].w, jobs[i].h, jobs[i].w, true) == 0);
  }
  CHECK(mglGetCurrentContext() == nullptr);
}

}  // namespace
