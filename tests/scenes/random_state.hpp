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
  // Kept out: smooth lines with faces drawn as lines, or smooth points with faces drawn as
  // points, when the other face is drawn otherwise. Mesa's draw module renders the whole
  // draw with its aaline or aapoint fragment shader once the first such primitive passes,
  // so the other face's triangles or points get a coverage they do not have, or are
  // discarded (expected-differences.txt, smooth-outlines-with-filled-faces:
  // finding_smooth_lines_filled_faces 74.22, 75.10 and 99.85 % exact; seeds 59, 234, 237,
  // 319 and 344).
  if (b.mode >= 4 && b.front_mode != b.back_mode) {
    if (b.front_mode == 1 || b.back_mode == 1) b.line_smooth = false;
    if (b.front_mode == 2 || b.back_mode == 2) b.point_smooth = false;
  }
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

// The feature groups that joined the generator after the first one (#19): each adds its
// state to a batch from a stream of its own, so the first group's batches (and every seed
// number recorded for them) stay what they were. A group's scene (random_state_<name>)
// draws make_batch's state plus its extras; "all" draws every group's extras together.
enum Group : unsigned { kBase = 0, kTexture = 1, kFog = 2, kFragment = 4, kRaster = 8, kAll = 15 };
inline constexpr const char* kGroupNames[] = {"base", "texture", "fog", "fragment", "raster", "all"};
inline constexpr unsigned kGroups[] = {kBase, kTexture, kFog, kFragment, kRaster, kAll};

inline constexpr const char* kTargets[] = {"GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP"};
inline constexpr const char* kInternalFormats[] = {"GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA",
                                                   "GL_INTENSITY", "GL_ALPHA", "GL_RGB5", "GL_RGBA4"};
inline constexpr const char* kMinFilters[] = {"GL_NEAREST",
                                              "GL_LINEAR",
                                              "GL_NEAREST_MIPMAP_NEAREST",
                                              "GL_LINEAR_MIPMAP_NEAREST",
                                              "GL_NEAREST_MIPMAP_LINEAR",
                                              "GL_LINEAR_MIPMAP_LINEAR"};
inline constexpr const char* kWraps[] = {"GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER",
                                         "GL_MIRRORED_REPEAT"};
inline constexpr const char* kEnvModes[] = {"GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_REPLACE", "GL_ADD",
                                            "GL_COMBINE"};
inline constexpr const char* kCombineRgb[] = {"GL_REPLACE",  "GL_MODULATE", "GL_ADD",      "GL_ADD_SIGNED",
                                              "GL_INTERPOLATE", "GL_SUBTRACT", "GL_DOT3_RGB", "GL_DOT3_RGBA"};
inline constexpr const char* kSources[] = {"GL_TEXTURE", "GL_CONSTANT", "GL_PRIMARY_COLOR", "GL_PREVIOUS",
                                           "GL_TEXTURE0", "GL_TEXTURE1"};
inline constexpr const char* kRgbOperands[] = {"GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA",
                                               "GL_ONE_MINUS_SRC_ALPHA"};
inline constexpr const char* kTexGenModes[] = {"GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP", "GL_NORMAL_MAP",
                                               "GL_REFLECTION_MAP"};
inline constexpr const char* kFogModes[] = {"GL_LINEAR", "GL_EXP", "GL_EXP2"};
inline constexpr const char* kHints[] = {"GL_DONT_CARE", "GL_FASTEST", "GL_NICEST"};
inline constexpr const char* kStencilOps[] = {"GL_KEEP", "GL_ZERO",      "GL_REPLACE",  "GL_INCR",
                                              "GL_DECR", "GL_INVERT",    "GL_INCR_WRAP", "GL_DECR_WRAP"};
inline constexpr const char* kLogicOps[] = {"GL_CLEAR", "GL_AND",   "GL_AND_REVERSE", "GL_COPY",
                                            "GL_AND_INVERTED", "GL_NOOP", "GL_XOR", "GL_OR",
                                            "GL_NOR",   "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE",
                                            "GL_COPY_INVERTED", "GL_OR_INVERTED", "GL_NAND", "GL_SET"};
inline constexpr const char* kAccumOps[] = {"GL_ACCUM", "GL_LOAD", "GL_ADD", "GL_MULT"};

inline constexpr int kUnits = 2;

struct TextureUnit {
  bool enabled = false;
  int target = 1;
  int size_log2[3] = {2, 2, 1};
  int internal_format = 0;
  bool mipmapped = false;
  int min_filter = 1;
  bool mag_linear = false;
  int wrap[3] = {};
  float border[4] = {};
  int env_mode = 0;
  float env_color[4] = {};
  int combine_rgb = 1, combine_alpha = 1;
  int source_rgb[3] = {}, source_alpha[3] = {};
  int operand_rgb[3] = {}, operand_alpha[3] = {};
  int rgb_scale = 1, alpha_scale = 1;
  bool texgen[4] = {};  // s, t, r, q
  int texgen_mode[4] = {};
  float texgen_plane[4][4] = {};
  bool matrix = false;
  float matrix_rotation = 0.0f, matrix_scale[3] = {1, 1, 1}, matrix_translate[3] = {};
  std::uint32_t image_seed = 0;
  float coord[kMaxVertices][4] = {};
};

struct Extras {
  unsigned groups = 0;
  TextureUnit unit[kUnits];
  bool fog = false;
  int fog_mode = 0, fog_hint = 0;
  bool fog_coord_source = false;  // GL_FOG_COORD from glFogCoord, else the fragment depth
  float fog_color[4] = {}, fog_density = 1.0f, fog_start = 0.0f, fog_end = 1.0f;
  float fog_coord[kMaxVertices] = {};
  bool alpha_test = false;
  int alpha_func = 0;
  float alpha_ref = 0.0f;
  bool stencil_test = false;
  int stencil_func = 0, stencil_ref = 0;
  unsigned stencil_value_mask = 0xFF, stencil_write_mask = 0xFF;
  int stencil_ops[3] = {};  // sfail, zfail, zpass
  bool logic_op = false;
  int logic_op_mode = 3;
  int bitmaps = 0;  // glBitmap calls after the batch's primitives
  bool window_pos = false;
  float raster_pos[3] = {};
  int bitmap_size[2] = {8, 8};
  float bitmap_origin[2] = {}, bitmap_move[2] = {};
  std::uint32_t bitmap_seed = 0;
  float raster_color[4] = {};
  int accum_op = -1;  // after the batch, with accum_value; -1: none
  float accum_value = 1.0f;
  bool accum_return = false;
  float return_value = 1.0f;
};

// The extras of batch `index` of `seed` for the groups in `groups`: each group draws
// from its own stream, so a group's state is the same whichever others join it.
inline Extras make_extras(unsigned seed, int index, unsigned groups, const Batch& b) {
  Extras e;
  e.groups = groups;
  const auto stream = [&](std::uint64_t salt) {
    return Random(((static_cast<std::uint64_t>(seed) << 8) + static_cast<std::uint64_t>(index) + 1) ^ (salt << 40));
  };
  if (groups & kTexture) {
    Random r = stream(1);
    for (int u = 0; u < kUnits; ++u) {
      TextureUnit& t = e.unit[u];
      t.enabled = u == 0 ? r.chance(85) : r.chance(40);
      t.target = r.chance(55) ? 1 : r.below(4);
      for (int& s : t.size_log2) s = r.below(t.target == 2 ? 3 : 5);
      if (t.target == 3) t.size_log2[1] = t.size_log2[0];  // cube faces are square
      t.internal_format = r.below(8);
      t.mipmapped = r.chance(50);
      t.min_filter = r.below(t.mipmapped ? 6 : 2);
      t.mag_linear = r.chance(50);
      for (int& w : t.wrap) w = r.below(5);
      random_color(r, t.border);
      t.env_mode = r.below(6);
      random_color(r, t.env_color);
      t.combine_rgb = r.below(8);
      t.combine_alpha = r.below(6);
      for (int i = 0; i < 3; ++i) {
        // TEXTUREn only of a unit that samples: GL_ARB_texture_env_crossbar leaves a
        // disabled unit's colour undefined.
        t.source_rgb[i] = r.below(6), t.source_alpha[i] = r.below(6);
        t.operand_rgb[i] = r.below(4), t.operand_alpha[i] = r.below(2);
      }
      static constexpr int kScales[] = {1, 1, 2, 4};
      t.rgb_scale = kScales[r.below(4)], t.alpha_scale = kScales[r.below(4)];
      for (int c = 0; c < 4; ++c) {
        t.texgen[c] = r.chance(c < 3 ? 25 : 10);
        // SPHERE_MAP only for s and t, NORMAL_MAP and REFLECTION_MAP for s, t, r (§ 2.11.4).
        t.texgen_mode[c] = r.below(c < 2 ? 5 : c == 2 ? 5 : 2);
        if (c == 2 && t.texgen_mode[c] == 2) t.texgen_mode[c] = 3;
        for (float& x : t.texgen_plane[c]) x = r.range(-1.5f, 1.5f);
      }
      t.matrix = r.chance(30);
      t.matrix_rotation = r.range(0.0f, 360.0f);
      for (float& x : t.matrix_scale) x = r.range(-2.0f, 2.0f);
      for (float& x : t.matrix_translate) x = r.range(-1.0f, 1.0f);
      t.image_seed = static_cast<std::uint32_t>(r.next());
      const float spread = r.chance(30) ? 4.0f : 1.5f;
      for (int v = 0; v < b.vertex_count; ++v) {
        for (int c = 0; c < 3; ++c) t.coord[v][c] = r.range(-0.5f * spread + 0.5f, 0.5f * spread + 0.5f);
        t.coord[v][3] = r.chance(80) ? 1.0f : r.range(0.5f, 2.0f);
      }
    }
    for (int u = 0; u < kUnits; ++u)
      for (int i = 0; i < 3; ++i)
        for (int* s : {&e.unit[u].source_rgb[i], &e.unit[u].source_alpha[i]})
          if (*s >= 4 && !e.unit[*s - 4].enabled) *s = 0;
  }
  if (groups & kFog) {
    Random r = stream(2);
    e.fog = r.chance(85);
    e.fog_mode = r.below(3);
    e.fog_hint = r.below(3);
    e.fog_coord_source = r.chance(40);
    random_color(r, e.fog_color);
    e.fog_density = r.range(0.0f, 2.0f);
    e.fog_start = r.range(-1.0f, 3.0f);
    e.fog_end = e.fog_start + (r.chance(10) ? 0.0f : r.range(-1.0f, 4.0f));
    for (int v = 0; v < b.vertex_count; ++v) e.fog_coord[v] = r.range(-1.0f, 4.0f);
  }
  if (groups & kFragment) {
    Random r = stream(3);
    e.alpha_test = r.chance(40);
    e.alpha_func = r.below(8);
    e.alpha_ref = r.chance(20) ? static_cast<float>(r.below(256)) / 255.0f : r.range(-0.1f, 1.1f);
    e.stencil_test = r.chance(50);
    e.stencil_func = r.below(8);
    e.stencil_ref = r.chance(10) ? r.below(600) - 100 : r.below(256);
    e.stencil_value_mask = r.chance(60) ? 0xFFu : static_cast<unsigned>(r.next());
    e.stencil_write_mask = r.chance(60) ? 0xFFu : static_cast<unsigned>(r.next());
    for (int& op : e.stencil_ops) op = r.below(8);
    e.logic_op = r.chance(25);
    e.logic_op_mode = r.below(16);
  }
  if (groups & kRaster) {
    Random r = stream(4);
    e.bitmaps = r.chance(60) ? 1 + r.below(6) : 0;
    e.window_pos = r.chance(30);
    for (int k = 0; k < 2; ++k) e.raster_pos[k] = e.window_pos ? r.range(-4.0f, 68.0f) : r.range(-1.4f, 1.4f);
    e.raster_pos[2] = e.window_pos ? r.range(0.0f, 1.0f) : r.range(-1.0f, 1.0f);
    e.bitmap_size[0] = 1 + r.below(20), e.bitmap_size[1] = 1 + r.below(20);
    for (float& x : e.bitmap_origin) x = r.range(-4.0f, 8.0f);
    for (float& x : e.bitmap_move) x = r.range(-3.0f, 12.0f);
    e.bitmap_seed = static_cast<std::uint32_t>(r.next());
    random_color(r, e.raster_color);
    e.accum_op = r.chance(40) ? r.below(4) : -1;
    e.accum_value = r.range(-1.0f, 2.0f);
    e.accum_return = r.chance(50);
    e.return_value = r.range(0.0f, 2.0f);
  }
  return e;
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


inline std::string describe(const Extras& e) {
  std::string s;
  char buf[320];
  const auto add = [&](const char* fmt, auto... args) {
    std::snprintf(buf, sizeof buf, fmt, args...);
    s += buf;
  };
  const auto d = [](float f) { return static_cast<double>(f); };
  if (e.groups & kTexture)
    for (int u = 0; u < kUnits; ++u) {
      const TextureUnit& t = e.unit[u];
      if (!t.enabled) {
        add("  unit %d: no texture\n", u);
        continue;
      }
      add("  unit %d: %s %dx%dx%d %s, %s, min %s, mag %s, wrap %s %s %s; env %s", u, kTargets[t.target],
          1 << t.size_log2[0], 1 << t.size_log2[1], 1 << t.size_log2[2], kInternalFormats[t.internal_format],
          t.mipmapped ? "mipmapped" : "one level", kMinFilters[t.min_filter], t.mag_linear ? "GL_LINEAR" : "GL_NEAREST",
          kWraps[t.wrap[0]], kWraps[t.wrap[1]], kWraps[t.wrap[2]], kEnvModes[t.env_mode]);
      if (t.env_mode == 5)
        add(" (%s/%s, rgb %s %s %s (%s %s %s), alpha %s %s %s, scales %d %d)", kCombineRgb[t.combine_rgb],
            kCombineRgb[t.combine_alpha], kSources[t.source_rgb[0]], kSources[t.source_rgb[1]],
            kSources[t.source_rgb[2]], kRgbOperands[t.operand_rgb[0]], kRgbOperands[t.operand_rgb[1]],
            kRgbOperands[t.operand_rgb[2]], kSources[t.source_alpha[0]], kSources[t.source_alpha[1]],
            kSources[t.source_alpha[2]], t.rgb_scale, t.alpha_scale);
      add("\n    texgen");
      for (int c = 0; c < 4; ++c) add(" %c:%s", "strq"[c], t.texgen[c] ? kTexGenModes[t.texgen_mode[c]] : "off");
      add("; texture matrix %s (rotation %.3f, scale %.3f %.3f %.3f)\n", t.matrix ? "on" : "off", d(t.matrix_rotation),
          d(t.matrix_scale[0]), d(t.matrix_scale[1]), d(t.matrix_scale[2]));
    }
  if (e.groups & kFog)
    add("  %s(GL_FOG) %s, density %.4f, start %.4f, end %.4f, source %s, hint %s\n", e.fog ? "glEnable" : "glDisable",
        kFogModes[e.fog_mode], d(e.fog_density), d(e.fog_start), d(e.fog_end),
        e.fog_coord_source ? "GL_FOG_COORD" : "GL_FRAGMENT_DEPTH", kHints[e.fog_hint]);
  if (e.groups & kFragment)
    add("  alpha test %d (%s, %.4f); stencil test %d (%s, ref %d, mask 0x%02X, write 0x%02X, ops %s %s %s); "
        "logic op %d (%s)\n",
        e.alpha_test, kDepthFuncs[e.alpha_func], d(e.alpha_ref), e.stencil_test, kDepthFuncs[e.stencil_func],
        e.stencil_ref, e.stencil_value_mask & 0xFF, e.stencil_write_mask & 0xFF, kStencilOps[e.stencil_ops[0]],
        kStencilOps[e.stencil_ops[1]], kStencilOps[e.stencil_ops[2]], e.logic_op, kLogicOps[e.logic_op_mode]);
  if (e.groups & kRaster)
    add("  %d bitmaps %dx%d at %s(%.3f, %.3f, %.3f), origin (%.3f, %.3f), move (%.3f, %.3f); accum %s %.4f, "
        "return %d %.4f\n",
        e.bitmaps, e.bitmap_size[0], e.bitmap_size[1], e.window_pos ? "glWindowPos" : "glRasterPos",
        d(e.raster_pos[0]), d(e.raster_pos[1]), d(e.raster_pos[2]), d(e.bitmap_origin[0]), d(e.bitmap_origin[1]),
        d(e.bitmap_move[0]), d(e.bitmap_move[1]), e.accum_op < 0 ? "none" : kAccumOps[e.accum_op], d(e.accum_value),
        e.accum_return, d(e.return_value));
  return s;
}

}  // namespace random_state
