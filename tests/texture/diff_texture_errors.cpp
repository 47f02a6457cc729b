// Differential sequences of texture image errors, proxies and the pixel-store rules
// (GL 1.5 § 3.6.4, § 3.8.1-3.8.3, § 4.3.2, § 6.1.4): every bad argument's error with
// the state after it, proxy results, and the unpack and pack addressing of uploads and
// read-backs, byte for byte against Mesa. Compiled twice like tests/api's sequences.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "texture_sequences.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

std::vector<std::uint8_t> pattern(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = std::uint8_t((i * 73 + 5 + (i >> 7) * 29) & 0xFF);
  return v;
}

// `absent_format`: the image is absent (never specified: 1) or a failed proxy (0), whose
// internal format GL 1.5 gives (Mesa answers GL_RGBA for both, as GL 4.0 does).
void log_level(Log& log, const std::string& label, GLenum target, GLint level, int absent_format = -1) {
  const GLenum pnames[] = {GL_TEXTURE_WIDTH,     GL_TEXTURE_HEIGHT,    GL_TEXTURE_DEPTH,      GL_TEXTURE_BORDER,
                           GL_TEXTURE_RED_SIZE,  GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_COMPRESSED};
  int v[8];
  for (int k = 0; k < 8; ++k) {
    v[k] = kIntSentinel;
    glGetTexLevelParameteriv(target, level, pnames[k], &v[k]);
  }
  err(log, label + " level parameters error");
  log.integers(label + " level parameters", v, 8);
  int f = kIntSentinel;
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_INTERNAL_FORMAT, &f);
  Entry& e = log.integers(label + " GL_TEXTURE_INTERNAL_FORMAT", &f, 1);
  if (absent_format >= 0) e.spec({double(absent_format)});
}

void log_image(Log& log, const std::string& label, GLenum target, GLint level, GLenum format, GLenum type,
               std::size_t bytes) {
  std::vector<std::uint8_t> out(bytes, 0xA5);
  glGetTexImage(target, level, format, type, out.data());
  err(log, label + " glGetTexImage error");
  log.bytes(label + " glGetTexImage", out.data(), out.size());
}

void reset_store() {
  const GLenum names[] = {GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS, GL_UNPACK_IMAGE_HEIGHT,
                          GL_UNPACK_SKIP_IMAGES, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_PACK_ROW_LENGTH,
                          GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS, GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES,
                          GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST};
  for (GLenum n : names) glPixelStorei(n, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

}  // namespace

void texture_image_errors(Env& env) {
  Log& log = env.log;
  const auto px = pattern(4096);
  const void* p = px.data();
  reset_store();
  GLuint tex[3];
  glGenTextures(3, tex);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  // Targets.
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(0, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage1D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  // Levels, borders, sizes.
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 15, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 14, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 14, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, -1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, -4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32768, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 16384, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr));
  // Formats and types.
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 0, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, 0, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_BITMAP, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_INT_8_8_8_8, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_INTENSITY, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, 0, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA + 0x100, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_COLOR_INDEX, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  // Depth textures are 1D and 2D (ARB_depth_texture); Mesa takes cube maps as well.
  glBindTexture(GL_TEXTURE_3D, tex[1]);
  MGL_CALL(log, glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, p));
  log_level(log, "after the errors", GL_TEXTURE_2D, 0);
  log_image(log, "after the errors", GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, 80);
  // GL 1.5's power-of-two rule (Mesa has ARB_texture_non_power_of_two).
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
  log.error("glTexImage2D 3x4", glGetError()).spec({GL_INVALID_VALUE});
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
  log.error("glTexImage2D 4x6", glGetError()).spec({GL_INVALID_VALUE});
  glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  log.error("glTexImage1D proxy 5", glGetError()).spec({GL_INVALID_VALUE});
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  // A border of 1 around 2^n; Mesa strips it (the image is the inside, border 0).
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  log_level(log, "border 6x4", GL_TEXTURE_2D, 0);
  log_image(log, "border 6x4", GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, 80);
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  log_level(log, "border 4x4", GL_TEXTURE_2D, 0);
  glBindTexture(GL_TEXTURE_1D, tex[2]);
  MGL_CALL(log, glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 10, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, p));
  log_level(log, "1D border", GL_TEXTURE_1D, 0);
  log_image(log, "1D border", GL_TEXTURE_1D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, 16);
  MGL_CALL(log, glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 4, 4, 4, 1, GL_RGB, GL_UNSIGNED_BYTE, p));
  log_level(log, "3D border", GL_TEXTURE_3D, 0);
  log_image(log, "3D border", GL_TEXTURE_3D, 0, GL_RGB, GL_UNSIGNED_BYTE, 40);
  // Colour indices through the default index-to-RGBA maps (one entry, 0): all zero.
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 2, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, p));
  log_image(log, "colour indices", GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, 40);
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 2, 0, GL_COLOR_INDEX, GL_FLOAT, p));
  log_image(log, "colour indices into luminance", GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, 16);
  // Null pixels: an image of undefined contents, sized.
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr));
  log_level(log, "null pixels", GL_TEXTURE_2D, 1);
  // Cube faces are square.
  GLuint cube;
  glGenTextures(1, &cube);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  for (int f = 0; f < 6; ++f) {
    glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGB, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data() + f * 16);
    err(log, "cube face " + std::to_string(f));
  }
  for (int f = 0; f < 6; ++f) {
    log_level(log, "cube face " + std::to_string(f), GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0);
    log_image(log, "cube face " + std::to_string(f), GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGBA,
              GL_UNSIGNED_BYTE, 24);
  }
  // Between glBegin and glEnd.
  glBegin(GL_POINTS);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glEnd();
  err(log, "glTexImage2D inside glBegin/glEnd");
  glDeleteTextures(3, tex);
  glDeleteTextures(1, &cube);
}

void texture_proxies(Env& env) {
  Log& log = env.log;
  reset_store();
  struct Case {
    const char* name;
    int dims;
    GLenum target;
    GLint level, internal;
    GLsizei w, h, d;
    GLint border;
    bool fails = false;
  };
  const Case cases[] = {
      {"2D 64x64", 2, GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 64, 1, 0},
      {"2D 16384x16384", 2, GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 1, 0},
      {"2D 16384x16384 RGBA16", 2, GL_PROXY_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 1, 0, true},
      {"2D 32768x1", 2, GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 32768, 1, 1, 0, true},
      {"2D level 3 4096", 2, GL_PROXY_TEXTURE_2D, 3, GL_LUMINANCE, 4096, 1, 1, 0, true},
      {"2D level 3 2048", 2, GL_PROXY_TEXTURE_2D, 3, GL_LUMINANCE, 2048, 1, 1, 0},
      {"2D border", 2, GL_PROXY_TEXTURE_2D, 0, GL_RGB5, 66, 34, 1, 1},
      {"1D 16384", 1, GL_PROXY_TEXTURE_1D, 0, GL_ALPHA, 16384, 1, 1, 0},
      {"1D 16386 border", 1, GL_PROXY_TEXTURE_1D, 0, GL_ALPHA, 16386, 1, 1, 1},
      {"1D 32768", 1, GL_PROXY_TEXTURE_1D, 0, GL_ALPHA, 32768, 1, 1, 0, true},
      {"3D 2048 cube", 3, GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 2048, 2048, 2048, 0, true},
      {"3D 512 cube", 3, GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 512, 512, 512, 0},
      {"3D 4096x1x1", 3, GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 4096, 1, 1, 0, true},
      {"3D 16x16x16", 3, GL_PROXY_TEXTURE_3D, 0, GL_INTENSITY12, 16, 16, 16, 0},
      {"cube 64", 2, GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGB, 64, 64, 1, 0},
      {"cube 64x32", 2, GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGB, 64, 32, 1, 0, true},
      {"2D depth", 2, GL_PROXY_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 32, 32, 1, 0},
  };
  for (const Case& c : cases) {
    if (c.dims == 1) glTexImage1D(c.target, c.level, c.internal, c.w, c.border, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    if (c.dims == 2)
      glTexImage2D(c.target, c.level, c.internal, c.w, c.h, c.border,
                   c.internal == GL_DEPTH_COMPONENT24 ? GL_DEPTH_COMPONENT : GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    if (c.dims == 3) glTexImage3D(c.target, c.level, c.internal, c.w, c.h, c.d, c.border, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    err(log, std::string("proxy ") + c.name);
    log_level(log, std::string("proxy ") + c.name, c.target, c.level, c.fails ? 0 : -1);
  }
  // Errors still apply to proxies; the earlier proxy state stays.
  MGL_CALL(log, glTexImage2D(GL_PROXY_TEXTURE_2D, 0, 7, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr));
  MGL_CALL(log, glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, nullptr));
  log_level(log, "proxy after errors", GL_PROXY_TEXTURE_2D, 0);
  // A level never specified.
  log_level(log, "proxy level 5", GL_PROXY_TEXTURE_2D, 5, 1);
  // Proxies are not for the other commands.
  MGL_CALL(log, glTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr));
  GLubyte out[16];
  MGL_CALL(log, glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out));
  GLint v = kIntSentinel;
  MGL_CALL(log, glGetTexParameteriv(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v));
}

void texture_sub_image_and_queries(Env& env) {
  Log& log = env.log;
  const auto px = pattern(4096);
  const void* p = px.data();
  reset_store();
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  // No image yet.
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 4, 2, GL_RGB, GL_UNSIGNED_BYTE, px.data() + 500));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 3, 8, 1, GL_LUMINANCE, GL_FLOAT, px.data() + 1000));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 7, 0, 1, 4, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, px.data() + 7));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  log_image(log, "after sub images", GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, 160);
  // Errors, in Mesa's order.
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 15, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, 0, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, 0, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, -1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 7, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 3, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage1D(GL_TEXTURE_2D, 0, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  log_image(log, "after sub image errors", GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, 160);
  // 1D and 3D sub images.
  GLuint t1, t3;
  glGenTextures(1, &t1);
  glGenTextures(1, &t3);
  glBindTexture(GL_TEXTURE_1D, t1);
  MGL_CALL(log, glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB5_A1, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 4, GL_ALPHA, GL_UNSIGNED_SHORT, px.data() + 33));
  MGL_CALL(log, glTexSubImage1D(GL_TEXTURE_1D, 0, 6, 3, GL_ALPHA, GL_UNSIGNED_SHORT, px.data() + 33));
  log_image(log, "1D sub", GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_SHORT, 80);
  glBindTexture(GL_TEXTURE_3D, t3);
  MGL_CALL(log, glTexImage3D(GL_TEXTURE_3D, 0, GL_LUMINANCE_ALPHA, 4, 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 0, 1, 2, 2, 3, GL_LUMINANCE_ALPHA, GL_BYTE, px.data() + 99));
  MGL_CALL(log, glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 2, 1, 1, 3, GL_LUMINANCE_ALPHA, GL_BYTE, px.data() + 99));
  log_image(log, "3D sub", GL_TEXTURE_3D, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 80);
  // glGetTexImage errors.
  GLubyte out[64];
  MGL_CALL(log, glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, out));
  MGL_CALL(log, glGetTexImage(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, out));
  MGL_CALL(log, glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, out));
  MGL_CALL(log, glGetTexImage(GL_TEXTURE_2D, 15, GL_RGBA, GL_UNSIGNED_BYTE, out));
  MGL_CALL(log, glGetTexImage(GL_TEXTURE_2D, 0, 0, GL_UNSIGNED_BYTE, out));
  MGL_CALL(log, glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, 0, out));
  MGL_CALL(log, glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_SHORT_5_5_5_1, out));
  MGL_CALL(log, glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out));
  std::fill(std::begin(out), std::end(out), 0x5A);
  MGL_CALL(log, glGetTexImage(GL_TEXTURE_2D, 5, GL_RGBA, GL_UNSIGNED_BYTE, out));
  log.bytes("level without an image: untouched", out, sizeof out);
  // glGetTexLevelParameter errors and a level never specified.
  GLint v = kIntSentinel;
  MGL_CALL(log, glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v));
  MGL_CALL(log, glGetTexLevelParameteriv(0, 0, GL_TEXTURE_WIDTH, &v));
  MGL_CALL(log, glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, &v));
  MGL_CALL(log, glGetTexLevelParameteriv(GL_TEXTURE_2D, 15, GL_TEXTURE_WIDTH, &v));
  MGL_CALL(log, glGetTexLevelParameteriv(GL_TEXTURE_3D, 12, GL_TEXTURE_WIDTH, &v));
  MGL_CALL(log, glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_MIN_FILTER, &v));
  MGL_CALL(log, glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &v));
  log.integers("value after level parameter errors", &v, 1);
  log_level(log, "level 3", GL_TEXTURE_2D, 3, 1);
  glBegin(GL_POINTS);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  glEnd();
  err(log, "glGetTexImage inside glBegin/glEnd");
  glDeleteTextures(1, &tex);
}

void texture_pixel_store(Env& env) {
  Log& log = env.log;
  const auto px = pattern(8192);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  struct Pair {
    GLenum format, type;
    int bytes;  // per pixel
  };
  const Pair pairs[] = {{GL_RGB, GL_UNSIGNED_BYTE, 3},       {GL_LUMINANCE, GL_UNSIGNED_BYTE, 1},
                        {GL_RGBA, GL_UNSIGNED_SHORT, 8},     {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2},
                        {GL_LUMINANCE_ALPHA, GL_FLOAT, 8},   {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8, 4},
                        {GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 4}};
  const GLint alignments[] = {1, 2, 4, 8};
  for (const Pair& pr : pairs)
    for (GLint a : alignments)
      for (GLint row_length : {0, 7})
        for (GLint skip : {0, 2})
          for (GLint swap : {0, 1}) {
            reset_store();
            glPixelStorei(GL_UNPACK_ALIGNMENT, a);
            glPixelStorei(GL_UNPACK_ROW_LENGTH, row_length);
            glPixelStorei(GL_UNPACK_SKIP_PIXELS, skip);
            glPixelStorei(GL_UNPACK_SKIP_ROWS, skip / 2);
            glPixelStorei(GL_UNPACK_SWAP_BYTES, swap);
            glPixelStorei(GL_UNPACK_LSB_FIRST, swap);
            glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 9);  // ignored by 2D images
            glPixelStorei(GL_UNPACK_SKIP_IMAGES, 3);
            const std::string label = hex(pr.format) + "/" + hex(pr.type) + " align " + std::to_string(a) + " row " +
                                      std::to_string(row_length) + " skip " + std::to_string(skip) + " swap " +
                                      std::to_string(swap);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 4, 2, 0, pr.format, pr.type, px.data());
            err(log, label);
            // Read back under the same rules, packing.
            glPixelStorei(GL_PACK_ALIGNMENT, a);
            glPixelStorei(GL_PACK_ROW_LENGTH, row_length);
            glPixelStorei(GL_PACK_SKIP_PIXELS, skip);
            glPixelStorei(GL_PACK_SKIP_ROWS, skip / 2);
            glPixelStorei(GL_PACK_SWAP_BYTES, swap);
            // Mesa swaps the bytes of the first width x height elements of the client
            // memory, not of the pixels the skips select (texstore.c texstore_rgba), so
            // with skips it reads bytes it never swapped: only informative there.
            if (swap && skip) {
              std::vector<std::uint8_t> out(200, 0xA5);
              glGetTexImage(GL_TEXTURE_2D, 0, pr.format, pr.type, out.data());
              err(log, label + " glGetTexImage error");
              log.bytes(label + " glGetTexImage (Mesa swaps other bytes)", out.data(), out.size()).informative();
            } else {
              log_image(log, label, GL_TEXTURE_2D, 0, pr.format, pr.type, 200);
            }
          }
  // 3D: image height and skipped images, both ways.
  GLuint t3;
  glGenTextures(1, &t3);
  glBindTexture(GL_TEXTURE_3D, t3);
  for (GLint image_height : {0, 3})
    for (GLint skip_images : {0, 1}) {
      reset_store();
      glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, image_height);
      glPixelStorei(GL_UNPACK_SKIP_IMAGES, skip_images);
      glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
      const std::string label = "3D image height " + std::to_string(image_height) + " skip " + std::to_string(skip_images);
      glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, px.data());
      err(log, label);
      glPixelStorei(GL_PACK_IMAGE_HEIGHT, image_height);
      glPixelStorei(GL_PACK_SKIP_IMAGES, skip_images);
      log_image(log, label, GL_TEXTURE_3D, 0, GL_RGB, GL_UNSIGNED_BYTE, 120);
    }
  // Mipmap levels of one object.
  reset_store();
  glBindTexture(GL_TEXTURE_2D, tex);
  for (int level = 0; level < 4; ++level) {
    const int size = 8 >> level;
    glTexImage2D(GL_TEXTURE_2D, level, GL_LUMINANCE8_ALPHA8, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data() + level * 7);
    err(log, "level " + std::to_string(level));
  }
  for (int level = 0; level < 4; ++level) {
    log_level(log, "level " + std::to_string(level), GL_TEXTURE_2D, level);
    log_image(log, "level " + std::to_string(level), GL_TEXTURE_2D, level, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 140);
  }
  reset_store();
  glDeleteTextures(1, &tex);
  glDeleteTextures(1, &t3);
}

// The errors of glCompressedTexImage and glCompressedTexSubImage with a format that is
// compressed (DXT1 RGB 0x83F0, DXT1 RGBA 0x83F1, DXT3 0x83F2, DXT5 0x83F3), and of the
// uncompressed commands into such images: Mesa's order, target, format, level, border,
// imageSize, dimensions; sub-images inside the image and on block boundaries.
void texture_compressed_s3tc_errors(Log& log, const void* p) {
  const GLenum dxt1 = 0x83F0, dxt1a = 0x83F1, dxt3 = 0x83F2, dxt5 = 0x83F3;
  GLuint tex[2];
  glGenTextures(2, tex);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
  MGL_CALL(log, glCompressedTexImage1D(GL_TEXTURE_1D, 0, dxt1, 4, 0, 8, p));
  MGL_CALL(log, glCompressedTexImage1D(GL_PROXY_TEXTURE_1D, 0, dxt1, 4, 0, 8, p));
  MGL_CALL(log, glCompressedTexImage3D(GL_TEXTURE_3D, 0, dxt5, 4, 4, 1, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage3D(GL_PROXY_TEXTURE_3D, 0, dxt5, 4, 4, 1, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, -1, dxt1, 4, 4, 0, 8, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 20, dxt1, 4, 4, 0, 8, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, dxt1, 4, 4, 1, 8, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, dxt1, 4, 4, 0, 7, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, dxt1, 4, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, dxt3, 4, 4, 0, 8, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, dxt1, 4, 4, 0, -8, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, dxt1, -4, 4, 0, 0, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, dxt1, -4, 4, 0, 8, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, dxt1, 1 << 20, 4, 0, (1 << 18) * 8, nullptr));
  MGL_CALL(log, glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, dxt1, 1 << 20, 4, 0, (1 << 18) * 8, nullptr));
  log_level(log, "failed DXT1 proxy", GL_PROXY_TEXTURE_2D, 0, 0);
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, dxt1, 8, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP, 0, dxt1, 4, 4, 0, 8, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, dxt1, 4, 4, 0, 8, p));
  // Uncompressed data into the formats: 2D and cube maps, without a border.
  MGL_CALL(log, glTexImage1D(GL_TEXTURE_1D, 0, GLint(dxt1), 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage3D(GL_TEXTURE_3D, 0, GLint(dxt5), 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GLint(dxt1), 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GLint(dxt1a), 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, p));
  MGL_CALL(log, glCopyTexImage1D(GL_TEXTURE_1D, 0, dxt1, 0, 0, 4, 0));
  // Sub-images of an 8x8 DXT1 image.
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, dxt1, 8, 8, 0, 32, p));
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 4, 4, dxt1, 8, p));
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 4, 4, dxt1, 8, p));
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 4, 2, 4, dxt1, 8, p));
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 4, dxt1, 16, p));
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, -4, 0, 4, 4, dxt1, 8, p));
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, dxt1, 16, p));
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, dxt5, 16, p));
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 4, 4, dxt1, 8, p));
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -4, 4, dxt1, 0, p));
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, dxt1, 0, p));
  MGL_CALL(log, glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, dxt1, 8, p));
  MGL_CALL(log, glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, dxt1, 8, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 0, 3, 4, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, p));
  MGL_CALL(log, glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 0, 0, 4, 4));
  MGL_CALL(log, glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 0, 0, 4, 4));
  log_level(log, "DXT1 8x8", GL_TEXTURE_2D, 0);
  std::vector<std::uint8_t> out(64, 0x5A);
  MGL_CALL(log, glGetCompressedTexImage(GL_TEXTURE_2D, 0, out.data()));
  log.bytes("DXT1 8x8 blocks", out.data(), out.size());
  // An absent level: GL_INVALID_OPERATION (§ 6.1.4; Mesa GL_INVALID_VALUE, as above).
  log.error("glGetCompressedTexImage of an absent level of a DXT1 texture",
            (glGetCompressedTexImage(GL_TEXTURE_2D, 1, out.data()), glGetError()))
      .spec({GL_INVALID_OPERATION});
  // A generic format stored as DXT1 takes no DXT1 sub-image (its internal format differs).
  glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
  MGL_CALL(log, glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, dxt1, 8, p));
  MGL_CALL(log, glGetCompressedTexImage(GL_TEXTURE_2D, 0, out.data()));
  log_level(log, "GL_COMPRESSED_RGB 8x8", GL_TEXTURE_2D, 0);
  glDeleteTextures(2, tex);
}

// The compressed-image commands (§ 3.8.3) and queries. miniGL lists the S3TC formats of
// Mesa's list (DXT1 RGB, DXT3, DXT5); Mesa lists FXT1 and ETC2/EAC formats too
// (tests/render/expected-differences.txt, compressed-texture-formats), which are left
// out here. Every call gets Mesa's error: the generic formats and the uncompressed ones
// are no compressed format to glCompressedTexImage, the sub-image commands check the
// target (no 1D compressed texture, no 3D one for these formats), then the format,
// before the level and the image; an uncompressed image has no compressed form to read
// back; then the S3TC formats' own errors (texture_compressed_s3tc_errors).
void texture_compressed(Env& env) {
  Log& log = env.log;
  GLint n = kIntSentinel;
  glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
  log.integers("GL_NUM_COMPRESSED_TEXTURE_FORMATS", &n, 1).spec({3});
  GLint formats[32];
  std::fill(std::begin(formats), std::end(formats), kIntSentinel);
  glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, formats);
  // Mesa's list: FXT1 RGB and RGBA, then DXT1 RGB, DXT3, DXT5, then ETC2/EAC.
  log.integers("GL_COMPRESSED_TEXTURE_FORMATS", formats, 4).spec({0x83F0, 0x83F2, 0x83F3, double(kIntSentinel)});
  err(log, "format queries");
  const auto px = pattern(4096);
  const void* p = px.data();
  GLuint tex[3];
  glGenTextures(3, tex);
  glBindTexture(GL_TEXTURE_1D, tex[0]);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glBindTexture(GL_TEXTURE_3D, tex[2]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLenum generic[] = {GL_COMPRESSED_ALPHA,     GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA,
                            GL_COMPRESSED_INTENSITY, GL_COMPRESSED_RGB,       GL_COMPRESSED_RGBA};
  const GLenum plain[] = {GL_RGBA, GL_RGB8, GL_LUMINANCE, GL_DEPTH_COMPONENT, 0, 3, GL_COLOR_INDEX};
  for (const GLenum f : generic) {
    const std::string k = hex(f);
    log.error("glCompressedTexImage1D(1D, " + k + ")", (glCompressedTexImage1D(GL_TEXTURE_1D, 0, f, 4, 0, 16, p), glGetError()));
    log.error("glCompressedTexImage2D(2D, " + k + ")", (glCompressedTexImage2D(GL_TEXTURE_2D, 0, f, 4, 4, 0, 16, p), glGetError()));
    log.error("glCompressedTexImage3D(3D, " + k + ")",
              (glCompressedTexImage3D(GL_TEXTURE_3D, 0, f, 4, 4, 1, 0, 16, p), glGetError()));
  }
  for (const GLenum f : plain) {
    const std::string k = hex(f);
    log.error("glCompressedTexImage2D(2D, " + k + ")", (glCompressedTexImage2D(GL_TEXTURE_2D, 0, f, 4, 4, 0, 64, p), glGetError()));
    log.error("glCompressedTexImage2D(cube +x, " + k + ")",
              (glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, f, 4, 4, 0, 64, p), glGetError()));
  }
  // Bad targets, levels, borders, sizes and image sizes with a generic format.
  const GLenum rgba = GL_COMPRESSED_RGBA;
  MGL_CALL(log, glCompressedTexImage1D(GL_TEXTURE_2D, 0, rgba, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage1D(GL_PROXY_TEXTURE_1D, 0, rgba, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_1D, 0, rgba, 4, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_3D, 0, rgba, 4, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP, 0, rgba, 4, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, rgba, 4, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, rgba, 4, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(0, 0, rgba, 4, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage3D(GL_TEXTURE_2D, 0, rgba, 4, 4, 1, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage3D(GL_PROXY_TEXTURE_3D, 0, rgba, 4, 4, 1, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, -1, rgba, 4, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 20, rgba, 4, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, rgba, 4, 4, 1, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, rgba, -4, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, rgba, 3, 4, 0, 16, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, rgba, 4, 4, 0, -1, p));
  MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, rgba, 4, 4, 0, 16, nullptr));
  log_level(log, "2D after the compressed uploads", GL_TEXTURE_2D, 0, 1);
  // Sub images of uncompressed images, and of none.
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
  err(log, "uncompressed images");
  for (const GLenum f : {GLenum(GL_RGBA), GLenum(GL_COMPRESSED_RGB), GLenum(GL_COMPRESSED_INTENSITY), GLenum(0)}) {
    const std::string k = hex(f);
    log.error("glCompressedTexSubImage1D(1D, " + k + ")",
              (glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, f, 16, p), glGetError()));
    log.error("glCompressedTexSubImage2D(2D, " + k + ")",
              (glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, f, 16, p), glGetError()));
    log.error("glCompressedTexSubImage2D(2D, level -1, " + k + ")",
              (glCompressedTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 4, 4, f, 16, p), glGetError()));
    log.error("glCompressedTexSubImage2D(2D, level 3 (none), " + k + ")",
              (glCompressedTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 4, 4, f, 16, p), glGetError()));
    log.error("glCompressedTexSubImage2D(cube -z, " + k + ")",
              (glCompressedTexSubImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, 0, 0, 4, 4, f, 16, p), glGetError()));
    log.error("glCompressedTexSubImage2D(1D, " + k + ")",
              (glCompressedTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 4, 4, f, 16, p), glGetError()));
    log.error("glCompressedTexSubImage3D(3D, " + k + ")",
              (glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, f, 16, p), glGetError()));
    log.error("glCompressedTexSubImage3D(2D, " + k + ")",
              (glCompressedTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 1, f, 16, p), glGetError()));
  }
  log_image(log, "2D after the compressed sub images", GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, 8 * 8 * 4);
  // Read-back: uncompressed images (the generic formats llvmpipe stores uncompressed
  // too among them), missing levels, bad targets and levels.
  std::vector<std::uint8_t> out(1024, 0x5A);
  MGL_CALL(log, glGetCompressedTexImage(GL_TEXTURE_1D, 0, out.data()));
  MGL_CALL(log, glGetCompressedTexImage(GL_TEXTURE_2D, 0, out.data()));
  MGL_CALL(log, glGetCompressedTexImage(GL_TEXTURE_3D, 0, out.data()));
  // An absent image is not stored compressed: GL_INVALID_OPERATION (§ 6.1.4). Mesa
  // checks glGetTextureSubImage's dimensions first: GL_INVALID_VALUE for 1D and 2D
  // (a height or depth of 0 is not 1), nothing for a cube face or 3D.
  log.error("glGetCompressedTexImage of an absent 2D level",
            (glGetCompressedTexImage(GL_TEXTURE_2D, 2, out.data()), glGetError()))
      .spec({GL_INVALID_OPERATION});
  MGL_CALL(log, glGetCompressedTexImage(GL_TEXTURE_2D, -1, out.data()));
  MGL_CALL(log, glGetCompressedTexImage(GL_TEXTURE_2D, 20, out.data()));
  MGL_CALL(log, glGetCompressedTexImage(GL_PROXY_TEXTURE_2D, 0, out.data()));
  MGL_CALL(log, glGetCompressedTexImage(GL_TEXTURE_CUBE_MAP, 0, out.data()));
  log.error("glGetCompressedTexImage of an absent cube face",
            (glGetCompressedTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, out.data()), glGetError()))
      .spec({GL_INVALID_OPERATION});
  MGL_CALL(log, glGetCompressedTexImage(0, 0, out.data()));
  for (const GLenum f : {GLenum(GL_COMPRESSED_ALPHA), GLenum(GL_COMPRESSED_INTENSITY)}) {
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    log_level(log, "2D " + hex(f), GL_TEXTURE_2D, 0);
    log.error("glGetCompressedTexImage of " + hex(f), (glGetCompressedTexImage(GL_TEXTURE_2D, 0, out.data()), glGetError()));
    log.error("glCompressedTexSubImage2D of " + hex(f),
              (glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, f, 16, p), glGetError()));
  }
  log.bytes("glGetCompressedTexImage wrote nothing", out.data(), 64);
  // Inside glBegin/glEnd.
  glBegin(GL_POINTS);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, rgba, 4, 4, 0, 16, p);
  glEnd();
  err(log, "glCompressedTexImage2D inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 16, p);
  glEnd();
  err(log, "glCompressedTexSubImage2D inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glGetCompressedTexImage(GL_TEXTURE_2D, 0, out.data());
  glEnd();
  err(log, "glGetCompressedTexImage inside glBegin/glEnd");
  glDeleteTextures(3, tex);
  texture_compressed_s3tc_errors(log, p);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
