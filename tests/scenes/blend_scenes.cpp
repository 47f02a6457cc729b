// Blending and colour-mask scenes (GL 1.5 § 4.1.7, § 4.2.2). Destination and source
// colours are whole bytes (glColor4ub converts exactly both ways), so every pixel's
// blend inputs are known exactly on both sides and the results must agree bit for bit.
// The image is a grid of regions, one blend state per region, each region a grid of
// 4x4-pixel cells, each cell its own destination and source colour.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <iterator>

// Mesa exports EXT_blend_equation_separate's command only under its GL 2.0 name; miniGL's
// GL 1.5 header has only the extension's.
#ifdef GL_VERSION_2_0
#define glBlendEquationSeparateEXT glBlendEquationSeparate
#endif

namespace {

constexpr GLenum kSourceFactors[] = {
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR,
    GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE};
constexpr int kSourceCount = static_cast<int>(std::size(kSourceFactors));
constexpr int kDestinationCount = kSourceCount - 1;  // SRC_ALPHA_SATURATE is a source factor only
constexpr GLenum kEquations[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};

// A byte biased towards the ends of the range, where saturation and rounding matter.
GLubyte byte(Rng& rng) {
  switch (rng.below(8)) {
    case 0: return 0;
    case 1: return 255;
    default: return static_cast<GLubyte>(rng.below(256));
  }
}

void random_color(Rng& rng) { glColor4ub(byte(rng), byte(rng), byte(rng), byte(rng)); }

void pixel_setup(const mgl::harness::SceneParams& p) {
  glViewport(0, 0, p.width, p.height);
  pixel_projection(p.width, p.height);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

constexpr int kCell = 4;

// Random destination colours in every cell of the window, blending off.
void destination(const mgl::harness::SceneParams& p, Rng& rng) {
  glDisable(GL_BLEND);
  for (int y = 0; y + kCell <= p.height; y += kCell)
    for (int x = 0; x + kCell <= p.width; x += kCell) {
      random_color(rng);
      glRecti(x, y, x + kCell, y + kCell);
    }
}

// Calls `state(i, j)` for each region of a cols x rows grid, then draws a random source
// colour over each of the region's cells.
template <typename State>
void regions(const mgl::harness::SceneParams& p, Rng& rng, int cols, int rows, State state) {
  const int rw = p.width / cols / kCell * kCell, rh = p.height / rows / kCell * kCell;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      state(i, j);
      for (int y = j * rh; y < (j + 1) * rh; y += kCell)
        for (int x = i * rw; x < (i + 1) * rw; x += kCell) {
          random_color(rng);
          glRecti(x, y, x + kCell, y + kCell);
        }
    }
}

void random_blend_color(Rng& rng) {
  // Not multiples of 1/255: the constant colour's conversion to 8 bits matters too.
  glBlendColor(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
}

}  // namespace

// llvmpipe compiles a shader variant for every blend state it meets (about 50 ms each
// here), so the scene does not walk all 210 factor pairs: each source factor meets three
// destination factors that rotate with the seed, and the complementary pairs (which
// llvmpipe could compute as one lerp) are always there.
MGL_SCENE(blend_factors, "Every source and destination factor of glBlendFunc, the seed picks the equation") {
  pixel_setup(p);
  Rng rng(p.seed);
  destination(p, rng);
  random_blend_color(rng);
  glBlendEquation(kEquations[p.seed % std::size(kEquations)]);
  glEnable(GL_BLEND);
  constexpr GLenum kComplementary[][2] = {
      {GL_ZERO, GL_ONE}, {GL_ONE, GL_ZERO}, {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR},
      {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}, {GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA},
      {GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA}, {GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR},
      {GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR}, {GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA}};
  constexpr int kPairsPerSource = 3;
  const int rotation = static_cast<int>(p.seed);
  regions(p, rng, kSourceCount, kPairsPerSource + 1, [&](int i, int j) {
    if (j < kPairsPerSource) {
      glBlendFunc(kSourceFactors[i], kSourceFactors[(i + rotation + 5 * j) % kDestinationCount]);
    } else {
      const auto& c = kComplementary[static_cast<std::size_t>(i) % std::size(kComplementary)];
      glBlendFunc(c[0], c[1]);
    }
  });
  glDisable(GL_BLEND);
}

MGL_SCENE(blend_separate, "glBlendFuncSeparate and glBlendEquationSeparate with random factors and equations per region") {
  pixel_setup(p);
  Rng rng(p.seed);
  destination(p, rng);
  random_blend_color(rng);
  glEnable(GL_BLEND);
  Rng state_rng(p.seed + 1000);
  regions(p, rng, 4, 4, [&](int, int) {
    glBlendFuncSeparate(kSourceFactors[state_rng.below(kSourceCount)], kSourceFactors[state_rng.below(kDestinationCount)],
                        kSourceFactors[state_rng.below(kSourceCount)], kSourceFactors[state_rng.below(kDestinationCount)]);
    // Half the regions with one equation, half with separate colour and alpha equations.
    const int n = static_cast<int>(std::size(kEquations));
    const GLenum rgb = kEquations[state_rng.below(n)];
    if (state_rng.below(2))
      glBlendEquation(rgb);
    else
      glBlendEquationSeparateEXT(rgb, kEquations[state_rng.below(n)]);
  });
  glDisable(GL_BLEND);
}

MGL_SCENE(blend_color_mask, "All 16 glColorMask combinations, blending off and on") {
  pixel_setup(p);
  Rng rng(p.seed);
  destination(p, rng);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  regions(p, rng, 8, 4, [](int i, int j) {
    const int m = i + 8 * (j & 1);
    glColorMask((m & 1) ? GL_TRUE : GL_FALSE, (m & 2) ? GL_TRUE : GL_FALSE, (m & 4) ? GL_TRUE : GL_FALSE,
                (m & 8) ? GL_TRUE : GL_FALSE);
    if (j >= 2)
      glEnable(GL_BLEND);
    else
      glDisable(GL_BLEND);
  });
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_BLEND);
}

MGL_SCENE(blend_smooth_depth, "Smooth-coloured translucent triangles, depth-tested, alpha-blended over a gradient") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.2f, 0.1f, 0.3f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  Rng rng(p.seed);
  const GLenum funcs[][2] = {{GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}, {GL_ONE, GL_ONE}, {GL_DST_COLOR, GL_ZERO},
                             {GL_SRC_ALPHA_SATURATE, GL_ONE}};
  for (int i = 0; i < 40; ++i) {
    glBlendFunc(funcs[i % 4][0], funcs[i % 4][1]);
    glBegin(GL_TRIANGLES);
    const float cx = rng.range(-1.0f, 1.0f), cy = rng.range(-1.0f, 1.0f), size = rng.log_range(0.1f, 1.2f);
    for (int v = 0; v < 3; ++v) {
      glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
      glVertex3f(cx + size * rng.range(-1.0f, 1.0f), cy + size * rng.range(-1.0f, 1.0f), rng.range(-0.9f, 0.9f));
    }
    glEnd();
  }
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
}

// Polygon stipple (§ 3.5.5) over triangles from a few pixels (the small-box walk) to most
// of the window, with depth, blending and colour masks: the stipple is a parameter of
// every walk, so it is tried under each kind of walk and fragment state.
MGL_SCENE(polygon_stipple_blend, "Stippled smooth triangles of many sizes, depth-tested, blended, under colour masks") {
  glViewport(0, 0, p.width, p.height);
  glClearColor(0.3f, 0.2f, 0.1f, 0.6f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_POLYGON_STIPPLE);
  Rng rng(p.seed);
  const GLenum funcs[][2] = {{GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}, {GL_ONE, GL_ONE}, {GL_SRC_ALPHA_SATURATE, GL_ONE},
                             {GL_ONE, GL_ZERO}};
  GLubyte pattern[128];
  for (int i = 0; i < 120; ++i) {
    if (i % 10 == 0) {
      for (GLubyte& b : pattern) b = static_cast<GLubyte>(rng.below(256));
      glPolygonStipple(pattern);
    }
    const int f = i % 4;
    if (f == 3)
      glDisable(GL_BLEND);
    else
      glEnable(GL_BLEND);
    glBlendFunc(funcs[f][0], funcs[f][1]);
    const bool masked = rng.below(4) == 0;
    glColorMask(GL_TRUE, masked ? GL_FALSE : GL_TRUE, GL_TRUE, masked ? GL_FALSE : GL_TRUE);
    glBegin(GL_TRIANGLES);
    const float cx = rng.range(-1.0f, 1.0f), cy = rng.range(-1.0f, 1.0f), size = rng.log_range(0.01f, 1.2f);
    for (int v = 0; v < 3; ++v) {
      glColor4f(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
      glVertex3f(cx + size * rng.range(-1.0f, 1.0f), cy + size * rng.range(-1.0f, 1.0f), rng.range(-0.9f, 0.9f));
    }
    glEnd();
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_POLYGON_STIPPLE);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
}
