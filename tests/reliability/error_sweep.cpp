// The invalid-call sweep's runner, state snapshot and hand-written cases (stacks,
// object names, mapped buffers, display lists). Compiled twice, against miniGL's and
// Mesa's headers; see error_sweep.hpp. Mesa's gl.h declares GL 1.2-1.5 commands only
// with GL_GLEXT_PROTOTYPES.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "error_sweep.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#define MGL_STR2(x) #x
#define MGL_STR(x) MGL_STR2(x)
#define MGL_SIDE_NAME MGL_STR(MGL_SCENE_SIDE)

namespace mgl::reltest::MGL_SCENE_SIDE {

namespace {
alignas(64) unsigned char g_scratch[1 << 20];
void* g_pointers[64];

void drain_errors() {
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
}

// Mesa's and miniGL's glGet answers for values both keep in float are the same doubles;
// sentinels mark what a query did not write.
constexpr double kSentinel = -9.25e-7;
constexpr float kFloatSentinel = -9.25e-7f;
}  // namespace

void* scratch() { return g_scratch; }
void* proc_address(const char* gl_name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(gl_name)); }
void* scratch_pointers() {
  for (void*& p : g_pointers) p = g_scratch;
  return g_pointers;
}

template <typename Emit>
static void walk_state(Emit&& emit) {
  double d[256];
  for (const NamedEnum* e = kGetPNames; e->name; ++e) {
    std::fill(std::begin(d), std::end(d), kSentinel);
    glGetDoublev(e->value, d);
    emit(e->name, d, 16, glGetError());
  }
  for (const NamedEnum* e = kEnableCaps; e->name; ++e) {
    d[0] = glIsEnabled(e->value);
    emit(e->name, d, 1, glGetError());
  }
  float f[4];
  for (int light = 0; light < 8; ++light)
    for (const NamedEnum* e = kLightParams; e->name; ++e) {
      std::fill(std::begin(f), std::end(f), kFloatSentinel);
      glGetLightfv(GL_LIGHT0 + light, e->value, f);
      std::copy(std::begin(f), std::end(f), d);
      emit(e->name, d, 4, glGetError());
    }
  for (GLenum face : {GL_FRONT, GL_BACK})
    for (const NamedEnum* e = kMaterialParams; e->name; ++e) {
      std::fill(std::begin(f), std::end(f), kFloatSentinel);
      glGetMaterialfv(face, e->value, f);
      std::copy(std::begin(f), std::end(f), d);
      emit(e->name, d, 4, glGetError());
    }
  for (int plane = 0; plane < 6; ++plane) {
    std::fill(std::begin(d), std::end(d), kSentinel);
    glGetClipPlane(GL_CLIP_PLANE0 + plane, d);
    emit("glGetClipPlane", d, 4, glGetError());
  }
  drain_errors();
}

void snapshot(std::vector<double>& out) {
  out.clear();
  walk_state([&](const char*, const double* v, int n, GLenum error) {
    out.insert(out.end(), v, v + n);
    out.push_back(error);
  });
}

// Implementation limits and buffer depths (GL 1.5 tables 6.35-6.37): each side reports
// its own; the error they leave is still compared.
static bool implementation_dependent(const char* name) {
  static const char* const marks[] = {"MAX_", "_BITS", "ALIASED_", "SMOOTH_POINT_SIZE", "SMOOTH_LINE_WIDTH",
                                      "POINT_SIZE_RANGE", "POINT_SIZE_GRANULARITY", "LINE_WIDTH_RANGE",
                                      "LINE_WIDTH_GRANULARITY", "COMPRESSED_TEXTURE_FORMATS", "SAMPLE_BUFFERS",
                                      "GL_SAMPLES", "DOUBLEBUFFER", "STEREO", "AUX_BUFFERS"};
  for (const char* m : marks)
    if (std::strstr(name, m)) return true;
  return false;
}

void log_snapshot(Log& log, const std::string& prefix) {
  walk_state([&](const char* name, const double* v, int n, GLenum error) {
    log.error(prefix + name + " error", error);
    apitest::Entry& e = log.doubles(prefix + name, v, n).as_float();
    if (implementation_dependent(name)) e.informative();
  });
}

// Where Mesa departs from GL 1.5 or the specification leaves the answer open: the
// clause decides. A case whose label starts with `prefix` is judged by it.
struct Justification {
  const char* prefix;
  // spec_error: the specification's answer is `error`; spec_unchanged: the state must
  // not change; open: the specification leaves the effect open; any_error: the call
  // has several errors and either may be recorded (the state must still not change).
  enum { spec_error, spec_unchanged, open, any_error } what;
  GLenum error;  // spec_error: the specification's answer
  const char* clause;
  const char* except = nullptr;  // a label starting with this is not judged by it
};
// clang-format off
const Justification kJustified[] = {
    {"glMatrixMode(GL_TEXTURE", Justification::spec_error, GL_INVALID_ENUM,
     "GL 1.5 § 2.11.2: mode is TEXTURE, MODELVIEW or PROJECTION, anything else INVALID_ENUM (Mesa ignores "
     "GL_TEXTUREi silently, for EXT_direct_state_access)"},
    {"glCallList(0)", Justification::spec_error, GL_NO_ERROR,
     "GL 1.5 § 5.4: calling a list that is not defined has no effect and no error (Mesa: INVALID_VALUE)"},
    // The wrong-group picks are spread over the enums gl.xml's selection holds, so
    // which of them land in Mesa's range moves when an extension joins: every pick.
    {"glActiveTexture(", Justification::spec_error, GL_INVALID_ENUM,
     "GL 1.5 § 2.7: ActiveTexture takes TEXTUREi with i < MAX_TEXTURE_UNITS, anything else INVALID_ENUM (Mesa "
     "accepts any value from TEXTURE0 up to its combined image units: TRANSPOSE_TEXTURE_MATRIX, "
     "CLIENT_ACTIVE_TEXTURE, PRIMARY_COLOR among the picks)", "glActiveTexture(GL_TEXTURE0)"},
    {"glActiveTextureARB(", Justification::spec_error, GL_INVALID_ENUM, "GL 1.5 § 2.7, as glActiveTexture",
     "glActiveTextureARB(GL_TEXTURE0)"},
    {"glTexEnvfv(GL_TEXTURE_ENV, GL_SOURCE", Justification::spec_error, GL_INVALID_ENUM,
     "GL 1.5 § 3.8.13, table 3.20: a combiner source is TEXTURE, TEXTUREn, CONSTANT, PRIMARY_COLOR or "
     "PREVIOUS; the scratch memory's 0 is GL_ZERO, which Mesa takes (NV_texture_env_combine4)"},
    {"glTexEnviv(GL_TEXTURE_ENV, GL_SOURCE", Justification::spec_error, GL_INVALID_ENUM,
     "GL 1.5 § 3.8.13, as glTexEnvfv"},
    {"glLightf(GL_LIGHT0, GL_SPECULAR", Justification::spec_error, GL_INVALID_ENUM,
     "GL 1.5 § 2.14.1, table 2.10: Light{if} takes the scalar parameters only (Mesa sets the vector's first "
     "component; tests/api/diff_lighting.cpp documents the same departure)"},
    {"glLighti(GL_LIGHT0, GL_SPECULAR", Justification::spec_error, GL_INVALID_ENUM, "GL 1.5 § 2.14.1, as glLightf"},
    {"glCopyTexSubImage2D(GL_TEXTURE_2D, 2, 3, 4, 5, 6, (GLsizei)(-", Justification::any_error, 0,
     "GL 1.5 § 2.5: a call with two errors (no level 2, a negative size) records one of them; miniGL reports the "
     "size (INVALID_VALUE), Mesa the missing image (INVALID_OPERATION); state unchanged on both"},
    {"glCopyTexSubImage2D(GL_TEXTURE_2D, 2, 3, 4, 5, 6, 7, (GLsizei)(-", Justification::any_error, 0,
     "GL 1.5 § 2.5, as above"},
    {"glCopyTexSubImage2DEXT(GL_TEXTURE_2D, 2, 3, 4, 5, 6, (GLsizei)(-", Justification::any_error, 0,
     "GL 1.5 § 2.5, as above"},
    {"glCopyTexSubImage2DEXT(GL_TEXTURE_2D, 2, 3, 4, 5, 6, 7, (GLsizei)(-", Justification::any_error, 0,
     "GL 1.5 § 2.5, as above"},
    {"glMultiTexCoord", Justification::open, 0,
     "GL 1.5 § 2.7: an invalid texture unit in MultiTexCoord is undefined behaviour, no error (Mesa writes unit "
     "target & 7, miniGL ignores the call)"},
};
// GL 1.5 § 2.5: a command that generates an error has no other effect. Mesa 22.3's
// glXxxPointer stores size and stride before it rejects a negative stride.
const char* const kPointerCommands[] = {"glVertexPointer", "glNormalPointer", "glColorPointer", "glIndexPointer",
                                        "glTexCoordPointer", "glEdgeFlagPointer", "glSecondaryColorPointer",
                                        "glFogCoordPointer"};
// clang-format on

static bool starts_with(const char* s, const char* prefix) { return std::strncmp(s, prefix, std::strlen(prefix)) == 0; }

static const Justification* justification(const char* label) {
  for (const Justification& j : kJustified)
    if (starts_with(label, j.prefix) && !(j.except && starts_with(label, j.except))) return &j;
  static const Justification pointer_stride{"", Justification::spec_unchanged, 0,
                                            "GL 1.5 § 2.5: an error has no other effect"};
  // EXT_vertex_array's forms (glVertexPointerEXT) also take a count, the argument before
  // the pointer, which neither Mesa nor miniGL checks: a negative count is compared with
  // Mesa as it is, a negative stride justified as for the core commands.
  for (const char* p : kPointerCommands) {
    if (!starts_with(label, p)) continue;
    const char* negative = std::strstr(label, "(GLsizei)(-");
    if (!negative) continue;
    const char* end = std::strchr(negative + std::strlen("(GLsizei)("), ')');
    const bool is_count = label[std::strlen(p)] != '(' && end && starts_with(end + 1, ", (const");
    if (!is_count) return &pointer_stride;
  }
  return nullptr;
}

void Sweep::run(const char* label, bool begin_end, void (*call)()) {
  snapshot(before_);
  if (begin_end) glBegin(GL_POINTS);
  call();
  if (begin_end) glEnd();
  const GLenum error = glGetError();
  drain_errors();
  snapshot(after_);
  // NaN never equals itself: compare bit patterns.
  const bool same = before_.size() == after_.size() &&
                    std::memcmp(before_.data(), after_.data(), before_.size() * sizeof(double)) == 0;
  apitest::Entry& e = log_.error(label, error);
  apitest::Entry& u = log_.flag(std::string(label) + ": state unchanged", same);
  if (const Justification* j = justification(label)) {
    if (j->what == Justification::spec_error) {
      e.spec({double(j->error)});
      if (j->error != GL_NO_ERROR) u.spec({1.0});
    } else if (j->what == Justification::spec_unchanged) {
      u.spec({1.0});
    } else if (j->what == Justification::any_error) {
      e.informative();
      u.spec({1.0});
    } else {
      u.informative();
    }
  }
  if (!same && std::getenv("MGL_SWEEP_DEBUG")) {
    // Which values moved, by name (walk_state's order), to tell a change from a bug.
    std::vector<const char*> names;
    walk_state([&](const char* name, const double*, int n, GLenum) {
      for (int k = 0; k <= n; ++k) names.push_back(name);
    });
    for (std::size_t k = 0; k < before_.size() && k < after_.size() && k < names.size(); ++k)
      if (std::memcmp(&before_[k], &after_[k], sizeof(double)) != 0)
        std::fprintf(stderr, "%s: %s: %s %g -> %g\n", MGL_SIDE_NAME, label, names[k], before_[k], after_[k]);
  }
  ++cases_;
  if (!keep_state) {
    // Back to the base: outside Begin/End and list compilation, modelview current,
    // texture unit 0 active (a justified unit that Mesa accepts must not move the rest).
    glEnd();
    glEndList();
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE0);
    glClientActiveTexture(GL_TEXTURE0);
    static const GLfloat light0_specular[] = {1, 1, 1, 1};  // glLightf(GL_SPECULAR): Mesa sets it
    glLightfv(GL_LIGHT0, GL_SPECULAR, light0_specular);
    drain_errors();
  }
}

// Push to the stack's maximum, once more, pop to the bottom, once more: the overflow and
// the underflow leave the stack and everything else as they were (§ 2.10.2, § 6.1.14).
// Matrix stacks start one deep (the current matrix), the others empty.
static void stack(Sweep& s, const char* what, GLenum max_pname, void (*push)(), void (*pop)(),
                  const char* push_label, const char* pop_label, int start_depth = 0) {
  GLint max_depth = 0;
  glGetIntegerv(max_pname, &max_depth);
  max_depth = std::min(max_depth, 1000);
  for (GLint i = start_depth; i < max_depth; ++i) push();
  drain_errors();
  s.keep_state = true;
  s.run((std::string(push_label) + " beyond the maximum of " + what).c_str(), false, push);
  s.run((std::string(push_label) + " twice more on the full " + what).c_str(), false, [] {});
  for (GLint i = start_depth; i < max_depth; ++i) pop();
  drain_errors();
  s.run((std::string(pop_label) + " below the bottom of " + what).c_str(), false, pop);
  s.keep_state = false;
}

void stack_cases(Sweep& s) {
  static const std::pair<GLenum, const char*> modes[] = {
      {GL_MODELVIEW, "the modelview stack"}, {GL_PROJECTION, "the projection stack"}, {GL_TEXTURE, "the texture stack"}};
  static const GLenum max_names[] = {GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH,
                                     GL_MAX_TEXTURE_STACK_DEPTH};
  for (int k = 0; k < 3; ++k) {
    glMatrixMode(modes[k].first);
    stack(s, modes[k].second, max_names[k], [] { glPushMatrix(); }, [] { glPopMatrix(); }, "glPushMatrix",
          "glPopMatrix", 1);
    glMatrixMode(GL_MODELVIEW);
  }
  stack(s, "the attribute stack", GL_MAX_ATTRIB_STACK_DEPTH, [] { glPushAttrib(GL_ALL_ATTRIB_BITS); },
        [] { glPopAttrib(); }, "glPushAttrib(GL_ALL_ATTRIB_BITS)", "glPopAttrib");
  stack(s, "the client attribute stack", GL_MAX_CLIENT_ATTRIB_STACK_DEPTH,
        [] { glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS); }, [] { glPopClientAttrib(); },
        "glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)", "glPopClientAttrib");
  if (implemented("glPushName") && implemented("glRenderMode") && implemented("glSelectBuffer")) {
    glSelectBuffer(64, static_cast<GLuint*>(scratch()));
    glRenderMode(GL_SELECT);
    glInitNames();
    stack(s, "the name stack", GL_MAX_NAME_STACK_DEPTH, [] { glPushName(1); }, [] { glPopName(); }, "glPushName",
          "glPopName");
    glRenderMode(GL_RENDER);
    drain_errors();
  }
  // Overflow and underflow from a display list: the errors come when it executes.
  glNewList(50, GL_COMPILE);
  for (int i = 0; i < 40; ++i) glPushMatrix();
  glEndList();
  glNewList(51, GL_COMPILE);
  for (int i = 0; i < 41; ++i) glPopMatrix();
  glEndList();
  drain_errors();
  s.run("glCallList of 40 glPushMatrix (overflow inside the list)", false, [] { glCallList(50); });
  s.run("glCallList of 41 glPopMatrix (underflow inside the list)", false, [] { glCallList(51); });
  glLoadIdentity();
  // Lists nest to GL_MAX_LIST_NESTING (64 in both): a list calling itself stops there.
  glNewList(52, GL_COMPILE);
  glTranslatef(1, 0, 0);
  glCallList(52);
  glEndList();
  drain_errors();
  s.run("glCallList of a list that calls itself", false, [] { glCallList(52); });
  glLoadIdentity();
  glDeleteLists(50, 3);
  drain_errors();
}

void object_cases(Sweep& s) {
  // Display list names (§ 5.4).
  s.run("glNewList(0, GL_COMPILE)", false, [] { glNewList(0, GL_COMPILE); });
  s.run("glEndList without glNewList", false, [] { glEndList(); });
  s.run("glNewList inside glNewList", false, [] {
    glNewList(7, GL_COMPILE);
    glNewList(8, GL_COMPILE);
    glEndList();
  });
  s.run("glCallList of a list that does not exist", false, [] { glCallList(0xFFFF); });
  s.run("glCallList(0)", false, [] { glCallList(0); });
  s.run("glCallLists(-1, GL_UNSIGNED_BYTE, ...)", false, [] { glCallLists(-1, GL_UNSIGNED_BYTE, scratch()); });
  s.run("glCallLists(1, GL_FLOAT + 7, ...)", false, [] { glCallLists(1, GL_DOUBLE, scratch()); });
  s.run("glDeleteLists(5, -1)", false, [] { glDeleteLists(5, -1); });
  s.run("glDeleteLists of names never used", false, [] { glDeleteLists(1000, 10); });
  s.run("glGenLists(-1)", false, [] { (void)glGenLists(-1); });
  s.run("glGenLists(0)", false, [] { (void)glGenLists(0); });
  s.run("glIsList(12345)", false, [] { (void)glIsList(12345); });
  s.run("glListBase inside glBegin", true, [] { glListBase(3); });

  // Texture names (§ 3.8.12).
  if (implemented("glBindTexture")) {
    glBindTexture(GL_TEXTURE_2D, 5);
    glBindTexture(GL_TEXTURE_2D, 0);
    drain_errors();
    s.run("glBindTexture(GL_TEXTURE_1D) of a 2D texture name", false, [] { glBindTexture(GL_TEXTURE_1D, 5); });
    s.run("glBindTexture(GL_TEXTURE_2D + 1, 5)", false, [] { glBindTexture(GL_TEXTURE_2D + 1, 5); });
  }
  if (implemented("glGenTextures")) {
    s.run("glGenTextures(-1)", false, [] { glGenTextures(-1, static_cast<GLuint*>(scratch())); });
    s.run("glDeleteTextures(-1)", false, [] { glDeleteTextures(-1, static_cast<const GLuint*>(scratch())); });
    s.run("glIsTexture(4242)", false, [] { (void)glIsTexture(4242); });
  }

  // Buffer objects (§ 2.9), none bound.
  s.run("glBufferData with no buffer bound", false,
        [] { glBufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_STATIC_DRAW); });
  s.run("glBufferSubData with no buffer bound", false, [] { glBufferSubData(GL_ARRAY_BUFFER, 0, 4, scratch()); });
  s.run("glGetBufferSubData with no buffer bound", false,
        [] { glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, scratch()); });
  s.run("glMapBuffer with no buffer bound", false, [] { (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY); });
  s.run("glUnmapBuffer with no buffer bound", false, [] { (void)glUnmapBuffer(GL_ARRAY_BUFFER); });
  s.run("glGetBufferParameteriv with no buffer bound", false,
        [] { glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, static_cast<GLint*>(scratch())); });
  s.run("glGenBuffers(-1)", false, [] { glGenBuffers(-1, static_cast<GLuint*>(scratch())); });
  s.run("glDeleteBuffers(-1)", false, [] { glDeleteBuffers(-1, static_cast<const GLuint*>(scratch())); });
  s.run("glIsBuffer(999)", false, [] { (void)glIsBuffer(999); });
  s.run("glDeleteBuffers of names never used", false, [] {
    static const GLuint names[] = {900, 901, 0};
    glDeleteBuffers(3, names);
  });

  // A bound buffer: ranges, then mapped (§ 2.9: "in use" while mapped).
  glBindBuffer(GL_ARRAY_BUFFER, 7);
  glBufferData(GL_ARRAY_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 8);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  drain_errors();
  s.keep_state = true;
  s.run("glBufferSubData offset -1", false, [] { glBufferSubData(GL_ARRAY_BUFFER, -1, 4, scratch()); });
  s.run("glBufferSubData size -1", false, [] { glBufferSubData(GL_ARRAY_BUFFER, 0, -1, scratch()); });
  s.run("glBufferSubData past the end", false, [] { glBufferSubData(GL_ARRAY_BUFFER, 60, 8, scratch()); });
  s.run("glGetBufferSubData past the end", false, [] { glGetBufferSubData(GL_ARRAY_BUFFER, 61, 4, scratch()); });
  s.run("glBufferData size -1", false, [] { glBufferData(GL_ARRAY_BUFFER, -1, nullptr, GL_STATIC_DRAW); });
  s.run("glBufferData bad usage", false, [] { glBufferData(GL_ARRAY_BUFFER, 8, nullptr, GL_STATIC_DRAW + 3); });
  s.run("glMapBuffer bad access", false, [] { (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE + 1); });
  s.run("glUnmapBuffer of an unmapped buffer", false, [] { (void)glUnmapBuffer(GL_ARRAY_BUFFER); });
  s.run("glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE)", false,
        [] { (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE); });
  s.run("glMapBuffer of a mapped buffer", false, [] { (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY); });
  s.run("glBufferSubData of a mapped buffer", false, [] { glBufferSubData(GL_ARRAY_BUFFER, 0, 4, scratch()); });
  s.run("glGetBufferSubData of a mapped buffer", false,
        [] { glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, scratch()); });
  s.run("glVertexPointer into the mapped buffer", false, [] { glVertexPointer(2, GL_FLOAT, 0, nullptr); });
  glEnableClientState(GL_VERTEX_ARRAY);
  drain_errors();
  s.run("glDrawArrays from a mapped buffer", false, [] { glDrawArrays(GL_POINTS, 0, 3); });
  s.run("glDrawElements from a mapped buffer", false,
        [] { glDrawElements(GL_POINTS, 3, GL_UNSIGNED_BYTE, scratch()); });
  s.run("glArrayElement from a mapped buffer", true, [] { glArrayElement(0); });
  s.run("glUnmapBuffer of the mapped buffer", false, [] { (void)glUnmapBuffer(GL_ARRAY_BUFFER); });
  s.run("glUnmapBuffer again", false, [] { (void)glUnmapBuffer(GL_ARRAY_BUFFER); });
  s.run("glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_WRITE_ONLY)", false,
        [] { (void)glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_WRITE_ONLY); });
  s.run("glDrawElements from a mapped element buffer", false,
        [] { glDrawElements(GL_POINTS, 3, GL_UNSIGNED_BYTE, nullptr); });
  s.run("glDrawRangeElements from a mapped element buffer", false,
        [] { glDrawRangeElements(GL_POINTS, 0, 2, 3, GL_UNSIGNED_BYTE, nullptr); });
  s.run("glDeleteBuffers of the mapped element buffer", false, [] {
    static const GLuint name = 8;
    glDeleteBuffers(1, &name);
  });
  s.run("glDrawRangeElements end < start", false,
        [] { glDrawRangeElements(GL_POINTS, 2, 0, 3, GL_UNSIGNED_BYTE, scratch()); });
  s.keep_state = false;
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  static const GLuint names[] = {7, 8};
  glDeleteBuffers(2, names);
  drain_errors();
}

bool run_sweep(Log& log) {
  static std::vector<std::uint8_t> buffer(32 * 32 * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx) return false;
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 32, 32)) {
    OSMesaDestroyContext(ctx);
    return false;
  }
  std::memset(g_scratch, 0, sizeof g_scratch);
  Sweep s(log);
  log_snapshot(log, "initial ");
  generated_cases(s);
  // Undo the two justified Mesa departures' lasting effects (a glMultiTexCoord with a
  // bad unit wrote unit 0; a rejected glTexCoordPointer kept its size) so that the final
  // state compares everything else.
  glMultiTexCoord4f(GL_TEXTURE0, 0, 0, 0, 1);
  glTexCoordPointer(4, GL_FLOAT, 0, nullptr);
  drain_errors();
  stack_cases(s);
  object_cases(s);
  log.integer("cases run", s.cases());
  log_snapshot(log, "final ");
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return true;
}

}  // namespace mgl::reltest::MGL_SCENE_SIDE
