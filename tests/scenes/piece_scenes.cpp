// Long lit draws through the array paths (GL 1.5 § 2.8-2.9, § 2.14): each draw is longer
// than a piece of the vertex path (api/draw_arrays.cpp), so strips and fans carry their
// shared vertices across pieces, and the indexed draws reuse every vertex many times,
// name elements past the end of the buffer (read as zero) and, in one draw, an index so
// far out that the index list goes the way of glDrawArrays. Lit, with GL_COLOR_MATERIAL
// following the colour array, two-sided, positional and directional lights, some
// vertices outside the view volume: an indexed vertex is lit and projected once, and
// must come out exactly as when it is given once per use through glBegin/glEnd.
#define GL_GLEXT_PROTOTYPES  // Mesa's side: the GL 1.5 prototypes of glext.h
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace {

constexpr int kCols = 60, kRows = 60;
constexpr int kGridVertices = (kCols + 1) * (kRows + 1);
// Indices at and past kGridVertices name elements past the end of the arrays' buffer.
constexpr GLuint kPastEnd = kGridVertices + 7;
constexpr GLuint kFarOut = 0xFFFFFF00u;

struct Grid {
  std::vector<float> position, normal, color;  // xyz, xyz, rgba per grid vertex
};

Grid make_grid(unsigned seed) {
  Grid g;
  Rng rng(seed + 5);
  for (int j = 0; j <= kRows; ++j)
    for (int i = 0; i <= kCols; ++i) {
      // A bumpy sheet a little wider than the view volume in x and deeper in z.
      const float x = -1.15f + 2.3f * static_cast<float>(i) / kCols, y = -1.0f + 2.0f * static_cast<float>(j) / kRows;
      const float z = 0.9f * std::sin(3.0f * x) * std::cos(2.0f * y) + 0.3f * rng.uniform();
      g.position.insert(g.position.end(), {x, y, z});
      g.normal.insert(g.normal.end(), {-2.7f * std::cos(3.0f * x) * std::cos(2.0f * y),
                                       1.8f * std::sin(3.0f * x) * std::sin(2.0f * y), 1.0f + rng.uniform()});
      g.color.insert(g.color.end(), {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()});
    }
  return g;
}

GLuint at(int i, int j) { return static_cast<GLuint>(j * (kCols + 1) + i); }

struct Draw {
  GLenum mode;
  std::vector<GLuint> indices;
};

// The draws: each index list longer than a piece (6120 vertices) but the loop's.
std::vector<Draw> make_draws() {
  std::vector<Draw> d;
  std::vector<GLuint> cells, zigzag, fan, boundary;
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kCols; ++i) cells.insert(cells.end(), {at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  for (int j = 0; j < kRows; ++j) {
    // Row by row, joined by repeated vertices (degenerate triangles and quads).
    if (j > 0) zigzag.insert(zigzag.end(), {at(kCols, j), at(0, j)});
    for (int i = 0; i <= kCols; ++i) zigzag.insert(zigzag.end(), {at(i, j), at(i, j + 1)});
  }
  for (int i = 0; i < kCols; ++i) boundary.push_back(at(i, 0));
  for (int j = 0; j < kRows; ++j) boundary.push_back(at(kCols, j));
  for (int i = kCols; i > 0; --i) boundary.push_back(at(i, kRows));
  for (int j = kRows; j > 0; --j) boundary.push_back(at(0, j));
  fan.push_back(at(kCols / 2, kRows / 2));
  for (int turn = 0; turn < 27; ++turn) fan.insert(fan.end(), boundary.begin(), boundary.end());
  // Some indices past the end of the buffer, within reach of the indexed path.
  std::vector<GLuint> holed = cells;
  for (std::size_t k = 50; k < holed.size(); k += 101) holed[k] = kPastEnd + static_cast<GLuint>(k % 13);
  d.push_back({GL_TRIANGLES, holed});
  d.push_back({GL_TRIANGLE_STRIP, zigzag});
  d.push_back({GL_QUAD_STRIP, zigzag});
  d.push_back({GL_TRIANGLE_FAN, fan});
  d.push_back({GL_LINE_STRIP, zigzag});
  d.push_back({GL_LINES, std::vector<GLuint>(cells.begin(), cells.begin() + 8000)});
  d.push_back({GL_POINTS, std::vector<GLuint>(zigzag.begin(), zigzag.begin() + 6500)});
  d.push_back({GL_POLYGON, boundary});
  d.push_back({GL_LINE_LOOP, boundary});
  // One index far past the end: the list is drawn one vertex per index.
  std::vector<GLuint> far = std::vector<GLuint>(cells.begin(), cells.begin() + 7002);
  far[3001] = kFarOut;
  d.push_back({GL_TRIANGLES, far});
  return d;
}

// Each draw in its own part of the window (a 5x2 grid of viewports), lit.
void piece_state(const mgl::harness::SceneParams& p, int k) {
  const int cw = p.width / 5, ch = p.height / 2;
  glViewport((k % 5) * cw, (k / 5) * ch, cw, ch);
  if (k > 0) return;
  clear_to(0.1f, 0.1f, 0.2f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(20.0f, 1.0f, 0.3f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(p.seed % 2 ? GL_SMOOTH : GL_FLAT);  // odd seeds smooth, even flat
  glPointSize(2.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  const GLfloat positional[4] = {0.5f, 0.8f, 1.5f, 1.0f}, directional[4] = {-0.4f, 0.2f, 1.0f, 0.0f};
  const GLfloat white[4] = {0.9f, 0.85f, 0.8f, 1.0f}, blue[4] = {0.2f, 0.3f, 0.9f, 1.0f};
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, positional);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT1, GL_POSITION, directional);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
  const GLfloat spec[4] = {0.7f, 0.7f, 0.7f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
}

}  // namespace

MGL_SCENE(arrays_pieces_immediate, "Long lit strips, fans, loops and lists through glBegin/glEnd (reference)") {
  const Grid g = make_grid(p.seed);
  const std::vector<Draw> draws = make_draws();
  for (std::size_t k = 0; k < draws.size(); ++k) {
    piece_state(p, static_cast<int>(k));
    glBegin(draws[k].mode);
    for (GLuint i : draws[k].indices) {
      if (i < static_cast<GLuint>(kGridVertices)) {
        glColor4fv(&g.color[i * 4]);
        glNormal3fv(&g.normal[i * 3]);
        glVertex3fv(&g.position[i * 3]);
      } else {
        // An element past the end of a buffer reads as zero in every component.
        glColor4f(0.0f, 0.0f, 0.0f, 0.0f);
        glNormal3f(0.0f, 0.0f, 0.0f);
        glVertex4f(0.0f, 0.0f, 0.0f, 0.0f);
      }
    }
    glEnd();
  }
}

MGL_SCENE(arrays_pieces_elements, "Long lit strips, fans, loops and lists through glDrawElements from buffer objects") {
  const Grid g = make_grid(p.seed);
  const std::vector<Draw> draws = make_draws();
  GLuint b[4];
  glGenBuffers(4, b);
  const auto upload = [](GLuint buffer, const std::vector<float>& v) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  };
  upload(b[0], g.position);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  upload(b[1], g.normal);
  glNormalPointer(GL_FLOAT, 0, nullptr);
  upload(b[2], g.color);
  glColorPointer(4, GL_FLOAT, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[3]);
  for (std::size_t k = 0; k < draws.size(); ++k) {
    piece_state(p, static_cast<int>(k));
    const std::vector<GLuint>& idx = draws[k].indices;
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(GLuint)), idx.data(),
                 GL_STATIC_DRAW);
    glDrawElements(draws[k].mode, static_cast<GLsizei>(idx.size()), GL_UNSIGNED_INT, nullptr);
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDeleteBuffers(4, b);
}

MGL_SCENE(arrays_pieces_draw_arrays, "Long lit strips, fans, loops and lists through glDrawArrays, one element per index") {
  const Grid g = make_grid(p.seed);
  const std::vector<Draw> draws = make_draws();
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  for (std::size_t k = 0; k < draws.size(); ++k) {
    piece_state(p, static_cast<int>(k));
    std::vector<float> position, normal, color;  // positions as xyzw: past the end is (0, 0, 0, 0)
    for (GLuint i : draws[k].indices) {
      const bool in = i < static_cast<GLuint>(kGridVertices);
      for (int c = 0; c < 3; ++c) position.push_back(in ? g.position[i * 3 + c] : 0.0f);
      for (int c = 0; c < 3; ++c) normal.push_back(in ? g.normal[i * 3 + c] : 0.0f);
      for (int c = 0; c < 4; ++c) color.push_back(in ? g.color[i * 4 + c] : 0.0f);
      position.push_back(in ? 1.0f : 0.0f);
    }
    glVertexPointer(4, GL_FLOAT, 0, position.data());
    glNormalPointer(GL_FLOAT, 0, normal.data());
    glColorPointer(4, GL_FLOAT, 0, color.data());
    glDrawArrays(draws[k].mode, 0, static_cast<GLsizei>(draws[k].indices.size()));
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
}

// Attributes first given between glBegin and glEnd after some vertices (GL 1.5 § 2.7:
// the earlier vertices have the value current at glBegin), in draws longer than a piece
// of the vertex path, lit and unlit, through merged glBegin/glEnd pairs and display
// lists compiled under other current values. The vertex path stores an attribute once
// while it does not vary (state/vertex_batch.hpp); the reference scene gives every vertex
// every attribute through enabled arrays, so a constant applied to the wrong vertices
// shows as a difference against it (and against Mesa).
namespace {

struct AttributeDraw {
  GLenum mode;
  bool lit, outline, merged_pairs, in_list;
  // The first vertex each command is called for (from there on, for every vertex);
  // kNever: not called in the draw.
  std::size_t color, secondary, normal, edge;
};
constexpr std::size_t kNever = ~std::size_t{0};

const AttributeDraw kAttributeDraws[] = {
    {GL_TRIANGLES, false, false, false, false, 1500, 2600, kNever, kNever},
    {GL_TRIANGLES, false, true, false, false, 1100, kNever, kNever, 2000},
    {GL_TRIANGLE_STRIP, true, false, false, false, 2100, kNever, 1100, kNever},
    {GL_TRIANGLES, true, false, true, false, 2898, kNever, 1299, kNever},  // first set between glEnd and glBegin
    {GL_TRIANGLE_STRIP, true, false, false, true, 1021, kNever, 2500, kNever},
    {GL_TRIANGLES, false, true, false, true, 3000, 1700, kNever, 2040},
};
constexpr int kAttributeDrawCount = 6;

// The draw's positions: a 40x30 grid of cells, as independent triangles or as one strip
// of rows joined by repeated vertices.
std::vector<float> attribute_positions(GLenum mode) {
  constexpr int cols = 40, rows = 30;
  const auto at = [](std::vector<float>& out, int i, int j) {
    const float x = -0.95f + 1.9f * static_cast<float>(i) / cols, y = -0.95f + 1.9f * static_cast<float>(j) / rows;
    out.insert(out.end(), {x, y, 0.4f * x * y});
  };
  std::vector<float> p;
  for (int j = 0; j < rows; ++j) {
    if (mode == GL_TRIANGLE_STRIP) {
      if (j > 0) at(p, cols, j), at(p, 0, j);
      for (int i = 0; i <= cols; ++i) at(p, i, j), at(p, i, j + 1);
      continue;
    }
    for (int i = 0; i < cols; ++i) {
      at(p, i, j), at(p, i + 1, j), at(p, i, j + 1);
      at(p, i + 1, j), at(p, i + 1, j + 1), at(p, i, j + 1);
    }
  }
  return p;
}

// The value vertex v is given by its command, and the current values at glBegin.
void attribute_color(std::size_t v, float* c) {
  const float f = static_cast<float>(v);
  c[0] = 0.5f + 0.5f * std::sin(0.37f * f), c[1] = 0.5f + 0.5f * std::cos(0.11f * f), c[2] = std::fmod(0.013f * f, 1.0f),
  c[3] = 1.0f;
}
void attribute_secondary(std::size_t v, float* c) {
  const float f = static_cast<float>(v);
  c[0] = 0.3f + 0.3f * std::cos(0.21f * f), c[1] = 0.2f, c[2] = 0.3f + 0.3f * std::sin(0.05f * f);
}
void attribute_normal(std::size_t v, float* n) {
  const float f = static_cast<float>(v);
  n[0] = std::sin(0.05f * f), n[1] = std::cos(0.07f * f), n[2] = 1.0f;
}
GLboolean attribute_edge(std::size_t v) { return (v / 3 + v) % 3 != 0 ? GL_TRUE : GL_FALSE; }
constexpr float kInitialColor[4] = {0.9f, 0.4f, 0.1f, 1.0f}, kInitialSecondary[3] = {0.1f, 0.5f, 0.2f};
constexpr float kInitialNormal[3] = {0.3f, -0.2f, 0.9f};

void attribute_state(const mgl::harness::SceneParams& p, int k, const AttributeDraw& d) {
  const int cw = p.width / 3, ch = p.height / 2;
  glViewport((k % 3) * cw, (k / 3) * ch, cw, ch);
  if (k == 0) {
    clear_to(0.1f, 0.1f, 0.2f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
    glEnable(GL_COLOR_SUM);
    const GLfloat position[4] = {0.5f, 0.8f, 1.5f, 1.0f}, white[4] = {0.9f, 0.85f, 0.8f, 1.0f};
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
  }
  if (d.lit)
    glEnable(GL_LIGHTING);
  else
    glDisable(GL_LIGHTING);
  glPolygonMode(GL_FRONT_AND_BACK, d.outline ? GL_LINE : GL_FILL);
}

void attribute_initial_values() {
  glColor4fv(kInitialColor);
  glSecondaryColor3fv(kInitialSecondary);
  glNormal3fv(kInitialNormal);
  glEdgeFlag(GL_TRUE);
}

// The draw through glBegin/glEnd, the commands called from their first vertex on.
void attribute_draw_immediate(const AttributeDraw& d) {
  const std::vector<float> pos = attribute_positions(d.mode);
  const std::size_t n = pos.size() / 3;
  glBegin(d.mode);
  for (std::size_t v = 0; v < n; ++v) {
    // Merged pairs: a triangle's own glBegin/glEnd, the commands before its first vertex
    // between the previous glEnd and its glBegin.
    const bool opens = d.merged_pairs && v % 3 == 0 && v > 0;
    float a[4];
    if (v >= d.color) attribute_color(v, a), glColor4fv(a);
    if (v >= d.secondary) attribute_secondary(v, a), glSecondaryColor3fv(a);
    if (v >= d.normal) attribute_normal(v, a), glNormal3fv(a);
    if (v >= d.edge) glEdgeFlag(attribute_edge(v));
    if (opens) glBegin(d.mode);
    glVertex3fv(&pos[v * 3]);
    if (d.merged_pairs && v % 3 == 2) glEnd();
  }
  if (!d.merged_pairs) glEnd();
}

}  // namespace

MGL_SCENE(attributes_first_set_late, "Colours, secondary colours, normals and edge flags first set after some vertices of long draws") {
  for (int k = 0; k < kAttributeDrawCount; ++k) {
    const AttributeDraw& d = kAttributeDraws[k];
    attribute_state(p, k, d);
    if (d.in_list && p.seed % 2 == 0) {
      // Even seeds: compiled under other current values than those the list runs with;
      // the leading vertices take the values current at execution. (Mesa's lists depart
      // from its direct calls here: tests/render/expected-differences.txt,
      // lists-where-mesa-departs. Odd seeds make the same calls directly.)
      glColor4f(0.0f, 1.0f, 1.0f, 0.5f);
      glNormal3f(-1.0f, 0.0f, 0.2f);
      const GLuint list = glGenLists(1);
      glNewList(list, GL_COMPILE);
      attribute_draw_immediate(d);
      glEndList();
      attribute_initial_values();
      glCallList(list);
      glDeleteLists(list, 1);
    } else {
      attribute_initial_values();
      attribute_draw_immediate(d);
    }
  }
}

MGL_SCENE(attributes_first_set_late_arrays, "attributes_first_set_late with every attribute of every vertex from an array (reference)") {
  for (int k = 0; k < kAttributeDrawCount; ++k) {
    const AttributeDraw& d = kAttributeDraws[k];
    attribute_state(p, k, d);
    const std::vector<float> pos = attribute_positions(d.mode);
    const std::size_t n = pos.size() / 3;
    std::vector<float> color(n * 4), secondary(n * 3), normal(n * 3);
    std::vector<GLboolean> edge(n);
    for (std::size_t v = 0; v < n; ++v) {
      if (v >= d.color) attribute_color(v, &color[v * 4]);
      else std::copy(kInitialColor, kInitialColor + 4, &color[v * 4]);
      if (v >= d.secondary) attribute_secondary(v, &secondary[v * 3]);
      else std::copy(kInitialSecondary, kInitialSecondary + 3, &secondary[v * 3]);
      if (v >= d.normal) attribute_normal(v, &normal[v * 3]);
      else std::copy(kInitialNormal, kInitialNormal + 3, &normal[v * 3]);
      edge[v] = v >= d.edge ? attribute_edge(v) : GL_TRUE;
    }
    glVertexPointer(3, GL_FLOAT, 0, pos.data());
    glColorPointer(4, GL_FLOAT, 0, color.data());
    glSecondaryColorPointer(3, GL_FLOAT, 0, secondary.data());
    glNormalPointer(GL_FLOAT, 0, normal.data());
    glEdgeFlagPointer(0, edge.data());
    for (GLenum a : {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_EDGE_FLAG_ARRAY})
      glEnableClientState(a);
    glDrawArrays(d.mode, 0, static_cast<GLsizei>(n));
    for (GLenum a : {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_EDGE_FLAG_ARRAY})
      glDisableClientState(a);
  }
}
