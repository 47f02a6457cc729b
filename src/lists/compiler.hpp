// The display-list compiler's treatment of glBegin/glEnd (GL 1.5 § 5.4 with § 2.6-2.7).
//
// Between a compiled glBegin and glEnd, per-vertex commands run at compile time against
// a shadow of the current values into a VertexBatch. The shadow starts with every
// attribute set to a sentinel bit pattern that no GL command produces, so after the run
// the compiler knows, per attribute, how many leading vertices were issued before the
// list set it: those take the current value when the list executes.
#pragma once

#include "state/list_state.hpp"
#include "state/context.hpp"
#include "state/vertex_batch.hpp"

#include <type_traits>
#include <utility>

namespace mgl {

// The per-vertex attributes a compiled primitive carries: (name, member of CurrentState,
// member of VertexBatch). A new per-vertex attribute is added here and nowhere else in
// the list compiler.
#define MGL_LIST_VERTEX_ATTRIBS(X)                                                                      \
  X(color, color, color) X(secondary_color, secondary_color, secondary_color) X(normal, normal, normal) \
  X(texcoord, texcoord[0], texcoord[0]) X(texcoord1, texcoord[1], texcoord[1])                         \
  X(texcoord2, texcoord[2], texcoord[2]) X(texcoord3, texcoord[3], texcoord[3])                         \
  X(texcoord4, texcoord[4], texcoord[4]) X(texcoord5, texcoord[5], texcoord[5])                         \
  X(texcoord6, texcoord[6], texcoord[6]) X(texcoord7, texcoord[7], texcoord[7])                         \
  X(fog_coord, fog_coord, fog_coord) X(edge_flag, edge_flag, edge_flag)

struct ListVertices {
  VertexBatch vertices;
  // A fused glBegin/glEnd (but quads) is stored in pieces cut as immediate mode cuts its
  // own (pipeline::piece_carry; one piece if it does not split), ready to replay without
  // copying; `vertices` is then empty. A piece holds vertex 0 first if `has_first`, then vertices source_begin,
  // source_begin + 1, … of the primitive; those from `new_begin` on are not carried over
  // from the previous piece.
  // A piece's vertices may be stored once each with the primitive as elements
  // (VertexBatch::elements); `first_use` then gives, per stored vertex, the position in
  // the piece's primitive of its first use.
  struct Piece {
    VertexBatch vertices;
    bool has_first = false;
    std::size_t source_begin = 0;
    std::size_t new_begin = 0;
    std::vector<std::uint32_t> first_use;
  };
  std::vector<Piece> pieces;
  // Per attribute: how many leading vertices take the current value at execution, and
  // whether the run set the attribute (its last value then becomes current).
// The inherited vertices hold the value of the last execution (`filled_`), so a list
// replayed under the same current values writes nothing.
#define MGL_LIST_ATTRIB_FIELDS(name, cur, vb) \
  std::size_t inherited_##name = 0;           \
  bool defined_##name = false;                \
  bool filled_##name = false;                 \
  std::remove_cvref_t<decltype(std::declval<CurrentState&>().cur)> filled_value_##name{};
  MGL_LIST_VERTEX_ATTRIBS(MGL_LIST_ATTRIB_FIELDS)
#undef MGL_LIST_ATTRIB_FIELDS
  CurrentState final_current;
};

struct ListCompiler {
  bool in_primitive = false;  // between a compiled glBegin (valid mode) and glEnd
  GLenum mode = 0;
  std::unique_ptr<ListVertices> part;  // vertices since glBegin or the last other command
  CurrentState shadow;
  // Mesa replays a list's vertices as immediate-mode calls (vbo_save's "loopback", which
  // splits quads as glBegin/glEnd does) when the list has a vertex that takes an attribute
  // from the current state while a later vertex of its primitive gives it
  // (upgrade_vertex's dangling_attr_ref: the attribute first set in the list with
  // vertices of an unfinished primitive before it, vbo_copy_vertices' count), glCallList
  // between glBegin and glEnd (dlist_fallback), or glEndList inside glBegin/glEnd.
  bool loopback = false;
  std::uint32_t defined_attribs = 0;
  std::size_t primitive_vertices = 0;  // of the open primitive, in parts closed so far  // the attributes the list has set so far, one bit each
};

namespace lists {
// Executes a compiled run of vertices: `draw` submits it as a whole primitive (a fused
// glBegin/glEnd), otherwise its vertices join the primitive open at execution.
void execute_vertices(Context& ctx, ListVertices& v, GLenum mode, bool draw);
// glBegin and glEnd as an executing list calls them: quads of an indexed list are a draw
// of their own (see execute_vertices).
void begin_list_primitive(Context& ctx, GLenum mode);
void end_list_primitive(Context& ctx);
// Closes the compiler's open primitive at glEndList.
void finish_compilation(Context& ctx);
// glNewList: a new list sets no attributes yet.
void start_compilation(Context& ctx);
// glCallList or glCallLists while compiling: between glBegin and glEnd Mesa replays the
// list as immediate-mode calls.
void note_call_list(Context& ctx);
}  // namespace lists

}  // namespace mgl
