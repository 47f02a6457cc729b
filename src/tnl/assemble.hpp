// Primitive assembly (GL 1.5 § 2.6.1, table 2.2): groups the transformed vertices of a
// batch into points, line segments and triangles by the batch's mode, decides each
// primitive's provoking vertex and edge flags, and hands them to the clipper.
//
// Quads, quad strips and polygons are split into triangles the way Mesa splits them,
// so that smooth shading across the split agrees with it.
//
// Assembly and the clipper are templates over the primitive sink they feed (setup for
// GL_RENDER, selection and feedback otherwise: § 5.2, 5.3), instantiated by the batch
// driver (pipeline/draw.cpp), which knows both; so the GL_RENDER path makes no indirect
// call per primitive, and the vertex stages know no sink.
#pragma once

#include "tnl/clip.hpp"
#include "tnl/clip_vertex.hpp"
#include "tnl/viewport.hpp"
#include "state/vertex_batch.hpp"

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace mgl::tnl {

// A batch's vertices on their way through assembly: the transformed ones, and the window
// coordinates of those that need no clipping (inside every plane, finite), computed
// once per vertex instead of once per primitive corner (`direct[i]` marks them). The
// batch driver keeps one per thread, reused, so a steady frame allocates nothing.
struct AssemblyVertices {
  std::vector<ClipVertex> clip;
  std::vector<WindowVertex> window;
  std::vector<std::uint8_t> direct;
};

// Where the i-th vertex of the primitives is stored: in order, or through the batch's
// elements.
struct InOrder {
  std::uint32_t operator()(std::size_t i) const { return static_cast<std::uint32_t>(i); }
};
struct ThroughElements {
  const std::uint32_t* element;
  std::uint32_t operator()(std::size_t i) const { return element[i]; }
};

// Positions given to the methods below count the primitives' vertices in GL's order;
// `at_` turns them into stored vertices. Primitives whose vertices are all direct go to
// setup with the cached window vertices; the others through the clipper, which does
// for them what it always did (a primitive with a non-finite vertex is dropped there).
//
// Under flat shading the provoking vertex's colours are copied before clipping (the
// clipper keeps them). The sinks differ for primitives that need no clipping: setup
// flat-shades them all; Mesa's selection and feedback path only while polygons are
// unfilled (`Flat::unclipped_lines`, `unclipped_triangles`).
struct Flat {
  bool clipped = false, unclipped_lines = false, unclipped_triangles = false;
};

template <typename Sink, typename Map>
class Assembler {
 public:
  Assembler(Sink& setup, const ClipPlanes& planes, const ViewportTransform& viewport, const AssemblyVertices& v,
            const VertexAttribute<std::uint8_t>& edge_flag, Flat flat, Map at)
      : setup_(setup),
        clip_{planes, viewport},
        v_(v.clip.data()),
        w_(v.window.data()),
        direct_(v.direct.data()),
        edge_flag_(edge_flag.base()),
        edge_flag_mask_(edge_flag.index_mask()),
        flat_(flat),
        at_(at) {}

  // A vertex that needs clipping is outside: the clipper would drop the point.
  void point(std::size_t i) {
    const std::uint32_t a = at_(i);
    if (direct_[a]) setup_.point(w_[a]);
  }

  // `restart` starts the line stipple pattern again at this segment (§ 3.4.2): at every
  // independent segment, and at the first segment of a strip or loop.
  void line(std::size_t i, std::size_t j, bool restart) {
    const std::uint32_t a = at_(i), b = at_(j);
    if (direct_[a] & direct_[b]) {
      if (!flat_.unclipped_lines) return setup_.line(w_[a], w_[b], restart);
      WindowVertex wa = w_[a];
      copy_colors(wa.varying, w_[b].varying);  // the second vertex provokes (table 2.2)
      return setup_.line(wa, w_[b], restart);
    }
    if (!flat_.clipped) return clip_line(setup_, clip_, v_[a], v_[b], restart);
    ClipVertex va = v_[a];
    copy_colors(va.varying, v_[b].varying);
    clip_line(setup_, clip_, va, v_[b], restart);
  }

  // A quad (q0, q1, q2, q3) in GL's vertex order. Mesa splits it in one of two ways,
  // depending on the path the batch takes through its draw module: when no stage of
  // the draw pipeline is needed, along q0-q2 as (q0, q1, q2), (q0, q2, q3); when the
  // pipeline runs (clipping, unfilled polygons, polygon stipple), along q1-q3 as
  // (q0, q1, q3), (q1, q2, q3). `flags` are the quad's four boundary edges.
  void quad(std::size_t q0, std::size_t q1, std::size_t q2, std::size_t q3, std::size_t provoking,
            const bool flags[4], bool pipeline) {
    if (pipeline) {
      const bool first[3] = {flags[0], false, flags[3]};
      const bool second[3] = {flags[1], flags[2], false};
      emit(q0, q1, q3, provoking, first, true);
      emit(q1, q2, q3, provoking, second, false);
      return;
    }
    const bool first[3] = {flags[0], flags[1], false};
    const bool second[3] = {false, flags[2], flags[3]};
    emit(q0, q1, q2, provoking, first, true);
    emit(q0, q2, q3, provoking, second, false);
  }

  // Quad i of a quad strip, from its first vertex a = 2i: in GL's order the quad is
  // (a, a+1, a+3, a+2); Mesa's draw pipeline emits it as (a+2, a, a+3) and (a, a+1, a+3),
  // llvmpipe without it (lp_setup_vbuf.c) the same triangles the other way round, which
  // decides the pixels where a self-intersecting quad's triangles overlap.
  void strip_quad(std::size_t a, bool pipeline) {
    constexpr bool first[3] = {true, false, true};
    constexpr bool second[3] = {true, true, false};
    if (!pipeline) {
      emit(a, a + 1, a + 3, a + 3, second, true);
      emit(a + 2, a, a + 3, a + 3, first, false);
      return;
    }
    emit(a + 2, a, a + 3, a + 3, first, true);
    emit(a, a + 1, a + 3, a + 3, second, false);
  }

  // `edge[i]` flags the edge from the i-th to the next vertex of this triangle;
  // `restart` marks the first triangle of a primitive (for the stipple of its outline).
  void emit(std::size_t i, std::size_t j, std::size_t k, std::size_t provoking, const bool edge[3], bool restart) {
    const std::uint32_t a = at_(i), b = at_(j), c = at_(k);
    if (direct_[a] & direct_[b] & direct_[c]) {
      if (!flat_.unclipped_triangles) return setup_.triangle(w_[a], w_[b], w_[c], edge, restart);
      // The provoking vertex's colours (it may be a quad corner outside this triangle).
      const auto& varying = v_[at_(provoking)].varying;
      WindowVertex t[3] = {w_[a], w_[b], w_[c]};
      for (WindowVertex& x : t) copy_colors(x.varying, varying);
      return setup_.triangle(t[0], t[1], t[2], edge, restart);
    }
    if (!flat_.clipped) return clip_triangle(setup_, clip_, v_[a], v_[b], v_[c], edge, restart);
    ClipVertex t[3] = {v_[a], v_[b], v_[c]};
    for (ClipVertex& x : t) copy_colors(x.varying, v_[at_(provoking)].varying);
    clip_triangle(setup_, clip_, t[0], t[1], t[2], edge, restart);
  }

  bool flag(std::size_t i) const { return edge_flag_[at_(i) & edge_flag_mask_] != 0; }

 private:
  Sink& setup_;
  Clipping clip_;
  const ClipVertex* v_;
  const WindowVertex* w_;
  const std::uint8_t* direct_;
  const std::uint8_t* edge_flag_;  // one per vertex, or one for all (mask 0)
  std::size_t edge_flag_mask_;
  Flat flat_;
  Map at_;
};

// The primitives of `n` vertices of `mode` (table 2.2).
template <typename Sink, typename Map>
void assemble(Assembler<Sink, Map>& as, GLenum mode, std::size_t n, bool pipeline, bool rect) {
  constexpr bool kAllEdges[3] = {true, true, true};
  switch (mode) {
    case GL_POINTS:
      for (std::size_t i = 0; i < n; ++i) as.point(i);
      break;
    case GL_LINES:
      for (std::size_t i = 0; i + 1 < n; i += 2) as.line(i, i + 1, true);
      break;
    case GL_LINE_STRIP:
      for (std::size_t i = 0; i + 1 < n; ++i) as.line(i, i + 1, i == 0);
      break;
    case GL_LINE_LOOP:
      if (n < 2) break;
      for (std::size_t i = 0; i + 1 < n; ++i) as.line(i, i + 1, i == 0);
      as.line(n - 1, 0, false);
      break;
    case GL_TRIANGLES:
      for (std::size_t i = 0; i + 2 < n; i += 3) {
        const bool e[3] = {as.flag(i), as.flag(i + 1), as.flag(i + 2)};
        as.emit(i, i + 1, i + 2, i + 2, e, true);
      }
      break;
    case GL_TRIANGLE_STRIP:
      // Odd triangles swap their first two vertices to keep a consistent winding; strip
      // and fan edges are all boundary edges.
      for (std::size_t i = 0; i + 2 < n; ++i) {
        const std::size_t odd = i & 1u;
        as.emit(i + odd, i + 1 - odd, i + 2, i + 2, kAllEdges, true);
      }
      break;
    case GL_TRIANGLE_FAN:
      for (std::size_t i = 1; i + 1 < n; ++i) as.emit(0, i, i + 1, i + 1, kAllEdges, true);
      break;
    case GL_QUADS:
      for (std::size_t i = 0; i + 3 < n; i += 4) {
        const bool f[4] = {as.flag(i), as.flag(i + 1), as.flag(i + 2), as.flag(i + 3)};
        as.quad(i, i + 1, i + 2, i + 3, i + 3, f, pipeline);
      }
      break;
    case GL_QUAD_STRIP:
      // Quad i is (2i, 2i+1, 2i+3, 2i+2) in GL's order, split like any quad; all strip
      // edges are boundary edges.
      for (std::size_t i = 0; i + 3 < n; i += 2) as.strip_quad(i, pipeline);
      break;
    case GL_POLYGON:
      if (rect && n == 4) {
        const bool f[4] = {as.flag(0), as.flag(1), as.flag(2), as.flag(3)};
        as.quad(0, 1, 2, 3, 0, f, pipeline);
        break;
      }
      // A fan emitted as (i+1, i+2, 0) so the first vertex, which provokes, comes last.
      for (std::size_t i = 0; i + 2 < n; ++i) {
        const bool e[3] = {as.flag(i + 1), i + 3 == n && as.flag(n - 1), i == 0 && as.flag(0)};
        as.emit(i + 1, i + 2, 0, 0, e, i == 0);
      }
      break;
    default:
      break;
  }
}

// The vertices of `v.clip` (transformed, with their outcodes) through assembly and
// clipping into `sink`, with window coordinates from `viewport` (in `v.window`, once
// per vertex that needs no clipping). `pipeline`: Mesa's draw module would run its
// pipeline for the batch, which decides how quads split.
template <typename Sink>
void assemble_into(Sink& sink, const ClipPlanes& planes, const ViewportTransform& viewport, const VertexBatch& batch,
                   AssemblyVertices& v, Flat flat, bool pipeline) {
  const std::size_t n = batch.primitive_vertices();
  const std::size_t count = v.clip.size();
  v.window.resize(count);
  v.direct.resize(count);
  WindowVertex* const window = v.window.data();
  std::uint8_t* const direct = v.direct.data();
  const ClipVertex* const clip = v.clip.data();
  for (std::size_t i = 0; i < count; ++i) {
    const bool d = !needs_clipping(clip[i]) && finite(clip[i].position);
    direct[i] = d ? 1 : 0;
    // Constructed in place: to_window's result is written straight into the cache (an
    // assignment would store a temporary and copy it, stalling on store forwarding).
    if (d) ::new (static_cast<void*>(window + i)) WindowVertex(viewport.to_window(clip[i]));
  }
  if (batch.elements.empty()) {
    Assembler as(sink, planes, viewport, v, batch.edge_flag, flat, InOrder{});
    assemble(as, batch.mode, n, pipeline, batch.rect);
  } else {
    Assembler as(sink, planes, viewport, v, batch.edge_flag, flat, ThroughElements{batch.elements.data()});
    assemble(as, batch.mode, n, pipeline, batch.rect);
  }
}

}  // namespace mgl::tnl
