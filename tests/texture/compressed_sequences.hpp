// What the compressed-texture sequences (diff_texture_compressed.cpp,
// diff_texture_fxt1_etc2.cpp) share. Include after <GL/gl.h> and texture_sequences.hpp.
#pragma once

#include <cstdint>
#include <string>

namespace mgl::apitest::MGL_SCENE_SIDE {

// The sequences' byte generator: both sides must draw the same bytes.
struct Random {
  std::uint32_t s;
  std::uint8_t next() {
    s = s * 1664525u + 1013904223u;
    return std::uint8_t(s >> 24);
  }
};

// `n` new texture objects, the first bound to GL_TEXTURE_2D, and byte-aligned pixel
// rows both ways, so that images of any width go in and come back tightly packed.
inline void bind_new_textures(GLsizei n, GLuint* tex) {
  glGenTextures(n, tex);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

// The level's queries: size, format, compressed size, component sizes.
inline void log_compressed_level(Log& log, const std::string& label, GLenum target, GLint level) {
  const GLenum pnames[] = {GL_TEXTURE_WIDTH,      GL_TEXTURE_HEIGHT,          GL_TEXTURE_INTERNAL_FORMAT,
                           GL_TEXTURE_COMPRESSED, GL_TEXTURE_RED_SIZE,        GL_TEXTURE_GREEN_SIZE,
                           GL_TEXTURE_BLUE_SIZE,  GL_TEXTURE_ALPHA_SIZE,      GL_TEXTURE_LUMINANCE_SIZE,
                           GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_COMPRESSED_IMAGE_SIZE};
  int v[11];
  for (int k = 0; k < 11; ++k) {
    v[k] = kIntSentinel;
    glGetTexLevelParameteriv(target, level, pnames[k], &v[k]);
  }
  log.integers(label + " level parameters", v, 11);
  err(log, label + " level parameters error");
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
