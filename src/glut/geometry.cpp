// GLUT's shapes, drawn as freeglut 3.4 draws them on GL 1.1 (fg_geometry.c): vertex and
// normal arrays, glDrawArrays/glDrawElements per face, strip or loop, in freeglut's vertex
// order and with its normals and float arithmetic, so that the pictures agree with a
// freeglut program's. The client arrays are left disabled afterwards, as freeglut leaves
// them.
#include "glut_internal.hpp"

#include <cmath>
#include <cstdlib>
#include <vector>

namespace miniglut {
namespace {

struct Polyhedron {
  const float *vertices, *normals;
  const unsigned char *faces;
  int face_count, edges_per_face;
};
#include "polyhedra_data.inc"

constexpr float cube_vertices[] = {.5f, .5f, .5f,  -.5f, .5f, .5f,  -.5f, -.5f, .5f,  .5f, -.5f, .5f,
                                   .5f, -.5f, -.5f, .5f, .5f, -.5f, -.5f, .5f, -.5f, -.5f, -.5f, -.5f};
constexpr float cube_normals[] = {0, 0, 1, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 0, 0, -1};
constexpr unsigned char cube_faces[] = {0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5};
constexpr Polyhedron cube = {cube_vertices, cube_normals, cube_faces, 6, 4};

} // namespace

void draw_wire(const Floats &v, const Floats &n, const Indices *idx, int parts, int per_part, GLenum mode,
               const Indices *idx2, int parts2, int per_part2) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, v.data());
  glNormalPointer(GL_FLOAT, 0, n.data());
  for (int i = 0; i < parts; ++i) {
    if (!idx)
      glDrawArrays(mode, i * per_part, per_part);
    else
      glDrawElements(mode, per_part, GL_UNSIGNED_SHORT, idx->data() + i * per_part);
  }
  for (int i = 0; idx2 && i < parts2; ++i)
    glDrawElements(GL_LINE_LOOP, per_part2, GL_UNSIGNED_SHORT, idx2->data() + i * per_part2);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
}

// Without indices: separate triangles. With one part: indexed triangles; with several:
// one indexed strip per part.
void draw_solid(const Floats &v, const Floats &n, int vertex_count, const Indices *idx, int parts, int per_part,
                const Floats *texcoords) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, v.data());
  glNormalPointer(GL_FLOAT, 0, n.data());
  if (texcoords) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, texcoords->data());
  }
  if (!idx)
    glDrawArrays(GL_TRIANGLES, 0, vertex_count);
  else if (parts > 1)
    for (int i = 0; i < parts; ++i)
      glDrawElements(GL_TRIANGLE_STRIP, per_part, GL_UNSIGNED_SHORT, idx->data() + i * per_part);
  else
    glDrawElements(GL_TRIANGLES, per_part, GL_UNSIGNED_SHORT, idx->data());
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  if (texcoords)
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

namespace {

// A polyhedron's faces unshared (each vertex with its face's normal); quads and pentagons
// split into triangles as freeglut splits them: 0,1,2 0,2,3 and 0,1,2 0,2,4 4,2,3.
void polyhedron(const Polyhedron &p, float scale, bool wire) {
  const int per_face = p.edges_per_face, count = p.face_count * per_face;
  Floats v(static_cast<size_t>(count) * 3), n(static_cast<size_t>(count) * 3);
  for (int f = 0; f < p.face_count; ++f)
    for (int j = 0; j < per_face; ++j) {
      int out = (f * per_face + j) * 3, in = p.faces[f * per_face + j] * 3;
      for (int c = 0; c < 3; ++c) {
        v[out + c] = p.vertices[in + c];
        n[out + c] = p.normals[f * 3 + c];
      }
    }
  if (scale != 1.0f)
    for (GLfloat &x : v)
      x *= scale;
  if (wire) {
    draw_wire(v, n, nullptr, p.face_count, per_face, GL_LINE_LOOP);
    return;
  }
  if (per_face == 3) {
    draw_solid(v, n, count, nullptr, 1, count);
    return;
  }
  static constexpr unsigned char quad[] = {0, 1, 2, 0, 2, 3};
  static constexpr unsigned char pentagon[] = {0, 1, 2, 0, 2, 4, 4, 2, 3};
  const unsigned char *split = per_face == 4 ? quad : pentagon;
  const int split_count = per_face == 4 ? 6 : 9;
  Indices idx;
  for (int f = 0; f < p.face_count; ++f)
    for (int j = 0; j < split_count; ++j)
      idx.push_back(static_cast<GLushort>(f * per_face + split[j]));
  draw_solid(v, n, count, &idx, 1, static_cast<int>(idx.size()));
}

// freeglut mallocs a shape's vertex arrays and ends the program when that fails (fgError
// "Failed to allocate memory in fghGenerateSphere"), which its int arithmetic makes happen
// for negative counts too. Here the count is reckoned in 64 bits and anything negative or
// past kMaxShapeVertices takes that exit before anything is allocated. Between 65536 and
// the bound the 16-bit indices wrap, as freeglut's do (it warns): wrong pictures, but
// every index inside the arrays.
constexpr long long kMaxShapeVertices = 1 << 22;
void require_vertices(long long count, const char *generator) {
  if (count < 0 || count > kMaxShapeVertices)
    fatal("Failed to allocate memory in %s", generator);
}

// sin and cos around a circle of |n| samples plus the first repeated (or, for half a
// circle, ending at pi); a negative n runs the other way. Float arithmetic as freeglut's.
void circle_table(Floats &sint, Floats &cost, int n, bool half) {
  const int size = std::abs(n);
  const GLfloat angle = (half ? 1 : 2) * static_cast<GLfloat>(M_PI) / static_cast<GLfloat>(n == 0 ? 1 : n);
  sint.assign(static_cast<size_t>(size) + 1, 0.0f);
  cost.assign(static_cast<size_t>(size) + 1, 0.0f);
  sint[0] = 0.0f;
  cost[0] = 1.0f;
  for (int i = 1; i < size; ++i) {
    GLfloat a = angle * static_cast<GLfloat>(i);
    sint[i] = static_cast<GLfloat>(std::sin(static_cast<double>(a)));
    cost[i] = static_cast<GLfloat>(std::cos(static_cast<double>(a)));
  }
  if (half) {
    sint[size] = 0.0f;
    cost[size] = -1.0f;
  } else {
    sint[size] = sint[0];
    cost[size] = cost[0];
  }
}

void sphere(GLfloat radius, GLint slices, GLint stacks, bool wire) {
  if (slices == 0 || stacks < 2)
    return;
  require_vertices(static_cast<long long>(slices) * (stacks - 1) + 2, "fghGenerateSphere");
  const int count = slices * (stacks - 1) + 2;
  Floats s1, c1, s2, c2;
  circle_table(s1, c1, -slices, false);
  circle_table(s2, c2, stacks, true);
  Floats v, n;
  v.reserve(static_cast<size_t>(count) * 3);
  n.reserve(static_cast<size_t>(count) * 3);
  auto add = [&](GLfloat x, GLfloat y, GLfloat z, GLfloat nx, GLfloat ny, GLfloat nz) {
    v.insert(v.end(), {x, y, z});
    n.insert(n.end(), {nx, ny, nz});
  };
  add(0.f, 0.f, radius, 0.f, 0.f, 1.f);
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      GLfloat x = c1[j] * s2[i], y = s1[j] * s2[i], z = c2[i];
      add(x * radius, y * radius, z * radius, x, y, z);
    }
  add(0.f, 0.f, -radius, 0.f, 0.f, -1.f);
  const int last = count - 1;
  if (wire) {
    Indices slice_idx, stack_idx;
    for (int i = 0; i < stacks - 1; ++i)
      for (int j = 0; j < slices; ++j)
        stack_idx.push_back(static_cast<GLushort>(1 + i * slices + j));
    for (int i = 0; i < slices; ++i) {
      slice_idx.push_back(0);
      for (int j = 0; j < stacks - 1; ++j)
        slice_idx.push_back(static_cast<GLushort>(1 + i + j * slices));
      slice_idx.push_back(static_cast<GLushort>(last));
    }
    draw_wire(v, n, &slice_idx, slices, stacks + 1, GL_LINE_STRIP, &stack_idx, stacks - 1, slices);
    return;
  }
  Indices strip;
  for (int j = 0; j < slices; ++j)
    strip.insert(strip.end(), {static_cast<GLushort>(j + 1), 0});
  strip.insert(strip.end(), {1, 0});
  for (int i = 0; i < stacks - 2; ++i) {
    int offset = 1 + i * slices;
    for (int j = 0; j < slices; ++j)
      strip.insert(strip.end(), {static_cast<GLushort>(offset + j + slices), static_cast<GLushort>(offset + j)});
    strip.insert(strip.end(), {static_cast<GLushort>(offset + slices), static_cast<GLushort>(offset)});
  }
  int offset = 1 + (stacks - 2) * slices;
  for (int j = 0; j < slices; ++j)
    strip.insert(strip.end(), {static_cast<GLushort>(last), static_cast<GLushort>(offset + j)});
  strip.insert(strip.end(), {static_cast<GLushort>(last), static_cast<GLushort>(offset)});
  draw_solid(v, n, count, &strip, stacks, (slices + 1) * 2);
}

void cone(GLfloat base, GLfloat height, GLint slices, GLint stacks, bool wire) {
  if (slices == 0 || stacks < 1)
    return;
  require_vertices(static_cast<long long>(slices) * (static_cast<long long>(stacks) + 2) + 1, "fghGenerateCone");
  GLfloat z = 0, r = base;
  const GLfloat z_step = height / static_cast<GLfloat>(stacks > 0 ? stacks : 1);
  const GLfloat r_step = base / static_cast<GLfloat>(stacks > 0 ? stacks : 1);
  const GLfloat hyp_sq = height * height + base * base;
  const GLfloat cosn = static_cast<GLfloat>(height / std::sqrt(static_cast<double>(hyp_sq)));
  const GLfloat sinn = static_cast<GLfloat>(base / std::sqrt(static_cast<double>(hyp_sq)));
  Floats s, c;
  circle_table(s, c, -slices, false);
  Floats v, n;
  auto add = [&](GLfloat x, GLfloat y, GLfloat zz, GLfloat nx, GLfloat ny, GLfloat nz) {
    v.insert(v.end(), {x, y, zz});
    n.insert(n.end(), {nx, ny, nz});
  };
  add(0.f, 0.f, z, 0.f, 0.f, -1.f);
  for (int j = 0; j < slices; ++j)
    add(c[j] * r, s[j] * r, z, 0.f, 0.f, -1.f); // the base again, with the base's normal
  for (int i = 0; i < stacks + 1; ++i) {
    for (int j = 0; j < slices; ++j)
      add(c[j] * r, s[j] * r, z, c[j] * cosn, s[j] * cosn, sinn);
    z += z_step;
    r -= r_step;
  }
  const int count = static_cast<int>(v.size() / 3);
  if (wire) {
    Indices slice_idx, stack_idx;
    for (int i = 0; i < stacks; ++i)
      for (int j = 0; j < slices; ++j)
        stack_idx.push_back(static_cast<GLushort>(1 + (i + 1) * slices + j));
    for (int i = 0; i < slices; ++i) {
      slice_idx.push_back(static_cast<GLushort>(1 + i + slices));
      slice_idx.push_back(static_cast<GLushort>(1 + i + (stacks + 1) * slices));
    }
    draw_wire(v, n, &slice_idx, 1, slices * 2, GL_LINES, &stack_idx, stacks, slices);
    return;
  }
  Indices strip;
  for (int j = 0; j < slices; ++j)
    strip.insert(strip.end(), {0, static_cast<GLushort>(j + 1)});
  strip.insert(strip.end(), {0, 1});
  for (int i = 0; i < stacks; ++i) {
    int offset = 1 + (i + 1) * slices;
    for (int j = 0; j < slices; ++j)
      strip.insert(strip.end(), {static_cast<GLushort>(offset + j), static_cast<GLushort>(offset + j + slices)});
    strip.insert(strip.end(), {static_cast<GLushort>(offset), static_cast<GLushort>(offset + slices)});
  }
  draw_solid(v, n, count, &strip, stacks + 1, (slices + 1) * 2);
}

void torus(GLfloat inner, GLfloat outer, GLint sides, GLint rings, bool wire) {
  if (sides < 2 || rings < 2)
    return;
  require_vertices(static_cast<long long>(sides) * rings, "fghGenerateTorus");
  Floats spsi, cpsi, sphi, cphi;
  circle_table(spsi, cpsi, rings, false);
  circle_table(sphi, cphi, -sides, false);
  const int count = sides * rings;
  Floats v(static_cast<size_t>(count) * 3), n(static_cast<size_t>(count) * 3);
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < sides; ++i) {
      int o = 3 * (j * sides + i);
      v[o] = cpsi[j] * (outer + cphi[i] * inner);
      v[o + 1] = spsi[j] * (outer + cphi[i] * inner);
      v[o + 2] = sphi[i] * inner;
      n[o] = cpsi[j] * cphi[i];
      n[o + 1] = spsi[j] * cphi[i];
      n[o + 2] = sphi[i];
    }
  if (wire) {
    Indices ring_idx, side_idx;
    for (int j = 0; j < rings; ++j)
      for (int i = 0; i < sides; ++i)
        ring_idx.push_back(static_cast<GLushort>(j * sides + i));
    for (int i = 0; i < sides; ++i)
      for (int j = 0; j < rings; ++j)
        side_idx.push_back(static_cast<GLushort>(j * sides + i));
    draw_wire(v, n, &ring_idx, rings, sides, GL_LINE_LOOP, &side_idx, sides, rings);
    return;
  }
  Indices strip;
  for (int i = 0; i < sides; ++i) {
    int ioff = i == sides - 1 ? -i : 1;
    for (int j = 0; j < rings; ++j) {
      int offset = j * sides + i;
      strip.insert(strip.end(), {static_cast<GLushort>(offset), static_cast<GLushort>(offset + ioff)});
    }
    strip.insert(strip.end(), {static_cast<GLushort>(i), static_cast<GLushort>(i + ioff)});
  }
  draw_solid(v, n, count, &strip, sides, (rings + 1) * 2);
}

} // namespace
} // namespace miniglut

using namespace miniglut;

extern "C" {

void glutWireCube(double size) {
  require_init("glutWireCube");
  polyhedron(cube, static_cast<GLfloat>(size), true);
}
void glutSolidCube(double size) {
  require_init("glutSolidCube");
  polyhedron(cube, static_cast<GLfloat>(size), false);
}
void glutWireSphere(double radius, GLint slices, GLint stacks) {
  require_init("glutWireSphere");
  sphere(static_cast<GLfloat>(radius), slices, stacks, true);
}
void glutSolidSphere(double radius, GLint slices, GLint stacks) {
  require_init("glutSolidSphere");
  sphere(static_cast<GLfloat>(radius), slices, stacks, false);
}
void glutWireCone(double base, double height, GLint slices, GLint stacks) {
  require_init("glutWireCone");
  cone(static_cast<GLfloat>(base), static_cast<GLfloat>(height), slices, stacks, true);
}
void glutSolidCone(double base, double height, GLint slices, GLint stacks) {
  require_init("glutSolidCone");
  cone(static_cast<GLfloat>(base), static_cast<GLfloat>(height), slices, stacks, false);
}
void glutWireTorus(double inner, double outer, GLint sides, GLint rings) {
  require_init("glutWireTorus");
  torus(static_cast<GLfloat>(inner), static_cast<GLfloat>(outer), sides, rings, true);
}
void glutSolidTorus(double inner, double outer, GLint sides, GLint rings) {
  require_init("glutSolidTorus");
  torus(static_cast<GLfloat>(inner), static_cast<GLfloat>(outer), sides, rings, false);
}
void glutWireDodecahedron(void) { require_init("glutWireDodecahedron"); polyhedron(dodecahedron, 1.0f, true); }
void glutSolidDodecahedron(void) { require_init("glutSolidDodecahedron"); polyhedron(dodecahedron, 1.0f, false); }
void glutWireOctahedron(void) { require_init("glutWireOctahedron"); polyhedron(octahedron, 1.0f, true); }
void glutSolidOctahedron(void) { require_init("glutSolidOctahedron"); polyhedron(octahedron, 1.0f, false); }
void glutWireTetrahedron(void) { require_init("glutWireTetrahedron"); polyhedron(tetrahedron, 1.0f, true); }
void glutSolidTetrahedron(void) { require_init("glutSolidTetrahedron"); polyhedron(tetrahedron, 1.0f, false); }
void glutWireIcosahedron(void) { require_init("glutWireIcosahedron"); polyhedron(icosahedron, 1.0f, true); }
void glutSolidIcosahedron(void) { require_init("glutSolidIcosahedron"); polyhedron(icosahedron, 1.0f, false); }
void glutWireRhombicDodecahedron(void) {
  require_init("glutWireRhombicDodecahedron");
  polyhedron(rhombicdodecahedron, 1.0f, true);
}
void glutSolidRhombicDodecahedron(void) {
  require_init("glutSolidRhombicDodecahedron");
  polyhedron(rhombicdodecahedron, 1.0f, false);
}

} // extern "C"
