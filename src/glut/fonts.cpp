// GLUT's bitmap fonts, drawn as freeglut draws them: one glBitmap per character, the cell
// of the character's advance and the font's height, with GLUT's own unpack state for the
// call. The glyphs are made at build time from the X fonts GLUT's fonts came from
// (gen_bitmap_fonts.py; tests/glut/check_fonts.c compares them with freeglut's tables).
#include "glut_internal.hpp"

namespace miniglut {
namespace {

struct BitmapFont {
  int height, yorig;
  const unsigned char *const *chars; // [0]: advance width, then height rows, bottom first
};
#include "bitmap_fonts.inc"

const BitmapFont *font_of(void *id) {
  if (id == GLUT_BITMAP_8_BY_13) return &fixed8x13;
  if (id == GLUT_BITMAP_9_BY_15) return &fixed9x15;
  if (id == GLUT_BITMAP_TIMES_ROMAN_10) return &times_roman10;
  if (id == GLUT_BITMAP_TIMES_ROMAN_24) return &times_roman24;
  if (id == GLUT_BITMAP_HELVETICA_10) return &helvetica10;
  if (id == GLUT_BITMAP_HELVETICA_12) return &helvetica12;
  if (id == GLUT_BITMAP_HELVETICA_18) return &helvetica18;
  return nullptr;
}

const BitmapFont *require_font(void *id, const char *function) {
  require_init(function);
  const BitmapFont *f = font_of(id);
  if (!f)
    warning("%s: bitmap font %p not found. Make sure you're not passing a stroke font.", function, id);
  return f;
}

// The unpack state glBitmap reads, set as GLUT needs it and restored after.
struct GlyphUnpack {
  GlyphUnpack() {
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  ~GlyphUnpack() { glPopClientAttrib(); }
};

void draw(const BitmapFont &f, unsigned char c) {
  const unsigned char *face = f.chars[c];
  glBitmap(face[0], f.height, 0.0f, static_cast<GLfloat>(f.yorig), static_cast<GLfloat>(face[0]), 0.0f, face + 1);
}

} // namespace
} // namespace miniglut

using namespace miniglut;

extern "C" {

// The font handles: only their addresses matter.
MGLUT_API void *mglutBitmap8By13 = nullptr;
MGLUT_API void *mglutBitmap9By15 = nullptr;
MGLUT_API void *mglutBitmapTimesRoman10 = nullptr;
MGLUT_API void *mglutBitmapTimesRoman24 = nullptr;
MGLUT_API void *mglutBitmapHelvetica10 = nullptr;
MGLUT_API void *mglutBitmapHelvetica12 = nullptr;
MGLUT_API void *mglutBitmapHelvetica18 = nullptr;

void glutBitmapCharacter(void *id, int character) {
  const BitmapFont *f = require_font(id, "glutBitmapCharacter");
  if (!f || character < 1 || character > 255)
    return;
  GlyphUnpack unpack;
  draw(*f, static_cast<unsigned char>(character));
}

void glutBitmapString(void *id, const unsigned char *string) {
  const BitmapFont *f = require_font(id, "glutBitmapString");
  if (!f || !string || !*string)
    return;
  GlyphUnpack unpack;
  float x = 0.0f;
  for (; *string; ++string) {
    if (*string == '\n') { // back to the line's start, one line down
      glBitmap(0, 0, 0.0f, 0.0f, -x, static_cast<GLfloat>(-f->height), nullptr);
      x = 0.0f;
    } else {
      draw(*f, *string);
      x += static_cast<float>(f->chars[*string][0]);
    }
  }
}

int glutBitmapWidth(void *id, int character) {
  const BitmapFont *f = require_font(id, "glutBitmapWidth");
  if (!f || character < 0 || character > 255)
    return 0;
  return f->chars[character][0];
}

int glutBitmapLength(void *id, const unsigned char *string) {
  const BitmapFont *f = require_font(id, "glutBitmapLength");
  if (!f || !string)
    return 0;
  int longest = 0, line = 0;
  for (; *string; ++string) {
    if (*string == '\n') {
      longest = line > longest ? line : longest;
      line = 0;
    } else {
      line += f->chars[*string][0];
    }
  }
  return line > longest ? line : longest;
}

int glutBitmapHeight(void *id) {
  const BitmapFont *f = require_font(id, "glutBitmapHeight");
  return f ? f->height : 0;
}

} // extern "C"
