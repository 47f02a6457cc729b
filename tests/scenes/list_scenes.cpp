// Display-list scenes (GL 1.5 § 5.4): each draws the same calls either directly or
// through display lists, chosen by the seed:
//   bit 0: through lists (glNewList/glCallList/glCallLists) instead of direct calls;
//   bit 1: definitions execute as they are made (GL_COMPILE_AND_EXECUTE; directly, the
//          definition's calls are also made at once).
// The render tests require the list variants to be bit-identical to the direct ones in
// miniGL and to agree with Mesa.
// Mesa's gl.h declares GL 1.4 commands (glSecondaryColor) only with GL_GLEXT_PROTOTYPES.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <cstring>
#include <functional>
#include <map>
#include <vector>

namespace {

class Lists {
 public:
  explicit Lists(const mgl::harness::SceneParams& p) : through_lists_(p.seed & 1u), execute_(p.seed & 2u) {}

  // Defines list `name` from `body`; `compile_only` for bodies that cannot run alone.
  void define(GLuint name, std::function<void()> body, bool compile_only = false) {
    const bool execute = execute_ && !compile_only;
    if (through_lists_) {
      glNewList(name, execute ? GL_COMPILE_AND_EXECUTE : GL_COMPILE);
      body();
      glEndList();
    } else if (execute) {
      body();
    }
    bodies_[name] = std::move(body);
  }
  void call(GLuint name) {
    if (through_lists_) {
      glCallList(name);
    } else if (const auto it = bodies_.find(name); it != bodies_.end()) {
      it->second();
    }
  }
  // glCallLists(n, type, names) with glListBase(base); directly, the same names.
  void call_lists(GLuint base, GLsizei n, GLenum type, const void* names, const GLuint* decoded) {
    if (through_lists_) {
      glListBase(base);
      glCallLists(n, type, names);
      glListBase(0);
    } else {
      for (GLsizei i = 0; i < n; ++i) call(base + decoded[i]);
    }
  }
  bool through_lists() const { return through_lists_; }

 private:
  bool through_lists_, execute_;
  std::map<GLuint, std::function<void()>> bodies_;
};

void smooth_fan(float cx, float cy, float r, int n, float hue0) {
  glBegin(GL_TRIANGLE_FAN);
  hue_color(hue0);
  glVertex2f(cx, cy);
  for (int k = 0; k <= n; ++k) {
    const float a = 6.2831853f * static_cast<float>(k) / static_cast<float>(n);
    hue_color(hue0 + static_cast<float>(k) / static_cast<float>(n));
    glVertex2f(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  glEnd();
}

}  // namespace

MGL_SCENE(lists_primitives, "Primitives, state changes, nested lists and glCallLists of every type, direct or in lists") {
  Lists L(p);
  pixel_projection(p.width, p.height);
  clear_to(0.05f, 0.05f, 0.1f);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  L.define(10, [&] { smooth_fan(0.2f * w, 0.75f * h, 0.15f * h, 12, 0.0f); });
  L.define(11, [&] {
    glShadeModel(GL_FLAT);
    glBegin(GL_QUAD_STRIP);
    for (int k = 0; k < 8; ++k) {
      hue_color(static_cast<float>(k) / 8.0f);
      glVertex2f(0.4f * w + 0.05f * w * static_cast<float>(k), 0.6f * h);
      glVertex2f(0.4f * w + 0.05f * w * static_cast<float>(k), 0.9f * h + (k % 2 ? 4.0f : -4.0f));
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
  });
  L.define(12, [&] {
    glPushMatrix();
    glTranslatef(0.1f * w, 0.1f * h, 0.0f);
    glRotatef(12.0f, 0.0f, 0.0f, 1.0f);
    glColor3ub(200, 40, 90);
    glRectf(0.0f, 0.0f, 0.2f * w, 0.15f * h);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(2.0f);
    glColor4f(0.9f, 0.9f, 0.2f, 1.0f);
    glRecti(4, 4, static_cast<GLint>(0.3f * w), static_cast<GLint>(0.25f * h));
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glLineWidth(1.0f);
    glPopMatrix();
  });
  // A list calling lists, points and lines.
  L.define(13, [&] {
    L.call(10);
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (int k = 0; k < 20; ++k) {
      glColor3f(1.0f, static_cast<float>(k) / 20.0f, 0.3f);
      // Two- and three-component positions mixed inside one primitive.
      if (k % 2)
        glVertex3f(0.5f * w + 0.02f * w * static_cast<float>(k), 0.4f * h, 0.0f);
      else
        glVertex2f(0.5f * w + 0.02f * w * static_cast<float>(k), 0.4f * h);
    }
    glEnd();
    glPointSize(1.0f);
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 5; ++k) {
      hue_color(0.2f * static_cast<float>(k));
      glVertex2f(0.7f * w + 0.1f * w * std::cos(1.2566f * static_cast<float>(k)),
                 0.2f * h + 0.1f * h * std::sin(1.2566f * static_cast<float>(k)));
    }
    glEnd();
  });
  L.call(11);
  L.call(12);
  L.call(13);

  // glCallLists: one small triangle list per cell, called through every name type.
  for (GLuint i = 0; i < 6; ++i) {
    L.define(100 + i, [=] {
      glBegin(GL_TRIANGLES);
      hue_color(static_cast<float>(i) / 6.0f);
      glVertex2f(0.0f, 0.0f);
      glVertex2f(10.0f, 0.0f);
      hue_color(static_cast<float>(i) / 6.0f + 0.3f);
      glVertex2f(5.0f, 9.0f);
      glEnd();
      glTranslatef(12.0f, 0.0f, 0.0f);  // each call advances: the order of names shows
    });
  }
  const GLuint decoded[6] = {0, 5, 2, 3, 1, 4};
  const GLubyte ub[6] = {0, 5, 2, 3, 1, 4};
  const GLbyte sb[6] = {0, 5, 2, 3, 1, 4};
  const GLushort us[6] = {0, 5, 2, 3, 1, 4};
  const GLshort ss[6] = {0, 5, 2, 3, 1, 4};
  const GLuint ui[6] = {0, 5, 2, 3, 1, 4};
  const GLint si[6] = {0, 5, 2, 3, 1, 4};
  const GLfloat fl[6] = {0.0f, 5.0f, 2.0f, 3.0f, 1.0f, 4.0f};
  const GLubyte b2[12] = {0, 0, 0, 5, 0, 2, 0, 3, 0, 1, 0, 4};
  const GLubyte b3[18] = {0, 0, 0, 0, 0, 5, 0, 0, 2, 0, 0, 3, 0, 0, 1, 0, 0, 4};
  const GLubyte b4[24] = {0, 0, 0, 0, 0, 0, 0, 5, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 1, 0, 0, 0, 4};
  const std::pair<GLenum, const void*> types[] = {
      {GL_UNSIGNED_BYTE, ub}, {GL_BYTE, sb},       {GL_UNSIGNED_SHORT, us}, {GL_SHORT, ss}, {GL_UNSIGNED_INT, ui},
      {GL_INT, si},           {GL_FLOAT, fl},      {GL_2_BYTES, b2},        {GL_3_BYTES, b3}, {GL_4_BYTES, b4}};
  int row = 0;
  for (const auto& [type, names] : types) {
    glLoadIdentity();
    glTranslatef(0.02f * w + (row % 2) * 0.5f * w, 0.02f * h + 0.05f * h * static_cast<float>(row / 2), 0.0f);
    L.call_lists(100, 6, type, names, decoded);
    ++row;
  }
  glLoadIdentity();
}

MGL_SCENE(lists_inherit, "Compiled vertices take unset attributes from the current state when the list runs") {
  Lists L(p);
  pixel_projection(p.width, p.height);
  clear_to(0.0f, 0.0f, 0.0f);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  // No colour inside: every call draws with the colour current at the call.
  L.define(1, [&] {
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(0.18f * w, 0.0f);
    glVertex2f(0.09f * w, 0.15f * h);
    glEnd();
  });
  // Colour set after the first vertex: the first inherits, the rest do not; the last
  // colour stays current after the list. (A quad strip: Mesa 22.3 loses the first
  // triangle of a compiled triangle strip in this case; lists_late_attribute below.)
  L.define(2, [&] {
    glBegin(GL_QUAD_STRIP);
    glVertex2f(0.0f, 0.0f);
    glColor3f(0.2f, 0.9f, 0.4f);
    glVertex2f(0.18f * w, 0.0f);
    glVertex2f(0.0f, 0.15f * h);
    glColor3f(0.9f, 0.1f, 0.8f);
    glVertex2f(0.18f * w, 0.15f * h);
    glEnd();
  });
  // glBegin in one list, vertices in a second, edge flags and glEnd in a third: lists
  // called between glBegin and glEnd contribute their vertices to the open primitive.
  // (A list calling such a list from inside the primitive is in lists_mesa_departs.)
  L.define(3, [&] {
    glBegin(GL_POLYGON);
    glVertex2f(0.18f * w, 0.0f);
  }, true);
  // A triangle: Mesa 22.3 draws the interior edges of an unfilled polygon of more
  // vertices when edge flags are given (expected-differences.txt).
  L.define(4, [&] {
    glVertex2f(0.09f * w, 0.15f * h);
    glColor3f(1.0f, 1.0f, 0.0f);
  }, true);
  L.define(5, [&] {
    glEdgeFlag(GL_FALSE);  // hides the bottom edge, back to the first vertex
    glVertex2f(0.0f, 0.0f);
    glEdgeFlag(GL_TRUE);
    glEnd();
  }, true);
  const float colors[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (int i = 0; i < 4; ++i) {
    glLoadIdentity();
    glTranslatef(0.02f * w + 0.24f * w * static_cast<float>(i), 0.05f * h, 0.0f);
    glColor3fv(colors[i]);
    L.call(1);
    glTranslatef(0.0f, 0.2f * h, 0.0f);
    glColor3fv(colors[(i + 1) % 4]);
    L.call(2);
    // The colour list 2 left current draws this one.
    glTranslatef(0.0f, 0.2f * h, 0.0f);
    L.call(1);
    glTranslatef(0.0f, 0.2f * h, 0.0f);
    glColor3fv(colors[(i + 2) % 4]);
    glPolygonMode(GL_FRONT_AND_BACK, i % 2 ? GL_LINE : GL_FILL);
    L.call(3);
    L.call(4);
    L.call(5);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  glLoadIdentity();
}

MGL_SCENE(lists_attrib, "glPushAttrib/glPopAttrib and depth, cull and scissor state inside lists") {
  Lists L(p);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  clear_to(0.1f, 0.1f, 0.1f);
  L.define(20, [&] {
    glPushAttrib(GL_ENABLE_BIT | GL_DEPTH_BUFFER_BIT | GL_POLYGON_BIT | GL_SCISSOR_BIT | GL_CURRENT_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(p.width / 8, p.height / 8, p.width * 3 / 4, p.height * 3 / 4);
    Rng rng(7);
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 60; ++t) {
      for (int v = 0; v < 3; ++v) {
        glColor3f(rng.uniform(), rng.uniform(), rng.uniform());
        glVertex3f(rng.range(-3.0f, 3.0f), rng.range(-3.0f, 3.0f), rng.range(-8.0f, -3.0f));
      }
    }
    glEnd();
    glPopAttrib();
  });
  glTranslatef(0.0f, 0.0f, -1.0f);
  L.call(20);
  // The state the list pushed is back: no depth test, no culling, no scissor.
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, -4.0f);
  glVertex3f(0.5f, -0.5f, -4.0f);
  glVertex3f(0.0f, 0.5f, -4.0f);
  glEnd();
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  L.call(20);
}

namespace {

// A primitive of `mode` with `n` vertices (more than one of a list's pieces of 6,120)
// inside the cell (x0, y0, size): spirals, zigzag bands and circles. `hue` colours every
// vertex; without it the vertices take the colour current when the list runs; with
// `late` the colour is first set at vertex `late`.
void long_primitive(GLenum mode, int n, float x0, float y0, float size, bool hue, int late = -1) {
  glBegin(mode);
  for (int k = 0; k < n; ++k) {
    const float t = static_cast<float>(k) / static_cast<float>(n);
    if (hue || k == late) hue_color(3.0f * t);
    float x = 0.5f, y = 0.5f;
    switch (mode) {
      case GL_TRIANGLE_STRIP:
      case GL_QUAD_STRIP:
      {
        // A band folded into rows of 250 vertices.
        const float row = 0.94f / static_cast<float>((n + 249) / 250);
        x = 0.02f + 0.96f * static_cast<float>((k / 2) % 125) / 124.0f;
        y = 0.03f + row * static_cast<float>(k / 250) + (k % 2 ? 0.8f * row : 0.0f);
        break;
      }
      case GL_TRIANGLE_FAN:
      case GL_POLYGON:
      case GL_LINE_LOOP:
        if (k == 0 && mode == GL_TRIANGLE_FAN) break;  // the centre
        x = 0.5f + 0.48f * std::cos(6.2831853f * t);
        y = 0.5f + 0.48f * std::sin(6.2831853f * t);
        break;
      default: {
        // A spiral; independent primitives get small shapes along it.
        const float r = 0.05f + 0.43f * t, a = 40.0f * t;
        x = 0.5f + r * std::cos(a) + (mode == GL_POINTS ? 0.0f : 0.03f * static_cast<float>(k % 3 == 1));
        y = 0.5f + r * std::sin(a) + (mode == GL_QUADS ? 0.03f * static_cast<float>(k % 4 >= 2) : 0.03f * static_cast<float>(k % 3 == 2));
        break;
      }
    }
    glVertex2f(x0 + x * size, y0 + y * size);
  }
  glEnd();
}

// A grid of cols x rows cells in the cell (x0, y0, size), two triangles each: every
// inner grid vertex is issued six times (a list stores it once). Colours as above, per
// grid vertex.
void grid_triangles(int cols, int rows, float x0, float y0, float size, bool hue, int late = -1) {
  glBegin(GL_TRIANGLES);
  int k = 0;
  const auto vertex = [&](int i, int j) {
    if (hue || k == late) hue_color(static_cast<float>(i * 7 + j * 3) / static_cast<float>(cols + rows));
    ++k;
    glVertex2f(x0 + size * static_cast<float>(i) / static_cast<float>(cols),
               y0 + size * static_cast<float>(j) / static_cast<float>(rows));
  };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      vertex(i, j), vertex(i + 1, j), vertex(i, j + 1);
      vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1);
    }
  glEnd();
}

constexpr GLenum kLongModes[] = {GL_POINTS,         GL_LINES,        GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
                                 GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,     GL_QUAD_STRIP, GL_POLYGON};

}  // namespace

// Display lists where Mesa 22.3 departs from the specification (tests/render/
// expected-differences.txt, lists-where-mesa-departs); the render test holds miniGL's
// lists to its direct calls and compares the direct calls with Mesa:
// - every primitive mode with its colour first set after its first vertex, so that
//   compiled vertices inherit the current colour at execution: Mesa splits such a
//   compiled primitive where the attribute appears, losing the first triangle of a
//   triangle strip and the closing edge of a line loop;
// - a list that, between glBegin and glEnd, calls another list of vertices and then
//   sets edge flags: Mesa loses the edge flags of the polygon.
// Not quads: Mesa splits a list's quads along the other diagonal unless it replays the
// list as immediate-mode calls, which these late colours may or may not make it do
// (lists/compiler.hpp, ListCompiler::loopback); lists_split and lists_long hold miniGL's
// listed quads to Mesa's.
MGL_SCENE(lists_mesa_departs, "Late attributes in every primitive mode and lists called inside glBegin/glEnd") {
  Lists L(p);
  pixel_projection(p.width, p.height);
  clear_to(0.1f, 0.1f, 0.1f);
  glPointSize(3.0f);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  const GLenum modes[] = {GL_POINTS,         GL_LINES,        GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
                          GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,     GL_QUAD_STRIP, GL_POLYGON};
  // Strips zigzag, the other modes go round a convex hexagon: every quad is convex.
  const float zigzag[6][2] = {{0.02f, 0.03f}, {0.96f, 0.05f}, {0.04f, 0.52f}, {0.94f, 0.48f}, {0.03f, 0.97f}, {0.97f, 0.95f}};
  const float round[6][2] = {{0.12f, 0.02f}, {0.91f, 0.04f}, {0.98f, 0.49f}, {0.88f, 0.97f}, {0.1f, 0.95f}, {0.01f, 0.53f}};
  for (GLuint m = 0; m < 10; ++m) {
    if (modes[m] == GL_QUADS) continue;
    const float x0 = (0.02f + 0.2f * static_cast<float>(m % 5)) * w, y0 = (0.05f + 0.32f * static_cast<float>(m / 5)) * h;
    const float sx = 0.16f * w, sy = 0.28f * h;
    const bool strip = modes[m] == GL_TRIANGLE_STRIP || modes[m] == GL_QUAD_STRIP;
    const auto& v = strip ? zigzag : round;
    L.define(200 + m, [=] {
      glBegin(modes[m]);
      glVertex2f(x0 + v[0][0] * sx, y0 + v[0][1] * sy);
      glColor3f(0.2f, 0.9f, 0.4f);
      glVertex2f(x0 + v[1][0] * sx, y0 + v[1][1] * sy);
      glVertex2f(x0 + v[2][0] * sx, y0 + v[2][1] * sy);
      glColor3f(0.9f, 0.1f, 0.8f);
      for (int k = 3; k < 6; ++k) glVertex2f(x0 + v[k][0] * sx, y0 + v[k][1] * sy);
      glEnd();
    });
  }
  for (GLuint m = 0; m < 10; ++m) {
    if (modes[m] == GL_QUADS) continue;
    glColor3f(1.0f, 0.3f * static_cast<float>(m % 3), 0.0f);
    L.call(200 + m);
  }
  glPointSize(1.0f);
  // The same with thousands of vertices: the colour first set at vertex 6,200, so the
  // inherited vertices span the list's pieces; and long lists called between glBegin and
  // glEnd.
  for (GLuint m = 0; m < 10; ++m) {
    if (kLongModes[m] == GL_QUADS) continue;
    const float x0 = (0.02f + 0.2f * static_cast<float>(m % 5)) * w, y0 = (0.05f + 0.32f * static_cast<float>(m / 5)) * h;
    L.define(230 + m, [=] { long_primitive(kLongModes[m], 6500, x0, y0, 0.15f * h, false, 6200); });
    glColor3f(0.2f, 0.3f * static_cast<float>(m % 3), 1.0f);
    L.call(230 + m);
  }
  L.define(242, [=] { grid_triangles(40, 30, 0.4f * w, 0.72f * h, 0.15f * h, false, 6500); });
  glColor3f(0.9f, 0.9f, 0.2f);
  L.call(242);
  L.define(240, [=] { long_primitive(GL_TRIANGLE_FAN, 6500, 0.8f * w, 0.75f * h, 0.15f * h, false); });
  L.define(241, [=] { long_primitive(GL_TRIANGLES, 6500, 0.6f * w, 0.75f * h, 0.15f * h, true); });
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(0.75f * w, 0.7f * h);
  L.call(240);
  glEnd();
  glBegin(GL_TRIANGLES);
  L.call(241);
  glEnd();

  // glBegin in list 210; list 212 adds a vertex, calls list 211 for the second, sets
  // the edge flag of the third and ends the polygon.
  L.define(210, [&] { glBegin(GL_POLYGON); }, true);
  L.define(211, [&] {
    glVertex2f(0.09f * w, 0.2f * h);
    glColor3f(1.0f, 1.0f, 0.0f);
  }, true);
  L.define(212, [&] {
    glVertex2f(0.18f * w, 0.0f);
    L.call(211);
    glEdgeFlag(GL_FALSE);
    glVertex2f(0.0f, 0.0f);
    glEdgeFlag(GL_TRUE);
    glEnd();
  }, true);
  for (int i = 0; i < 4; ++i) {
    glLoadIdentity();
    glTranslatef(0.02f * w + 0.24f * w * static_cast<float>(i), 0.72f * h, 0.0f);
    glColor3f(0.3f * static_cast<float>(i), 0.5f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, i % 2 ? GL_LINE : GL_FILL);
    L.call(210);
    L.call(212);
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glLoadIdentity();
}

namespace {

// A latitude-longitude sphere, one triangle strip per band; `hue` gives every vertex a
// colour too (for colour material).
void list_sphere(float r, int slices, int stacks, bool hue) {
  for (int j = 0; j < stacks; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      for (int k = 1; k >= 0; --k) {
        const float phi = 3.14159265f * static_cast<float>(j + k) / static_cast<float>(stacks) - 1.5707963f;
        const float theta = 6.2831853f * static_cast<float>(i) / static_cast<float>(slices);
        const float nx = std::cos(phi) * std::cos(theta), ny = std::sin(phi), nz = std::cos(phi) * std::sin(theta);
        if (hue) hue_color(static_cast<float>(i) / static_cast<float>(slices) + 0.3f * ny);
        glNormal3f(nx, ny, nz);
        glVertex3f(r * nx, r * ny, r * nz);
      }
    }
    glEnd();
  }
}

}  // namespace

MGL_SCENE(lists_lighting, "Lights, light model, materials (also inside glBegin/glEnd), colour material and normals in lists") {
  Lists L(p);
  const double aspect = static_cast<double>(p.width) / static_cast<double>(p.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  clear_to(0.05f, 0.05f, 0.1f);
  glEnable(GL_DEPTH_TEST);
  L.define(300, [] {
    const GLfloat pos[4] = {1.5f, 2.0f, 2.5f, 1.0f}, amb[4] = {0.1f, 0.1f, 0.1f, 1.0f};
    const GLfloat spec[4] = {0.9f, 0.9f, 0.8f, 1.0f}, model_amb[4] = {0.15f, 0.1f, 0.1f, 1.0f};
    const GLint diffuse_i[4] = {0x7FFFFFFF, 0x5FFFFFFF, 0x3FFFFFFF, 0x7FFFFFFF};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightiv(GL_LIGHT0, GL_DIFFUSE, diffuse_i);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMateriali(GL_FRONT_AND_BACK, GL_SHININESS, 30);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  });
  L.define(301, [] {
    glEnable(GL_COLOR_MATERIAL);
    list_sphere(0.45f, 24, 12, true);
    glDisable(GL_COLOR_MATERIAL);  // the diffuse material keeps the last colour
  });
  // glMaterial between glBegin and glEnd, and secondary colours under GL_COLOR_SUM.
  L.define(302, [] {
    const GLfloat red[4] = {0.9f, 0.1f, 0.1f, 1.0f}, blue[4] = {0.1f, 0.2f, 0.9f, 1.0f};
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 8; ++t) {
      const float a0 = 0.785398f * static_cast<float>(t), a1 = a0 + 0.785398f;
      glMaterialfv(GL_FRONT, GL_DIFFUSE, t % 2 ? red : blue);
      glNormal3f(0.0f, 0.0f, 1.0f);
      glVertex3f(0.0f, 0.0f, 0.0f);
      glNormal3f(std::cos(a0) * 0.6f, std::sin(a0) * 0.6f, 0.8f);
      glVertex3f(0.5f * std::cos(a0), 0.5f * std::sin(a0), 0.0f);
      glNormal3b(static_cast<GLbyte>(std::cos(a1) * 76.0f), static_cast<GLbyte>(std::sin(a1) * 76.0f), 101);
      glVertex3f(0.5f * std::cos(a1), 0.5f * std::sin(a1), 0.0f);
    }
    glEnd();
  });
  L.define(303, [] {
    glDisable(GL_LIGHTING);
    glEnable(GL_COLOR_SUM);
    glBegin(GL_QUADS);
    glColor3f(0.3f, 0.1f, 0.1f);
    glSecondaryColor3f(0.0f, 0.4f, 0.1f);
    glVertex3f(-0.4f, -0.4f, 0.0f);
    glVertex3f(0.4f, -0.4f, 0.0f);
    glSecondaryColor3ub(20, 40, 200);
    glVertex3f(0.4f, 0.4f, 0.0f);
    glVertex3f(-0.4f, 0.4f, 0.0f);
    glEnd();
    glDisable(GL_COLOR_SUM);
    glEnable(GL_LIGHTING);
  });
  L.call(300);
  const float spots[4][2] = {{-0.55f, 0.3f}, {0.55f, 0.3f}, {-0.55f, -0.35f}, {0.55f, -0.35f}};
  for (int i = 0; i < 4; ++i) {
    glLoadIdentity();
    glTranslatef(spots[i][0], spots[i][1], -3.0f);
    glRotatef(20.0f * static_cast<float>(i), 1.0f, 0.3f, 0.0f);
    if (i == 0) L.call(301);
    if (i == 1) list_sphere(0.45f, 24, 12, false);  // lit with the material list 301 left
    if (i == 2) L.call(302);
    if (i == 3) L.call(303);
  }
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
}


// Compiled primitives longer than immediate mode's pieces, in every mode: coloured per
// vertex, and without colour (every vertex takes the current colour, which changes
// between calls; a fan's centre is in every piece), smooth and flat, and called between
// glBegin and glEnd of the same mode (the list's glBegin fails, its vertices join).
// Not line loops and quads: Mesa 22.3 draws long ones differently in its lists than
// directly (a line loop's closing; quads split along the other diagonal, which lists_split
// holds to Mesa's lists) and long flat quads differently
// from miniGL; they are in lists_mesa_departs, where miniGL's lists are held to its
// direct calls only.
MGL_SCENE(lists_long, "Primitives of thousands of vertices in lists, per-vertex and inherited colours, smooth and flat") {
  Lists L(p);
  pixel_projection(p.width, p.height);
  clear_to(0.05f, 0.05f, 0.05f);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  const float size = std::min(0.12f * w, 0.23f * h);
  const auto skip = [](GLuint m) { return kLongModes[m] == GL_LINE_LOOP || kLongModes[m] == GL_QUADS; };
  for (GLuint m = 0, column = 0; m < 10; ++m) {
    if (skip(m)) continue;
    const float x0 = (0.005f + 0.124f * static_cast<float>(column++)) * w, y0 = 0.01f * h;
    L.define(500 + m, [=] { long_primitive(kLongModes[m], 6500, x0, y0, size, true); });
    L.define(520 + m, [=] { long_primitive(kLongModes[m], 6500, x0, 0.0f, size, false); });
  }
  for (GLuint m = 0; m < 10; ++m)
    if (!skip(m)) L.call(500 + m);
  for (int row = 1; row < 4; ++row) {
    glLoadIdentity();
    glTranslatef(0.0f, (0.01f + 0.24f * static_cast<float>(row)) * h, 0.0f);
    if (row == 3) glShadeModel(GL_FLAT);
    for (GLuint m = 0; m < 10; ++m) {
      if (skip(m)) continue;
      glColor3f(0.3f * static_cast<float>(row), 1.0f - 0.1f * static_cast<float>(m), 0.5f);
      L.call(row == 2 ? 520 + m : 500 + m);
      if (row == 1) L.call(520 + m);
    }
    glShadeModel(GL_SMOOTH);
  }
  // Meshes whose vertices repeat, 7,200 vertices of 1,281 distinct: coloured per grid
  // vertex, and without colour (smooth, then flat).
  glLoadIdentity();
  L.define(540, [=] { grid_triangles(40, 30, 0.0f, 0.0f, size, true); });
  L.define(541, [=] { grid_triangles(40, 30, 0.0f, 0.0f, size, false); });
  // Over the last column's polygons.
  for (int row = 0; row < 4; ++row) {
    glColor3f(0.2f * static_cast<float>(row), 0.7f, 0.3f);
    if (row == 3) glShadeModel(GL_FLAT);
    glLoadIdentity();
    glTranslatef(0.997f * w - size, (0.01f + 0.24f * static_cast<float>(row)) * h, 0.0f);
    L.call(row % 2 ? 541 : 540);
  }
  glShadeModel(GL_SMOOTH);
  glLoadIdentity();
}

// glDrawArrays, glDrawElements and glArrayElement in lists (§ 5.4): the arrays are read
// when the list is compiled, so changing them afterwards changes nothing the list draws.
// Directly, the same draws are made from a copy of the arrays as they were.
MGL_SCENE(lists_arrays, "Every array draw (and glArrayElement) compiled into lists, arrays changed afterwards") {
  Lists L(p);
  pixel_projection(p.width, p.height);
  clear_to(0.05f, 0.1f, 0.05f);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  std::vector<GLfloat> pos, col;
  Rng rng(11);
  for (int k = 0; k < 30; ++k) {
    pos.push_back(rng.range(0.05f, 0.95f) * w);
    pos.push_back(rng.range(0.05f, 0.95f) * h);
    for (int c = 0; c < 4; ++c) col.push_back(rng.uniform());
  }
  static const GLushort elements[12] = {0, 1, 2, 5, 4, 3, 9, 10, 11, 29, 28, 27};
  const std::vector<GLfloat> pos0 = pos, col0 = col;
  glVertexPointer(2, GL_FLOAT, 0, pos.data());
  glColorPointer(4, GL_FLOAT, 0, col.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  L.define(400, [] {
    glDrawArrays(GL_TRIANGLES, 12, 9);
    glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_SHORT, elements);
    glBegin(GL_LINE_STRIP);
    for (int k = 20; k < 27; ++k) glArrayElement(k);
    glEnd();
    // The other array draws compile as the glDrawArrays and glDrawElements they make.
    static const GLubyte range[6] = {13, 14, 15, 16, 17, 18};
    glDrawRangeElements(GL_TRIANGLE_STRIP, 13, 18, 6, GL_UNSIGNED_BYTE, range);
    static const GLint firsts[3] = {0, 3, 24};
    static const GLsizei counts[3] = {3, 0, 6};
    glMultiDrawArrays(GL_LINE_LOOP, firsts, counts, 3);
    static const GLuint a[4] = {1, 7, 13, 19}, b[3] = {28, 2, 9};
    static const GLvoid* multi[2] = {a, b};
    static const GLsizei multi_counts[2] = {4, 3};
    glMultiDrawElements(GL_TRIANGLE_FAN, multi_counts, GL_UNSIGNED_INT, multi, 2);
  });
  // Later changes to the arrays: the list keeps what it read, direct calls use a copy.
  for (GLfloat& x : pos) x = 0.5f * w;
  for (GLfloat& c : col) c = 1.0f;
  if (!L.through_lists()) {
    glVertexPointer(2, GL_FLOAT, 0, pos0.data());
    glColorPointer(4, GL_FLOAT, 0, col0.data());
  }
  L.call(400);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glVertexPointer(4, GL_FLOAT, 0, nullptr);
  glColorPointer(4, GL_FLOAT, 0, nullptr);
}

// How Mesa's lists split what they draw (tests/render/list_test.cpp, "lists_split"):
// one way of issuing four-sided primitives per case (seed >> 2; 0: every case), each
// with a colour per vertex and a depth slope per vertex, so that the diagonal a quad is
// split along shows in colour and depth. Seed bit 0 draws through a list.
MGL_SCENE(lists_split, "Quads, quad strips, polygons, array draws and glRect in lists, smooth and lit, by case") {
  Lists L(p);
  const unsigned only = p.seed >> 2;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  clear_to(0.05f, 0.05f, 0.1f);
  glEnable(GL_DEPTH_TEST);
  Rng rng(29);
  // Four non-planar, convex-looking quads per cell, corners jittered.
  std::vector<GLfloat> pos, col;
  for (int q = 0; q < 4; ++q) {
    const float x0 = -0.9f + 0.45f * static_cast<float>(q % 2), y0 = -0.9f + 0.45f * static_cast<float>(q / 2);
    const float c[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const auto& k : c) {
      pos.push_back(x0 + 0.4f * k[0] + rng.range(-0.06f, 0.06f));
      pos.push_back(y0 + 0.4f * k[1] + rng.range(-0.06f, 0.06f));
      pos.push_back(rng.range(-0.4f, 0.4f));
      for (int ch = 0; ch < 3; ++ch) col.push_back(rng.uniform());
      col.push_back(1.0f);
    }
  }
  static const GLushort order[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  const auto cell = [&](unsigned k) {
    glLoadIdentity();
    glTranslatef(-1.0f + 1.0f * static_cast<float>((k - 1) % 3), 1.05f - 1.0f * static_cast<float>((k - 1) / 3), -3.0f);
    glRotatef(25.0f, 1.0f, 0.4f, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f);
  };
  const auto quad_vertices = [&](int first, int count) {
    for (int v = first; v < first + count; ++v) {
      glColor4fv(&col[4 * static_cast<std::size_t>(v)]);
      glVertex3fv(&pos[3 * static_cast<std::size_t>(v)]);
    }
  };
  // 1: glBegin(GL_QUADS); 2: GL_QUAD_STRIP over the same corners; 3: one GL_POLYGON per
  // quad; 4: glDrawArrays(GL_QUADS); 5: glDrawElements(GL_QUADS); 6: glRect under fog
  // (the eye distance differs per corner); 7: GL_QUADS flat-shaded and lit with a local
  // light (each corner's colour its own); 8: GL_QUADS whose colour is first set after
  // vertices that take the current one: after the first vertex (Mesa replays such a list
  // as immediate-mode calls) and after the first quad (it does not).
  // (glRect lit and flat under a local viewer differs by its provoking vertex:
  // finding_rect_flat_lit, expected-differences.txt rect-flat-provoking-vertex.)
  const std::function<void()> cases[8] = {
      [&] {
        glBegin(GL_QUADS);
        quad_vertices(0, 16);
        glEnd();
      },
      [&] {
        glBegin(GL_QUAD_STRIP);
        for (int q = 0; q < 4; ++q) {
          quad_vertices(4 * q + 0, 2);
          // Corners 3, 2 of each quad: the strip's second pair.
          glColor4fv(&col[4 * static_cast<std::size_t>(4 * q + 3)]);
          glVertex3fv(&pos[3 * static_cast<std::size_t>(4 * q + 3)]);
          glColor4fv(&col[4 * static_cast<std::size_t>(4 * q + 2)]);
          glVertex3fv(&pos[3 * static_cast<std::size_t>(4 * q + 2)]);
        }
        glEnd();
      },
      [&] {
        for (int q = 0; q < 4; ++q) {
          glBegin(GL_POLYGON);
          quad_vertices(4 * q, 4);
          glEnd();
        }
      },
      [&] {
        glVertexPointer(3, GL_FLOAT, 0, pos.data());
        glColorPointer(4, GL_FLOAT, 0, col.data());
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawArrays(GL_QUADS, 0, 16);
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
      },
      [&] {
        glVertexPointer(3, GL_FLOAT, 0, pos.data());
        glColorPointer(4, GL_FLOAT, 0, col.data());
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawElements(GL_QUADS, 16, GL_UNSIGNED_SHORT, order);
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
      },
      [&] {
        const GLfloat fog[4] = {0.7f, 0.6f, 0.9f, 1.0f};
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 2.0f);
        glFogf(GL_FOG_END, 4.5f);
        glFogfv(GL_FOG_COLOR, fog);
        glEnable(GL_FOG);
        glColor3f(0.9f, 0.3f, 0.1f);
        glRotatef(50.0f, 0.2f, 1.0f, 0.0f);
        glRectf(-0.9f, -0.9f, 0.9f, 0.8f);
        glDisable(GL_FOG);
      },
      [&] {
        const GLfloat light[4] = {0.2f, 0.1f, 0.6f, 1.0f};
        glShadeModel(GL_FLAT);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, light);
        glBegin(GL_QUADS);
        for (int v = 0; v < 16; ++v) {
          glNormal3f(pos[3 * static_cast<std::size_t>(v)], pos[3 * static_cast<std::size_t>(v) + 1], 1.0f);
          glVertex3fv(&pos[3 * static_cast<std::size_t>(v)]);
        }
        glEnd();
        glDisable(GL_LIGHTING);
        glShadeModel(GL_SMOOTH);
      },
      [&] {
        glColor3f(0.9f, 0.8f, 0.1f);
        glBegin(GL_QUADS);
        glVertex3fv(&pos[0]);
        quad_vertices(1, 7);
        glEnd();
        glBegin(GL_QUADS);
        for (int v = 8; v < 12; ++v) glVertex3fv(&pos[3 * static_cast<std::size_t>(v)]);
        glSecondaryColor3f(0.1f, 0.2f, 0.3f);  // the secondary colour is first set here
        glEnd();
      },
  };
  for (unsigned k = 1; k <= 8; ++k) {
    if (only != 0 && only != k) continue;
    L.define(600 + k, cases[k - 1]);
    cell(k);
    L.call(600 + k);
  }
  // 9: 6,500 quads' vertices, coloured per vertex, and without colour until vertex 6,200.
  if (only == 0 || only == 9) {
    L.define(630, [] { long_primitive(GL_QUADS, 6500, -0.5f, -0.5f, 1.0f, true); });
    L.define(631, [] { long_primitive(GL_QUADS, 6500, -0.5f, -0.5f, 1.0f, false, 6200); });
    cell(9);
    L.call(630);
    glTranslatef(0.0f, 0.0f, 0.3f);
    glColor3f(0.2f, 0.5f, 0.9f);
    L.call(631);
  }
  // Case 8's second primitive: quads after a whole quad without colour.
  if (only == 0 || only == 8) {
    L.define(620, [&] {
      glBegin(GL_QUADS);
      for (int v = 12; v < 16; ++v) glVertex3fv(&pos[3 * static_cast<std::size_t>(v)]);
      quad_vertices(4, 8);
      glEnd();
    });
    cell(8);
    glColor3f(0.2f, 0.5f, 0.9f);
    L.call(620);
  }
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
}
