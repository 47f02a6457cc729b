// The random-state scenes (#19): a seed chooses a few batches, each a random
// combination of the implemented state and a few random primitives, which
// random_state_scenes.cpp issues through GL. This header is side-neutral (no GL
// header): the scene includes it once per side, and tests/render/random_state_test.cpp
// includes it to print the state of a batch that disagrees. Choices are indices into
// the name tables below; the scene maps them onto the same GL enums in the same order.
//
// Every feature that lands later (textures, fog, stencil, pixels) joins the generator
// here and in the scene. State is left out only for a documented reason: a Mesa departure
// (tests/render/expected-differences.txt, clause and figure) or an open finding of #19,
// named at the place it is left out.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace random_state {

// SplitMix64, integer-only, as tests/scenes/scene_util.hpp's Rng: both sides get the
// same floats from the same seed.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed * 0xD1B54A32D192ED03ull + 0x9E3779B97F4A7C15ull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  float uniform() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }
  float range(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  int below(int n) { return static_cast<int>((next() >> 33) % static_cast<std::uint64_t>(n)); }
  bool chance(int percent) { return below(100) < percent; }

 private:
  std::uint64_t state_;
};

inline constexpr const char* kModes[] = {"GL_POINTS",         "GL_LINES",      "GL_LINE_STRIP", "GL_LINE_LOOP",
                                         "GL_TRIANGLES",      "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS",
                                         "GL_QUAD_STRIP",     "GL_POLYGON"};
inline constexpr const char* kDepthFuncs[] = {"GL_NEVER",  "GL_LESS",   "GL_EQUAL",  "GL_LEQUAL",
                                              "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS"};
inline constexpr const char* kFaces[] = {"GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"};
inline constexpr const char* kPolygonModes[] = {"GL_FILL", "GL_LINE", "GL_POINT"};
inline constexpr const char* kBlendFactors[] = {"GL_ZERO",
                                                "GL_ONE",
                                                "GL_SRC_COLOR",
                                                "GL_ONE_MINUS_SRC_COLOR",
                                                "GL_DST_COLOR",
                                                "GL_ONE_MINUS_DST_COLOR",
                                                "GL_SRC_ALPHA",
                                                "GL_ONE_MINUS_SRC_ALPHA",
                                                "GL_DST_ALPHA",
                                                "GL_ONE_MINUS_DST_ALPHA"};
inline constexpr const char* kEmissions[] = {"glBegin/glEnd", "glDrawArrays", "glDrawElements",
                                             "glInterleavedArrays(GL_C4F_N3F_V3F) + glDrawArrays",
                                             "a display list (GL_COMPILE, then glCallList)"};
inline constexpr const char* kProjections[] = {"glOrtho(-1.3, 1.3, -1.3, 1.3, -2, 2)",
                                               "glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 6), translated -3 in z",
                                               "glOrtho mirrored in x (glScalef(-1, 1, 1))",
                                               "glFrustum with vertices behind the eye (w < 0 before clipping)"};

inline constexpr int kMaxVertices = 24;
inline constexpr int kBatches = 3;  // per seed
inline constexpr int kMaxLights = 8;

struct Light {
  float position[4];  // w = 0: directional
  float diffuse[4], specular[4], ambient[4];
  float spot_cutoff;  // 180: no spot
  float spot_direction[3];
  float spot_exponent;
  float attenuation[3];
};

struct Batch {
  int mode = 4;
  int vertex_count = 3;
  bool flat = false;
  bool depth_test = false;
  int depth_func = 1;
  bool depth_mask = true;
  bool cull = false;
  int cull_face = 1;
  bool front_ccw = true;
  int front_mode = 0, back_mode = 0;
  float point_size = 1.0f, line_width = 1.0f;
  bool line_stipple = false;
  int stipple_factor = 1;
  std::uint16_t stipple_pattern = 0xFFFF;
  bool polygon_stipple = false;
  std::uint32_t polygon_pattern_seed = 0;
  bool point_smooth = false, line_smooth = false, polygon_smooth = false;
  bool offset = false;
  float offset_factor = 0.0f, offset_units = 0.0f;
  int clip_planes = 0;  // how many user planes, 0-2
  float plane[2][4] = {};
  bool scissor = false;
  int scissor_box[4] = {};  // in 1/64 of the window
  bool blend = false;
  int blend_src = 1, blend_dst = 0;
  bool color_mask[4] = {true, true, true, true};
  int emission = 0;
  int projection = 0;
  float rotation = 0.0f;  // degrees about (1, 1, 1)
  bool lighting = false;
  int light_count = 0;
  Light light[kMaxLights] = {};
  bool local_viewer = false, two_side = false, separate_specular = false;
  bool color_material = false;
  int color_material_face = 2, color_material_mode = 0;  // index into kColorMaterialModes
  float material_diffuse[4] = {}, material_specular[4] = {}, material_ambient[4] = {}, material_emission[4] = {};
  float shininess = 0.0f;
  float position[kMaxVertices][3] = {};
  float color[kMaxVertices][4] = {};
  float normal[kMaxVertices][3] = {};
};

inline constexpr const char* kColorMaterialModes[] = {"GL_AMBIENT_AND_DIFFUSE", "GL_DIFFUSE", "GL_AMBIENT",
                                                      "GL_SPECULAR", "GL_EMISSION"};

inline void random_color(Random& r, float* c, float alpha_lo = 0.0f) {
  for (int i = 0; i < 3; ++i) c[i] = r.uniform();
  c[3] = r.range(alpha_lo, 1.0f);
}

// Batch `index` of seed `seed`: its own stream, so a batch is the same drawn alone.
inline Batch make_batch(unsigned seed, int index) {
  Random r((static_cast<std::uint64_t>(seed) << 8) + static_cast<std::uint64_t>(index) + 1);
  Batch b;
  b.mode = r.below(10);
  static constexpr int kMinVertices[] = {1, 2, 2, 2, 3, 3, 3, 4, 4, 3};
  b.vertex_count = kMinVertices[b.mode] + r.below(kMaxVertices - kMinVertices[b.mode] + 1);
  b.flat = r.chance(50);
  b.depth_test = r.chance(60);
  b.depth_func = r.below(8);
  b.depth_mask = r.chance(75);
  b.cull = r.chance(25);
  b.cull_face = r.below(3);
  b.front_ccw = r.chance(70);
  b.front_mode = r.chance(60) ? 0 : 1 + r.below(2);
  b.back_mode = r.chance(60) ? 0 : 1 + r.below(2);
  b.point_size = r.chance(50) ? 1.0f : r.range(1.0f, 7.0f);
  b.line_width = r.chance(50) ? 1.0f : r.range(1.0f, 4.0f);
  b.line_stipple = r.chance(20);
  b.stipple_factor = 1 + r.below(3);
  b.stipple_pattern = static_cast<std::uint16_t>(r.below(65536));
  b.polygon_stipple = r.chance(15);
  b.polygon_pattern_seed = static_cast<std::uint32_t>(r.next());
  b.point_smooth = r.chance(10);
  b.line_smooth = r.chance(10);
  // Kept out: GL_POLYGON_SMOOTH, which llvmpipe draws aliased where § 3.5.6 gives edge
  // pixels their coverage (expected-differences.txt, polygon-smooth: 2.59 % of the
  // pixels of smooth_polygons_alpha); the draw is the same either way.
  b.polygon_smooth = r.chance(5) && false;
  b.offset = r.chance(20);
  b.offset_factor = r.range(-2.0f, 2.0f);
  b.offset_units = r.range(-4.0f, 4.0f);
  b.clip_planes = r.chance(80) ? 0 : 1 + r.below(2);
  for (auto& p : b.plane) {
    for (int i = 0; i < 3; ++i) p[i] = r.range(-1.0f, 1.0f);
    p[3] = r.range(-0.3f, 0.6f);
  }
  b.scissor = r.chance(20);
  b.scissor_box[0] = r.below(32), b.scissor_box[1] = r.below(32);
  b.scissor_box[2] = 8 + r.below(48), b.scissor_box[3] = 8 + r.below(48);
  b.blend = r.chance(30);
  b.blend_src = r.below(10);
  b.blend_dst = r.below(10);
  if (r.chance(15))
    for (bool& m : b.color_mask) m = r.chance(60);
  b.emission = r.below(5);
  b.projection = r.below(4);
  b.rotation = r.range(0.0f, 360.0f);
  // Smooth points and lines only in a seed's last batch: after them Mesa keeps drawing
  // with the shade model they were drawn with, against § 2.14.7 (expected-differences.txt,
  // shade-model-after-smooth: seeds 20, 25, 30, 46 and 59, 1.5-13.4 % of the pixels).
  if (index != kBatches - 1) b.point_smooth = b.line_smooth = false;
  // Kept out: polygon stipple when one face is filled and the other is not. Mesa's draw
  // module binds its stipple shader at the first filled triangle and leaves it bound, so
  // the points and lines of unfilled faces drawn after it are stippled, against § 3.5.4
  // (expected-differences.txt, stipple-on-unfilled-faces: 7 of 10 seeds of 1-102).
  if (b.polygon_stipple && (b.front_mode == 0) != (b.back_mode == 0)) b.polygon_stipple = false;
  b.lighting = r.chance(40);
  b.light_count = 1 + (r.chance(70) ? r.below(2) : r.below(kMaxLights));
  for (int i = 0; i < b.light_count; ++i) {
    Light& l = b.light[i];
    const int kind = r.below(3);  // directional, point, spot
    for (int k = 0; k < 3; ++k) l.position[k] = r.range(-2.0f, 2.0f);
    l.position[3] = kind == 0 ? 0.0f : 1.0f;
    random_color(r, l.diffuse), random_color(r, l.specular), random_color(r, l.ambient);
    for (float& c : l.ambient) c *= 0.3f;
    l.spot_cutoff = kind == 2 ? r.range(10.0f, 90.0f) : 180.0f;
    for (float& d : l.spot_direction) d = r.range(-1.0f, 1.0f);
    l.spot_exponent = r.range(0.0f, 20.0f);
    l.attenuation[0] = 1.0f, l.attenuation[1] = r.chance(50) ? r.range(0.0f, 0.5f) : 0.0f;
    l.attenuation[2] = r.chance(30) ? r.range(0.0f, 0.3f) : 0.0f;
  }
  b.local_viewer = r.chance(30);
  b.two_side = r.chance(30);
  b.separate_specular = r.chance(30);
  b.color_material = r.chance(30);
  b.color_material_face = r.below(3);
  b.color_material_mode = r.below(5);
  // Kept out: colour material on the back face alone under two-sided lighting. Mesa's
  // vertex program writes only the red channel of the tracked back products
  // (expected-differences.txt, color-material-back-only: seed 278, 96.95 % exact). Both
  // faces are tracked instead (no random number is drawn for it).
  if (b.two_side && b.color_material_face == 1) b.color_material_face = 2;
  random_color(r, b.material_diffuse), random_color(r, b.material_specular), random_color(r, b.material_ambient);
  random_color(r, b.material_emission);
  for (int i = 0; i < 3; ++i) b.material_emission[i] *= 0.3f;
  b.shininess = r.range(0.0f, 100.0f);
  for (int v = 0; v < b.vertex_count; ++v) {
    // Near a point of its own batch-wide spread, so most primitives are small or medium.
    const float spread = r.chance(30) ? 1.2f : 0.5f;
    for (int k = 0; k < 2; ++k) b.position[v][k] = (v > 0 ? b.position[0][k] : 0.0f) + r.range(-spread, spread);
    b.position[v][2] = r.range(-1.0f, 1.0f);
    random_color(r, b.color[v], b.blend ? 0.0f : 1.0f);
    const float nx = r.range(-1.0f, 1.0f), ny = r.range(-1.0f, 1.0f), nz = r.range(0.2f, 1.0f);
    const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
    b.normal[v][0] = nx / len, b.normal[v][1] = ny / len, b.normal[v][2] = nz / len;
  }
  return b;
}

// The GL state of a batch as the calls that set it, for reproducing a disagreement.
inline std::string describe(const Batch& b) {
  std::string s;
  char buf[256];
  const auto add = [&](const char* fmt, auto... args) {
    std::snprintf(buf, sizeof buf, fmt, args...);
    s += buf;
  };
  const auto on = [](bool v) { return v ? "glEnable" : "glDisable"; };
  add("  %d vertices as %s through %s; projection %s, rotated %.3f degrees about (1, 1, 1)\n", b.vertex_count,
      kModes[b.mode], kEmissions[b.emission], kProjections[b.projection], static_cast<double>(b.rotation));
  add("  glShadeModel(%s); %s(GL_DEPTH_TEST), glDepthFunc(%s), glDepthMask(%d)\n", b.flat ? "GL_FLAT" : "GL_SMOOTH",
      on(b.depth_test), kDepthFuncs[b.depth_func], b.depth_mask);
  add("  %s(GL_CULL_FACE), glCullFace(%s), glFrontFace(%s); glPolygonMode front %s, back %s\n", on(b.cull),
      kFaces[b.cull_face], b.front_ccw ? "GL_CCW" : "GL_CW", kPolygonModes[b.front_mode], kPolygonModes[b.back_mode]);
  add("  glPointSize(%.4f), glLineWidth(%.4f); %s(GL_LINE_STIPPLE) glLineStipple(%d, 0x%04X); "
      "%s(GL_POLYGON_STIPPLE) (pattern from %u)\n",
      static_cast<double>(b.point_size), static_cast<double>(b.line_width), on(b.line_stipple), b.stipple_factor,
      b.stipple_pattern, on(b.polygon_stipple), b.polygon_pattern_seed);
  add("  smooth points %d, lines %d, polygons %d; polygon offset %d (factor %.4f, units %.4f) for fill, line, point\n",
      b.point_smooth, b.line_smooth, b.polygon_smooth, b.offset, static_cast<double>(b.offset_factor),
      static_cast<double>(b.offset_units));
  add("  %d user clip planes; %s(GL_SCISSOR_TEST) box (%d, %d, %d, %d)/64 of the window\n", b.clip_planes,
      on(b.scissor), b.scissor_box[0], b.scissor_box[1], b.scissor_box[2], b.scissor_box[3]);
  add("  %s(GL_BLEND) glBlendFunc(%s, %s); glColorMask(%d, %d, %d, %d)\n", on(b.blend), kBlendFactors[b.blend_src],
      kBlendFactors[b.blend_dst], b.color_mask[0], b.color_mask[1], b.color_mask[2], b.color_mask[3]);
  if (b.lighting) {
    add("  lighting: %d lights (", b.light_count);
    for (int i = 0; i < b.light_count; ++i)
      add("%s%s", i ? ", " : "",
          b.light[i].position[3] == 0.0f ? "directional" : b.light[i].spot_cutoff < 180.0f ? "spot" : "point");
    add("), local viewer %d, two-sided %d, separate specular %d, colour material %d (%s, %s), shininess %.3f\n",
        b.local_viewer, b.two_side, b.separate_specular, b.color_material, kFaces[b.color_material_face],
        kColorMaterialModes[b.color_material_mode], static_cast<double>(b.shininess));
  } else {
    add("  no lighting\n");
  }
  return s;
}

}  // namespace random_state
