// GLUT's bitmap fonts against freeglut's own tables: Debian's libglut exports them
// (fgFontFixed8x13, ...), so this compares each of the 7 x 256 glyphs made at build time
// from the X fonts with freeglut's, byte for byte, and glutBitmapWidth / Height / Length
// with the tables. The glyphs in which the X fonts Debian ships differ from those freeglut
// captured (mostly 8x13's and 9x15's redrawn letters) are listed: any other difference,
// or one of these going away, fails.
#include <GL/freeglut.h>

#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <set>
#include <string>

namespace {
struct BitmapFont {
  int height, yorig;
  const unsigned char *const *chars;
};
#include "bitmap_fonts.inc"

struct FreeglutFont { // fg_internal.h's SFG_Font
  const char *name;
  int quantity, height;
  const unsigned char **characters;
  float xorig, yorig;
};
} // namespace

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  void *lib = dlopen(FREEGLUT_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    std::printf("check_fonts: cannot open Debian's libglut (%s): %s\n", FREEGLUT_LIBRARY, dlerror());
    return 1;
  }
  struct Case {
    const char *symbol;
    const BitmapFont &ours;
    void *handle;
    std::set<int> differing;
  } cases[] = {
      {"fgFontFixed8x13", fixed8x13, GLUT_BITMAP_8_BY_13,
       {39, 42, 45, 66, 68, 96, 168, 207, 214, 217, 224, 225, 226, 227, 228, 232, 233, 234,
        235, 236, 237, 238, 239, 241, 242, 243, 244, 245, 246, 249, 250, 251, 252, 253, 255}},
      {"fgFontFixed9x15", fixed9x15, GLUT_BITMAP_9_BY_15, {36, 39, 42, 55, 66, 68, 69, 70, 96, 208}},
      {"fgFontTimesRoman10", times_roman10, GLUT_BITMAP_TIMES_ROMAN_10, {0, 96}},
      {"fgFontTimesRoman24", times_roman24, GLUT_BITMAP_TIMES_ROMAN_24, {0, 39, 47, 96}},
      {"fgFontHelvetica10", helvetica10, GLUT_BITMAP_HELVETICA_10, {0, 96, 239}},
      {"fgFontHelvetica12", helvetica12, GLUT_BITMAP_HELVETICA_12, {0, 102}},
      {"fgFontHelvetica18", helvetica18, GLUT_BITMAP_HELVETICA_18, {0, 239}},
  };
  int failures = 0, total_same = 0;
  for (const Case &c : cases) {
    auto *ref = static_cast<const FreeglutFont *>(dlsym(lib, c.symbol));
    if (!ref) {
      std::printf("%s: not exported by libglut\n", c.symbol);
      return 1;
    }
    if (ref->height != c.ours.height || ref->yorig != c.ours.yorig || glutBitmapHeight(c.handle) != ref->height) {
      std::printf("%s: height %d yorig %d, freeglut %d %g\n", c.symbol, c.ours.height, c.ours.yorig, ref->height,
                  ref->yorig);
      ++failures;
    }
    std::set<int> differing;
    std::string line;
    for (int ch = 0; ch < 256; ++ch) {
      const unsigned char *a = c.ours.chars[ch], *b = ref->characters[ch];
      size_t size = 1 + static_cast<size_t>(ref->height) * ((b[0] + 7) / 8);
      if (a[0] != b[0] || std::memcmp(a, b, size) != 0)
        differing.insert(ch);
      if (ch >= 32 && ch < 127 && ch != '\n')
        line += static_cast<char>(ch);
    }
    // Widths through the API for the characters that agree; lengths over a line of them.
    int expected_length = 0;
    for (int ch = 1; ch < 256; ++ch)
      if (!differing.count(ch)) {
        if (glutBitmapWidth(c.handle, ch) != ref->characters[ch][0]) {
          std::printf("%s: glutBitmapWidth(%d) = %d, freeglut %d\n", c.symbol, ch, glutBitmapWidth(c.handle, ch),
                      ref->characters[ch][0]);
          ++failures;
        }
      }
    std::string text = "GLUT\nbitmap text";
    for (unsigned char ch : std::string("bitmap text"))
      expected_length += ref->characters[ch][0];
    if (glutBitmapLength(c.handle, reinterpret_cast<const unsigned char *>(text.c_str())) != expected_length) {
      std::printf("%s: glutBitmapLength = %d, expected %d\n", c.symbol,
                  glutBitmapLength(c.handle, reinterpret_cast<const unsigned char *>(text.c_str())), expected_length);
      ++failures;
    }
    if (differing != c.differing) {
      std::printf("%s: the glyphs that differ from freeglut's are not the listed ones:", c.symbol);
      for (int ch : differing)
        std::printf(" %d", ch);
      std::printf("\n");
      ++failures;
    }
    total_same += 256 - static_cast<int>(differing.size());
    std::printf("%s: %zu of 256 glyphs differ from freeglut's (listed)\n", c.symbol, differing.size());
  }
  std::printf("check_fonts: %d of %d glyphs identical to freeglut's; %s\n", total_same, 7 * 256,
              failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
