#include <GL/gl.h>
#include <GL/osmesa.h>

#include "codec_probe.hpp"

#include <vector>

namespace mgl::codec_probe::MGL_SCENE_SIDE {

void run(std::vector<Job>& jobs) {
  std::vector<GLubyte> buffer(4 * 4 * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) return;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  for (Job& j : jobs) {
    while (glGetError() != GL_NO_ERROR) {
    }
    if (j.compressed)
      glCompressedTexImage2D(GL_TEXTURE_2D, 0, GLenum(j.internal_format), j.width, j.height, 0, GLsizei(j.data.size()),
                             j.data.data());
    else
      glTexImage2D(GL_TEXTURE_2D, 0, GLint(j.internal_format), j.width, j.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   j.data.data());
    j.error = glGetError();
    GLint is_compressed = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &is_compressed);
    j.compressed_size = 0;
    j.compressed_bytes.clear();
    if (is_compressed) {
      glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &j.compressed_size);
      if (j.compressed_size > 0) {
        j.compressed_bytes.assign(std::size_t(j.compressed_size), 0xA5);
        glGetCompressedTexImage(GL_TEXTURE_2D, 0, j.compressed_bytes.data());
      }
    }
    j.texels.clear();
    if (j.read_bytes) {
      j.texels.assign(j.read_bytes, 0xA5);
      glGetTexImage(GL_TEXTURE_2D, 0, GLenum(j.read_format), GLenum(j.read_type), j.texels.data());
    }
    while (glGetError() != GL_NO_ERROR) {
    }
  }
  glDeleteTextures(1, &tex);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

}  // namespace mgl::codec_probe::MGL_SCENE_SIDE
