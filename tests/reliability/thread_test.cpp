// Threads and contexts: N contexts rendering at once on N threads, each into its own
// buffer, write the same bytes as each rendered alone; a context moves between threads;
// a context is destroyed while its worker pool still has work. miniGL alone (its own
// context API). CI builds this program under ThreadSanitizer too (tools/setup.sh
// reliability), so a data race between contexts or with the pool fails there.
#include <catch2/catch.hpp>

#include <GL/gl.h>
#include <minigl/minigl.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

namespace {

constexpr int kW = 192, kH = 160;

// A scene that keeps every stage busy (depth, lighting, blending, lines, points, a
// display list), different for every `seed`; `part` 0 draws the first half, 1 the
// second, -1 all of it. The random values are drawn up front, whatever the part.
void draw(unsigned seed, int part = -1) {
  std::uint32_t s = seed * 2654435761u + 1;
  auto rnd = [&s] {
    s = s * 1664525u + 1013904223u;
    return static_cast<float>(s >> 8) / 16777216.0f;
  };
  std::vector<float> strip, tris, lines;
  for (int i = 0; i < 24 * 3; ++i) strip.push_back(rnd() - 0.5f);
  for (int i = 0; i < 300 * 6; ++i) tris.push_back(rnd());
  for (int i = 0; i < 160; ++i) lines.push_back(rnd() * 2 - 1);
  if (part <= 0) {
    glViewport(0, 0, kW, kH);
    glClearColor(0.1f * (seed % 7), 0.2f, 0.3f, 1);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glRotatef(static_cast<float>(seed * 17 % 360), 0.3f, 1, 0.2f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 24; ++i) {
      glNormal3f(strip[3 * i], strip[3 * i + 1], 1);
      glVertex3f(-1 + i / 12.0f, (i & 1) ? 0.4f : -0.4f, strip[3 * i + 2]);
    }
    glEnd();
    glEndList();
  }
  const int from = part == 1 ? 150 : 0, to = part == 0 ? 150 : 300;
  for (int i = from; i < to; ++i) {
    const float* t = &tris[6 * static_cast<std::size_t>(i)];
    const float x = t[0] * 2 - 1, y = t[1] * 2 - 1, z = t[2] * 2 - 1;
    glColor4f(t[3], t[4], t[5], 0.7f);
    glBegin(GL_TRIANGLES);
    glNormal3f(x, y, 1);
    glVertex3f(x, y, z);
    glVertex3f(x + 0.3f, y, z * 0.5f);
    glVertex3f(x, y + 0.3f, -z);
    glEnd();
  }
  if (part != 0) {
    glCallList(1);
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_LINES);
    for (int i = 0; i < 40; ++i) glVertex2f(lines[2 * i], lines[2 * i + 1]);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int i = 40; i < 80; ++i) glVertex2f(lines[2 * i], lines[2 * i + 1]);
    glEnd();
    glDisable(GL_BLEND);
    glDeleteLists(1, 1);
  }
}

struct Target {
  MGLcontext* ctx = nullptr;
  std::vector<std::uint8_t> color = std::vector<std::uint8_t>(static_cast<std::size_t>(kW) * kH * 4);
  std::vector<std::uint32_t> depth = std::vector<std::uint32_t>(static_cast<std::size_t>(kW) * kH);
};

MGLcontext* make_context(int workers) {
  MGLcontext* ctx = mglCreateContext(nullptr);
  if (ctx) mglSetThreads(ctx, workers);
  return ctx;
}

// Renders scene `seed` into `t` on the calling thread, then releases the context.
void render(Target& t, unsigned seed) {
  REQUIRE(mglMakeCurrent(t.ctx, t.color.data(), kW, kH));
  draw(seed);
  glFinish();
  mglReadDepth(t.ctx, t.depth.data());
  mglMakeCurrent(nullptr, nullptr, 0, 0);
}

}  // namespace

TEST_CASE("reliability: N contexts on N threads render as each alone", "[reliability][threads]") {
  constexpr int kContexts = 4;
  Target alone[kContexts], together[kContexts];
  for (int k = 0; k < kContexts; ++k) {
    alone[k].ctx = make_context(2);
    together[k].ctx = make_context(2);
    REQUIRE(alone[k].ctx);
    REQUIRE(together[k].ctx);
    render(alone[k], static_cast<unsigned>(k));
  }
  for (int round = 0; round < 3; ++round) {
    std::atomic<int> ready{0};
    std::vector<std::thread> threads;
    for (int k = 0; k < kContexts; ++k)
      threads.emplace_back([&, k] {
        ready.fetch_add(1);
        while (ready.load() < kContexts) std::this_thread::yield();  // start together
        // REQUIRE must not run off the main thread: check the result afterwards.
        if (!mglMakeCurrent(together[k].ctx, together[k].color.data(), kW, kH)) return;
        draw(static_cast<unsigned>(k));
        glFinish();
        mglReadDepth(together[k].ctx, together[k].depth.data());
        mglMakeCurrent(nullptr, nullptr, 0, 0);
      });
    for (std::thread& t : threads) t.join();
    for (int k = 0; k < kContexts; ++k) {
      CHECK(together[k].color == alone[k].color);
      CHECK(together[k].depth == alone[k].depth);
    }
  }
  // The scenes differ from one another, so equal bytes are not a coincidence.
  CHECK(alone[0].color != alone[1].color);
  for (int k = 0; k < kContexts; ++k) {
    mglDestroyContext(alone[k].ctx);
    mglDestroyContext(together[k].ctx);
  }
}

TEST_CASE("reliability: a context moves from one thread to another", "[reliability][threads]") {
  Target reference, moved;
  reference.ctx = make_context(2);
  moved.ctx = make_context(2);
  REQUIRE(reference.ctx);
  REQUIRE(moved.ctx);
  render(reference, 9);
  bool first_ok = false, second_ok = false, current_elsewhere = true;
  std::thread first([&] {
    first_ok = mglMakeCurrent(moved.ctx, moved.color.data(), kW, kH) == 1;
    draw(9, 0);  // half the scene, left pending in the worker pool
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  });
  first.join();
  std::thread second([&] {
    current_elsewhere = mglGetCurrentContext() != nullptr;  // nothing is current on a new thread
    second_ok = mglMakeCurrent(moved.ctx, moved.color.data(), kW, kH) == 1;
    draw(9, 1);
    glFinish();
    mglReadDepth(moved.ctx, moved.depth.data());
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  });
  second.join();
  CHECK(first_ok);
  CHECK(second_ok);
  CHECK_FALSE(current_elsewhere);
  CHECK(moved.color == reference.color);
  CHECK(moved.depth == reference.depth);
  mglDestroyContext(reference.ctx);
  mglDestroyContext(moved.ctx);
}

TEST_CASE("reliability: a context destroyed while its worker pool is busy", "[reliability][threads]") {
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(512) * 512 * 4);
  // On the thread it is current on: the pending tiles are dropped or finished, never
  // written after the destruction (ASan/TSan watch the buffer and the pool).
  for (int round = 0; round < 4; ++round) {
    MGLcontext* ctx = make_context(4);
    REQUIRE(ctx);
    REQUIRE(mglMakeCurrent(ctx, buffer.data(), 512, 512));
    glViewport(0, 0, 512, 512);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (int i = 0; i < 60; ++i) {
      glBegin(GL_TRIANGLES);
      glColor3f(i / 60.0f, 0.5f, 0.2f);
      glVertex3f(-1, -1, 0.01f * (i % 50));
      glVertex3f(1, -1, 0);
      glVertex3f(0, 1, -0.5f);
      glEnd();
    }
    glFlush();  // hands the work to the pool without waiting for it
    mglDestroyContext(ctx);
    CHECK(mglGetCurrentContext() == nullptr);
  }
  // Released on one thread, destroyed on another with its work still queued.
  MGLcontext* ctx = make_context(4);
  REQUIRE(ctx);
  std::thread drawer([&] {
    if (!mglMakeCurrent(ctx, buffer.data(), 512, 512)) return;
    glViewport(0, 0, 512, 512);
    for (int i = 0; i < 30; ++i) glRectf(-1, -1, 1, 1);
    glFlush();
    mglMakeCurrent(nullptr, nullptr, 0, 0);
  });
  drawer.join();
  std::thread destroyer([&] { mglDestroyContext(ctx); });
  destroyer.join();
  SUCCEED("no crash, no race");
}
