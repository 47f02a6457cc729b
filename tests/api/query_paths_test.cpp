// Occlusion query counts (GL 1.5 § 4.1.7) through every pixel walk and thread count,
// miniGL alone: the general walk, the SSE2 and AVX2 span walks and 1, 2 and 8 threads
// must count the same fragments (tests/api/diff_queries.cpp holds one of them to Mesa's),
// and the count must be of every draw made while the query was active, however many of
// them were still binned when the result was asked for.
#include "raster/span.hpp"

#include <GL/gl.h>
#include <minigl/minigl.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace {

struct Counts {
  std::vector<GLuint> n;
  bool operator==(const Counts&) const = default;
};

// Scenes that take each walk: depth tested, alpha tested, stencilled, thin lines,
// smooth lines, small triangles over every tile; each counted by its own query.
Counts draw_and_count(int threads) {
  MGLconfig cfg;
  mglDefaultConfig(&cfg);
  MGLcontext* c = mglCreateContext(&cfg);
  REQUIRE(c);
  REQUIRE(mglSetThreads(c, threads) == 1);
  REQUIRE(mglMakeCurrent(c, nullptr, 300, 200) == 1);
  GLuint q[6];
  glGenQueries(6, q);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  auto many_triangles = [](int n, float seed) {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; ++i) {
      const float x = -1.0f + 2.0f * std::fmod(0.618f * (i + seed), 1.0f), y = std::sin(0.37f * i + seed) * 0.9f;
      const float z = std::cos(0.11f * i + seed) * 0.9f;
      glColor4f(0.5f + 0.5f * std::sin(float(i)), 0.3f, 0.7f, std::fmod(0.13f * i, 1.0f));
      glVertex3f(x, y, z);
      glVertex3f(x + 0.2f, y + 0.03f, -z);
      glVertex3f(x + 0.05f, y + 0.25f, z * 0.5f);
    }
    glEnd();
  };
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  many_triangles(3000, 0.0f);
  glEndQuery(GL_SAMPLES_PASSED);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.4f);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  many_triangles(2000, 1.0f);
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_ALPHA_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
  glBeginQuery(GL_SAMPLES_PASSED, q[2]);
  many_triangles(2000, 2.0f);
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_STENCIL_TEST);
  glBeginQuery(GL_SAMPLES_PASSED, q[3]);
  glBegin(GL_LINES);
  for (int i = 0; i < 500; ++i) {
    glVertex3f(-0.95f + 0.0037f * i, -0.9f, 0.1f * std::sin(float(i)));
    glVertex3f(0.9f - 0.003f * i, 0.93f, -0.2f);
  }
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBeginQuery(GL_SAMPLES_PASSED, q[4]);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 200; ++i) glVertex3f(std::sin(0.3f * i) * 0.9f, std::cos(0.17f * i) * 0.9f, -0.95f);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_BLEND);
  glDisable(GL_LINE_SMOOTH);
  glDepthFunc(GL_GREATER);
  glBeginQuery(GL_SAMPLES_PASSED, q[5]);
  many_triangles(1000, 3.0f);
  glEndQuery(GL_SAMPLES_PASSED);
  Counts counts;
  for (GLuint id : q) {
    GLuint n = 0;
    glGetQueryObjectuiv(id, GL_QUERY_RESULT, &n);
    counts.n.push_back(n);
  }
  CHECK(glGetError() == GL_NO_ERROR);
  mglMakeCurrent(nullptr, nullptr, 0, 0);
  mglDestroyContext(c);
  return counts;
}

}  // namespace

TEST_CASE("queries: the same counts through every pixel walk and thread count", "[queries][threads]") {
  using mgl::raster::RasterPath;
  mgl::raster::set_raster_path(RasterPath::general);
  const Counts reference = draw_and_count(1);
  for (std::size_t i = 0; i < reference.n.size(); ++i) {
    CAPTURE(i);
    CHECK(reference.n[i] > 0);
  }
  for (RasterPath path : {RasterPath::general, RasterPath::sse2, RasterPath::avx2}) {
    if (path == RasterPath::avx2 && !mgl::raster::cpu_has_avx2()) continue;
    mgl::raster::set_raster_path(path);
    for (int threads : {1, 2, 8}) {
      CAPTURE(static_cast<int>(path), threads);
      CHECK(draw_and_count(threads) == reference);
    }
  }
  mgl::raster::set_raster_path(RasterPath::automatic);
}
