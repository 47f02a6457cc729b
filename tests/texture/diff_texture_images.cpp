// Differential sequences of texture images (GL 1.5 § 3.8.1-3.8.3, § 6.1.4): every
// internal format uploaded from every format and type and read back, byte for byte
// equal with Mesa; level parameters; the unpack and pack rules; borders, proxies and
// errors. Compiled twice like tests/api's sequences.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "texture_sequences.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

struct Named {
  const char* name;
  GLenum value;
};
#define MGL_N(x) Named{#x, x}

const Named kInternalFormats[] = {
    Named{"1", 1}, Named{"2", 2}, Named{"3", 3}, Named{"4", 4},
    MGL_N(GL_ALPHA), MGL_N(GL_ALPHA4), MGL_N(GL_ALPHA8), MGL_N(GL_ALPHA12), MGL_N(GL_ALPHA16),
    MGL_N(GL_LUMINANCE), MGL_N(GL_LUMINANCE4), MGL_N(GL_LUMINANCE8), MGL_N(GL_LUMINANCE12), MGL_N(GL_LUMINANCE16),
    MGL_N(GL_LUMINANCE_ALPHA), MGL_N(GL_LUMINANCE4_ALPHA4), MGL_N(GL_LUMINANCE6_ALPHA2), MGL_N(GL_LUMINANCE8_ALPHA8),
    MGL_N(GL_LUMINANCE12_ALPHA4), MGL_N(GL_LUMINANCE12_ALPHA12), MGL_N(GL_LUMINANCE16_ALPHA16),
    MGL_N(GL_INTENSITY), MGL_N(GL_INTENSITY4), MGL_N(GL_INTENSITY8), MGL_N(GL_INTENSITY12), MGL_N(GL_INTENSITY16),
    MGL_N(GL_RGB), MGL_N(GL_R3_G3_B2), MGL_N(GL_RGB4), MGL_N(GL_RGB5), MGL_N(GL_RGB8), MGL_N(GL_RGB10),
    MGL_N(GL_RGB12), MGL_N(GL_RGB16),
    MGL_N(GL_RGBA), MGL_N(GL_RGBA2), MGL_N(GL_RGBA4), MGL_N(GL_RGB5_A1), MGL_N(GL_RGBA8), MGL_N(GL_RGB10_A2),
    MGL_N(GL_RGBA12), MGL_N(GL_RGBA16),
    // Generic compressed formats that llvmpipe stores uncompressed, as miniGL stores them all.
    MGL_N(GL_COMPRESSED_ALPHA), MGL_N(GL_COMPRESSED_INTENSITY)};
const Named kDepthFormats[] = {MGL_N(GL_DEPTH_COMPONENT), MGL_N(GL_DEPTH_COMPONENT16), MGL_N(GL_DEPTH_COMPONENT24),
                               MGL_N(GL_DEPTH_COMPONENT32)};

struct FormatType {
  GLenum format, type;
};
std::vector<FormatType> color_pairs() {
  std::vector<FormatType> v;
  const GLenum formats[] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                            GL_RGB, GL_BGR, GL_RGBA, GL_BGRA};
  const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
  for (GLenum f : formats)
    for (GLenum t : types) v.push_back({f, t});
  const GLenum rgb_packed[] = {GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5,
                               GL_UNSIGNED_SHORT_5_6_5_REV};
  for (GLenum t : rgb_packed) v.push_back({GL_RGB, t});
  const GLenum rgba_packed[] = {GL_UNSIGNED_SHORT_4_4_4_4,     GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1,
                                GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8,       GL_UNSIGNED_INT_8_8_8_8_REV,
                                GL_UNSIGNED_INT_10_10_10_2,    GL_UNSIGNED_INT_2_10_10_10_REV};
  for (GLenum t : rgba_packed) {
    v.push_back({GL_RGBA, t});
    v.push_back({GL_BGRA, t});
  }
  return v;
}
std::vector<FormatType> depth_pairs() {
  std::vector<FormatType> v;
  const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
  for (GLenum t : types) v.push_back({GL_DEPTH_COMPONENT, t});
  return v;
}

std::string pair_name(const FormatType& p) { return hex(p.format) + "/" + hex(p.type); }

// Source data for any pair: bytes spread over every value, floats over [-0.1, 1.1]
// with exact 0, 1 and halves among them.
struct Source {
  std::vector<std::uint8_t> bytes;
  std::vector<float> floats;
  Source() : bytes(8192), floats(2048) {
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = std::uint8_t((i * 37 + 11 + (i >> 8) * 101) & 0xFF);
    for (std::size_t i = 0; i < floats.size(); ++i) floats[i] = float(int((i * 37 + 11) % 301) - 25) / 250.0f;
    floats[0] = 0.0f;
    floats[1] = 1.0f;
    floats[2] = 0.5f;
  }
  const void* data(GLenum type) const {
    return type == GL_FLOAT ? static_cast<const void*>(floats.data()) : static_cast<const void*>(bytes.data());
  }
};

constexpr int kW = 4, kH = 2;

void log_level(Log& log, const std::string& label, GLenum target, GLint level) {
  const GLenum pnames[] = {GL_TEXTURE_WIDTH,        GL_TEXTURE_HEIGHT,         GL_TEXTURE_DEPTH,
                           GL_TEXTURE_BORDER,       GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE,
                           GL_TEXTURE_GREEN_SIZE,   GL_TEXTURE_BLUE_SIZE,      GL_TEXTURE_ALPHA_SIZE,
                           GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_DEPTH_SIZE,
                           GL_TEXTURE_COMPRESSED};
  int v[13];
  for (int k = 0; k < 13; ++k) {
    v[k] = kIntSentinel;
    glGetTexLevelParameteriv(target, level, pnames[k], &v[k]);
  }
  err(log, label + " level parameters error");
  log.integers(label + " level parameters", v, 13);
  GLfloat f = kFloatSentinel;
  glGetTexLevelParameterfv(target, level, GL_TEXTURE_WIDTH, &f);
  log.floats(label + " width fv", &f, 1);
}

// glGetTexImage of `target` level 0 (w x h x d) in `p`, logged with the bytes around it.
void log_image(Log& log, const std::string& label, GLenum target, int w, int h, int d, const FormatType& p) {
  std::vector<std::uint8_t> out(std::size_t(w) * h * d * 16 + 64, 0xA5);
  glGetTexImage(target, 0, p.format, p.type, out.data());
  err(log, label + " glGetTexImage error");
  log.bytes(label + " glGetTexImage", out.data(), out.size());
}

}  // namespace

void texture_image_formats(Env& env) {
  Log& log = env.log;
  const Source src;
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const auto pairs = color_pairs();
  // Every internal format from every source pair: the stored values by float and byte
  // read-back, and the level parameters.
  for (const Named& f : kInternalFormats)
    for (const FormatType& p : pairs) {
      const std::string label = std::string(f.name) + " from " + pair_name(p);
      glTexImage2D(GL_TEXTURE_2D, 0, GLint(f.value), kW, kH, 0, p.format, p.type, src.data(p.type));
      err(log, label);
      log_level(log, label, GL_TEXTURE_2D, 0);
      log_image(log, label + " as RGBA/FLOAT", GL_TEXTURE_2D, kW, kH, 1, {GL_RGBA, GL_FLOAT});
      log_image(log, label + " as RGBA/UNSIGNED_BYTE", GL_TEXTURE_2D, kW, kH, 1, {GL_RGBA, GL_UNSIGNED_BYTE});
    }
  // Every internal format read back in every pair, from full-precision data.
  for (const Named& f : kInternalFormats) {
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f.value), kW, kH, 0, GL_RGBA, GL_UNSIGNED_SHORT, src.bytes.data());
    for (const FormatType& p : pairs)
      log_image(log, std::string(f.name) + " as " + pair_name(p), GL_TEXTURE_2D, kW, kH, 1, p);
  }
  glDeleteTextures(1, &tex);
}

void texture_image_depth_formats(Env& env) {
  Log& log = env.log;
  const Source src;
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (const Named& f : kDepthFormats)
    for (const FormatType& p : depth_pairs()) {
      const std::string label = std::string(f.name) + " from " + pair_name(p);
      glTexImage2D(GL_TEXTURE_2D, 0, GLint(f.value), kW, kH, 0, p.format, p.type, src.data(p.type));
      err(log, label);
      log_level(log, label, GL_TEXTURE_2D, 0);
      for (const FormatType& q : depth_pairs()) log_image(log, label + " as " + pair_name(q), GL_TEXTURE_2D, kW, kH, 1, q);
      log_image(log, label + " as RGBA", GL_TEXTURE_2D, kW, kH, 1, {GL_RGBA, GL_UNSIGNED_BYTE});
    }
  // Colour data for a depth texture and depth data for a colour one.
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, kW, kH, 0, GL_RGBA, GL_UNSIGNED_BYTE, src.bytes.data()));
  MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kW, kH, 0, GL_DEPTH_COMPONENT, GL_FLOAT, src.floats.data()));
  glDeleteTextures(1, &tex);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
