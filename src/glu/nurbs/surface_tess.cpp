#include "surface_tess.hpp"

#include <cmath>

#include "render.hpp"

namespace mgl::glu::nurbs {
namespace {

constexpr int kMaxOrder = 24;

// libGLU's surfEvalMachine: one patch of one kind of map.
struct Machine {
  int k = 0, uo = 0, vo = 0;
  float u1 = 0, u2 = 0, v1 = 0, v2 = 0;
  float pts[kMaxOrder * kMaxOrder * 4] = {};
  float p(int row, int col, int j) const { return pts[(row * vo + col) * k + j]; }
};

// inPreEvaluateWithDeriv: the coefficients and their derivatives (unscaled).
void coefficients_deriv(int order, float t, float* c, float* d) {
  const float mt = 1 - t;
  if (order == 1) {
    c[0] = 1.0f;
    d[0] = 0.0f;
    return;
  }
  if (order == 2) {
    d[0] = -1.0f;
    d[1] = 1.0f;
    c[0] = mt;
    c[1] = t;
    return;
  }
  c[0] = mt;
  c[1] = t;
  int i = 2, j;
  for (; i < order - 1; ++i) {
    float old = c[0] * t;
    c[0] = mt * c[0];
    for (j = 1; j < i; ++j) {
      const float tmp = old;
      old = c[j] * t;
      c[j] = tmp + mt * c[j];
    }
    c[j] = old;
  }
  d[0] = -c[0];
  j = 1;
  do {
    d[j] = c[j - 1] - c[j];
    ++j;
  } while (j < order - 1);
  d[j] = c[j - 1];
  float old = c[0] * t;
  c[0] = mt * c[0];
  for (j = 1; j < i; ++j) {
    const float tmp = old;
    old = c[j] * t;
    c[j] = tmp + mt * c[j];
  }
  c[j] = old;
}

void domain(const Machine& m, float u, float v, float* out) {
  if (m.u2 == m.u1 || m.v2 == m.v1) return;
  float uc[kMaxOrder], vc[kMaxOrder];
  bernstein(m.uo, (u - m.u1) / (m.u2 - m.u1), uc);
  bernstein(m.vo, (v - m.v1) / (m.v2 - m.v1), vc);
  for (int j = 0; j < m.k; ++j) {
    out[j] = 0.0f;
    for (int row = 0; row < m.uo; ++row) {
      float p = vc[0] * m.p(row, 0, j);
      for (int col = 1; col < m.vo; ++col) p += vc[col] * m.p(row, col, j);
      out[j] += uc[row] * p;
    }
  }
}

void domain_derivs(const Machine& m, float u, float v, float* out, float* du, float* dv) {
  if (m.u2 == m.u1 || m.v2 == m.v1) return;
  float uc[kMaxOrder], ucd[kMaxOrder], vc[kMaxOrder], vcd[kMaxOrder];
  coefficients_deriv(m.uo, (u - m.u1) / (m.u2 - m.u1), uc, ucd);
  coefficients_deriv(m.vo, (v - m.v1) / (m.v2 - m.v1), vc, vcd);
  for (int j = 0; j < m.k; ++j) {
    out[j] = du[j] = dv[j] = 0.0f;
    for (int row = 0; row < m.uo; ++row) {
      float p = vc[0] * m.p(row, 0, j);
      float pdv = vcd[0] * m.p(row, 0, j);
      for (int col = 1; col < m.vo; ++col) {
        p += vc[col] * m.p(row, col, j);
        pdv += vcd[col] * m.p(row, col, j);
      }
      out[j] += uc[row] * p;
      du[j] += ucd[row] * p;
      dv[j] += uc[row] * pdv;
    }
  }
}

// inComputeFirstPartials: the derivatives of the projected point (times w squared).
void first_partials(const float* p, float* pu, float* pv) {
  for (int c = 0; c < 3; ++c) pu[c] = pu[c] * p[3] - pu[3] * p[c];
  for (int c = 0; c < 3; ++c) pv[c] = pv[c] * p[3] - pv[3] * p[c];
}

void normal_of(const float* pu, const float* pv, float* n) {
  n[0] = pu[1] * pv[2] - pu[2] * pv[1];
  n[1] = pu[2] * pv[0] - pu[0] * pv[2];
  n[2] = pu[0] * pv[1] - pu[1] * pv[0];
  const float mag = static_cast<float>(std::sqrt(static_cast<double>(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])));
  if (mag > 0.0f) n[0] /= mag, n[1] /= mag, n[2] /= mag;
}

bool tiny(const float* d) {
  constexpr double kZero = 0.000001;
  return std::fabs(d[0]) <= kZero && std::fabs(d[1]) <= kZero && std::fabs(d[2]) <= kZero;
}

}  // namespace

void DomainSink::begin(GLenum type) const { tess ? tess->begin(type) : glBegin(type); }
void DomainSink::coord(float u, float v) const { tess ? tess->coord(u, v) : glEvalCoord2f(u, v); }
void DomainSink::end() const { tess ? tess->end() : glEnd(); }
void DomainSink::grid(int nu, float u0, float u1, int nv, float v0, float v1) const {
  tess ? tess->grid(nu, u0, u1, nv, v0, v1) : glMapGrid2d(nu, u0, u1, nv, v0, v1);
}
void DomainSink::mesh(GLenum mode, int i1, int i2, int j1, int j2) const {
  tess ? tess->mesh(i1, i2, j1, j2) : glEvalMesh2(mode, i1, i2, j1, j2);
}

void SurfaceTess::put(const Quilt& q, int a, int b) {
  int k;
  const int kind = map_kind(q.type, k);
  if (meshes_.empty() || meshes_.back().map[kind]) meshes_.emplace_back();
  Mesh& m = meshes_.back();
  m.map[kind] = &q;
  m.a[kind] = a;
  m.b[kind] = b;
}

void SurfaceTess::grid(int nu, float u0, float u1, int nv, float v0, float v1) {
  nu_ = nu, u0_ = u0, u1_ = u1, nv_ = nv, v0_ = v0, v1_ = v1;
}

void SurfaceTess::mesh(int umin, int umax, int vmin, int vmax) {
  if (nu_ == 0 || nv_ == 0) return;
  const float du = (u1_ - u0_) / static_cast<float>(nu_);
  const float dv = (v1_ - v0_) / static_cast<float>(nv_);
  auto u_at = [&](int i) { return i == nu_ ? u1_ : u0_ + i * du; };
  auto v_at = [&](int j) { return j == nv_ ? v1_ : v0_ + j * dv; };
  // Strips along the longer side, as libGLU's mapmesh2f lays them.
  if (nu_ >= nv_) {
    for (int i = umin; i < umax && points_ < (1L << 22); ++i) {
      begin(GL_QUAD_STRIP);
      for (int j = vmax; j >= vmin; --j) coord(u_at(i), v_at(j)), coord(u_at(i + 1), v_at(j));
      end();
    }
  } else {
    for (int i = vmin; i < vmax && points_ < (1L << 22); ++i) {
      begin(GL_QUAD_STRIP);
      for (int j = umax; j >= umin; --j) coord(u_at(j), v_at(i + 1)), coord(u_at(j), v_at(i));
      end();
    }
  }
}

void SurfaceTess::begin(GLenum type) {
  if (meshes_.empty()) meshes_.emplace_back();
  meshes_.back().strips.push_back({type, {}});
  open_ = true;
}

void SurfaceTess::coord(float u, float v) {
  // At most four million points a surface (libGLU records whatever U_STEP asks for).
  if (!open_ || points_ >= (1L << 22)) return;
  ++points_;
  meshes_.back().strips.back().uv.push_back(u);
  meshes_.back().strips.back().uv.push_back(v);
}

void SurfaceTess::end() {
  if (open_ && meshes_.back().strips.back().uv.empty()) meshes_.back().strips.pop_back();
  open_ = false;
}

void SurfaceTess::finish() {
  Machine em[4];
  bool on[4] = {};
  for (auto it = meshes_.rbegin(); it != meshes_.rend(); ++it) {
    for (int kind = 0; kind < 4; ++kind) {
      const Quilt* q = it->map[kind];
      if (!q) continue;
      Machine& m = em[kind];
      map_kind(q->type, m.k);
      const KnotDirection& u = q->dir[0];
      const KnotDirection& v = q->dir[1];
      const int a = it->a[kind], b = it->b[kind];
      m.uo = u.order, m.vo = v.order;
      m.u1 = u.breaks[a].value, m.u2 = u.breaks[a + 1].value;
      m.v1 = v.breaks[b].value, m.v2 = v.breaks[b + 1].value;
      const float* base = q->segment(a, b);
      for (int i = 0; i < m.uo; ++i)
        for (int j = 0; j < m.vo; ++j)
          for (int x = 0; x < m.k; ++x) m.pts[(i * m.vo + j) * m.k + x] = base[i * q->ustride() + j * q->vstride() + x];
      on[kind] = true;
    }
    for (const Strip& s : it->strips) {
      cb_.begin(s.type);
      for (std::size_t p = 0; p + 1 < s.uv.size(); p += 2) {
        float u = s.uv[p], v = s.uv[p + 1];
        float vertex[5] = {}, normal[3] = {}, color[4] = {}, tex[4] = {};
        if (on[3]) domain(em[3], u, v, tex), cb_.texcoord(tex);
        if (on[2]) domain(em[2], u, v, color), cb_.color(color);
        const Machine& m = em[0];
        if (on[1]) {
          domain(em[1], u, v, normal);
          cb_.normal(normal);
          if (on[0]) {
            domain(m, u, v, vertex);
            if (m.k == 4) vertex[0] /= vertex[3], vertex[1] /= vertex[3], vertex[2] /= vertex[3];
            vertex[3] = u, vertex[4] = v;
            cb_.vertex(vertex);
          }
        } else if (auto_normal_) {
          float du[4] = {}, dv[4] = {};
          domain_derivs(m, u, v, vertex, du, dv);
          if (m.k == 4) first_partials(vertex, du, dv);
          // libGLU's AVOID_ZERO_NORMAL: a vanishing derivative is taken a little aside
          // (and for rational maps its partials are projected once more, as there).
          if (tiny(dv)) {
            float tmp[4], tmpd[4];
            const double step = 0.001 * (m.u2 - m.u1);
            u = u - step < m.u1 ? static_cast<float>(u + step) : static_cast<float>(u - step);
            domain_derivs(m, u, v, tmp, tmpd, dv);
            if (m.k == 4) first_partials(vertex, du, dv);
          } else if (tiny(du)) {
            float tmp[4], tmpd[4];
            const double step = 0.001 * (m.v2 - m.v1);
            v = v - step < m.v1 ? static_cast<float>(v + step) : static_cast<float>(v - step);
            domain_derivs(m, u, v, tmp, du, tmpd);
            if (m.k == 4) first_partials(vertex, du, dv);
          }
          normal_of(du, dv, normal);
          if (m.k == 4) vertex[0] /= vertex[3], vertex[1] /= vertex[3], vertex[2] /= vertex[3];
          cb_.normal(normal);
          vertex[3] = u, vertex[4] = v;
          cb_.vertex(vertex);
        } else if (on[0]) {
          domain(m, u, v, vertex);
          if (m.k == 4) vertex[0] /= vertex[3], vertex[1] /= vertex[3], vertex[2] /= vertex[3];
          vertex[3] = u, vertex[4] = v;
          cb_.vertex(vertex);
        }
      }
      cb_.end();
    }
  }
  meshes_.clear();
  points_ = 0;
}

}  // namespace mgl::glu::nurbs
