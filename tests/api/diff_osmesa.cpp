// Differential sequences, part 5: the OSMesa API, miniGL's against Mesa's real OSMesa.
// Compiled twice, against miniGL's headers and Mesa's (see diff_util.hpp). Each
// sequence creates its own contexts. Where Mesa supports something miniGL does not
// (other colour formats, pixel types, the core profile) the entries are known gaps:
// they print what Mesa does and what miniGL does instead.
//
// Not exercised: calls Mesa crashes on (OSMesaCreateContextAttribs(NULL, ...),
// OSMesaGetIntegerv with no current context, OSMesaGetProcAddress(NULL)); miniGL's
// answers there are in spec_test.cpp.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

struct Owned {
  OSMesaContext ctx = nullptr;
  ~Owned() {
    if (ctx) {
      if (OSMesaGetCurrentContext() == ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
      OSMesaDestroyContext(ctx);
    }
  }
};

// What a freshly created context reports once current on a w x h RGBA8 buffer, logged
// under `rule`. Logs the same entries whether or not there is a context, so the two
// logs stay aligned when one side failed to create it.
void probe(Log& log, const std::string& label, OSMesaContext ctx, Rule rule, GLenum type = GL_UNSIGNED_BYTE,
           int bytes_per_pixel = 4) {
  constexpr int w = 8, h = 4;
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(w) * h * 16, 0xEE);
  const bool current = ctx && OSMesaMakeCurrent(ctx, buf.data(), type, w, h) == GL_TRUE;
  with_rule(log.flag(label + ": MakeCurrent", current), rule);
  const GLenum bits[] = {GL_RED_BITS,   GL_GREEN_BITS,     GL_BLUE_BITS,       GL_ALPHA_BITS,     GL_DEPTH_BITS,
                         GL_STENCIL_BITS, GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS, GL_ACCUM_BLUE_BITS, GL_ACCUM_ALPHA_BITS};
  GLint v[10];
  for (int i = 0; i < 10; ++i) {
    v[i] = -1;
    if (current) glGetIntegerv(bits[i], &v[i]);
  }
  with_rule(log.integers(label + ": colour, depth, stencil and accumulation bits", v, 10), rule);
  std::uint8_t first[4] = {0, 0, 0, 0};
  GLenum e = GL_NO_ERROR;
  if (current) {
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
    std::memcpy(first, buf.data(), std::min(4, bytes_per_pixel));
    e = glGetError();
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  with_rule(log.error(label + ": clear", e), rule);
  with_rule(log.bytes(label + ": first pixel of the caller's buffer after a clear", first, 4), rule);
}

}  // namespace

void osmesa_create_formats(Env& env) {
  Log& log = env.log;
  struct Format {
    GLenum format;
    const char* name;
    Rule rule;
    GLenum type;
    int bytes;
  };
  const Format formats[] = {
      {OSMESA_RGBA, "OSMESA_RGBA", Rule::exact, GL_UNSIGNED_BYTE, 4},
      {OSMESA_BGRA, "OSMESA_BGRA", Rule::exact, GL_UNSIGNED_BYTE, 4},
      {OSMESA_ARGB, "OSMESA_ARGB", Rule::exact, GL_UNSIGNED_BYTE, 4},
      // miniGL renders RGBA8 for every format: Mesa's RGB has no alpha bits and its
      // RGB_565 5/6/5 bits (the queried sizes differ; the pixels are compared in
      // osmesa_formats_render).
      {OSMESA_RGB, "OSMESA_RGB", Rule::known_gap, GL_UNSIGNED_BYTE, 3},
      {OSMESA_BGR, "OSMESA_BGR", Rule::exact, GL_UNSIGNED_BYTE, 3},
      {OSMESA_RGB_565, "OSMESA_RGB_565", Rule::known_gap, GL_UNSIGNED_SHORT_5_6_5, 2},
      {OSMESA_COLOR_INDEX, "OSMESA_COLOR_INDEX", Rule::informative, GL_UNSIGNED_BYTE, 1},
      {0, "format 0", Rule::exact, GL_UNSIGNED_BYTE, 4},
      {0x1234, "format 0x1234", Rule::exact, GL_UNSIGNED_BYTE, 4},
  };
  // The buffer sizes OSMesaCreateContext picks are compared in osmesa_create_ext.
  for (const Format& f : formats) {
    Owned c;
    c.ctx = OSMesaCreateContext(f.format, nullptr);
    with_rule(log.flag(std::string("OSMesaCreateContext(") + f.name + ") succeeds", c.ctx != nullptr), f.rule);
    Owned d;
    d.ctx = OSMesaCreateContextExt(f.format, 24, 8, 0, nullptr);
    with_rule(log.flag(std::string("OSMesaCreateContextExt(") + f.name + ", 24, 8, 0) succeeds", d.ctx != nullptr),
              f.rule);
    probe(log, std::string("OSMesaCreateContextExt(") + f.name + ", 24, 8, 0)", d.ctx, f.rule, f.type, f.bytes);
  }
}

void osmesa_create_ext(Env& env) {
  Log& log = env.log;
  struct Sizes {
    GLint depth, stencil, accum;
  };
  const Sizes sizes[] = {{0, 0, 0},   {16, 0, 0},  {24, 0, 0}, {32, 0, 0},  {24, 8, 0}, {16, 8, 0},
                         {0, 8, 0},   {24, 8, 16}, {0, 0, 16}, {8, 0, 0},   {1, 0, 0},  {17, 0, 0},
                         {25, 0, 0},  {31, 0, 0},  {24, 1, 0}, {24, 4, 0},  {24, 8, 8}, {24, 8, 32},
                         {-1, -1, -1}, {32, 8, 16}};
  {
    Owned c;
    c.ctx = OSMesaCreateContext(OSMESA_RGBA, nullptr);
    log.flag("OSMesaCreateContext(RGBA) succeeds", c.ctx != nullptr);
    probe(log, "OSMesaCreateContext(RGBA), Mesa's default sizes", c.ctx, Rule::exact);
  }
  for (const Sizes& s : sizes) {
    const std::string what = "OSMesaCreateContextExt(RGBA, " + std::to_string(s.depth) + ", " +
                             std::to_string(s.stencil) + ", " + std::to_string(s.accum) + ")";
    Owned c;
    c.ctx = OSMesaCreateContextExt(OSMESA_RGBA, s.depth, s.stencil, s.accum, nullptr);
    log.flag(what + " succeeds", c.ctx != nullptr);
    probe(log, what, c.ctx, Rule::exact);
  }
}

void osmesa_create_attribs(Env& env) {
  Log& log = env.log;
  struct Case {
    const char* what;
    std::vector<int> attribs;  // without the terminating 0
    Rule rule;
  };
  const Case cases[] = {
      {"empty list", {}, Rule::exact},
      {"RGBA depth 16 stencil 0", {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 16, OSMESA_STENCIL_BITS, 0}, Rule::exact},
      {"depth 24 stencil 8 accum 16",
       {OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8, OSMESA_ACCUM_BITS, 16},
       Rule::exact},
      {"depth 0", {OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0}, Rule::exact},
      {"compatibility profile", {OSMESA_PROFILE, OSMESA_COMPAT_PROFILE}, Rule::exact},
      {"compatibility 1.5", {OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 1,
                             OSMESA_CONTEXT_MINOR_VERSION, 5}, Rule::exact},
      {"compatibility 1.0", {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 0}, Rule::exact},
      // Versions above 1.5 and the core profile: Mesa provides them, miniGL is GL 1.5.
      {"compatibility 2.1", {OSMESA_CONTEXT_MAJOR_VERSION, 2, OSMESA_CONTEXT_MINOR_VERSION, 1}, Rule::known_gap},
      {"compatibility 3.0", {OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 0}, Rule::known_gap},
      {"core profile 3.3", {OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3}, Rule::known_gap},
      {"core profile, no version", {OSMESA_PROFILE, OSMESA_CORE_PROFILE}, Rule::known_gap},
      {"version 9.9", {OSMESA_CONTEXT_MAJOR_VERSION, 9, OSMESA_CONTEXT_MINOR_VERSION, 9}, Rule::exact},
      {"version 0.5", {OSMESA_CONTEXT_MAJOR_VERSION, 0, OSMESA_CONTEXT_MINOR_VERSION, 5}, Rule::informative},
      {"minor version 9 of 1", {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 9}, Rule::informative},
      {"bad profile 0x1234", {OSMESA_PROFILE, 0x1234}, Rule::exact},
      {"unknown attribute 0x9999", {0x9999, 1}, Rule::exact},
      {"unknown attribute after valid ones", {OSMESA_DEPTH_BITS, 16, 0x38, 0}, Rule::exact},
      {"format BGRA", {OSMESA_FORMAT, OSMESA_BGRA}, Rule::known_gap},
      {"format RGB_565", {OSMESA_FORMAT, OSMESA_RGB_565}, Rule::known_gap},
      {"format 0x1234", {OSMESA_FORMAT, 0x1234}, Rule::exact},
      {"negative depth", {OSMESA_DEPTH_BITS, -5}, Rule::exact},
      {"depth 8", {OSMESA_DEPTH_BITS, 8}, Rule::exact},
  };
  for (const Case& c : cases) {
    std::vector<int> list = c.attribs;
    list.push_back(0);
    Owned o;
    o.ctx = OSMesaCreateContextAttribs(list.data(), nullptr);
    const std::string what = std::string("OSMesaCreateContextAttribs ") + c.what;
    with_rule(log.flag(what + " succeeds", o.ctx != nullptr), c.rule);
    probe(log, what, o.ctx, c.rule);
  }
}

void osmesa_make_current(Env& env) {
  Log& log = env.log;
  constexpr int w = 16, h = 8;
  // Large enough for every size tried below (Mesa accepts 16385 x 1), at 16 bytes a pixel.
  std::vector<std::uint8_t> buf(16385 * 16, 0);
  Owned c;
  c.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  log.flag("context created", c.ctx != nullptr);
  if (!c.ctx) return;
  log.flag("not current before MakeCurrent", OSMesaGetCurrentContext() == nullptr);
  log.flag("MakeCurrent GL_UNSIGNED_BYTE", OSMesaMakeCurrent(c.ctx, buf.data(), GL_UNSIGNED_BYTE, w, h) == GL_TRUE);
  log.flag("current after MakeCurrent", OSMesaGetCurrentContext() == c.ctx);
  glClearColor(0, 1, 0, 1);
  err(log, "GL works");
  struct Bad {
    const char* what;
    void* buffer;
    GLenum type;
    int width, height;
    Rule rule;
  };
  const Bad cases[] = {
      {"type GL_INT", buf.data(), GL_INT, w, h, Rule::exact},
      {"type GL_BYTE", buf.data(), GL_BYTE, w, h, Rule::exact},
      {"type 0", buf.data(), 0, w, h, Rule::exact},
      {"type GL_RGBA", buf.data(), GL_RGBA, w, h, Rule::exact},
      {"NULL buffer", nullptr, GL_UNSIGNED_BYTE, w, h, Rule::exact},
      {"width 0", buf.data(), GL_UNSIGNED_BYTE, 0, h, Rule::exact},
      {"height 0", buf.data(), GL_UNSIGNED_BYTE, w, 0, Rule::exact},
      {"negative width", buf.data(), GL_UNSIGNED_BYTE, -4, h, Rule::exact},
      {"negative height", buf.data(), GL_UNSIGNED_BYTE, w, -4, Rule::exact},
      // Beyond OSMESA_MAX_WIDTH / OSMESA_MAX_HEIGHT (16384 on both): Mesa accepts them anyway.
      {"width 16385", buf.data(), GL_UNSIGNED_BYTE, 16385, 1, Rule::informative},
      {"height 16385", buf.data(), GL_UNSIGNED_BYTE, 1, 16385, Rule::informative},
      // Other channel types OSMesa renders RGBA into (miniGL converts its RGBA8).
      {"type GL_UNSIGNED_SHORT", buf.data(), GL_UNSIGNED_SHORT, w, h, Rule::exact},
      {"type GL_FLOAT", buf.data(), GL_FLOAT, w, h, Rule::exact},
      {"type GL_UNSIGNED_SHORT_5_6_5 with RGBA", buf.data(), GL_UNSIGNED_SHORT_5_6_5, w, h, Rule::exact},
  };
  for (const Bad& b : cases) {
    const GLboolean ok = OSMesaMakeCurrent(c.ctx, b.buffer, b.type, b.width, b.height);
    with_rule(log.flag(std::string("MakeCurrent ") + b.what + " succeeds", ok == GL_TRUE), b.rule);
    with_rule(log.flag(std::string("context still current after MakeCurrent ") + b.what,
                       OSMesaGetCurrentContext() == c.ctx),
              b.rule);
    OSMesaMakeCurrent(c.ctx, buf.data(), GL_UNSIGNED_BYTE, w, h);
  }
  // After the failures the state and the drawable are intact.
  GLfloat cc[4] = {};
  glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
  log.floats("clear colour kept", cc, 4);
  query_int(log, "viewport kept", GL_VIEWPORT, 4);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  log.bytes("buffer cleared after the failed MakeCurrents", buf.data(), static_cast<std::size_t>(w) * h * 4);
  // A NULL context with a buffer: not a release.
  log.flag("MakeCurrent(NULL, buffer) succeeds", OSMesaMakeCurrent(nullptr, buf.data(), GL_UNSIGNED_BYTE, w, h) == GL_TRUE);
  log.flag("context current after MakeCurrent(NULL, buffer)", OSMesaGetCurrentContext() == c.ctx).informative();
  // Rebinding to a smaller buffer of the same context.
  std::vector<std::uint8_t> small(4 * 4 * 4, 0);
  log.flag("MakeCurrent to a 4x4 buffer", OSMesaMakeCurrent(c.ctx, small.data(), GL_UNSIGNED_BYTE, 4, 4) == GL_TRUE);
  glViewport(0, 0, 4, 4);
  glClearColor(1, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  log.bytes("4x4 buffer cleared", small.data(), small.size());
  err(log, "after rebinding");
  log.flag("release: MakeCurrent(NULL, NULL)", OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0) == GL_TRUE);
  log.flag("none current after the release", OSMesaGetCurrentContext() == nullptr);
}

void osmesa_current_context(Env& env) {
  Log& log = env.log;
  constexpr int w = 4, h = 4;
  std::vector<std::uint8_t> a_buf(w * h * 4, 0), b_buf(w * h * 4, 0);
  log.flag("no context current at the start", OSMesaGetCurrentContext() == nullptr);
  Owned a, b;
  a.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  b.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  log.flag("two contexts created", a.ctx && b.ctx && a.ctx != b.ctx);
  if (!a.ctx || !b.ctx) return;
  log.flag("creating does not make current", OSMesaGetCurrentContext() == nullptr);
  OSMesaMakeCurrent(a.ctx, a_buf.data(), GL_UNSIGNED_BYTE, w, h);
  log.flag("A current", OSMesaGetCurrentContext() == a.ctx);
  glClearColor(1, 0, 0, 1);
  glEnable(GL_CULL_FACE);
  OSMesaMakeCurrent(b.ctx, b_buf.data(), GL_UNSIGNED_BYTE, w, h);
  log.flag("B current", OSMesaGetCurrentContext() == b.ctx);
  query_float(log, "B's clear colour is its own", GL_COLOR_CLEAR_VALUE, 4);
  log.flag("B's GL_CULL_FACE is its own", glIsEnabled(GL_CULL_FACE) != 0);
  query_int(log, "B's depth bits", GL_DEPTH_BITS, 1);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  OSMesaMakeCurrent(a.ctx, a_buf.data(), GL_UNSIGNED_BYTE, w, h);
  query_float(log, "A's clear colour kept", GL_COLOR_CLEAR_VALUE, 4);
  query_int(log, "A's depth bits", GL_DEPTH_BITS, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  log.bytes("A's buffer", a_buf.data(), a_buf.size());
  log.bytes("B's buffer", b_buf.data(), b_buf.size());
  // Destroying a context that is not current leaves the current one alone.
  OSMesaDestroyContext(b.ctx);
  b.ctx = nullptr;
  log.flag("A still current after destroying B", OSMesaGetCurrentContext() == a.ctx);
  err(log, "A works after destroying B");
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  log.flag("none current after the release", OSMesaGetCurrentContext() == nullptr);
}

namespace {
// The pattern of context_api_test.cpp, drawn through GL: exact on any conforming GL.
void draw_osmesa_pattern(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(0, 1, 0, 1);
  glRecti(0, 0, w / 2, h / 4);
  glColor4f(0, 0, 1, 1);
  glRecti(3 * w / 4, 3 * h / 4, w, h);
  glFinish();
}
}  // namespace

void osmesa_pixel_store(Env& env) {
  Log& log = env.log;
  constexpr int w = 12, h = 8, pad = 5;
  for (int y_up : {1, 0})
    for (int row_length : {0, w + pad}) {
      const std::string what = "y_up " + std::to_string(y_up) + " row length " + std::to_string(row_length);
      std::vector<std::uint8_t> buf(static_cast<std::size_t>(w + pad) * h * 4, 0xEE);
      Owned c;
      c.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
      if (!c.ctx || OSMesaMakeCurrent(c.ctx, buf.data(), GL_UNSIGNED_BYTE, w, h) != GL_TRUE) {
        log.flag(what + ": context", false);
        continue;
      }
      if (row_length) OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
      OSMesaPixelStore(OSMESA_Y_UP, y_up);
      GLint v = -1;
      OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
      log.integer(what + ": OSMESA_ROW_LENGTH", v);
      v = -1;
      OSMesaGetIntegerv(OSMESA_Y_UP, &v);
      log.integer(what + ": OSMESA_Y_UP", v);
      draw_osmesa_pattern(w, h);
      log.bytes(what + ": caller's buffer", buf.data(), buf.size());
      std::vector<std::uint8_t> read(w * h * 4, 0);
      glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, read.data());
      log.bytes(what + ": glReadPixels", read.data(), read.size());
      err(log, what + ": errors");
    }
  // Rejected values leave the settings alone.
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(w) * h * 4, 0);
  Owned c;
  c.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!c.ctx || OSMesaMakeCurrent(c.ctx, buf.data(), GL_UNSIGNED_BYTE, w, h) != GL_TRUE) return;
  OSMesaPixelStore(OSMESA_ROW_LENGTH, w + 1);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, -3);
  OSMesaPixelStore(0x9999, 5);
  GLint v = -1;
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  // Mesa stores a negative row length as given; miniGL keeps the last valid one.
  log.integer("OSMESA_ROW_LENGTH after a negative value", v).informative();
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
  err(log, "GL error after bad OSMesaPixelStore calls");
}

namespace {
struct PixelFormat {
  GLenum format;
  GLenum type;
  const char* name;
  int bytes;  // per pixel
};
// Every format/type pair of osmesa_choose_format (Mesa 22.3) and a few it refuses.
constexpr PixelFormat kPixelFormats[] = {
    {OSMESA_RGBA, GL_UNSIGNED_BYTE, "RGBA/GL_UNSIGNED_BYTE", 4},
    {OSMESA_RGBA, GL_UNSIGNED_SHORT, "RGBA/GL_UNSIGNED_SHORT", 8},
    {OSMESA_RGBA, GL_FLOAT, "RGBA/GL_FLOAT", 16},
    {OSMESA_BGRA, GL_UNSIGNED_BYTE, "BGRA/GL_UNSIGNED_BYTE", 4},
    {OSMESA_BGRA, GL_UNSIGNED_SHORT, "BGRA/GL_UNSIGNED_SHORT", 8},
    {OSMESA_BGRA, GL_FLOAT, "BGRA/GL_FLOAT", 16},
    {OSMESA_ARGB, GL_UNSIGNED_BYTE, "ARGB/GL_UNSIGNED_BYTE", 4},
    {OSMESA_ARGB, GL_UNSIGNED_SHORT, "ARGB/GL_UNSIGNED_SHORT", 8},
    {OSMESA_ARGB, GL_FLOAT, "ARGB/GL_FLOAT", 16},
    {OSMESA_RGB, GL_UNSIGNED_BYTE, "RGB/GL_UNSIGNED_BYTE", 3},
    {OSMESA_RGB, GL_UNSIGNED_SHORT, "RGB/GL_UNSIGNED_SHORT", 6},
    {OSMESA_RGB, GL_FLOAT, "RGB/GL_FLOAT", 12},
    {OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, "RGB_565/GL_UNSIGNED_SHORT_5_6_5", 2},
    {OSMESA_RGB_565, GL_UNSIGNED_BYTE, "RGB_565/GL_UNSIGNED_BYTE", 2},
    {OSMESA_BGR, GL_UNSIGNED_BYTE, "BGR/GL_UNSIGNED_BYTE", 3},
    {OSMESA_RGBA, GL_UNSIGNED_SHORT_5_6_5, "RGBA/GL_UNSIGNED_SHORT_5_6_5", 2},
};
}  // namespace

void osmesa_formats_render(Env& env) {
  Log& log = env.log;
  constexpr int w = 12, h = 8, pad = 3;
  for (const PixelFormat& f : kPixelFormats) {
    // One context per format (creating a Mesa context costs ~30 ms), a fresh buffer
    // for each layout. The buffers outlive the context: Mesa may write to the buffer
    // it was bound to when it is next made current.
    std::vector<std::vector<std::uint8_t>> buffers;
    buffers.reserve(4);
    Owned c;
    c.ctx = OSMesaCreateContextExt(f.format, 24, 8, 0, nullptr);
    log.flag(std::string(f.name) + ": context", c.ctx != nullptr);
    if (!c.ctx) continue;
    for (int y_up : {1, 0})
      for (int row_length : {0, w + pad}) {
        const std::string what = std::string(f.name) + " y_up " + std::to_string(y_up) + " row length " +
                                 std::to_string(row_length);
        buffers.emplace_back(static_cast<std::size_t>(w + pad) * h * f.bytes, 0xEE);
        std::vector<std::uint8_t>& buf = buffers.back();
        const bool current = OSMesaMakeCurrent(c.ctx, buf.data(), f.type, w, h) == GL_TRUE;
        log.flag(what + ": MakeCurrent", current);
        if (!current) continue;
        OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
        OSMesaPixelStore(OSMESA_Y_UP, y_up);
        GLint v[2] = {-1, -1};
        OSMesaGetIntegerv(OSMESA_FORMAT, &v[0]);
        OSMesaGetIntegerv(OSMESA_TYPE, &v[1]);
        log.integers(what + ": OSMESA_FORMAT, OSMESA_TYPE", v, 2);
        // Flat colours made of 0, 1 and 0.2/0.4/0.6/0.8: exact in every channel size.
        glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
        draw_osmesa_pattern(w, h);
        glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
        // The buffer is written at glFinish, in the caller's format.
        // Mesa's llvmpipe cannot render its 24- and 48-bit RGB targets: with RGB and
        // GL_UNSIGNED_BYTE the pattern comes out scrambled (29 of 360 bytes wrong here,
        // its own glReadPixels agreeing), with GL_UNSIGNED_SHORT all zeros. miniGL
        // writes the pattern; RGB with GL_FLOAT agrees exactly.
        const Rule rule = f.format == OSMESA_RGB && f.type != GL_FLOAT ? Rule::informative : Rule::exact;
        with_rule(log.bytes(what + ": caller's buffer after glFinish", buf.data(), buf.size()), rule);
        GLint gw = -1, gh = -1, gf = -1;
        void* ptr = nullptr;
        log.flag(what + ": OSMesaGetColorBuffer", OSMesaGetColorBuffer(c.ctx, &gw, &gh, &gf, &ptr) == GL_TRUE);
        const GLint dims[3] = {gw, gh, gf};
        log.integers(what + ": width, height, format", dims, 3);
        log.flag(what + ": the colour buffer is the caller's", ptr == buf.data());
        std::vector<std::uint8_t> read(w * h * 4, 0);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, read.data());
        // RGB and RGB_565 have no alpha in Mesa (read back as 1); miniGL keeps it.
        with_rule(log.bytes(what + ": glReadPixels", read.data(), read.size()),
                  f.format == OSMESA_RGB && f.type != GL_FLOAT ? Rule::informative
                  : f.format == OSMESA_RGB || f.format == OSMESA_RGB_565 ? Rule::known_gap
                                                                         : Rule::exact);
        err(log, what + ": errors");
      }
  }
}

void osmesa_changing_buffers(Env& env) {
  Log& log = env.log;
  constexpr int w = 10, h = 6;
  for (const PixelFormat& f : {kPixelFormats[0], kPixelFormats[3], kPixelFormats[6], kPixelFormats[12]}) {
    std::vector<std::uint8_t> a(static_cast<std::size_t>(w) * h * f.bytes, 0), b(a.size(), 0);
    Owned c;
    c.ctx = OSMesaCreateContextExt(f.format, 16, 0, 0, nullptr);
    if (!c.ctx) {
      log.flag(std::string(f.name) + ": context", false);
      continue;
    }
    // Frames alternate between two buffers; each frame draws its own pattern. (The
    // 8-bit formats: GL_UNSIGNED_SHORT and GL_FLOAT carry 8-bit values, see osmesa.cpp.)
    for (int frame = 0; frame < 4; ++frame) {
      std::vector<std::uint8_t>& target = frame % 2 ? b : a;
      const std::string what = std::string(f.name) + " frame " + std::to_string(frame);
      log.flag(what + ": MakeCurrent", OSMesaMakeCurrent(c.ctx, target.data(), f.type, w, h) == GL_TRUE);
      glViewport(0, 0, w, h);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      glOrtho(0, w, 0, h, -1, 1);
      glClearColor(frame * 0.25f, 1.0f - frame * 0.25f, 0.5f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      glColor3f(1.0f, frame * 0.2f, 0.0f);
      glRecti(frame, 1, frame + 4, 4);
      glFinish();
      log.bytes(what + ": buffer A", a.data(), a.size());
      log.bytes(what + ": buffer B", b.data(), b.size());
    }
    err(log, std::string(f.name) + ": errors");
  }
}

void osmesa_get_integerv(Env& env) {
  Log& log = env.log;
  constexpr int w = 20, h = 10;
  std::vector<std::uint8_t> buf(w * h * 4, 0);
  Owned c;
  c.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!c.ctx || OSMesaMakeCurrent(c.ctx, buf.data(), GL_UNSIGNED_BYTE, w, h) != GL_TRUE) {
    log.flag("context", false);
    return;
  }
  const std::pair<GLint, const char*> names[] = {{OSMESA_WIDTH, "OSMESA_WIDTH"},   {OSMESA_HEIGHT, "OSMESA_HEIGHT"},
                                                 {OSMESA_FORMAT, "OSMESA_FORMAT"}, {OSMESA_TYPE, "OSMESA_TYPE"},
                                                 {OSMESA_ROW_LENGTH, "OSMESA_ROW_LENGTH"},
                                                 {OSMESA_Y_UP, "OSMESA_Y_UP"}};
  for (const auto& [pname, label] : names) {
    GLint v = -12345;
    OSMesaGetIntegerv(pname, &v);
    log.integer(label, v);
  }
  for (const auto& [pname, label] : {std::pair<GLint, const char*>{OSMESA_MAX_WIDTH, "OSMESA_MAX_WIDTH"},
                                     std::pair<GLint, const char*>{OSMESA_MAX_HEIGHT, "OSMESA_MAX_HEIGHT"}}) {
    GLint v = -12345;
    OSMesaGetIntegerv(pname, &v);
    log.integer(label, v).informative();
    log.flag(std::string(label) + " is at least 4096", v >= 4096);
  }
  GLint v = -12345;
  OSMesaGetIntegerv(0x9999, &v);
  log.integer("unknown name leaves the value alone", v);
  err(log, "GL error after OSMesaGetIntegerv");
}

void osmesa_color_buffer(Env& env) {
  Log& log = env.log;
  constexpr int w = 9, h = 7;
  std::vector<std::uint8_t> buf(w * h * 4, 0);
  Owned c;
  c.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  log.flag("context created", c.ctx != nullptr);
  if (!c.ctx) return;
  GLint gw = -1, gh = -1, format = -1;
  void* ptr = &gw;
  const GLboolean before = OSMesaGetColorBuffer(c.ctx, &gw, &gh, &format, &ptr);
  log.flag("OSMesaGetColorBuffer before any MakeCurrent succeeds", before == GL_TRUE).informative();
  OSMesaMakeCurrent(c.ctx, buf.data(), GL_UNSIGNED_BYTE, w, h);
  gw = gh = format = -1;
  ptr = nullptr;
  log.flag("OSMesaGetColorBuffer succeeds", OSMesaGetColorBuffer(c.ctx, &gw, &gh, &format, &ptr) == GL_TRUE);
  const GLint dims[3] = {gw, gh, format};
  log.integers("width, height, format", dims, 3);
  log.flag("buffer is the caller's", ptr == buf.data());
  glClearColor(0, 0.5f, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  log.bytes("first pixel through the returned pointer", ptr ? ptr : buf.data(), 4);
  // After rebinding to another buffer the pointer follows.
  std::vector<std::uint8_t> other(w * h * 4, 0);
  OSMesaMakeCurrent(c.ctx, other.data(), GL_UNSIGNED_BYTE, w, h);
  ptr = nullptr;
  OSMesaGetColorBuffer(c.ctx, &gw, &gh, &format, &ptr);
  log.flag("buffer follows MakeCurrent", ptr == other.data());
}

void osmesa_depth_buffer(Env& env) {
  Log& log = env.log;
  constexpr int w = 8, h = 6;
  for (GLint depth : {16, 24, 32}) {
    const std::string d = "depth " + std::to_string(depth) + ": ";
    std::vector<std::uint8_t> buf(w * h * 4, 0);
    Owned c;
    c.ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, 0, 0, nullptr);
    if (!c.ctx || OSMesaMakeCurrent(c.ctx, buf.data(), GL_UNSIGNED_BYTE, w, h) != GL_TRUE) {
      log.flag(d + "context", false);
      continue;
    }
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, w, 0, h, -1, 1);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    // Window depth 0 over the bottom-left quarter (z = +1 is the near plane here), 1 at
    // the top right, the clear value 0.5 elsewhere: the corners tell the row order.
    glBegin(GL_QUADS);
    glVertex3i(0, 0, 1);
    glVertex3i(w / 2, 0, 1);
    glVertex3i(w / 2, h / 2, 1);
    glVertex3i(0, h / 2, 1);
    glVertex3i(w / 2, h / 2, -1);
    glVertex3i(w, h / 2, -1);
    glVertex3i(w, h, -1);
    glVertex3i(w / 2, h, -1);
    glEnd();
    glFinish();
    GLint gw = -1, gh = -1, bpv = -1;
    void* ptr = nullptr;
    log.flag(d + "OSMesaGetDepthBuffer succeeds", OSMesaGetDepthBuffer(c.ctx, &gw, &gh, &bpv, &ptr) == GL_TRUE);
    const GLint dims[2] = {gw, gh};
    log.integers(d + "width, height", dims, 2);
    log.integer(d + "bytes per value", bpv);
    log.flag(d + "buffer pointer", ptr != nullptr);
    // Values where both layouts agree on the size, bottom-left, bottom-right, top-left, top-right corners.
    std::vector<double> corners;
    if (ptr && (bpv == 2 || bpv == 4)) {
      for (int y : {0, h - 1})
        for (int x : {0, w - 1}) {
          const auto* p = static_cast<const std::uint8_t*>(ptr) + (static_cast<std::size_t>(y) * w + x) * bpv;
          std::uint32_t value = 0;
          std::memcpy(&value, p, static_cast<std::size_t>(bpv));
          corners.push_back(value);
        }
    }
    log.integer(d + "memory rows 0 and last, columns 0 and last", 0).values = corners;
    // The same depths through GL, bottom row first.
    GLuint z[4] = {};
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z[0]);
    glReadPixels(w - 1, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z[1]);
    glReadPixels(0, h - 1, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z[2]);
    glReadPixels(w - 1, h - 1, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z[3]);
    log.integer(d + "glReadPixels corners", 0).values = {double(z[0]), double(z[1]), double(z[2]), double(z[3])};
    err(log, d + "errors");
  }
  // No depth buffer: GL_FALSE and zeros.
  std::vector<std::uint8_t> buf(w * h * 4, 0);
  Owned c;
  c.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!c.ctx || OSMesaMakeCurrent(c.ctx, buf.data(), GL_UNSIGNED_BYTE, w, h) != GL_TRUE) return;
  GLint gw = -1, gh = -1, bpv = -1;
  void* ptr = &gw;
  log.flag("no depth buffer: OSMesaGetDepthBuffer succeeds", OSMesaGetDepthBuffer(c.ctx, &gw, &gh, &bpv, &ptr) == GL_TRUE);
  const GLint dims[3] = {gw, gh, bpv};
  log.integers("no depth buffer: width, height, bytes per value", dims, 3);
  log.flag("no depth buffer: pointer is NULL", ptr == nullptr);
}

void osmesa_proc_address(Env& env) {
  Log& log = env.log;
  std::vector<std::uint8_t> buf(4 * 4 * 4, 0);
  Owned c;
  c.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!c.ctx || OSMesaMakeCurrent(c.ctx, buf.data(), GL_UNSIGNED_BYTE, 4, 4) != GL_TRUE) {
    log.flag("context", false);
    return;
  }
  const char* known[] = {"glClear", "glClearColor", "glBegin", "glEnd", "glVertex3f", "glGetIntegerv",
                         "glGetError", "glBindBuffer", "glPointParameterf", "glLoadTransposeMatrixd",
                         "glDrawRangeElements", "glMultiTexCoord2f", "glBlendFuncSeparate",
                         "OSMesaGetCurrentContext", "OSMesaMakeCurrent", "OSMesaCreateContextExt",
                         "OSMesaGetProcAddress", "OSMesaColorClamp", "OSMesaGetIntegerv"};
  for (const char* name : known)
    log.flag(std::string("OSMesaGetProcAddress(\"") + name + "\") is not NULL", OSMesaGetProcAddress(name) != nullptr);
  const char* unknown[] = {"", "noSuchFunction", "OSMesaNoSuchFunction", "xglClear"};
  for (const char* name : unknown)
    log.flag(std::string("OSMesaGetProcAddress(\"") + name + "\") is NULL", OSMesaGetProcAddress(name) == nullptr);
  // Mesa's dispatch makes up a stub for any name starting with "gl"; GL has no such
  // command, and miniGL answers NULL.
  log.flag("OSMesaGetProcAddress(\"glNoSuchFunction\") is NULL", OSMesaGetProcAddress("glNoSuchFunction") == nullptr)
      .spec({1.0});
  log.flag("OSMesaGetProcAddress(\"glclear\") is NULL (names are case-sensitive)",
           OSMesaGetProcAddress("glclear") == nullptr)
      .spec({1.0});
  // Beyond GL 1.5: Mesa has them, miniGL does not.
  log.flag("OSMesaGetProcAddress(\"glCreateShader\") is not NULL", OSMesaGetProcAddress("glCreateShader") != nullptr)
      .informative();
  // Calling through the pointers works.
  using ClearColorFn = void(APIENTRY*)(GLclampf, GLclampf, GLclampf, GLclampf);
  using GetFloatvFn = void(APIENTRY*)(GLenum, GLfloat*);
  using ClearFn = void(APIENTRY*)(GLbitfield);
  using CurrentFn = OSMesaContext (*)(void);
  auto clear_color = reinterpret_cast<ClearColorFn>(OSMesaGetProcAddress("glClearColor"));
  auto get_floatv = reinterpret_cast<GetFloatvFn>(OSMesaGetProcAddress("glGetFloatv"));
  auto clear = reinterpret_cast<ClearFn>(OSMesaGetProcAddress("glClear"));
  auto current = reinterpret_cast<CurrentFn>(OSMesaGetProcAddress("OSMesaGetCurrentContext"));
  if (clear_color && get_floatv && clear && current) {
    clear_color(0.25f, 0.5f, 0.75f, 1.0f);
    GLfloat v[4] = {};
    get_floatv(GL_COLOR_CLEAR_VALUE, v);
    log.floats("clear colour set and read through the pointers", v, 4);
    clear(GL_COLOR_BUFFER_BIT);
    glFinish();
    log.bytes("buffer cleared through the pointer", buf.data(), 4);
    log.flag("OSMesaGetCurrentContext through the pointer", current() == c.ctx);
  } else {
    log.flag("pointers to call through", false);
  }
  err(log, "after the calls through pointers");
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
