// Differential sequences of compressed textures (GL 1.5 § 3.8.3 with the formats Mesa's
// llvmpipe offers, texture/compressed.hpp): Mesa's compressor byte for byte (uploads of
// uncompressed data into S3TC and the generic formats, glGetCompressedTexImage), its
// decoder (glGetTexImage of given blocks), sub-images, GL_GENERATE_MIPMAP of a
// compressed image, display lists and the level queries. Compiled twice like tests/api's
// sequences.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "texture_sequences.hpp"
#include "compressed_sequences.hpp"

// miniGL's generated headers declare S3TC but not EXT_texture_compression_latc.
#ifndef GL_COMPRESSED_LUMINANCE_LATC1_EXT
#define GL_COMPRESSED_LUMINANCE_LATC1_EXT 0x8C70
#define GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT 0x8C72
#endif

#include <cstdint>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

// RGBA8 images of `w` x `h` that exercise the compressor's branches.
enum class Content { random, solid, two_colors, gradient, alpha_0_255, alpha_ramp, near_colors, noisy_gray };

std::vector<std::uint8_t> image(Content c, int w, int h, std::uint32_t seed) {
  Random r{seed};
  std::vector<std::uint8_t> v(std::size_t(w) * std::size_t(h) * 4);
  const std::uint8_t a[4] = {r.next(), r.next(), r.next(), r.next()};
  const std::uint8_t b[4] = {r.next(), r.next(), r.next(), r.next()};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &v[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
      switch (c) {
        case Content::random:
          for (int k = 0; k < 4; ++k) p[k] = r.next();
          break;
        case Content::solid:
          for (int k = 0; k < 4; ++k) p[k] = a[k];
          break;
        case Content::two_colors:
          for (int k = 0; k < 4; ++k) p[k] = (r.next() & 1) ? a[k] : b[k];
          break;
        case Content::gradient:
          p[0] = std::uint8_t(x * 255 / (w > 1 ? w - 1 : 1));
          p[1] = std::uint8_t(y * 255 / (h > 1 ? h - 1 : 1));
          p[2] = std::uint8_t((x + y) * 7);
          p[3] = std::uint8_t(255 - x * 3);
          break;
        case Content::alpha_0_255:
          for (int k = 0; k < 3; ++k) p[k] = r.next();
          p[3] = (r.next() & 1) ? 255 : 0;
          break;
        case Content::alpha_ramp:
          for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(a[k] + (r.next() & 7));
          p[3] = std::uint8_t((x * 16 + y * 4 + (r.next() & 3)) & 0xFF);
          break;
        case Content::near_colors:
          for (int k = 0; k < 4; ++k) p[k] = std::uint8_t(a[k] + (r.next() % 5));
          break;
        case Content::noisy_gray: {
          const std::uint8_t g = std::uint8_t(128 + (r.next() % 33) - 16);
          p[0] = p[1] = p[2] = g;
          p[3] = std::uint8_t(r.next() | 0x80);
          break;
        }
      }
    }
  return v;
}

constexpr GLenum kDxt1Rgb = GL_COMPRESSED_RGB_S3TC_DXT1_EXT, kDxt1Rgba = GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
                 kDxt3 = GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, kDxt5 = GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
                 kLatc1 = GL_COMPRESSED_LUMINANCE_LATC1_EXT, kLatc2 = GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT;

std::size_t block_bytes(GLenum f);

// Which formats' blocks carry 3-bit code channels (DXT5's alpha, LATC's luminance and
// alpha), and which texel channels those decode to.
bool code_channels(GLenum f, bool& rgb, bool& alpha) {
  rgb = f == kLatc1 || f == kLatc2 || f == GL_COMPRESSED_LUMINANCE || f == GL_COMPRESSED_LUMINANCE_ALPHA;
  alpha = f == kDxt5 || f == GL_COMPRESSED_RGBA || f == kLatc2 || f == GL_COMPRESSED_LUMINANCE_ALPHA;
  return rgb || alpha;
}

// The level's blocks and its decoded texels. `compressed_here`: the blocks come from the
// implementation's compressor, whose output Mesa leaves undefined in a block that
// reaches past the image (expected-differences.txt, s3tc-partial-blocks): its array of
// source texels and its code arrays are uninitialized there, DXT3 stores those texels'
// alpha nibbles, and DXT5 and LATC OR the stale codes unmasked into the packed 3-bit
// codes, so any code of such a block may be garbage. Those bytes, and the texel
// channels decoded from such codes, are zeroed on both sides before they are compared;
// everything else is compared, the colour halves and endpoints included.
void log_blocks_and_texels(Log& log, const std::string& label, GLenum target, GLint level, int w, int h,
                           GLenum format, bool compressed_here = true) {
  const std::size_t bb = block_bytes(format);
  const int across = (w + 3) / 4, down = (h + 3) / 4;
  const std::size_t n = std::size_t(across) * std::size_t(down) * bb;
  std::vector<std::uint8_t> blocks(n + 16, 0xA5);
  glGetCompressedTexImage(target, level, blocks.data());
  err(log, label + " glGetCompressedTexImage error");
  std::vector<std::uint8_t> texels(std::size_t(w) * std::size_t(h) * 4 + 16, 0xA5);
  glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  err(log, label + " glGetTexImage error");
  bool rgb = false, alpha = false;
  const bool partial = compressed_here && (w % 4 != 0 || h % 4 != 0);
  if (partial && (format == kDxt3 || code_channels(format, rgb, alpha)))
    for (int by = 0; by < down; ++by)
      for (int bx = 0; bx < across; ++bx) {
        if (bx * 4 + 4 <= w && by * 4 + 4 <= h) continue;
        std::uint8_t* b = &blocks[(std::size_t(by) * std::size_t(across) + std::size_t(bx)) * bb];
        if (format == kDxt3) {
          for (int t = 0; t < 16; ++t)
            if (bx * 4 + t % 4 >= w || by * 4 + t / 4 >= h) b[t / 2] &= std::uint8_t(t % 2 ? 0x0F : 0xF0);
          continue;
        }
        for (std::size_t half = 0; half < bb; half += 8) {
          const bool codes = format == kDxt5 || format == GL_COMPRESSED_RGBA ? half == 0 : true;
          if (codes)
            for (int k = 2; k < 8; ++k) b[half + std::size_t(k)] = 0;
        }
        for (int j = 0; j < 4 && by * 4 + j < h; ++j)
          for (int i = 0; i < 4 && bx * 4 + i < w; ++i) {
            std::uint8_t* t = &texels[(std::size_t(by * 4 + j) * std::size_t(w) + std::size_t(bx * 4 + i)) * 4];
            if (rgb) t[0] = t[1] = t[2] = 0;
            if (alpha) t[3] = 0;
          }
      }
  log.bytes(label + " blocks", blocks.data(), blocks.size());
  log.bytes(label + " texels", texels.data(), texels.size());
}

std::size_t block_bytes(GLenum f) {
  return f == kDxt1Rgb || f == kDxt1Rgba || f == GL_COMPRESSED_RGB || f == kLatc1 || f == GL_COMPRESSED_LUMINANCE ? 8 : 16;
}

}  // namespace

// Mesa's compressor: uncompressed RGBA data into each S3TC format and the generic RGB
// and RGBA (DXT1 and DXT5 in Mesa), every content at sizes with partial blocks (1x1,
// 2x2, 2x8, 8x1) and whole ones, read back compressed and decoded.
void texture_compressed_uploads(Env& env) {
  Log& log = env.log;
  GLuint tex;
  bind_new_textures(1, &tex);
  const GLenum formats[] = {kDxt1Rgb,          kDxt1Rgba,          kDxt3,  kDxt5, GL_COMPRESSED_RGB,
                            GL_COMPRESSED_RGBA, kLatc1, kLatc2, GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA};
  const int sizes[][2] = {{1, 1}, {2, 2}, {4, 4}, {2, 8}, {8, 1}, {16, 16}, {64, 32}};
  const Content contents[] = {Content::random,      Content::solid,      Content::two_colors,  Content::gradient,
                              Content::alpha_0_255, Content::alpha_ramp, Content::near_colors, Content::noisy_gray};
  std::uint32_t seed = 7;
  for (const GLenum f : formats)
    for (const auto& s : sizes)
      for (const Content c : contents) {
        const std::string label = hex(f) + " " + std::to_string(s[0]) + "x" + std::to_string(s[1]) + " content " +
                                  std::to_string(int(c));
        const auto px = image(c, s[0], s[1], seed++);
        glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), s[0], s[1], 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        err(log, label + " glTexImage2D");
        if (c == Content::random) log_compressed_level(log, label, GL_TEXTURE_2D, 0);
        log_blocks_and_texels(log, label, GL_TEXTURE_2D, 0, s[0], s[1], f);
      }
  // RGB data (alpha 1), luminance data and a type converted first.
  const auto px = image(Content::random, 8, 8, 99);
  for (const GLenum f : formats) {
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, px.data());
    log_blocks_and_texels(log, hex(f) + " from RGB", GL_TEXTURE_2D, 0, 8, 8, f);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), 8, 8, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, px.data());
    log_blocks_and_texels(log, hex(f) + " from LUMINANCE_ALPHA", GL_TEXTURE_2D, 0, 8, 8, f);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, px.data());
    log_blocks_and_texels(log, hex(f) + " from 4444", GL_TEXTURE_2D, 0, 4, 4, f);
  }
  glDeleteTextures(1, &tex);
}

// llvmpipe's decoder: random blocks (every colour and alpha mode many times) given to
// glCompressedTexImage2D, read back decoded in several formats; sub-images of blocks and
// of uncompressed data.
void texture_compressed_blocks(Env& env) {
  Log& log = env.log;
  GLuint tex;
  bind_new_textures(1, &tex);
  Random r{12345};
  for (const GLenum f : {kDxt1Rgb, kDxt1Rgba, kDxt3, kDxt5, kLatc1, kLatc2}) {
    const int w = 64, h = 64;
    const std::size_t n = std::size_t(w / 4) * std::size_t(h / 4) * block_bytes(f);
    std::vector<std::uint8_t> blocks(n);
    for (auto& b : blocks) b = r.next();
    // Equal endpoints and endpoints in both orders, DXT5 alphas in both orders.
    for (std::size_t k = 0; k < n; k += block_bytes(f) * 5) {
      std::uint8_t* last = &blocks[k + block_bytes(f) - 8];
      if (f == kLatc1 || f == kLatc2) last[1] = last[0];
      else last[2] = last[0], last[3] = last[1];
      if (f == kDxt5 || f == kLatc2) blocks[k + 1] = blocks[k];
    }
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, f, w, h, 0, GLsizei(n), blocks.data());
    err(log, hex(f) + " glCompressedTexImage2D");
    log_compressed_level(log, hex(f) + " given blocks", GL_TEXTURE_2D, 0);
    log_blocks_and_texels(log, hex(f) + " given blocks", GL_TEXTURE_2D, 0, w, h, f, false);
    std::vector<float> floats(std::size_t(w) * std::size_t(h) * 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, floats.data());
    log.floats(hex(f) + " as floats", floats.data(), int(floats.size()));
    std::vector<std::uint8_t> lum(std::size_t(w) * std::size_t(h) * 2);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, lum.data());
    log.bytes(hex(f) + " as LUMINANCE_ALPHA", lum.data(), lum.size());
    // Sub-images: blocks at block offsets, then uncompressed texels compressed in place.
    std::vector<std::uint8_t> sub(4 * block_bytes(f));
    for (auto& b : sub) b = r.next();
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 8, 12, 8, 8, f, GLsizei(sub.size()), sub.data());
    err(log, hex(f) + " glCompressedTexSubImage2D");
    const auto px = image(Content::random, 8, 4, 5);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 0, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    err(log, hex(f) + " glTexSubImage2D");
    log_blocks_and_texels(log, hex(f) + " after sub-images", GL_TEXTURE_2D, 0, w, h, f);
    // A 2x2 image, a partial block.
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, f, 2, 2, 0, GLsizei(block_bytes(f)), sub.data());
    err(log, hex(f) + " 2x2 glCompressedTexImage2D");
    log_blocks_and_texels(log, hex(f) + " 2x2", GL_TEXTURE_2D, 0, 2, 2, f, false);
  }
  glDeleteTextures(1, &tex);
}

// GL_GENERATE_MIPMAP of compressed images (Mesa's generate_mipmap_compressed), given
// blocks and uploaded data, every level's blocks and texels; a cube face; a display
// list compiling glCompressedTexImage2D with its bytes.
void texture_compressed_mipmaps_and_lists(Env& env) {
  Log& log = env.log;
  GLuint tex[2];
  bind_new_textures(2, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  for (const GLenum f : {kDxt1Rgb, kDxt1Rgba, kDxt3, kDxt5, GLenum(GL_COMPRESSED_RGB), GLenum(GL_COMPRESSED_RGBA),
                         GLenum(GL_COMPRESSED_LUMINANCE), GLenum(GL_COMPRESSED_LUMINANCE_ALPHA)}) {
    const auto px = image(Content::gradient, 16, 8, 3);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(f), 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    err(log, hex(f) + " mipmapped glTexImage2D");
    for (int l = 0, w = 16, h = 8; l <= 4; ++l, w = w > 1 ? w / 2 : 1, h = h > 1 ? h / 2 : 1)
      log_blocks_and_texels(log, hex(f) + " generated level " + std::to_string(l), GL_TEXTURE_2D, l, w, h, f);
  }
  Random r{77};
  std::vector<std::uint8_t> blocks(8 * 4 * 16);
  for (auto& b : blocks) b = r.next();
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, kDxt5, 32, 16, 0, 8 * 4 * 16, blocks.data());
  err(log, "mipmapped glCompressedTexImage2D");
  for (int l = 0, w = 32, h = 16; l <= 5; ++l, w = w > 1 ? w / 2 : 1, h = h > 1 ? h / 2 : 1)
    log_blocks_and_texels(log, "given DXT5 level " + std::to_string(l), GL_TEXTURE_2D, l, w, h, kDxt5, l > 0);
  // A cube face.
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
  glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, kDxt1Rgb, 8, 8, 0, 32, blocks.data());
  err(log, "cube face glCompressedTexImage2D");
  log_compressed_level(log, "cube face", GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0);
  log_blocks_and_texels(log, "cube face", GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, 8, 8, kDxt1Rgb, false);
  // A list keeps the bytes of its glCompressedTexImage2D.
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
  const GLuint list = glGenLists(1);
  std::vector<std::uint8_t> copy = blocks;
  glNewList(list, GL_COMPILE);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, kDxt3, 8, 8, 0, 64, copy.data());
  glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 4, 4, kDxt3, 16, copy.data() + 64);
  glEndList();
  for (auto& b : copy) b = 0;
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, kDxt1Rgb, 4, 4, 0, 8, copy.data());
  glCallList(list);
  err(log, "glCallList");
  log_blocks_and_texels(log, "from the list", GL_TEXTURE_2D, 0, 8, 8, kDxt3, false);
  glDeleteLists(list, 1);
  // A 3D texture of a generic format: Mesa compresses each slice (DXT1, DXT5).
  GLuint volume;
  glGenTextures(1, &volume);
  glBindTexture(GL_TEXTURE_3D, volume);
  for (const GLenum f : {GLenum(GL_COMPRESSED_RGB), GLenum(GL_COMPRESSED_RGBA)}) {
    const auto px = image(Content::random, 8, 16, 41);
    glTexImage3D(GL_TEXTURE_3D, 0, GLint(f), 8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    err(log, hex(f) + " 3D glTexImage3D");
    log_compressed_level(log, hex(f) + " 3D", GL_TEXTURE_3D, 0);
    log_blocks_and_texels(log, hex(f) + " 3D", GL_TEXTURE_3D, 0, 8, 16, f);
  }
  glDeleteTextures(1, &volume);
  // Proxies.
  glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, kDxt5, 64, 64, 0, 64 * 64, nullptr);
  err(log, "proxy glCompressedTexImage2D");
  log_compressed_level(log, "proxy", GL_PROXY_TEXTURE_2D, 0);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  log_compressed_level(log, "generic proxy", GL_PROXY_TEXTURE_2D, 0);
  glDeleteTextures(2, tex);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
