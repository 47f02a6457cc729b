#include "lists/compiler.hpp"

#include "lists/record.hpp"
#include "pipeline/draw.hpp"
#include "vertex/array_fetch.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

namespace mgl {

ListCommand::ListCommand() = default;
ListCommand::ListCommand(ListCommand&&) noexcept = default;
ListCommand& ListCommand::operator=(ListCommand&&) noexcept = default;
ListCommand::~ListCommand() = default;
DisplayList::~DisplayList() = default;
ListState::ListState() : compiler(std::make_unique<ListCompiler>()) {}
ListState::~ListState() = default;

namespace {

// A quiet NaN with a payload no conversion of § 2.7 produces, and an edge flag that is
// neither true nor false.
constexpr float kSentinelFloat = std::bit_cast<float>(0x7FE5A5A5u);
constexpr std::uint8_t kSentinelFlag = 0xA5;

void set_sentinel(float& f) { f = kSentinelFloat; }
void set_sentinel(std::uint8_t& f) { f = kSentinelFlag; }
template <typename V>
void set_sentinel(V& v) {
  for (int i = 0; i < V::length(); ++i) v[i] = kSentinelFloat;
}
template <typename T>
bool is_sentinel(const T& v) {
  T s;
  set_sentinel(s);
  return std::memcmp(&s, &v, sizeof(T)) == 0;
}

// Appends vertices [begin, end) of `from`'s attribute arrays to `to`.
void append_range(VertexBatch& to, const VertexBatch& from, std::size_t begin, std::size_t end) {
  to.append(from, begin, end);
}

// Appends the primitive's vertices from the `begin`-th on (through its elements, if any)
// to `to`, which has none.
void append_vertices(VertexBatch& to, const VertexBatch& from, std::size_t begin) {
  if (from.elements.empty()) return append_range(to, from, begin, from.size());
  for (std::size_t k = begin; k < from.elements.size(); ++k) append_range(to, from, from.elements[k], from.elements[k] + 1);
}

// Stores each distinct vertex of `b` (all attributes bit for bit) once and the
// primitive's vertices as elements, so that replay transforms and lights each once,
// as Mesa's vbo_save merges a list's identical vertices. A vertex is a function of its
// attributes alone, so this draws the same bytes.
void deduplicate(ListVertices::Piece& p) {
  VertexBatch& b = p.vertices;
  const std::size_t n = b.size();
  if (n < 2 || !b.elements.empty()) return;
  using Key = std::array<std::uint32_t, 21 + 4 * (kMaxTextureUnits - 1)>;  // every attribute, in words
  const auto hash = [](const Key& k) {
    std::uint64_t h = 0xCBF29CE484222325ull;
    for (std::uint32_t w : k) h = (h ^ w) * 0x100000001B3ull;
    return h ^ (h >> 29);
  };
  // An open-addressed table of indices into `keys` (the distinct vertices' keys, in order
  // of first use): no allocation a vertex, as a node-based map would make.
  std::size_t slots = 16;
  while (slots < 2 * n) slots *= 2;
  constexpr std::uint32_t kEmpty = ~std::uint32_t{0};
  std::vector<std::uint32_t> table(slots, kEmpty);
  std::vector<Key> keys;
  keys.reserve(n);
  std::vector<std::uint32_t> elements(n), first_use;
  first_use.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    Key key{};
    std::size_t at = 0;
    const auto put = [&](const auto& v) {
      std::memcpy(key.data() + at, &v, sizeof v);
      at += (sizeof v + 3) / 4;
    };
    put(b.position[k]);
#define MGL_KEY(name, cur, vb) put(b.vb[k]);
    MGL_LIST_VERTEX_ATTRIBS(MGL_KEY)
#undef MGL_KEY
    std::size_t slot = static_cast<std::size_t>(hash(key)) & (slots - 1);
    while (table[slot] != kEmpty && keys[table[slot]] != key) slot = (slot + 1) & (slots - 1);
    if (table[slot] == kEmpty) {
      table[slot] = static_cast<std::uint32_t>(keys.size());
      keys.push_back(key);
      first_use.push_back(static_cast<std::uint32_t>(k));
    }
    elements[k] = table[slot];
  }
  if (keys.size() == n) return;  // all distinct: the batch stays as it is
  VertexBatch out;
  out.mode = b.mode;
  // The distinct vertices in order of first use, in runs of consecutive ones.
  for (std::size_t j = 0; j < first_use.size();) {
    std::size_t e = j + 1;
    while (e < first_use.size() && first_use[e] == first_use[e - 1] + 1) ++e;
    append_range(out, b, first_use[j], first_use[e - 1] + 1);
    j = e;
  }
  out.elements = std::move(elements);
  b = std::move(out);
  p.first_use = std::move(first_use);
}

// Pieces of a compiled primitive: six of immediate mode's (pipeline::kPieceVertices, whose
// parity rules they keep), the size the array draws use: a piece's transformed vertices
// stay in the cache, and more of the vertices it shares fall into one piece.
constexpr std::size_t kListPieceVertices = 6 * pipeline::kPieceVertices;

// Cuts a fused primitive into pieces of kListPieceVertices the way immediate mode cuts
// its own (vertices carried over as pipeline::piece_carry says), so that replay keeps each
// piece in the cache. Where primitives are independent of how the vertices are cut
// (all modes but quads, whose split Mesa decides per draw), the pieces draw the same as
// immediate mode's.
// (Line strips stay whole: whether they split depends on the stipple at execution, and
// the whole strip draws the same. Quads join the batch open at execution instead: see
// execute_vertices.)
void split_into_pieces(ListVertices& v) {
  const VertexBatch& b = v.vertices;
  const std::size_t n = b.size(), size = kListPieceVertices;
  const pipeline::PieceCarry carry = pipeline::piece_carry(b.mode, true);
  if (b.mode == GL_QUADS || n == 0) return;
  if (!carry.split || n <= size) {
    ListVertices::Piece p;
    p.vertices = std::move(v.vertices);
    v.pieces.push_back(std::move(p));
    v.vertices = VertexBatch{};
    v.vertices.mode = v.pieces.front().vertices.mode;
    return;
  }
  std::size_t next = 0;  // the first vertex in no piece yet
  while (next < n) {
    ListVertices::Piece p;
    p.vertices.mode = b.mode;
    if (next > 0) {
      p.has_first = carry.keep_first;
      if (p.has_first) append_range(p.vertices, b, 0, 1);
      p.source_begin = next - carry.keep_last;
      p.new_begin = p.vertices.size() + carry.keep_last;
    }
    const std::size_t end = std::min(n, next + (size - p.new_begin));
    append_range(p.vertices, b, p.source_begin, end);
    next = end;
    v.pieces.push_back(std::move(p));
  }
  v.vertices = VertexBatch{};
  v.vertices.mode = v.pieces.front().vertices.mode;
}

// Sets the first `count` vertices of one batch's attribute to `value`. A constant
// attribute with leading vertices to fill is the sentinel for all of them (pieces and
// deduplicated vertices keep their source's constant): it takes `value`.
template <typename T>
void fill_leading(VertexAttribute<T>& a, std::size_t count, const T& value) {
  if (!a.per_vertex()) return a.set_constant(value);
  std::fill_n(a.values().begin(), count, value);
}

// Sets the first `count` vertices of the primitive's `member` to `value`.
template <typename T, typename V>
void fill_leading(ListVertices& v, VertexAttribute<T>& (*member)(VertexBatch&), std::size_t count, const V& value) {
  if (v.pieces.empty()) return fill_leading(member(v.vertices), count, T(value));
  for (ListVertices::Piece& p : v.pieces) {
    VertexAttribute<T>& a = member(p.vertices);
    const std::size_t offset = p.has_first ? 1 : 0;
    if (!p.first_use.empty()) {
      // The vertices first used before the count-th of the primitive: a prefix of the
      // stored ones, which are in order of first use.
      const auto source = [&](std::size_t j) { return j < offset ? std::size_t{0} : p.source_begin + (j - offset); };
      std::size_t stored = 0;
      while (stored < p.first_use.size() && source(p.first_use[stored]) < count) ++stored;
      if (stored > 0) fill_leading(a, stored, T(value));
      continue;
    }
    if (!a.per_vertex()) {
      fill_leading(a, 0, T(value));
      continue;
    }
    std::vector<T>& values = a.values();
    if (p.has_first) values[0] = value;
    if (p.source_begin < count)
      std::fill_n(values.begin() + offset, std::min(count - p.source_begin, values.size() - offset), value);
  }
}

// How many leading vertices of `n` have the sentinel in `a`.
template <typename T>
std::size_t leading_sentinels(const VertexAttribute<T>& a, std::size_t n) {
  if (!a.per_vertex()) return is_sentinel(a.constant()) ? n : 0;
  std::size_t k = 0;
  while (k < n && is_sentinel(a.values()[k])) ++k;
  return k;
}

void reset_sentinels(CurrentState& s) {
#define MGL_SHADOW_RESET(name, cur, vb) set_sentinel(s.cur);
  MGL_LIST_VERTEX_ATTRIBS(MGL_SHADOW_RESET)
#undef MGL_SHADOW_RESET
}
void reset_shadow(ListCompiler& c) { reset_sentinels(c.shadow); }

// The attributes of MGL_LIST_VERTEX_ATTRIBS as bits of ListCompiler::defined_attribs.
enum AttribBit : std::uint32_t {
#define MGL_ATTRIB_INDEX(name, cur, vb) attrib_index_##name,
  MGL_LIST_VERTEX_ATTRIBS(MGL_ATTRIB_INDEX)
#undef MGL_ATTRIB_INDEX
};

// How many vertices of an unfinished primitive of `mode` with `count` vertices Mesa's
// list compiler carries over into the next vertex list (vbo_copy_vertices): when an
// attribute first appears in a list with such vertices before it, Mesa replays the list
// as immediate-mode calls.
std::size_t carried_vertices(GLenum mode, std::size_t count) {
  switch (mode) {
    case GL_POINTS: return 0;
    case GL_LINES: return count % 2;
    case GL_TRIANGLES: return count % 3;
    case GL_QUADS: return count % 4;
    case GL_LINE_STRIP: return std::min<std::size_t>(count, 1);
    default: return std::min<std::size_t>(count, 2);  // strips, fans, loops, polygons
  }
}

// Which attributes the run of `call` sets (a per-vertex command outside glBegin/glEnd,
// compiled): run against sentinels, with nothing else kept.
std::uint32_t attributes_set_by(Context& ctx, const std::function<void()>& call) {
  CurrentState probe = ctx.current;
  reset_sentinels(probe);
  std::swap(ctx.current, probe);
  const GLenum saved_error = ctx.error;
  const auto saved_material = ctx.lighting.material;
  ++ctx.lists.suppress;
  call();
  --ctx.lists.suppress;
  ctx.error = saved_error;
  ctx.lighting.material = saved_material;
  std::swap(ctx.current, probe);
  std::uint32_t bits = 0;
#define MGL_ATTRIB_SET(name, cur, vb) \
  if (!is_sentinel(probe.cur)) bits |= 1u << attrib_index_##name;
  MGL_LIST_VERTEX_ATTRIBS(MGL_ATTRIB_SET)
#undef MGL_ATTRIB_SET
  return bits;
}

void open_part(ListCompiler& c) {
  c.part = std::make_unique<ListVertices>();
  reset_shadow(c);
  c.part->vertices.start(c.mode, c.shadow);
}

// Ends the run of vertices collected since glBegin or the last other command.
void close_part(Context& ctx) {
  ListCompiler& c = *ctx.lists.compiler;
  ListVertices& v = *c.part;
  bool any = v.vertices.size() > 0;
#define MGL_PART_SCAN(name, cur, vb)                                               \
  {                                                                          \
    v.inherited_##name = leading_sentinels(v.vertices.vb, v.vertices.size()); \
    v.defined_##name = !is_sentinel(c.shadow.cur);                            \
    any = any || v.defined_##name;                                            \
  }
  MGL_LIST_VERTEX_ATTRIBS(MGL_PART_SCAN)
#undef MGL_PART_SCAN
  // Mesa's loopback (ListCompiler::loopback): an attribute first set in the list after
  // vertices of this primitive that it would carry over.
#define MGL_PART_LOOPBACK(name, cur, vb)                                                                  \
  if (v.defined_##name) {                                                                               \
    const std::uint32_t bit = 1u << attrib_index_##name;                                                \
    if (v.inherited_##name > 0 && !(c.defined_attribs & bit) &&                                         \
        carried_vertices(c.mode, c.primitive_vertices + v.inherited_##name) > 0)                        \
      c.loopback = true;                                                                                \
    c.defined_attribs |= bit;                                                                           \
  }
  MGL_LIST_VERTEX_ATTRIBS(MGL_PART_LOOPBACK)
#undef MGL_PART_LOOPBACK
  c.primitive_vertices += v.vertices.size();
  v.final_current = c.shadow;
  if (any) {
    ListCommand cmd;
    cmd.kind = ListCommand::Kind::Vertices;
    cmd.mode = c.mode;
    cmd.vertices = std::move(c.part);
    ctx.lists.building->commands.push_back(std::move(cmd));
  }
  open_part(c);
}

void run_suppressed(Context& ctx, const std::function<void()>& call) {
  ++ctx.lists.suppress;
  call();
  --ctx.lists.suppress;
}

// Runs a per-vertex command at compile time into the compiler's batch, with the shadow
// as the current values. Its errors (there are none for valid per-vertex commands
// inside glBegin/glEnd) belong to execution, not to compilation.
void run_into_part(Context& ctx, const std::function<void()>& call) {
  ListCompiler& c = *ctx.lists.compiler;
  std::swap(ctx.current, c.shadow);
  std::swap(ctx.batch, c.part->vertices);
  const GLenum saved_mode = ctx.begin_mode;
  const GLenum saved_error = ctx.error;
  // glColor under GL_COLOR_MATERIAL also sets the current material: not at compile time.
  const auto saved_material = ctx.lighting.material;
  ctx.begin_mode = c.mode;
  ctx.lists.compiling_vertices = true;
  run_suppressed(ctx, call);
  ctx.lists.compiling_vertices = false;
  ctx.begin_mode = saved_mode;
  ctx.error = saved_error;
  ctx.lighting.material = saved_material;
  std::swap(ctx.batch, c.part->vertices);
  std::swap(ctx.current, c.shadow);
}

void push(Context& ctx, ListCommand cmd) {
  const bool execute = ctx.lists.mode == GL_COMPILE_AND_EXECUTE;
  std::vector<ListCommand>& cmds = ctx.lists.building->commands;
  cmds.push_back(std::move(cmd));
  if (!execute) return;
  const ListCommand& c = cmds.back();
  switch (c.kind) {
    case ListCommand::Kind::Call: run_suppressed(ctx, c.call); break;
    case ListCommand::Kind::Begin: run_suppressed(ctx, [&] { mglBegin(c.mode); }); break;
    case ListCommand::Kind::End: run_suppressed(ctx, [] { mglEnd(); }); break;
    default: break;
  }
}

}  // namespace

namespace lists {

void store(Context& ctx, std::function<void()> call, Role role) {
  ListCompiler& c = *ctx.lists.compiler;
  if (c.in_primitive) {
    if (role == Role::vertex) {
      run_into_part(ctx, call);
      if (ctx.lists.mode == GL_COMPILE_AND_EXECUTE) run_suppressed(ctx, call);
      return;
    }
    // Anything else inside glBegin/glEnd (glCallList, glMaterial, an illegal command)
    // keeps its place between the vertices; what follows inherits afresh.
    close_part(ctx);
  } else if (role == Role::vertex) {
    c.defined_attribs |= attributes_set_by(ctx, call);
  }
  ListCommand cmd;
  cmd.call = std::move(call);
  push(ctx, std::move(cmd));
}

bool record_begin(GLenum mode) {
  Context* ctx = current_context();
  if (!ctx || !ctx->lists.recording()) return false;
  ListCompiler& c = *ctx->lists.compiler;
  if (c.in_primitive) close_part(*ctx);
  ListCommand cmd;
  cmd.kind = ListCommand::Kind::Begin;
  cmd.mode = mode;
  push(*ctx, std::move(cmd));
  // A nested glBegin is an error at execution and changes nothing here; an invalid mode
  // opens no primitive (its vertices replay as calls, outside glBegin/glEnd).
  if (!c.in_primitive && mode <= GL_POLYGON) {
    c.in_primitive = true;
    c.mode = mode;
    c.primitive_vertices = 0;
    open_part(c);
  }
  return true;
}

bool record_end() {
  Context* ctx = current_context();
  if (!ctx || !ctx->lists.recording()) return false;
  ListCompiler& c = *ctx->lists.compiler;
  const bool closing = c.in_primitive;
  if (closing) {
    close_part(*ctx);
    c.in_primitive = false;
    c.part.reset();
  }
  std::vector<ListCommand>& cmds = ctx->lists.building->commands;
  const std::size_t n = cmds.size();
  // glBegin, one run of vertices, glEnd: one ready-made batch (already executed under
  // GL_COMPILE_AND_EXECUTE by the calls as they came).
  if (closing && n >= 2 && cmds[n - 1].kind == ListCommand::Kind::Vertices &&
      cmds[n - 2].kind == ListCommand::Kind::Begin) {
    ListCommand draw = std::move(cmds[n - 1]);
    draw.kind = ListCommand::Kind::Draw;
    cmds.pop_back();
    cmds.pop_back();
    const bool execute = ctx->lists.mode == GL_COMPILE_AND_EXECUTE;
    split_into_pieces(*draw.vertices);
    for (ListVertices::Piece& p : draw.vertices->pieces) deduplicate(p);
    cmds.push_back(std::move(draw));
    if (execute) run_suppressed(*ctx, [] { mglEnd(); });
    return true;
  }
  ListCommand cmd;
  cmd.kind = ListCommand::Kind::End;
  push(*ctx, std::move(cmd));
  return true;
}

bool inside_begin_end_while_compiling(const Context& ctx) {
  return ctx.lists.recording() && (ctx.lists.compiler->in_primitive || ctx.inside_begin_end());
}

bool record_array_draw(GLenum mode, std::size_t count, const std::function<std::int64_t(std::size_t)>& index) {
  Context* ctx = current_context();
  if (!ctx || !ctx->lists.recording() || inside_begin_end_while_compiling(*ctx)) return false;
  const auto elements = [count, &index] {
    for (std::size_t k = 0; k < count; ++k) {
      const std::int64_t i = index(k);
      if (i <= std::numeric_limits<GLint>::max()) mglArrayElement(static_cast<GLint>(i));
    }
  };
  mglBegin(mode);
  // The glArrayElement calls fold into the open primitive as store() folds each one, but
  // with the compile-time state swapped in once for the whole draw, not once a vertex (a
  // closure, two state swaps and a material copy each: 2,000 instructions a vertex, 8 s
  // of CPU under ASan for one fuzz input's draws).
  if (ctx->lists.compiler->in_primitive) {
    run_into_part(*ctx, elements);
    if (ctx->lists.mode == GL_COMPILE_AND_EXECUTE) run_suppressed(*ctx, elements);
  } else {
    elements();
  }
  mglEnd();
  return true;
}

bool record_array_element(GLint i) {
  Context* ctx = current_context();
  if (!ctx || !ctx->lists.recording() || ctx->lists.compiler->in_primitive) return false;
  // A negative index is ignored, as when executed.
  if (i < 0) return true;
  CurrentState values = ctx->current;
  glm::vec4 p;
  const ClientArrayState& a = ctx->arrays;
  const bool has_vertex = ArrayFetch(a).array_element(static_cast<std::uint64_t>(i), values, p);
  // In the order of ArrayFetch: attributes, then the vertex.
  if (a.color.enabled) mglColor4f(values.color.r, values.color.g, values.color.b, values.color.a);
  if (a.secondary_color.enabled)
    mglSecondaryColor3f(values.secondary_color.r, values.secondary_color.g, values.secondary_color.b);
  if (a.normal.enabled) mglNormal3f(values.normal.x, values.normal.y, values.normal.z);
  for (std::size_t u = 0; u < a.texcoord.size(); ++u)
    if (a.texcoord[u].enabled)
      mglMultiTexCoord4f(GLenum(GL_TEXTURE0 + u), values.texcoord[u].s, values.texcoord[u].t, values.texcoord[u].p,
                         values.texcoord[u].q);
  if (a.fog_coord.enabled) mglFogCoordf(values.fog_coord);
  if (a.edge_flag.enabled) mglEdgeFlag(values.edge_flag ? GL_TRUE : GL_FALSE);
  if (has_vertex) mglVertex4f(p.x, p.y, p.z, p.w);
  return true;
}

void start_compilation(Context& ctx) {
  ListCompiler& c = *ctx.lists.compiler;
  c.loopback = false;
  c.defined_attribs = 0;
}

void note_call_list(Context& ctx) {
  if (ctx.lists.compiler->in_primitive) ctx.lists.compiler->loopback = true;
}

void finish_compilation(Context& ctx) {
  ListCompiler& c = *ctx.lists.compiler;
  if (c.in_primitive) {
    close_part(ctx);
    c.loopback = true;
  }
  c.in_primitive = false;
  c.part.reset();
  ctx.lists.building->indexed = !c.loopback;
}

void begin_list_primitive(Context& ctx, GLenum mode) {
  // A glBegin inside glBegin/glEnd fails and marks nothing.
  const bool own_draw = mode == GL_QUADS && ctx.lists.executing_indexed && !ctx.inside_begin_end();
  if (own_draw && ctx.batch_pending) pipeline::draw_pending_vertices(ctx);
  mglBegin(mode);
  if (own_draw && ctx.inside_begin_end()) ctx.batch.indexed = true;
}

void end_list_primitive(Context& ctx) {
  mglEnd();
  if (ctx.batch_pending && ctx.batch.indexed) pipeline::draw_pending_vertices(ctx);
}

void execute_vertices(Context& ctx, ListVertices& v, GLenum mode, bool draw) {
  // Called between glBegin and glEnd, exactly what the unfused commands do there.
  if (draw && ctx.inside_begin_end()) {
    mglBegin(mode);
    execute_vertices(ctx, v, mode, false);
    mglEnd();
    return;
  }
  // Quads go through a batch (a quad's vertices are not stored in pieces). In an indexed
  // list (DisplayList::indexed) they are a draw of their own, drawn at once and marked
  // indexed: llvmpipe splits indexed quads along q1-q3 (pipeline/draw.cpp), and Mesa
  // draws the immediate-mode vertices pending before the list first. Replayed as
  // immediate-mode calls (Mesa's loopback) they join the batch open at execution as
  // direct calls would: the batch decides how they are split (api/begin_end.cpp).
  if (draw && mode == GL_QUADS) {
    begin_list_primitive(ctx, mode);
    execute_vertices(ctx, v, mode, false);
    if (ctx.inside_begin_end()) {
      VertexBatch& b = ctx.batch;
      // A colour the run gives first after whole quads: Mesa's list compiler stored the
      // quads before it in a vertex list of their own, without the colour
      // (upgrade_vertex's wrap_buffers), which draws it as a constant.
      const std::size_t k = v.inherited_color;
      if (v.defined_color && k > 0 && k % 4 == 0 && k < b.size() && v.vertices.elements.empty() &&
          b.size() == v.vertices.size() && b.material_changes.empty())
        pipeline::draw_leading_without_color(ctx, k);
    }
    end_list_primitive(ctx);
    return;
  }
#define MGL_FILL_INHERITED(name, cur, vb)                                                                    \
  if (v.inherited_##name > 0 &&                                                                         \
      (!v.filled_##name || std::memcmp(&v.filled_value_##name, &ctx.current.cur, sizeof ctx.current.cur) != 0)) { \
    fill_leading(v, +[](VertexBatch& b) -> auto& { return b.vb; }, v.inherited_##name, ctx.current.cur); \
    v.filled_##name = true;                                                                             \
    v.filled_value_##name = ctx.current.cur;                                                            \
  }
  MGL_LIST_VERTEX_ATTRIBS(MGL_FILL_INHERITED)
#undef MGL_FILL_INHERITED
  // A run that never gives the colour, in a list that gave none before it, has no colour
  // in Mesa's stored vertex list: Mesa's fragment program reads the current colour as a
  // constant (VertexBatch::color_varies).
  const bool color_given = v.defined_color || v.inherited_color == 0;
  const bool secondary_given = v.defined_secondary_color || v.inherited_secondary_color == 0;
  if (draw) {
    // After the immediate-mode vertices still pending (a new glBegin of another batch
    // would draw them first).
    if (ctx.batch_pending) pipeline::draw_pending_vertices(ctx);
    v.vertices.color_varies = color_given;
    v.vertices.secondary_varies = secondary_given;
    if (v.pieces.empty()) pipeline::draw_batch(ctx, v.vertices);
    for (ListVertices::Piece& p : v.pieces) {
      p.vertices.color_varies = color_given;
      p.vertices.secondary_varies = secondary_given;
      pipeline::draw_batch(ctx, p.vertices);
    }
  } else if (ctx.inside_begin_end()) {
    if (v.pieces.empty()) append_vertices(ctx.batch, v.vertices, 0);
    for (const ListVertices::Piece& p : v.pieces) append_vertices(ctx.batch, p.vertices, p.new_begin);
    ctx.batch.color_varies = ctx.batch.color_varies || color_given;
    ctx.batch.secondary_varies = ctx.batch.secondary_varies || secondary_given;
  }
#define MGL_SET_FINAL(name, cur, vb) \
  if (v.defined_##name) ctx.current.cur = v.final_current.cur;
  MGL_LIST_VERTEX_ATTRIBS(MGL_SET_FINAL)
#undef MGL_SET_FINAL
  if (ctx.inside_begin_end()) ctx.batch.follow(ctx.current);  // the vertices to come have them
  // What glColor does beside setting the colour (§ 2.14.3).
  if (v.defined_color && ctx.enabled[GL_COLOR_MATERIAL]) track_color_material(ctx.lighting, ctx.current.color);
}

}  // namespace lists

}  // namespace mgl
