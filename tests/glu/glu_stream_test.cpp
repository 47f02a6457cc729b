// What miniGL's GLU sends to GL against what Debian's libGLU sends, call for call and
// bit for bit: both run in this process on the recording GL of gl_recorder.cpp. A
// picture can hide a wrong normal or texture coordinate (unlit, untextured); the
// stream cannot. The pictures themselves are compared in glu_render_test.cpp.
//
// Debian's GLU is called by its standard names (the system <GL/glu.h>), miniGL's by
// its mglu names, declared here.
#include "gl_recorder.hpp"

#include <GL/glu.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

struct MglQuadric;
extern "C" {
void mgluLookAt(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble);
void mgluPerspective(GLdouble, GLdouble, GLdouble, GLdouble);
void mgluOrtho2D(GLdouble, GLdouble, GLdouble, GLdouble);
void mgluPickMatrix(GLdouble, GLdouble, GLdouble, GLdouble, GLint*);
MglQuadric* mgluNewQuadric(void);
void mgluDeleteQuadric(MglQuadric*);
void mgluQuadricDrawStyle(MglQuadric*, GLenum);
void mgluQuadricNormals(MglQuadric*, GLenum);
void mgluQuadricOrientation(MglQuadric*, GLenum);
void mgluQuadricTexture(MglQuadric*, GLboolean);
void mgluQuadricCallback(MglQuadric*, GLenum, _GLUfuncptr);
void mgluSphere(MglQuadric*, GLdouble, GLint, GLint);
void mgluCylinder(MglQuadric*, GLdouble, GLdouble, GLdouble, GLint, GLint);
void mgluDisk(MglQuadric*, GLdouble, GLdouble, GLint, GLint);
void mgluPartialDisk(MglQuadric*, GLdouble, GLdouble, GLint, GLint, GLdouble, GLdouble);
}

namespace {

using mgl::glu_test::Call;
using mgl::glu_test::Recording;

// Runs `debian` and `ours` on the recording GL and checks the two streams are equal,
// that each called its own library's names, and that something was drawn.
template <class F, class G>
void check_same_calls(const std::string& what, F debian, G ours, bool expect_calls = true) {
  Recording a, b;
  mgl::glu_test::record_into(&a);
  debian();
  mgl::glu_test::record_into(&b);
  ours();
  mgl::glu_test::record_into(nullptr);
  std::string why;
  const std::size_t at = mgl::glu_test::first_difference(a.calls, b.calls, why);
  INFO(what << ": " << a.calls.size() << " calls; " << why);
  CHECK(at == a.calls.size());
  if (expect_calls) CHECK(!a.calls.empty());
  bool own_names = true;
  for (const Call& c : a.calls) own_names = own_names && !c.mgl;
  for (const Call& c : b.calls) own_names = own_names && c.mgl;
  CHECK(own_names);
}

GLenum g_debian_error = 0, g_our_error = 0;
void GLAPIENTRY debian_error(GLenum e) { g_debian_error = e; }
void GLAPIENTRY our_error(GLenum e) { g_our_error = e; }

struct Quadrics {
  GLUquadric* debian = gluNewQuadric();
  MglQuadric* ours = mgluNewQuadric();
  Quadrics() {
    gluQuadricCallback(debian, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&debian_error));
    mgluQuadricCallback(ours, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&our_error));
  }
  ~Quadrics() {
    gluDeleteQuadric(debian);
    mgluDeleteQuadric(ours);
  }
  void set(GLenum style, GLenum normals, GLenum orientation, GLboolean texture) {
    gluQuadricDrawStyle(debian, style), mgluQuadricDrawStyle(ours, style);
    gluQuadricNormals(debian, normals), mgluQuadricNormals(ours, normals);
    gluQuadricOrientation(debian, orientation), mgluQuadricOrientation(ours, orientation);
    gluQuadricTexture(debian, texture), mgluQuadricTexture(ours, texture);
  }
};

const char* style_name(GLenum s) {
  switch (s) {
    case GLU_FILL: return "fill";
    case GLU_LINE: return "line";
    case GLU_POINT: return "point";
    default: return "silhouette";
  }
}

}  // namespace

TEST_CASE("stream: matrices are the ones libGLU passes to GL", "[glu][stream]") {
  const double lookats[][9] = {{0, 0, 5, 0, 0, 0, 0, 1, 0},       {1.5, -2.25, 7.1, 0.3, 0.7, -1.9, 0.1, 1, 0.2},
                               {3, 3, 3, 0, 0, 0, 0, 0, 1},       {-10.5, 4.25, 0.125, 1e3, -7, 2, 0, -1, 0},
                               {0, 0, 0, 0, 0, -1, 0, 1, 0},      {2, 2, 2, 2, 2, 2, 0, 1, 0} /* degenerate */,
                               {1, 0, 0, 0, 0, 0, 1, 0, 0} /* up along forward */};
  for (const auto& l : lookats)
    check_same_calls(
        "gluLookAt", [&] { gluLookAt(l[0], l[1], l[2], l[3], l[4], l[5], l[6], l[7], l[8]); },
        [&] { mgluLookAt(l[0], l[1], l[2], l[3], l[4], l[5], l[6], l[7], l[8]); });
  const double persp[][4] = {{45, 1.333, 0.1, 100}, {60, 1, 1, 10},   {90, 0.5, 0.01, 1e4}, {30.5, 2.4, 3, 3.5},
                             {170, 1.7, 2, 1},      {0, 1, 1, 10},    {45, 0, 1, 10},       {45, 1, 5, 5},
                             {-45, 1, 1, 10},       {400, 1.5, 1, 2}, {1e-3, 1, 1e-6, 1e6}};
  for (const auto& q : persp) {
    // The degenerate ones must leave the matrix alone on both sides: no call at all.
    const bool draws = q[0] != 0 && q[1] != 0 && q[2] != q[3];
    check_same_calls(
        "gluPerspective", [&] { gluPerspective(q[0], q[1], q[2], q[3]); },
        [&] { mgluPerspective(q[0], q[1], q[2], q[3]); }, draws);
  }
  check_same_calls("gluOrtho2D", [] { gluOrtho2D(-1.5, 2.5, -3, 7.25); }, [] { mgluOrtho2D(-1.5, 2.5, -3, 7.25); });
  GLint vp[4] = {10, 20, 333, 199};
  const double picks[][4] = {{100, 50, 5, 5}, {0.5, 198.5, 1, 3}, {-20, 400, 64, 0.25}, {10, 10, 0, 5}, {10, 10, 5, -1}};
  for (const auto& p : picks)
    check_same_calls(
        "gluPickMatrix", [&] { gluPickMatrix(p[0], p[1], p[2], p[3], vp); },
        [&] { mgluPickMatrix(p[0], p[1], p[2], p[3], vp); }, p[2] > 0 && p[3] > 0);
}

TEST_CASE("stream: quadrics send libGLU's vertices, normals and texture coordinates", "[glu][stream]") {
  Quadrics q;
  int combinations = 0;
  for (GLenum style : {GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE})
    for (GLenum normals : {GLU_SMOOTH, GLU_FLAT, GLU_NONE})
      for (GLenum orientation : {GLU_OUTSIDE, GLU_INSIDE})
        for (GLboolean texture : {GL_FALSE, GL_TRUE}) {
          q.set(style, normals, orientation, texture);
          const std::string what = std::string(style_name(style)) + (normals == GLU_SMOOTH ? " smooth"
                                                                     : normals == GLU_FLAT ? " flat"
                                                                                           : " none") +
                                   (orientation == GLU_OUTSIDE ? " outside" : " inside") +
                                   (texture ? " textured" : "");
          // libGLU reads normal caches it never filled for flat points and flat
          // silhouettes of spheres and cylinders: its stream is undefined there.
          const bool defined = !(normals == GLU_FLAT && (style == GLU_POINT || style == GLU_SILHOUETTE));
          if (defined) {
            for (auto [slices, stacks] : {std::pair{16, 9}, std::pair{3, 1}, std::pair{7, 2}, std::pair{300, 5}})
              check_same_calls(
                  what + " sphere " + std::to_string(slices) + "x" + std::to_string(stacks),
                  [&] { gluSphere(q.debian, 1.25, slices, stacks); }, [&] { mgluSphere(q.ours, 1.25, slices, stacks); });
            for (auto [base, top, height] : {std::tuple{1.0, 0.5, 2.0}, std::tuple{0.0, 1.5, 1.0},
                                             std::tuple{0.75, 0.75, 3.0}, std::tuple{1.0, 1.0, 0.0}})
              check_same_calls(
                  what + " cylinder", [&] { gluCylinder(q.debian, base, top, height, 13, 4); },
                  [&] { mgluCylinder(q.ours, base, top, height, 13, 4); }, base != top || height != 0);
          }
          for (auto [inner, outer] : {std::pair{0.0, 1.0}, std::pair{0.3, 1.2}, std::pair{0.8, 0.8}}) {
            check_same_calls(
                what + " disk", [&] { gluDisk(q.debian, inner, outer, 11, 3); },
                [&] { mgluDisk(q.ours, inner, outer, 11, 3); });
            for (auto [start, sweep] : {std::pair{30.0, 100.0}, std::pair{-45.0, -200.0}, std::pair{10.0, 400.0},
                                        std::pair{0.0, -500.0}, std::pair{90.0, 360.0}})
              check_same_calls(
                  what + " partial disk", [&] { gluPartialDisk(q.debian, inner, outer, 9, 2, start, sweep); },
                  [&] { mgluPartialDisk(q.ours, inner, outer, 9, 2, start, sweep); });
          }
          ++combinations;
        }
  CHECK(combinations == 48);
}

TEST_CASE("stream: quadrics report libGLU's errors for bad input", "[glu][stream][errors]") {
  Quadrics q;
  q.set(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
  auto same_error = [&](const char* what, auto debian, auto ours) {
    g_debian_error = g_our_error = 0;
    check_same_calls(what, debian, ours, false);
    INFO(what);
    CHECK(g_debian_error == g_our_error);
    return g_our_error;
  };
  CHECK(same_error("sphere 1 slice", [&] { gluSphere(q.debian, 1, 1, 4); }, [&] { mgluSphere(q.ours, 1, 1, 4); }) ==
        GLU_INVALID_VALUE);
  CHECK(same_error("sphere negative radius", [&] { gluSphere(q.debian, -1, 8, 4); },
                   [&] { mgluSphere(q.ours, -1, 8, 4); }) == GLU_INVALID_VALUE);
  CHECK(same_error("cylinder 0 stacks", [&] { gluCylinder(q.debian, 1, 1, 1, 8, 0); },
                   [&] { mgluCylinder(q.ours, 1, 1, 1, 8, 0); }) == GLU_INVALID_VALUE);
  CHECK(same_error("cylinder of length 0", [&] { gluCylinder(q.debian, 1, 1, 0, 8, 2); },
                   [&] { mgluCylinder(q.ours, 1, 1, 0, 8, 2); }) == GLU_INVALID_VALUE);
  CHECK(same_error("disk inner > outer", [&] { gluDisk(q.debian, 2, 1, 8, 2); },
                   [&] { mgluDisk(q.ours, 2, 1, 8, 2); }) == GLU_INVALID_VALUE);
  CHECK(same_error("disk outer 0", [&] { gluDisk(q.debian, 0, 0, 8, 2); }, [&] { mgluDisk(q.ours, 0, 0, 8, 2); }) ==
        GLU_INVALID_VALUE);
  CHECK(same_error("bad draw style", [&] { gluQuadricDrawStyle(q.debian, GL_LINE); },
                   [&] { mgluQuadricDrawStyle(q.ours, GL_LINE); }) == GLU_INVALID_ENUM);
  CHECK(same_error("bad normals", [&] { gluQuadricNormals(q.debian, GLU_INSIDE); },
                   [&] { mgluQuadricNormals(q.ours, GLU_INSIDE); }) == GLU_INVALID_ENUM);
  CHECK(same_error("bad orientation", [&] { gluQuadricOrientation(q.debian, GLU_FILL); },
                   [&] { mgluQuadricOrientation(q.ours, GLU_FILL); }) == GLU_INVALID_ENUM);
  CHECK(same_error("bad callback", [&] { gluQuadricCallback(q.debian, GLU_BEGIN, nullptr); },
                   [&] { mgluQuadricCallback(q.ours, GLU_BEGIN, nullptr); }) == GLU_INVALID_ENUM);
  // After the rejected settings both still draw filled, smooth, outside.
  check_same_calls("after bad settings", [&] { gluSphere(q.debian, 1, 5, 3); }, [&] { mgluSphere(q.ours, 1, 5, 3); });
  // Non-finite input: miniGL sends what libGLU sends (GL drops the non-finite
  // vertices) and never crashes; a null quadric is ignored.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  check_same_calls("NaN sphere", [&] { gluSphere(q.debian, nan, 6, 3); }, [&] { mgluSphere(q.ours, nan, 6, 3); });
  check_same_calls("Inf cylinder", [&] { gluCylinder(q.debian, 1, inf, 1, 6, 3); },
                   [&] { mgluCylinder(q.ours, 1, inf, 1, 6, 3); });
  check_same_calls("NaN sweep", [&] { gluPartialDisk(q.debian, 0, 1, 6, 3, 0, nan); },
                   [&] { mgluPartialDisk(q.ours, 0, 1, 6, 3, 0, nan); });
  mgluSphere(nullptr, 1, 8, 8);
  mgluQuadricDrawStyle(nullptr, GLU_FILL);
  mgluDeleteQuadric(nullptr);
}
