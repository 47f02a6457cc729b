// Scenes for lighting and materials (GL 1.5 § 2.14) and the colour sum (§ 3.9): every
// light type and parameter, the light model, every colour-material mode and face,
// normal transformation with GL_NORMALIZE and GL_RESCALE_NORMAL, on a tessellated
// sphere, a torus and a flat-shaded polyhedron, under perspective and depth testing.
// Mesa's gl.h declares GL 1.4 commands (glSecondaryColor) only with GL_GLEXT_PROTOTYPES.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <cmath>

namespace {

constexpr float kTau = 6.28318530718f;

// A perspective view of a unit-sized object at the origin, turned a little so no
// symmetry hides an error; depth tested.
void lit_view(const mgl::harness::SceneParams& p, float distance = 3.2f) {
  const double aspect = static_cast<double>(p.width) / static_cast<double>(p.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -distance);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
  clear_to(0.05f, 0.05f, 0.1f);
  glEnable(GL_DEPTH_TEST);
}

void material(GLenum face, GLenum pname, float r, float g, float b, float a = 1.0f) {
  const GLfloat v[4] = {r, g, b, a};
  glMaterialfv(face, pname, v);
}

void light_param(GLenum light, GLenum pname, float x, float y, float z, float w) {
  const GLfloat v[4] = {x, y, z, w};
  glLightfv(light, pname, v);
}

void shiny_material(float shininess = 40.0f) {
  material(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.15f, 0.1f);
  material(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.7f, 0.45f, 0.25f);
  material(GL_FRONT_AND_BACK, GL_SPECULAR, 0.9f, 0.9f, 0.8f);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

// A latitude-longitude sphere of radius r around c, one triangle strip per band, unit
// normals; with `hue` every vertex also gets a colour (for colour material).
void sphere(float r, int slices, int stacks, bool hue = false, float cx = 0.0f, float cy = 0.0f, float cz = 0.0f) {
  for (int j = 0; j < stacks; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      for (int k = 1; k >= 0; --k) {
        const float phi = kTau * 0.5f * static_cast<float>(j + k) / static_cast<float>(stacks) - kTau * 0.25f;
        const float theta = kTau * static_cast<float>(i) / static_cast<float>(slices);
        const float nx = std::cos(phi) * std::cos(theta), ny = std::sin(phi), nz = std::cos(phi) * std::sin(theta);
        if (hue) hue_color(static_cast<float>(i) / static_cast<float>(slices) + 0.3f * ny);
        glNormal3f(nx, ny, nz);
        glVertex3f(cx + r * nx, cy + r * ny, cz + r * nz);
      }
    }
    glEnd();
  }
}

// A torus around the y axis: tube radius r, ring radius R.
void torus(float R, float r, int rings, int sides) {
  for (int i = 0; i < rings; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= sides; ++j) {
      for (int k = 0; k < 2; ++k) {
        const float u = kTau * static_cast<float>(i + k) / static_cast<float>(rings);
        const float v = kTau * static_cast<float>(j) / static_cast<float>(sides);
        const float nx = std::cos(v) * std::cos(u), ny = std::sin(v), nz = std::cos(v) * std::sin(u);
        glNormal3f(nx, ny, nz);
        glVertex3f((R + r * std::cos(v)) * std::cos(u), r * ny, (R + r * std::cos(v)) * std::sin(u));
      }
    }
    glEnd();
  }
}

// An icosahedron with one normal per face (flat-shaded polyhedron).
void icosahedron(float s) {
  const float t = (1.0f + std::sqrt(5.0f)) * 0.5f;
  const float v[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  glBegin(GL_TRIANGLES);
  for (const auto& face : f) {
    float n[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) n[c] += v[face[k]][c];
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    glNormal3f(n[0] / len, n[1] / len, n[2] / len);
    for (int k = 0; k < 3; ++k) glVertex3f(s * v[face[k]][0], s * v[face[k]][1], s * v[face[k]][2]);
  }
  glEnd();
}

// A wavy open sheet seen from both sides (for two-sided lighting): it folds over, so
// front and back faces are both in view.
void sheet(int n) {
  for (int j = 0; j < n; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= n; ++i) {
      for (int k = 0; k < 2; ++k) {
        const float u = -1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(n);
        const float a = kTau * 0.4f * (-1.0f + 2.0f * static_cast<float>(j + k) / static_cast<float>(n));
        // A cylinder segment of 0.8 of a turn around the x axis.
        const float y = std::sin(a), z = std::cos(a);
        glNormal3f(0.0f, y, z);
        glVertex3f(1.2f * u, 0.8f * y, 0.8f * z);
      }
    }
    glEnd();
  }
}

void one_light(bool positional) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  if (positional)
    light_param(GL_LIGHT0, GL_POSITION, 1.5f, 2.0f, 2.5f, 1.0f);
  else
    light_param(GL_LIGHT0, GL_POSITION, 0.6f, 0.8f, 1.0f, 0.0f);
  light_param(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
}

}  // namespace

MGL_SCENE(lit_directional_sphere, "A sphere lit by one directional light, ambient, diffuse and specular") {
  lit_view(p);
  one_light(false);
  shiny_material();
  sphere(1.1f, 48, 32);
}

MGL_SCENE(lit_default_light, "A sphere under GL_LIGHT0's defaults and the default material") {
  lit_view(p);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  sphere(1.1f, 40, 24);
}

MGL_SCENE(lit_positional_sphere, "A positional light close to a sphere, no attenuation") {
  lit_view(p);
  one_light(true);
  shiny_material(20.0f);
  sphere(1.1f, 48, 32);
}

MGL_SCENE(lit_attenuation, "Positional lights with constant, linear and quadratic attenuation") {
  lit_view(p);
  glEnable(GL_LIGHTING);
  shiny_material(12.0f);
  const float pos[3][4] = {{1.6f, 0.5f, 1.2f, 1.0f}, {-1.5f, 1.0f, 0.8f, 1.0f}, {0.0f, -1.6f, 1.4f, 2.0f}};
  const float att[3][3] = {{0.5f, 0.3f, 0.0f}, {0.2f, 0.0f, 0.4f}, {1.0f, 0.2f, 0.1f}};
  const float col[3][3] = {{1.0f, 0.6f, 0.6f}, {0.5f, 1.0f, 0.5f}, {0.6f, 0.6f, 1.0f}};
  for (int i = 0; i < 3; ++i) {
    const GLenum l = static_cast<GLenum>(GL_LIGHT0 + i);
    glEnable(l);
    glLightfv(l, GL_POSITION, pos[i]);
    light_param(l, GL_DIFFUSE, col[i][0], col[i][1], col[i][2], 1.0f);
    light_param(l, GL_SPECULAR, col[i][0], col[i][1], col[i][2], 1.0f);
    glLightf(l, GL_CONSTANT_ATTENUATION, att[i][0]);
    glLightf(l, GL_LINEAR_ATTENUATION, att[i][1]);
    glLightf(l, GL_QUADRATIC_ATTENUATION, att[i][2]);
  }
  sphere(1.1f, 48, 32);
}

MGL_SCENE(lit_spot, "Spot lights with cutoffs and exponents on a sphere") {
  lit_view(p);
  glEnable(GL_LIGHTING);
  shiny_material(30.0f);
  const float cutoff[3] = {25.0f, 40.0f, 90.0f}, exponent[3] = {0.0f, 8.0f, 40.0f};
  const float pos[3][4] = {{0.0f, 0.0f, 3.0f, 1.0f}, {2.5f, 1.5f, 0.5f, 1.0f}, {-2.0f, 2.0f, 1.0f, 1.0f}};
  for (int i = 0; i < 3; ++i) {
    const GLenum l = static_cast<GLenum>(GL_LIGHT0 + i);
    glEnable(l);
    glLightfv(l, GL_POSITION, pos[i]);
    light_param(l, GL_DIFFUSE, i == 0 ? 1.0f : 0.4f, i == 1 ? 1.0f : 0.4f, i == 2 ? 1.0f : 0.4f, 1.0f);
    light_param(l, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    const GLfloat dir[3] = {-pos[i][0], -pos[i][1] + 0.3f, -pos[i][2]};
    glLightfv(l, GL_SPOT_DIRECTION, dir);
    glLightf(l, GL_SPOT_CUTOFF, cutoff[i]);
    glLightf(l, GL_SPOT_EXPONENT, exponent[i]);
  }
  sphere(1.1f, 64, 40);
}

MGL_SCENE(lit_spot_directional, "A spot cutoff on a directional light, and a spot with attenuation") {
  lit_view(p);
  glEnable(GL_LIGHTING);
  shiny_material(25.0f);
  glEnable(GL_LIGHT0);
  light_param(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1.0f, 0.0f);
  const GLfloat dir0[3] = {0.0f, 0.0f, -1.0f};
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir0);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
  glEnable(GL_LIGHT1);
  light_param(GL_LIGHT1, GL_POSITION, 1.0f, -1.0f, 2.0f, 1.0f);
  light_param(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.6f, 1.0f, 1.0f);
  const GLfloat dir1[3] = {-1.0f, 1.0f, -2.0f};
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir1);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 35.0f);
  glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 5.0f);
  light_param(GL_LIGHT1, GL_DIFFUSE, 0.8f, 0.6f, 0.9f, 1.0f);
  light_param(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
  sphere(1.1f, 48, 32);
}

MGL_SCENE(lit_two_side, "Two-sided lighting on an open surface: back faces take the back material") {
  lit_view(p, 3.0f);
  one_light(false);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  shiny_material(30.0f);
  material(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.9f);
  material(GL_BACK, GL_AMBIENT, 0.05f, 0.1f, 0.3f);
  material(GL_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f);
  glMaterialf(GL_BACK, GL_SHININESS, 8.0f);
  sheet(24);
}

MGL_SCENE(lit_one_side_back, "One-sided lighting: back faces lit with the front material and the front normal") {
  lit_view(p, 3.0f);
  one_light(false);
  shiny_material(30.0f);
  material(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.9f);
  sheet(24);
}

MGL_SCENE(lit_two_side_cw, "Two-sided lighting with clockwise front faces and a positional light") {
  lit_view(p, 3.0f);
  one_light(true);
  glFrontFace(GL_CW);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  shiny_material(15.0f);
  material(GL_BACK, GL_DIFFUSE, 0.9f, 0.2f, 0.6f);
  sheet(24);
}

MGL_SCENE(lit_local_viewer, "A local viewer and positional and directional lights") {
  lit_view(p);
  one_light(true);
  glEnable(GL_LIGHT1);
  light_param(GL_LIGHT1, GL_POSITION, -1.0f, 0.5f, 0.5f, 0.0f);
  light_param(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.6f, 1.0f);
  light_param(GL_LIGHT1, GL_SPECULAR, 0.6f, 0.6f, 1.0f, 1.0f);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  shiny_material(60.0f);
  sphere(1.1f, 48, 32);
}

MGL_SCENE(lit_separate_specular, "GL_SEPARATE_SPECULAR_COLOR: the specular term added after the primary colour") {
  lit_view(p);
  one_light(false);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  shiny_material(20.0f);
  material(GL_FRONT, GL_DIFFUSE, 0.8f, 0.2f, 0.1f, 0.6f);
  sphere(1.1f, 48, 32);
}

MGL_SCENE(lit_separate_specular_two_side, "Separate specular with two-sided lighting and a local viewer") {
  lit_view(p, 3.0f);
  one_light(true);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  shiny_material(10.0f);
  material(GL_BACK, GL_SPECULAR, 0.2f, 1.0f, 0.4f);
  sheet(24);
}

MGL_SCENE(lit_shininess_range, "Shininess 0, 1, 5, 30, 128 and a model ambient colour") {
  lit_view(p, 4.0f);
  one_light(false);
  const GLfloat ambient[4] = {0.3f, 0.1f, 0.2f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  material(GL_FRONT, GL_EMISSION, 0.05f, 0.0f, 0.1f);
  const float shin[5] = {0.0f, 1.0f, 5.0f, 30.0f, 128.0f};
  for (int i = 0; i < 5; ++i) {
    shiny_material(shin[i]);
    sphere(0.42f, 32, 20, false, -1.8f + 0.9f * static_cast<float>(i), 0.0f, 0.0f);
  }
}

MGL_SCENE(lit_color_material, "Every glColorMaterial mode and face, per-vertex colours") {
  lit_view(p, 4.2f);
  one_light(true);
  glEnable(GL_LIGHT1);
  light_param(GL_LIGHT1, GL_POSITION, -0.5f, -0.5f, 1.0f, 0.0f);
  light_param(GL_LIGHT1, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLenum modes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
  const GLenum faces[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
  for (int f = 0; f < 3; ++f)
    for (int m = 0; m < 5; ++m) {
      glDisable(GL_COLOR_MATERIAL);
      shiny_material(16.0f);
      glColorMaterial(faces[f], modes[m]);
      glEnable(GL_COLOR_MATERIAL);
      // Cut open so the back faces inside show.
      glEnable(GL_CLIP_PLANE0);
      const GLdouble plane[4] = {0.0, 0.0, 1.0, 0.15};
      glClipPlane(GL_CLIP_PLANE0, plane);
      // Mesa 22.3 lights back faces wrongly when only the back material tracks a
      // per-vertex colour (tests/render/expected-differences.txt): that row takes one
      // colour per sphere, set outside glBegin/glEnd.
      const bool per_vertex = faces[f] != GL_BACK;
      if (!per_vertex) hue_color(0.2f * static_cast<float>(m) + 0.1f);
      sphere(0.32f, 24, 16, per_vertex, -1.6f + 0.8f * static_cast<float>(m), 0.75f - 0.75f * static_cast<float>(f),
             0.0f);
      glDisable(GL_CLIP_PLANE0);
    }
}

MGL_SCENE(lit_color_material_constant, "Colour material with one colour per batch, and glColor outside glBegin") {
  lit_view(p);
  one_light(false);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.2f, 0.8f, 0.3f);
  shiny_material(10.0f);  // the diffuse part is ignored while it tracks the colour
  sphere(1.1f, 40, 24);
  glDisable(GL_COLOR_MATERIAL);
  GLfloat d[4] = {0, 0, 0, 0};
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, d);
  for (GLfloat x : d) record(p, x);
}

MGL_SCENE(lit_normalize_off, "A non-uniformly scaled modelview without GL_NORMALIZE") {
  lit_view(p);
  one_light(false);
  shiny_material(20.0f);
  glScalef(1.3f, 0.6f, 0.9f);
  sphere(1.2f, 48, 32);
}

MGL_SCENE(lit_normalize_on, "A non-uniformly scaled modelview with GL_NORMALIZE") {
  lit_view(p);
  one_light(false);
  shiny_material(20.0f);
  glEnable(GL_NORMALIZE);
  glScalef(1.3f, 0.6f, 0.9f);
  sphere(1.2f, 48, 32);
}

MGL_SCENE(lit_normalize_unit_normals, "GL_NORMALIZE on non-unit normals with a positional light") {
  lit_view(p);
  one_light(true);
  shiny_material(20.0f);
  glEnable(GL_NORMALIZE);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 12; ++i) {
    const float a = kTau * static_cast<float>(i) / 12.0f, b = kTau * static_cast<float>(i + 1) / 12.0f;
    glNormal3f(0.0f, 0.0f, 3.0f);
    glVertex3f(0.0f, 0.0f, 0.5f);
    glNormal3f(2.0f * std::cos(a), 2.0f * std::sin(a), 0.5f);
    glVertex3f(std::cos(a), std::sin(a), 0.0f);
    glNormal3f(0.5f * std::cos(b), 0.5f * std::sin(b), 0.2f);
    glVertex3f(std::cos(b), std::sin(b), 0.0f);
  }
  glEnd();
}

MGL_SCENE(lit_rescale_normal, "GL_RESCALE_NORMAL with a uniformly scaled modelview") {
  lit_view(p);
  one_light(false);
  shiny_material(20.0f);
  glEnable(GL_RESCALE_NORMAL);
  glScalef(0.55f, 0.55f, 0.55f);
  sphere(2.0f, 48, 32);
}

MGL_SCENE(lit_scaled_no_rescale, "A uniformly scaled modelview without rescaling: normals shrink") {
  lit_view(p);
  one_light(false);
  shiny_material(20.0f);
  glScalef(0.55f, 0.55f, 0.55f);
  sphere(2.0f, 48, 32);
}

MGL_SCENE(lit_torus, "A torus under three coloured lights") {
  lit_view(p, 3.4f);
  glEnable(GL_LIGHTING);
  shiny_material(30.0f);
  const float pos[3][4] = {{1.0f, 1.0f, 1.0f, 0.0f}, {-2.0f, 0.5f, 1.0f, 1.0f}, {0.0f, -1.0f, 0.5f, 0.0f}};
  for (int i = 0; i < 3; ++i) {
    const GLenum l = static_cast<GLenum>(GL_LIGHT0 + i);
    glEnable(l);
    glLightfv(l, GL_POSITION, pos[i]);
    light_param(l, GL_DIFFUSE, i == 0 ? 0.9f : 0.3f, i == 1 ? 0.9f : 0.3f, i == 2 ? 0.9f : 0.3f, 1.0f);
    light_param(l, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
  }
  glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
  torus(0.9f, 0.35f, 48, 24);
}

MGL_SCENE(lit_flat_polyhedron, "A flat-shaded icosahedron with face normals") {
  lit_view(p);
  one_light(true);
  shiny_material(10.0f);
  glShadeModel(GL_FLAT);
  icosahedron(0.65f);
}

MGL_SCENE(lit_flat_sphere, "Flat shading of a smooth-normalled sphere: the provoking vertex's lit colour") {
  lit_view(p);
  one_light(false);
  shiny_material(20.0f);
  glShadeModel(GL_FLAT);
  sphere(1.1f, 24, 16);
}

MGL_SCENE(lit_eight_lights, "All eight lights, mixed types") {
  lit_view(p);
  glEnable(GL_LIGHTING);
  shiny_material(25.0f);
  for (int i = 0; i < 8; ++i) {
    const GLenum l = static_cast<GLenum>(GL_LIGHT0 + i);
    const float a = kTau * static_cast<float>(i) / 8.0f;
    glEnable(l);
    light_param(l, GL_POSITION, 2.0f * std::cos(a), 2.0f * std::sin(a), 1.5f, i % 2 ? 1.0f : 0.0f);
    hue_color(static_cast<float>(i) / 8.0f);
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    for (float& x : c) x *= 0.5f;
    glLightfv(l, GL_DIFFUSE, c);
    glLightfv(l, GL_SPECULAR, c);
    if (i % 3 == 0) glLightf(l, GL_QUADRATIC_ATTENUATION, 0.1f);
  }
  sphere(1.1f, 48, 32);
}

MGL_SCENE(lit_material_in_begin_end, "glMaterial between glBegin and glEnd changes the following vertices") {
  lit_view(p);
  one_light(false);
  shiny_material(10.0f);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 24; ++i) {
    const float a = kTau * static_cast<float>(i) / 24.0f, b = kTau * static_cast<float>(i + 1) / 24.0f;
    material(GL_FRONT, GL_DIFFUSE, 0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), 0.4f);
    if (i % 5 == 0) glMaterialf(GL_FRONT, GL_SHININESS, 2.0f + static_cast<float>(i));
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(0.0f, 0.0f, 0.3f);
    material(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.1f * static_cast<float>(i % 3));
    glNormal3f(std::cos(a), std::sin(a), 0.3f);
    glVertex3f(1.2f * std::cos(a), 1.2f * std::sin(a), 0.0f);
    glNormal3f(std::cos(b), std::sin(b), 0.3f);
    glVertex3f(1.2f * std::cos(b), 1.2f * std::sin(b), 0.0f);
  }
  glEnd();
  // After glEnd the last values are the current material.
  GLfloat v[4];
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
  for (GLfloat x : v) record(p, x);
  glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
  for (GLfloat x : v) record(p, x);
  glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
  record(p, v[0]);
}

MGL_SCENE(lit_polygon_modes, "Lit polygons drawn as lines and points, with two-sided lighting") {
  lit_view(p, 3.0f);
  one_light(false);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  shiny_material(20.0f);
  material(GL_BACK, GL_DIFFUSE, 0.1f, 0.9f, 0.3f);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  sheet(16);
}

MGL_SCENE(lit_clipped, "A lit sphere cut by the near plane and a user clip plane") {
  lit_view(p, 1.9f);
  one_light(true);
  shiny_material(20.0f);
  const GLdouble plane[4] = {1.0, 0.3, 0.0, 0.4};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  sphere(1.1f, 48, 32);
}

MGL_SCENE(lit_spot_light_moved, "Light positions and directions taken through the modelview when given") {
  lit_view(p);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glPushMatrix();
  glRotatef(70.0f, 0.0f, 1.0f, 0.0f);
  glTranslatef(0.0f, 0.0f, 2.5f);
  light_param(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
  const GLfloat dir[3] = {0.0f, 0.0f, -1.0f};
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
  glPopMatrix();
  GLfloat v[4];
  glGetLightfv(GL_LIGHT0, GL_POSITION, v);
  for (GLfloat x : v) record(p, x);
  glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, v);
  for (int i = 0; i < 3; ++i) record(p, v[i]);
  shiny_material(20.0f);
  sphere(1.1f, 48, 32);
}

MGL_SCENE(color_sum_unlit, "Unlit primitives with a secondary colour: GL_COLOR_SUM off and on") {
  pixel_projection(p.width, p.height);
  clear_to(0.0f, 0.0f, 0.0f);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass) glEnable(GL_COLOR_SUM);
    const float y0 = pass ? h * 0.5f : 0.0f;
    glBegin(GL_QUADS);
    glColor3f(0.6f, 0.1f, 0.2f);
    glSecondaryColor3f(0.0f, 0.5f, 0.1f);
    glVertex2f(0.0f, y0);
    glColor3f(0.1f, 0.3f, 0.6f);
    glSecondaryColor3ub(200, 0, 30);
    glVertex2f(w, y0);
    glColor3f(0.9f, 0.9f, 0.2f);
    glSecondaryColor3f(0.3f, 0.3f, 0.3f);
    glVertex2f(w, y0 + h * 0.5f);
    glColor3f(0.0f, 0.5f, 0.5f);
    glSecondaryColor3s(-100, 20000, 5000);
    glVertex2f(0.0f, y0 + h * 0.5f);
    glEnd();
  }
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
  for (int i = 0; i < 3; ++i) record(p, c[i]);
}

MGL_SCENE(lit_color_sum_single_color, "Lighting with a single colour and GL_COLOR_SUM enabled") {
  lit_view(p);
  one_light(false);
  shiny_material(20.0f);
  glSecondaryColor3f(0.5f, 0.0f, 0.5f);
  glEnable(GL_COLOR_SUM);
  sphere(1.1f, 40, 24);
}

MGL_SCENE(lit_quads, "Lit GL_QUADS and a lit polygon") {
  lit_view(p);
  one_light(true);
  shiny_material(12.0f);
  glBegin(GL_QUADS);
  for (int i = 0; i < 8; ++i) {
    const float a = kTau * static_cast<float>(i) / 8.0f, b = kTau * static_cast<float>(i + 1) / 8.0f;
    glNormal3f(std::cos(a), std::sin(a), 0.0f);
    glVertex3f(std::cos(a), std::sin(a), -0.8f);
    glNormal3f(std::cos(b), std::sin(b), 0.0f);
    glVertex3f(std::cos(b), std::sin(b), -0.8f);
    glNormal3f(std::cos(b), std::sin(b), 0.3f);
    glVertex3f(std::cos(b), std::sin(b), 0.8f);
    glNormal3f(std::cos(a), std::sin(a), 0.3f);
    glVertex3f(std::cos(a), std::sin(a), 0.8f);
  }
  glEnd();
}

// Enough lit triangles for several sets of bins (src/backend/tiles.*), so lit primitives
// cross the hand-offs to the worker threads; no depth test and overlapping spheres, so
// any reordering between threads changes pixels (the thread determinism test renders
// every scene with 1, 2 and 8 threads). The shade model changes every few spheres, so
// the bins also see state snapshots change between sets.
MGL_SCENE(lit_many_spheres, "40 overlapping lit spheres (23,000 triangles), two-sided, three lights, no depth test") {
  lit_view(p, 4.0f);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_LIGHT0);
  light_param(GL_LIGHT0, GL_POSITION, 0.6f, 0.8f, 1.0f, 0.0f);
  glEnable(GL_LIGHT1);
  light_param(GL_LIGHT1, GL_POSITION, -1.5f, 1.0f, 2.0f, 1.0f);
  light_param(GL_LIGHT1, GL_DIFFUSE, 0.8f, 0.6f, 0.9f, 1.0f);
  light_param(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
  glEnable(GL_LIGHT2);
  light_param(GL_LIGHT2, GL_POSITION, 0.0f, -2.0f, 2.0f, 1.0f);
  light_param(GL_LIGHT2, GL_DIFFUSE, 0.9f, 0.9f, 0.5f, 1.0f);
  light_param(GL_LIGHT2, GL_SPOT_DIRECTION, 0.0f, 1.0f, -1.0f, 0.0f);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 40.0f);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 3.0f);
  shiny_material(20.0f);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  Rng rng(p.seed);
  for (int s = 0; s < 40; ++s) {
    glShadeModel(s % 5 == 4 ? GL_FLAT : GL_SMOOTH);
    const float x = rng.range(-1.4f, 1.4f), y = rng.range(-1.0f, 1.0f), z = rng.range(-0.8f, 0.8f);
    sphere(rng.range(0.25f, 0.6f), 24, 12, true, x, y, z);
  }
}
