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
