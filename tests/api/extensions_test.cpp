// GL_EXTENSIONS and OSMesaGetProcAddress against Mesa's OSMesa in the same process.
// This file sees miniGL's headers; Mesa's entry points are found by their plain names
// with dlsym (Mesa's libOSMesa is linked into api_tests for the differential tests).
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <catch2/catch.hpp>

#include <dlfcn.h>

#include <cstddef>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace mgl::api {
struct ProcEntry {
  const char* name;
  void (*address)();
};
extern const ProcEntry kProcTable[];
extern const std::size_t kProcCount;
}  // namespace mgl::api

namespace {

template <typename F>
F mesa(const char* name) {
  void* p = dlsym(RTLD_DEFAULT, name);
  REQUIRE(p != nullptr);
  return reinterpret_cast<F>(p);
}

std::vector<std::string> words(const char* s) {
  std::vector<std::string> out;
  std::istringstream in(s ? s : "");
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

struct MesaContext {
  using Create = void* (*)(GLenum, GLint, GLint, GLint, void*);
  using MakeCurrent = GLboolean (*)(void*, void*, GLenum, GLsizei, GLsizei);
  using Destroy = void (*)(void*);
  unsigned char buffer[8 * 8 * 4] = {};
  void* ctx = nullptr;
  MesaContext() {
    ctx = mesa<Create>("OSMesaCreateContextExt")(OSMESA_RGBA, 24, 8, 0, nullptr);
    REQUIRE(ctx != nullptr);
    REQUIRE(mesa<MakeCurrent>("OSMesaMakeCurrent")(ctx, buffer, GL_UNSIGNED_BYTE, 8, 8));
  }
  ~MesaContext() {
    mesa<MakeCurrent>("OSMesaMakeCurrent")(nullptr, nullptr, 0, 0, 0);
    mesa<Destroy>("OSMesaDestroyContext")(ctx);
  }
  std::vector<std::string> extensions() {
    return words(reinterpret_cast<const char*>(mesa<const GLubyte* (*)(GLenum)>("glGetString")(GL_EXTENSIONS)));
  }
};

struct MiniContext {
  unsigned char buffer[8 * 8 * 4] = {};
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  MiniContext() { REQUIRE(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 8, 8)); }
  ~MiniContext() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

}  // namespace

TEST_CASE("GL_EXTENSIONS is the subsequence of Mesa's that miniGL implements", "[extensions]") {
  std::vector<std::string> theirs;
  {
    MesaContext m;
    theirs = m.extensions();
  }
  MiniContext c;
  const std::vector<std::string> ours = words(reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS)));
  REQUIRE(!ours.empty());
  // Every name ours lists is Mesa's, in Mesa's order, once.
  std::size_t at = 0;
  for (const std::string& name : ours) {
    INFO(name);
    std::size_t found = at;
    while (found < theirs.size() && theirs[found] != name) ++found;
    CHECK(found < theirs.size());
    if (found < theirs.size()) at = found + 1;
  }
  std::printf("GL_EXTENSIONS: miniGL lists %zu of Mesa's %zu\n", ours.size(), theirs.size());
}

TEST_CASE("OSMesaGetProcAddress answers every name both know", "[extensions]") {
  using GetProc = void (*(*)(const char*))();
  const GetProc mesa_get = mesa<GetProc>("OSMesaGetProcAddress");
  std::size_t aliases = 0;
  for (std::size_t i = 0; i < mgl::api::kProcCount; ++i) {
    const auto& e = mgl::api::kProcTable[i];
    INFO(e.name);
    CHECK(reinterpret_cast<void (*)()>(OSMesaGetProcAddress(e.name)) == e.address);
    CHECK(mesa_get(e.name) != nullptr);
    const std::string n = e.name;
    aliases += n.ends_with("ARB") || n.ends_with("EXT");
  }
  for (const char* name : {"OSMesaMakeCurrent", "OSMesaGetColorBuffer", "OSMesaGetProcAddress",
                           "OSMesaCreateContextAttribs", "OSMesaPixelStore"}) {
    INFO(name);
    CHECK(OSMesaGetProcAddress(name) != nullptr);
    CHECK(mesa_get(name) != nullptr);
  }
  // The brief's textbook names, resolved to the same function as the header's.
  CHECK(OSMesaGetProcAddress("glActiveTextureARB") == reinterpret_cast<OSMESAproc>(&glActiveTextureARB));
  CHECK(OSMesaGetProcAddress("glMultiTexCoord2fARB") == reinterpret_cast<OSMESAproc>(&glMultiTexCoord2fARB));
  CHECK(OSMesaGetProcAddress("glLockArraysEXT") == reinterpret_cast<OSMESAproc>(&glLockArraysEXT));
  CHECK(OSMesaGetProcAddress("glGenTexturesEXT") == reinterpret_cast<OSMESAproc>(&glGenTexturesEXT));
  // Mesa makes up a dispatch stub for any gl* name; miniGL answers only what it has.
  CHECK(OSMesaGetProcAddress("glNotACommandXYZ") == nullptr);
  CHECK(OSMesaGetProcAddress("") == nullptr);
  std::printf("OSMesaGetProcAddress: %zu GL names (%zu ARB/EXT), all answered by Mesa too\n",
              mgl::api::kProcCount, aliases);
}
