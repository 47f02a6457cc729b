// Differential sequences, part 8: lighting state (GL 1.5 § 2.14, tables 6.9-6.10):
// glLight, glLightModel, glMaterial, glColorMaterial, glNormal and glSecondaryColor, their
// errors and their queries. Compiled twice, against miniGL's headers and Mesa's (see
// diff_util.hpp). Mesa's gl.h declares GL 1.4 commands only with GL_GLEXT_PROTOTYPES.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

const GLenum kLightParams[] = {GL_AMBIENT,        GL_DIFFUSE,          GL_SPECULAR,          GL_POSITION,
                               GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,    GL_SPOT_CUTOFF,       GL_CONSTANT_ATTENUATION,
                               GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
const GLenum kMaterialParams[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_COLOR_INDEXES};

int light_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    default: return 1;
  }
}

int material_count(GLenum pname) { return pname == GL_SHININESS ? 1 : pname == GL_COLOR_INDEXES ? 3 : 4; }

bool is_color(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION;
}

// What GL 1.5 § 6.1.2 makes of a float state value queried as an integer: colours map
// [-1, 1] linearly onto [-2^31, 2^31 - 1] (((2^32 - 1) c - 1) / 2, toward zero, as the
// glGet queries do), other values round to the nearest integer, out-of-range results
// saturate. Mesa truncates instead (and wraps colours beyond 1),
// so the integer queries are judged by the specification.
std::vector<double> spec_ints(const GLfloat* f, int n, bool color) {
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    const double x = static_cast<double>(f[i]);
    const double v = color ? std::trunc((4294967295.0 * x - 1.0) / 2.0) : std::round(x);
    out.push_back(std::clamp(v, -2147483648.0, 2147483647.0));
  }
  return out;
}

// Every parameter of one light, by glGetLightfv and glGetLightiv.
void log_light(Log& log, const std::string& label, GLenum light) {
  for (GLenum pname : kLightParams) {
    GLfloat f[4];
    std::fill(std::begin(f), std::end(f), kFloatSentinel);
    glGetLightfv(light, pname, f);
    const std::string n = label + " " + hex(pname);
    log.floats(n + " glGetLightfv", f, light_count(pname)).as_float();
    GLint i[4];
    std::fill(std::begin(i), std::end(i), kIntSentinel);
    glGetLightiv(light, pname, i);
    log.integers(n + " glGetLightiv", i, light_count(pname)).spec(spec_ints(f, light_count(pname), is_color(pname)));
  }
  err(log, label + " queries");
}

void log_material(Log& log, const std::string& label, GLenum face) {
  for (GLenum pname : kMaterialParams) {
    GLfloat f[4];
    std::fill(std::begin(f), std::end(f), kFloatSentinel);
    glGetMaterialfv(face, pname, f);
    const std::string n = label + " " + hex(pname);
    log.floats(n + " glGetMaterialfv", f, material_count(pname)).as_float();
    GLint i[4];
    std::fill(std::begin(i), std::end(i), kIntSentinel);
    glGetMaterialiv(face, pname, i);
    log.integers(n + " glGetMaterialiv", i, material_count(pname))
        .spec(spec_ints(f, material_count(pname), is_color(pname)));
  }
  err(log, label + " queries");
}

void log_light_model(Log& log, const std::string& label) {
  GLfloat f[4];
  std::fill(std::begin(f), std::end(f), kFloatSentinel);
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
  log.floats(label + " GL_LIGHT_MODEL_AMBIENT", f, 4);
  query_int(log, label + " GL_LIGHT_MODEL_AMBIENT as integers", GL_LIGHT_MODEL_AMBIENT, 4).spec(spec_ints(f, 4, true));
  query_int(log, label + " GL_LIGHT_MODEL_LOCAL_VIEWER", GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  query_int(log, label + " GL_LIGHT_MODEL_TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE, 1);
  query_int(log, label + " GL_LIGHT_MODEL_COLOR_CONTROL", GL_LIGHT_MODEL_COLOR_CONTROL, 1);
  query_int(log, label + " GL_COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE, 1);
  query_int(log, label + " GL_COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER, 1);
  query_int(log, label + " GL_SHADE_MODEL", GL_SHADE_MODEL, 1);
  err(log, label + " light model queries");
}

// The current secondary colour: red, green and blue compared with Mesa; alpha is 0 by
// GL 1.5 § 2.7 (Mesa keeps 1).
void log_secondary(Log& log, const std::string& label) {
  GLfloat f[4];
  std::fill(std::begin(f), std::end(f), kFloatSentinel);
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, f);
  log.floats(label + " rgb", f, 3);
  log.floats(label + " alpha", f + 3, 1).spec({0.0});
  GLint i[4];
  glGetIntegerv(GL_CURRENT_SECONDARY_COLOR, i);
  log.integers(label + " as integers", i, 4).spec(spec_ints(f, 4, true));
}

}  // namespace

void lighting_defaults(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  for (int i = 0; i < 8; ++i) log_light(log, "default light " + std::to_string(i), GL_LIGHT0 + i);
  log_material(log, "default front material", GL_FRONT);
  log_material(log, "default back material", GL_BACK);
  log_light_model(log, "default");
  query_float(log, "GL_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
  log_secondary(log, "GL_CURRENT_SECONDARY_COLOR");
  query_int(log, "GL_MAX_LIGHTS", GL_MAX_LIGHTS, 1);
  for (GLenum cap : {GLenum(GL_LIGHTING), GLenum(GL_COLOR_MATERIAL), GLenum(GL_NORMALIZE), GLenum(GL_RESCALE_NORMAL),
                     GLenum(GL_COLOR_SUM)})
    log.flag("glIsEnabled(" + hex(cap) + ")", glIsEnabled(cap) != 0);
}

void lighting_light_values(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  // Colours as given (not clamped); positions and spot directions in eye coordinates,
  // taken through the modelview current at the call.
  const GLfloat amb[4] = {0.25f, -0.5f, 2.0f, 0.75f};
  glLightfv(GL_LIGHT1, GL_AMBIENT, amb);
  const GLint diff[4] = {0x7FFFFFFF, 0, -0x7FFFFFFF, 0x40000000};
  glLightiv(GL_LIGHT1, GL_DIFFUSE, diff);
  glTranslatef(1.0f, 2.0f, 3.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glScalef(2.0f, 0.5f, 1.0f);
  const GLfloat pos[4] = {1.0f, -2.0f, 0.5f, 1.0f};
  glLightfv(GL_LIGHT1, GL_POSITION, pos);
  const GLfloat dirpos[4] = {0.0f, 1.0f, 1.0f, 0.0f};
  glLightfv(GL_LIGHT2, GL_POSITION, dirpos);
  const GLint ipos[4] = {3, 4, -5, 2};
  glLightiv(GL_LIGHT3, GL_POSITION, ipos);
  const GLfloat dir[3] = {0.0f, 0.0f, -2.0f};
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir);
  glLoadIdentity();
  glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 12.25f);
  glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 45);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 180.0f);
  glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.75f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.25f);
  const GLint quad = 3;
  glLightiv(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, &quad);
  err(log, "valid glLight calls");
  for (int i = 1; i < 4; ++i) log_light(log, "light " + std::to_string(i), GL_LIGHT0 + i);
}

void lighting_light_errors(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  for (GLenum light : {GLenum(GL_LIGHT0 - 1), GLenum(GL_LIGHT0 + 8), GLenum(0), GLenum(GL_LIGHTING)}) {
    glLightfv(light, GL_DIFFUSE, v);
    err(log, "glLightfv(" + hex(light) + ")");
    GLfloat out[4] = {-7, -7, -7, -7};
    glGetLightfv(light, GL_DIFFUSE, out);
    err(log, "glGetLightfv(" + hex(light) + ")");
    log.floats("glGetLightfv(" + hex(light) + ") output untouched", out, 4);
  }
  for (GLenum pname : {GLenum(0), GLenum(GL_EMISSION), GLenum(GL_SHININESS), GLenum(GL_LIGHT_MODEL_AMBIENT)}) {
    glLightfv(GL_LIGHT0, pname, v);
    err(log, "glLightfv(GL_LIGHT0, " + hex(pname) + ")");
    GLfloat out[4] = {-7, -7, -7, -7};
    glGetLightfv(GL_LIGHT0, pname, out);
    err(log, "glGetLightfv(GL_LIGHT0, " + hex(pname) + ")");
    log.floats("glGetLightfv(GL_LIGHT0, " + hex(pname) + ") output untouched", out, 4);
  }
  // The scalar forms take single-valued parameters only.
  // Mesa accepts them and reads past the scalar; the restore below keeps the two sides'
  // state equal for the rest of the sequence.
  glLightf(GL_LIGHT0, GL_DIFFUSE, 0.5f);
  err(log, "glLightf(GL_DIFFUSE)").spec({GL_INVALID_ENUM});
  glLighti(GL_LIGHT0, GL_POSITION, 1);
  err(log, "glLighti(GL_POSITION)").spec({GL_INVALID_ENUM});
  glLightf(GL_LIGHT0, GL_SPOT_DIRECTION, 1.0f);
  err(log, "glLightf(GL_SPOT_DIRECTION)").spec({GL_INVALID_ENUM});
  const GLfloat white[4] = {1, 1, 1, 1}, z[4] = {0, 0, 1, 0}, down[3] = {0, 0, -1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_POSITION, z);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
  // Ranges: exponent [0, 128], cutoff [0, 90] or 180, attenuation >= 0.
  const float bad_exponent[] = {-0.5f, 128.5f, 1000.0f};
  for (float e : bad_exponent) {
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, e);
    err(log, "glLightf(GL_SPOT_EXPONENT, " + num(e) + ")");
  }
  const float bad_cutoff[] = {-1.0f, 90.5f, 179.0f, 181.0f};
  for (float c : bad_cutoff) {
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, c);
    err(log, "glLightf(GL_SPOT_CUTOFF, " + num(c) + ")");
  }
  for (GLenum pname : {GLenum(GL_CONSTANT_ATTENUATION), GLenum(GL_LINEAR_ATTENUATION), GLenum(GL_QUADRATIC_ATTENUATION)}) {
    glLightf(GL_LIGHT0, pname, -0.25f);
    err(log, "glLightf(" + hex(pname) + ", -0.25)");
  }
  glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, 129);
  err(log, "glLighti(GL_SPOT_EXPONENT, 129)");
  // The edges of the ranges are valid.
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.0f);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 0.0f);
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f);
  err(log, "range edges");
  log_light(log, "light 0 after the errors", GL_LIGHT0);
  // Every command inside glBegin/glEnd except glMaterial is an error there.
  glBegin(GL_POINTS);
  glLightfv(GL_LIGHT0, GL_AMBIENT, v);
  glEnd();
  err(log, "glLightfv inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1.0f);
  glEnd();
  err(log, "glLightModelf inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glColorMaterial(GL_FRONT, GL_EMISSION);
  glEnd();
  err(log, "glColorMaterial inside glBegin/glEnd");
  glBegin(GL_POINTS);
  GLfloat out[4] = {-7, -7, -7, -7};
  glGetLightfv(GL_LIGHT0, GL_AMBIENT, out);
  glEnd();
  err(log, "glGetLightfv inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glGetMaterialfv(GL_FRONT, GL_AMBIENT, out);
  glEnd();
  err(log, "glGetMaterialfv inside glBegin/glEnd");
  log_light(log, "light 0 after glBegin/glEnd", GL_LIGHT0);
  log_light_model(log, "after glBegin/glEnd");
}

void lighting_light_model(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const GLfloat amb[4] = {0.1f, 0.2f, -0.3f, 1.5f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 5);
  glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.5f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  err(log, "valid glLightModel calls");
  log_light_model(log, "set");
  const GLint iamb[4] = {0x7FFFFFFF, 0x3FFFFFFF, 0, -0x7FFFFFFF};
  glLightModeliv(GL_LIGHT_MODEL_AMBIENT, iamb);
  err(log, "glLightModeliv(GL_LIGHT_MODEL_AMBIENT)");
  log_light_model(log, "integer ambient");
  glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5f);
  err(log, "glLightModelf(GL_LIGHT_MODEL_AMBIENT)").spec({GL_INVALID_ENUM});
  glLightModeliv(GL_LIGHT_MODEL_AMBIENT, iamb);  // Mesa took the scalar: restore
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR + 7);
  err(log, "glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, bad)");
  glLightModeli(0, 1);
  err(log, "glLightModeli(0)");
  glLightModeli(GL_LIGHT0, 1);
  err(log, "glLightModeli(GL_LIGHT0)");
  log_light_model(log, "after the errors");
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
  glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.0f);
  log_light_model(log, "reset");
}

void lighting_materials(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const GLfloat a[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  const GLfloat d[4] = {0.9f, -0.8f, 1.7f, 0.6f};
  const GLint s[4] = {0x7FFFFFFF, 0x20000000, 0, -0x40000000};
  glMaterialfv(GL_FRONT, GL_AMBIENT, a);
  glMaterialfv(GL_BACK, GL_DIFFUSE, d);
  glMaterialiv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
  glMaterialfv(GL_BACK, GL_EMISSION, a);
  glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
  glMateriali(GL_BACK, GL_SHININESS, 3);
  const GLfloat idx[3] = {1.0f, 2.0f, 3.5f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_COLOR_INDEXES, idx);
  err(log, "valid glMaterial calls");
  log_material(log, "front", GL_FRONT);
  log_material(log, "back", GL_BACK);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, d);
  err(log, "GL_AMBIENT_AND_DIFFUSE");
  log_material(log, "front after GL_AMBIENT_AND_DIFFUSE", GL_FRONT);

  // Errors: bad face, bad name, shininess outside [0, 128], the scalar form of a vector.
  glMaterialfv(GL_LEFT, GL_AMBIENT, a);
  err(log, "glMaterialfv(GL_LEFT)");
  glMaterialfv(0, GL_AMBIENT, a);
  err(log, "glMaterialfv(0)");
  glMaterialfv(GL_FRONT, GL_POSITION, a);
  err(log, "glMaterialfv(GL_POSITION)");
  glMaterialfv(GL_FRONT, 0, a);
  err(log, "glMaterialfv(0 pname)");
  for (float sh : {-1.0f, 128.5f, 1e9f}) {
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, sh);
    err(log, "glMaterialf(GL_SHININESS, " + num(sh) + ")");
  }
  glMateriali(GL_FRONT, GL_SHININESS, 129);
  err(log, "glMateriali(GL_SHININESS, 129)");
  glMaterialf(GL_FRONT, GL_AMBIENT, 0.5f);
  err(log, "glMaterialf(GL_AMBIENT)").spec({GL_INVALID_ENUM});
  glMaterialfv(GL_FRONT, GL_AMBIENT, d);  // Mesa took the scalar and read past it: restore
  log_material(log, "front after the errors", GL_FRONT);
  log_material(log, "back after the errors", GL_BACK);
  // Queries name one face.
  GLfloat out[4] = {-7, -7, -7, -7};
  glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, out);
  err(log, "glGetMaterialfv(GL_FRONT_AND_BACK)");
  log.floats("glGetMaterialfv(GL_FRONT_AND_BACK) output untouched", out, 4);
  glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, out);
  err(log, "glGetMaterialfv(GL_AMBIENT_AND_DIFFUSE)");
  log.floats("glGetMaterialfv(GL_AMBIENT_AND_DIFFUSE) output untouched", out, 4);

  // glMaterial is legal between glBegin and glEnd; afterwards its value is current.
  glBegin(GL_TRIANGLES);
  const GLfloat e[4] = {0.3f, 0.0f, 0.6f, 1.0f};
  glMaterialfv(GL_FRONT, GL_EMISSION, e);
  glMaterialf(GL_BACK, GL_SHININESS, 77.0f);
  glVertex3f(0, 0, 0);
  glEnd();
  err(log, "glMaterial inside glBegin/glEnd");
  log_material(log, "front after glBegin/glEnd", GL_FRONT);
  log_material(log, "back after glBegin/glEnd", GL_BACK);
}

void lighting_color_material(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const GLenum faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
  const GLenum modes[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
  for (GLenum face : faces)
    for (GLenum mode : modes) {
      glColorMaterial(face, mode);
      const std::string n = "glColorMaterial(" + hex(face) + ", " + hex(mode) + ")";
      err(log, n);
      query_int(log, n + " face", GL_COLOR_MATERIAL_FACE, 1);
      query_int(log, n + " mode", GL_COLOR_MATERIAL_PARAMETER, 1);
    }
  glColorMaterial(GL_LEFT, GL_DIFFUSE);
  err(log, "glColorMaterial(GL_LEFT)");
  glColorMaterial(GL_FRONT, GL_SHININESS);
  err(log, "glColorMaterial(GL_SHININESS)");
  glColorMaterial(GL_FRONT, GL_COLOR_INDEXES);
  err(log, "glColorMaterial(GL_COLOR_INDEXES)");
  glColorMaterial(GL_FRONT, GL_POSITION);
  err(log, "glColorMaterial(GL_POSITION)");
  log_light_model(log, "after the errors");

  // Enabling colour material copies the current colour into the tracked properties; so
  // does every glColor while it is on; glMaterial of a tracked property is ignored.
  glColorMaterial(GL_BACK, GL_SPECULAR);
  glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
  glEnable(GL_COLOR_MATERIAL);
  log_material(log, "back after glEnable(GL_COLOR_MATERIAL)", GL_BACK);
  log_material(log, "front after glEnable(GL_COLOR_MATERIAL)", GL_FRONT);
  glColor3f(0.9f, 0.1f, 0.5f);
  log_material(log, "back after glColor", GL_BACK);
  const GLfloat v[4] = {0.5f, 0.5f, 0.5f, 0.5f};
  glMaterialfv(GL_BACK, GL_SPECULAR, v);
  err(log, "glMaterialfv of a tracked property");
  log_material(log, "back after glMaterialfv of a tracked property", GL_BACK);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  log_material(log, "front after glColorMaterial while enabled", GL_FRONT);
  glBegin(GL_POINTS);
  glColor3f(0.3f, 0.6f, 0.9f);
  glVertex2f(0, 0);
  glColor3f(0.7f, 0.2f, 0.1f);
  glEnd();
  log_material(log, "front after glColor inside glBegin/glEnd", GL_FRONT);
  glDisable(GL_COLOR_MATERIAL);
  glColor3f(0.0f, 0.0f, 0.0f);
  log_material(log, "front after glColor with colour material off", GL_FRONT);
}

void lighting_normal_secondary(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glNormal3b(127, -128, 0);
  query_float(log, "glNormal3b", GL_CURRENT_NORMAL, 3);
  const GLshort sv[3] = {32767, -32768, 100};
  glNormal3sv(sv);
  query_float(log, "glNormal3sv", GL_CURRENT_NORMAL, 3);
  glNormal3i(0x7FFFFFFF, 0, -0x7FFFFFFF);
  query_float(log, "glNormal3i", GL_CURRENT_NORMAL, 3);
  const GLdouble dv[3] = {2.5, -0.25, 1e3};
  glNormal3dv(dv);
  query_float(log, "glNormal3dv", GL_CURRENT_NORMAL, 3);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glSecondaryColor3ub(255, 128, 0);
  log_secondary(log, "glSecondaryColor3ub");
  glSecondaryColor3s(-32768, 16384, 32767);
  log_secondary(log, "glSecondaryColor3s");
  const GLuint uv[3] = {0xFFFFFFFFu, 0x80000000u, 1};
  glSecondaryColor3uiv(uv);
  log_secondary(log, "glSecondaryColor3uiv");
  glSecondaryColor3d(1.5, -0.5, 0.25);
  log_secondary(log, "glSecondaryColor3d");
  err(log, "after the current-attribute commands");
}

// Lit vertex colours as floats, through feedback mode (GL_3D_COLOR: the colour as the
// vertex program left it, clamped to [0, 1]). One light, ambient (1, 0, 0), diffuse
// (0, 1, 0) and specular (0, 0, 1) on a white material with no scene colour: red is the
// attenuation, green att * max(n.VP, 0), blue att * the specular coefficient, each
// compared bit for bit. Positional lights with distance attenuation and spots, a local
// viewer and a directional light, under a modelview that translates and rotates (the
// light position's TRANSFORM_POINT, the normals by the inverse's rows). docs/lighting.md
// has what each took to agree. Values below FLT_MIN count as 0: llvmpipe flushes
// denormals (expected-differences.txt, lit-denormals).
void lighting_feedback_colors(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  std::uint32_t state = 12345u;
  const auto unit = [&state] {  // [-1, 1), the same floats on both sides
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 8388608.0f - 1.0f;
  };
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-30, 30, -30, 30, -30, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
  const GLfloat red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1}, blue[4] = {0, 0, 1, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glMaterialfv(GL_FRONT, GL_AMBIENT, white);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glLightfv(GL_LIGHT0, GL_AMBIENT, red);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, green);
  glLightfv(GL_LIGHT0, GL_SPECULAR, blue);
  constexpr int kVertices = 300;
  std::vector<GLfloat> fb(kVertices * 8 + 8);
  struct Config {
    const char* name;
    bool attenuated, spot, local_viewer, directional;
  };
  const Config configs[] = {{"attenuated", true, false, false, false}, {"attenuated spot", true, true, false, false},
                            {"spot", false, true, false, false},       {"attenuated local viewer", true, false, true, false},
                            {"directional", false, false, false, true}};
  for (const Config& c : configs) {
    glLoadIdentity();
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, c.local_viewer);
    glTranslatef(unit(), unit(), unit());
    glRotatef(180.0f * unit(), unit(), unit(), 1.0f);
    const GLfloat pos[4] = {5 * unit(), 5 * unit(), 5 * unit(), c.directional ? 0.0f : 1.5f + unit()};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, c.attenuated ? 1.1f + unit() : 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, c.attenuated ? 0.5f + 0.5f * unit() : 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, c.attenuated ? 0.25f + 0.25f * unit() : 0.0f);
    const GLfloat dir[3] = {unit(), unit(), unit()};
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, c.spot ? 50.0f + 40.0f * unit() : 180.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 20.0f + 20.0f * unit());
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0f + 63.0f * unit());
    glFeedbackBuffer(static_cast<GLsizei>(fb.size()), GL_3D_COLOR, fb.data());
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    for (int i = 0; i < kVertices; ++i) {
      glNormal3f(unit(), unit(), unit());
      glVertex3f(5 * unit(), 5 * unit(), 5 * unit());
    }
    glEnd();
    const GLint n = glRenderMode(GL_RENDER);
    log.integer(std::string(c.name) + " feedback values", n);
    std::vector<GLfloat> colors;
    for (GLint i = 0; i + 8 <= n; i += 8)
      for (int k = 4; k < 7; ++k) colors.push_back(std::fabs(fb[i + k]) < std::numeric_limits<float>::min() ? 0.0f : fb[i + k]);
    log.floats(std::string(c.name) + " lit colours", colors.data(), static_cast<int>(colors.size()));
  }
  err(log, "drawn");
}

// Non-finite and huge lighting parameters: stored, drawn without a crash or a hang.
void lighting_nonfinite(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  const GLfloat p[4] = {nan, 1.0f, inf, 1.0f};
  glLightfv(GL_LIGHT1, GL_POSITION, p);
  const GLfloat c[4] = {inf, -inf, 1e30f, 1.0f};
  glLightfv(GL_LIGHT1, GL_DIFFUSE, c);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 1e30f);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 10.0f);
  glMaterialfv(GL_FRONT, GL_SPECULAR, c);
  glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
  glEnable(GL_NORMALIZE);
  err(log, "non-finite parameters");
  glBegin(GL_TRIANGLES);
  glNormal3f(0.0f, 0.0f, 0.0f);
  glVertex2f(-0.5f, -0.5f);
  glNormal3f(nan, 1.0f, 0.0f);
  glVertex2f(0.5f, -0.5f);
  glNormal3f(1e30f, 1e30f, 1e30f);
  glVertex2f(0.0f, 0.5f);
  glEnd();
  glScalef(0.0f, 0.0f, 0.0f);
  glDisable(GL_NORMALIZE);
  glEnable(GL_RESCALE_NORMAL);
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0.5f, -0.5f);
  glVertex2f(0.0f, 0.5f);
  glEnd();
  glFinish();
  err(log, "drawn");
  log.flag("survived", true);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
