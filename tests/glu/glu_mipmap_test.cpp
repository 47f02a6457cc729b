// gluScaleImage and the mipmap builders against Debian's libGLU, on the recording GL
// of gl_recorder.cpp: the scaled images byte for byte, and every glTexImage call the
// builders make (target, level, sizes, format, type, the unpack modes in force, and
// the pixel bytes) together with their glPixelStorei calls. The recorder answers
// GLU's queries (pixel-store modes, GL_VERSION, proxy textures).
#include "gl_recorder.hpp"

#include <GL/glu.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <random>
#include <string>
#include <tuple>
#include <vector>

extern "C" {
GLint mgluScaleImage(GLenum, GLsizei, GLsizei, GLenum, const void*, GLsizei, GLsizei, GLenum, GLvoid*);
GLint mgluBuild1DMipmaps(GLenum, GLint, GLsizei, GLenum, GLenum, const void*);
GLint mgluBuild1DMipmapLevels(GLenum, GLint, GLsizei, GLenum, GLenum, GLint, GLint, GLint, const void*);
GLint mgluBuild2DMipmaps(GLenum, GLint, GLsizei, GLsizei, GLenum, GLenum, const void*);
GLint mgluBuild2DMipmapLevels(GLenum, GLint, GLsizei, GLsizei, GLenum, GLenum, GLint, GLint, GLint, const void*);
GLint mgluBuild3DMipmaps(GLenum, GLint, GLsizei, GLsizei, GLsizei, GLenum, GLenum, const void*);
GLint mgluBuild3DMipmapLevels(GLenum, GLint, GLsizei, GLsizei, GLsizei, GLenum, GLenum, GLint, GLint, GLint,
                              const void*);
}

namespace {

using mgl::glu_test::Recording;

const GLenum kFormats[] = {GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT, GL_RED, GL_GREEN, GL_BLUE,
                           GL_ALPHA, GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_BGR, GL_BGRA};
const GLenum kTypes[] = {GL_BITMAP,
                         GL_BYTE,
                         GL_UNSIGNED_BYTE,
                         GL_SHORT,
                         GL_UNSIGNED_SHORT,
                         GL_INT,
                         GL_UNSIGNED_INT,
                         GL_FLOAT,
                         GL_UNSIGNED_BYTE_3_3_2,
                         GL_UNSIGNED_BYTE_2_3_3_REV,
                         GL_UNSIGNED_SHORT_5_6_5,
                         GL_UNSIGNED_SHORT_5_6_5_REV,
                         GL_UNSIGNED_SHORT_4_4_4_4,
                         GL_UNSIGNED_SHORT_4_4_4_4_REV,
                         GL_UNSIGNED_SHORT_5_5_5_1,
                         GL_UNSIGNED_SHORT_1_5_5_5_REV,
                         GL_UNSIGNED_INT_8_8_8_8,
                         GL_UNSIGNED_INT_8_8_8_8_REV,
                         GL_UNSIGNED_INT_10_10_10_2,
                         GL_UNSIGNED_INT_2_10_10_10_REV};

bool packed3(GLenum t) {
  return t == GL_UNSIGNED_BYTE_3_3_2 || t == GL_UNSIGNED_BYTE_2_3_3_REV || t == GL_UNSIGNED_SHORT_5_6_5 ||
         t == GL_UNSIGNED_SHORT_5_6_5_REV;
}
bool packed4(GLenum t) { return t >= GL_UNSIGNED_SHORT_4_4_4_4 && !packed3(t) && t != GL_BITMAP && t > GL_FLOAT; }
bool legal(GLenum f, GLenum t) {
  if (packed3(t)) return f == GL_RGB;
  if (packed4(t)) return f == GL_RGBA || f == GL_BGRA;
  return true;
}

int element_size(GLenum t) {
  switch (t) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    default: return 4;
  }
}
int components_of(GLenum f) {
  switch (f) {
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
  }
}

// The two GLUs' GL calls, the first difference named when there is one.
void check_same_calls(const Recording& a, const Recording& b) {
  std::string why;
  mgl::glu_test::first_difference(a.calls, b.calls, why);
  INFO(why);
  CHECK(why.empty());
}

// Random bytes; floats in [0, 1] (libGLU's float path is for normalized data).
std::vector<std::uint8_t> random_image(std::size_t bytes, GLenum type, std::mt19937& rng) {
  std::vector<std::uint8_t> v(bytes + 64);
  if (type == GL_FLOAT) {
    std::uniform_real_distribution<float> d(0, 1);
    for (std::size_t i = 0; i + 4 <= v.size(); i += 4) {
      const float f = d(rng);
      std::memcpy(&v[i], &f, 4);
    }
  } else {
    for (auto& b : v) b = static_cast<std::uint8_t>(rng());
  }
  return v;
}

struct Store {
  int alignment = 4, row_length = 0, skip_rows = 0, skip_pixels = 0, lsb_first = 0, swap_bytes = 0;
};

void apply(Recording& r, const Store& u, const Store& p) {
  r.unpack[0] = u.alignment, r.unpack[1] = u.row_length, r.unpack[2] = u.skip_rows, r.unpack[3] = u.skip_pixels;
  r.unpack[4] = u.lsb_first, r.unpack[5] = u.swap_bytes;
  r.pack[0] = p.alignment, r.pack[1] = p.row_length, r.pack[2] = p.skip_rows, r.pack[3] = p.skip_pixels;
  r.pack[4] = p.lsb_first, r.pack[5] = p.swap_bytes;
}

}  // namespace

TEST_CASE("mipmap: gluScaleImage gives libGLU's bytes for every format and type", "[glu][mipmap]") {
  std::mt19937 rng(7);
  const std::pair<int, int> sizes[][2] = {{{8, 6}, {4, 3}},   {{5, 7}, {3, 2}},  {{3, 2}, {7, 5}},
                                          {{16, 1}, {5, 1}},  {{1, 9}, {1, 4}}, {{6, 6}, {6, 6}}};
  const Store stores[][2] = {{{}, {}},
                             {{1, 0, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0}},
                             {{8, 11, 1, 2, 1, 1}, {2, 9, 2, 1, 1, 1}}};
  int compared = 0;
  std::size_t bytes_compared = 0;
  std::vector<std::uint8_t> a(4096), b(4096);
  for (GLenum tin : kTypes) {
    const auto in = random_image(4096, tin, rng);
    for (GLenum format : kFormats)
      for (GLenum tout : {GL_UNSIGNED_BYTE, GL_FLOAT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_BYTE, GL_UNSIGNED_SHORT,
                          GL_BITMAP, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_4_4_4_4_REV,
                          GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_BYTE_2_3_3_REV}) {
        if (!legal(format, tin) || !legal(format, tout)) continue;
        for (const auto& sz : sizes)
          for (const auto& st : stores) {
            const auto [wi, hi] = sz[0];
            const auto [wo, ho] = sz[1];
            std::fill(a.begin(), a.end(), 0xA5);
            std::fill(b.begin(), b.end(), 0xA5);
            Recording ra, rb;
            apply(ra, st[0], st[1]);
            apply(rb, st[0], st[1]);
            mgl::glu_test::record_into(&ra);
            const GLint ea = gluScaleImage(format, wi, hi, tin, in.data(), wo, ho, tout, a.data());
            mgl::glu_test::record_into(&rb);
            const GLint eb = mgluScaleImage(format, wi, hi, tin, in.data(), wo, ho, tout, b.data());
            mgl::glu_test::record_into(nullptr);
            INFO("format " << format << " " << tin << " -> " << tout << " " << wi << "x" << hi << " -> " << wo << "x"
                           << ho << " alignment " << st[0].alignment);
            CHECK(ea == eb);
            std::size_t first = 0;
            while (first < a.size() && a[first] == b[first]) ++first;
            INFO("first differing byte " << first);
            CHECK(a == b);
            ++compared;
            bytes_compared += a.size();
          }
      }
  }
  std::printf("gluScaleImage: %d conversions compared\n", compared);
  CHECK(compared > 2000);
  // Errors: libGLU's codes, output untouched.
  std::vector<std::uint8_t> in(256, 1);
  a.assign(256, 0), b.assign(256, 0);
  Recording r;
  mgl::glu_test::record_into(&r);
  const struct {
    GLenum f, ti, to;
    int wi, hi, wo, ho;
  } bad[] = {{GL_RGB, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, -1, 2, 2, 2},
             {GL_RGB, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, 0, 2, 2, 2},
             {GL_RGB, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, 2, 2, 2, -3},
             {GL_RGB, GL_DOUBLE, GL_UNSIGNED_BYTE, 2, 2, 2, 2},
             {GL_INTENSITY, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, 2, 2, 2, 2},
             {GL_RGBA, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE, 2, 2, 2, 2},
             {GL_RGB, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT_8_8_8_8, 2, 2, 2, 2}};
  for (const auto& e : bad) {
    CHECK(gluScaleImage(e.f, e.wi, e.hi, e.ti, in.data(), e.wo, e.ho, e.to, a.data()) ==
          mgluScaleImage(e.f, e.wi, e.hi, e.ti, in.data(), e.wo, e.ho, e.to, b.data()));
  }
  CHECK(mgluScaleImage(GL_RGB, 2, 2, GL_UNSIGNED_BYTE, nullptr, 2, 2, GL_UNSIGNED_BYTE, b.data()) == GLU_INVALID_VALUE);
  // A size whose working image would overflow libGLU's int arithmetic: refused, no
  // write through a wrapped-around size.
  CHECK(mgluScaleImage(GL_RGBA, 70000, 70000, GL_UNSIGNED_BYTE, in.data(), 2, 2, GL_UNSIGNED_BYTE, b.data()) ==
        GLU_OUT_OF_MEMORY);
  mgl::glu_test::record_into(nullptr);
  CHECK(a == b);
}

TEST_CASE("mipmap: gluBuild1DMipmaps and gluBuild1DMipmapLevels hand GL libGLU's levels", "[glu][mipmap]") {
  std::mt19937 rng(11);
  int compared = 0;
  const auto bytes = random_image(3000 * 16, GL_UNSIGNED_BYTE, rng);
  const auto floats = random_image(3000 * 16, GL_FLOAT, rng);
  for (GLenum format : {GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_BGRA, GL_COLOR_INDEX})
    for (GLenum type : {GL_UNSIGNED_BYTE, GL_FLOAT, GL_SHORT, GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_BYTE_3_3_2,
                        GL_BITMAP, GL_INT})
      for (int width : {1, 2, 7, 16, 37, 3000}) {
        if (!legal(format, type)) continue;
        const auto& data = type == GL_FLOAT ? floats : bytes;
        for (int variant = 0; variant < 3; ++variant) {
          Recording a, b;
          a.max_texture_size = b.max_texture_size = 1024;
          if (variant == 2) a.unpack[0] = b.unpack[0] = 1, a.unpack[5] = b.unpack[5] = 1;
          GLint ea, eb;
          mgl::glu_test::record_into(&a);
          if (variant == 1)
            ea = gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, width, format, type, 1, 2, 3, data.data());
          else
            ea = gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA8, width, format, type, data.data());
          mgl::glu_test::record_into(&b);
          if (variant == 1)
            eb = mgluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, width, format, type, 1, 2, 3, data.data());
          else
            eb = mgluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA8, width, format, type, data.data());
          mgl::glu_test::record_into(nullptr);
          INFO("format " << format << " type " << type << " width " << width << " variant " << variant);
          CHECK(ea == eb);
          // libGLU's levels after the first are undefined for packed types (it scales
          // them as one component and leaves the rest uninitialized): compare up to
          // the first glTexImage1D, and the number of calls.
          if (packed3(type) || packed4(type)) {
            CHECK(a.calls.size() == b.calls.size());
            for (auto* r : {&a, &b}) {
              std::size_t n = 0;
              while (n < r->calls.size() && std::strcmp(r->calls[n].name, "TexImage1D") != 0) ++n;
              if (n < r->calls.size()) r->calls.resize(variant == 1 ? n : n + 1);  // variant 1 starts at level 2
            }
          }
          std::string why;
          CHECK(mgl::glu_test::first_difference(a.calls, b.calls, why) == a.calls.size());
          INFO(why);
          CHECK(why.empty());
          ++compared;
        }
      }
  std::printf("gluBuild1DMipmaps: %d builds compared\n", compared);
  CHECK(compared > 600);  // 684: a filter that rejected every build would compare none
  // Errors: bad enums, sizes, levels.
  std::vector<std::uint8_t> d(64, 3);
  CHECK(gluBuild1DMipmaps(GL_TEXTURE_1D, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, d.data()) ==
        mgluBuild1DMipmaps(GL_TEXTURE_1D, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, d.data()));
  CHECK(gluBuild1DMipmaps(GL_TEXTURE_1D, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, d.data()) ==
        mgluBuild1DMipmaps(GL_TEXTURE_1D, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, d.data()));
  CHECK(gluBuild1DMipmaps(GL_TEXTURE_1D, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, d.data()) ==
        mgluBuild1DMipmaps(GL_TEXTURE_1D, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, d.data()));
  CHECK(gluBuild1DMipmapLevels(GL_TEXTURE_1D, 4, 8, GL_RGB, GL_UNSIGNED_BYTE, 0, 2, 9, d.data()) ==
        mgluBuild1DMipmapLevels(GL_TEXTURE_1D, 4, 8, GL_RGB, GL_UNSIGNED_BYTE, 0, 2, 9, d.data()));
  CHECK(gluBuild1DMipmapLevels(GL_TEXTURE_1D, 4, 8, GL_RGB, GL_UNSIGNED_BYTE, 2, 1, 2, d.data()) ==
        mgluBuild1DMipmapLevels(GL_TEXTURE_1D, 4, 8, GL_RGB, GL_UNSIGNED_BYTE, 2, 1, 2, d.data()));
}

TEST_CASE("mipmap: gluBuild2DMipmaps and gluBuild2DMipmapLevels of every type hand GL libGLU's levels",
          "[glu][mipmap]") {
  std::mt19937 rng(13);
  const auto bytes = random_image(2000 * 300 * 16, GL_UNSIGNED_BYTE, rng);
  const auto floats = random_image(2000 * 300 * 16, GL_FLOAT, rng);
  int compared = 0, calls = 0;
  // RGBA at the default alignment; the others at alignment 1 (libGLU hands its first
  // scaled level to GL unpadded, which is only well defined when rows stay aligned).
  for (GLenum type : kTypes)
  for (GLenum format : {GL_RGBA, GL_BGRA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA})
    for (auto [w, h] : {std::pair{64, 64}, std::pair{16, 4}, std::pair{1, 8}, std::pair{32, 1}, std::pair{37, 21},
                        std::pair{5, 300}, std::pair{100, 3}, std::pair{6, 6}, std::pair{1, 1}, std::pair{2000, 7},
                        std::pair{7, 1}})
      for (int variant = 0; variant < 5; ++variant) {
        if (type == GL_BITMAP || !legal(format, type)) continue;
        const auto& data = type == GL_FLOAT ? floats : bytes;
        Recording a, b;
        const bool rgba = format == GL_RGBA || format == GL_BGRA;
        const bool packed = packed3(type) || packed4(type);
        const bool wide = type == GL_FLOAT || type == GL_INT || type == GL_UNSIGNED_INT ||
                          type == GL_UNSIGNED_INT_8_8_8_8 || type == GL_UNSIGNED_INT_8_8_8_8_REV ||
                          type == GL_UNSIGNED_INT_10_10_10_2 || type == GL_UNSIGNED_INT_2_10_10_10_REV;
        if (!wide && (!rgba || packed)) a.unpack[0] = b.unpack[0] = 1;
        if (variant == 4) a.unpack[5] = b.unpack[5] = 1;  // swap bytes
        if (variant == 2) a.unpack[1] = b.unpack[1] = w + 3, a.unpack[2] = b.unpack[2] = 1, a.unpack[3] = b.unpack[3] = 2;
        if (variant == 3) a.max_texture_size = b.max_texture_size = 16;
        // The image the call is given, skips and row length included, then zeros: where
        // libGLU's box filter reads past the image (the exactly sized images' test
        // below) zeros add nothing to its sums, as miniGL's leaving those terms out adds
        // nothing, so the levels compare equal whatever the ratio.
        const int group = packed ? element_size(type) : element_size(type) * components_of(format);
        const int row_groups = a.unpack[1] > 0 ? a.unpack[1] : w;
        const int alignment = a.unpack[0];
        const std::size_t row = static_cast<std::size_t>((row_groups * group + alignment - 1) / alignment * alignment);
        const std::size_t extent = row * static_cast<std::size_t>(a.unpack[2] + h - 1) +
                                   static_cast<std::size_t>(a.unpack[3] + w) * static_cast<std::size_t>(group);
        std::vector<std::uint8_t> image(data.begin(), data.begin() + static_cast<long>(extent));
        image.resize(extent + 8192, 0);
        GLint ea, eb;
        mgl::glu_test::record_into(&a);
        if (variant == 1)
          ea = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, w, h, format, type, 1, 1, 3, image.data());
        else
          ea = gluBuild2DMipmaps(GL_TEXTURE_2D, 4, w, h, format, type, image.data());
        mgl::glu_test::record_into(&b);
        if (variant == 1)
          eb = mgluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, w, h, format, type, 1, 1, 3, image.data());
        else
          eb = mgluBuild2DMipmaps(GL_TEXTURE_2D, 4, w, h, format, type, image.data());
        mgl::glu_test::record_into(nullptr);
        INFO("type " << type << " format " << format << " " << w << "x" << h << " variant " << variant);
        CHECK(ea == eb);
        check_same_calls(a, b);
        ++compared;
        calls += static_cast<int>(a.calls.size());
      }
  // Bitmaps: through the working form, all levels whatever the level arguments.
  for (GLenum format : {GL_COLOR_INDEX, GL_LUMINANCE, GL_RGB})
    for (auto [w, h] : {std::pair{16, 16}, std::pair{13, 5}, std::pair{1, 32}})
      for (int variant = 0; variant < 2; ++variant) {
        Recording a, b;
        a.unpack[0] = b.unpack[0] = 1;
        if (variant == 1) a.unpack[4] = b.unpack[4] = 1;  // lsb first
        mgl::glu_test::record_into(&a);
        const GLint ea = gluBuild2DMipmaps(GL_TEXTURE_2D, 1, w, h, format, GL_BITMAP, bytes.data());
        mgl::glu_test::record_into(&b);
        const GLint eb = mgluBuild2DMipmaps(GL_TEXTURE_2D, 1, w, h, format, GL_BITMAP, bytes.data());
        mgl::glu_test::record_into(nullptr);
        INFO("bitmap format " << format << " " << w << "x" << h << " variant " << variant);
        CHECK(ea == eb);
        check_same_calls(a, b);
        ++compared;
        calls += static_cast<int>(a.calls.size());
      }
  std::printf("gluBuild2DMipmaps (every type): %d builds, %d GL calls compared\n", compared, calls);
  CHECK(compared > 3000);  // 3,428
  std::vector<std::uint8_t> d(64, 3);
  CHECK(gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, d.data()) ==
        mgluBuild2DMipmaps(GL_TEXTURE_2D, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, d.data()));
  CHECK(gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, d.data()) ==
        mgluBuild2DMipmaps(GL_TEXTURE_2D, 4, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, d.data()));
  CHECK(gluBuild2DMipmapLevels(GL_TEXTURE_2D, 4, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, 0, 1, 5, d.data()) ==
        mgluBuild2DMipmapLevels(GL_TEXTURE_2D, 4, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, 0, 1, 5, d.data()));
}

// libGLU hands GL its first scaled or halved level unpadded, at the user's unpack
// alignment, so GL reads each row's padding from the next row and past the image's end
// (memory libGLU never wrote). miniGL hands over the same bytes from storage that holds
// what GL reads: under ASan+UBSan a read past it fails here (the fuzzers found one at
// alignment 8, RGB 37 x 21). The pixels GL reads inside the image are the image's.
TEST_CASE("mipmap: gluBuild2DMipmaps' unpadded first level lies inside its storage at every alignment",
          "[glu][mipmap]") {
  struct Kind {
    GLenum format, type;
    std::vector<std::uint8_t> group;
  };
  const Kind kinds[] = {{GL_RGB, GL_UNSIGNED_BYTE, {10, 20, 30}},
                        {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, {40, 50}},
                        {GL_LUMINANCE, GL_UNSIGNED_BYTE, {60}},
                        {GL_RGB, GL_SHORT, {1, 2, 3, 4, 5, 6}}};
  int checked_rows = 0;
  for (int alignment : {2, 4, 8})
    for (const Kind& k : kinds)
      for (auto [w, h] : {std::pair{37, 21}, std::pair{3, 5}, std::pair{5, 3}, std::pair{6, 10}, std::pair{4, 4},
                          std::pair{2, 8}, std::pair{1, 7}, std::pair{12, 9}}) {
        const int g = static_cast<int>(k.group.size());
        const int user_row = (w * g + alignment - 1) / alignment * alignment;
        // A uniform image: every level of it is uniform, as libGLU's filters make them
        // (but for a single row scaled up, which libGLU makes black: 7 x 1 is compared
        // with libGLU above).
        std::vector<std::uint8_t> image(static_cast<std::size_t>(user_row) * h);
        for (int r = 0; r < h; ++r)
          for (int j = 0; j < w * g; ++j) image[static_cast<std::size_t>(r * user_row + j)] = k.group[j % g];
        Recording b;
        b.unpack[0] = alignment;
        mgl::glu_test::record_into(&b);
        const GLint rc = mgluBuild2DMipmaps(GL_TEXTURE_2D, 4, w, h, k.format, k.type, image.data());
        mgl::glu_test::record_into(nullptr);
        INFO("alignment " << alignment << " format " << k.format << " type " << k.type << " " << w << "x" << h);
        CHECK(rc == 0);
        int levels = 0;
        for (const auto& c : b.calls) {
          if (std::string(c.name) != "TexImage2D" || c.args[0] == GL_PROXY_TEXTURE_2D) continue;
          ++levels;
          const int lw = static_cast<int>(c.args[3]), lh = static_cast<int>(c.args[4]);
          const int used = lw * g, stride = (used + alignment - 1) / alignment * alignment;
          REQUIRE(c.data.size() == static_cast<std::size_t>(used) * lh);
          // Row r as GL read it: the level's own rows (padded), or its unpadded bytes at
          // the padded stride, which run out after the level's last byte.
          for (int r = 0; r < lh; ++r) {
            bool own = true, unpadded = r * stride + used <= used * lh;
            for (int j = 0; j < used; ++j) {
              const std::uint8_t v = c.data[static_cast<std::size_t>(r * used + j)];
              own = own && v == k.group[j % g];
              unpadded = unpadded && v == k.group[(r * stride + j) % g];
            }
            if (r * stride + used <= used * lh) {
              CHECK((own || unpadded));
              ++checked_rows;
            }
          }
        }
        CHECK(levels >= 1);
      }
  CHECK(checked_rows > 1000);
}

// libGLU's box filter for the basic types (scale_internal_ubyte and its siblings)
// clamps the last row it reads but not the last column, and its edge columns drift
// right by a pixel per row (docs/glu.md). Where the width needs no scaling (a power of
// two) and the height does, its right-hand column is the pixel after each row, with a
// weight of zero, and in the image's last row that pixel lies past the image; where a
// small GL_MAX_TEXTURE_SIZE shrinks the height more than twofold (5 x 300 to 1 x 16
// here), the drifting left column of the last output row, with a weight of one, walks
// past the image. miniGL leaves those terms out, so the image given here holds exactly
// (height - 1) rows at the unpack stride and one row of width pixels, on the heap:
// under AddressSanitizer a read past it fails this test. libGLU is given the same
// bytes followed by zeros, which add nothing to its sums, so the levels compare equal.
// Given other bytes past the image libGLU's edge texels differ: the drift's sums take
// them in (the last row's texels of 5 x 300 to 1 x 16), and a float infinity or NaN
// under the zero weight makes the last texel NaN; miniGL's are the image's alone.
// Alignments whose rows stay aligned through every level are compared with libGLU
// (libGLU hands its first scaled level to GL unpadded); the padded-row alignments are
// checked for their reads only.
TEST_CASE("mipmap: gluBuild2DMipmaps' box filter reads nothing past an exactly sized image", "[glu][mipmap]") {
  struct Type {
    GLenum type;
    int element_size;
  };
  const Type types[] = {{GL_UNSIGNED_BYTE, 1}, {GL_BYTE, 1}, {GL_UNSIGNED_SHORT, 2}, {GL_SHORT, 2},
                        {GL_UNSIGNED_INT, 4},  {GL_INT, 4},  {GL_FLOAT, 4}};
  std::mt19937 rng(29);
  int compared = 0, read_only = 0;
  for (const Type& t : types)
    for (auto [format, components] : {std::pair{GL_LUMINANCE, 1}, std::pair{GL_RGB, 3}, std::pair{GL_RGBA, 4}})
      for (auto [w, h, max_size] : {std::tuple{1, 5, 0}, std::tuple{2, 3, 0}, std::tuple{4, 7, 0}, std::tuple{16, 21, 0},
                                    std::tuple{64, 3, 0}, std::tuple{8, 100, 0}, std::tuple{37, 21, 0},
                                    std::tuple{5, 300, 16}})
        for (int alignment : {1, 2, 4, 8}) {
          const int group = t.element_size * components;
          const int row = (w * group + alignment - 1) / alignment * alignment;
          const std::size_t bytes = static_cast<std::size_t>(row) * (h - 1) + static_cast<std::size_t>(w) * group;
          const auto random = random_image(bytes, t.type, rng);
          const std::vector<std::uint8_t> image(random.begin(), random.begin() + static_cast<long>(bytes));
          std::vector<std::uint8_t> padded(image);
          padded.resize(bytes + 8192, 0);  // the drift walks up to 19 pixels past
          Recording a, b;
          a.unpack[0] = b.unpack[0] = alignment;
          if (max_size) a.max_texture_size = b.max_texture_size = max_size;
          mgl::glu_test::record_into(&b);
          const GLint eb = mgluBuild2DMipmaps(GL_TEXTURE_2D, 4, w, h, format, t.type, image.data());
          mgl::glu_test::record_into(nullptr);
          INFO("type " << t.type << " format " << format << " " << w << "x" << h << " alignment " << alignment
                        << " max size " << max_size);
          CHECK(eb == 0);
          if (group % alignment != 0) {
            ++read_only;
            continue;
          }
          mgl::glu_test::record_into(&a);
          const GLint ea = gluBuild2DMipmaps(GL_TEXTURE_2D, 4, w, h, format, t.type, padded.data());
          mgl::glu_test::record_into(nullptr);
          CHECK(ea == eb);
          check_same_calls(a, b);
          ++compared;
        }
  std::printf("gluBuild2DMipmaps of exactly sized images: %d compared with libGLU, %d checked for reads only\n",
              compared, read_only);
  CHECK(compared == 448);
  CHECK(read_only == 224);
}

// gluBuild2DMipmapLevels takes sizes that are not powers of two; libGLU then halves its
// row size with each width, so after an odd width above 1 it reads the next level at a
// stride that is not the level's (into the middle of pixels, and past the level: the
// fuzzers found a read 1 byte past the storage of a 6 x 16 RGB GL_UNSIGNED_SHORT
// build). Every level of a uniform image is uniform when each level is read at its
// own stride; at alignment 1 GL reads the levels' rows tightly.
TEST_CASE("mipmap: gluBuild2DMipmapLevels halves odd widths at each level's own stride", "[glu][mipmap]") {
  struct Kind {
    GLenum format, type;
    std::vector<std::uint8_t> group;
  };
  const Kind kinds[] = {{GL_RGB, GL_UNSIGNED_SHORT, {0xE8, 0x03, 0xD0, 0x07, 0xB8, 0x0B}},
                        {GL_RGBA, GL_UNSIGNED_BYTE, {10, 20, 30, 40}},
                        {GL_RGB, GL_UNSIGNED_BYTE, {50, 60, 70}},
                        {GL_LUMINANCE_ALPHA, GL_FLOAT, {0, 0, 0x80, 0x3E, 0, 0, 0x40, 0x3F}}};
  int checked_levels = 0;
  for (const Kind& k : kinds)
    for (auto [w, h] : {std::pair{6, 16}, std::pair{3, 8}, std::pair{7, 4}, std::pair{5, 32}, std::pair{12, 2},
                        std::pair{24, 64}, std::pair{9, 2}, std::pair{100, 128}}) {
      const int g = static_cast<int>(k.group.size());
      std::vector<std::uint8_t> image(static_cast<std::size_t>(w) * h * g);
      for (std::size_t i = 0; i < image.size(); ++i) image[i] = k.group[i % g];
      Recording b;
      b.unpack[0] = 1;
      mgl::glu_test::record_into(&b);
      // libGLU's level count: the larger log2 of a power-of-two side (the other side
      // may be anything).
      const auto exact_log = [](int v) {
        int l = 0;
        while ((1 << l) < v) ++l;
        return (1 << l) == v ? l : -1;
      };
      const int top = std::max(exact_log(w), exact_log(h));
      const GLint rc = mgluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, w, h, k.format, k.type, 0, 0, top, image.data());
      mgl::glu_test::record_into(nullptr);
      INFO("format " << k.format << " type " << k.type << " " << w << "x" << h);
      CHECK(rc == 0);
      int levels = 0;
      for (const auto& c : b.calls) {
        if (std::string(c.name) != "TexImage2D") continue;
        ++levels;
        const std::size_t texels = static_cast<std::size_t>(c.args[3]) * static_cast<std::size_t>(c.args[4]);
        INFO("level " << c.args[1] << ", " << c.args[3] << "x" << c.args[4]);
        REQUIRE(c.data.size() == texels * g);
        bool uniform = true;
        for (std::size_t i = 0; i < c.data.size(); ++i) uniform = uniform && c.data[i] == k.group[i % g];
        CHECK(uniform);
        ++checked_levels;
      }
      CHECK(levels >= 2);
    }
  CHECK(checked_levels > 100);
}

namespace {

int nearest_power(int v) {
  for (int i = 1;; i *= 2, v >>= 1) {
    if (v == 1) return i;
    if (v == 3) return i * 4;
  }
}

// Whether libGLU's 3D build of this volume is defined. It is not where (a) its level
// loop keeps a wider level's image stride once the height is 1 and then halves a
// volume deeper than 1 with it (it reads an image past the level), (b) its packed
// one-row or one-column slices hold more than one output pixel per image pair (they
// read other images, past the volume), or (c) it halves the user's padded rows in a
// volume of 4 or more images (its walk to the next image pair skips the padding twice
// and leaves the image). miniGL walks the volume as the halving means in all three
// (docs/glu.md); the comparison leaves them out.
bool libglu_3d_defined(int w, int h, int d, int fw, int fh, int fd, bool packed, bool padded_user_rows) {
  bool from_user = w == fw && h == fh && d == fd;
  bool stale = false;
  int levels = 0;
  for (int v : {fw, fh, fd}) {
    int l = 0;
    while ((1 << l) < v) ++l;
    if ((1 << l) == v) levels = std::max(levels, l);
  }
  w = fw, h = fh, d = fd;
  for (int level = 0; level < levels; ++level) {
    if (packed && d > 1 && ((h == 1 && w >= 4) || (w == 1 && h >= 4))) return false;
    if (from_user && level == 0) {
      if (!packed && padded_user_rows && d >= 4 && h > 1) return false;
      w = std::max(1, w / 2), h = std::max(1, h / 2), d = std::max(1, d / 2);
      continue;
    }
    if (stale && d > 1) return false;
    if (h > 1) stale = false, h /= 2;
    else if (w > 1) stale = true;
    w = std::max(1, w / 2), d = std::max(1, d / 2);
  }
  return true;
}

}  // namespace

TEST_CASE("mipmap: gluBuild3DMipmaps and gluBuild3DMipmapLevels hand GL libGLU's levels", "[glu][mipmap]") {
  std::mt19937 rng(17);
  const auto bytes = random_image(1 << 16, GL_UNSIGNED_BYTE, rng);
  const auto floats = random_image(1 << 16, GL_FLOAT, rng);
  const struct {
    int w, h, d;
  } sizes[] = {{4, 4, 4}, {8, 4, 2}, {2, 8, 4}, {1, 1, 8}, {1, 4, 4}, {4, 1, 2}, {8, 8, 1}, {16, 2, 1},
               {1, 1, 1}, {2, 2, 2}, {5, 3, 6}, {3, 7, 2}, {6, 1, 5}, {3, 4, 4}, {6, 4, 8}, {7, 9, 1}};
  int compared = 0, calls = 0, undefined = 0;
  for (GLenum type : kTypes) {
    if (type == GL_BITMAP) continue;
    const bool packed = packed3(type) || packed4(type);
    for (GLenum format : {GL_RGBA, GL_BGRA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_COLOR_INDEX}) {
      if (!legal(format, type)) continue;
      if (format == GL_COLOR_INDEX && type != GL_UNSIGNED_BYTE && type != GL_FLOAT) continue;
      for (const auto& sz : sizes)
        for (int variant = 0; variant < 6; ++variant) {
          const auto& data = type == GL_FLOAT ? floats : bytes;
          Recording a, b;
          // libGLU hands its levels to GL unpadded at the unpack alignment and writes
          // scaled ones under the pack alignment: alignment 1 unless rows of every
          // level are 4-byte multiples.
          const bool aligned = (type == GL_FLOAT || type == GL_INT || type == GL_UNSIGNED_INT ||
                                type == GL_UNSIGNED_INT_8_8_8_8 || type == GL_UNSIGNED_INT_8_8_8_8_REV ||
                                type == GL_UNSIGNED_INT_10_10_10_2 || type == GL_UNSIGNED_INT_2_10_10_10_REV) ||
                               ((format == GL_RGBA || format == GL_BGRA) && !packed);
          if (!aligned) a.unpack[0] = b.unpack[0] = a.pack[0] = b.pack[0] = 1;
          bool padded = false;
          if (variant == 2) {
            for (auto* r : {&a, &b}) {
              r->unpack[1] = sz.w + 3, r->unpack[2] = 1, r->unpack[3] = 2;
              r->unpack[6] = 1, r->unpack[7] = sz.h + 2;
            }
            padded = true;
          }
          if (variant == 3) a.max_texture_size = b.max_texture_size = 16;  // 3D maximum 4
          if (variant == 4) a.unpack[5] = b.unpack[5] = 1;                 // swap bytes
          // Pack swap bytes (the scaled level is written swapped); not for floats, whose
          // swapped patterns halve to NaNs with payloads IEEE leaves to operand order.
          if (variant == 5 && type == GL_FLOAT) continue;
          if (variant == 5) a.pack[5] = b.pack[5] = 1;
          const bool levels = variant == 1;
          int fw = sz.w, fh = sz.h, fd = sz.d;
          if (!levels) {
            fw = nearest_power(sz.w), fh = nearest_power(sz.h), fd = nearest_power(sz.d);
            const int m = (variant == 3 ? 16 : 1024) / 4;
            while ((fw > 1 || fh > 1 || fd > 1) &&
                   !(std::max(1, fw / 2) <= m / 2 && std::max(1, fh / 2) <= m / 2 && std::max(1, fd / 2) <= m / 2))
              fw = std::max(1, fw / 2), fh = std::max(1, fh / 2), fd = std::max(1, fd / 2);
          }
          if (!libglu_3d_defined(sz.w, sz.h, sz.d, fw, fh, fd, packed, padded)) {
            ++undefined;
            continue;
          }
          GLint ea, eb;
          mgl::glu_test::record_into(&a);
          if (levels)
            ea = gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, sz.w, sz.h, sz.d, format, type, 1, 1, 3, data.data());
          else
            ea = gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA8, sz.w, sz.h, sz.d, format, type, data.data());
          mgl::glu_test::record_into(&b);
          if (levels)
            eb = mgluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, sz.w, sz.h, sz.d, format, type, 1, 1, 3, data.data());
          else
            eb = mgluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA8, sz.w, sz.h, sz.d, format, type, data.data());
          mgl::glu_test::record_into(nullptr);
          INFO("type " << type << " format " << format << " " << sz.w << "x" << sz.h << "x" << sz.d << " variant "
                       << variant);
          CHECK(ea == eb);
          check_same_calls(a, b);
          ++compared;
          calls += static_cast<int>(a.calls.size());
        }
    }
  }
  std::printf("gluBuild3DMipmaps: %d builds, %d GL calls compared (%d left out where libGLU is undefined)\n",
              compared, calls, undefined);
  CHECK(compared > 1500);
  // Errors: libGLU's codes, nothing handed to GL (the entries that are valid for
  // gluBuild3DMipmaps build from d).
  std::vector<std::uint8_t> d(4096, 3);
  const struct {
    GLsizei w, h, d;
    GLenum f, t;
    GLint user, base, max;
  } bad[] = {{0, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, 0, 0, 1},       {2, 2, -1, GL_RGB, GL_UNSIGNED_BYTE, 0, 0, 1},
             {2, 2, 2, GL_RGB, GL_BITMAP, 0, 0, 1},              {2, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 0, 0, 1},
             {2, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, 0, 0, 1}, {2, 2, 2, GL_RGB, GL_DOUBLE, 0, 0, 1},
             {4, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, 0, 1, 3},       {4, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, 2, 1, 2},
             {3, 5, 7, GL_RGB, GL_UNSIGNED_BYTE, 0, 0, 0}};
  for (const auto& e : bad) {
    Recording ra, rb;
    ra.unpack[0] = rb.unpack[0] = ra.pack[0] = rb.pack[0] = 1;  // RGB levels: rows of 3 bytes
    mgl::glu_test::record_into(&ra);
    const GLint ea = gluBuild3DMipmapLevels(GL_TEXTURE_3D, 4, e.w, e.h, e.d, e.f, e.t, e.user, e.base, e.max, d.data());
    const GLint ea2 = gluBuild3DMipmaps(GL_TEXTURE_3D, 4, e.w, e.h, e.d, e.f, e.t, d.data());
    mgl::glu_test::record_into(&rb);
    const GLint eb = mgluBuild3DMipmapLevels(GL_TEXTURE_3D, 4, e.w, e.h, e.d, e.f, e.t, e.user, e.base, e.max, d.data());
    const GLint eb2 = mgluBuild3DMipmaps(GL_TEXTURE_3D, 4, e.w, e.h, e.d, e.f, e.t, d.data());
    mgl::glu_test::record_into(nullptr);
    INFO(e.w << "x" << e.h << "x" << e.d << " format " << e.f << " type " << e.t);
    CHECK(ea == eb);
    CHECK(ea2 == eb2);
    if (ea != 0) CHECK(rb.calls.empty() == ra.calls.empty());
  }
  CHECK(mgluBuild3DMipmaps(GL_TEXTURE_3D, 4, 2, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, nullptr) == GLU_INVALID_VALUE);
  // Sizes libGLU cannot fit (a rounding past INT_MAX, on which it loops for ever) or
  // allocate: the proxy walks down to what fits, or the volume is refused.
  Recording r;
  mgl::glu_test::record_into(&r);
  CHECK(mgluBuild3DMipmaps(GL_TEXTURE_3D, 4, 0x7fffffff, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, d.data()) ==
        GLU_OUT_OF_MEMORY);
  CHECK(mgluBuild3DMipmapLevels(GL_TEXTURE_3D, 4, 1 << 20, 1 << 20, 1 << 20, GL_RGBA, GL_FLOAT, 0, 0, 20,
                                d.data()) == GLU_OUT_OF_MEMORY);
  mgl::glu_test::record_into(nullptr);
}
