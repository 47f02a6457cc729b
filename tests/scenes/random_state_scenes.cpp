// The random-state scene (#19): batches of random state and primitives from
// random_state.hpp, issued through GL. Each batch sets every state it uses and resets
// it afterwards, so a batch draws the same alone as after the others (the reduction of
// a disagreeing seed relies on it).
// Mesa's gl.h declares GL 1.4 commands (glFogCoordf, glWindowPos) only with GL_GLEXT_PROTOTYPES.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "random_state.hpp"
#include "scene.hpp"
#include "scene_util.hpp"

#include <algorithm>
#include <vector>

namespace {

using random_state::Batch;
using random_state::Extras;
using random_state::TextureUnit;

constexpr GLenum kModes[] = {GL_POINTS,         GL_LINES,        GL_LINE_STRIP, GL_LINE_LOOP,  GL_TRIANGLES,
                             GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,      GL_QUAD_STRIP, GL_POLYGON};
constexpr GLenum kDepthFuncs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
constexpr GLenum kFaces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
constexpr GLenum kPolygonModes[] = {GL_FILL, GL_LINE, GL_POINT};
constexpr GLenum kBlendFactors[] = {GL_ZERO,      GL_ONE,
                                    GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR,
                                    GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
                                    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
                                    GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA};
constexpr GLenum kColorMaterialModes[] = {GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE, GL_AMBIENT, GL_SPECULAR, GL_EMISSION};
constexpr GLenum kTargets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
constexpr GLenum kInternalFormats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                       GL_INTENSITY, GL_ALPHA, GL_RGB5, GL_RGBA4};
constexpr GLenum kMinFilters[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                  GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
constexpr GLenum kWraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
constexpr GLenum kEnvModes[] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD, GL_COMBINE};
constexpr GLenum kCombine[] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT,
                               GL_DOT3_RGB, GL_DOT3_RGBA};
constexpr GLenum kSources[] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE1};
constexpr GLenum kRgbOperands[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
constexpr GLenum kTexGenModes[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_NORMAL_MAP, GL_REFLECTION_MAP};
constexpr GLenum kFogModes[] = {GL_LINEAR, GL_EXP, GL_EXP2};
constexpr GLenum kHints[] = {GL_DONT_CARE, GL_FASTEST, GL_NICEST};
constexpr GLenum kStencilOps[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
constexpr GLenum kLogicOps[] = {GL_CLEAR,         GL_AND,  GL_AND_REVERSE, GL_COPY,          GL_AND_INVERTED, GL_NOOP,
                                GL_XOR,           GL_OR,   GL_NOR,         GL_EQUIV,         GL_INVERT,       GL_OR_REVERSE,
                                GL_COPY_INVERTED, GL_OR_INVERTED, GL_NAND, GL_SET};
constexpr GLenum kAccumOps[] = {GL_ACCUM, GL_LOAD, GL_ADD, GL_MULT};
constexpr GLenum kTexGenCoords[] = {GL_S, GL_T, GL_R, GL_Q};
constexpr GLenum kTexGenEnables[] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};

void set(GLenum cap, bool on) { on ? glEnable(cap) : glDisable(cap); }

void projection(const Batch& b) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  switch (b.projection) {
    case 0: glOrtho(-1.3, 1.3, -1.3, 1.3, -2.0, 2.0); break;
    case 1: glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 6.0); break;
    case 2:
      glOrtho(-1.3, 1.3, -1.3, 1.3, -2.0, 2.0);
      glScalef(-1.0f, 1.0f, 1.0f);
      break;
    default: glFrustum(-0.6, 0.6, -0.6, 0.6, 0.5, 6.0); break;
  }
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (b.projection == 1) glTranslatef(0.0f, 0.0f, -3.0f);
  if (b.projection == 3) glTranslatef(0.0f, 0.0f, -1.2f);  // some vertices reach behind the eye
}

void lighting(const Batch& b) {
  set(GL_LIGHTING, b.lighting);
  if (!b.lighting) return;
  // Lights are given under the batch's modelview before its rotation, as are the clip planes.
  for (int i = 0; i < random_state::kMaxLights; ++i) {
    const GLenum light = GL_LIGHT0 + static_cast<GLenum>(i);
    set(light, i < b.light_count);
    if (i >= b.light_count) continue;
    const random_state::Light& l = b.light[i];
    glLightfv(light, GL_POSITION, l.position);
    glLightfv(light, GL_DIFFUSE, l.diffuse);
    glLightfv(light, GL_SPECULAR, l.specular);
    glLightfv(light, GL_AMBIENT, l.ambient);
    glLightf(light, GL_SPOT_CUTOFF, l.spot_cutoff);
    glLightfv(light, GL_SPOT_DIRECTION, l.spot_direction);
    glLightf(light, GL_SPOT_EXPONENT, l.spot_exponent);
    glLightf(light, GL_CONSTANT_ATTENUATION, l.attenuation[0]);
    glLightf(light, GL_LINEAR_ATTENUATION, l.attenuation[1]);
    glLightf(light, GL_QUADRATIC_ATTENUATION, l.attenuation[2]);
  }
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, b.local_viewer);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, b.two_side);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, b.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, b.material_diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, b.material_specular);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, b.material_ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, b.material_emission);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, b.shininess);
  // Colour material is enabled after the glMaterial calls, as programs do; every vertex
  // then gives its colour (the tracked properties follow it from the first vertex on).
  // The state of Mesa's material right after glEnable(GL_COLOR_MATERIAL), before any
  // colour (#19's colormat.c finding), is therefore not exercised here.
  glColorMaterial(kFaces[b.color_material_face], kColorMaterialModes[b.color_material_mode]);
  set(GL_COLOR_MATERIAL, b.color_material);
}

void reset() {
  for (GLenum cap : {GL_DEPTH_TEST, GL_CULL_FACE, GL_LINE_STIPPLE, GL_POLYGON_STIPPLE, GL_POINT_SMOOTH, GL_LINE_SMOOTH,
                     GL_POLYGON_SMOOTH, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT,
                     GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_SCISSOR_TEST, GL_BLEND, GL_LIGHTING, GL_COLOR_MATERIAL})
    glDisable(cap);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPointSize(1.0f);
  glLineWidth(1.0f);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
}

// One level of a texture image (or of a cube face): random RGBA texels, the internal
// format picks its components.
void upload_level(const TextureUnit& t, Rng& rng, GLenum target, int level) {
  const int w = std::max(1, (1 << t.size_log2[0]) >> level);
  const int h = t.target == 0 ? 1 : std::max(1, (1 << (t.target == 3 ? t.size_log2[0] : t.size_log2[1])) >> level);
  const int d = t.target == 2 ? std::max(1, (1 << t.size_log2[2]) >> level) : 1;
  std::vector<GLubyte> texels(static_cast<std::size_t>(w * h * d * 4));
  for (GLubyte& v : texels) v = static_cast<GLubyte>(rng.below(256));
  const GLint internal = static_cast<GLint>(kInternalFormats[t.internal_format]);
  switch (t.target) {
    case 0: glTexImage1D(target, level, internal, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data()); break;
    case 2: glTexImage3D(target, level, internal, w, h, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data()); break;
    default: glTexImage2D(target, level, internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data()); break;
  }
}

// The texture state of the batch's units; returns the names to delete afterwards.
void textures(const Extras& e, GLuint* names) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int u = 0; u < random_state::kUnits; ++u) {
    const TextureUnit& t = e.unit[u];
    names[u] = 0;
    if (!t.enabled) continue;
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(u));
    const GLenum target = kTargets[t.target];
    glGenTextures(1, &names[u]);
    glBindTexture(target, names[u]);
    Rng rng(t.image_seed);
    int levels = 1;
    if (t.mipmapped) {
      int largest = t.size_log2[0];
      if (t.target == 1) largest = std::max(largest, t.size_log2[1]);
      if (t.target == 2) largest = std::max({largest, t.size_log2[1], t.size_log2[2]});
      levels = largest + 1;
    }
    for (int level = 0; level < levels; ++level) {
      if (t.target == 3) {
        for (GLenum face = 0; face < 6; ++face) upload_level(t, rng, GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level);
      } else {
        upload_level(t, rng, target, level);
      }
    }
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(kMinFilters[t.min_filter]));
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, t.mag_linear ? GL_LINEAR : GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, static_cast<GLint>(kWraps[t.wrap[0]]));
    glTexParameteri(target, GL_TEXTURE_WRAP_T, static_cast<GLint>(kWraps[t.wrap[1]]));
    glTexParameteri(target, GL_TEXTURE_WRAP_R, static_cast<GLint>(kWraps[t.wrap[2]]));
    glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, t.border);
    glEnable(target);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLint>(kEnvModes[t.env_mode]));
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, t.env_color);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, static_cast<GLint>(kCombine[t.combine_rgb]));
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLint>(kCombine[t.combine_alpha]));
    for (GLenum i = 0; i < 3; ++i) {
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + i, static_cast<GLint>(kSources[t.source_rgb[i]]));
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + i, static_cast<GLint>(kSources[t.source_alpha[i]]));
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, static_cast<GLint>(kRgbOperands[t.operand_rgb[i]]));
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, static_cast<GLint>(kRgbOperands[2 + t.operand_alpha[i]]));
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, t.rgb_scale);
    glTexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, t.alpha_scale);
    // Eye planes are taken under the batch's modelview before its rotation, as the lights.
    for (int c = 0; c < 4; ++c) {
      glTexGeni(kTexGenCoords[c], GL_TEXTURE_GEN_MODE, static_cast<GLint>(kTexGenModes[t.texgen_mode[c]]));
      glTexGenfv(kTexGenCoords[c], GL_OBJECT_PLANE, t.texgen_plane[c]);
      glTexGenfv(kTexGenCoords[c], GL_EYE_PLANE, t.texgen_plane[c]);
      set(kTexGenEnables[c], t.texgen[c]);
    }
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    if (t.matrix) {
      glTranslatef(t.matrix_translate[0], t.matrix_translate[1], t.matrix_translate[2]);
      glRotatef(t.matrix_rotation, 0.3f, 0.5f, 1.0f);
      glScalef(t.matrix_scale[0], t.matrix_scale[1], t.matrix_scale[2]);
    }
    glMatrixMode(GL_MODELVIEW);
  }
  glActiveTexture(GL_TEXTURE0);
}

void fog(const Extras& e) {
  set(GL_FOG, e.fog);
  glFogi(GL_FOG_MODE, static_cast<GLint>(kFogModes[e.fog_mode]));
  glFogf(GL_FOG_DENSITY, e.fog_density);
  glFogf(GL_FOG_START, e.fog_start);
  glFogf(GL_FOG_END, e.fog_end);
  glFogfv(GL_FOG_COLOR, e.fog_color);
  glFogi(GL_FOG_COORD_SRC, e.fog_coord_source ? GL_FOG_COORD : GL_FRAGMENT_DEPTH);
  glHint(GL_FOG_HINT, kHints[e.fog_hint]);
}

void fragment_tests(const Extras& e) {
  set(GL_ALPHA_TEST, e.alpha_test);
  glAlphaFunc(kDepthFuncs[e.alpha_func], e.alpha_ref);
  set(GL_STENCIL_TEST, e.stencil_test);
  glStencilFunc(kDepthFuncs[e.stencil_func], e.stencil_ref, e.stencil_value_mask);
  glStencilMask(e.stencil_write_mask);
  glStencilOp(kStencilOps[e.stencil_ops[0]], kStencilOps[e.stencil_ops[1]], kStencilOps[e.stencil_ops[2]]);
  set(GL_COLOR_LOGIC_OP, e.logic_op);
  glLogicOp(kLogicOps[e.logic_op_mode]);
}

// After the batch's primitives, under its state: bitmaps at a raster position, then the
// accumulation buffer.
void raster(const Batch& b, const Extras& e) {
  if (e.bitmaps > 0) {
    // Kept out: lit raster positions, not implemented yet (README, "Not there yet").
    glDisable(GL_LIGHTING);
    glColor4fv(e.raster_color);
    // The current values an array draw left are indeterminate (§ 2.8): given again.
    for (GLenum u = 0; u < random_state::kUnits; ++u) glMultiTexCoord4fv(GL_TEXTURE0 + u, e.unit[u].coord[0]);
    glFogCoordf(e.fog_coord[0]);
    glNormal3fv(b.normal[0]);
    if (e.window_pos)
      glWindowPos3f(e.raster_pos[0], e.raster_pos[1], e.raster_pos[2]);
    else
      glRasterPos3fv(e.raster_pos);
    const int w = e.bitmap_size[0], h = e.bitmap_size[1];
    std::vector<GLubyte> bits(static_cast<std::size_t>((w + 7) / 8 * h));
    Rng rng(e.bitmap_seed);
    for (GLubyte& v : bits) v = static_cast<GLubyte>(rng.below(256));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Kept out: textured bitmaps. § 3.7 textures them at the raster position's
    // coordinates; Mesa's fragment program reads a unit whose coordinates the batch's
    // draw varied from the bitmap quad's own coordinates, stretching the texture over its
    // bitmap cache (expected-differences.txt, bitmap-texture-coordinates: 37 of the 43
    // disagreeing seeds of the first 250 of the group of every feature;
    // finding_bitmap_textured_varying, 91.50 and 83.01 % exact). The bitmaps are drawn
    // with the units' targets disabled.
    for (GLenum u = random_state::kUnits; u-- > 0;) {
      glActiveTexture(GL_TEXTURE0 + u);
      for (GLenum target : kTargets) glDisable(target);
    }
    // Mesa draws its cached bitmaps with the state of the next draw, not their own
    // (expected-differences.txt, bitmap-cache-state: 2.07 and 8.17 % of bitmap_text's
    // pixels without a flush between state changes); the flush draws them under theirs.
    // It follows every bitmap: Mesa ORs the bits of consecutive bitmaps into one cache
    // and draws an overlap once, where § 3.7 draws each bitmap's fragments
    // (bitmap-cache-overlap: finding_bitmap_overlap 98.83 % exact; seeds 21, 148 and 180
    // of the raster group, blended bitmaps that overlap, 98.39-99.78 %).
    for (int i = 0; i < e.bitmaps; ++i) {
      glBitmap(w, h, e.bitmap_origin[0], e.bitmap_origin[1], e.bitmap_move[0], e.bitmap_move[1], bits.data());
      glFlush();
    }
    set(GL_LIGHTING, b.lighting);
  }
  if (e.accum_op >= 0) glAccum(kAccumOps[e.accum_op], e.accum_value);
  if (e.accum_return) glAccum(GL_RETURN, e.return_value);
}

void reset_extras(const Extras& e, const GLuint* names) {
  for (GLenum u = random_state::kUnits; u-- > 0;) {
    glActiveTexture(GL_TEXTURE0 + u);
    for (GLenum target : kTargets) glDisable(target);
    for (GLenum c : kTexGenEnables) glDisable(c);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glClientActiveTexture(GL_TEXTURE0 + u);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    if (names[u]) glDeleteTextures(1, &names[u]);
  }
  for (GLenum cap : {GL_FOG, GL_ALPHA_TEST, GL_STENCIL_TEST, GL_COLOR_LOGIC_OP}) glDisable(cap);
  glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
  glHint(GL_FOG_HINT, GL_DONT_CARE);
  glStencilMask(0xFF);
  glDisableClientState(GL_FOG_COORD_ARRAY);
  (void)e;
}

// The arrays of the extras (texture and fog coordinates), after the colour, normal and
// vertex arrays are set (glInterleavedArrays sets the others' enables).
void extra_arrays(const Extras& e) {
  if (e.groups & random_state::kTexture)
    for (GLenum u = 0; u < random_state::kUnits; ++u) {
      if (!e.unit[u].enabled) continue;
      glClientActiveTexture(GL_TEXTURE0 + u);
      glTexCoordPointer(4, GL_FLOAT, 0, e.unit[u].coord);
      glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    }
  glClientActiveTexture(GL_TEXTURE0);
  if (e.groups & random_state::kFog) {
    glFogCoordPointer(GL_FLOAT, 0, e.fog_coord);
    glEnableClientState(GL_FOG_COORD_ARRAY);
  }
}

void emit(const Batch& b, const Extras& e) {
  const GLenum mode = kModes[b.mode];
  const int n = b.vertex_count;
  switch (b.emission) {
    case 1:
    case 2: {
      glVertexPointer(3, GL_FLOAT, 0, b.position);
      glColorPointer(4, GL_FLOAT, 0, b.color);
      glNormalPointer(GL_FLOAT, 0, b.normal);
      glEnableClientState(GL_VERTEX_ARRAY);
      glEnableClientState(GL_COLOR_ARRAY);
      glEnableClientState(GL_NORMAL_ARRAY);
      extra_arrays(e);
      if (b.emission == 1) {
        glDrawArrays(mode, 0, n);
      } else {
        std::vector<GLushort> index(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) index[static_cast<std::size_t>(i)] = static_cast<GLushort>(n - 1 - i);
        glDrawElements(mode, n, GL_UNSIGNED_SHORT, index.data());
      }
      break;
    }
    case 3: {
      std::vector<GLfloat> data;
      for (int i = 0; i < n; ++i) {
        data.insert(data.end(), b.color[i], b.color[i] + 4);
        data.insert(data.end(), b.normal[i], b.normal[i] + 3);
        data.insert(data.end(), b.position[i], b.position[i] + 3);
      }
      glInterleavedArrays(GL_C4F_N3F_V3F, 0, data.data());
      extra_arrays(e);
      glDrawArrays(mode, 0, n);
      break;
    }
    default: {
      const GLuint list = b.emission == 4 ? glGenLists(1) : 0;
      if (list) glNewList(list, GL_COMPILE);
      glBegin(mode);
      for (int i = 0; i < n; ++i) {
        glColor4fv(b.color[i]);
        glNormal3fv(b.normal[i]);
        if (e.groups & random_state::kTexture)
          for (GLenum u = 0; u < random_state::kUnits; ++u)
            if (e.unit[u].enabled) glMultiTexCoord4fv(GL_TEXTURE0 + u, e.unit[u].coord[i]);
        if (e.groups & random_state::kFog) glFogCoordf(e.fog_coord[i]);
        glVertex3fv(b.position[i]);
      }
      glEnd();
      if (list) {
        glEndList();
        glCallList(list);
        glDeleteLists(list, 1);
      }
      break;
    }
  }
}

void draw_batch(const Batch& b, const Extras& e, const mgl::harness::SceneParams& p) {
  projection(b);
  glShadeModel(b.flat ? GL_FLAT : GL_SMOOTH);
  set(GL_DEPTH_TEST, b.depth_test);
  glDepthFunc(kDepthFuncs[b.depth_func]);
  glDepthMask(b.depth_mask);
  set(GL_CULL_FACE, b.cull);
  glCullFace(kFaces[b.cull_face]);
  glFrontFace(b.front_ccw ? GL_CCW : GL_CW);
  glPolygonMode(GL_FRONT, kPolygonModes[b.front_mode]);
  glPolygonMode(GL_BACK, kPolygonModes[b.back_mode]);
  glPointSize(b.point_size);
  glLineWidth(b.line_width);
  set(GL_LINE_STIPPLE, b.line_stipple);
  glLineStipple(b.stipple_factor, b.stipple_pattern);
  set(GL_POLYGON_STIPPLE, b.polygon_stipple);
  GLubyte pattern[128];
  Rng pr(b.polygon_pattern_seed);
  for (GLubyte& byte : pattern) byte = static_cast<GLubyte>(pr.below(256));
  glPolygonStipple(pattern);
  set(GL_POINT_SMOOTH, b.point_smooth);
  set(GL_LINE_SMOOTH, b.line_smooth);
  set(GL_POLYGON_SMOOTH, b.polygon_smooth);
  for (GLenum cap : {GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT}) set(cap, b.offset);
  glPolygonOffset(b.offset_factor, b.offset_units);
  for (int i = 0; i < 2; ++i) {
    const GLdouble eq[4] = {b.plane[i][0], b.plane[i][1], b.plane[i][2], b.plane[i][3]};
    glClipPlane(GL_CLIP_PLANE0 + static_cast<GLenum>(i), eq);
    set(GL_CLIP_PLANE0 + static_cast<GLenum>(i), i < b.clip_planes);
  }
  set(GL_SCISSOR_TEST, b.scissor);
  glScissor(b.scissor_box[0] * p.width / 64, b.scissor_box[1] * p.height / 64, b.scissor_box[2] * p.width / 64,
            b.scissor_box[3] * p.height / 64);
  set(GL_BLEND, b.blend);
  glBlendFunc(kBlendFactors[b.blend_src], kBlendFactors[b.blend_dst]);
  glColorMask(b.color_mask[0], b.color_mask[1], b.color_mask[2], b.color_mask[3]);
  lighting(b);
  GLuint names[random_state::kUnits] = {};
  if (e.groups & random_state::kTexture) textures(e, names);
  if (e.groups & random_state::kFog) fog(e);
  if (e.groups & random_state::kFragment) fragment_tests(e);
  glRotatef(b.rotation, 1.0f, 1.0f, 1.0f);
  emit(b, e);
  if (e.groups & random_state::kRaster) raster(b, e);
  reset_extras(e, names);
  reset();
}

// The scene of a group: the first group's batches with the group's extras. Stencil and
// accumulation buffers start from a value of the seed.
void draw_seed(const mgl::harness::SceneParams& p, unsigned groups) {
  clear_to(0.0f, 0.0f, 0.0f);
  glClearStencil(static_cast<GLint>(p.seed * 37u % 256u));
  glClear(GL_STENCIL_BUFFER_BIT);
  if (groups & random_state::kRaster) {
    Rng rng(p.seed);
    glClearAccum(rng.range(-1.0f, 1.0f), rng.range(-1.0f, 1.0f), rng.range(-1.0f, 1.0f), rng.range(-1.0f, 1.0f));
    glClear(GL_ACCUM_BUFFER_BIT);
  }
  for (int i = p.first_batch; i < random_state::kBatches && i < p.end_batch; ++i) {
    const Batch b = random_state::make_batch(p.seed, i);
    draw_batch(b, random_state::make_extras(p.seed, i, groups, b), p);
  }
}

}  // namespace

MGL_SCENE(random_state, "Three batches of random state and primitives from the seed (random_state.hpp)") {
  draw_seed(p, random_state::kBase);
}
MGL_SCENE(random_state_texture, "Random-state batches with texture state on two units (random_state.hpp)") {
  draw_seed(p, random_state::kTexture);
}
MGL_SCENE(random_state_fog, "Random-state batches with fog (random_state.hpp)") { draw_seed(p, random_state::kFog); }
MGL_SCENE(random_state_fragment, "Random-state batches with alpha test, stencil and logic op (random_state.hpp)") {
  draw_seed(p, random_state::kFragment);
}
MGL_SCENE(random_state_raster, "Random-state batches with raster positions, glBitmap and glAccum (random_state.hpp)") {
  draw_seed(p, random_state::kRaster);
}
MGL_SCENE(random_state_all, "Random-state batches with every group's state (random_state.hpp)") {
  draw_seed(p, random_state::kAll);
}
