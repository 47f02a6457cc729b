#include "fuzz_check.hpp"

#include "fuzz_stream.hpp"

#include <cstdio>
#include <cstring>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace mgl::fuzz {

namespace {
// Besides the operations that reach a feature miniGL does not implement yet (Trace::gap):
// operations whose errors differ by design, each for a documented reason:
// the glGet family and glIsEnabled answer GL_INVALID_ENUM for state of features miniGL
// does not have yet (the invalid-call sweep counts them as known gaps); glMatrixMode
// (GL_TEXTUREi) is INVALID_ENUM by GL 1.5 § 2.11.2 where Mesa ignores it.
// The scalar forms of the parameter commands (glMaterialf, glLighti, ...) take only the
// single-valued names (GL 1.5 § 2.14.2, tests/api/diff_lighting.cpp), where Mesa
// accepts a vector name too and reads past the scalar.
// The call's arguments as the trace wrote them (integers in hex; others as 0).
std::vector<long long> call_args(const std::string& call) {
  std::vector<long long> args;
  std::size_t p = call.find('(');
  while (p != std::string::npos && p + 1 < call.size()) {
    args.push_back(static_cast<long long>(std::strtoull(call.c_str() + p + 1, nullptr, 0)));
    p = call.find(", ", p + 1);
    if (p != std::string::npos) ++p;
  }
  return args;
}

// Whether a texture image command names a size that is not 2^n + 2 border: the
// positions of width (and height, depth) and border among its arguments.
bool npot_texture_image(const char* name, const std::string& call) {
  const auto is = [&](const char* n) { return std::strcmp(name, n) == 0; };
  const std::vector<long long> a = call_args(call);
  int first = -1, count = 0, border = -1;
  if (is("glTexImage1D")) first = 3, count = 1, border = 4;
  if (is("glTexImage2D")) first = 3, count = 2, border = 5;
  if (is("glTexImage3D")) first = 3, count = 3, border = 6;
  if (is("glCopyTexImage1D")) first = 5, count = 1, border = 6;
  if (is("glCopyTexImage2D")) first = 5, count = 2, border = 7;
  if (is("teximageformats")) {  // (target, level, internal, w, h, d, border, ...)
    if (a.empty()) return false;
    const long long t = a[0];
    first = 3, border = 6;
    count = t == 0x0DE0 || t == 0x8063 ? 1 : t == 0x806F || t == 0x8070 ? 3 : 2;
  }
  if (first < 0 || static_cast<int>(a.size()) <= border) return false;
  for (int i = 0; i < count; ++i) {
    const long long s = static_cast<std::int32_t>(a[first + i]) - 2 * static_cast<std::int32_t>(a[border]);
    if (a[first + i] != 0 && (s <= 0 || (s & (s - 1)) != 0)) return true;
  }
  return false;
}

bool excused(const char* alias_name, const std::string& call, unsigned error) {
  // An alias (glBlendFuncSeparateEXT, glBlendFuncSeparateINGR, glPointParameteriNV)
  // answers as its core command does.
  std::string core = alias_name;
  for (std::string suffix : {"ARB", "EXT", "INGR", "SGIS", "SGI", "NV", "MESA"})
    if (core.size() > suffix.size() && core.compare(core.size() - suffix.size(), suffix.size(), suffix) == 0)
      core.resize(core.size() - suffix.size());
  const char* name = core.c_str();
  auto is = [&](const char* n) { return std::strcmp(name, n) == 0; };
  // GL 1.5 § 2.7: a texture unit at or past GL_MAX_TEXTURE_UNITS (8) is INVALID_ENUM;
  // Mesa accepts units up to its combined image units.
  if (error == 0x0500 && (is("glActiveTexture") || is("glClientActiveTexture"))) return true;
  // GL 1.5 § 3.8.1: TexImage3D takes TEXTURE_3D or PROXY_TEXTURE_3D only, anything else
  // INVALID_ENUM (Mesa 22.3.6 lets glTexImage3D(GL_PROXY_TEXTURE_1D, ...) through).
  if (error == 0x0500 && is("glTexImage3D") && call.find("(0x8070,") == std::string::npos &&
      call.find("(0x806F,") == std::string::npos)
    return true;
  // GL 1.5 § 3.8.1: a texture image's sizes are 2^n + 2 border, anything else
  // INVALID_VALUE (Mesa exposes ARB_texture_non_power_of_two, GL 2.0's rule).
  if (error == 0x0501 && npot_texture_image(name, call)) return true;
  auto first_arg = [&](const char* a) { return call.find(std::string("(") + a + ",") != std::string::npos; };
  // GL 1.5 § 6.1.4: glGetCompressedTexImage of an image not stored compressed (an absent
  // cube face or 3D level among them) is GL_INVALID_OPERATION; Mesa records nothing for
  // those (expected-differences.txt, compressed-texture-formats).
  if (error == 0x0502 && is("compressed") && call.rfind("glGetCompressedTexImage(", 0) == 0) return true;
  // Table 6.32: stack depths are the implementation's; miniGL has GL 1.5's minimums for
  // projection and texture (2, tests/api/spec_test.cpp), Mesa 32 and 10.
  if (error == 0x0503 && (is("glPushMatrix") || is("deepstack"))) return true;
  // GL 1.5 table 4.2 has no SRC1 factors (Mesa exposes ARB_blend_func_extended).
  if ((is("glBlendFunc") || is("glBlendFuncSeparate")) &&
      (call.find("0x8589") != std::string::npos || call.find("0x88F9") != std::string::npos ||
       call.find("0x88FA") != std::string::npos || call.find("0x88FB") != std::string::npos))
    return true;
  // GL 1.5 § 2.8: a secondary colour array has size 3 (Mesa takes 4, as GL 3 does).
  if (is("glSecondaryColorPointer") && first_arg("0x4")) return true;
  // GL 1.5 § 2.1.1 leaves non-finite arguments open (they must not crash); miniGL rejects
  // a NaN size or frustum as INVALID_VALUE (tests/api/diff_robustness.cpp).
  if (error == 0x0501 && call.find("nan") != std::string::npos) return true;
  // GL 1.5 table 4.2: SRC_ALPHA_SATURATE is a source factor only (Mesa takes it as a
  // destination, as GL 4 does); EXT_blend_func_separate follows the table.
  if ((std::strcmp(name, "glBlendFunc") == 0 || std::strcmp(name, "glBlendFuncSeparate") == 0) &&
      call.find("0x308") != std::string::npos)
    return true;
  // GL 1.5 § 2.8: arrays are enabled by glEnableClientState; glEnable(GL_VERTEX_ARRAY) is
  // not a capability (Mesa's compatibility profile accepts it).
  if (std::strcmp(name, "glEnable") == 0 || std::strcmp(name, "glDisable") == 0) {
    static const char* const arrays[] = {"(0x8074)", "(0x8075)", "(0x8076)", "(0x8077)", "(0x8078)",
                                         "(0x8079)", "(0x807A)", "(0x8457)", "(0x845E)"};
    for (const char* a : arrays)
      if (call.find(a) != std::string::npos) return true;
  }
  static const char* const scalar_forms[] = {
      "glMaterialf", "glMateriali", "glLightf", "glLighti", "glLightModelf", "glLightModeli", "glFogf", "glFogi",
      "glTexEnvf", "glTexEnvi", "glTexGenf", "glTexGeni", "glTexGend", "glTexParameterf", "glTexParameteri",
      "glPointParameterf", "glPointParameteri"};
  // GL 1.5 has primitives 0-9; 0xA-0xE are geometry-shader adjacency modes Mesa takes.
  if (error == 0x0500 && (is("glBegin") || std::strncmp(name, "glDraw", 6) == 0))
    for (const char* m : {"(0xA", "(0xB", "(0xC", "(0xD", "(0xE"})
      if (call.find(m) != std::string::npos) return true;
  for (const char* s : scalar_forms)
    if (std::strcmp(name, s) == 0) return true;
  return std::strncmp(name, "glGet", 5) == 0 || std::strcmp(name, "glIsEnabled") == 0 ||
         std::strcmp(name, "glMatrixMode") == 0;
}
}  // namespace

std::string differential_finding(const std::uint8_t* data, std::size_t size) {
  Trace on_mesa, on_minigl;
  mesa::run(data, size, true, &on_mesa);
  minigl::run(data, size, true, &on_minigl);
  if (on_mesa.ops != on_minigl.ops) return "the two sides decoded different operations";
  for (std::size_t i = 0; i < on_mesa.errors.size(); ++i) {
    const char* name = minigl::op_name(on_minigl.ops[i]);
    if (on_minigl.errors[i] != 0 && on_mesa.errors[i] == 0 && !on_minigl.gap[i] && !excused(name, on_minigl.calls[i], on_minigl.errors[i])) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "operation %zu (%s): miniGL error 0x%X, Mesa none: ", i, name,
                    on_minigl.errors[i]);
      return buf + on_minigl.calls[i];
    }
  }
  return {};
}

}  // namespace mgl::fuzz
