// Lifetimes and memory: 10,000 contexts, display lists, buffer objects (and texture
// objects, through whatever glGenTextures does today) created and destroyed, with
// LeakSanitizer watching in the suite's ASan build (detect_leaks=1); the memory an idle
// context and a 1920x1080 context hold, measured by glibc's allocator statistics in the
// Release build and printed (docs/reliability.md records the figures).
#include <catch2/catch.hpp>

#include <GL/gl.h>
#include <minigl/minigl.h>

#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <vector>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MGL_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define MGL_SANITIZED 1
#endif
#endif

namespace {

// Bytes the process's allocator has handed out and not got back (arena and mmap).
std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

// Resident bytes (/proc/self/statm): the frame buffers are mapped directly
// (src/util/large_alloc.hpp), out of the allocator's sight, and count once touched.
[[maybe_unused]] std::size_t resident() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  unsigned long pages = 0, rss = 0;
  if (f) {
    if (std::fscanf(f, "%lu %lu", &pages, &rss) != 2) rss = 0;
    std::fclose(f);
  }
  return rss * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

}  // namespace

TEST_CASE("reliability: 10,000 contexts, lists and buffers created and destroyed", "[reliability][lifetime]") {
  std::vector<unsigned char> pixels(8 * 8 * 4);
  const std::size_t before = heap_in_use();
  int failures = 0;
  for (int i = 0; i < 10000; ++i) {
    // One in 50 with its worker pool (thread creation dominates the time), the others
    // rasterizing on the calling thread.
    mglSetThreads(nullptr, i % 50 == 0 ? 2 : 1);
    MGLcontext* ctx = mglCreateContext(nullptr);
    if (!ctx || !mglMakeCurrent(ctx, pixels.data(), 8, 8)) {
      ++failures;
      if (ctx) mglDestroyContext(ctx);
      continue;
    }
    const GLuint list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glVertex2f(0, 1);
    glEnd();
    glEndList();
    glNewList(list + 1, GL_COMPILE_AND_EXECUTE);
    glCallList(list);
    glEndList();
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, 256, nullptr, GL_STATIC_DRAW);
    if ((i & 1) == 0) (void)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);  // destroyed while mapped
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 64, nullptr, GL_STATIC_DRAW);
    GLuint textures[2] = {0, 0};
    glGenTextures(2, textures);  // GL_INVALID_OPERATION until textures land
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);  // left pushed: destroyed with the context
    if (i % 3 == 0) glDeleteLists(list, 2);
    if (i % 5 == 0) glDeleteBuffers(2, buffers);
    (void)glGetError();
    if (i % 2) mglMakeCurrent(nullptr, nullptr, 0, 0);  // destroyed current or not
    mglDestroyContext(ctx);
  }
  mglSetThreads(nullptr, 0);
  CHECK(failures == 0);
  CHECK(mglGetCurrentContext() == nullptr);
#ifndef MGL_SANITIZED
  // Nothing accumulates: what 10,000 contexts leave behind is below one context's worth.
  const std::size_t after = heap_in_use();
  std::printf("[lifetime] heap in use before %zu, after 10,000 contexts %zu bytes\n", before, after);
  CHECK(after < before + 256 * 1024);
#else
  (void)before;  // LeakSanitizer checks at exit
#endif
}

TEST_CASE("reliability: memory of an idle and of a 1920x1080 context", "[reliability][memory]") {
#ifdef MGL_SANITIZED
  WARN("not measured: the sanitizers' allocator keeps its own books");
#else
  const std::size_t base = heap_in_use(), base_rss = resident();
  MGLcontext* idle = mglCreateContext(nullptr);
  REQUIRE(idle);
  const std::size_t idle_heap = heap_in_use() - base, idle_rss = resident() - base_rss;

  MGLcontext* big = mglCreateContext(nullptr);
  REQUIRE(big);
  const std::size_t heap0 = heap_in_use(), rss0 = resident();
  REQUIRE(mglMakeCurrent(big, nullptr, 1920, 1080));  // colour buffer of its own
  glViewport(0, 0, 1920, 1080);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glFinish();
  const std::size_t cleared_rss = resident() - rss0;
  std::size_t peak_heap = 0, peak_rss = 0;
  auto sample = [&] {
    peak_heap = std::max(peak_heap, heap_in_use() - heap0);
    peak_rss = std::max(peak_rss, resident() - rss0);
  };
  for (int i = 0; i < 200; ++i) {
    glBegin(GL_TRIANGLES);
    glColor3f(i / 200.0f, 0.3f, 0.6f);
    glVertex3f(-1 + (i % 40) / 20.0f, -1, 0);
    glVertex3f(1, -1 + (i % 30) / 15.0f, 0.5f);
    glVertex3f(0, 1, -0.5f);
    glEnd();
    if (i % 20 == 19) sample();
  }
  glFinish();
  sample();
  mglMakeCurrent(nullptr, nullptr, 0, 0);
  mglDestroyContext(big);
  mglDestroyContext(idle);
  std::printf("[memory] idle context: heap %zu bytes, resident %zu bytes; 1920x1080 context (depth 24, stencil 8, "
              "own colour buffer): resident %zu bytes after a clear, at the peak of 200 large triangles "
              "resident %zu bytes and heap %zu bytes\n",
              idle_heap, idle_rss, cleared_rss, peak_rss, peak_heap);
  // The buffers alone are 1920 x 1080 x (4 colour + 4 depth and stencil) bytes = 16.6 MB.
  CHECK(cleared_rss >= std::size_t(1920) * 1080 * 8 * 9 / 10);
  CHECK(peak_rss < std::size_t(96) << 20);
  CHECK(idle_heap < std::size_t(4) << 20);
#endif
}
