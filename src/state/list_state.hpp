// Display-list state (GL 1.5 § 5.4, table 6.30): the lists by name, glListBase, the
// list being compiled, and the compiler's view of an open glBegin/glEnd.
//
// A compiled list is a sequence of ListCommands. Most are recorded calls: the entry
// point and its arguments (pointer arguments copied by value), replayed by calling the
// entry point again, so that a compiled command validates and raises its errors when it
// is executed, as § 5.4 requires. Runs of vertices between glBegin and glEnd are compiled
// into ready-made VertexBatches instead (ListVertices) that replay straight into the
// vertex path; see src/lists/record.hpp for how entry points are
// recorded and src/lists/compiler.hpp for the vertex batches.
#pragma once


#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <unordered_map>
#include <vector>

namespace mgl {

inline constexpr int kMaxListNesting = 64;  // GL_MAX_LIST_NESTING, as Mesa

// Vertices compiled from a glBegin/glEnd (src/lists/compiler.hpp).
struct ListVertices;
// The compiler's state for an open glBegin in the list being compiled.
struct ListCompiler;

struct ListCommand {
  enum class Kind : std::uint8_t {
    Call,      // a recorded entry point
    Begin,     // glBegin(mode)
    End,       // glEnd
    Vertices,  // vertices (and attributes) issued inside a glBegin/glEnd, appended
    Draw,      // glBegin(mode), vertices, glEnd fused into one batch
  };
  Kind kind = Kind::Call;
  GLenum mode = 0;
  std::function<void()> call;
  std::unique_ptr<ListVertices> vertices;

  ListCommand();
  ListCommand(ListCommand&&) noexcept;
  ListCommand& operator=(ListCommand&&) noexcept;
  ~ListCommand();
};

struct DisplayList {
  std::vector<ListCommand> commands;
  // Whether Mesa draws the list's vertices through an index buffer, as it draws every
  // list (vbo_save_api.c, compile_vertex_list), which decides how quads are split; false
  // when it replays them as immediate-mode calls instead (vbo's "loopback"; see
  // ListCompiler::loopback).
  bool indexed = true;
  ~DisplayList();
};

struct ListState {
  std::unordered_map<GLuint, std::shared_ptr<DisplayList>> lists;
  GLuint max_name = 0;  // the largest name ever used: glGenLists continues after it, as Mesa
  GLuint base = 0;      // glListBase

  // Compilation (glNewList .. glEndList).
  std::shared_ptr<DisplayList> building;
  GLuint index = 0;  // GL_LIST_INDEX
  GLenum mode = 0;   // GL_LIST_MODE
  int suppress = 0;  // > 0 while a recorded command runs: its own calls are not recorded again

  std::unique_ptr<ListCompiler> compiler;

  int call_depth = 0;  // nesting of glCallList at execution
  bool executing_indexed = false;  // the innermost list executing is DisplayList::indexed
  // True while per-vertex commands run at compile time into a compiled batch: the batch
  // is not drawn in pieces then (api/begin_end.cpp).
  bool compiling_vertices = false;

  bool recording() const { return building && suppress == 0; }

  ListState();
  ~ListState();
  ListState(const ListState&) = delete;
  ListState& operator=(const ListState&) = delete;
};

}  // namespace mgl
