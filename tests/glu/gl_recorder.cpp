#include "gl_recorder.hpp"

#include <cstring>
#include <sstream>

namespace mgl::glu_test {
namespace {

Recording* g_recording = nullptr;

std::uint64_t bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
std::uint64_t bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}
[[maybe_unused]] std::uint64_t bits(int i) { return static_cast<std::uint32_t>(i); }
std::uint64_t bits(unsigned i) { return i; }

template <class... A>
void record(const char* name, bool mgl, A... a) {
  if (g_recording) g_recording->calls.push_back(Call{name, mgl, {bits(a)...}, {}});
}

void record_matrix(const char* name, bool mgl, const double* m) {
  if (!g_recording) return;
  Call c{name, mgl, {}, {}};
  for (int i = 0; i < 16; ++i) c.args.push_back(bits(m[i]));
  g_recording->calls.push_back(std::move(c));
}
void record_matrix(const char* name, bool mgl, const float* m) {
  if (!g_recording) return;
  Call c{name, mgl, {}, {}};
  for (int i = 0; i < 16; ++i) c.args.push_back(bits(m[i]));
  g_recording->calls.push_back(std::move(c));
}

}  // namespace

bool Call::operator==(const Call& o) const {
  return std::strcmp(name, o.name) == 0 && args == o.args && data == o.data;
}

void record_into(Recording* r) { g_recording = r; }

std::string describe(const Call& c) {
  std::ostringstream s;
  s << (c.mgl ? "m" : "") << c.name << "(";
  for (std::size_t i = 0; i < c.args.size(); ++i) {
    if (i) s << ", ";
    const std::uint64_t v = c.args[i];
    if (v >> 32) {
      double d;
      std::memcpy(&d, &v, 8);
      s << d;
    } else {
      float f;
      const std::uint32_t u = static_cast<std::uint32_t>(v);
      std::memcpy(&f, &u, 4);
      s << "0x" << std::hex << u << std::dec << "/" << f;
    }
  }
  s << ")";
  if (!c.data.empty()) s << " + " << c.data.size() << " bytes";
  return s.str();
}

std::size_t first_difference(const std::vector<Call>& a, const std::vector<Call>& b, std::string& why) {
  const std::size_t n = a.size() < b.size() ? a.size() : b.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!(a[i] == b[i])) {
      why = "call " + std::to_string(i) + ": " + describe(a[i]) + " vs " + describe(b[i]);
      return i;
    }
  if (a.size() != b.size()) {
    why = "lengths " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
    return n;
  }
  why.clear();
  return a.size();
}

}  // namespace mgl::glu_test


// The GL commands the GLU functions under test call, once per name.
// Exported (the build hides symbols by default) so that the GLU libraries bind to them.
#define RECORDER extern "C" __attribute__((visibility("default")))
#define MGL_RECORD_BOTH(ret, name, params, ...)                       \
  RECORDER ret gl##name params { record(#name, false, __VA_ARGS__); } \
  RECORDER ret mgl##name params { record(#name, true, __VA_ARGS__); }

namespace mgl::glu_test {
MGL_RECORD_BOTH(void, Begin, (unsigned mode), mode)
MGL_RECORD_BOTH(void, Vertex3f, (float x, float y, float z), x, y, z)
MGL_RECORD_BOTH(void, Normal3f, (float x, float y, float z), x, y, z)
MGL_RECORD_BOTH(void, TexCoord2f, (float s, float t), s, t)
MGL_RECORD_BOTH(void, Translated, (double x, double y, double z), x, y, z)
MGL_RECORD_BOTH(void, Translatef, (float x, float y, float z), x, y, z)
MGL_RECORD_BOTH(void, Scalef, (float x, float y, float z), x, y, z)
MGL_RECORD_BOTH(void, Ortho, (double l, double r, double b, double t, double n, double f), l, r, b, t, n, f)
}  // namespace mgl::glu_test

RECORDER void glEnd() { mgl::glu_test::record("End", false); }
RECORDER void mglEnd() { mgl::glu_test::record("End", true); }
RECORDER void glMultMatrixd(const double* m) { mgl::glu_test::record_matrix("MultMatrixd", false, m); }
RECORDER void mglMultMatrixd(const double* m) { mgl::glu_test::record_matrix("MultMatrixd", true, m); }
RECORDER void glMultMatrixf(const float* m) { mgl::glu_test::record_matrix("MultMatrixf", false, m); }
RECORDER void mglMultMatrixf(const float* m) { mgl::glu_test::record_matrix("MultMatrixf", true, m); }
