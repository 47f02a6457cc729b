// Differential sequences of the FXT1 and ETC2/EAC formats (texture/fxt1.hpp,
// texture/etc2.hpp): Mesa's FXT1 compressor byte for byte (uploads of uncompressed data,
// sub-images, GL_GENERATE_MIPMAP), llvmpipe's decode of given FXT1 blocks, Mesa's ETC2
// decode on upload (glGetTexImage of given blocks in several formats), the level
// queries and the errors of the commands that would compress ETC2 online. Compiled
// twice like tests/api's sequences.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "texture_sequences.hpp"
#include "compressed_sequences.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

constexpr GLenum kFxt1Rgb = GL_COMPRESSED_RGB_FXT1_3DFX, kFxt1Rgba = GL_COMPRESSED_RGBA_FXT1_3DFX;

struct Etc2 {
  GLenum format;
  std::size_t block;
  GLenum read_format, read_type;  // the read-back in the decoded format's own channels
  std::size_t read_bytes;         // per texel
};
const Etc2 kEtc2[] = {{0x9274, 8, GL_RGBA, GL_UNSIGNED_BYTE, 4},  {0x9278, 16, GL_RGBA, GL_UNSIGNED_BYTE, 4},
                      {0x9270, 8, GL_RED, GL_UNSIGNED_SHORT, 2},  {0x9272, 16, GL_RGBA, GL_UNSIGNED_SHORT, 8},
                      {0x9271, 8, GL_RED, GL_SHORT, 2},           {0x9273, 16, GL_RGBA, GL_SHORT, 8},
                      {0x9276, 8, GL_RGBA, GL_UNSIGNED_BYTE, 4}};

// Contents the FXT1 compressor takes different paths for: noise, gradients, two
// colours, opaque with transparent black, translucent, alpha about its threshold (253).
std::vector<std::uint8_t> image(int kind, int w, int h, std::uint32_t seed) {
  Random r{seed};
  std::vector<std::uint8_t> v(std::size_t(w) * std::size_t(h) * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &v[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
      for (int c = 0; c < 4; ++c) p[c] = r.next();
      switch (kind) {
        case 0: break;
        case 1:
          p[0] = std::uint8_t(x * 255 / (w > 1 ? w - 1 : 1)), p[1] = std::uint8_t(y * 255 / (h > 1 ? h - 1 : 1));
          p[2] = std::uint8_t((x + y) * 7), p[3] = 255;
          break;
        case 2: p[0] = p[3] & 1 ? 200 : 10, p[1] = 90, p[2] = p[3] & 1 ? 30 : 250, p[3] = 255; break;
        case 3: if (p[3] % 4 == 0) p[0] = p[1] = p[2] = p[3] = 0; else p[3] = 255; break;
        case 4: p[3] = std::uint8_t(x * 30 + y); break;
        default: p[3] = std::uint8_t(252 + p[3] % 4); break;
      }
    }
  return v;
}

void log_fxt1(Log& log, const std::string& label, GLint level, int w, int h) {
  const std::size_t n = std::size_t((w + 7) / 8) * std::size_t((h + 3) / 4) * 16;
  std::vector<std::uint8_t> blocks(n + 16, 0xA5);
  glGetCompressedTexImage(GL_TEXTURE_2D, level, blocks.data());
  err(log, label + " glGetCompressedTexImage error");
  log.bytes(label + " blocks", blocks.data(), blocks.size());
  std::vector<std::uint8_t> texels(std::size_t(w) * std::size_t(h) * 4 + 16, 0xA5);
  glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  err(log, label + " glGetTexImage error");
  log.bytes(label + " texels", texels.data(), texels.size());
}

}  // namespace

// Mesa's FXT1 compressor: every content at whole and partial blocks (which it fills by
// repeating the image), from RGBA, RGB and LUMINANCE_ALPHA data; sub-images of both
// kinds; GL_GENERATE_MIPMAP's levels; given random blocks decoded.
void texture_fxt1(Env& env) {
  Log& log = env.log;
  GLuint tex;
  bind_new_textures(1, &tex);
  const int sizes[][2] = {{1, 1}, {2, 4}, {8, 4}, {4, 8}, {16, 16}, {64, 32}};
  std::uint32_t seed = 11;
  for (const GLenum f : {kFxt1Rgb, kFxt1Rgba}) {
    for (const auto& s : sizes)
      for (int kind = 0; kind < 6; ++kind) {
        const std::string label = hex(f) + " " + std::to_string(s[0]) + "x" + std::to_string(s[1]) + " content " +
                                  std::to_string(kind);
        const auto px = image(kind, s[0], s[1], seed++);
        glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), s[0], s[1], 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        err(log, label + " glTexImage2D");
        if (kind == 0) log_compressed_level(log, label, GL_TEXTURE_2D, 0);
        log_fxt1(log, label, 0, s[0], s[1]);
      }
    const auto px = image(0, 16, 8, 99);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), 16, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, px.data());
    log_fxt1(log, hex(f) + " from RGB", 0, 16, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), 16, 8, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, px.data());
    log_fxt1(log, hex(f) + " from LUMINANCE_ALPHA", 0, 16, 8);
    // Sub-images: texels at block offsets (and a misaligned one), blocks.
    const auto sub = image(4, 8, 4, 5);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 8, 4, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
    err(log, hex(f) + " glTexSubImage2D");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
    err(log, hex(f) + " misaligned glTexSubImage2D");
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 4, 8, 4, f, 16, sub.data());
    err(log, hex(f) + " glCompressedTexSubImage2D");
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 4, 4, f, 16, sub.data());
    err(log, hex(f) + " misaligned glCompressedTexSubImage2D");
    log_fxt1(log, hex(f) + " after sub-images", 0, 16, 8);
    // Given blocks: every mode, both halves.
    Random r{f};
    std::vector<std::uint8_t> blocks(8 * 8 * 16);
    for (auto& b : blocks) b = r.next();
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, f, 64, 32, 0, GLsizei(blocks.size()), blocks.data());
    err(log, hex(f) + " glCompressedTexImage2D");
    log_compressed_level(log, hex(f) + " given blocks", GL_TEXTURE_2D, 0);
    log_fxt1(log, hex(f) + " given blocks", 0, 64, 32);
    std::vector<float> floats(64 * 32 * 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, floats.data());
    log.floats(hex(f) + " as floats", floats.data(), int(floats.size()));
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, f, 4, 2, 0, 16, blocks.data());
    err(log, hex(f) + " 4x2 glCompressedTexImage2D");
    log_fxt1(log, hex(f) + " 4x2", 0, 4, 2);
    // GL_GENERATE_MIPMAP: Mesa decodes, filters and compresses each level.
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    const auto mip = image(kFxt1Rgba == f ? 4 : 1, 32, 16, 3);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, mip.data());
    err(log, hex(f) + " mipmapped glTexImage2D");
    for (int l = 0, w = 32, h = 16; l <= 5; ++l, w = w > 1 ? w / 2 : 1, h = h > 1 ? h / 2 : 1)
      log_fxt1(log, hex(f) + " generated level " + std::to_string(l), l, w, h);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
  }
  glDeleteTextures(1, &tex);
}

// Mesa's ETC2/EAC decode on upload: random blocks of each format (every colour mode,
// the punch-through transparency, EAC's zero multiplier), whole and partial (2x8), read back
// in the decoded format's channels and as RGBA bytes; compressed sub-images; the level
// queries; and GL_INVALID_OPERATION for every command that would compress them online.
void texture_etc2(Env& env) {
  Log& log = env.log;
  GLuint tex[2];
  bind_new_textures(2, tex);
  Random r{4242};
  for (const Etc2& e : kEtc2) {
    const std::string k = hex(e.format);
    for (const int size : {16, 2}) {
      const int w = size, h = size == 16 ? 16 : 8;
      const std::size_t n = std::size_t((w + 3) / 4) * std::size_t((h + 3) / 4) * e.block;
      std::vector<std::uint8_t> blocks(n);
      for (auto& b : blocks) b = r.next();
      for (std::size_t b = 0; b < n / e.block; ++b) {
        std::uint8_t* c = &blocks[b * e.block + (e.block == 16 && e.read_type == GL_UNSIGNED_BYTE ? 8 : 0)];
        if (e.read_type == GL_UNSIGNED_BYTE) {
          // T, H, planar and differential modes by an overflowing R, G or B.
          if (b % 4 == 1) c[0] = 0xFB;
          if (b % 4 == 2) c[0] = 0x40, c[1] = 0x04;
          if (b % 4 == 3) c[0] = 0x40, c[1] = 0x40, c[2] = 0xFA;
        }
        if (e.read_type != GL_UNSIGNED_BYTE && b % 3 == 0) blocks[b * e.block + 1] &= 0x0F;
      }
      const std::string label = k + " " + std::to_string(w) + "x" + std::to_string(h);
      glCompressedTexImage2D(GL_TEXTURE_2D, 0, e.format, w, h, 0, GLsizei(n), blocks.data());
      err(log, label + " glCompressedTexImage2D");
      log_compressed_level(log, label, GL_TEXTURE_2D, 0);
      std::vector<std::uint8_t> back(n + 8, 0xA5);
      glGetCompressedTexImage(GL_TEXTURE_2D, 0, back.data());
      log.bytes(label + " blocks", back.data(), back.size());
      std::vector<std::uint8_t> texels(std::size_t(w) * std::size_t(h) * e.read_bytes + 8, 0xA5);
      glGetTexImage(GL_TEXTURE_2D, 0, e.read_format, e.read_type, texels.data());
      err(log, label + " glGetTexImage error");
      log.bytes(label + " texels", texels.data(), texels.size());
      std::vector<std::uint8_t> rgba(std::size_t(w) * std::size_t(h) * 4 + 8, 0xA5);
      glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
      err(log, label + " glGetTexImage RGBA error");
      log.bytes(label + " as RGBA bytes", rgba.data(), rgba.size());
    }
    // A compressed sub-image into the 2x8 image, then the commands that would compress.
    std::vector<std::uint8_t> sub(e.block, 0x5C);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 4, 2, 4, e.format, GLsizei(e.block), sub.data());
    err(log, k + " glCompressedTexSubImage2D");
    std::vector<std::uint8_t> texels(2 * 8 * e.read_bytes, 0xA5);
    glGetTexImage(GL_TEXTURE_2D, 0, e.read_format, e.read_type, texels.data());
    log.bytes(k + " after the sub-image", texels.data(), texels.size());
    const std::vector<std::uint8_t> px(16 * 16 * 4, 0x33);
    MGL_CALL(log, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 4, GL_RGBA, GL_UNSIGNED_BYTE, px.data()));
    MGL_CALL(log, glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 4));
    MGL_CALL(log, glTexImage2D(GL_TEXTURE_2D, 0, GLint(e.format), 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data()));
    MGL_CALL(log, glCopyTexImage2D(GL_TEXTURE_2D, 0, e.format, 0, 0, 4, 4, 0));
    MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, e.format, 4, 4, 1, GLsizei(e.block), px.data()));
    MGL_CALL(log, glCompressedTexImage2D(GL_TEXTURE_2D, 0, e.format, 4, 4, 0, GLsizei(e.block) + 1, px.data()));
    MGL_CALL(log, glCompressedTexImage3D(GL_TEXTURE_3D, 0, e.format, 4, 4, 1, 0, GLsizei(e.block), px.data()));
    log_compressed_level(log, k + " after the errors", GL_TEXTURE_2D, 0);
    // A cube face.
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
    glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, e.format, 4, 4, 0, GLsizei(e.block), sub.data());
    err(log, k + " cube face");
    log_compressed_level(log, k + " cube face", GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0);
  }
  glDeleteTextures(2, tex);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
