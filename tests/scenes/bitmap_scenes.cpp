// The raster position and glBitmap (GL 1.5 § 2.13, § 3.7) against Mesa: raster
// positions transformed, clipped and queried (recorded values), glWindowPos, and bitmaps
// drawn at them under the unpack state and per-fragment operations, with their advance.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <vector>

namespace {

void record_raster(const mgl::harness::SceneParams& p) {
  GLfloat v[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
  for (GLfloat x : v) record(p, x);
  glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
  for (GLfloat x : v) record(p, x);
  glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
  for (GLfloat x : v) record(p, x);
  GLboolean valid = GL_FALSE;
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  record(p, valid);
  GLfloat d = 0;
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
  record(p, d);
}

// A 19x13 glyph-like pattern, rows of 3 bytes (alignment 1).
const GLubyte kGlyph[13 * 3] = {0xFF, 0xFF, 0xE0, 0x80, 0x00, 0x20, 0xBF, 0xFF, 0xA0, 0xA0, 0x00, 0xA0, 0xAF, 0xFE,
                                0xA0, 0xA8, 0x02, 0xA0, 0xAB, 0xFA, 0xA0, 0xA8, 0x02, 0xA0, 0xAF, 0xFE, 0xA0, 0xA0,
                                0x00, 0xA0, 0xBF, 0xFF, 0xA0, 0x80, 0x00, 0x20, 0xFF, 0xFF, 0xE0};

}  // namespace

MGL_SCENE(raster_pos_queries, "glRasterPos under perspective, rotation and user planes, glWindowPos: the CURRENT_RASTER_* values") {
  glViewport(3, 5, p.width - 7, p.height - 9);
  glDepthRange(0.1, 0.9);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.2, -0.8, 0.9, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.2f, -0.1f, -5.0f);
  glRotatef(33.0f, 0.3f, 1.0f, 0.2f);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glScalef(2.0f, 0.5f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  Rng rng(p.seed);
  for (int i = 0; i < 40; ++i) {
    glColor4f(rng.range(-0.5f, 1.5f), rng.uniform(), rng.uniform(), rng.uniform());
    glTexCoord4f(rng.uniform(), rng.uniform(), rng.uniform(), 1.0f);
    switch (i % 4) {
      case 0: glRasterPos3f(rng.range(-4, 4), rng.range(-4, 4), rng.range(-4, 4)); break;
      case 1: glRasterPos2i(rng.below(5) - 2, rng.below(5) - 2); break;
      case 2: glRasterPos4f(rng.range(-2, 2), rng.range(-2, 2), rng.range(-2, 2), rng.range(0.5f, 2.0f)); break;
      default: glWindowPos3f(rng.range(-10, 300), rng.range(-10, 300), rng.range(-0.5f, 1.5f)); break;
    }
    record_raster(p);
  }
  // A user clip plane invalidates positions behind it.
  const GLdouble plane[4] = {1.0, 0.0, 0.0, 0.0};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glRasterPos3f(-0.5f, 0.0f, 0.0f);
  record_raster(p);
  glRasterPos3f(0.5f, 0.0f, 0.0f);
  record_raster(p);
  glDisable(GL_CLIP_PLANE0);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDepthRange(0.0, 1.0);
  // Something to see: the window with the last raster colour.
  glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

MGL_SCENE(bitmap_text, "glBitmap runs of glyphs advancing the raster position, under unpack settings, depth, blend and alpha tests") {
  glViewport(0, 0, p.width, p.height);
  pixel_projection(p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Rng rng(p.seed);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // A depth-tested backdrop the bitmaps are tested against.
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.2f, 0.5f);
  glVertex3f(0, 0, 0.0f);
  glVertex3f(float(p.width), 0, 0.0f);
  glColor3f(0.5f, 0.2f, 0.2f);
  glVertex3f(float(p.width), float(p.height), 0.0f);
  glVertex3f(0, float(p.height), 0.0f);
  glEnd();
  for (int line = 0; line < 12; ++line) {
    glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
    // Raster positions at fractional and off-window places; depths in front and behind.
    glRasterPos3f(rng.range(-30.0f, float(p.width) - 20.0f), rng.range(-8.0f, float(p.height)), rng.range(-0.9f, 0.9f));
    switch (line % 4) {
      case 1: glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); break;
      case 2: glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GREATER, 0.5f); break;
      case 3: glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3); break;
      default: break;
    }
    for (int c = 0; c < 14; ++c)
      glBitmap(19 - (line % 4 == 3 ? 3 : 0), 13, rng.range(-2.0f, 2.0f), rng.range(-2.0f, 2.0f),
               rng.range(14.0f, 22.0f), rng.range(-1.0f, 1.0f), kGlyph);
    // Mesa batches bitmaps (st_cb_bitmap.c's cache) and draws the batch with the state
    // validated when it is flushed: the next glBitmap's, not this one's. glFlush draws it
    // now, so the comparison sees § 3.7's state (expected-differences.txt has the rest).
    glFlush();
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  }
  // Mesa's 1e-4 before the floor: a position just below a pixel edge counts as on it.
  glDisable(GL_DEPTH_TEST);
  glColor3f(1.0f, 0.5f, 0.0f);
  glWindowPos2f(40.99995f, 10.99995f);
  glBitmap(19, 13, 0.0f, 0.0f, 0.0f, 0.0f, kGlyph);
  glWindowPos2f(70.5f, 10.49f);
  glBitmap(19, 13, 0.25f, -0.25f, 0.0f, 0.0f, kGlyph);
  glEnable(GL_DEPTH_TEST);
  // A bitmap at an invalid raster position draws nothing and does not move it.
  glRasterPos3f(10.0f, 10.0f, 5.0f);
  glBitmap(19, 13, 0, 0, 100, 100, kGlyph);
  // glWindowPos, then a bitmap under the scissor, in a display list with the unpack
  // state of its compilation.
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_SCISSOR_TEST);
  glScissor(p.width / 4, 0, p.width / 2, p.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const GLubyte four[13 * 4] = {0xF0, 0x0F, 0xAA, 0x55, 0x0F, 0xF0, 0x55, 0xAA, 0xFF, 0xFF, 0xFF, 0xFF, 0x81, 0x42,
                                0x24, 0x18, 0x18, 0x24, 0x42, 0x81, 0xF0, 0x0F, 0xAA, 0x55, 0x0F, 0xF0, 0x55, 0xAA,
                                0xFF, 0x00, 0xFF, 0x00, 0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81, 0x01, 0x02,
                                0x04, 0x08, 0x10, 0x20, 0x40, 0x80, 0xCC, 0x33, 0xCC, 0x33};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBitmap(30, 13, 0.5f, 0.5f, 25.0f, 3.0f, four);
  glEndList();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor3f(1.0f, 1.0f, 0.0f);
  glWindowPos2i(-5, p.height / 2);
  for (int i = 0; i < 12; ++i) glCallList(list);
  glDeleteLists(list, 1);
  glDisable(GL_SCISSOR_TEST);
  GLfloat pos[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  for (GLfloat v : pos) record(p, v);
}

// glBitmap with a texture enabled (the random-state scenes' group of every feature):
// GL 1.5 section 3.7 gives each bitmap fragment the raster position's texture
// coordinates, so a 2x2 texture under GL_REPLACE paints every bitmap in the one texel at
// the raster position's (0.25, 0.25), or (0.75, 0.75) with seed 2, as Mesa does.
MGL_SCENE(bitmap_textured, "glBitmap with GL_TEXTURE_2D enabled (GL_REPLACE, a 2x2 texture)") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  const GLuint tex = bind_quad_texture(GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  std::vector<GLubyte> bits(4 * 32, 0xFF);  // a solid 32x32 bitmap
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexCoord2f(p.seed == 2 ? 0.75f : 0.25f, p.seed == 2 ? 0.75f : 0.25f);
  glRasterPos2f(0.2f * static_cast<float>(p.width), 0.2f * static_cast<float>(p.height));
  for (int i = 0; i < 4; ++i) glBitmap(32, 32, 0.0f, 0.0f, 40.0f, 0.0f, bits.data());
  glFlush();
  glDisable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glDeleteTextures(1, &tex);
}

MGL_SCENE(bitmap_fog, "glBitmap and glDrawPixels under every fog mode, at raster positions of several eye distances and fog coordinates, plain and textured") {
  clear_to(0.1f, 0.1f, 0.15f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, double(p.width), 0.0, double(p.height), 0.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLfloat fog_color[4] = {0.2f, 0.9f, 0.4f, 1.0f};
  glFogfv(GL_FOG_COLOR, fog_color);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  Rng rng(p.seed);
  std::vector<GLubyte> img(12 * 10 * 4);
  for (auto& b : img) b = static_cast<GLubyte>(rng.below(256));
  const GLuint tex = bind_quad_texture(GL_MODULATE);
  glEnable(GL_FOG);
  // LINEAR with the start beyond the end and with a start below 0 (where a fog
  // coordinate of 0 is fogged), then inside [0, 1]; EXP and EXP2 dense enough that eye
  // distances of 1 to 8 fog visibly.
  struct Fog {
    GLenum mode;
    float start, end, density;
  };
  const Fog fogs[] = {{GL_LINEAR, 0.5f, 0.25f, 1.0f}, {GL_LINEAR, -2.0f, 6.0f, 1.0f}, {GL_LINEAR, 0.0f, 9.0f, 1.0f},
                      {GL_EXP, 0.0f, 1.0f, 0.3f},     {GL_EXP2, 0.0f, 1.0f, 0.25f}};
  int row = 0;
  for (const Fog& f : fogs) {
    glFogi(GL_FOG_MODE, f.mode);
    glFogf(GL_FOG_START, f.start);
    glFogf(GL_FOG_END, f.end);
    glFogf(GL_FOG_DENSITY, f.density);
    for (int k = 0; k < 8; ++k) {
      // Eye distances 1..8 (glRasterPos), glFogCoord as the source (k = 6) and glWindowPos (k = 7).
      glFogi(GL_FOG_COORDINATE_SOURCE, k == 6 ? GL_FOG_COORDINATE : GL_FRAGMENT_DEPTH);
      glFogCoordf(2.5f);
      if (k % 2) glEnable(GL_TEXTURE_2D);
      glColor4f(0.3f + 0.08f * float(k), 0.2f, 0.9f - 0.1f * float(k), 1.0f);
      glTexCoord2f(k % 4 < 2 ? 0.25f : 0.75f, k < 4 ? 0.25f : 0.75f);
      const float x = 4.0f + 30.0f * float(k), y = 4.0f + 26.0f * float(row);
      if (k == 7)
        glWindowPos3f(x, y, 0.3f);
      else
        glRasterPos3f(x, y, -1.0f - float(k));
      glBitmap(19, 13, 0.0f, 0.0f, 0.0f, 13.0f, kGlyph);
      glFlush();  // Mesa draws its cached bitmaps at a flush, under the state then
      glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
      glDisable(GL_TEXTURE_2D);
    }
    ++row;
  }
  glDisable(GL_FOG);
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
  glDeleteTextures(1, &tex);
}
