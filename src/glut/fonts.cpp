// GLUT's fonts, drawn as freeglut draws them. Bitmap fonts: one glBitmap per character,
// the cell of the character's advance and the font's height, with GLUT's own unpack state
// for the call; the glyphs are made at build time from the X fonts GLUT's fonts came from
// (gen_bitmap_fonts.py). Stroke fonts: one GL_LINE_STRIP per stroke in the modelview
// space, then a translation by the advance; the Hershey-derived glyphs exist in no other
// Debian package, so they are freeglut's tables (gen_stroke_fonts.c). The test
// tests/glut/programs/check_fonts.cpp compares both with freeglut's tables.
#include "glut_internal.hpp"

namespace miniglut {
namespace {

struct BitmapFont {
  int height, yorig;
  const unsigned char *const *chars; // [0]: advance width, then height rows, bottom first
};
#include "bitmap_fonts.inc"

#include "stroke_fonts.inc"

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

const StrokeFont *stroke_font_of(void *id) {
  if (id == GLUT_STROKE_ROMAN) return &stroke_roman;
  if (id == GLUT_STROKE_MONO_ROMAN) return &stroke_mono_roman;
  return nullptr;
}

const StrokeFont *require_stroke_font(void *id, const char *function) {
  require_init(function);
  const StrokeFont *f = stroke_font_of(id);
  if (!f)
    warning("%s: stroke font %p not found. Make sure you're not passing a bitmap font.", function, id);
  return f;
}

// The character, or null for codes the font lacks (freeglut draws nothing for them).
const StrokeChar *stroke_char(const StrokeFont &f, int c) {
  if (c < 0 || c >= f.quantity || f.chars[c].strips < 0)
    return nullptr;
  return &f.chars[c];
}

void draw_strokes(const StrokeFont &f, const StrokeChar &c, bool join_dots) {
  for (int k = 0; k < c.strips; ++k) {
    const StrokeStrip &strip = f.strips[c.first + k];
    const StrokeVertex *v = f.vertices + strip.first;
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j < strip.count; ++j)
      glVertex2f(v[j].x, v[j].y);
    glEnd();
    if (join_dots) {
      glBegin(GL_POINTS);
      for (int j = 0; j < strip.count; ++j)
        glVertex2f(v[j].x, v[j].y);
      glEnd();
    }
  }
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
MGLUT_API void *mglutStrokeRoman = nullptr;
MGLUT_API void *mglutStrokeMonoRoman = nullptr;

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

void glutStrokeCharacter(void *id, int character) {
  const StrokeFont *f = require_stroke_font(id, "glutStrokeCharacter");
  const StrokeChar *c = f ? stroke_char(*f, character) : nullptr;
  if (!c)
    return;
  draw_strokes(*f, *c, state().stroke_join_dots);
  glTranslatef(c->right, 0.0f, 0.0f);
}

// As freeglut: a newline moves back by the line's length and down by the height; join
// dots are not drawn here (freeglut draws them only per character).
void glutStrokeString(void *id, const unsigned char *string) {
  const StrokeFont *f = require_stroke_font(id, "glutStrokeString");
  if (!f || !string)
    return;
  float length = 0.0f;
  for (; *string; ++string) {
    if (*string >= f->quantity)
      continue;
    if (*string == '\n') {
      glTranslatef(-length, -f->height, 0.0f);
      length = 0.0f;
    } else if (const StrokeChar *c = stroke_char(*f, *string)) {
      draw_strokes(*f, *c, false);
      length += c->right;
      glTranslatef(c->right, 0.0f, 0.0f);
    }
  }
}

GLfloat glutStrokeWidthf(void *id, int character) {
  const StrokeFont *f = require_stroke_font(id, "glutStrokeWidth");
  const StrokeChar *c = f ? stroke_char(*f, character) : nullptr;
  return c ? c->right : 0.0f;
}

int glutStrokeWidth(void *id, int character) { return static_cast<int>(glutStrokeWidthf(id, character) + 0.5f); }

GLfloat glutStrokeLengthf(void *id, const unsigned char *string) {
  const StrokeFont *f = require_stroke_font(id, "glutStrokeLength");
  if (!f || !string)
    return 0.0f;
  float longest = 0.0f, line = 0.0f;
  for (; *string; ++string) {
    if (*string >= f->quantity)
      continue;
    if (*string == '\n') {
      longest = line > longest ? line : longest;
      line = 0.0f;
    } else if (const StrokeChar *c = stroke_char(*f, *string)) {
      line += c->right;
    }
  }
  return line > longest ? line : longest;
}

int glutStrokeLength(void *id, const unsigned char *string) {
  return static_cast<int>(glutStrokeLengthf(id, string) + 0.5f);
}

GLfloat glutStrokeHeight(void *id) {
  const StrokeFont *f = require_stroke_font(id, "glutStrokeHeight");
  return f ? f->height : 0.0f;
}

} // extern "C"
