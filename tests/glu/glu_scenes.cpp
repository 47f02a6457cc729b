// Scenes using GLU, compiled twice: against miniGL's GL/gl.h and GL/glu.h (glu* mapped
// onto miniGL's mglu*) and against Mesa's GL/gl.h and Debian's GL/glu.h (libGLU, whose
// gl* calls reach Mesa). glu_render_test.cpp renders each through both and compares
// images and recorded values.
#include <GL/gl.h>
#include <GL/glu.h>

#include "scene.hpp"
#include "../../demos/trimmed_surface.h"

#include <cmath>
#include <cstring>
#include <initializer_list>

namespace {

using mgl::harness::SceneParams;

void record(const SceneParams& p, double v) {
  if (p.values) p.values->push_back(v);
}

void record_matrix(const SceneParams& p, GLenum which) {
  GLfloat m[16];
  glGetFloatv(which, m);
  for (float f : m) record(p, f);
}

void record_string(const SceneParams& p, const GLubyte* s) {
  if (!s) return record(p, -1);
  for (; *s; ++s) record(p, *s);
  record(p, 0);
}

// Every matrix helper on the identity and on a matrix already on the stack.
void matrices(const SceneParams& p, bool on_identity) {
  auto start = [&](GLenum mode) {
    glMatrixMode(mode);
    glLoadIdentity();
    if (!on_identity) {
      glTranslatef(0.25f, -0.5f, 1.5f);
      glRotatef(33.0f, 0.3f, 1.0f, -0.2f);
      glScalef(1.5f, 0.75f, 2.0f);
    }
  };
  const double lookats[][9] = {{0, 0, 5, 0, 0, 0, 0, 1, 0},
                               {1.5, -2.25, 7.1, 0.3, 0.7, -1.9, 0.1, 1, 0.2},
                               {3, 3, 3, 0, 0, 0, 0, 0, 1},
                               {-10.5, 4.25, 0.125, 1e3, -7, 2, 0, -1, 0}};
  for (const auto& l : lookats) {
    start(GL_MODELVIEW);
    gluLookAt(l[0], l[1], l[2], l[3], l[4], l[5], l[6], l[7], l[8]);
    record_matrix(p, GL_MODELVIEW_MATRIX);
  }
  const double persp[][4] = {{45, 1.333, 0.1, 100}, {60, 1, 1, 10}, {90, 0.5, 0.01, 1e4}, {30.5, 2.4, 3, 3.5}};
  for (const auto& q : persp) {
    start(GL_PROJECTION);
    gluPerspective(q[0], q[1], q[2], q[3]);
    record_matrix(p, GL_PROJECTION_MATRIX);
  }
  start(GL_PROJECTION);
  gluOrtho2D(-1.5, 2.5, -3, 7.25);
  record_matrix(p, GL_PROJECTION_MATRIX);
  GLint vp[4] = {10, 20, 333, 199};
  start(GL_PROJECTION);
  gluPickMatrix(100, 50, 5, 5, vp);
  gluPerspective(50, 333.0 / 199.0, 0.5, 20);
  record_matrix(p, GL_PROJECTION_MATRIX);
  record(p, glGetError());
  glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace

MGL_SCENE(glu_matrices, "gluLookAt, gluPerspective, gluOrtho2D, gluPickMatrix on the identity: matrices read back") {
  matrices(p, true);
}

MGL_SCENE(glu_matrices_composed, "The GLU matrix helpers multiplied onto a translated, rotated, scaled matrix") {
  matrices(p, false);
}

MGL_SCENE(glu_project, "gluProject, gluUnProject, gluUnProject4 with the matrices GL holds after GLU set them") {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50, static_cast<double>(p.width) / p.height, 0.5, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(2, 3, 6, 0.2, -0.1, 0, 0, 1, 0);
  GLdouble model[16], proj[16];
  GLint view[4];
  glGetDoublev(GL_MODELVIEW_MATRIX, model);
  glGetDoublev(GL_PROJECTION_MATRIX, proj);
  glGetIntegerv(GL_VIEWPORT, view);
  const double points[][3] = {{0, 0, 0}, {1, -2, 0.5}, {-3.25, 1.5, -4}, {0.1, 0.2, 5.9}, {100, 50, -200}};
  for (const auto& o : points) {
    GLdouble x = 0, y = 0, z = 0, w = 0;
    record(p, gluProject(o[0], o[1], o[2], model, proj, view, &x, &y, &z));
    record(p, x), record(p, y), record(p, z);
    GLdouble ox = 0, oy = 0, oz = 0;
    record(p, gluUnProject(x, y, z, model, proj, view, &ox, &oy, &oz));
    record(p, ox), record(p, oy), record(p, oz);
    record(p, gluUnProject4(x, y, z, 1.0, model, proj, view, 0.0, 1.0, &ox, &oy, &oz, &w));
    record(p, ox), record(p, oy), record(p, oz), record(p, w);
    record(p, gluUnProject4(x, y, 0.25, 0.5, model, proj, view, 0.1, 0.9, &ox, &oy, &oz, &w));
    record(p, ox), record(p, oy), record(p, oz), record(p, w);
  }
  // A singular matrix: both refuse.
  const GLdouble zero[16] = {};
  GLdouble x = 7, y = 7, z = 7, w = 7;
  record(p, gluUnProject(1, 2, 0.5, zero, proj, view, &x, &y, &z));
  record(p, gluUnProject4(1, 2, 0.5, 1, zero, proj, view, 0, 1, &x, &y, &z, &w));
  record(p, gluProject(1, 2, 3, zero, proj, view, &x, &y, &z));
  record(p, x), record(p, y), record(p, z), record(p, w);
  // Draw the projected points' neighbourhood so the image shows the same matrices.
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.5f, 0.25f);
  glVertex3f(1, -2, 0.5);
  glVertex3f(-3.25f, 1.5f, -4);
  glVertex3f(0.1f, 0.2f, 5.9f);
  glEnd();
}

MGL_SCENE(glu_strings, "gluErrorString for GL and GLU errors, gluGetString(GLU_VERSION, GLU_EXTENSIONS), gluCheckExtension") {
  const GLenum errors[] = {GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_STACK_OVERFLOW,
                   GL_STACK_UNDERFLOW, GL_OUT_OF_MEMORY, 0x8031u, 0x0506u,
                           GLU_INVALID_ENUM, GLU_INVALID_VALUE,
                   GLU_OUT_OF_MEMORY, GLU_INCOMPATIBLE_GL_VERSION, GLU_INVALID_OPERATION, 12345u, 0x0507u,
                   GLU_NURBS_ERROR1, GLU_NURBS_ERROR10, GLU_NURBS_ERROR37, GLU_NURBS_ERROR37 + 1, GLU_TESS_ERROR1,
                   GLU_TESS_ERROR6, GLU_TESS_ERROR7, GLU_TESS_ERROR8};
  for (GLenum e : errors)
    record_string(p, gluErrorString(e));
  record_string(p, gluGetString(GLU_VERSION));
  record_string(p, gluGetString(GLU_EXTENSIONS));
  record_string(p, gluGetString(GL_VERSION));  // not a GLU name: NULL
  auto ext = [](const char* a, const char* b) {
    return gluCheckExtension(reinterpret_cast<const GLubyte*>(a), reinterpret_cast<const GLubyte*>(b));
  };
  record(p, ext("GL_EXT_texture", "GL_EXT_texture3D GL_EXT_texture"));
  record(p, ext("GL_EXT_texture", "GL_EXT_texture3D GL_EXT_texturex"));
  record(p, ext("GL_A", "  GL_B   GL_A  "));
  record(p, ext("GL_A", ""));
  record(p, ext("", "GL_A"));
  record(p, ext("GL_A", nullptr));
  record(p, ext("GL_ARB_multitexture", "GL_ARB_imaging GL_ARB_multitexture"));
  glClear(GL_COLOR_BUFFER_BIT);
}

// --- Quadrics, lit ---

namespace {

void lit_quadric_view(const SceneParams& p, bool smooth) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40, static_cast<double>(p.width) / p.height, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(1.5, 2.5, 7, 0, 0, 0, 0, 1, 0);
  glClearColor(0.05f, 0.05f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat pos[4] = {2, 3, 4, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  const GLfloat diffuse[4] = {0.8f, 0.5f, 0.3f, 1}, specular[4] = {0.9f, 0.9f, 0.9f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
}

// The four quadrics in a 2x2 arrangement, each turned so none is seen along an axis.
void four_quadrics(GLUquadric* q) {
  glPushMatrix();
  glTranslatef(-1.3f, 1.1f, 0);
  gluSphere(q, 1.0, 18, 11);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.3f, 0.4f, 0);
  glRotatef(-70, 1, 0, 0);
  glRotatef(20, 0, 1, 0);
  gluCylinder(q, 0.8, 0.3, 1.6, 15, 4);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-1.3f, -1.4f, 0);
  glRotatef(-50, 1, 0, 0);
  gluDisk(q, 0.3, 1.0, 16, 3);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.3f, -1.4f, 0.3f);
  glRotatef(-40, 1, 0, 0);
  gluPartialDisk(q, 0.0, 1.0, 12, 3, 30, 250);
  glPopMatrix();
}

void quadric_scene(const SceneParams& p, GLenum style, GLenum normals, GLenum orientation, bool lit) {
  lit_quadric_view(p, normals != GLU_FLAT);
  if (!lit) {
    glDisable(GL_LIGHTING);
    glColor3f(0.8f, 0.6f, 0.2f);  // exact in 8 bits: no rounding ties
  }
  glPointSize(2);
  GLUquadric* q = gluNewQuadric();
  gluQuadricDrawStyle(q, style);
  gluQuadricNormals(q, normals);
  gluQuadricOrientation(q, orientation);
  four_quadrics(q);
  gluDeleteQuadric(q);
}

}  // namespace

#define GLU_QUADRIC_SCENE(name, style, normals, orientation, lit, what) \
  MGL_SCENE(name, what) { quadric_scene(p, style, normals, orientation, lit); }

GLU_QUADRIC_SCENE(glu_quadric_fill_smooth, GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, true,
                  "Sphere, cylinder, disk, partial disk: filled, smooth normals, lit, smooth shading")
GLU_QUADRIC_SCENE(glu_quadric_fill_flat, GLU_FILL, GLU_FLAT, GLU_OUTSIDE, true,
                  "The four quadrics filled with flat normals, lit, flat shading")
GLU_QUADRIC_SCENE(glu_quadric_fill_inside, GLU_FILL, GLU_SMOOTH, GLU_INSIDE, true,
                  "The four quadrics filled, oriented inside (normals and winding turned), lit two-sided")
GLU_QUADRIC_SCENE(glu_quadric_fill_flat_inside, GLU_FILL, GLU_FLAT, GLU_INSIDE, true,
                  "The four quadrics filled with flat normals oriented inside, lit, flat shading")
GLU_QUADRIC_SCENE(glu_quadric_fill_none, GLU_FILL, GLU_NONE, GLU_OUTSIDE, false,
                  "The four quadrics filled without normals, unlit")
GLU_QUADRIC_SCENE(glu_quadric_line_smooth, GLU_LINE, GLU_SMOOTH, GLU_OUTSIDE, true,
                  "The four quadrics as lines, smooth normals, lit")
GLU_QUADRIC_SCENE(glu_quadric_line_flat, GLU_LINE, GLU_FLAT, GLU_OUTSIDE, true,
                  "The four quadrics as lines, flat normals, lit, flat shading")
GLU_QUADRIC_SCENE(glu_quadric_point_smooth, GLU_POINT, GLU_SMOOTH, GLU_OUTSIDE, true,
                  "The four quadrics as points of size 2, smooth normals, lit")
GLU_QUADRIC_SCENE(glu_quadric_silhouette_smooth, GLU_SILHOUETTE, GLU_SMOOTH, GLU_OUTSIDE, true,
                  "The four quadrics' silhouettes, smooth normals, lit")
GLU_QUADRIC_SCENE(glu_quadric_silhouette_none, GLU_SILHOUETTE, GLU_NONE, GLU_INSIDE, false,
                  "The four quadrics' silhouettes oriented inside, unlit")

// --- Tessellated polygons, drawn through the tessellator's callbacks ---

namespace {

void GLAPIENTRY tess_begin(GLenum type) { glBegin(type); }
void GLAPIENTRY tess_vertex(void* v) { glVertex3dv(static_cast<const GLdouble*>(v)); }
void GLAPIENTRY tess_end() { glEnd(); }
void GLAPIENTRY tess_edge(GLboolean flag) { glEdgeFlag(flag); }
GLdouble g_combined[64][3];
int g_combined_count = 0;
void GLAPIENTRY tess_combine(GLdouble c[3], void*[4], GLfloat[4], void** out) {
  GLdouble* v = g_combined[g_combined_count++ % 64];
  v[0] = c[0], v[1] = c[1], v[2] = c[2];
  *out = v;
}

// A concave star with a square hole and a self-intersecting pentagram beside it,
// under `rule`, filled in two colours (or outlined with edge flags).
void tess_scene(GLenum rule, bool edge_flags, bool boundary) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-2.2, 2.2, -1.3, 1.3);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.1f, 0.1f, 0.15f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (edge_flags) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  static GLdouble star[14][3], hole[4][3], penta[5][3];
  for (int i = 0; i < 14; ++i) {
    const double a = 3.14159265358979 * i / 7, r = (i & 1) ? 0.45 : 1.1;
    star[i][0] = -1.05 + r * std::cos(a), star[i][1] = r * std::sin(a), star[i][2] = 0;
  }
  const double sq[4][2] = {{-1.3, -0.25}, {-1.3, 0.25}, {-0.8, 0.25}, {-0.8, -0.25}};  // clockwise
  for (int i = 0; i < 4; ++i) hole[i][0] = sq[i][0], hole[i][1] = sq[i][1], hole[i][2] = 0;
  for (int i = 0; i < 5; ++i) {
    const double a = 3.14159265358979 * (0.5 + 0.8 * i);
    penta[i][0] = 1.1 + 1.1 * std::cos(a), penta[i][1] = 1.1 * std::sin(a), penta[i][2] = 0;
  }
  GLUtesselator* t = gluNewTess();
  gluTessCallback(t, GLU_TESS_BEGIN, reinterpret_cast<_GLUfuncptr>(&tess_begin));
  gluTessCallback(t, GLU_TESS_VERTEX, reinterpret_cast<_GLUfuncptr>(&tess_vertex));
  gluTessCallback(t, GLU_TESS_END, reinterpret_cast<_GLUfuncptr>(&tess_end));
  gluTessCallback(t, GLU_TESS_COMBINE, reinterpret_cast<_GLUfuncptr>(&tess_combine));
  if (edge_flags) gluTessCallback(t, GLU_TESS_EDGE_FLAG, reinterpret_cast<_GLUfuncptr>(&tess_edge));
  gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
  gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, boundary);
  g_combined_count = 0;
  glColor3f(0.8f, 0.6f, 0.2f);
  gluTessBeginPolygon(t, nullptr);
  gluTessBeginContour(t);
  for (auto& v : star) gluTessVertex(t, v, v);
  gluTessEndContour(t);
  gluTessBeginContour(t);
  for (auto& v : hole) gluTessVertex(t, v, v);
  gluTessEndContour(t);
  gluTessEndPolygon(t);
  glColor3f(0.2f, 0.6f, 1.0f);
  gluBeginPolygon(t);
  for (auto& v : penta) gluTessVertex(t, v, v);
  gluEndPolygon(t);
  gluDeleteTess(t);
}

}  // namespace

MGL_SCENE(glu_tess_odd, "Tessellated concave star with a hole and a pentagram, odd winding rule") {
  tess_scene(GLU_TESS_WINDING_ODD, false, false);
}
MGL_SCENE(glu_tess_nonzero, "The star with a hole and the pentagram, nonzero winding rule") {
  tess_scene(GLU_TESS_WINDING_NONZERO, false, false);
}
MGL_SCENE(glu_tess_positive, "The star with a hole and the pentagram, positive winding rule") {
  tess_scene(GLU_TESS_WINDING_POSITIVE, false, false);
}
MGL_SCENE(glu_tess_abs_geq_two, "The star with a hole and the pentagram, ABS_GEQ_TWO: the pentagram's centre") {
  tess_scene(GLU_TESS_WINDING_ABS_GEQ_TWO, false, false);
}
MGL_SCENE(glu_tess_edge_flags, "The tessellation drawn in GL_LINE polygon mode with edge flags: the outline only") {
  tess_scene(GLU_TESS_WINDING_ODD, true, false);
}
MGL_SCENE(glu_tess_boundary, "GLU_TESS_BOUNDARY_ONLY: the contours as line loops") {
  tess_scene(GLU_TESS_WINDING_NONZERO, false, true);
}

// --- Mipmaps built by each GLU into each GL, read back ---

namespace {

// Deterministic bytes (a small LCG), floats in [0, 1].
void fill_bytes(unsigned char* p, int n, unsigned seed) {
  for (int i = 0; i < n; ++i) {
    seed = seed * 1103515245u + 12345u;
    p[i] = static_cast<unsigned char>(seed >> 16);
  }
}
void fill_floats(float* p, int n, unsigned seed) {
  for (int i = 0; i < n; ++i) {
    seed = seed * 1103515245u + 12345u;
    p[i] = static_cast<float>((seed >> 8) & 0xffff) / 65535.0f;
  }
}

// Every level GL holds for the bound texture: its size and its texels as RGBA bytes.
void record_levels(const SceneParams& p, GLenum target) {
  static unsigned char texels[64 * 64 * 16 * 4];
  for (GLint level = 0; level < 8; ++level) {
    GLint w = 0, h = 0, d = 0;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH, &d);
    record(p, w), record(p, h), record(p, d);
    if (w == 0 || w * h * d * 4 > static_cast<GLint>(sizeof texels)) continue;
    std::memset(texels, 0xA5, sizeof texels);
    glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    for (GLint i = 0; i < w * h * d * 4; ++i) record(p, texels[i]);
  }
  record(p, glGetError());
}

}  // namespace

MGL_SCENE(glu_mipmaps_read_back,
          "gluBuild2DMipmaps of packed types and gluBuild3DMipmaps/Levels built into GL: every level read back") {
  static unsigned char bytes[16 * 16 * 16 * 4];
  static float floats[8 * 8 * 8 * 4];
  fill_bytes(bytes, sizeof bytes, 5);
  fill_floats(floats, 8 * 8 * 8 * 4, 9);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // GLU hands its levels unpadded
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  GLuint tex[6];
  glGenTextures(6, tex);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  record(p, gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA8, 13, 7, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, bytes));
  record_levels(p, GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  record(p, gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGB8, 16, 8, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 0, 1, 3, bytes));
  record_levels(p, GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_3D, tex[2]);
  record(p, gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGB8, 5, 3, 6, GL_RGB, GL_UNSIGNED_BYTE, bytes));
  record_levels(p, GL_TEXTURE_3D);
  glBindTexture(GL_TEXTURE_3D, tex[3]);
  record(p, gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA8, 8, 8, 4, GL_RGBA, GL_FLOAT, floats));
  record_levels(p, GL_TEXTURE_3D);
  glBindTexture(GL_TEXTURE_3D, tex[4]);
  record(p, gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA8, 4, 4, 8, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 1, 1,
                                   3, bytes));
  record_levels(p, GL_TEXTURE_3D);
  glBindTexture(GL_TEXTURE_3D, tex[5]);
  record(p, gluBuild3DMipmaps(GL_TEXTURE_3D, GL_LUMINANCE8_ALPHA8, 16, 4, 4, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE,
                              bytes));
  record_levels(p, GL_TEXTURE_3D);
  glDeleteTextures(6, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glClear(GL_COLOR_BUFFER_BIT);
}

// ---- NURBS ---------------------------------------------------------------------------
namespace {

GLfloat g_curve_knots[] = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
GLfloat g_curve_ctl[] = {-2.2f, -1.6f, 0, -1.2f, 1.7f, 0.5f, 0, -1.5f, 0.3f,
                         0.9f, 2.2f, -0.8f, 1.6f, -0.6f, 0, 2.3f, 1.8f, 1.0f};

void nurbs_curve_scene(const SceneParams& p) {
  lit_quadric_view(p, true);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  GLUnurbs* n = gluNewNurbsRenderer();
  const struct {
    GLenum method;
    float value;
    float r, g, b;
  } runs[] = {{GLU_PATH_LENGTH, 50, 1, 1, 1},    {GLU_PATH_LENGTH, 2, 1, 0.4f, 0.2f},
              {GLU_PARAMETRIC_ERROR, 0.5f, 0.3f, 1, 0.3f}, {GLU_DOMAIN_DISTANCE, 5, 0.3f, 0.5f, 1},
              {GLU_OBJECT_PATH_LENGTH, 0, 1, 1, 0.2f}};
  float dy = 0;
  for (const auto& r : runs) {
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, static_cast<GLfloat>(r.method));
    if (r.method == GLU_DOMAIN_DISTANCE || r.method == GLU_OBJECT_PATH_LENGTH) {
      gluNurbsProperty(n, GLU_U_STEP, r.method == GLU_DOMAIN_DISTANCE ? r.value : 7);
    } else {
      gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, r.value);
    }
    glColor3f(r.r, r.g, r.b);
    glPushMatrix();
    glTranslatef(0, dy, 0);
    gluBeginCurve(n);
    gluNurbsCurve(n, 10, g_curve_knots, 3, g_curve_ctl, 4, GL_MAP1_VERTEX_3);
    gluEndCurve(n);
    glPopMatrix();
    dy += 0.35f;
  }
  // A colour curve beside the vertex curve, and a rational circle.
  GLfloat col[24];
  for (int i = 0; i < 24; ++i) col[i] = static_cast<float>((i * 7) % 11) / 10.0f;
  gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_PATH_LENGTH);
  gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 10);
  glPushMatrix();
  glTranslatef(0, -0.8f, 0.5f);
  gluBeginCurve(n);
  gluNurbsCurve(n, 10, g_curve_knots, 4, col, 4, GL_MAP1_COLOR_4);
  gluNurbsCurve(n, 10, g_curve_knots, 3, g_curve_ctl, 4, GL_MAP1_VERTEX_3);
  gluEndCurve(n);
  glPopMatrix();
  const float w = std::sqrt(0.5f);
  GLfloat ck[] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
  GLfloat cc[] = {1, 0, 0, 1, w, w, 0, w, 0, 1, 0, 1, -w, w, 0, w, -1, 0, 0, 1,
                  -w, -w, 0, w, 0, -1, 0, 1, w, -w, 0, w, 1, 0, 0, 1};
  glColor3f(0.9f, 0.2f, 0.9f);
  gluBeginCurve(n);
  gluNurbsCurve(n, 12, ck, 4, cc, 3, GL_MAP1_VERTEX_4);
  gluEndCurve(n);
  gluDeleteNurbsRenderer(n);
}

// The wave of demos/trimmed_surface.h (3x2 bicubic patches), with colour
// (GL_COLOR_MATERIAL) or normals.
MglTrimmedWave g_wave;

void nurbs_surface_scene(const SceneParams& p, GLenum method, GLenum display, bool extra_maps) {
  lit_quadric_view(p, true);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  mgl_trimmed_wave(&g_wave);
  glRotatef(-55, 1, 0, 0);
  GLUnurbs* n = gluNewNurbsRenderer();
  gluNurbsProperty(n, GLU_SAMPLING_METHOD, static_cast<GLfloat>(method));
  if (method == GLU_DOMAIN_DISTANCE) {
    gluNurbsProperty(n, GLU_U_STEP, 6);
    gluNurbsProperty(n, GLU_V_STEP, 5);
  } else {
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 25);
  }
  gluNurbsProperty(n, GLU_DISPLAY_MODE, static_cast<GLfloat>(display));
  if (display != GLU_FILL) glDisable(GL_LIGHTING);
  gluBeginSurface(n);
  if (extra_maps) {
    static GLfloat col[6][5][4];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 5; ++j)
        col[i][j][0] = i / 5.0f, col[i][j][1] = j / 4.0f, col[i][j][2] = 0.5f, col[i][j][3] = 1;
    glEnable(GL_COLOR_MATERIAL);
    gluNurbsSurface(n, 10, g_wave.s_knots, 9, g_wave.t_knots, 5 * 4, 4, &col[0][0][0], 4, 4, GL_MAP2_COLOR_4);
  }
  gluNurbsSurface(n, 10, g_wave.s_knots, 9, g_wave.t_knots, 5 * 3, 3, &g_wave.ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  gluEndSurface(n);
  gluDeleteNurbsRenderer(n);
}

}  // namespace

MGL_SCENE(glu_nurbs_curves, "NURBS curves by every sampling method, a colour curve, a rational circle") {
  nurbs_curve_scene(p);
}
MGL_SCENE(glu_nurbs_surface_domain, "A lit bicubic NURBS surface of 3x2 patches, GLU_DOMAIN_DISTANCE, with a colour map") {
  nurbs_surface_scene(p, GLU_DOMAIN_DISTANCE, GLU_FILL, true);
}
MGL_SCENE(glu_nurbs_surface_outline_polygon, "The NURBS surface as GLU_OUTLINE_POLYGON, GLU_DOMAIN_DISTANCE") {
  nurbs_surface_scene(p, GLU_DOMAIN_DISTANCE, GLU_OUTLINE_POLYGON, false);
}
MGL_SCENE(glu_nurbs_surface_path_length, "The lit NURBS surface, GLU_PATH_LENGTH (libGLU tessellates the domain itself)") {
  nurbs_surface_scene(p, GLU_PATH_LENGTH, GLU_FILL, false);
}
MGL_SCENE(glu_nurbs_surface_outline_patch, "The NURBS surface as GLU_OUTLINE_PATCH: each patch's border") {
  nurbs_surface_scene(p, GLU_PATH_LENGTH, GLU_OUTLINE_PATCH, false);
}

namespace {

// The wave trimmed by its border, the hole and the island in it.
void nurbs_trimmed_scene(const SceneParams& p, GLenum display) {
  lit_quadric_view(p, true);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  MglTrimmedWave& w = g_wave;
  mgl_trimmed_wave(&w);
  glRotatef(-55, 1, 0, 0);
  GLUnurbs* n = gluNewNurbsRenderer();
  gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 25);
  gluNurbsProperty(n, GLU_DISPLAY_MODE, static_cast<GLfloat>(display));
  if (display != GLU_FILL) glDisable(GL_LIGHTING);
  gluBeginSurface(n);
  gluNurbsSurface(n, 10, w.s_knots, 9, w.t_knots, 5 * 3, 3, &w.ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  gluBeginTrim(n);
  gluPwlCurve(n, 5, &w.border[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(n);
  gluBeginTrim(n);
  gluNurbsCurve(n, 8, w.arc_knots, 2, &w.arc[0][0], 4, GLU_MAP1_TRIM_2);
  gluPwlCurve(n, 3, &w.back[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(n);
  gluBeginTrim(n);
  gluPwlCurve(n, 4, &w.island[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(n);
  gluEndSurface(n);
  gluDeleteNurbsRenderer(n);
}

}  // namespace

MGL_SCENE(glu_nurbs_trimmed, "The lit NURBS surface trimmed: a hole of a NURBS arc and a polyline, an island in it") {
  nurbs_trimmed_scene(p, GLU_FILL);
}
MGL_SCENE(glu_nurbs_trimmed_outline_patch, "The trimmed NURBS surface as GLU_OUTLINE_PATCH: the trimming curves") {
  nurbs_trimmed_scene(p, GLU_OUTLINE_PATCH);
}
