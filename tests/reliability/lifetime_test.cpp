// Lifetimes and memory: 10,000 contexts, display lists, buffer objects and texture
// objects created and destroyed, and 10,000 textures in one context, with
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

TEST_CASE("reliability: 10,000 contexts, lists, buffers and textures created and destroyed",
          "[reliability][lifetime]") {
  std::vector<unsigned char> pixels(8 * 8 * 4);
  const unsigned char texels[4 * 4 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  const std::size_t before = heap_in_use();
  int failures = 0, errors = 0;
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
    // Texture objects with images: a mipmapped 2D texture bound on unit 1, a 1D one
    // replaced by a compiled glTexImage1D, and a list holding a copy of an image;
    // one in four deleted, the rest destroyed with the context (some still bound).
    GLuint textures[2] = {0, 0};
    glGenTextures(2, textures);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, textures[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_1D, textures[1]);
    glNewList(list + 1, GL_COMPILE);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels);
    glEndList();
    glCallList(list + 1);
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_POINTS);
    glTexCoord1f(0.5f);
    glVertex2f(0, 0);
    glEnd();
    if (i % 4 == 0) glDeleteTextures(2, textures);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);  // left pushed: destroyed with the context
    if (i % 3 == 0) glDeleteLists(list, 2);
    if (i % 5 == 0) glDeleteBuffers(2, buffers);
    if (glGetError() != GL_NO_ERROR) ++errors;
    if (i % 2) mglMakeCurrent(nullptr, nullptr, 0, 0);  // destroyed current or not
    mglDestroyContext(ctx);
  }
  mglSetThreads(nullptr, 0);
  CHECK(failures == 0);
  CHECK(errors == 0);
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

// 10,000 texture objects in one context: images of every level count, respecified,
// replaced from the frame buffer, sampled, deleted in batches while bound or still named
// by a list, and the last 500 left for the context's destruction.
TEST_CASE("reliability: 10,000 textures created and destroyed in one context", "[reliability][lifetime]") {
  std::vector<unsigned char> pixels(16 * 16 * 4);
  std::vector<unsigned char> texels(32 * 32 * 4);
  for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<unsigned char>(i * 37);
  const std::size_t before = heap_in_use();
  MGLcontext* ctx = mglCreateContext(nullptr);
  REQUIRE(ctx);
  REQUIRE(mglMakeCurrent(ctx, pixels.data(), 16, 16));
  int errors = 0;
  const GLuint list = glGenLists(1);
  std::vector<GLuint> names(100);
  for (int round = 0; round < 100; ++round) {
    glGenTextures(100, names.data());
    for (int k = 0; k < 100; ++k) {
      const int size = 1 << (k % 6);  // 1 to 32
      const GLenum target = k % 3 == 0 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
      glBindTexture(target, names[k]);
      if (target == GL_TEXTURE_1D) {
        for (int level = 0, s = size; s >= 1; ++level, s /= 2)
          glTexImage1D(target, level, GL_RGB, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
      } else {
        for (int level = 0, s = size; s >= 1; ++level, s /= 2)
          glTexImage2D(target, level, k % 2 ? GL_RGBA : GL_LUMINANCE_ALPHA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                       texels.data());
        if (k % 5 == 0) glCopyTexImage2D(target, 0, GL_RGBA, 0, 0, 8, 8, 0);  // respecified smaller or larger
        if (k % 7 == 0) glTexImage2D(target, 0, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // emptied
      }
      glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      if (k == 98) {  // a 2D texture's list that names the texture and holds an image copy outlives it
        glNewList(list, GL_COMPILE);
        glBindTexture(GL_TEXTURE_2D, names[k]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
        glEndList();
      }
    }
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0);
    glVertex2f(-1, -1);
    glTexCoord2f(1, 0);
    glVertex2f(1, -1);
    glTexCoord2f(0, 1);
    glVertex2f(-1, 1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glCallList(list);
    if (round < 95) glDeleteTextures(100, names.data());  // the bound ones among them too
    if (glGetError() != GL_NO_ERROR) ++errors;
  }
  glFinish();
  glDeleteLists(list, 1);
  CHECK(errors == 0);
#ifndef MGL_SANITIZED
  // The 500 live textures hold at most 32x32 texels and their mipmaps each: the 9,500
  // deleted ones are gone while the context lives, not only when it dies.
  const std::size_t live = heap_in_use();
  std::printf("[lifetime] heap in use with 500 of 10,000 textures live: %zu bytes more\n", live - before);
  CHECK(live < before + std::size_t(500) * 32 * 32 * 4 * 2 * 2);
#endif
  mglMakeCurrent(nullptr, nullptr, 0, 0);
  mglDestroyContext(ctx);  // with the 500 textures still named and some bound
#ifndef MGL_SANITIZED
  // Nothing of the 10,000 textures stays behind once the context is gone.
  const std::size_t after = heap_in_use();
  std::printf("[lifetime] heap in use before %zu, after 10,000 textures and their context %zu bytes\n", before, after);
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
