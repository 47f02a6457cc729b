// Differential sequences for glReadPixels of every format and type (GL 1.5 § 4.3.2),
// the pack parameters, the pixel transfer operations and maps (§ 3.6.3, § 3.6.5) and
// their errors and queries, compared byte for byte with Mesa. Compiled twice like the
// other diff_*.cpp files.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

using Named = std::pair<GLenum, const char*>;

const Named kColorFormats[] = {{GL_RGBA, "RGBA"},   {GL_RGB, "RGB"},     {GL_BGRA, "BGRA"},
                               {GL_BGR, "BGR"},     {GL_RED, "RED"},     {GL_GREEN, "GREEN"},
                               {GL_BLUE, "BLUE"},   {GL_ALPHA, "ALPHA"}, {GL_LUMINANCE, "LUMINANCE"},
                               {GL_LUMINANCE_ALPHA, "LUMINANCE_ALPHA"}};
const Named kPlainTypes[] = {{GL_UNSIGNED_BYTE, "UNSIGNED_BYTE"}, {GL_BYTE, "BYTE"},
                             {GL_UNSIGNED_SHORT, "UNSIGNED_SHORT"}, {GL_SHORT, "SHORT"},
                             {GL_UNSIGNED_INT, "UNSIGNED_INT"}, {GL_INT, "INT"}, {GL_FLOAT, "FLOAT"}};
const Named kPackedTypes[] = {{GL_UNSIGNED_BYTE_3_3_2, "3_3_2"},
                              {GL_UNSIGNED_BYTE_2_3_3_REV, "2_3_3_REV"},
                              {GL_UNSIGNED_SHORT_5_6_5, "5_6_5"},
                              {GL_UNSIGNED_SHORT_5_6_5_REV, "5_6_5_REV"},
                              {GL_UNSIGNED_SHORT_4_4_4_4, "4_4_4_4"},
                              {GL_UNSIGNED_SHORT_4_4_4_4_REV, "4_4_4_4_REV"},
                              {GL_UNSIGNED_SHORT_5_5_5_1, "5_5_5_1"},
                              {GL_UNSIGNED_SHORT_1_5_5_5_REV, "1_5_5_5_REV"},
                              {GL_UNSIGNED_INT_8_8_8_8, "8_8_8_8"},
                              {GL_UNSIGNED_INT_8_8_8_8_REV, "8_8_8_8_REV"},
                              {GL_UNSIGNED_INT_10_10_10_2, "10_10_10_2"},
                              {GL_UNSIGNED_INT_2_10_10_10_REV, "2_10_10_10_REV"}};

// Smooth-shaded quads of many colours over the left 20 columns (R + G + B up to 3), a
// dim one (R + G + B below 1) over columns 20-31, a tilted depth, and stencil values
// cleared box by box.
void draw_scene(Env& env) {
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClearDepth(0.5);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, env.width, 0, env.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glBegin(GL_QUADS);
  glColor4f(1.0f, 0.0f, 0.2f, 1.0f);
  glVertex3f(0, 0, -0.9f);
  glColor4f(0.0f, 1.0f, 0.7f, 0.0f);
  glVertex3f(20, 0, 0.3f);
  glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
  glVertex3f(20, 32, 0.9f);
  glColor4f(0.3f, 0.6f, 0.0f, 0.25f);
  glVertex3f(0, 32, -0.2f);
  glColor4f(0.0f, 0.1f, 0.2f, 1.0f);
  glVertex3f(20, 0, 0.3f);
  glColor4f(0.3f, 0.0f, 0.1f, 0.7f);
  glVertex3f(32, 0, 1.0f);
  glColor4f(0.2f, 0.3f, 0.0f, 0.1f);
  glVertex3f(32, 32, -1.0f);
  glColor4f(0.05f, 0.3f, 0.3f, 0.9f);
  glVertex3f(20, 32, 0.9f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_SCISSOR_TEST);
  const GLint values[] = {0x01, 0x80, 0xFF, 0x3C, 0xC3, 0x7F, 0x55, 0x0F};
  for (int k = 0; k < 8; ++k) {
    glScissor(4 * k, (5 * k) % 16, 9, 13);
    glClearStencil(values[k]);
    glClear(GL_STENCIL_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  glClearStencil(0);
}

// Reads the rectangle into a buffer prefilled with 0xA5 and logs every byte of it (so
// what is written past the rectangle shows too), with the error.
void read_and_log(Log& log, const std::string& what, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,
                  GLenum type, std::size_t bytes = 8192) {
  std::vector<std::uint8_t> out(bytes, 0xA5);
  glReadPixels(x, y, w, h, format, type, out.data());
  err(log, "glReadPixels " + what);
  log.bytes("glReadPixels " + what + " bytes", out.data(), out.size());
}

bool is_packed_valid(GLenum format, GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2:
    case GL_UNSIGNED_BYTE_2_3_3_REV:
    case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV: return format == GL_RGB;
    default: return format == GL_RGBA || format == GL_BGRA;
  }
}

void reset_transfer() {
  const GLenum names[] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE, GL_DEPTH_SCALE};
  for (GLenum n : names) glPixelTransferf(n, 1.0f);
  const GLenum zeros[] = {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS, GL_DEPTH_BIAS,
                          GL_INDEX_SHIFT, GL_INDEX_OFFSET, GL_MAP_COLOR, GL_MAP_STENCIL};
  for (GLenum n : zeros) glPixelTransferf(n, 0.0f);
}

}  // namespace

void read_pixels_formats(Env& env) {
  Log& log = env.log;
  draw_scene(env);
  err(log, "scene");
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (const auto& [format, fname] : kColorFormats) {
    const bool luminance = format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA;
    for (const auto& [type, tname] : kPlainTypes) {
      // Luminance into 32-bit integers only where R + G + B < 1: at 1 Mesa's float
      // conversion overflows (errors_read_pixels checks miniGL by the specification).
      const bool dim = luminance && (type == GL_UNSIGNED_INT || type == GL_INT);
      read_and_log(log, std::string(fname) + "/" + tname, dim ? 21 : 1, 1, 9, 7, format, type);
    }
    for (const auto& [type, tname] : kPackedTypes)
      read_and_log(log, std::string(fname) + "/" + tname, 1, 1, 9, 7, format, type, is_packed_valid(format, type) ? 8192 : 16);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  for (const auto& [type, tname] : kPlainTypes) {
    read_and_log(log, std::string("DEPTH_COMPONENT/") + tname, 2, 3, 17, 11, GL_DEPTH_COMPONENT, type);
    read_and_log(log, std::string("STENCIL_INDEX/") + tname, 0, 0, 32, 16, GL_STENCIL_INDEX, type);
  }
  for (const auto& [type, tname] : kPackedTypes) {
    read_and_log(log, std::string("DEPTH_COMPONENT/") + tname, 0, 0, 2, 2, GL_DEPTH_COMPONENT, type, 16);
    read_and_log(log, std::string("STENCIL_INDEX/") + tname, 0, 0, 2, 2, GL_STENCIL_INDEX, type, 16);
  }
  // STENCIL_INDEX/GL_BITMAP is not read here: Mesa 22.3.6 prints "Unsupported
  // format/type" and runs on for minutes (spec_test.cpp checks miniGL's bits).
  read_and_log(log, "COLOR_INDEX/BITMAP", 0, 0, 2, 2, GL_COLOR_INDEX, GL_BITMAP, 16);
  read_and_log(log, "RGBA/BITMAP", 0, 0, 2, 2, GL_RGBA, GL_BITMAP, 16);
  read_and_log(log, "DEPTH_COMPONENT/BITMAP", 0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_BITMAP, 16);
}

// The pack parameters (§ 4.3.2 with table 4.5): alignment, row length, skips, byte
// swapping and bit order, and rectangles clipped at the window's edges.
void read_pixels_pack_state(Env& env) {
  Log& log = env.log;
  draw_scene(env);
  struct Case {
    GLenum format, type;
    const char* name;
  };
  const Case cases[] = {{GL_RGBA, GL_UNSIGNED_BYTE, "RGBA/UNSIGNED_BYTE"},
                        {GL_RGB, GL_UNSIGNED_BYTE, "RGB/UNSIGNED_BYTE"},
                        {GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, "LUMINANCE_ALPHA/UNSIGNED_SHORT"},
                        {GL_BGR, GL_FLOAT, "BGR/FLOAT"},
                        {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, "RGB/5_6_5"},
                        {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8, "BGRA/8_8_8_8"},
                        {GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, "RGBA/2_10_10_10_REV"},
                        {GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, "DEPTH_COMPONENT/UNSIGNED_INT"},
                        {GL_DEPTH_COMPONENT, GL_SHORT, "DEPTH_COMPONENT/SHORT"},
                        {GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, "STENCIL_INDEX/UNSIGNED_SHORT"}};
  for (const Case& c : cases) {
    for (int align : {1, 2, 8}) {
      glPixelStorei(GL_PACK_ALIGNMENT, align);
      read_and_log(log, std::string(c.name) + ", alignment " + std::to_string(align), 1, 2, 5, 3, c.format, c.type);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 11);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    read_and_log(log, std::string(c.name) + ", row length 11, skip 3 and 2", 4, 4, 6, 5, c.format, c.type);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    read_and_log(log, std::string(c.name) + ", swapped, row length 11, skip 3 and 2", 4, 4, 6, 5, c.format, c.type);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 8);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    // Across the lower left and upper right corners: only the pixels inside are written.
    read_and_log(log, std::string(c.name) + ", swapped, across the lower left corner", -3, -2, 7, 6, c.format, c.type);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    read_and_log(log, std::string(c.name) + ", across the upper right corner", 29, 28, 7, 6, c.format, c.type);
    read_and_log(log, std::string(c.name) + ", wholly outside", 40, 2, 3, 3, c.format, c.type);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  }
  // GL_PACK_IMAGE_HEIGHT and GL_PACK_SKIP_IMAGES do not apply to glReadPixels.
  glPixelStorei(GL_PACK_IMAGE_HEIGHT, 3);
  glPixelStorei(GL_PACK_SKIP_IMAGES, 2);
  read_and_log(log, "RGBA/UNSIGNED_BYTE, image height 3, skip images 2", 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE);
  glPixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_PACK_SKIP_IMAGES, 0);
}

// Pixel transfer on read back: scale and bias, the colour maps, depth scale and bias,
// the index shift, offset and stencil map.
void read_pixels_transfer(Env& env) {
  Log& log = env.log;
  draw_scene(env);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  auto read_colors = [&](const std::string& what) {
    for (const auto& [format, fname] : kColorFormats)
      for (const auto& [type, tname] : kPlainTypes) {
        // Luminance into 32-bit integers: at 1 Mesa's conversion overflows (see above).
        if ((format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA) && (type == GL_UNSIGNED_INT || type == GL_INT))
          continue;
        read_and_log(log, what + ", " + fname + "/" + tname, 13, 3, 9, 5, format, type, 1024);
      }
    read_and_log(log, what + ", RGB/5_6_5", 13, 3, 9, 5, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 1024);
    read_and_log(log, what + ", RGBA/4_4_4_4_REV", 13, 3, 9, 5, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 1024);
    read_and_log(log, what + ", BGRA/10_10_10_2", 13, 3, 9, 5, GL_BGRA, GL_UNSIGNED_INT_10_10_10_2, 1024);
  };
  // Results inside [0, 1] (beyond it § 3.6.5 clamps and Mesa does not for FLOAT and the
  // signed types: errors_pixel_transfer checks miniGL by the specification there).
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_RED_BIAS, 0.25f);
  glPixelTransferf(GL_GREEN_SCALE, 0.75f);
  glPixelTransferf(GL_BLUE_BIAS, 0.125f);
  glPixelTransferf(GL_BLUE_SCALE, 0.8f);
  glPixelTransferf(GL_ALPHA_SCALE, 0.3f);
  glPixelTransferf(GL_ALPHA_BIAS, 0.6f);
  read_colors("scale and bias");
  reset_transfer();
  // Maps of 4 and 256 entries (and the default of one 0 for alpha), entries below 1.
  const GLfloat r4[] = {0.0f, 0.3f, 0.6f, 0.9f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, r4);
  std::vector<GLushort> g256(256);
  for (int i = 0; i < 256; ++i) g256[std::size_t(i)] = GLushort((255 - i) * 200);
  glPixelMapusv(GL_PIXEL_MAP_G_TO_G, 256, g256.data());
  const GLuint b2[] = {0x10000000u, 0xE0000000u};
  glPixelMapuiv(GL_PIXEL_MAP_B_TO_B, 2, b2);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  read_colors("colour maps");
  glPixelTransferf(GL_RED_SCALE, 0.6f);
  glPixelTransferf(GL_GREEN_BIAS, -0.2f);
  read_colors("scale, bias and colour maps");
  reset_transfer();
  const std::pair<float, float> depth_sb[] = {{0.5f, 0.25f}, {2.0f, -0.5f}, {-1.0f, 1.0f}};
  for (const auto& [s, b] : depth_sb) {
    glPixelTransferf(GL_DEPTH_SCALE, s);
    glPixelTransferf(GL_DEPTH_BIAS, b);
    for (const auto& [type, tname] : kPlainTypes)
      read_and_log(log, "depth scale " + num(s) + " bias " + num(b) + ", " + tname, 2, 3, 17, 11,
                   GL_DEPTH_COMPONENT, type);
  }
  reset_transfer();
  const std::pair<int, int> shift_offset[] = {{1, 0}, {-2, 3}, {3, -7}, {0, 300}, {9, 1}};
  for (const auto& [s, o] : shift_offset) {
    glPixelTransferi(GL_INDEX_SHIFT, s);
    glPixelTransferi(GL_INDEX_OFFSET, o);
    read_and_log(log, "index shift " + std::to_string(s) + " offset " + std::to_string(o), 0, 0, 32, 16,
                 GL_STENCIL_INDEX, GL_UNSIGNED_BYTE);
  }
  reset_transfer();
  std::vector<GLfloat> s16(16);
  for (int i = 0; i < 16; ++i) s16[std::size_t(i)] = GLfloat(i * 37 % 300) - 20.4f;
  glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 16, s16.data());
  glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
  read_and_log(log, "stencil map", 0, 0, 32, 16, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE);
  glPixelTransferi(GL_INDEX_OFFSET, 5);
  read_and_log(log, "stencil map and offset, SHORT", 0, 0, 32, 16, GL_STENCIL_INDEX, GL_SHORT);
  reset_transfer();
  // Non-finite scales and biases before the colour maps: a NaN (Inf times a 0 component,
  // a NaN bias) looks up entry 0 (it once indexed the map at INT_MIN). Not drawn: Mesa's
  // glDrawPixels looks red and green up at one (R, G) texture coordinate, where a NaN in
  // one component moves the other's lookup (the extremes test draws them, for crashes).
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelTransferf(GL_RED_SCALE, inf);
  glPixelTransferf(GL_GREEN_BIAS, nan);
  glPixelTransferf(GL_BLUE_SCALE, -inf);
  glPixelTransferf(GL_ALPHA_BIAS, inf);
  read_and_log(log, "Inf and NaN scale and bias, colour maps, RGBA/FLOAT", 13, 3, 9, 5, GL_RGBA, GL_FLOAT);
  read_and_log(log, "Inf and NaN scale and bias, colour maps, RGBA/UNSIGNED_BYTE", 0, 0, 9, 5, GL_RGBA,
               GL_UNSIGNED_BYTE);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glPixelTransferf(GL_BLUE_SCALE, 1.0f);
  glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
  reset_transfer();
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

// glPixelTransfer, glPixelMap and glGetPixelMap: errors, values and the state.
void errors_pixel_transfer(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const GLenum pnames[] = {GL_MAP_COLOR,  GL_MAP_STENCIL,  GL_INDEX_SHIFT, GL_INDEX_OFFSET, GL_RED_SCALE,
                           GL_RED_BIAS,   GL_GREEN_SCALE,  GL_GREEN_BIAS,  GL_BLUE_SCALE,   GL_BLUE_BIAS,
                           GL_ALPHA_SCALE, GL_ALPHA_BIAS,  GL_DEPTH_SCALE, GL_DEPTH_BIAS,   GL_ZOOM_X,
                           GL_ZOOM_Y,     GL_MAX_PIXEL_MAP_TABLE};
  auto state = [&](const std::string& when) {
    for (GLenum p : pnames) query_all(log, StateVar{(when + " " + hex(p)).c_str(), p, 1});
    for (GLenum m = GL_PIXEL_MAP_I_TO_I_SIZE; m <= GL_PIXEL_MAP_A_TO_A_SIZE; ++m)
      query_all(log, StateVar{(when + " " + hex(m)).c_str(), m, 1});
  };
  state("defaults");
  MGL_CALL(log, glPixelTransferf(GL_RED_SCALE, 2.5f));
  MGL_CALL(log, glPixelTransferi(GL_INDEX_SHIFT, -3));
  MGL_CALL(log, glPixelTransferf(GL_INDEX_OFFSET, 7.75f));
  MGL_CALL(log, glPixelTransferf(GL_MAP_COLOR, 0.5f));
  MGL_CALL(log, glPixelTransferf(GL_DEPTH_BIAS, -0.25f));
  MGL_CALL(log, glPixelTransferf(GL_ZOOM_X, 2.0f));
  MGL_CALL(log, glPixelTransferf(GL_TEXTURE_2D, 1.0f));
  MGL_CALL(log, glPixelTransferi(0, 1));
  MGL_CALL(log, glPixelZoom(-1.5f, 0.25f));
  state("after glPixelTransfer and glPixelZoom");
  glPushAttrib(GL_PIXEL_MODE_BIT);
  reset_transfer();
  glPixelZoom(1.0f, 1.0f);
  state("pushed and reset");
  glPopAttrib();
  state("popped");
  reset_transfer();
  glPixelZoom(1.0f, 1.0f);
  // Read back beyond [0, 1]: § 3.6.5's final conversion clamps (Mesa gives 2 and -0.5
  // for GL_FLOAT, -64 for GL_BYTE).
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelTransferf(GL_RED_SCALE, 4.0f);
  glPixelTransferf(GL_GREEN_BIAS, -1.0f);
  GLfloat f[4] = {-7, -7, -7, -7};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, f);
  log.floats("glReadPixels RGBA/FLOAT under scale 4 and bias -1", f, 2).spec({1.0, 0.0});
  GLbyte b[4] = {9, 9, 9, 9};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BYTE, b);
  log.integer("glReadPixels RGBA/BYTE under bias -1: green", b[1]).spec({0.0});
  reset_transfer();

  // glPixelMap: sizes (1 to 256, powers of two for the index maps), map names.
  const GLfloat v[300] = {0.25f, 1.5f, -0.5f, 3.7f, 0.5f, 2.5f, -1.5f, 1e30f};
  MGL_CALL(log, glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, v));
  MGL_CALL(log, glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -1, v));
  MGL_CALL(log, glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, v));
  MGL_CALL(log, glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, v));
  MGL_CALL(log, glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, v));
  MGL_CALL(log, glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 6, v));
  MGL_CALL(log, glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 8, v));
  MGL_CALL(log, glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 8, v));
  MGL_CALL(log, glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, v));
  MGL_CALL(log, glPixelMapfv(GL_TEXTURE_2D, 4, v));
  MGL_CALL(log, glPixelMapfv(GL_TEXTURE_2D, 3, v));
  MGL_CALL(log, glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 5, nullptr));
  const GLuint ui[4] = {0, 0x80000000u, 0xFFFFFFFFu, 12345u};
  MGL_CALL(log, glPixelMapuiv(GL_PIXEL_MAP_G_TO_G, 4, ui));
  MGL_CALL(log, glPixelMapuiv(GL_PIXEL_MAP_I_TO_G, 4, ui));
  const GLushort us[2] = {0x8000, 0xFFFF};
  MGL_CALL(log, glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 2, us));
  MGL_CALL(log, glPixelMapusv(GL_PIXEL_MAP_I_TO_B, 2, us));
  MGL_CALL(log, glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 0, us));
  state("after glPixelMap");
  for (GLenum m = GL_PIXEL_MAP_I_TO_I; m <= GL_PIXEL_MAP_A_TO_A; ++m) {
    GLfloat fv[260];
    std::fill(std::begin(fv), std::end(fv), kFloatSentinel);
    glGetPixelMapfv(m, fv);
    err(log, "glGetPixelMapfv " + hex(m));
    log.floats("glGetPixelMapfv " + hex(m) + " values", fv, 9);
    GLushort usv[260];
    std::fill(std::begin(usv), std::end(usv), GLushort(0xA5A5));
    glGetPixelMapusv(m, usv);
    err(log, "glGetPixelMapusv " + hex(m));
    log.bytes("glGetPixelMapusv " + hex(m) + " values", usv, 18);
    GLuint uiv[260];
    std::fill(std::begin(uiv), std::end(uiv), 0xA5A5A5A5u);
    glGetPixelMapuiv(m, uiv);
    err(log, "glGetPixelMapuiv " + hex(m));
    Entry& e = log_typed(log, "glGetPixelMapuiv " + hex(m) + " values", uiv, GL_UNSIGNED_INT, 9);
    // § 6.1.3: index maps are integers (Mesa copies S_TO_S's float bits and scales I_TO_I
    // as a colour).
    if (m == GL_PIXEL_MAP_I_TO_I) e.spec({0, 1, 0, 3, 0, 2, 0, 4294967295.0, 2779096485.0});
    if (m == GL_PIXEL_MAP_S_TO_S) e.spec({0, 2, 0, 4, 1, 3, 0, 4294967295.0, 2779096485.0});
  }
  glGetPixelMapfv(GL_TEXTURE_2D, nullptr);
  err(log, "glGetPixelMapfv of GL_TEXTURE_2D");
  glGetPixelMapuiv(0, nullptr);
  err(log, "glGetPixelMapuiv of 0");
  glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S_SIZE, nullptr);
  err(log, "glGetPixelMapusv of GL_PIXEL_MAP_S_TO_S_SIZE");
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, nullptr);
  err(log, "glGetPixelMapfv into null");

  // In a display list: compiled, and executed when called.
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferi(GL_INDEX_OFFSET, 9);
  glPixelZoom(3.0f, -2.0f);
  const GLfloat a4[] = {0.1f, 0.2f, 0.3f, 0.4f};
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 4, a4);
  const GLuint i2[] = {5, 6};
  glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 2, i2);
  const GLushort s2[] = {7, 8};
  glPixelMapusv(GL_PIXEL_MAP_S_TO_S, 2, s2);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 3, a4);  // an error when executed
  glEndList();
  err(log, "list compiled");
  state("list compiled, not called");
  glCallList(list);
  err(log, "list called");
  state("list called");
  GLfloat back[4] = {kFloatSentinel, kFloatSentinel, kFloatSentinel, kFloatSentinel};
  glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, back);
  log.floats("A_TO_A after the list", back, 4);
  glDeleteLists(list, 1);
  reset_transfer();
  glPixelZoom(1.0f, 1.0f);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE

namespace mgl::apitest::MGL_SCENE_SIDE {

// glDrawPixels and glCopyPixels: errors, the raster position's validity, and display
// lists, which keep the image unpacked under the unpack state of compile time (§ 5.4)
// and take the transfer state of execution.
void errors_draw_copy_pixels(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  std::vector<std::uint8_t> img(32 * 32 * 16);
  for (std::size_t i = 0; i < img.size(); ++i) img[i] = std::uint8_t(i * 37 + (i >> 5));
  glWindowPos2i(3, 4);
  MGL_CALL(log, glDrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data()));
  MGL_CALL(log, glDrawPixels(2, -1, GL_RGBA, GL_UNSIGNED_BYTE, img.data()));
  MGL_CALL(log, glDrawPixels(2, 2, GL_TRIANGLES, GL_UNSIGNED_BYTE, img.data()));
  MGL_CALL(log, glDrawPixels(2, 2, GL_RGBA, GL_DOUBLE, img.data()));
  MGL_CALL(log, glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img.data()));
  MGL_CALL(log, glDrawPixels(2, 2, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, img.data()));
  MGL_CALL(log, glDrawPixels(2, 2, GL_RGBA, GL_BITMAP, img.data()));
  MGL_CALL(log, glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_BITMAP, img.data()));
  MGL_CALL(log, glDrawPixels(-1, 2, GL_TRIANGLES, GL_UNSIGNED_BYTE, img.data()));
  MGL_CALL(log, glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data()));
  MGL_CALL(log, glCopyPixels(0, 0, -1, 2, GL_COLOR));
  MGL_CALL(log, glCopyPixels(0, 0, 2, 2, GL_RGBA));
  MGL_CALL(log, glCopyPixels(0, 0, 2, 2, 0));
  MGL_CALL(log, glCopyPixels(0, 0, 2, -2, GL_RGBA));
  MGL_CALL(log, glCopyPixels(0, 0, 0, 0, GL_DEPTH));
  glFinish();
  log_pixels(log, env, "after the erroneous calls");
  // An invalid raster position: nothing drawn, no error.
  glRasterPos4f(0.0f, 0.0f, 0.0f, -1.0f);
  MGL_CALL(log, glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img.data()));
  MGL_CALL(log, glCopyPixels(0, 0, 4, 4, GL_COLOR));
  glFinish();
  log_pixels(log, env, "after drawing at an invalid raster position");

  // A list compiled under one unpack state, executed under another and under a transfer.
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glWindowPos2i(2, 3);
  glDrawPixels(6, 5, GL_RGB, GL_UNSIGNED_BYTE, img.data());
  glWindowPos2i(12, 3);
  glDrawPixels(5, 5, GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, img.data());
  glWindowPos2i(2, 12);
  glCopyPixels(2, 3, 10, 6, GL_COLOR);
  glWindowPos2i(20, 20);
  glDrawPixels(-3, 5, GL_RGB, GL_UNSIGNED_BYTE, img.data());  // an error when called
  glEndList();
  err(log, "list compiled");
  glFinish();
  log_pixels(log, env, "nothing drawn while compiling");
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glCallList(list);
  err(log, "list called");
  glFinish();
  log_pixels(log, env, "list called");
  glPixelTransferf(GL_GREEN_SCALE, 0.5f);
  glPixelZoom(2.0f, 1.0f);
  glCallList(list);
  err(log, "list called under a transfer and zoom");
  glFinish();
  log_pixels(log, env, "list called under a transfer and zoom");
  glPixelTransferf(GL_GREEN_SCALE, 1.0f);
  glPixelZoom(1.0f, 1.0f);
  glDeleteLists(list, 1);

  // Sources outside the buffer (§ 4.3.3 leaves them undefined; Mesa's): wholly outside,
  // nothing is drawn; partly, a blit writes the part inside.
  glClear(GL_COLOR_BUFFER_BIT);
  glWindowPos2i(10, 10);
  MGL_CALL(log, glCopyPixels(-100, -100, 10, 10, GL_COLOR));
  glWindowPos2i(20, 2);
  MGL_CALL(log, glCopyPixels(100, 100, 10, 10, GL_COLOR));
  glWindowPos2i(2, 2);
  MGL_CALL(log, glCopyPixels(-2000000000, 5, 10, 10, GL_DEPTH));
  MGL_CALL(log, glCopyPixels(5, 40, 10, 10, GL_STENCIL));
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glWindowPos2i(4, 22);
  MGL_CALL(log, glCopyPixels(-64, 0, 10, 10, GL_COLOR));
  glDisable(GL_BLEND);
  glFinish();
  log_pixels(log, env, "copies of sources wholly outside the buffer");
  glWindowPos2i(4, 20);
  MGL_CALL(log, glCopyPixels(-5, -5, 10, 10, GL_COLOR));
  glWindowPos2i(20, 4);
  MGL_CALL(log, glCopyPixels(27, 28, 10, 10, GL_COLOR));
  glFinish();
  log_pixels(log, env, "blits of sources partly outside the buffer");
}

// glBitmap's errors (Mesa's drawpix.c): a negative width or height is
// GL_INVALID_VALUE whether the raster position is valid or not, and neither draws nor
// moves it; a null bitmap or a zero size moves it alone; between glBegin and glEnd it is
// GL_INVALID_OPERATION; in a list the size is checked when the list runs, and the
// list's later commands still run; in feedback an erroneous call writes no token.
void errors_bitmap(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLubyte bits[16] = {0xF0, 0x0F, 0xAA, 0x55, 0xFF, 0x00, 0x81, 0x7E,
                                   0x3C, 0xC3, 0x66, 0x99, 0x18, 0xE7, 0x24, 0xDB};
  const auto raster = [&log](const std::string& label) {
    query_float(log, label + ": GL_CURRENT_RASTER_POSITION", GL_CURRENT_RASTER_POSITION, 4);
    query_int(log, label + ": GL_CURRENT_RASTER_POSITION_VALID", GL_CURRENT_RASTER_POSITION_VALID, 1);
  };
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor4f(1.0f, 0.5f, 0.25f, 1.0f);
  glWindowPos2i(3, 4);
  MGL_CALL(log, glBitmap(-1, 8, 0, 0, 5, 6, bits));
  raster("after width -1");
  MGL_CALL(log, glBitmap(8, -1, 0, 0, 5, 6, bits));
  raster("after height -1");
  MGL_CALL(log, glBitmap(-1, -1, 0, 0, 5, 6, nullptr));
  raster("after -1 x -1 without bits");
  MGL_CALL(log, glBitmap(0, 0, 0, 0, 5, 6, nullptr));
  raster("after 0 x 0");
  MGL_CALL(log, glBitmap(0, 8, 0, 0, -1, 0.5f, bits));
  raster("after 0 x 8");
  MGL_CALL(log, glBitmap(8, 8, 0, 0, 1, 2, nullptr));
  raster("after 8 x 8 without bits");
  MGL_CALL(log, glBitmap(8, 2, 0.5f, 0.5f, -2.5f, 1.5f, bits));
  raster("after 8 x 2");
  glBegin(GL_POINTS);
  glBitmap(8, 8, 0, 0, 3, 3, bits);
  glEnd();
  err(log, "glBitmap between glBegin and glEnd");
  raster("after glBitmap between glBegin and glEnd");
  glFinish();
  log_pixels(log, env, "after the bitmaps");

  // An invalid raster position: the size is still checked first.
  glRasterPos4f(0.0f, 0.0f, 0.0f, -1.0f);
  raster("invalid");
  MGL_CALL(log, glBitmap(-3, 8, 0, 0, 5, 6, bits));
  MGL_CALL(log, glBitmap(8, 8, 0, 0, 5, 6, bits));
  raster("after glBitmap at an invalid raster position");

  // Lists: the error is the call's, and the list goes on after it.
  glWindowPos2i(10, 10);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBitmap(-2, 8, 0, 0, 4, 4, bits);
  glBitmap(8, 2, 0, 0, 2, 3, bits);
  glBegin(GL_POINTS);
  glBitmap(8, 8, 0, 0, 3, 3, bits);
  glEnd();
  glEndList();
  err(log, "list compiled");
  raster("after compiling");
  glCallList(list);
  err(log, "list called");
  raster("after the list");
  glNewList(list, GL_COMPILE_AND_EXECUTE);
  glBitmap(-2, 8, 0, 0, 4, 4, bits);
  err(log, "negative width compiled and executed");
  glBitmap(8, 2, 0, 0, 2, 3, bits);
  glEndList();
  raster("after compiling and executing");
  glCallList(list);
  err(log, "list called again");
  raster("after the list again");
  glDeleteLists(list, 1);
  // A null bitmap compiled: § 5.4 records the command (the raster position moves when
  // the list runs). Mesa makes the bitmap's texture at compile time, finds no image,
  // raises GL_OUT_OF_MEMORY and records nothing.
  const GLuint null_list = glGenLists(1);
  glNewList(null_list, GL_COMPILE);
  glBitmap(8, 8, 0, 0, 2, 3, nullptr);
  err(log, "8 x 8 without bits compiled").spec({double(GL_NO_ERROR)});
  glEndList();
  glWindowPos2i(1, 1);
  glCallList(null_list);
  err(log, "8 x 8 without bits called");
  const float moved[4] = {3.0f, 4.0f, 0.0f, 1.0f};
  GLfloat position[4] = {-1, -1, -1, -1};
  glGetFloatv(GL_CURRENT_RASTER_POSITION, position);
  log.floats("after the list of 8 x 8 without bits: GL_CURRENT_RASTER_POSITION", position, 4)
      .spec({moved[0], moved[1], moved[2], moved[3]});
  glDeleteLists(null_list, 1);
  glFinish();
  log_pixels(log, env, "after the lists");

  // Feedback: a bitmap is a GL_BITMAP_TOKEN and its raster position; an erroneous one
  // writes nothing.
  GLfloat feedback[64];
  std::fill(std::begin(feedback), std::end(feedback), -7.0f);
  glFeedbackBuffer(64, GL_3D_COLOR, feedback);
  glRenderMode(GL_FEEDBACK);
  glWindowPos2i(5, 6);
  MGL_CALL(log, glBitmap(-1, 8, 0, 0, 1, 1, bits));
  MGL_CALL(log, glBitmap(8, 8, 0, 0, 1, 1, bits));
  const GLint values = glRenderMode(GL_RENDER);
  log.integer("feedback values", values);
  log.floats("feedback buffer", feedback, 16).within(1e-4);
  raster("after feedback");
  // Selection: no hit, the size still checked, the raster position still moved.
  GLuint select[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  glSelectBuffer(8, select);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(7);
  MGL_CALL(log, glBitmap(8, -2, 0, 0, 1, 1, bits));
  MGL_CALL(log, glBitmap(8, 2, 0, 0, 2, 1, bits));
  log.integer("selection hits", glRenderMode(GL_RENDER));
  raster("after selection");
  // Wider than the largest texture (Mesa's bitmap is one; it still draws it whole).
  std::vector<GLubyte> wide(2500 * 2, 0xA5);
  glWindowPos2i(-19990, 20);
  MGL_CALL(log, glBitmap(20000, 2, 0, 0, 1, 1, wide.data()));
  raster("after a bitmap 20000 wide");
  glFinish();
  log_pixels(log, env, "after a bitmap 20000 wide");
}

// Without depth and stencil buffers.
void errors_draw_copy_pixels_no_depth(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  std::vector<std::uint8_t> img(64, 0x80);
  glWindowPos2i(1, 1);
  MGL_CALL(log, glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, img.data()));
  MGL_CALL(log, glDrawPixels(2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, img.data()));
  MGL_CALL(log, glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_DOUBLE, img.data()));
  MGL_CALL(log, glCopyPixels(0, 0, 2, 2, GL_DEPTH));
  MGL_CALL(log, glCopyPixels(0, 0, 2, 2, GL_STENCIL));
  MGL_CALL(log, glCopyPixels(0, 0, -2, 2, GL_STENCIL));
  MGL_CALL(log, glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data()));
  glFinish();
  log_pixels(log, env, "colour drawn without depth and stencil buffers");
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
