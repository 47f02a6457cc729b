// The mesh module: OBJ reading (every corner form, negative indices, polygons, groups,
// materials), its error messages with file and line, and the primitives' measurements
// against their closed forms (the inscribed polyhedra's, so the figures are exact up
// to rounding, not approximations of the smooth solid).
#define MGL_MESH_NO_GL
#include <minigl/mesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <array>
#include <numbers>
#include <string>

namespace {

using MeshPtr = std::unique_ptr<mglMesh, decltype(&mglMeshFree)>;
MeshPtr hold(mglMesh* m) { return MeshPtr(m, &mglMeshFree); }

MeshPtr parse(const std::string& text, std::string* error = nullptr, const char* dir = nullptr) {
  char buf[512];
  mglMesh* m = mglMeshParseOBJ(text.data(), text.size(), "model.obj", dir, buf, sizeof buf);
  if (error) *error = buf;
  return hold(m);
}

constexpr double kPi = std::numbers::pi;

}  // namespace

TEST_CASE("OBJ: a quad and a triangle, positions only: fan triangulation, computed normals") {
  auto m = parse("# a comment\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nf 1 2 3 4\nf 1 5 2\n");
  REQUIRE(m);
  CHECK(m->vertex_count == 5);
  CHECK(m->triangle_count == 3);
  CHECK(m->texcoords == nullptr);
  CHECK(m->normals[2] > 0);  // vertex 3 (index 2) lies only in the z = 0 quad, which faces +z
  CHECK(mglMeshArea(m.get()) == Approx(1.5));
}

TEST_CASE("OBJ: v/vt/vn, v//vn, negative indices, a pentagon, groups and usemtl") {
  const std::string obj =
      "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0 2 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
      "vn 0 0 1\n"
      "g front\n"
      "f 1/1/1 2/2/1 3/3/1 5//1 4/4/1\n"
      "g back\nusemtl red\n"
      "f -3//-1 -4//-1 -5//-1\n";
  std::string err;
  auto m = parse(obj, &err);
  REQUIRE(m);
  CHECK(m->triangle_count == 4);  // 3 from the pentagon, 1
  REQUIRE(m->group_count == 2);
  CHECK(std::string(m->groups[0].name) == "front");
  CHECK(m->groups[0].triangle_count == 3);
  CHECK(std::string(m->groups[1].name) == "back");
  CHECK(m->groups[1].first_triangle == 3);
  REQUIRE(m->groups[1].material >= 0);
  CHECK(std::string(m->materials[m->groups[1].material].name) == "red");
  CHECK(std::string(m->warning).find("model.obj:14: material \"red\" is not defined") != std::string::npos);
  REQUIRE(m->texcoords);
  // -3//-1 is vertex 3 with normal 1: (1, 1, 0), normal (0, 0, 1)
  const unsigned v = m->indices[9];
  CHECK(m->positions[3 * v] == 1.0f);
  CHECK(m->positions[3 * v + 1] == 1.0f);
  CHECK(m->normals[3 * v + 2] == 1.0f);
}

TEST_CASE("OBJ: materials from the .mtl file beside it") {
  const auto dir = std::filesystem::temp_directory_path() / "mgl_mesh_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "m.mtl") << "newmtl blue\nKd 0.1 0.2 0.9\nd 0.5\nmap_Kd wood.png\n";
  std::ofstream(dir / "m.obj") << "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl blue\nf 1 2 3\n";
  char err[256];
  auto m = hold(mglMeshLoadOBJ((dir / "m.obj").c_str(), err, sizeof err));
  REQUIRE(m);
  REQUIRE(m->material_count == 1);
  CHECK(m->materials[0].diffuse[2] == Approx(0.9f));
  CHECK(m->materials[0].diffuse[3] == Approx(0.5f));
  CHECK(std::string(m->materials[0].texture) == "wood.png");
  CHECK(m->groups[0].material == 0);
  CHECK(std::string(m->warning).empty());
}

TEST_CASE("OBJ: malformed files name the file and the line") {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "model.obj:4: face: vertex index 4 but only 3 vertices are defined so far"},
      {"v 0 0 0\nv 1 0 x\n", "model.obj:2: vertex: \"x\" is not a number"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "model.obj:4: face needs at least 3 corners, not 2"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 0 1 2\n", "model.obj:5: face: vertex index 0 (OBJ counts from 1)"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", "model.obj:4: face: normal index 1 but only 0 normals"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n", "model.obj:4: face: vertex index -4 but only 3 vertices"},
      {"v 0 0\n", "model.obj:1: vertex needs 3 numbers (x y z), not 2"},
      {"v 1 2 3\nbogus 1\n", "model.obj:2: unknown statement \"bogus\""},
      {"v 1 2 3\n", "model.obj: no faces in its 1 lines"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2/3/4 2 3\n", "model.obj:4: face: corner \"1/2/3/4\" has more than v/vt/vn"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999999\n", "model.obj:4: face: \"99999999999999999999999\" is not a vertex index"},
  };
  for (const Case& c : cases) {
    std::string err;
    auto m = parse(c.text, &err);
    INFO(c.text);
    CHECK(!m);
    CHECK(err.find(c.message) != std::string::npos);
    if (err.find(c.message) == std::string::npos) FAIL_CHECK(err);
  }
  char err[256];
  CHECK(!mglMeshLoadOBJ("/nonexistent/x.obj", err, sizeof err));
  CHECK(std::string(err).find("/nonexistent/x.obj: cannot open") == 0);
}

TEST_CASE("OBJ: arbitrary bytes never crash") {
  std::uint64_t s = 7;
  std::string alphabet = "vfntgo/ -0123456789.e\n#usemtlib";
  for (int round = 0; round < 300; ++round) {
    std::string text;
    for (int i = 0; i < 200; ++i) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      text += alphabet[(s >> 33) % alphabet.size()];
    }
    auto m = parse(text);
    if (m) {
      for (unsigned i = 0; i < 3 * m->triangle_count; ++i) REQUIRE(m->indices[i] < m->vertex_count);
    }
  }
  CHECK(!parse(std::string("v 0 0 0\0v", 9)));
}

TEST_CASE("primitives: closed, outward, with the measurements of their polyhedra") {
  auto check_closed = [](const mglMesh* m) {
    // Every edge is used once in each direction: closed and consistently wound.
    // Positions compared to 1e-5: the seam's vertices at 2 pi are those at 0 up to rounding.
    std::map<std::pair<std::array<long, 3>, std::array<long, 3>>, int> edges;
    auto at = [&](unsigned i) {
      std::array<long, 3> q;
      for (int k = 0; k < 3; ++k) q[k] = std::lround(m->positions[3 * i + k] * 1e5);
      return q;
    };
    for (unsigned t = 0; t < m->triangle_count; ++t)
      for (int k = 0; k < 3; ++k) {
        auto a = at(m->indices[3 * t + k]), b = at(m->indices[3 * t + (k + 1) % 3]);
        if (a != b) ++edges[{a, b}];
      }
    int open = 0;
    for (const auto& [e, n] : edges) open += n != (edges.count({e.second, e.first}) ? edges[{e.second, e.first}] : 0);
    return open;
  };
  SECTION("cube") {
    auto m = hold(mglMeshCube(2));
    CHECK(m->triangle_count == 12);
    CHECK(mglMeshArea(m.get()) == Approx(24));
    CHECK(mglMeshVolume(m.get()) == Approx(8));
    CHECK(check_closed(m.get()) == 0);
    float mn[3], mx[3];
    mglMeshBounds(m.get(), mn, mx);
    CHECK(mn[0] == -1);
    CHECK(mx[2] == 1);
  }
  SECTION("pyramid") {
    auto m = hold(mglMeshPyramid(2, 3));
    CHECK(mglMeshVolume(m.get()) == Approx(4.0));  // base^2 * h / 3
    CHECK(mglMeshArea(m.get()) == Approx(4 + 4 * std::sqrt(1.0 + 9.0)));
    CHECK(check_closed(m.get()) == 0);
  }
  SECTION("cylinder, cone: the inscribed prism and pyramid") {
    const unsigned n = 32;
    const double base = n / 2.0 * std::sin(2 * kPi / n);  // area of the n-gon of radius 1
    auto c = hold(mglMeshCylinder(1, 2, n));
    CHECK(mglMeshVolume(c.get()) == Approx(base * 2));
    CHECK(check_closed(c.get()) == 0);
    auto k = hold(mglMeshCone(1, 3, n));
    CHECK(mglMeshVolume(k.get()) == Approx(base * 3 / 3));
    CHECK(check_closed(k.get()) == 0);
  }
  SECTION("spheres approach 4/3 pi r^3 from below") {
    auto uv = hold(mglMeshUVSphere(1, 64, 32));
    const double v = mglMeshVolume(uv.get());
    CHECK(v < 4.0 / 3 * kPi);
    CHECK(v == Approx(4.0 / 3 * kPi).epsilon(0.01));
    CHECK(check_closed(uv.get()) == 0);
    auto ico = hold(mglMeshIcosphere(1, 3));
    CHECK(ico->triangle_count == 20 * 64);
    CHECK(mglMeshVolume(ico.get()) == Approx(4.0 / 3 * kPi).epsilon(0.01));
    CHECK(mglMeshArea(ico.get()) == Approx(4 * kPi).epsilon(0.01));
    CHECK(check_closed(ico.get()) == 0);
    double c[3];
    mglMeshCentroid(ico.get(), c);
    CHECK(std::abs(c[0]) < 1e-6);
    CHECK(std::abs(c[1]) < 1e-6);
  }
  SECTION("torus: 2 pi^2 R r^2") {
    auto m = hold(mglMeshTorus(2, 0.5f, 48, 96));
    CHECK(m->triangle_count == 2 * 48 * 96);
    CHECK(mglMeshVolume(m.get()) == Approx(2 * kPi * kPi * 2 * 0.25).epsilon(0.01));
    CHECK(check_closed(m.get()) == 0);
  }
  SECTION("disk: an annulus facing +z") {
    auto m = hold(mglMeshDisk(0.5f, 1, 64));
    CHECK(mglMeshArea(m.get()) == Approx(64 / 2.0 * std::sin(2 * kPi / 64) * (1 - 0.25)));
    CHECK(m->normals[2] == 1.0f);
    // Wound counter-clockwise seen from +z: the signed area in the plane is positive.
    double signed_area = 0;
    for (unsigned t = 0; t < m->triangle_count; ++t) {
      const float* a = m->positions + 3 * m->indices[3 * t];
      const float* b = m->positions + 3 * m->indices[3 * t + 1];
      const float* c = m->positions + 3 * m->indices[3 * t + 2];
      signed_area += ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    }
    CHECK(signed_area > 0);
  }
}
