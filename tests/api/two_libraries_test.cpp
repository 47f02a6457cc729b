// One process, two GL implementations: miniGL (static) and Mesa's libOSMesa linked into
// the same binary, the same scenes drawn through both, their images compared pixel for
// pixel. Each library keeps its own current context, so both may be current at once on
// one thread and their calls interleave freely.
//
// This file sees no GL header: it drives each side through api_log.hpp.
#include "api_log.hpp"

#include <minigl/minigl.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <vector>

// The pieces of the two-buffer scene (diff_buffers.cpp), on each side.
#define MGL_BUFFERS_SCENE(side)                                                                     \
  namespace mgl::apitest::side {                                                                   \
  void buffers_prepare(int k, int width, int height);                                              \
  void buffers_select(unsigned draw, unsigned read);                                               \
  unsigned buffers_scene(int width, int height);                                                   \
  void buffers_read(int width, int height, std::uint8_t* rgba, std::uint32_t* depth, std::uint8_t* stencil); \
  int buffers_fbo_open(int width, int height);                                                     \
  void buffers_copy_select(int draw, int read, bool fbo);                                          \
  void buffers_copy_scene(int width, int height, bool fbo, int copies);                                    \
  }
MGL_BUFFERS_SCENE(minigl)
MGL_BUFFERS_SCENE(mesa)
#undef MGL_BUFFERS_SCENE

namespace {

namespace minigl = mgl::apitest::minigl;
namespace mesa = mgl::apitest::mesa;

// Pixels that differ from the first one: a scene that drew nothing has none.
std::size_t drawn_pixels(const std::vector<std::uint8_t>& rgba) {
  std::size_t n = 0;
  for (std::size_t i = 4; i < rgba.size(); i += 4)
    if (rgba[i] != rgba[0] || rgba[i + 1] != rgba[1] || rgba[i + 2] != rgba[2] || rgba[i + 3] != rgba[3]) ++n;
  return n;
}

std::size_t differing_pixels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
    if (a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2] || a[i + 3] != b[i + 3]) ++n;
  return n;
}

TEST_CASE("two libraries: the same scenes through miniGL and Mesa", "[two-libraries]") {
  REQUIRE(minigl::scene_count() == mesa::scene_count());
  for (int k = 0; k < minigl::scene_count(); ++k)
    for (auto [w, h] : {std::pair{64, 48}, std::pair{37, 53}}) {
      CAPTURE(k, w, h);
      std::vector<std::uint8_t> a(static_cast<std::size_t>(w) * h * 4, 0), b = a;
      void* ca = minigl::open_context(w, h, a.data());
      REQUIRE(ca);
      minigl::draw_scene(k, w, h);
      CHECK(minigl::gl_error() == 0);
      minigl::close_context(ca);
      void* cb = mesa::open_context(w, h, b.data());
      REQUIRE(cb);
      mesa::draw_scene(k, w, h);
      CHECK(mesa::gl_error() == 0);
      mesa::close_context(cb);
      const std::size_t drawn_a = drawn_pixels(a), drawn_b = drawn_pixels(b), diff = differing_pixels(a, b);
      std::printf("[two libraries] scene %d at %dx%d: %zu pixels drawn by miniGL, %zu by Mesa, %zu differ\n", k, w, h,
                  drawn_a, drawn_b, diff);
      CHECK(drawn_a > static_cast<std::size_t>(w * h / 10));
      CHECK(drawn_b > static_cast<std::size_t>(w * h / 10));
      CHECK(diff == 0);
    }
}

TEST_CASE("two libraries: both current at once, calls interleaved", "[two-libraries]") {
  const int w = 40, h = 30;
  std::vector<std::uint8_t> a(w * h * 4, 0), b = a;
  void* ca = minigl::open_context(w, h, a.data());
  void* cb = mesa::open_context(w, h, b.data());
  REQUIRE(ca);
  REQUIRE(cb);
  // Frame by frame, alternating the libraries; neither disturbs the other's context.
  for (int frame = 0; frame < 2 * minigl::scene_count(); ++frame) {
    const int k = frame % minigl::scene_count();
    CAPTURE(frame, k);
    mesa::draw_scene(k, w, h);
    minigl::draw_scene(k, w, h);
    CHECK(minigl::gl_error() == 0);
    CHECK(mesa::gl_error() == 0);
    CHECK(drawn_pixels(a) > 0);
    CHECK(differing_pixels(a, b) == 0);
  }
  // Rebinding one library's context leaves the other's alone.
  std::vector<std::uint8_t> a2(w * h * 4, 0);
  minigl::make_current(ca, w, h, a2.data());
  mesa::draw_scene(0, w, h);
  minigl::draw_scene(0, w, h);
  CHECK(differing_pixels(a2, b) == 0);
  minigl::close_context(ca);
  mesa::close_context(cb);
}

}  // namespace

// § 4.2.1: with GL_FRONT_AND_BACK (or GL_LEFT) a double-buffered context writes every
// fragment into both colour buffers, blended and logic-op'ed with each one's own pixels,
// and tests and updates depth and stencil once (llvmpipe's fragment shader runs once and
// blends into each colour buffer). OSMesa's contexts are single-buffered, so Mesa draws
// the scene twice, on the front's background and on the back's; miniGL draws it once
// into a double-buffered context, and each of its buffers must equal Mesa's drawing on
// that background byte for byte, depth, stencil and the occlusion query's count too.
// Not compared (Mesa has no such context here): glReadPixels of GL_FRONT_AND_BACK
// itself (the front, by Mesa's read_buffer_enum_to_index; context_api_test checks it).
TEST_CASE("two libraries: GL_FRONT_AND_BACK and GL_LEFT draw into both buffers as Mesa draws into each",
          "[two-libraries][buffers]") {
  constexpr unsigned kFront = 0x0404, kBack = 0x0405, kLeft = 0x0406, kFrontAndBack = 0x0408;
  const int w = 72, h = 66;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  struct Buffers {
    std::vector<std::uint8_t> rgba, stencil;
    std::vector<std::uint32_t> depth;
    unsigned samples = 0;
  };
  const auto sized = [n] {
    Buffers b;
    b.rgba.assign(n * 4, 0);
    b.stencil.assign(n, 0);
    b.depth.assign(n, 0);
    return b;
  };
  Buffers mesa_buffers[2];
  for (int k = 0; k < 2; ++k) {
    Buffers& b = mesa_buffers[k] = sized();
    std::vector<std::uint8_t> bound(n * 4, 0);
    void* c = mesa::open_context(w, h, bound.data());
    REQUIRE(c);
    mesa::buffers_prepare(k, w, h);
    b.samples = mesa::buffers_scene(w, h);
    CHECK(mesa::gl_error() == 0);
    mesa::buffers_read(w, h, b.rgba.data(), b.depth.data(), b.stencil.data());
    mesa::close_context(c);
  }
  // The backgrounds differ, and so do the blended results; depth and stencil do not.
  REQUIRE(differing_pixels(mesa_buffers[0].rgba, mesa_buffers[1].rgba) > n / 2);
  REQUIRE(mesa_buffers[0].depth == mesa_buffers[1].depth);
  REQUIRE(mesa_buffers[0].stencil == mesa_buffers[1].stencil);
  REQUIRE(mesa_buffers[0].samples == mesa_buffers[1].samples);
  REQUIRE(mesa_buffers[0].samples > 0);
  for (const unsigned draw : {kFrontAndBack, kLeft})
    for (const int threads : {1, 2}) {
      CAPTURE(draw, threads);
      MGLconfig cfg{24, 8, 0, 1};
      MGLcontext* c = mglCreateContext(&cfg);
      REQUIRE(c);
      REQUIRE(mglSetThreads(c, threads) == 1);
      REQUIRE(mglMakeCurrent(c, nullptr, w, h) == 1);
      minigl::buffers_select(kFront, kFront);
      minigl::buffers_prepare(0, w, h);
      minigl::buffers_select(kBack, kBack);
      minigl::buffers_prepare(1, w, h);
      minigl::buffers_select(draw, kBack);
      const unsigned samples = minigl::buffers_scene(w, h);
      CHECK(minigl::gl_error() == 0);
      CHECK(samples == mesa_buffers[0].samples);
      for (int k = 0; k < 2; ++k) {
        CAPTURE(k);
        Buffers b = sized();
        minigl::buffers_select(draw, k ? kBack : kFront);
        minigl::buffers_read(w, h, b.rgba.data(), b.depth.data(), b.stencil.data());
        CHECK(minigl::gl_error() == 0);
        const std::size_t diff = differing_pixels(b.rgba, mesa_buffers[k].rgba);
        std::printf("[two libraries] GL_FRONT_AND_BACK (0x%X, %d threads), %s: %zu of %zu pixels differ from Mesa\n",
                    draw, threads, k ? "back" : "front", diff, n);
        CHECK(diff == 0);
        CHECK(b.depth == mesa_buffers[k].depth);
        CHECK(b.stencil == mesa_buffers[k].stencil);
      }
      mglMakeCurrent(nullptr, nullptr, 0, 0);
      mglDestroyContext(c);
    }
}

// A glCopyPixels whose source is the other colour buffer (§ 4.3.3: it reads the read
// buffer and writes the draw buffers): front to back, back to front zoomed, transferred
// and blended, the front into both, the back onto itself, compared after each. Mesa's
// OSMesa contexts are single-buffered, so its two buffers are a framebuffer object's two
// colour attachments (diff_buffers.cpp); miniGL's are a double-buffered context's front
// and back. Both buffers, depth and stencil must be equal byte for byte.
TEST_CASE("two libraries: glCopyPixels between the front and the back buffer as Mesa copies between two buffers",
          "[two-libraries][buffers]") {
  const int w = 61, h = 47;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  for (int copies = 0; copies <= 4; ++copies) {
    CAPTURE(copies);
    std::vector<std::uint8_t> mesa_rgba[2], mesa_stencil(n);
    std::vector<std::uint32_t> mesa_depth(n);
    std::vector<std::uint8_t> bound(n * 4, 0);
    void* c = mesa::open_context(w, h, bound.data());
    REQUIRE(c);
    REQUIRE(mesa::buffers_fbo_open(w, h) == 1);
    mesa::buffers_copy_scene(w, h, true, copies);
    CHECK(mesa::gl_error() == 0);
    for (int k = 0; k < 2; ++k) {
      mesa_rgba[k].assign(n * 4, 0);
      mesa::buffers_copy_select(2, k, true);
      mesa::buffers_read(w, h, mesa_rgba[k].data(), mesa_depth.data(), mesa_stencil.data());
    }
    CHECK(mesa::gl_error() == 0);
    mesa::close_context(c);
    REQUIRE(differing_pixels(mesa_rgba[0], mesa_rgba[1]) > n / 2);
    for (const int threads : {1, 2}) {
      CAPTURE(threads);
      MGLconfig cfg{24, 8, 0, 1};
      MGLcontext* ctx = mglCreateContext(&cfg);
      REQUIRE(ctx);
      REQUIRE(mglSetThreads(ctx, threads) == 1);
      REQUIRE(mglMakeCurrent(ctx, nullptr, w, h) == 1);
      minigl::buffers_copy_scene(w, h, false, copies);
      CHECK(minigl::gl_error() == 0);
      for (int k = 0; k < 2; ++k) {
        CAPTURE(k);
        std::vector<std::uint8_t> rgba(n * 4, 0), stencil(n);
        std::vector<std::uint32_t> depth(n);
        minigl::buffers_copy_select(2, k, false);
        minigl::buffers_read(w, h, rgba.data(), depth.data(), stencil.data());
        CHECK(minigl::gl_error() == 0);
        const std::size_t diff = differing_pixels(rgba, mesa_rgba[k]);
        std::printf("[two libraries] glCopyPixels between buffers, %d copies (%d threads), %s: %zu of %zu pixels "
                    "differ from Mesa\n", copies, threads, k ? "back" : "front", diff, n);
        CHECK(diff == 0);
        CHECK(depth == mesa_depth);
        CHECK(stencil == mesa_stencil);
      }
      mglMakeCurrent(nullptr, nullptr, 0, 0);
      mglDestroyContext(ctx);
    }
  }
}
