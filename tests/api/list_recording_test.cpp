// Every GL 1.0-1.5 command in a display list or not, as GL 1.5 § 5.4 says: the table is
// generated from the registry's command list (tools/gen/gen_gl.py --out-list-cases), so
// a command added to the API is checked without anyone listing it here. Each command is
// called alone between glNewList(GL_COMPILE) and glEndList with placeholder arguments;
// the test counts what the list holds (miniGL's own list, hence miniGL alone) and checks
// that compiling raised no error: a compiled command validates when it executes.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "state/list_state.hpp"
#include "state/context.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace {

// What the placeholder pointer arguments point at (large enough for any count that a
// command with zero arguments reads).
alignas(16) unsigned char list_case_zeros[1 << 16];

struct ListCase {
  const char* name;
  bool compiled;  // by § 5.4
  void (*call)();
};

const ListCase kCases[] = {
#define MGL_LIST_CASE(name, compiled, ...) {#name, compiled, [] { __VA_ARGS__; }},
#include "list_cases.inc"
#undef MGL_LIST_CASE
};

// glMultiDrawArrays and glMultiDrawElements compile as the loop of draws that § 2.8
// defines them by (as Mesa compiles them): with the placeholders' draw count of 0 that is
// nothing, as executing them does nothing. They are checked with one draw below.
bool compiles_as_its_loop(const std::string& name) {
  return name == "glMultiDrawArrays" || name == "glMultiDrawElements";
}

std::size_t compiled_commands(GLuint list) {
  const mgl::Context* ctx = mgl::current_context();
  const auto it = ctx->lists.lists.find(list);
  return it == ctx->lists.lists.end() ? 0 : it->second->commands.size();
}

}  // namespace

TEST_CASE("lists: every GL 1.5 command is compiled or executed as § 5.4 says", "[lists]") {
  std::vector<std::uint8_t> buffer(8 * 8 * 4, 0);
  OSMesaContext osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  REQUIRE(OSMesaMakeCurrent(osmesa, buffer.data(), GL_UNSIGNED_BYTE, 8, 8) == GL_TRUE);
  // glArrayElement compiles as the calls it makes: give it a vertex to read.
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, list_case_zeros);
  std::size_t compiled = 0, executed = 0;
  for (const ListCase& c : kCases) {
    const std::string name = c.name;
    if (name == "glNewList" || name == "glEndList") continue;  // they delimit the list
    INFO(name);
    while (glGetError() != GL_NO_ERROR) {
    }
    glNewList(100, GL_COMPILE);
    c.call();
    glEndList();
    const std::size_t n = compiled_commands(100);
    if (compiles_as_its_loop(name)) {
      CHECK(n == 0);
    } else if (c.compiled) {
      CHECK(n > 0);
      CHECK(glGetError() == GL_NO_ERROR);
      ++compiled;
    } else {
      CHECK(n == 0);
      ++executed;
    }
    glDeleteLists(100, 1);
  }
  while (glGetError() != GL_NO_ERROR) {
  }
  const GLint first[1] = {0};
  const GLsizei count[1] = {1};
  const GLubyte index[1] = {0};
  const void* indices[1] = {index};
  glNewList(100, GL_COMPILE);
  glMultiDrawArrays(GL_POINTS, first, count, 1);
  glEndList();
  CHECK(compiled_commands(100) > 0);
  glNewList(100, GL_COMPILE);
  glMultiDrawElements(GL_POINTS, count, GL_UNSIGNED_BYTE, indices, 1);
  glEndList();
  CHECK(compiled_commands(100) > 0);
  CHECK(glGetError() == GL_NO_ERROR);
  // The registry's GL 1.0-1.5: hundreds of compiled commands, the § 5.4 exceptions.
  CHECK(compiled > 300);
  CHECK(executed > 60);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(osmesa);
}
