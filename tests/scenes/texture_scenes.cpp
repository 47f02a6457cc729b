// Textured rendering (GL 1.5 § 3.8) and fog (§ 3.10) against llvmpipe: the samplers'
// filters and wrap modes magnified and minified, mipmapped minification on receding
// planes, the texture environments and combiners over every base format, multitexture,
// the colour sum after texturing, and every fog mode with each coordinate source.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <cstdint>
#include <iterator>
#include <vector>

namespace {

// The image formats a scene's seed picks from: the 8-bit sampler's (unorm, at most 8
// bits per channel) and the float sampler's (wider channels).
struct UploadFormat {
  GLint internal;
  GLenum format, type;
};
constexpr UploadFormat kFormats[] = {
    {GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE},           {GL_RGB, GL_RGB, GL_UNSIGNED_BYTE},
    {GL_LUMINANCE, GL_LUMINANCE, GL_UNSIGNED_BYTE}, {GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE},
    {GL_INTENSITY, GL_LUMINANCE, GL_UNSIGNED_BYTE}, {GL_ALPHA, GL_ALPHA, GL_UNSIGNED_BYTE},
    {GL_RGB5, GL_RGB, GL_UNSIGNED_BYTE},            {GL_RGBA4, GL_RGBA, GL_UNSIGNED_BYTE},
    {GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT},         {GL_LUMINANCE16, GL_LUMINANCE, GL_UNSIGNED_SHORT},
    {GL_RGB10_A2, GL_RGBA, GL_UNSIGNED_SHORT},       {GL_R3_G3_B2, GL_RGB, GL_UNSIGNED_BYTE},
};

// Random texels, 4 components per texel of `type` (the scenes upload RGBA-sized data
// and let the format pick the components).
void upload_random(Rng& rng, GLenum target, GLint level, const UploadFormat& f, int w, int h) {
  if (f.type == GL_UNSIGNED_SHORT) {
    std::vector<GLushort> t(static_cast<std::size_t>(w * h * 4));
    for (GLushort& v : t) v = static_cast<GLushort>(rng.below(65536));
    glTexImage2D(target, level, f.internal, w, h, 0, f.format, f.type, t.data());
  } else {
    std::vector<GLubyte> t(static_cast<std::size_t>(w * h * 4));
    for (GLubyte& v : t) v = static_cast<GLubyte>(rng.below(256));
    glTexImage2D(target, level, f.internal, w, h, 0, f.format, f.type, t.data());
  }
}

constexpr GLenum kWraps[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};

void textured_quad(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1) {
  glBegin(GL_QUADS);
  glTexCoord2f(s0, t0);
  glVertex2f(x0, y0);
  glTexCoord2f(s1, t0);
  glVertex2f(x1, y0);
  glTexCoord2f(s1, t1);
  glVertex2f(x1, y1);
  glTexCoord2f(s0, t1);
  glVertex2f(x0, y1);
  glEnd();
}

}  // namespace

// Every wrap mode by NEAREST and LINEAR, magnified (top rows) and minified without
// mipmaps (bottom rows), on an 8x8 (or 16x4) random texture of the seed's format, REPLACE.
// Columns: the five wrap modes; rows: magnified NEAREST, LINEAR, minified NEAREST, LINEAR.
MGL_SCENE(texture_filter_wrap, "Every wrap mode by NEAREST and LINEAR filters, magnified and minified") {
  glViewport(0, 0, p.width, p.height);
  pixel_projection(p.width, p.height);
  glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Rng rng(p.seed);
  const UploadFormat& f = kFormats[p.seed % std::size(kFormats)];
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const int tw = p.seed % 2 ? 8 : 16, th = p.seed % 2 ? 8 : 4;
  upload_random(rng, GL_TEXTURE_2D, 0, f, tw, th);
  const GLfloat border[4] = {0.9f, 0.25f, 0.6f, 0.7f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  const float cw = static_cast<float>(p.width) / 5.0f, ch = static_cast<float>(p.height) / 4.0f;
  for (int row = 0; row < 4; ++row) {
    const GLenum filter = row % 2 ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    for (int col = 0; col < 5; ++col) {
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, kWraps[col]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, kWraps[(col + row) % 5]);
      const float x0 = col * cw + 1.0f, y0 = row * ch + 1.0f, x1 = (col + 1) * cw - 1.0f, y1 = (row + 1) * ch - 1.0f;
      if (row < 2) {
        // Magnified: a little outside [0, 1] on every side, at a random offset.
        const float o = rng.range(-0.3f, 0.3f);
        textured_quad(x0, y0, x1, y1, -0.35f + o, -0.3f - o, 1.4f + o, 1.33f - o);
      } else {
        // Minified: several repetitions in a cell.
        const float o = rng.range(-2.0f, 2.0f);
        textured_quad(x0, y0, x1, y1, o - 3.0f, -2.5f - o, o + 4.0f, 3.7f - o);
      }
    }
  }
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &tex);
}

namespace {

// A mipmapped 64x64 (or 32x128 / 128x16 by seed) texture of random levels, each level
// its own random texels so that a level chosen differently shows.
void mipmapped_texture(Rng& rng, const UploadFormat& f, int w, int h) {
  for (int level = 0;; ++level) {
    upload_random(rng, GL_TEXTURE_2D, level, f, w, h);
    if (w == 1 && h == 1) break;
    w = w > 1 ? w / 2 : 1;
    h = h > 1 ? h / 2 : 1;
  }
}

constexpr GLenum kMinFilters[] = {GL_NEAREST,
                                  GL_LINEAR,
                                  GL_NEAREST_MIPMAP_NEAREST,
                                  GL_LINEAR_MIPMAP_NEAREST,
                                  GL_NEAREST_MIPMAP_LINEAR,
                                  GL_LINEAR_MIPMAP_LINEAR};

// A new bound 2D texture, mipmapped, of the seed's size: square, tall or wide.
GLuint mipmapped_texture_by_seed(Rng& rng, const UploadFormat& f, int seed) {
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const int sizes[][2] = {{64, 64}, {32, 128}, {128, 16}};
  const int* size = sizes[seed % 3];
  mipmapped_texture(rng, f, size[0], size[1]);
  return tex;
}

}  // namespace

// Receding planes under a perspective projection, one per minification filter (the
// magnification filter alternating), mipmapped; odd seeds add LOD bias, MIN/MAX_LOD and
// BASE/MAX_LEVEL. The LOD is llvmpipe's per 2x2 quad, so every window size and plane
// angle puts quads differently.
MGL_SCENE(texture_mipmap_plane, "Mipmapped receding planes, every minification filter, LOD clamps and bias") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  Rng rng(p.seed);
  const UploadFormat& f = kFormats[(p.seed / 2) % std::size(kFormats)];
  const GLuint tex = mipmapped_texture_by_seed(rng, f, p.seed);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  const bool clamps = p.seed % 2 == 1;
  for (int i = 0; i < 6; ++i) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, kMinFilters[i]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, i % 2 ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, i % 3 == 2 ? GL_MIRRORED_REPEAT : GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, i % 3 == 1 ? GL_CLAMP_TO_EDGE : GL_REPEAT);
    if (clamps) {
      glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, rng.range(-1.5f, 1.5f));
      glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, rng.range(-1.0f, 1.0f));
      glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, rng.range(-1.0f, 2.0f));
      glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, rng.range(2.0f, 6.0f));
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, rng.below(2));
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 2 + rng.below(6));
    }
    // A strip of the window, the plane going away from the viewer.
    const float x0 = -1.0f + static_cast<float>(i) / 3.0f, x1 = x0 + 1.0f / 3.0f;
    const float reps = rng.range(2.0f, 12.0f);
    glPushMatrix();
    glRotatef(rng.range(-8.0f, 8.0f), 0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(x0 * 1.2f, -0.75f, -1.05f);
    glTexCoord2f(reps * 0.25f, 0.0f);
    glVertex3f(x1 * 1.2f, -0.75f, -1.05f);
    glTexCoord2f(reps * 0.25f, reps);
    glVertex3f(x1 * 40.0f, 1.0f, -55.0f);
    glTexCoord2f(0.0f, reps);
    glVertex3f(x0 * 40.0f, 1.0f, -55.0f);
    glEnd();
    glPopMatrix();
  }
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &tex);
}

// Down a mipmapped tunnel: a cylinder of 16 sides and 12 rings seen from inside, its
// walls receding at every angle around the view direction, so that the quads' LOD
// grows along both texture axes and the larger derivative changes axis around the
// tunnel. Seeds pick the mipmap minification filter (all four), the magnification
// filter, the image format and size, and the roll; odd seeds add a LOD bias.
MGL_SCENE(texture_mipmap_tunnel, "Down a mipmapped tunnel, every mipmap minification filter") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = static_cast<double>(p.width) / p.height;
  glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 0.5, 40.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  Rng rng(p.seed);
  glRotatef(rng.range(0.0f, 90.0f), 0.0f, 0.0f, 1.0f);
  glTranslatef(rng.range(-0.3f, 0.3f), rng.range(-0.3f, 0.3f), 0.0f);
  const UploadFormat& f = kFormats[(p.seed / 4) % std::size(kFormats)];
  const GLuint tex = mipmapped_texture_by_seed(rng, f, p.seed);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, kMinFilters[2 + p.seed % 4]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, p.seed % 3 ? GL_LINEAR : GL_NEAREST);
  if (p.seed % 2) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, rng.range(-1.0f, 1.0f));
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  constexpr int sides = 16, rings = 12;
  const float s_reps = static_cast<float>(1 + rng.below(4)), t_step = rng.range(0.3f, 1.2f);
  for (int k = 0; k < sides; ++k) {
    glBegin(GL_QUAD_STRIP);
    for (int r = 0; r <= rings; ++r) {
      for (int dk = 0; dk <= 1; ++dk) {
        const float a = 6.2831853f * static_cast<float>(k + dk) / sides;
        glTexCoord2f(s_reps * static_cast<float>(k + dk) / sides, t_step * static_cast<float>(r));
        glVertex3f(std::cos(a), std::sin(a), -0.3f - 3.0f * static_cast<float>(r));
      }
    }
    glEnd();
  }
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_DEPTH_TEST);
  glDeleteTextures(1, &tex);
}

namespace {

// One texture per base format, random texels (alpha and luminance in the middle of the
// range mostly, so that sums saturate only sometimes).
constexpr UploadFormat kBaseFormats[] = {
    {GL_ALPHA, GL_ALPHA, GL_UNSIGNED_BYTE},       {GL_LUMINANCE, GL_LUMINANCE, GL_UNSIGNED_BYTE},
    {GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE}, {GL_INTENSITY, GL_LUMINANCE, GL_UNSIGNED_BYTE},
    {GL_RGB, GL_RGB, GL_UNSIGNED_BYTE},           {GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE},
};

// A quad of random smooth colours and two units' coordinates; in_list: compiled into a
// display list, called and deleted.
void smooth_quad(Rng& rng, float x0, float y0, float x1, float y1, float s_scale, bool in_list) {
  const GLuint list = in_list ? glGenLists(1) : 0;
  if (list) glNewList(list, GL_COMPILE);
  glBegin(GL_QUADS);
  const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const float xy[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (int v = 0; v < 4; ++v) {
    glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
    glSecondaryColor3f(rng.uniform(), rng.uniform(), rng.uniform());
    glMultiTexCoord2f(GL_TEXTURE0, st[v][0] * s_scale, st[v][1]);
    glMultiTexCoord2f(GL_TEXTURE1, st[v][1] * 0.7f, st[v][0] * 1.3f);
    glVertex2f(xy[v][0], xy[v][1]);
  }
  glEnd();
  if (list) {
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);
  }
}

}  // namespace

// The five legacy environments (REPLACE, MODULATE, DECAL, BLEND, ADD) by the six base
// formats, smooth colours, a random environment colour; odd seeds add the secondary
// colour (GL_COLOR_SUM) after texturing. Columns: formats; rows: modes.
MGL_SCENE(texture_env_modes, "Every legacy texture environment by every base format, with the colour sum") {
  glViewport(0, 0, p.width, p.height);
  pixel_projection(p.width, p.height);
  glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Rng rng(p.seed);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLuint tex[6];
  glGenTextures(6, tex);
  for (int i = 0; i < 6; ++i) {
    glBindTexture(GL_TEXTURE_2D, tex[i]);
    upload_random(rng, GL_TEXTURE_2D, 0, kBaseFormats[i], 4, 4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, i % 2 ? GL_NEAREST : GL_LINEAR);
  }
  if (p.seed % 2) glEnable(GL_COLOR_SUM);
  glEnable(GL_TEXTURE_2D);
  const GLenum modes[] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
  const float cw = static_cast<float>(p.width) / 6.0f, ch = static_cast<float>(p.height) / 5.0f;
  for (int m = 0; m < 5; ++m) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[m]);
    const GLfloat env[4] = {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
    for (int i = 0; i < 6; ++i) {
      glBindTexture(GL_TEXTURE_2D, tex[i]);
      // Seeds from 100 on compile each quad into a display list and call it.
      smooth_quad(rng, i * cw + 1.0f, m * ch + 1.0f, (i + 1) * cw - 1.0f, (m + 1) * ch - 1.0f, 1.0f,
                  p.seed >= 100);
    }
  }
  glDisable(GL_COLOR_SUM);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(6, tex);
}

namespace {

constexpr GLenum kCombineRgb[] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE,
                                  GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
constexpr GLenum kCombineAlpha[] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT};
constexpr GLenum kSources[] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE1};
constexpr GLenum kRgbOperands[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
constexpr GLenum kAlphaOperands[] = {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};

template <typename T, std::size_t N>
T pick(Rng& rng, const T (&a)[N]) {
  return a[rng.below(static_cast<int>(N))];
}

void random_combiner(Rng& rng) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, pick(rng, kCombineRgb));
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, pick(rng, kCombineAlpha));
  for (int i = 0; i < 3; ++i) {
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + i, pick(rng, kSources));
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + i, pick(rng, kSources));
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, pick(rng, kRgbOperands));
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, pick(rng, kAlphaOperands));
  }
  const GLint scales[] = {1, 1, 2, 4};
  glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, pick(rng, scales));
  glTexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, pick(rng, scales));
  const GLfloat env[4] = {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
}

}  // namespace

// GL_COMBINE on two units: random functions, sources (the crossbar's TEXTUREn
// included), operands and scales per cell, textures of random base formats, a legacy
// mode now and then on one unit. A grid of 6x5 cells.
MGL_SCENE(texture_combine, "Two-unit GL_COMBINE with random functions, sources, operands and scales") {
  glViewport(0, 0, p.width, p.height);
  pixel_projection(p.width, p.height);
  glClearColor(0.2f, 0.1f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Rng rng(p.seed);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLuint tex[2];
  glGenTextures(2, tex);
  for (int u = 0; u < 2; ++u) {
    glActiveTexture(GL_TEXTURE0 + u);
    glBindTexture(GL_TEXTURE_2D, tex[u]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
  }
  const float cw = static_cast<float>(p.width) / 6.0f, ch = static_cast<float>(p.height) / 5.0f;
  for (int cell = 0; cell < 30; ++cell) {
    for (int u = 0; u < 2; ++u) {
      glActiveTexture(GL_TEXTURE0 + u);
      upload_random(rng, GL_TEXTURE_2D, 0, pick(rng, kBaseFormats), 4, 4);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, rng.below(2) ? GL_NEAREST : GL_LINEAR);
      if (rng.below(6) == 0) {
        const GLenum legacy[] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, pick(rng, legacy));
      } else {
        random_combiner(rng);
      }
    }
    const int i = cell % 6, m = cell / 6;
    // Seeds from 100 on draw each cell through a display list (its texture coordinates
    // of both units compiled with the vertices; its quads split as Mesa's lists split them).
    smooth_quad(rng, i * cw + 1.0f, m * ch + 1.0f, (i + 1) * cw - 1.0f, (m + 1) * ch - 1.0f, 1.0f,
                p.seed >= 100);
  }
  for (int u = 1; u >= 0; --u) {
    glActiveTexture(GL_TEXTURE0 + u);
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  }
  glDeleteTextures(2, tex);
}

// Fog: LINEAR, EXP and EXP2 over depth-tested smooth triangles under a perspective
// projection, the fog coordinate from the fragment depth (seed even) or from glFogCoord
// (seed odd, values of both signs: Mesa uses their absolute value), lit or unlit, with
// a texture on half of them.
MGL_SCENE(fog_modes, "Every fog mode with each coordinate source, over textured and lit triangles") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.05f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  Rng rng(p.seed);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  upload_random(rng, GL_TEXTURE_2D, 0, kFormats[0], 8, 8);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glEnable(GL_FOG);
  const GLfloat fog_color[4] = {0.7f, 0.6f, 0.5f, 1.0f};
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogi(GL_FOG_COORD_SRC, p.seed % 2 ? GL_FOG_COORD : GL_FRAGMENT_DEPTH);
  const GLenum modes[] = {GL_LINEAR, GL_EXP, GL_EXP2};
  for (int i = 0; i < 60; ++i) {
    glFogi(GL_FOG_MODE, modes[i % 3]);
    glFogf(GL_FOG_DENSITY, rng.range(0.02f, 0.4f));
    glFogf(GL_FOG_START, rng.range(-2.0f, 6.0f));
    glFogf(GL_FOG_END, rng.range(8.0f, 30.0f));
    if (i % 2)
      glEnable(GL_TEXTURE_2D);
    else
      glDisable(GL_TEXTURE_2D);
    const bool lit = i % 5 == 4;
    if (lit) {
      glEnable(GL_LIGHTING);
      glEnable(GL_LIGHT0);
      const GLfloat pos[4] = {1.0f, 1.0f, 1.0f, i % 10 == 4 ? 1.0f : 0.0f};
      glLightfv(GL_LIGHT0, GL_POSITION, pos);
    }
    glBegin(GL_TRIANGLES);
    const float cx = rng.range(-8.0f, 8.0f), cy = rng.range(-8.0f, 8.0f), cz = rng.range(-28.0f, -1.5f);
    const float size = rng.range(1.0f, 8.0f);
    for (int v = 0; v < 3; ++v) {
      glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), 1.0f);
      glNormal3f(rng.range(-1.0f, 1.0f), rng.range(-1.0f, 1.0f), 1.0f);
      glTexCoord2f(rng.range(0.0f, 2.0f), rng.range(0.0f, 2.0f));
      glFogCoordf(rng.range(-12.0f, 12.0f));
      glVertex3f(cx + size * rng.range(-1.0f, 1.0f), cy + size * rng.range(-1.0f, 1.0f),
                 std::max(cz + rng.range(-3.0f, 3.0f), -29.0f));
    }
    glEnd();
    glDisable(GL_LIGHTING);
  }
  glDisable(GL_FOG);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_DEPTH_TEST);
  glDeleteTextures(1, &tex);
}

namespace {

// A sphere of `rings` x `segments` quads with unit normals, drawn with glBegin.
void sphere(float radius, int rings, int segments) {
  const float pi = 3.14159265f;
  for (int i = 0; i < rings; ++i) {
    const float a0 = pi * (static_cast<float>(i) / rings - 0.5f), a1 = pi * (static_cast<float>(i + 1) / rings - 0.5f);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= segments; ++j) {
      const float b = 2.0f * pi * static_cast<float>(j) / segments;
      for (const float a : {a1, a0}) {
        const float x = std::cos(a) * std::cos(b), y = std::sin(a), z = std::cos(a) * std::sin(b);
        glNormal3f(x, y, z);
        glVertex3f(radius * x, radius * y, radius * z);
      }
    }
    glEnd();
  }
}

}  // namespace

// glTexGen: SPHERE_MAP, REFLECTION_MAP and NORMAL_MAP on spheres, OBJECT_LINEAR and
// EYE_LINEAR planes on spheres and on a tilted quad, under a perspective projection and
// a rotated modelview (GL_NORMALIZE on odd seeds), with a texture matrix on some.
MGL_SCENE(texture_texgen, "Every texgen mode on spheres and planes, with a texture matrix") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  if (p.seed % 2) glEnable(GL_NORMALIZE);
  Rng rng(p.seed);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  upload_random(rng, GL_TEXTURE_2D, 0, kFormats[p.seed % 2], 16, 16);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  const GLenum modes[] = {GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_NORMAL_MAP, GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_EYE_LINEAR};
  for (int i = 0; i < 6; ++i) {
    glPushMatrix();
    glTranslatef(-3.0f + 3.0f * static_cast<float>(i % 3), i < 3 ? 1.6f : -1.6f, -9.0f);
    glRotatef(rng.range(0.0f, 360.0f), rng.range(-1.0f, 1.0f), 1.0f, rng.range(-1.0f, 1.0f));
    for (const GLenum c : {GL_S, GL_T}) {
      glTexGeni(c, GL_TEXTURE_GEN_MODE, modes[i]);
      const GLfloat plane[4] = {rng.range(-1.0f, 1.0f), rng.range(-1.0f, 1.0f), rng.range(-1.0f, 1.0f),
                                rng.range(-0.5f, 0.5f)};
      glTexGenfv(c, modes[i] == GL_OBJECT_LINEAR ? GL_OBJECT_PLANE : GL_EYE_PLANE, plane);
    }
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    if (i % 2) {
      glMatrixMode(GL_TEXTURE);
      glLoadIdentity();
      glRotatef(rng.range(0.0f, 90.0f), 0.0f, 0.0f, 1.0f);
      glScalef(rng.range(0.5f, 3.0f), rng.range(0.5f, 3.0f), 1.0f);
      glMatrixMode(GL_MODELVIEW);
    }
    if (i == 5) {
      glBegin(GL_QUADS);
      glNormal3f(0.0f, 0.0f, 1.0f);
      glVertex3f(-1.2f, -1.2f, 0.0f);
      glVertex3f(1.2f, -1.2f, 0.0f);
      glVertex3f(1.2f, 1.2f, 0.0f);
      glVertex3f(-1.2f, 1.2f, 0.0f);
      glEnd();
    } else {
      sphere(1.2f, 12, 18);
    }
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glPopMatrix();
  }
  glDisable(GL_NORMALIZE);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_DEPTH_TEST);
  glDeleteTextures(1, &tex);
}

// The other targets and depth textures, one per quarter of the window: a 1D texture, a
// 3D texture with r varying across the quad, a cube map on a sphere through
// REFLECTION_MAP (NORMAL_MAP on even seeds; mipmapped on odd seeds), and a depth texture
// compared with r (GL_COMPARE_R_TO_TEXTURE, the function and DEPTH_TEXTURE_MODE by seed).
MGL_SCENE(texture_targets, "1D, 3D, cube-map and depth-compare textures") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Rng rng(p.seed);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const int w2 = p.width / 2, h2 = p.height / 2;
  const GLenum filter = p.seed % 2 ? GL_LINEAR : GL_NEAREST;
  GLuint tex[4];
  glGenTextures(4, tex);
  const auto bytes = [&](int n) {
    std::vector<GLubyte> t(static_cast<std::size_t>(n) * 4);
    for (GLubyte& v : t) v = static_cast<GLubyte>(rng.below(256));
    return t;
  };
  const auto quad = [&](float s0, float t0, float r0, float s1, float t1, float r1) {
    glBegin(GL_QUADS);
    glTexCoord3f(s0, t0, r0);
    glVertex2f(-1.0f, -1.0f);
    glTexCoord3f(s1, t0, r1);
    glVertex2f(1.0f, -1.0f);
    glTexCoord3f(s1, t1, r1);
    glVertex2f(1.0f, 1.0f);
    glTexCoord3f(s0, t1, r0);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
  };
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  // 1D, magnified and repeated.
  glViewport(0, 0, w2, h2);
  glBindTexture(GL_TEXTURE_1D, tex[0]);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(16).data());
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, filter);
  glEnable(GL_TEXTURE_1D);
  quad(-0.3f, 0.0f, 0.0f, 2.2f, 1.0f, 0.0f);
  glDisable(GL_TEXTURE_1D);

  // 3D, r across the quad.
  glViewport(w2, 0, p.width - w2, h2);
  glBindTexture(GL_TEXTURE_3D, tex[1]);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(8 * 4 * 4).data());
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, p.seed % 4 < 2 ? GL_REPEAT : GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_3D);
  quad(-0.2f, -0.1f, -0.3f, 1.3f, 1.1f, 1.4f);
  glDisable(GL_TEXTURE_3D);

  // A cube map on a sphere.
  glViewport(0, h2, w2, p.height - h2);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, 0.0f, -4.5f);
  glRotatef(rng.range(0.0f, 360.0f), rng.range(-1.0f, 1.0f), 1.0f, 0.3f);
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex[2]);
  // Seeds from 8 on: one level, the magnification filter the other one (a LOD per quad,
  // only to choose between them).
  const bool mip = p.seed % 2 == 1 && p.seed < 8;
  for (int f = 0; f < 6; ++f)
    for (int level = 0, size = 16; size >= 1 && (mip || level == 0); ++level, size /= 2)
      glTexImage2D(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), level, GL_RGBA, size, size, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, bytes(size * size).data());
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, mip ? GL_LINEAR_MIPMAP_LINEAR : filter);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER,
                  p.seed < 8 ? filter : filter == GL_LINEAR ? GL_NEAREST : GL_LINEAR);
  const GLenum gen = p.seed % 2 ? GL_REFLECTION_MAP : GL_NORMAL_MAP;
  for (const GLenum c : {GL_S, GL_T, GL_R}) glTexGeni(c, GL_TEXTURE_GEN_MODE, gen);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glEnable(GL_DEPTH_TEST);
  sphere(1.6f, 14, 20);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_GEN_R);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  // A depth texture compared with r.
  glViewport(w2, h2, p.width - w2, p.height - h2);
  glBindTexture(GL_TEXTURE_2D, tex[3]);
  std::vector<GLfloat> depth(64);
  for (GLfloat& d : depth) d = rng.uniform();
  glTexImage2D(GL_TEXTURE_2D, 0, p.seed % 3 == 0 ? GL_DEPTH_COMPONENT16 : GL_DEPTH_COMPONENT24, 8, 8, 0,
               GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, p.seed % 4 == 3 ? GL_NONE : GL_COMPARE_R_TO_TEXTURE);
  // GL 1.5's two functions (Mesa's other six are EXT_shadow_funcs').
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, p.seed % 5 < 3 ? GL_LEQUAL : GL_GEQUAL);
  const GLenum depth_modes[] = {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA};
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, depth_modes[p.seed % 3]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glColor4f(0.9f, 0.7f, 0.5f, 0.8f);
  glEnable(GL_TEXTURE_2D);
  quad(-0.2f, -0.2f, -0.1f, 1.2f, 1.2f, 1.1f);
  glDisable(GL_TEXTURE_2D);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glViewport(0, 0, p.width, p.height);
  glDeleteTextures(4, tex);
}

// Textures changed between the draws of one frame (the draws before a change keep
// sampling what they were given, texture/image.hpp): glTexSubImage2D, glTexImage2D,
// glTexParameter, glCopyTexSubImage2D of what was drawn, glDeleteTextures after a draw,
// each followed by more textured quads; then a display list of textured quads (unit 0).
MGL_SCENE(texture_changes, "Textures modified, replaced, copied into and deleted between the draws of a frame") {
  glViewport(0, 0, p.width, p.height);
  pixel_projection(p.width, p.height);
  glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Rng rng(p.seed);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLuint tex[2];
  glGenTextures(2, tex);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  upload_random(rng, GL_TEXTURE_2D, 0, kFormats[0], 16, 16);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  const float cw = static_cast<float>(p.width) / 4.0f, ch = static_cast<float>(p.height) / 3.0f;
  int cell = 0;
  const auto draw = [&] {
    const int i = cell % 4, j = cell / 4;
    glColor4f(rng.range(0.5f, 1.0f), rng.range(0.5f, 1.0f), rng.range(0.5f, 1.0f), 1.0f);
    textured_quad(i * cw + 1.0f, j * ch + 1.0f, (i + 1) * cw - 1.0f, (j + 1) * ch - 1.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    ++cell;
  };
  draw();
  std::vector<GLubyte> patch(8 * 8 * 4);
  for (GLubyte& b : patch) b = static_cast<GLubyte>(rng.below(256));
  glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, patch.data());
  draw();
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  draw();
  upload_random(rng, GL_TEXTURE_2D, 0, kFormats[p.seed % std::size(kFormats)], 8, 8);
  draw();
  // What the first cells drew, copied into a texture and drawn again.
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 32, 32, 0);
  draw();
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, static_cast<GLint>(cw) + 4, 4, 16, 16);
  draw();
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  draw();
  glDeleteTextures(1, &tex[0]);  // the default texture (incomplete: no texturing) from here
  draw();
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  for (int v = 0; v < 12; ++v) {
    glTexCoord2f(rng.range(-0.5f, 1.5f), rng.range(-0.5f, 1.5f));
    glVertex2f(static_cast<float>(p.width) * rng.range(0.5f, 1.0f), static_cast<float>(p.height) * rng.range(0.66f, 1.0f));
  }
  glEnd();
  glEndList();
  glCallList(list);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTranslatef(-static_cast<float>(p.width) * 0.5f, 0.0f, 0.0f);
  glCallList(list);
  glDeleteLists(list, 1);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &tex[1]);
}

// Flat-shaded, textured, non-affine quads from glBegin(GL_QUADS) and glDrawArrays, with
// GL_REPLACE on an RGBA texture (seed even: the fragment colour is not read) or
// GL_MODULATE (odd): llvmpipe splits non-indexed quads along q1-q3 only when the fragment
// shader reads a constant-interpolated (flat) input, and Mesa's generated shader keeps no
// colour input that REPLACE ignores. Random state (texture group) seed 64's finding.
MGL_SCENE(texture_flat_quads, "Flat-shaded textured quads, GL_REPLACE (colour unread) or GL_MODULATE, immediate and arrays") {
  clear_to(0.1f, 0.1f, 0.15f);
  pixel_projection(p.width, p.height);
  Rng rng(p.seed + 40);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  upload_random(rng, GL_TEXTURE_2D, 0, kFormats[0], 8, 8);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, p.seed % 2 ? GL_MODULATE : GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glShadeModel(GL_FLAT);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  std::vector<GLfloat> pos, tc, col;
  for (int q = 0; q < 12; ++q) {
    const float x = w * (0.03f + 0.16f * static_cast<float>(q % 6)), y = h * (0.05f + 0.48f * static_cast<float>(q / 6));
    const float corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const auto& c : corners) {
      pos.push_back(x + w * 0.14f * c[0] + rng.range(-4.0f, 4.0f));
      pos.push_back(y + h * 0.42f * c[1] + rng.range(-4.0f, 4.0f));
      tc.push_back(c[0] * rng.range(0.5f, 2.0f));
      tc.push_back(c[1] * rng.range(0.5f, 2.0f));
      for (int k = 0; k < 3; ++k) col.push_back(rng.uniform());
    }
  }
  // The left half through glBegin/glEnd, the right half through glDrawArrays.
  glBegin(GL_QUADS);
  for (int v = 0; v < 24; ++v) {
    glColor3fv(&col[3 * static_cast<std::size_t>(v)]);
    glTexCoord2fv(&tc[2 * static_cast<std::size_t>(v)]);
    glVertex2fv(&pos[2 * static_cast<std::size_t>(v)]);
  }
  glEnd();
  glVertexPointer(2, GL_FLOAT, 0, pos.data() + 48);
  glTexCoordPointer(2, GL_FLOAT, 0, tc.data() + 48);
  glColorPointer(3, GL_FLOAT, 0, col.data() + 72);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_QUADS, 0, 24);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glDeleteTextures(1, &tex);
}

// § 3.8.15's precedence of the enabled targets: a 4x4 grid of quads, cell c enabling
// 1D, 2D, 3D and the cube map on one unit by the bits of c, each target bound to a
// texture of its own colours (REPLACE): a cell shows the texture of its highest
// enabled target, the cube map over 3D over 2D over 1D, and the fragment colour when
// none is enabled. Odd seeds do it on unit 1, with unit 0's 2D texture enabled under it
// (MODULATE on unit 1).
MGL_SCENE(texture_enable_precedence, "Enable precedence of the 1D, 2D, 3D and cube-map targets on a unit") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  pixel_projection(p.width, p.height);
  Rng rng(p.seed);
  const GLenum unit = p.seed % 2 ? GL_TEXTURE1 : GL_TEXTURE0;
  GLuint tex[5];
  glGenTextures(5, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  auto texels = [&](int n) {
    std::vector<GLubyte> t(static_cast<std::size_t>(n) * 4);
    for (GLubyte& v : t) v = static_cast<GLubyte>(rng.below(256));
    return t;
  };
  if (unit == GL_TEXTURE1) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels(4).data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
  }
  glActiveTexture(unit);
  const GLenum targets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
  glBindTexture(GL_TEXTURE_1D, tex[0]);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels(2).data());
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels(4).data());
  glBindTexture(GL_TEXTURE_3D, tex[2]);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels(8).data());
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex[3]);
  for (GLenum face = 0; face < 6; ++face)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels(4).data());
  for (const GLenum t : targets) {
    glTexParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, unit == GL_TEXTURE1 ? GL_MODULATE : GL_REPLACE);
  const float cw = static_cast<float>(p.width) / 4.0f, ch = static_cast<float>(p.height) / 4.0f;
  for (int c = 0; c < 16; ++c) {
    for (int b = 0; b < 4; ++b) {
      if (c & (1 << b))
        glEnable(targets[b]);
      else
        glDisable(targets[b]);
    }
    const float x0 = cw * static_cast<float>(c % 4) + 2.0f, y0 = ch * static_cast<float>(c / 4) + 2.0f;
    const float x1 = x0 + cw - 4.0f, y1 = y0 + ch - 4.0f;
    const float corners[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    glBegin(GL_QUADS);
    for (int v = 0; v < 4; ++v) {
      glColor3f(rng.uniform(), rng.uniform(), rng.uniform());
      // (s, t) from 0.2 to 1.8, repeating over the 2x2 images; r = 0.75 is the 3D
      // texture's upper slice, and the cube map's direction crosses its +Z, +X and +Y
      // faces.
      const float s = v == 1 || v == 2 ? 1.8f : 0.2f, t = v >= 2 ? 1.8f : 0.2f;
      glMultiTexCoord2f(GL_TEXTURE0, s, t);
      glMultiTexCoord3f(unit, s, t, 0.75f);
      glVertex2f(corners[v][0], corners[v][1]);
    }
    glEnd();
  }
  for (const GLenum t : targets) glDisable(t);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glDeleteTextures(5, tex);
}

// Lit, textured spheres (OBJECT_LINEAR texgen, MODULATE, a positional light with a
// specular highlight): GL_SINGLE_COLOR on the left, where the specular term is summed
// before texturing and so modulated, GL_SEPARATE_SPECULAR_COLOR on the right, where it
// is added after texturing (§ 3.9). Odd seeds: a second light and EXP fog after the sum.
MGL_SCENE(texture_lit_specular, "Lit textured spheres, the specular colour single or separate") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = static_cast<double>(p.width) / p.height;
  glFrustum(-0.6 * aspect, 0.6 * aspect, -0.6, 0.6, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  Rng rng(p.seed);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  upload_random(rng, GL_TEXTURE_2D, 0, kFormats[p.seed % 2], 8, 8);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  const GLfloat s_plane[4] = {1.5f, 0.0f, 0.0f, 0.5f}, t_plane[4] = {0.0f, 1.5f, 0.0f, 0.5f};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
  glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat pos0[4] = {rng.range(-2.0f, 2.0f), rng.range(0.5f, 2.0f), rng.range(0.0f, 2.0f), 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, pos0);
  if (p.seed % 2) {
    glEnable(GL_LIGHT1);
    const GLfloat pos1[4] = {-0.5f, -1.0f, 1.0f, 0.0f}, spec1[4] = {0.6f, 0.3f, 0.9f, 1.0f};
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, spec1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, spec1);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, rng.range(0.05f, 0.3f));
  }
  const GLfloat diffuse[4] = {rng.range(0.4f, 1.0f), rng.range(0.4f, 1.0f), rng.range(0.4f, 1.0f), 1.0f};
  const GLfloat specular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, rng.range(5.0f, 60.0f));
  for (int side = 0; side < 2; ++side) {
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, side ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glPushMatrix();
    glTranslatef(side ? 0.8f : -0.8f, 0.0f, -2.4f);
    sphere(0.65f, 16, 24);
    glPopMatrix();
  }
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glDisable(GL_FOG);
  glDisable(GL_LIGHT1);
  glDisable(GL_LIGHT0);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_DEPTH_TEST);
  glDeleteTextures(1, &tex);
}

namespace {

// The compressed formats a seed picks: S3TC, and the generic formats llvmpipe stores
// in S3TC. `block` is 0 for the generic ones (no glCompressedTexImage for them).
struct CompressedUpload {
  GLenum internal;
  int block;
};
constexpr CompressedUpload kCompressed[] = {
    {GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8}, {GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 8}, {GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, 16},
    {GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 16}, {GL_COMPRESSED_RGB, 0},              {GL_COMPRESSED_RGBA, 0},
};

// A mipmapped compressed texture of w x h: random blocks for every level (even seeds,
// S3TC), or smooth uncompressed texels with noise compressed by the implementation,
// its levels by GL_GENERATE_MIPMAP (odd seeds, and the generic formats).
void compressed_texture(Rng& rng, const CompressedUpload& f, bool given_blocks, int w, int h) {
  if (given_blocks && f.block) {
    for (int level = 0;; ++level) {
      std::vector<GLubyte> b(static_cast<std::size_t>((w + 3) / 4 * ((h + 3) / 4) * f.block));
      for (GLubyte& v : b) v = static_cast<GLubyte>(rng.below(256));
      glCompressedTexImage2D(GL_TEXTURE_2D, level, f.internal, w, h, 0, static_cast<GLsizei>(b.size()), b.data());
      if (w == 1 && h == 1) break;
      w = w > 1 ? w / 2 : 1;
      h = h > 1 ? h / 2 : 1;
    }
    return;
  }
  std::vector<GLubyte> t(static_cast<std::size_t>(w * h * 4));
  const int fx = 1 + rng.below(5), fy = 1 + rng.below(5);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) {
        const int smooth = (x * fx * (c + 1) * 255 / w + y * fy * (4 - c) * 255 / h) & 511;
        t[static_cast<std::size_t>((y * w + x) * 4 + c)] =
            static_cast<GLubyte>((smooth > 255 ? 511 - smooth : smooth) ^ rng.below(24));
      }
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(f.internal), w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
}

// The bound compressed texture, REPLACE, so that its colours and alpha reach the colour
// buffer: magnified NEAREST and LINEAR under REPEAT, CLAMP_TO_EDGE and CLAMP (top half)
// and a receding plane under every mipmap filter (bottom half).
void sample_compressed_texture(const ::mgl::harness::SceneParams& p, Rng& rng) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  pixel_projection(p.width, p.height);
  const float cw = static_cast<float>(p.width) / 4.0f, ch = static_cast<float>(p.height) / 2.0f;
  for (int col = 0; col < 4; ++col) {
    const GLenum filter = col % 2 ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    const GLenum wrap = col < 2 ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, col == 3 ? GL_CLAMP : wrap);
    const float o = rng.range(-0.2f, 0.2f);
    textured_quad(col * cw + 1.0f, ch + 1.0f, (col + 1) * cw - 1.0f, 2.0f * ch - 1.0f, o - 0.1f, -o, o + 0.9f, 1.1f - o);
  }
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  for (int i = 0; i < 6; ++i) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, kMinFilters[i]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, i % 2 ? GL_NEAREST : GL_LINEAR);
    const float x0 = -1.0f + static_cast<float>(i) / 3.0f, x1 = x0 + 1.0f / 3.0f;
    const float reps = rng.range(2.0f, 10.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(x0 * 1.2f, -0.75f, -1.05f);
    glTexCoord2f(reps * 0.25f, 0.0f);
    glVertex3f(x1 * 1.2f, -0.75f, -1.05f);
    glTexCoord2f(reps * 0.25f, reps);
    glVertex3f(x1 * 40.0f, -0.05f, -55.0f);
    glTexCoord2f(0.0f, reps);
    glVertex3f(x0 * 40.0f, -0.05f, -55.0f);
    glEnd();
  }
  glDisable(GL_TEXTURE_2D);
}

}  // namespace

// Compressed textures sampled: magnified NEAREST and LINEAR under two wrap modes (top
// half) and a receding plane under every mipmap filter (bottom half), REPLACE, so that
// colours and alpha (DXT1's transparent black included) reach the colour buffer. Seeds pick the format and whether the blocks are given or
// compressed from texels by the implementation with generated mipmaps.
MGL_SCENE(texture_compressed, "Compressed textures (S3TC and the generic formats), magnified, minified, mipmapped") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.2f, 0.3f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Rng rng(p.seed);
  const CompressedUpload& f = kCompressed[p.seed % std::size(kCompressed)];
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const int sizes[][2] = {{32, 32}, {16, 64}, {64, 8}};
  const int* size = sizes[(p.seed / 6) % 3];
  const bool given = (p.seed / 6) % 2 == 0 && f.block;
  // Mesa's compressor leaves the codes of DXT5 alpha blocks that reach past the image
  // undefined, and some land inside it (expected-differences.txt, s3tc-partial-blocks):
  // when the implementation compresses DXT5, the levels stop before blocks get partial.
  if (!given && (f.internal == GL_COMPRESSED_RGBA_S3TC_DXT5_EXT || f.internal == GL_COMPRESSED_RGBA))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, size[0] < size[1] ? (size[0] == 32 ? 3 : 2) : (size[1] == 32 ? 3 : 1));
  compressed_texture(rng, f, given, size[0], size[1]);
  sample_compressed_texture(p, rng);
  glDeleteTextures(1, &tex);
}

namespace {

// FXT1 and ETC2/EAC: format, block width, block bytes (blocks are 4 texels high).
struct BlockFormat {
  GLenum internal;
  int block_width, block_bytes;
};
constexpr BlockFormat kFxt1Etc2[] = {{0x86B0, 8, 16}, {0x86B1, 8, 16}, {0x9274, 4, 8},  {0x9278, 4, 16}, {0x9270, 4, 8},
                                     {0x9272, 4, 16}, {0x9271, 4, 8},  {0x9273, 4, 16}, {0x9276, 4, 8}};

}  // namespace

// FXT1 and ETC2/EAC textures sampled as 'texture_compressed' samples S3TC: magnified
// NEAREST and LINEAR under REPEAT, CLAMP_TO_EDGE and CLAMP (top half), a receding plane
// under every mipmap filter (bottom half), REPLACE (the texels themselves). Seeds
// pick the format (9 in turn) and, for FXT1, whether its blocks are given (random, every
// mode) or compressed by the implementation from smooth texels with generated mipmaps;
// ETC2 blocks are always given (Mesa has no ETC2 compressor), random with each colour
// mode forced now and then.
MGL_SCENE(texture_fxt1_etc2, "FXT1 and ETC2/EAC textures, magnified, minified, mipmapped") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.2f, 0.3f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Rng rng(p.seed);
  const BlockFormat& f = kFxt1Etc2[p.seed % std::size(kFxt1Etc2)];
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const int sizes[][2] = {{32, 32}, {16, 64}, {64, 8}};
  int w = sizes[(p.seed / 9) % 3][0], h = sizes[(p.seed / 9) % 3][1];
  const bool fxt1 = f.block_width == 8;
  if (fxt1 && (p.seed / 9) % 2 == 1) {
    compressed_texture(rng, {f.internal, 0}, false, w, h);
  } else {
    for (int level = 0;; ++level) {
      const int across = (w + f.block_width - 1) / f.block_width, down = (h + 3) / 4;
      std::vector<GLubyte> b(static_cast<std::size_t>(across * down * f.block_bytes));
      for (GLubyte& v : b) v = static_cast<GLubyte>(rng.below(256));
      if (!fxt1 && (f.internal == 0x9274 || f.internal == 0x9278 || f.internal == 0x9276))
        for (std::size_t k = 0; k + static_cast<std::size_t>(f.block_bytes) <= b.size(); k += std::size_t(f.block_bytes)) {
          GLubyte* c = &b[k + (f.block_bytes == 16 ? 8 : 0)];
          switch (rng.below(5)) {
            case 1: c[0] = 0xFB; break;                                 // T
            case 2: c[0] = 0x40, c[1] = 0x04; break;                    // H
            case 3: c[0] = 0x40, c[1] = 0x40, c[2] = 0xFA; break;       // planar
            case 4: c[0] = 0x40, c[1] = 0x40, c[2] = 0x40, c[3] |= 2; break;  // differential
            default: break;
          }
        }
      glCompressedTexImage2D(GL_TEXTURE_2D, level, f.internal, w, h, 0, static_cast<GLsizei>(b.size()), b.data());
      if (w == 1 && h == 1) break;
      w = w > 1 ? w / 2 : 1;
      h = h > 1 ? h / 2 : 1;
    }
  }
  sample_compressed_texture(p, rng);
  glDeleteTextures(1, &tex);
}
