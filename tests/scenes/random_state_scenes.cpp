// The random-state scene (#19): batches of random state and primitives from
// random_state.hpp, issued through GL. Each batch sets every state it uses and resets
// it afterwards, so a batch draws the same alone as after the others (the reduction of
// a disagreeing seed relies on it).
#include <GL/gl.h>

#include "random_state.hpp"
#include "scene.hpp"
#include "scene_util.hpp"

#include <vector>

namespace {

using random_state::Batch;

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

void emit(const Batch& b) {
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

void draw_batch(const Batch& b, const mgl::harness::SceneParams& p) {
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
  glRotatef(b.rotation, 1.0f, 1.0f, 1.0f);
  emit(b);
  reset();
}

}  // namespace

MGL_SCENE(random_state, "Three batches of random state and primitives from the seed (random_state.hpp)") {
  clear_to(0.0f, 0.0f, 0.0f);
  for (int i = p.first_batch; i < random_state::kBatches && i < p.end_batch; ++i) draw_batch(random_state::make_batch(p.seed, i), p);
}
