// The lifetime rule of texture images (src/texture/image.hpp), at the storage level:
// a reference taken to an image, as a draw's snapshot takes it, keeps seeing the image
// it was given whatever glTexImage, glTexSubImage or glDeleteTextures do afterwards; an
// image nobody else holds is written in place. And bad input that Mesa itself cannot
// take (it crashes on a 2^30 x 2^30 image) gets its error here. miniGL only.
#include <catch2/catch.hpp>

#include <GL/gl.h>
#include <GL/osmesa.h>

#include "state/context.hpp"
#include "texture/image.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace {

struct Current {
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(16 * 16 * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  Current() { OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 16, 16); }
  ~Current() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

std::shared_ptr<const mgl::TextureImage> image_2d(int level = 0) {
  return mgl::current_context()->texture.bound(mgl::TextureTarget::t2D).images[0][std::size_t(level)];
}

std::vector<std::uint8_t> texels(const mgl::TextureImage& img) { return img.texels; }

}  // namespace

TEST_CASE("a held texture image never changes", "[texture][storage]") {
  Current c;
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const std::uint8_t a[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, a);
  REQUIRE(image_2d());

  // Nothing else holds it: glTexSubImage writes in place.
  const mgl::TextureImage* before = image_2d().get();
  const std::uint8_t b[4] = {99, 98, 97, 96};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b);
  CHECK(image_2d().get() == before);
  CHECK(image_2d()->texels[12] == 99);

  // A snapshot holds it: glTexSubImage stores a new version, the held one is unchanged.
  std::shared_ptr<const mgl::TextureImage> held = image_2d();
  const auto held_texels = texels(*held);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b);
  CHECK(image_2d().get() != held.get());
  CHECK(texels(*held) == held_texels);
  CHECK(image_2d()->texels[0] == 99);
  CHECK(image_2d()->texels[12] == 99);  // the new version carries the earlier writes

  // glTexImage replaces it; glDeleteTextures drops the object: the held image lives on.
  std::shared_ptr<const mgl::TextureImage> held2 = image_2d();
  const auto held2_texels = texels(*held2);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 1, 1, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, b);
  CHECK(image_2d()->width == 1);
  CHECK(held2->width == 2);
  glDeleteTextures(1, &tex);
  CHECK(texels(*held2) == held2_texels);
  CHECK(held2.use_count() == 1);
  CHECK(texels(*held) == held_texels);
  CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("bad texture input gets an error, never a crash", "[texture][robustness]") {
  Current c;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0x40000000, 0x40000000, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  CHECK(glGetError() == GL_INVALID_VALUE);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2048, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  CHECK(glGetError() == GL_OUT_OF_MEMORY);  // 32 GiB: beyond llvmpipe's 2 GiB per texture
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, -2147483647 - 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  CHECK(glGetError() == GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  CHECK(glGetError() == GL_NO_ERROR);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2147483647, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  CHECK(glGetError() == GL_INVALID_VALUE);  // no overflow of offset + width
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  CHECK(glGetError() == GL_NO_ERROR);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, nan);
  CHECK(glGetError() == GL_INVALID_ENUM);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, inf);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, nan);
  const float border[4] = {nan, inf, -inf, 0.5f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, nan);
  CHECK(glGetError() == GL_INVALID_VALUE);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, nan);
  CHECK(glGetError() == GL_INVALID_ENUM);
  glTexGenf(GL_S, GL_TEXTURE_GEN_MODE, inf);
  CHECK(glGetError() == GL_INVALID_ENUM);
  GLfloat f[4];
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f);
  CHECK(f[3] == 0.5f);
  GLint i[4];
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, i);
  CHECK(i[0] == 2147483647);
  // Copies from far outside the window read nothing.
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2147483647, -2147483647 - 1, 4, 4, 1);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2147483647, 2147483647, 2, 2);
  CHECK(glGetError() == GL_NO_ERROR);
  // Null output pointers and null inputs are ignored.
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, nullptr);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, nullptr);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, nullptr);
  glGenTextures(3, nullptr);
  glDeleteTextures(3, nullptr);
  glPrioritizeTextures(2, nullptr, nullptr);
  CHECK(glGetError() == GL_NO_ERROR);
}
