// gluErrorString, gluGetString, gluCheckExtension (GLU 1.3 §§ 2, 3). The strings are
// GLU's own, word for word as SGI's libGLU returns them, since programs print them.
#include <GL/gl.h>
#include <GL/glu.h>

#include "error_strings.hpp"

#include <cstring>
#include <string_view>

namespace {

struct TokenString {
  GLenum token;
  const char* text;
};

constexpr TokenString kErrors[] = {
    {GL_NO_ERROR, "no error"},
    {GL_INVALID_ENUM, "invalid enumerant"},
    {GL_INVALID_VALUE, "invalid value"},
    {GL_INVALID_OPERATION, "invalid operation"},
    {GL_STACK_OVERFLOW, "stack overflow"},
    {GL_STACK_UNDERFLOW, "stack underflow"},
    {GL_OUT_OF_MEMORY, "out of memory"},
    {0x8031 /* GL_TABLE_TOO_LARGE */, "table too large"},
    {0x0506 /* GL_INVALID_FRAMEBUFFER_OPERATION_EXT */, "invalid framebuffer operation"},
    {GLU_INVALID_ENUM, "invalid enumerant"},
    {GLU_INVALID_VALUE, "invalid value"},
    {GLU_OUT_OF_MEMORY, "out of memory"},
    {GLU_INCOMPATIBLE_GL_VERSION, "incompatible gl version"},
    {GLU_INVALID_OPERATION, "invalid operation"},
};

const GLubyte* bytes(const char* s) { return reinterpret_cast<const GLubyte*>(s); }

}  // namespace

extern "C" {

const GLubyte* GLAPIENTRY gluErrorString(GLenum error) {
  for (const TokenString& e : kErrors)
    if (e.token == error) return bytes(e.text);
  if (error >= GLU_NURBS_ERROR1 && error <= GLU_NURBS_ERROR37)
    return bytes(mgl::glu::nurbs_error_string(static_cast<int>(error - GLU_NURBS_ERROR1 + 1)));
  if (error >= GLU_TESS_ERROR1 && error <= GLU_TESS_ERROR6)
    return bytes(mgl::glu::tess_error_string(static_cast<int>(error - GLU_TESS_ERROR1 + 1)));
  return nullptr;
}

// GLU 1.3 with libGLU's two extensions, both NURBS features miniGL's GLU has: the
// GLU_NURBS_TESSELLATOR mode and the object-space sampling methods.
const GLubyte* GLAPIENTRY gluGetString(GLenum name) {
  if (name == GLU_VERSION) return bytes("1.3");
  if (name == GLU_EXTENSIONS) return bytes("GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess ");
  return nullptr;
}

// Whole blank-separated words only, so that GL_EXT_texture does not match
// GL_EXT_texture3D.
GLboolean GLAPIENTRY gluCheckExtension(const GLubyte* extName, const GLubyte* extString) {
  if (extName == nullptr || extString == nullptr) return GL_FALSE;
  const std::string_view name(reinterpret_cast<const char*>(extName));
  std::string_view rest(reinterpret_cast<const char*>(extString));
  while (!rest.empty()) {
    const std::size_t start = rest.find_first_not_of(' ');
    if (start == std::string_view::npos) break;
    rest.remove_prefix(start);
    const std::size_t end = rest.find(' ');
    const std::string_view word = rest.substr(0, end);
    if (word == name) return GL_TRUE;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end);
  }
  return GL_FALSE;
}

}  // extern "C"
