// GLUT's fonts against freeglut's own tables: Debian's libglut exports them
// (fgFontFixed8x13, ..., fgStrokeRoman), so this compares each of the 7 x 256 glyphs made
// at build time from the X fonts with freeglut's, byte for byte, and glutBitmapWidth /
// Height / Length with the tables; and both stroke fonts, stroke by stroke and vertex by
// vertex, with glutStrokeWidth(f) / Length(f) / Height. The glyphs in which the X fonts Debian ships differ from those freeglut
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
#include "stroke_fonts.inc"

struct FreeglutFont { // fg_internal.h's SFG_Font
  const char *name;
  int quantity, height;
  const unsigned char **characters;
  float xorig, yorig;
};

// fg_internal.h's SFG_StrokeVertex, SFG_StrokeStrip, SFG_StrokeChar, SFG_StrokeFont.
struct FreeglutVertex {
  float x, y;
};
struct FreeglutStrip {
  int number;
  const FreeglutVertex *vertices;
};
struct FreeglutStrokeChar {
  float right;
  int number;
  const FreeglutStrip *strips;
};
struct FreeglutStrokeFont {
  const char *name;
  int quantity;
  float height;
  const FreeglutStrokeChar **characters;
};

// Counts the differences between miniglut's stroke font `handle` and freeglut's `ref`:
// what the API reports, then the tables glutStrokeCharacter draws, stroke by stroke.
int compare_stroke_font(const char *symbol, void *handle, const FreeglutStrokeFont &ref, int &vertices) {
  int failures = 0;
  if (glutStrokeHeight(handle) != ref.height) {
    std::printf("%s: glutStrokeHeight = %g, freeglut %g\n", symbol, glutStrokeHeight(handle), ref.height);
    ++failures;
  }
  std::string all;
  float longest = 0.0f;
  for (int ch = 0; ch < 256; ++ch) {
    const FreeglutStrokeChar *c = ch < ref.quantity ? ref.characters[ch] : nullptr;
    const float right = c ? c->right : 0.0f;
    if (glutStrokeWidthf(handle, ch) != right || glutStrokeWidth(handle, ch) != static_cast<int>(right + 0.5f)) {
      std::printf("%s: glutStrokeWidthf(%d) = %g, freeglut %g\n", symbol, ch, glutStrokeWidthf(handle, ch), right);
      ++failures;
    }
    if (ch >= 32 && ch < 127) {
      all += static_cast<char>(ch);
      longest += right;
    }
  }
  const unsigned char *text = reinterpret_cast<const unsigned char *>(all.c_str());
  if (glutStrokeLengthf(handle, text) != longest) {
    std::printf("%s: glutStrokeLengthf = %g, freeglut's table %g\n", symbol, glutStrokeLengthf(handle, text), longest);
    ++failures;
  }
  const StrokeFont &ours = handle == GLUT_STROKE_ROMAN ? stroke_roman : stroke_mono_roman;
  if (ours.quantity != ref.quantity) {
    std::printf("%s: %d characters, freeglut %d\n", symbol, ours.quantity, ref.quantity);
    return failures + 1;
  }
  for (int ch = 0; ch < ref.quantity; ++ch) {
    const FreeglutStrokeChar *c = ref.characters[ch];
    const StrokeChar &o = ours.chars[ch];
    if (!c) {
      if (o.strips != -1) {
        std::printf("%s: character %d exists here, not in freeglut\n", symbol, ch);
        ++failures;
      }
      continue;
    }
    bool same = o.strips == c->number && o.right == c->right;
    for (int k = 0; same && k < c->number; ++k) {
      const StrokeStrip &strip = ours.strips[o.first + k];
      same = strip.count == c->strips[k].number;
      for (int j = 0; same && j < strip.count; ++j) {
        const StrokeVertex &v = ours.vertices[strip.first + j];
        same = v.x == c->strips[k].vertices[j].x && v.y == c->strips[k].vertices[j].y;
        ++vertices;
      }
    }
    if (!same) {
      std::printf("%s: character %d differs from freeglut's\n", symbol, ch);
      ++failures;
    }
  }
  return failures;
}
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
  int stroke_vertices = 0;
  for (auto [symbol, handle] : {std::pair<const char *, void *>{"fgStrokeRoman", GLUT_STROKE_ROMAN},
                                {"fgStrokeMonoRoman", GLUT_STROKE_MONO_ROMAN}}) {
    auto *ref = static_cast<const FreeglutStrokeFont *>(dlsym(lib, symbol));
    if (!ref) {
      std::printf("%s: not exported by libglut\n", symbol);
      return 1;
    }
    failures += compare_stroke_font(symbol, handle, *ref, stroke_vertices);
  }
  std::printf("check_fonts: %d of %d glyphs identical to freeglut's, stroke fonts compared (%d vertices); %s\n",
              total_same, 7 * 256, stroke_vertices, failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
