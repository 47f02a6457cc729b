// Pixel rectangles against Mesa (GL 1.5 § 3.6, § 4.3): glDrawPixels of every format and
// type under the unpack state, zoomed (fractional and negative), through the pixel
// transfer operations and maps and the fragment operations; depth and stencil images;
// glCopyPixels of colour, depth and stencil, overlapping, zoomed and transferred.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace {

// A w x h image of `format` and `type` filled with seeded bytes (every bit pattern of
// every type appears; floats are spread over [-0.25, 1.25]), its elements of `swap`
// bytes reversed when given (so that GL_UNPACK_SWAP_BYTES gives the floats back).
std::vector<std::uint8_t> random_image(Rng& rng, std::size_t bytes, GLenum type, int swap = 0) {
  std::vector<std::uint8_t> v(bytes);
  if (type == GL_FLOAT) {
    for (std::size_t i = 0; i + 4 <= bytes; i += 4) {
      const float f = rng.range(-0.25f, 1.25f);
      std::memcpy(v.data() + i, &f, 4);
    }
  } else {
    for (auto& b : v) b = static_cast<std::uint8_t>(rng.below(256));
  }
  if (swap > 1)
    for (std::size_t i = 0; i + std::size_t(swap) <= bytes; i += std::size_t(swap))
      for (int k = 0; k < swap / 2; ++k) std::swap(v[i + std::size_t(k)], v[i + std::size_t(swap - 1 - k)]);
  return v;
}

int element_bytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    default: return 4;
  }
}

void background(const mgl::harness::SceneParams& p) {
  glClearColor(0.15f, 0.2f, 0.25f, 0.5f);
  glClearDepth(1.0);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  pixel_projection(p.width, p.height);
  glBegin(GL_QUADS);
  glColor4f(0.9f, 0.1f, 0.1f, 1.0f);
  glVertex3f(0, 0, 0.5f);
  glColor4f(0.1f, 0.9f, 0.1f, 0.6f);
  glVertex3f(float(p.width), 0, -0.5f);
  glColor4f(0.1f, 0.1f, 0.9f, 0.3f);
  glVertex3f(float(p.width), float(p.height), 0.2f);
  glColor4f(0.9f, 0.9f, 0.1f, 0.0f);
  glVertex3f(0, float(p.height), -0.2f);
  glEnd();
}

struct FormatType {
  GLenum format, type;
  int bytes_per_pixel;
};

const FormatType kImages[] = {
    {GL_RGBA, GL_UNSIGNED_BYTE, 4},          {GL_RGB, GL_UNSIGNED_BYTE, 3},
    {GL_BGRA, GL_UNSIGNED_BYTE, 4},          {GL_BGR, GL_UNSIGNED_BYTE, 3},
    {GL_RED, GL_UNSIGNED_BYTE, 1},           {GL_GREEN, GL_BYTE, 1},
    {GL_BLUE, GL_UNSIGNED_SHORT, 2},         {GL_ALPHA, GL_SHORT, 2},
    {GL_LUMINANCE, GL_UNSIGNED_BYTE, 1},     {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 2},
    {GL_LUMINANCE, GL_FLOAT, 4},             {GL_RGBA, GL_FLOAT, 16},
    {GL_RGB, GL_FLOAT, 12},                  {GL_RGBA, GL_UNSIGNED_SHORT, 8},
    {GL_BGRA, GL_SHORT, 8},                  {GL_RGBA, GL_BYTE, 4},
    {GL_RGB, GL_UNSIGNED_INT, 12},           {GL_RGBA, GL_INT, 16},
    {GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 1},     {GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, 1},
    {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2},    {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, 2},
    {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 2}, {GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2},
    {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 2}, {GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 2},
    {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 4},   {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 4},
    {GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, 4}, {GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV, 4},
};

}  // namespace

MGL_SCENE(drawpixels_formats, "glDrawPixels of every colour format and type (packed, BGR/BGRA, luminance) under the unpack state") {
  background(p);
  Rng rng(p.seed);
  const int w = 13, h = 9;
  int slot = 0;
  for (const FormatType& f : kImages) {
    // Row length 17 with skips, alignment 1, 2, 4 or 8 and swapped bytes by turns.
    const int align = 1 << (slot % 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, align);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, slot % 3 == 0 ? 17 : 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, slot % 3 == 0 ? 2 : 0);
    // (Mesa 22.3.6 draws swapped GL_UNSIGNED_SHORT_5_6_5_REV black, and loses the last
    // row of a swapped image with skipped rows: not compared.)
    const bool swap = slot % 2 == 1 && f.type != GL_UNSIGNED_SHORT_5_6_5_REV;
    glPixelStorei(GL_UNPACK_SKIP_ROWS, slot % 5 == 1 && !swap ? 3 : 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, swap);
    const std::size_t bytes = std::size_t(17 + 8) * std::size_t(h + 3) * std::size_t(f.bytes_per_pixel) + 64;
    const std::vector<std::uint8_t> img = random_image(rng, bytes, f.type, swap ? element_bytes(f.type) : 0);
    glRasterPos2i(3 + (slot % 6) * (w + 3), 3 + (slot / 6) * (h + 3));
    glDrawPixels(w, h, f.format, f.type, img.data());
    ++slot;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  // Under blending, the alpha test and a colour mask, at a window position partly outside.
  std::vector<std::uint8_t> img = random_image(rng, std::size_t(40 * 30 * 4), GL_UNSIGNED_BYTE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.3f);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glWindowPos2i(p.width - 25, p.height - 20);
  glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_BLEND);
  // Scissored, from a raster position below the window's left edge.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 30, p.height);
  glWindowPos2i(-10, p.height / 2);
  glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glDisable(GL_SCISSOR_TEST);
  // An invalid raster position draws nothing.
  glRasterPos4f(0.0f, 0.0f, 0.0f, -1.0f);
  glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
}

MGL_SCENE(drawpixels_zoom, "glDrawPixels zoomed by whole, fractional and negative factors from rounded raster positions") {
  background(p);
  Rng rng(p.seed);
  const int w = 11, h = 7;
  std::vector<std::uint8_t> img = random_image(rng, std::size_t(w * h * 4), GL_UNSIGNED_BYTE);
  // Factors whose texel boundaries (where (k + 1/2) / zoom is a whole number) fall beyond
  // the image: there llvmpipe's interpolated coordinate and miniGL's quotient may round
  // apart (expected-differences.txt, drawpixels-zoom-boundaries).
  const float zooms[][2] = {{1, 1}, {2, 3}, {0.37f, 0.53f}, {-1, 1}, {1, -1}, {-2, -2}, {1.73f, 0.29f},
                            {0.29f, 1.73f}, {-0.63f, 2.21f}, {3.13f, -0.47f}, {0.01f, 1}, {0, 2}};
  int slot = 0;
  for (const auto& z : zooms) {
    glPixelZoom(z[0], z[1]);
    // Raster positions with fractions, halves included (lroundf rounds them away from 0).
    const float fx = float(slot % 2 == 0 ? 0.5 : 0.37), fy = float(slot % 3 == 0 ? 0.5 : 0.81);
    glWindowPos2f(40.0f + float(slot % 4) * 50.0f + fx, 30.0f + float(slot / 4) * 45.0f + fy);
    glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    ++slot;
  }
  // Zoomed under the depth test at the raster position's depth.
  glEnable(GL_DEPTH_TEST);
  glPixelZoom(2.53f, 1.47f);
  glRasterPos3f(20.0f, 10.0f, 0.1f);
  glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glDisable(GL_DEPTH_TEST);
  glPixelZoom(1.0f, 1.0f);
}

MGL_SCENE(drawpixels_transfer, "glDrawPixels through scale and bias, GL_MAP_COLOR with maps of 1, 4 and 256 entries, and colour indices") {
  background(p);
  Rng rng(p.seed);
  const int w = 16, h = 10;
  std::vector<std::uint8_t> img = random_image(rng, std::size_t(w * h * 16), GL_UNSIGNED_BYTE);
  std::vector<std::uint8_t> fimg = random_image(rng, std::size_t(w * h * 16), GL_FLOAT);
  auto draw = [&](int slot) {
    glWindowPos2i(4 + (slot % 6) * (w + 4), 4 + (slot / 6) * (h + 4));
    glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    glWindowPos2i(4 + (slot % 6) * (w + 4), 4 + (slot / 6 + 4) * (h + 4));
    glDrawPixels(w, h, GL_RGB, GL_FLOAT, fimg.data());
  };
  draw(0);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glPixelTransferf(GL_BLUE_SCALE, -1.0f);
  glPixelTransferf(GL_BLUE_BIAS, 1.0f);
  glPixelTransferf(GL_ALPHA_SCALE, 3.0f);
  draw(1);
  glPixelTransferf(GL_RED_SCALE, 1.0f / 3.0f);
  glPixelTransferf(GL_RED_BIAS, 0.1f);
  draw(2);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_RED_BIAS, 0.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glPixelTransferf(GL_BLUE_SCALE, 1.0f);
  glPixelTransferf(GL_BLUE_BIAS, 0.0f);
  glPixelTransferf(GL_ALPHA_SCALE, 1.0f);
  // Colour maps: R of 4 entries, G of 256, B of 2, A left at its one entry of 0.
  const GLfloat r4[] = {0.0f, 0.3f, 0.65f, 1.0f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, r4);
  std::vector<GLfloat> g256(256);
  for (int i = 0; i < 256; ++i) g256[std::size_t(i)] = float((i * 97) % 256) / 255.0f;
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, g256.data());
  const GLfloat b2[] = {0.8f, 0.2f};
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, b2);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  // Red and green only: Mesa 22.3.6 takes blue and alpha from the image itself
  // (expected-differences.txt, drawpixels-map-color-blue-alpha).
  glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_FALSE);
  draw(3);
  const GLfloat a3[] = {0.25f, 0.5f, 1.0f};
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 3, a3);
  glPixelTransferf(GL_GREEN_SCALE, 0.5f);
  draw(4);
  glPixelTransferf(GL_GREEN_SCALE, 1.0f);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // Colour indices through the I_TO_R, I_TO_G, I_TO_B and I_TO_A maps.
  std::vector<GLfloat> ir(16), ig(8), ib(4);
  for (int i = 0; i < 16; ++i) ir[std::size_t(i)] = float(i) / 15.0f;
  for (int i = 0; i < 8; ++i) ig[std::size_t(i)] = float(7 - i) / 7.0f;
  for (int i = 0; i < 4; ++i) ib[std::size_t(i)] = float(i % 2);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, ir.data());
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 8, ig.data());
  glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, ib.data());
  const GLfloat ia[] = {1.0f};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, ia);
  glWindowPos2i(4, p.height - h - 4);
  glDrawPixels(w, h, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, img.data());
  glWindowPos2i(8 + w, p.height - h - 4);
  glDrawPixels(w, h, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, img.data());
  // Bits at alignment 1: Mesa reads colour-index images as one run of w h indices,
  // without the rows' padding.
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glWindowPos2i(12 + 2 * w, p.height - h - 4);
  glDrawPixels(w, h, GL_COLOR_INDEX, GL_BITMAP, img.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

MGL_SCENE(drawpixels_depth_stencil, "glDrawPixels of depth images of every type, plain and under depth scale and bias, and of stencil images of every type, under a full and a partial write mask, each stencil bit shown by its own stencil-tested quad") {
  background(p);
  Rng rng(p.seed);
  const int w = 20, h = 14;
  // Every type through each of Mesa's depth textures (Z16, Z32, Z32F, Z24X8), plain, then
  // under a scale and bias that keep values inside [0, 1] and under one that pushes
  // them out (the clamp comes after the scale and bias).
  const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
  const float transfer[][2] = {{1.0f, 0.0f}, {0.5f, 0.25f}, {2.0f, -0.5f}};
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  int slot = 0;
  for (const auto& t : transfer) {
    glPixelTransferf(GL_DEPTH_SCALE, t[0]);
    glPixelTransferf(GL_DEPTH_BIAS, t[1]);
    for (GLenum type : types) {
      std::vector<std::uint8_t> img = random_image(rng, std::size_t(w * h * 4), type);
      glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), 1.0f);
      glWindowPos2i(4 + (slot % 6) * (w + 4), 4 + (slot / 6) * (h + 4));
      glDrawPixels(w, h, GL_DEPTH_COMPONENT, type, img.data());
      ++slot;
    }
  }
  glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
  // The depth test against what was drawn: a quad at depth 0.5 in front where the image is
  // deeper (the depth buffers are compared too, every value).
  glDepthFunc(GL_LESS);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glBegin(GL_QUADS);
  glVertex3f(0, 0, 0.0f);
  glVertex3f(float(6 * (w + 4)), 0, 0.0f);
  glVertex3f(float(6 * (w + 4)), float(4 * (h + 4)), 0.0f);
  glVertex3f(0, float(4 * (h + 4)), 0.0f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
  // Stencil images of every type (indices of 32 bits from random bytes, float indices
  // from -20 to 279), the last three again under glStencilMask(0x3C) over the first
  // images. (Not GL_BITMAP: Mesa 22.3.6 prints "Unsupported format/type" and runs for
  // minutes.)
  const GLenum stypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT,
                           GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
  const int top = 4 * (h + 4) + 4;
  slot = 0;
  for (GLenum type : stypes) {
    std::vector<std::uint8_t> img = random_image(rng, std::size_t(w * h * 4), type == GL_FLOAT ? GL_UNSIGNED_BYTE : type);
    if (type == GL_FLOAT) {
      for (std::size_t i = 0; i + 4 <= img.size(); i += 4) {
        const float f = float(rng.below(300)) - 20.0f;
        std::memcpy(img.data() + i, &f, 4);
      }
    }
    if (slot == 7) glStencilMask(0x3C);
    const int at = slot < 7 ? slot : slot - 7;
    glWindowPos2i(4 + (at % 6) * (w + 4), top + (at / 6) * (h + 4));
    glDrawPixels(w, h, GL_STENCIL_INDEX, type, img.data());
    ++slot;
  }
  glStencilMask(0xFF);
  // Each stencil bit adds its own weight to red: red is the stencil value.
  glColor4f(0.0f, 0.0f, 0.0f, 1.0f);
  glRecti(0, top - 2, p.width, p.height);
  glEnable(GL_STENCIL_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (int k = 0; k < 8; ++k) {
    glStencilFunc(GL_EQUAL, 1 << k, 1u << k);
    glColor4f(float(1 << k) / 255.0f, 0.0f, 0.0f, 0.0f);
    glRecti(0, top - 2, p.width, p.height);
  }
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
}

MGL_SCENE(copypixels, "glCopyPixels of colour (blit, overlapping, zoomed, transferred), depth and stencil, reading what was drawn before") {
  background(p);
  Rng rng(p.seed);
  // Something to copy: a few random triangles over the background.
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 12; ++i) {
    glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
    glVertex3f(rng.range(0, 60), rng.range(0, 50), rng.range(-1, 1));
  }
  glEnd();
  // A plain copy (Mesa blits it), then overlapping copies right after the draws.
  glWindowPos2i(70, 4);
  glCopyPixels(2, 2, 50, 40, GL_COLOR);
  glWindowPos2i(73, 6);
  glCopyPixels(70, 4, 40, 30, GL_COLOR);
  glWindowPos2i(68, 3);
  glCopyPixels(70, 4, 40, 30, GL_COLOR);
  // Zoomed copies.
  const float zooms[][2] = {{2, 2}, {-1, 1}, {0.53f, -1.47f}, {1.73f, 0.61f}};
  int slot = 0;
  for (const auto& z : zooms) {
    glPixelZoom(z[0], z[1]);
    glWindowPos2i(20 + slot * 55, 100);
    glCopyPixels(4, 4, 24, 18, GL_COLOR);
    ++slot;
  }
  glPixelZoom(1.0f, 1.0f);
  // Through scale and bias and a colour map, and blended.
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_BLUE_BIAS, 0.3f);
  glWindowPos2i(130, 10);
  glCopyPixels(4, 4, 30, 30, GL_COLOR);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_BLUE_BIAS, 0.0f);
  const GLfloat g4[] = {1.0f, 0.0f, 0.5f, 0.25f};
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, g4);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_FALSE);  // see drawpixels_transfer
  glWindowPos2i(165, 10);
  glCopyPixels(4, 4, 30, 30, GL_COLOR);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  // Depth: copied under the depth test in the current colour, then a quad at z = 0 shows
  // where the copied depth lies in front of it.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor4f(0.9f, 0.5f, 0.1f, 1.0f);
  glWindowPos2i(10, 60);
  glCopyPixels(2, 2, 40, 30, GL_DEPTH);
  glPixelZoom(1.5f, -1.0f);
  glWindowPos2i(80, 90);
  glCopyPixels(2, 2, 40, 30, GL_DEPTH);
  glPixelZoom(1.0f, 1.0f);
  glDepthFunc(GL_LESS);
  glColor4f(0.2f, 0.2f, 0.8f, 1.0f);
  glBegin(GL_QUADS);
  glVertex3f(0, 55, 0.0f);
  glVertex3f(150, 55, 0.0f);
  glVertex3f(150, 95, 0.0f);
  glVertex3f(0, 95, 0.0f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
  // Stencil: values by scissored clears, copied overlapping and under a write mask,
  // shown by stencil-tested quads.
  glEnable(GL_SCISSOR_TEST);
  for (int k = 0; k < 6; ++k) {
    glScissor(k * 9, 130, 12, 20);
    glClearStencil(k * 45 + 7);
    glClear(GL_STENCIL_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  glWindowPos2i(30, 135);
  glCopyPixels(0, 130, 60, 20, GL_STENCIL);
  glWindowPos2i(100, 130);
  glCopyPixels(0, 130, 60, 20, GL_STENCIL);
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (int k = 0; k < 8; ++k) {
    glStencilFunc(GL_LEQUAL, k * 32 + 1, 0xFF);
    glColor4f(float(k) / 7.0f, float(k % 3) / 2.0f, float(7 - k) / 7.0f, 1.0f);
    glRecti(0, 125, p.width, 160);
  }
  glDisable(GL_STENCIL_TEST);
}

MGL_SCENE(drawpixels_textured, "glDrawPixels under texturing (unit 0 at the current coordinates) and fog (the fog coordinate 0)") {
  background(p);
  Rng rng(p.seed);
  const int w = 24, h = 16;
  std::vector<std::uint8_t> img = random_image(rng, std::size_t(w * h * 4), GL_UNSIGNED_BYTE);
  std::vector<std::uint8_t> tex = random_image(rng, 4 * 4 * 4, GL_UNSIGNED_BYTE);
  std::vector<std::uint8_t> fimg = random_image(rng, std::size_t(w * h * 12), GL_FLOAT);
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex.data());
  glEnable(GL_TEXTURE_2D);
  const GLenum modes[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_ADD};
  int slot = 0;
  for (GLenum mode : modes) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
    glTexCoord2f(0.1f + 0.25f * float(slot), 0.6f);
    glWindowPos2i(4 + slot * (w + 4), 4);
    glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    glWindowPos2i(4 + slot * (w + 4), 24);
    glDrawPixels(w, h, GL_RGB, GL_FLOAT, fimg.data());
    ++slot;
  }
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &name);
  // Fog: LINEAR with the start beyond the end, so that a fog coordinate of 0 gives the fog colour.
  const GLfloat fog_color[4] = {0.2f, 0.9f, 0.4f, 1.0f};
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0.5f);
  glFogf(GL_FOG_END, 0.25f);
  glEnable(GL_FOG);
  glWindowPos2i(4, 44);
  glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glFogf(GL_FOG_START, 0.0f);
  glFogf(GL_FOG_END, 0.6f);
  glWindowPos2i(32, 44);
  glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glDisable(GL_FOG);
}
