#include "tnl/assemble.hpp"

#include "setup/setup.hpp"
#include "state/context.hpp"
#include "tnl/clip.hpp"
#include "tnl/transform.hpp"

namespace mgl::tnl {

namespace {

class Assembler {
 public:
  Assembler(setup::Setup& setup, const ClipPlanes& planes, const std::vector<ClipVertex>& v,
            const std::vector<std::uint8_t>& edge_flag, bool flat)
      : setup_(setup), planes_(planes), v_(v), edge_flag_(edge_flag), flat_(flat) {}

  void point(std::size_t a) { clip_point(setup_, planes_, v_[a]); }

  // `restart` starts the line stipple pattern again at this segment (§ 3.4.2): at every
  // independent segment, and at the first segment of a strip or loop.
  void line(std::size_t a, std::size_t b, bool restart) {
    if (!flat_) return clip_line(setup_, planes_, v_[a], v_[b], restart);
    ClipVertex va = v_[a];
    va.varying = v_[b].varying;  // the second vertex provokes (table 2.2)
    clip_line(setup_, planes_, va, v_[b], restart);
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
  // (a, a+1, a+3, a+2); Mesa emits it as (a+2, a, a+3) and (a, a+1, a+3).
  void strip_quad(std::size_t a) {
    constexpr bool first[3] = {true, false, true};
    constexpr bool second[3] = {true, true, false};
    emit(a + 2, a, a + 3, a + 3, first, true);
    emit(a, a + 1, a + 3, a + 3, second, false);
  }

  // `edge[i]` flags the edge from the i-th to the next vertex of this triangle;
  // `restart` marks the first triangle of a primitive (for the stipple of its outline).
  void emit(std::size_t a, std::size_t b, std::size_t c, std::size_t provoking, const bool edge[3], bool restart) {
    if (!flat_) return clip_triangle(setup_, planes_, v_[a], v_[b], v_[c], edge, restart);
    ClipVertex t[3] = {v_[a], v_[b], v_[c]};
    for (ClipVertex& x : t) x.varying = v_[provoking].varying;
    clip_triangle(setup_, planes_, t[0], t[1], t[2], edge, restart);
  }

  bool flag(std::size_t i) const { return edge_flag_[i] != 0; }

 private:
  setup::Setup& setup_;
  const ClipPlanes& planes_;
  const std::vector<ClipVertex>& v_;
  const std::vector<std::uint8_t>& edge_flag_;
  bool flat_;
};

// Whether Mesa's draw module would run this batch through its pipeline stages rather
// than hand it straight to llvmpipe, which changes how it splits quads.
bool needs_draw_pipeline(const Context& ctx, const std::vector<ClipVertex>& v) {
  if (ctx.polygon.front_mode != GL_FILL || ctx.polygon.back_mode != GL_FILL) return true;
  if (ctx.enabled[GL_POLYGON_STIPPLE]) return true;
  for (const ClipVertex& x : v)
    if (needs_clipping(x)) return true;
  return false;
}

}  // namespace

void draw_batch(Context& ctx, const VertexBatch& batch) {
  const std::size_t n = batch.size();
  if (n == 0 || !ctx.framebuffer.attached()) return;
  ClipPlanes planes;
  for (int i = 0; i < kMaxUserClipPlanes; ++i)
    if (ctx.enabled[static_cast<GLenum>(GL_CLIP_PLANE0 + i)]) planes.user_planes |= 1u << i;
  transform(ctx, batch, planes, ctx.clip_vertices);
  setup::Setup setup(ctx);
  Assembler as(setup, planes, ctx.clip_vertices, batch.edge_flag, ctx.lighting.shade_model == GL_FLAT);
  const bool pipeline = batch.indexed || needs_draw_pipeline(ctx, ctx.clip_vertices);
  constexpr bool kAllEdges[3] = {true, true, true};

  switch (batch.mode) {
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
      for (std::size_t i = 0; i + 3 < n; i += 2) as.strip_quad(i);
      break;
    case GL_POLYGON:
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

}  // namespace mgl::tnl
