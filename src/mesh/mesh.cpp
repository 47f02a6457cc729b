// Meshes: publishing to the C struct, the textbook's primitives (chapter 6) and its
// measurements. Primitives are built in double precision and stored as floats, wound
// counter-clockwise seen from outside, with smooth normals on curved surfaces and flat
// ones on faces and caps (their vertices are not shared across a crease).
#include "mesh_internal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <new>
#include <numbers>

namespace mgl::mesh {

namespace {

template <typename T>
T* copy_out(const std::vector<T>& v, bool& ok) {
  if (v.empty()) return nullptr;
  T* p = static_cast<T*>(std::malloc(v.size() * sizeof(T)));
  if (!p) {
    ok = false;
    return nullptr;
  }
  std::memcpy(p, v.data(), v.size() * sizeof(T));
  return p;
}

constexpr double kPi = std::numbers::pi;

// Builder of primitives: vertices with normal and texture coordinate, triangles.
struct Builder {
  Mesh m;
  unsigned vertex(double x, double y, double z, double nx, double ny, double nz, double s, double t) {
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (len > 0) nx /= len, ny /= len, nz /= len;
    for (double v : {x, y, z}) m.positions.push_back(static_cast<float>(v));
    for (double v : {nx, ny, nz}) m.normals.push_back(static_cast<float>(v));
    m.texcoords.push_back(static_cast<float>(s));
    m.texcoords.push_back(static_cast<float>(t));
    return static_cast<unsigned>(m.positions.size() / 3 - 1);
  }
  void triangle(unsigned a, unsigned b, unsigned c) { m.indices.insert(m.indices.end(), {a, b, c}); }
  void quad(unsigned a, unsigned b, unsigned c, unsigned d) {  // a b c d counter-clockwise
    triangle(a, b, c);
    triangle(a, c, d);
  }
  // A flat polygon from corner positions (counter-clockwise from outside): normal from them.
  void flat(const std::vector<std::array<double, 3>>& p, const std::vector<std::array<double, 2>>& st) {
    const auto& a = p[0];
    const auto& b = p[1];
    const auto& c = p[2];
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    std::vector<unsigned> ids;
    for (std::size_t i = 0; i < p.size(); ++i) ids.push_back(vertex(p[i][0], p[i][1], p[i][2], nx, ny, nz, st[i][0], st[i][1]));
    for (std::size_t i = 2; i < ids.size(); ++i) triangle(ids[0], ids[i - 1], ids[i]);
  }
  // A cap of a solid of revolution: a disk at height y facing up (+y) or down.
  void cap(double radius, double y, unsigned slices, bool up) {
    const unsigned centre = vertex(0, y, 0, 0, up ? 1 : -1, 0, 0.5, 0.5);
    const unsigned first = static_cast<unsigned>(m.positions.size() / 3);
    for (unsigned i = 0; i <= slices; ++i) {
      const double a = 2 * kPi * i / slices, x = std::sin(a), z = std::cos(a);
      vertex(radius * x, y, radius * z, 0, up ? 1 : -1, 0, 0.5 + 0.5 * x, 0.5 + 0.5 * z);
    }
    for (unsigned i = 0; i < slices; ++i) {
      if (up) triangle(centre, first + i, first + i + 1);
      else triangle(centre, first + i + 1, first + i);
    }
  }
  mglMesh* done() { return publish(std::move(m)); }
};

}  // namespace

mglMesh* publish(Mesh&& m, const std::string& warning) {
  if (m.groups.empty()) {
    mglMeshGroup g{};
    g.triangle_count = static_cast<unsigned>(m.indices.size() / 3);
    g.material = -1;
    m.groups.push_back(g);
  }
  mglMesh* out = static_cast<mglMesh*>(std::calloc(1, sizeof(mglMesh)));
  if (!out) return nullptr;
  bool ok = true;
  out->vertex_count = static_cast<unsigned>(m.positions.size() / 3);
  out->positions = copy_out(m.positions, ok);
  out->normals = copy_out(m.normals, ok);
  out->texcoords = copy_out(m.texcoords, ok);
  out->triangle_count = static_cast<unsigned>(m.indices.size() / 3);
  out->indices = copy_out(m.indices, ok);
  out->group_count = static_cast<unsigned>(m.groups.size());
  out->groups = copy_out(m.groups, ok);
  out->material_count = static_cast<unsigned>(m.materials.size());
  out->materials = copy_out(m.materials, ok);
  std::snprintf(out->warning, sizeof out->warning, "%s", warning.c_str());
  if (!ok) {
    mglMeshFree(out);
    return nullptr;
  }
  return out;
}

void compute_normals(Mesh& m) {
  std::vector<double> acc(m.positions.size(), 0.0);
  // Vertices at one position share a normal: smooth across the split of texcoords.
  struct PositionHash {
    std::size_t operator()(const std::array<float, 3>& p) const {
      // +0.0f folds -0 onto 0, which compare equal and so must hash equal.
      const float q[3] = {p[0] + 0.0f, p[1] + 0.0f, p[2] + 0.0f};
      std::uint32_t b[3];
      std::memcpy(b, q, sizeof b);
      return (b[0] * 0x9E3779B97F4A7C15ull) ^ (b[1] * 0xBF58476D1CE4E5B9ull) ^ (b[2] * 0x94D049BB133111EBull);
    }
  };
  std::unordered_map<std::array<float, 3>, unsigned, PositionHash> first_at;
  first_at.reserve(m.positions.size() / 3);
  std::vector<unsigned> rep(m.positions.size() / 3);
  for (unsigned i = 0; i < rep.size(); ++i)
    rep[i] = first_at.try_emplace({m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]}, i).first->second;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const float* a = &m.positions[3 * m.indices[t]];
    const float* b = &m.positions[3 * m.indices[t + 1]];
    const float* c = &m.positions[3 * m.indices[t + 2]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double n[3] = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};  // |n| = 2 * area
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) acc[3 * rep[m.indices[t + k]] + j] += n[j];
  }
  m.normals.assign(m.positions.size(), 0.0f);
  for (unsigned i = 0; i < rep.size(); ++i) {
    const double* n = &acc[3 * rep[i]];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0) || !std::isfinite(len)) continue;  // degenerate: left (0, 0, 0)
    for (int j = 0; j < 3; ++j) m.normals[3 * i + j] = static_cast<float>(n[j] / len);
  }
}

}  // namespace mgl::mesh

using namespace mgl::mesh;

extern "C" {

void mglMeshFree(mglMesh* m) {
  if (!m) return;
  std::free(m->positions);
  std::free(m->normals);
  std::free(m->texcoords);
  std::free(m->indices);
  std::free(m->groups);
  std::free(m->materials);
  std::free(m);
}

void mglMeshComputeNormals(mglMesh* mesh) {
  if (!mesh || !mesh->positions || !mesh->indices) return;
  Mesh m;
  m.positions.assign(mesh->positions, mesh->positions + 3 * static_cast<std::size_t>(mesh->vertex_count));
  m.indices.assign(mesh->indices, mesh->indices + 3 * static_cast<std::size_t>(mesh->triangle_count));
  for (unsigned& i : m.indices)
    if (i >= mesh->vertex_count) return;  // a corrupted mesh: leave it as it is
  compute_normals(m);
  if (!mesh->normals) mesh->normals = static_cast<float*>(std::malloc(m.normals.size() * sizeof(float)));
  if (mesh->normals) std::memcpy(mesh->normals, m.normals.data(), m.normals.size() * sizeof(float));
}

mglMesh* mglMeshCube(float size) {
  Builder b;
  const double h = size / 2.0;
  // Each face: its outward axis and two in-plane axes (u x v = outward).
  const int faces[6][3][3] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                              {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                              {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
  for (const auto& f : faces) {
    std::vector<std::array<double, 3>> p;
    const double st[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : st)
      p.push_back({h * (f[0][0] + c[0] * f[1][0] + c[1] * f[2][0]), h * (f[0][1] + c[0] * f[1][1] + c[1] * f[2][1]),
                   h * (f[0][2] + c[0] * f[1][2] + c[1] * f[2][2])});
    b.flat(p, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  }
  return b.done();
}

mglMesh* mglMeshPyramid(float base, float height) {
  Builder b;
  const double h = base / 2.0, y0 = -height / 4.0, y1 = 3.0 * height / 4.0;  // centroid of the solid at the origin
  const std::array<double, 3> apex{0, y1, 0};
  const std::array<double, 3> c[4] = {{-h, y0, h}, {h, y0, h}, {h, y0, -h}, {-h, y0, -h}};
  for (int i = 0; i < 4; ++i) b.flat({c[i], c[(i + 1) % 4], apex}, {{0, 0}, {1, 0}, {0.5, 1}});
  b.flat({c[0], c[3], c[2], c[1]}, {{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  return b.done();
}

mglMesh* mglMeshCylinder(float radius, float height, unsigned slices) {
  slices = std::clamp(slices, 3u, 1u << 20);
  Builder b;
  const double y0 = -height / 2.0, y1 = height / 2.0;
  for (unsigned i = 0; i <= slices; ++i) {
    const double a = 2 * kPi * i / slices, x = std::sin(a), z = std::cos(a), s = double(i) / slices;
    b.vertex(radius * x, y0, radius * z, x, 0, z, s, 0);
    b.vertex(radius * x, y1, radius * z, x, 0, z, s, 1);
  }
  for (unsigned i = 0; i < slices; ++i) b.quad(2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
  b.cap(radius, y1, slices, true);
  b.cap(radius, y0, slices, false);
  return b.done();
}

mglMesh* mglMeshCone(float radius, float height, unsigned slices) {
  slices = std::clamp(slices, 3u, 1u << 20);
  Builder b;
  const double y0 = -height / 4.0, y1 = 3.0 * height / 4.0;
  // The side's normal leans up by the slope: (h x, r, h z) normalised.
  for (unsigned i = 0; i < slices; ++i) {
    const double a0 = 2 * kPi * i / slices, a1 = 2 * kPi * (i + 1) / slices, am = (a0 + a1) / 2;
    const unsigned p0 = b.vertex(radius * std::sin(a0), y0, radius * std::cos(a0), height * std::sin(a0), radius,
                                 height * std::cos(a0), double(i) / slices, 0);
    const unsigned p1 = b.vertex(radius * std::sin(a1), y0, radius * std::cos(a1), height * std::sin(a1), radius,
                                 height * std::cos(a1), double(i + 1) / slices, 0);
    const unsigned tip = b.vertex(0, y1, 0, height * std::sin(am), radius, height * std::cos(am), (i + 0.5) / slices, 1);
    b.triangle(p0, p1, tip);
  }
  b.cap(radius, y0, slices, false);
  return b.done();
}

mglMesh* mglMeshUVSphere(float radius, unsigned slices, unsigned stacks) {
  slices = std::clamp(slices, 3u, 1u << 15);
  stacks = std::clamp(stacks, 2u, 1u << 15);
  Builder b;
  for (unsigned j = 0; j <= stacks; ++j) {
    const double phi = kPi * j / stacks, y = std::cos(phi), r = std::sin(phi);
    for (unsigned i = 0; i <= slices; ++i) {
      const double a = 2 * kPi * i / slices, x = r * std::sin(a), z = r * std::cos(a);
      b.vertex(radius * x, radius * y, radius * z, x, y, z, double(i) / slices, 1.0 - double(j) / stacks);
    }
  }
  const unsigned row = slices + 1;
  for (unsigned j = 0; j < stacks; ++j)
    for (unsigned i = 0; i < slices; ++i) {
      const unsigned a = j * row + i, c = (j + 1) * row + i;
      // The pole rows are triangles: their quads would have two corners at the pole.
      if (j != 0) b.triangle(a, c, a + 1);
      if (j != stacks - 1) b.triangle(a + 1, c, c + 1);
    }
  return b.done();
}

mglMesh* mglMeshIcosphere(float radius, unsigned subdivisions) {
  subdivisions = std::min(subdivisions, 10u);
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& c : p) c /= l;
  }
  std::vector<unsigned> f = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6,
                             7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  for (unsigned s = 0; s < subdivisions; ++s) {
    std::map<std::pair<unsigned, unsigned>, unsigned> mid;
    auto middle = [&](unsigned a, unsigned b) {
      const auto key = std::minmax(a, b);
      auto [it, added] = mid.try_emplace(key, static_cast<unsigned>(v.size()));
      if (added) {
        std::array<double, 3> p{(v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2};
        const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        for (double& c : p) c /= l;
        v.push_back(p);
      }
      return it->second;
    };
    std::vector<unsigned> g;
    g.reserve(f.size() * 4);
    for (std::size_t i = 0; i < f.size(); i += 3) {
      const unsigned a = f[i], b = f[i + 1], c = f[i + 2];
      const unsigned ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
      g.insert(g.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    f.swap(g);
  }
  Builder b;
  for (const auto& p : v)
    b.vertex(radius * p[0], radius * p[1], radius * p[2], p[0], p[1], p[2], 0.5 + std::atan2(p[0], p[2]) / (2 * kPi),
             0.5 + std::asin(std::clamp(p[1], -1.0, 1.0)) / kPi);
  b.m.indices = std::move(f);
  return b.done();
}

mglMesh* mglMeshTorus(float major_radius, float minor_radius, unsigned sides, unsigned rings) {
  sides = std::clamp(sides, 3u, 1u << 15);
  rings = std::clamp(rings, 3u, 1u << 15);
  Builder b;
  for (unsigned j = 0; j <= rings; ++j) {
    const double u = 2 * kPi * j / rings, cu = std::cos(u), su = std::sin(u);
    for (unsigned i = 0; i <= sides; ++i) {
      const double w = 2 * kPi * i / sides, cw = std::cos(w), sw = std::sin(w);
      const double r = major_radius + minor_radius * cw;
      b.vertex(r * su, minor_radius * sw, r * cu, cw * su, sw, cw * cu, double(j) / rings, double(i) / sides);
    }
  }
  const unsigned row = sides + 1;
  for (unsigned j = 0; j < rings; ++j)
    for (unsigned i = 0; i < sides; ++i) {
      const unsigned a = j * row + i, c = (j + 1) * row + i;
      b.quad(a, c, c + 1, a + 1);
    }
  return b.done();
}

mglMesh* mglMeshDisk(float inner_radius, float outer_radius, unsigned slices) {
  slices = std::clamp(slices, 3u, 1u << 20);
  Builder b;
  for (unsigned i = 0; i <= slices; ++i) {
    const double a = 2 * kPi * i / slices, x = std::sin(a), y = std::cos(a);
    const double ri = inner_radius / (outer_radius != 0 ? 2.0 * outer_radius : 1.0);
    b.vertex(inner_radius * x, inner_radius * y, 0, 0, 0, 1, 0.5 + ri * x, 0.5 + ri * y);
    b.vertex(outer_radius * x, outer_radius * y, 0, 0, 0, 1, 0.5 + 0.5 * x, 0.5 + 0.5 * y);
  }
  // The angle runs from +y towards +x, clockwise seen from +z: inner, next inner, next outer, outer is counter-clockwise.
  for (unsigned i = 0; i < slices; ++i) b.quad(2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
  return b.done();
}

static void corners(const mglMesh* m, std::size_t t, const float*& a, const float*& b, const float*& c) {
  a = m->positions + 3 * static_cast<std::size_t>(m->indices[3 * t]);
  b = m->positions + 3 * static_cast<std::size_t>(m->indices[3 * t + 1]);
  c = m->positions + 3 * static_cast<std::size_t>(m->indices[3 * t + 2]);
}

static bool valid(const mglMesh* m) {
  if (!m || !m->positions || !m->indices) return false;
  for (std::size_t i = 0; i < 3 * static_cast<std::size_t>(m->triangle_count); ++i)
    if (m->indices[i] >= m->vertex_count) return false;
  return true;
}

double mglMeshArea(const mglMesh* m) {
  if (!valid(m)) return 0.0;
  double sum = 0;
  for (std::size_t t = 0; t < m->triangle_count; ++t) {
    const float *a, *b, *c;
    corners(m, t, a, b, c);
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    sum += 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
  }
  return sum;
}

double mglMeshVolume(const mglMesh* m) {
  if (!valid(m)) return 0.0;
  // Divergence theorem: each triangle and the origin span a signed tetrahedron.
  double sum = 0;
  for (std::size_t t = 0; t < m->triangle_count; ++t) {
    const float *a, *b, *c;
    corners(m, t, a, b, c);
    sum += (double(a[0]) * (double(b[1]) * c[2] - double(b[2]) * c[1]) -
            double(a[1]) * (double(b[0]) * c[2] - double(b[2]) * c[0]) +
            double(a[2]) * (double(b[0]) * c[1] - double(b[1]) * c[0])) / 6.0;
  }
  return sum;
}

void mglMeshCentroid(const mglMesh* m, double centroid[3]) {
  if (!centroid) return;
  centroid[0] = centroid[1] = centroid[2] = 0;
  if (!valid(m)) return;
  double total = 0;
  for (std::size_t t = 0; t < m->triangle_count; ++t) {
    const float *a, *b, *c;
    corners(m, t, a, b, c);
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double area = 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
    total += area;
    for (int k = 0; k < 3; ++k) centroid[k] += area * (double(a[k]) + b[k] + c[k]) / 3.0;
  }
  if (total > 0)
    for (int k = 0; k < 3; ++k) centroid[k] /= total;
}

void mglMeshBounds(const mglMesh* m, float mn[3], float mx[3]) {
  if (!mn || !mx) return;
  for (int k = 0; k < 3; ++k) mn[k] = mx[k] = 0;
  if (!m || !m->positions || !m->vertex_count) return;
  for (int k = 0; k < 3; ++k) mn[k] = mx[k] = m->positions[k];
  for (std::size_t i = 0; i < m->vertex_count; ++i)
    for (int k = 0; k < 3; ++k) {
      mn[k] = std::min(mn[k], m->positions[3 * i + k]);
      mx[k] = std::max(mx[k], m->positions[3 * i + k]);
    }
}

}  // extern "C"
