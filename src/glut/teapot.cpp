// The teapot as freeglut 3.4 makes it (fg_teapot.c): the Newell patches evaluated on a
// grid of 8x8 (solid) or 10x10 (wire) points with cubic Bernstein polynomials, normals
// from the cross product of the two tangents, the first six patches turned into four
// quadrants and the others reflected, triangles ABC ACD per grid square. As in freeglut,
// normals (and the index and texture-coordinate arrays) are made on the first call of
// each form and kept; vertices are remade when the size changes. The same float
// arithmetic in the same order, so the vertices agree bit for bit.
#include "glut_internal.hpp"

#include <cmath>
#include <cstring>

namespace miniglut {
namespace {

#include "teapot_data.inc"

constexpr int kInputPatches = 10, kPatches = 6 * 4 + 4 * 2;
constexpr float kZOffset = 1.575f;

struct Bernstein {
  std::vector<float> b0, b1; // [s * 4 + i]: value and derivative of B_i at sample s
};

void bernstein3(int i, float x, float &r0, float &r1) {
  float invx = 1.f - x, temp;
  switch (i) {
  case 0: temp = invx * invx; r0 = invx * temp; r1 = -3 * temp; break;
  case 1: temp = invx * invx; r0 = 3 * x * temp; r1 = 3 * temp - 6 * x * invx; break;
  case 2: temp = x * x; r0 = 3 * temp * invx; r1 = 6 * x * invx - 3 * temp; break;
  default: temp = x * x; r0 = x * temp; r1 = 3 * temp; break;
  }
}

Bernstein make_bernstein(int n) {
  Bernstein b;
  b.b0.resize(static_cast<size_t>(n) * 4);
  b.b1.resize(static_cast<size_t>(n) * 4);
  for (int s = 0; s < n; ++s) {
    float x = s / (n - 1.f);
    for (int i = 0; i < 4; ++i)
      bernstein3(i, x, b.b0[s * 4 + i], b.b1[s * 4 + i]);
  }
  return b;
}

// flag 4: the patch again in the other three quadrants (about y); flag 2: reflected
// across the x-y plane, rows reversed to keep the winding.
void rotate_or_reflect(int flag, int count, int n, float *vals) {
  if (flag == 4) {
    int i1 = count, i2 = count * 2, i3 = count * 3;
    for (int o = 0; o < count; o += 3) {
      vals[i1 + o] = vals[o + 2];
      vals[i1 + o + 1] = vals[o + 1];
      vals[i1 + o + 2] = -vals[o];
      vals[i2 + o] = -vals[o];
      vals[i2 + o + 1] = vals[o + 1];
      vals[i2 + o + 2] = -vals[o + 2];
      vals[i3 + o] = -vals[o + 2];
      vals[i3 + o + 1] = vals[o + 1];
      vals[i3 + o + 2] = vals[o];
    }
  } else if (flag == 2) {
    for (int u = 0; u < n; ++u) {
      int off = (n - u - 1) * n * 3, o = count + u * n * 3;
      for (int i = 0; i < n * 3; i += 3, o += 3) {
        vals[o] = vals[off + i];
        vals[o + 1] = vals[off + i + 1];
        vals[o + 2] = -vals[off + i + 2];
      }
    }
  }
}

// Evaluates one patch into verts (zeroed by the caller) and, with norms, its normals.
int eval_patch(const float cp[4][4][3], int n, const Bernstein &b, int flag, int normal_fix, float *verts,
               float *norms) {
  const int count = n * n * 3;
  for (int u = 0, o = 0; u < n; ++u)
    for (int v = 0; v < n; ++v, o += 3) {
      float tan1[3] = {0, 0, 0}, tan2[3] = {0, 0, 0};
      for (int i = 0; i <= 3; ++i) {
        float p0[3] = {0, 0, 0}, p1[3] = {0, 0, 0};
        for (int j = 0; j <= 3; ++j)
          for (int c = 0; c < 3; ++c) {
            p0[c] += b.b0[v * 4 + j] * cp[i][j][c];
            p1[c] += b.b1[v * 4 + j] * cp[i][j][c];
          }
        for (int c = 0; c < 3; ++c) {
          verts[o + c] += b.b0[u * 4 + i] * p0[c];
          tan1[c] += b.b0[u * 4 + i] * p1[c];
          tan2[c] += b.b1[u * 4 + i] * p0[c];
        }
      }
      if (!norms)
        continue;
      norms[o] = tan1[1] * tan2[2] - tan1[2] * tan2[1];
      norms[o + 1] = tan1[2] * tan2[0] - tan1[0] * tan2[2];
      norms[o + 2] = tan1[0] * tan2[1] - tan1[1] * tan2[0];
      float len = static_cast<float>(
          std::sqrt(static_cast<double>(norms[o] * norms[o] + norms[o + 1] * norms[o + 1] + norms[o + 2] * norms[o + 2])));
      norms[o] /= len;
      norms[o + 1] /= len;
      norms[o + 2] /= len;
    }
  if (norms && normal_fix) // the lid's top and the bottom's middle: degenerate rows
    for (int o = 0; o < n * 3; o += 3) {
      norms[o] = 0.f;
      norms[o + 1] = normal_fix == 1 ? 1.f : -1.f;
      norms[o + 2] = 0.f;
    }
  rotate_or_reflect(flag, count, n, verts);
  if (norms)
    rotate_or_reflect(flag, count, n, norms);
  return count * flag;
}

struct Teapot {
  bool made = false;
  float scale = 0.f;
  Bernstein bern;
  Floats verts, norms, texcoords;
  Indices idx;
};

void teapot(float scale, bool wire) {
  static Teapot forms[2];
  Teapot &t = forms[wire ? 1 : 0];
  const int n = wire ? 10 : 8;
  const int vertex_count = n * n * kPatches;
  if (!t.made || scale != t.scale) {
    t.verts.assign(static_cast<size_t>(vertex_count) * 3, 0.f);
    if (!t.made) {
      t.bern = make_bernstein(n);
      t.norms.assign(static_cast<size_t>(vertex_count) * 3, 0.f);
    }
    for (int p = 0, o = 0; p < kInputPatches; ++p) {
      int flag = p < 6 ? 4 : 2;
      int normal_fix = p == 3 ? 1 : p == 5 ? 2 : 0;
      float cp[4][4][3];
      for (int i = 0; i < 16; ++i) {
        const float *q = teapot_points[teapot_patches[p][i]];
        cp[i / 4][i % 4][0] = q[0] * scale / 2.f;
        cp[i / 4][i % 4][1] = (q[2] - kZOffset) * scale / 2.f;
        cp[i / 4][i % 4][2] = -q[1] * scale / 2.f;
      }
      o += eval_patch(cp, n, t.bern, flag, normal_fix, t.verts.data() + o, t.made ? nullptr : t.norms.data() + o);
    }
    t.scale = scale;
    if (!t.made) {
      if (!wire) {
        t.texcoords.clear();
        for (int p = 0; p < kPatches; ++p)
          for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c)
              t.texcoords.insert(t.texcoords.end(), {r / (n - 1.f), c / (n - 1.f)});
      }
      t.idx.clear();
      if (wire) {
        for (int p = 0; p < kPatches; ++p) // strips along u, then along v
          for (int c = 0; c < n; ++c)
            for (int r = 0; r < n; ++r)
              t.idx.push_back(static_cast<GLushort>(n * n * p + r * n + c));
        for (int p = 0; p < kPatches; ++p)
          for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c)
              t.idx.push_back(static_cast<GLushort>(n * n * p + r * n + c));
      } else {
        for (int p = 0; p < kPatches; ++p)
          for (int r = 0; r < n - 1; ++r)
            for (int c = 0; c < n - 1; ++c) {
              int row1 = n * n * p + r * n + c, row2 = row1 + n;
              for (int k : {row1, row2, row2 + 1, row1, row2 + 1, row1 + 1})
                t.idx.push_back(static_cast<GLushort>(k));
            }
      }
      t.made = true;
    }
  }
  if (wire)
    draw_wire(t.verts, t.norms, &t.idx, kPatches * n * 2, n, GL_LINE_STRIP);
  else
    draw_solid(t.verts, t.norms, vertex_count, &t.idx, 1, static_cast<int>(t.idx.size()), &t.texcoords);
}

} // namespace
} // namespace miniglut

using namespace miniglut;

extern "C" {

void glutWireTeapot(double size) {
  require_init("glutWireTeapot");
  teapot(static_cast<GLfloat>(size), true);
}

void glutSolidTeapot(double size) {
  require_init("glutSolidTeapot");
  teapot(static_cast<GLfloat>(size), false);
}

} // extern "C"
