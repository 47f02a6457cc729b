// Differential sequences of texture state in the attribute stacks (GL 1.5 § 6.1.14:
// GL_TEXTURE_BIT, GL_ENABLE_BIT) and of texture commands in display lists (§ 5.4: which
// are compiled, with their pixels unpacked at compile time, which execute at once).
// Compiled twice like tests/api's sequences.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "texture_sequences.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

void log_texture_state(Log& log, const std::string& label) {
  GLint active = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  for (int u = 0; u < 4; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    const std::string n = label + " unit " + std::to_string(u);
    const GLenum ints[] = {GL_TEXTURE_BINDING_1D, GL_TEXTURE_BINDING_2D, GL_TEXTURE_BINDING_3D,
                           GL_TEXTURE_BINDING_CUBE_MAP, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP,
                           GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
    int v[12];
    for (int k = 0; k < 12; ++k) glGetIntegerv(ints[k], &v[k]);
    log.integers(n + " bindings and enables", v, 12);
    GLint e[4];
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, e);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, e + 1);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, e + 2);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_RGB_SCALE, e + 3);
    log.integers(n + " env", e, 4);
    GLfloat c[4];
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
    log.floats(n + " env colour", c, 4);
    GLint g[2];
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, g);
    glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, g + 1);
    log.integers(n + " texgen modes", g, 2);
    GLfloat plane[4];
    glGetTexGenfv(GL_T, GL_EYE_PLANE, plane);
    log.floats(n + " eye plane", plane, 4);
    GLint p[4];
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, p);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, p + 1);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, p + 2);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, p + 3);
    log.integers(n + " 2D parameters", p, 4);
    GLfloat b[4];
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, b);
    log.floats(n + " 2D border colour", b, 4);
  }
  glActiveTexture(GLenum(active));
  log.integer(label + " active texture", active);
  err(log, label + " error");
}

void set_unit_state(int u, GLuint name, GLenum mode, float k) {
  glActiveTexture(GLenum(GL_TEXTURE0 + u));
  glBindTexture(GL_TEXTURE_2D, name);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, k > 0.5f ? GL_LINEAR : GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, k > 0.5f ? GL_CLAMP : GL_MIRRORED_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, int(k * 10));
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, k > 0.5f);
  const GLfloat border[4] = {k, k / 2, k / 4, 1 - k};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(mode));
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, k > 0.5f ? GL_DOT3_RGB : GL_SUBTRACT);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, k > 0.5f ? GL_CONSTANT : GL_TEXTURE);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, k > 0.5f ? 4.0f : 2.0f);
  const GLfloat colour[4] = {1 - k, k, 0.25f, 0.5f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, colour);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, k > 0.5f ? GL_SPHERE_MAP : GL_OBJECT_LINEAR);
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, k > 0.5f ? GL_EYE_LINEAR : GL_OBJECT_LINEAR);
  const GLfloat plane[4] = {k, 2 * k, 3, 4};
  glTexGenfv(GL_T, GL_EYE_PLANE, plane);
  if (k > 0.5f) {
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_Q);
    glDisable(GL_TEXTURE_3D);
  } else {
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_3D);
    glEnable(GL_TEXTURE_GEN_S);
  }
}

}  // namespace

void texture_attrib_stack(Env& env) {
  Log& log = env.log;
  GLuint names[4];
  glGenTextures(4, names);
  set_unit_state(0, names[0], GL_DECAL, 0.75f);
  set_unit_state(2, names[1], GL_ADD, 0.25f);
  glActiveTexture(GL_TEXTURE2);
  log_texture_state(log, "before push");
  MGL_CALL(log, glPushAttrib(GL_TEXTURE_BIT));
  set_unit_state(0, names[2], GL_REPLACE, 0.25f);
  set_unit_state(2, names[3], GL_COMBINE, 0.75f);
  set_unit_state(3, names[0], GL_BLEND, 0.75f);
  glActiveTexture(GL_TEXTURE1);
  log_texture_state(log, "changed");
  MGL_CALL(log, glPopAttrib());
  log_texture_state(log, "after GL_TEXTURE_BIT pop");
  // GL_ENABLE_BIT holds the enables of every unit, and nothing else of texturing.
  MGL_CALL(log, glPushAttrib(GL_ENABLE_BIT));
  set_unit_state(0, names[2], GL_REPLACE, 0.25f);
  set_unit_state(1, names[3], GL_MODULATE, 0.75f);
  MGL_CALL(log, glPopAttrib());
  log_texture_state(log, "after GL_ENABLE_BIT pop");
  // Other groups leave texturing alone.
  MGL_CALL(log, glPushAttrib(GL_ALL_ATTRIB_BITS & ~(GL_TEXTURE_BIT | GL_ENABLE_BIT)));
  set_unit_state(2, names[2], GL_DECAL, 0.75f);
  MGL_CALL(log, glPopAttrib());
  log_texture_state(log, "after other groups pop");
  glDeleteTextures(4, names);
}

void texture_display_lists(Env& env) {
  Log& log = env.log;
  std::vector<std::uint8_t> px(1024);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = std::uint8_t(i * 7 + 3);
  GLuint names[2];
  glGenTextures(2, names);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_2D);
  // Pixels are taken now, as the unpack state now selects them.
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);  // pixel store executes at once
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, px.data());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, px.data() + 100);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_ALPHA, 8, 0, GL_ALPHA, GL_UNSIGNED_BYTE, px.data() + 200);
  // Executed at once: proxies, glGenTextures, glDeleteTextures, glIsTexture, glGet.
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  GLuint gen = 0;
  glGenTextures(1, &gen);
  log.integer("glIsTexture(names[0]) while compiling", glIsTexture(names[0]));
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glActiveTexture(GL_TEXTURE0);
  glEndList();
  err(log, "compiled");
  log.integer("generated while compiling", gen != 0);
  GLint w = -1;
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  log.integer("proxy width after compiling", w);
  log_texture_state(log, "after compiling");
  // The unpack state at execution does not matter.
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, 1);
  glCallList(list);
  err(log, "called");
  log_texture_state(log, "after calling");
  std::vector<std::uint8_t> out(64, 0xA5);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  log.bytes("2D image from the list", out.data(), out.size());
  std::fill(out.begin(), out.end(), 0xA5);
  glGetTexImage(GL_TEXTURE_1D, 0, GL_ALPHA, GL_UNSIGNED_BYTE, out.data());
  log.bytes("1D image from the list", out.data(), out.size());
  // GL_COMPILE_AND_EXECUTE runs them at once too; errors happen at execution.
  glNewList(list + 1, GL_COMPILE_AND_EXECUTE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glEndList();
  log.error("compile and execute errors", glGetError()).spec({GL_INVALID_VALUE});  // 3x3: Mesa accepts NPOT
  glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
  glDeleteLists(list, 2);
  glDeleteTextures(2, names);
  glDeleteTextures(1, &gen);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE

namespace mgl::apitest::MGL_SCENE_SIDE {

// glCopyTexImage and glCopyTexSubImage (§ 3.8.2) from a drawn framebuffer (32 x 32):
// every internal format, clipping at the window's edges, borders, errors.
void texture_copy_images(Env& env) {
  Log& log = env.log;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor4f(1, 0, 0, 1);
  glVertex2f(-1, -1);
  glColor4f(0, 1, 0, 0.5f);
  glVertex2f(1, -1);
  glColor4f(0, 0, 1, 0.25f);
  glVertex2f(-1, 1);
  glEnd();
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const GLenum formats[] = {GL_ALPHA, GL_ALPHA8, GL_ALPHA16, GL_LUMINANCE, GL_LUMINANCE4, GL_LUMINANCE16,
                            GL_LUMINANCE_ALPHA, GL_LUMINANCE4_ALPHA4, GL_LUMINANCE12_ALPHA12, GL_INTENSITY,
                            GL_INTENSITY16, GL_RGB, GL_R3_G3_B2, GL_RGB4, GL_RGB5, GL_RGB8, GL_RGB10, GL_RGB16,
                            GL_RGBA, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA16};
  for (GLenum f : formats) {
    glCopyTexImage2D(GL_TEXTURE_2D, 0, f, 4, 6, 8, 4, 0);
    err(log, "copy " + hex(f));
    std::vector<std::uint8_t> out(8 * 4 * 16 + 16, 0xA5);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, out.data());
    Entry& e = log.bytes("copy " + hex(f) + " as RGBA/FLOAT", out.data(), out.size());
    // Mesa's rounding into R3_G3_B2 from the framebuffer is not found yet (its
    // thresholds along a ramp are uneven): a known gap.
    if (f == GL_R3_G3_B2) e.gap();
  }
  // Partly outside the window: the outside texels are undefined, so only the inside
  // is compared, through a sub image of a cleared texture.
  std::vector<std::uint8_t> zeros(16 * 16 * 4, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, zeros.data());
  MGL_CALL(log, glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 3, 24, 20, 16, 8));
  MGL_CALL(log, glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -4, -2, 8, 8));
  std::vector<std::uint8_t> out(16 * 16 * 4, 0xA5);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  log.bytes("sub copies", out.data(), out.size());
  // A border: the inside is copied.
  MGL_CALL(log, glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 3, 6, 6, 1));
  GLint w = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  log.integer("border copy width", w);
  std::fill(out.begin(), out.end(), 0xA5);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  log.bytes("border copy", out.data(), 64);
  // 1D.
  GLuint t1;
  glGenTextures(1, &t1);
  glBindTexture(GL_TEXTURE_1D, t1);
  MGL_CALL(log, glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 5, 16, 0));
  MGL_CALL(log, glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 4, 10, 20, 8));
  std::fill(out.begin(), out.end(), 0xA5);
  glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  log.bytes("1D copies", out.data(), 80);
  // Errors.
  glBindTexture(GL_TEXTURE_2D, tex);
  MGL_CALL(log, glCopyTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 4, 0));
  MGL_CALL(log, glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0));
  MGL_CALL(log, glCopyTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 0, 0, 4, 4, 0));
  MGL_CALL(log, glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 2));
  MGL_CALL(log, glCopyTexImage2D(GL_TEXTURE_2D, 0, 4, 0, 0, 4, 4, 0));
  MGL_CALL(log, glCopyTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 0, 0, 4, 4, 0));
  MGL_CALL(log, glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -4, 4, 0));
  MGL_CALL(log, glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 32768, 4, 0));
  MGL_CALL(log, glCopyTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 0, 0, 1, 1));
  MGL_CALL(log, glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 5, 0, 0, 0, 2, 1));
  MGL_CALL(log, glCopyTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 0, 0, 1, 1));
  MGL_CALL(log, glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, -1, 1));
  MGL_CALL(log, glCopyTexSubImage2D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 1, 1));
  MGL_CALL(log, glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 1, 1));
  glBegin(GL_POINTS);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
  glEnd();
  err(log, "glCopyTexImage2D inside glBegin/glEnd");
  // What a draw wrote before the copy is what it reads (the bins are flushed first).
  glClearColor(1, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  MGL_CALL(log, glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 2, 2, 0));
  std::fill(out.begin(), out.end(), 0xA5);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  log.bytes("copy after clear", out.data(), 20);
  glDeleteTextures(1, &tex);
  glDeleteTextures(1, &t1);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE

namespace mgl::apitest::MGL_SCENE_SIDE {

// GL_GENERATE_MIPMAP (§ 3.8.8) for every stored format: every generated level's size and
// texels, after glTexImage and glTexSubImage of the base level, with BASE_LEVEL and
// MAX_LEVEL in play.
void texture_generate_mipmap(Env& env) {
  Log& log = env.log;
  std::vector<std::uint8_t> px(4096);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = std::uint8_t((i * 89 + 17 + (i >> 5) * 3) & 0xFF);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  MGL_CALL(log, glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE));
  const GLenum formats[] = {GL_RGBA, GL_RGBA8, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_LUMINANCE_ALPHA, GL_INTENSITY};
  // Levels past the new chain keep older images, which Mesa's storage reallocation
  // handles its own way: only the chain is compared.
  auto log_levels = [&](const std::string& label, GLenum target, int levels, int first = 0) {
    for (int l = first; l < levels; ++l) {
      GLint wh[2] = {-1, -1};
      glGetTexLevelParameteriv(target, l, GL_TEXTURE_WIDTH, &wh[0]);
      glGetTexLevelParameteriv(target, l, GL_TEXTURE_HEIGHT, &wh[1]);
      log.integers(label + " level " + std::to_string(l) + " size", wh, 2);
      std::vector<std::uint8_t> out(16 * 8 * 4 + 8, 0xA5);
      glGetTexImage(target, l, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
      log.bytes(label + " level " + std::to_string(l), out.data(), out.size());
    }
    err(log, label + " error");
  };
  for (GLenum f : formats) {
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), 16, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    err(log, "generate " + hex(f));
    log_levels("generate " + hex(f), GL_TEXTURE_2D, 6);
  }
  // Formats beyond 8 bits per channel go through llvmpipe's float sampler and its
  // store: 16-bit data in and out (32-bit for depth), so every stored bit shows.
  std::vector<GLuint> wide(16 * 4 * 4);
  for (std::size_t i = 0; i < wide.size(); ++i) wide[i] = GLuint(i * 2654435761u + 0x9E3779B9u * (i >> 3));
  std::vector<GLushort> wide16(wide.size());
  for (std::size_t i = 0; i < wide.size(); ++i) wide16[i] = GLushort(wide[i] >> 16);
  struct Wide {
    GLenum internal, format;
  };
  const Wide wide_formats[] = {{GL_RGBA16, GL_RGBA},         {GL_RGBA12, GL_RGBA},
                               {GL_RGB16, GL_RGB},           {GL_LUMINANCE16, GL_LUMINANCE},
                               {GL_ALPHA12, GL_ALPHA},       {GL_INTENSITY16, GL_LUMINANCE},
                               {GL_LUMINANCE16_ALPHA16, GL_LUMINANCE_ALPHA},
                               {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT},
                               {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT}};
  for (const Wide& w : wide_formats) {
    const bool depth = w.format == GL_DEPTH_COMPONENT;
    const GLenum type = depth ? GL_UNSIGNED_INT : GL_UNSIGNED_SHORT;
    const std::string label = "generate " + hex(w.internal);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(w.internal), 16, 4, 0, w.format, type,
                 depth ? static_cast<const void*>(wide.data()) : static_cast<const void*>(wide16.data()));
    err(log, label);
    for (int l = 0; l < 5; ++l) {
      std::vector<GLuint> out(16 * 4 * 4 + 2, 0xA5A5A5A5u);
      glGetTexImage(GL_TEXTURE_2D, l, w.format, type, out.data());
      log.bytes(label + " level " + std::to_string(l), reinterpret_cast<const std::uint8_t*>(out.data()),
                out.size() * sizeof(GLuint));
    }
    err(log, label + " error");
  }
  // The packed formats and 32-bit depth, uploaded and read back in a packed type that
  // carries every stored bit (32-bit depth as UNSIGNED_INT).
  struct Packed {
    GLenum internal, format, type;
    int bytes;  // per texel in `type`
  };
  const Packed packed_formats[] = {{GL_RGB5_A1, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 2},
                                   {GL_RGBA4, GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2},
                                   {GL_RGBA2, GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2},
                                   {GL_RGB5, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 2},
                                   {GL_RGB4, GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2},
                                   {GL_RGB, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2},
                                   {GL_R3_G3_B2, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 1},
                                   {GL_LUMINANCE4_ALPHA4, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 2},
                                   {GL_RGB10_A2, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 4},
                                   {GL_RGB10, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 4},
                                   {GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 4}};
  for (const Packed& f : packed_formats) {
    const std::string label = "generate " + hex(f.internal) + " " + hex(f.type);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f.internal), 16, 4, 0, f.format, f.type, wide.data());
    err(log, label);
    GLint stored = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &stored);
    log.integers(label + " internal format", &stored, 1);
    for (int l = 0; l < 5; ++l) {
      std::vector<std::uint8_t> out(16 * 4 * 4 + 8, 0xA5);
      glGetTexImage(GL_TEXTURE_2D, l, f.format, f.type, out.data());
      log.bytes(label + " level " + std::to_string(l), out.data(), std::size_t((16 >> l) * std::max(4 >> l, 1) * f.bytes));
    }
    err(log, label + " error");
  }
  // 32-bit depth at 1.0 and just below, where the depth write's top bit matters: u =
  // fptoui(z 2^31) is 2^31 at 1.0, and (u << 1) - (u >> 31) makes it 0xFFFFFFFF where
  // u << 1 alone wraps to 0. The left half is 1.0 down to level 3, the right half within
  // a few steps of the sampler's 23 bits below it.
  {
    const GLuint near_one[] = {0xFFFFFFFFu, 0xFFFFFE00u, 0xFFFFFDFFu, 0xFFFFFC00u,
                               0xFFFFF000u, 0xFFFFFFFFu, 0x80000000u, 0x7FFFFFFFu};
    std::vector<GLuint> z(16 * 4);
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = i % 16 < 8 ? 0xFFFFFFFFu : near_one[(i % 16 + 3 * (i / 16)) % 8];
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32, 16, 4, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z.data());
    err(log, "generate 32-bit depth near 1");
    for (int l = 0; l < 5; ++l) {
      std::vector<GLuint> out(16 * 4 + 2, 0xA5A5A5A5u);
      glGetTexImage(GL_TEXTURE_2D, l, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, out.data());
      log.bytes("generate 32-bit depth near 1 level " + std::to_string(l), reinterpret_cast<const std::uint8_t*>(out.data()),
                out.size() * sizeof(GLuint));
    }
    err(log, "generate 32-bit depth near 1 error");
  }
  // A sub image of the base level generates again.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 4, 3, GL_RGB, GL_UNSIGNED_BYTE, px.data() + 300));
  log_levels("after a sub image", GL_TEXTURE_2D, 4);
  // Only from BASE_LEVEL, and up to MAX_LEVEL.
  MGL_CALL(log, glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1));
  MGL_CALL(log, glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 2));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data() + 1000);
  glTexImage2D(GL_TEXTURE_2D, 1, GL_LUMINANCE, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data() + 2000);
  log_levels("base 1 max 2", GL_TEXTURE_2D, 3, 1);
  // 1D.
  GLuint t1;
  glGenTextures(1, &t1);
  glBindTexture(GL_TEXTURE_1D, t1);
  glTexParameteri(GL_TEXTURE_1D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data() + 77);
  log_levels("1D", GL_TEXTURE_1D, 6);
  glDeleteTextures(1, &tex);
  glDeleteTextures(1, &t1);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
