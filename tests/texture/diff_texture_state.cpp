// Differential sequences of texture state (GL 1.5 § 3.8, tables 6.19-6.22): objects,
// parameters, environments, coordinate generation, units and enables; every value by
// each query variant, every error code. Compiled twice like tests/api's sequences.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "texture_sequences.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

const GLenum kTargets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};

struct Pname {
  const char* name;
  GLenum pname;
  int count;
};
#define MGL_P(name, n) Pname{#name, name, n}
const Pname kParams[] = {
    MGL_P(GL_TEXTURE_MIN_FILTER, 1),   MGL_P(GL_TEXTURE_MAG_FILTER, 1),   MGL_P(GL_TEXTURE_WRAP_S, 1),
    MGL_P(GL_TEXTURE_WRAP_T, 1),       MGL_P(GL_TEXTURE_WRAP_R, 1),       MGL_P(GL_TEXTURE_BORDER_COLOR, 4),
    MGL_P(GL_TEXTURE_PRIORITY, 1),     MGL_P(GL_TEXTURE_RESIDENT, 1),     MGL_P(GL_TEXTURE_MIN_LOD, 1),
    MGL_P(GL_TEXTURE_MAX_LOD, 1),      MGL_P(GL_TEXTURE_BASE_LEVEL, 1),   MGL_P(GL_TEXTURE_MAX_LEVEL, 1),
    MGL_P(GL_TEXTURE_LOD_BIAS, 1),     MGL_P(GL_DEPTH_TEXTURE_MODE, 1),   MGL_P(GL_TEXTURE_COMPARE_MODE, 1),
    MGL_P(GL_TEXTURE_COMPARE_FUNC, 1), MGL_P(GL_GENERATE_MIPMAP, 1)};
const Pname kEnvParams[] = {
    MGL_P(GL_TEXTURE_ENV_MODE, 1), MGL_P(GL_TEXTURE_ENV_COLOR, 4), MGL_P(GL_COMBINE_RGB, 1),
    MGL_P(GL_COMBINE_ALPHA, 1),    MGL_P(GL_SOURCE0_RGB, 1),       MGL_P(GL_SOURCE1_RGB, 1),
    MGL_P(GL_SOURCE2_RGB, 1),      MGL_P(GL_SOURCE0_ALPHA, 1),     MGL_P(GL_SOURCE1_ALPHA, 1),
    MGL_P(GL_SOURCE2_ALPHA, 1),    MGL_P(GL_OPERAND0_RGB, 1),      MGL_P(GL_OPERAND1_RGB, 1),
    MGL_P(GL_OPERAND2_RGB, 1),     MGL_P(GL_OPERAND0_ALPHA, 1),    MGL_P(GL_OPERAND1_ALPHA, 1),
    MGL_P(GL_OPERAND2_ALPHA, 1),   MGL_P(GL_RGB_SCALE, 1),         MGL_P(GL_ALPHA_SCALE, 1)};
#undef MGL_P

// Every parameter of the object bound to `target`, by glGetTexParameterfv and iv.
void log_parameters(Log& log, const std::string& label, GLenum target) {
  for (const Pname& p : kParams) {
    GLfloat f[4] = {kFloatSentinel, kFloatSentinel, kFloatSentinel, kFloatSentinel};
    GLint i[4] = {kIntSentinel, kIntSentinel, kIntSentinel, kIntSentinel};
    glGetTexParameterfv(target, p.pname, f);
    err(log, label + " " + p.name + " fv error");
    log.floats(label + " " + p.name + " fv", f, p.count);
    glGetTexParameteriv(target, p.pname, i);
    err(log, label + " " + p.name + " iv error");
    log.integers(label + " " + p.name + " iv", i, p.count);
  }
}

void log_env(Log& log, const std::string& label) {
  for (const Pname& p : kEnvParams) {
    GLfloat f[4] = {kFloatSentinel, kFloatSentinel, kFloatSentinel, kFloatSentinel};
    GLint i[4] = {kIntSentinel, kIntSentinel, kIntSentinel, kIntSentinel};
    glGetTexEnvfv(GL_TEXTURE_ENV, p.pname, f);
    err(log, label + " " + p.name + " fv error");
    log.floats(label + " " + p.name + " fv", f, p.count);
    glGetTexEnviv(GL_TEXTURE_ENV, p.pname, i);
    err(log, label + " " + p.name + " iv error");
    log.integers(label + " " + p.name + " iv", i, p.count);
  }
  GLfloat f = kFloatSentinel;
  GLint i = kIntSentinel;
  glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &f);
  glGetTexEnviv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &i);
  err(log, label + " lod bias error");
  log.floats(label + " GL_TEXTURE_LOD_BIAS fv", &f, 1);
  log.integers(label + " GL_TEXTURE_LOD_BIAS iv", &i, 1);
}

void log_gen(Log& log, const std::string& label) {
  const GLenum coords[] = {GL_S, GL_T, GL_R, GL_Q};
  for (GLenum c : coords) {
    const std::string n = label + " " + hex(c);
    const GLenum pnames[] = {GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE};
    for (GLenum p : pnames) {
      const int count = p == GL_TEXTURE_GEN_MODE ? 1 : 4;
      GLfloat f[4] = {kFloatSentinel, kFloatSentinel, kFloatSentinel, kFloatSentinel};
      GLint i[4] = {kIntSentinel, kIntSentinel, kIntSentinel, kIntSentinel};
      GLdouble d[4] = {-7, -7, -7, -7};
      glGetTexGenfv(c, p, f);
      glGetTexGeniv(c, p, i);
      glGetTexGendv(c, p, d);
      err(log, n + " " + hex(p) + " error");
      log.floats(n + " " + hex(p) + " fv", f, count);
      log.integers(n + " " + hex(p) + " iv", i, count);
      log.doubles(n + " " + hex(p) + " dv", d, count);
    }
  }
}

const StateVar kUnitVars[] = {
    MGL_STATE_VAR(GL_ACTIVE_TEXTURE, 1),        MGL_STATE_VAR(GL_CLIENT_ACTIVE_TEXTURE, 1),
    MGL_STATE_VAR(GL_TEXTURE_BINDING_1D, 1),    MGL_STATE_VAR(GL_TEXTURE_BINDING_2D, 1),
    MGL_STATE_VAR(GL_TEXTURE_BINDING_3D, 1),    MGL_STATE_VAR(GL_TEXTURE_BINDING_CUBE_MAP, 1),
    MGL_STATE_VAR(GL_TEXTURE_1D, 1),            MGL_STATE_VAR(GL_TEXTURE_2D, 1),
    MGL_STATE_VAR(GL_TEXTURE_3D, 1),            MGL_STATE_VAR(GL_TEXTURE_CUBE_MAP, 1),
    MGL_STATE_VAR(GL_TEXTURE_GEN_S, 1),         MGL_STATE_VAR(GL_TEXTURE_GEN_T, 1),
    MGL_STATE_VAR(GL_TEXTURE_GEN_R, 1),         MGL_STATE_VAR(GL_TEXTURE_GEN_Q, 1),
    MGL_STATE_VAR(GL_CURRENT_TEXTURE_COORDS, 4)};
const StateVar kLimits[] = {MGL_STATE_VAR(GL_MAX_TEXTURE_SIZE, 1), MGL_STATE_VAR(GL_MAX_3D_TEXTURE_SIZE, 1),
                            MGL_STATE_VAR(GL_MAX_CUBE_MAP_TEXTURE_SIZE, 1), MGL_STATE_VAR(GL_MAX_TEXTURE_UNITS, 1),
                            MGL_STATE_VAR(GL_MAX_TEXTURE_LOD_BIAS, 1)};

void log_unit(Log& log) {
  for (const StateVar& v : kUnitVars) query_all(log, v);
  const GLenum caps[] = {GL_TEXTURE_1D,    GL_TEXTURE_2D,    GL_TEXTURE_3D,    GL_TEXTURE_CUBE_MAP,
                         GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
  for (GLenum c : caps) log.integer("glIsEnabled(" + hex(c) + ")", glIsEnabled(c));
  err(log, "glIsEnabled error");
}

}  // namespace

void texture_defaults(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  for (const StateVar& v : kLimits) query_all(log, v);
  // Mesa offers its compressed formats (S3TC, FXT1, RGTC, ...); GL 1.5 requires none.
  query_all(log, StateVar{"GL_NUM_COMPRESSED_TEXTURE_FORMATS", GL_NUM_COMPRESSED_TEXTURE_FORMATS, 1,
                          Rule::informative, Rule::informative});
  log_unit(log);
  for (GLenum t : kTargets) log_parameters(log, "default " + hex(t), t);
  log_env(log, "default env");
  log_gen(log, "default gen");
  // A fresh object has the same defaults.
  GLuint names[4];
  glGenTextures(4, names);
  for (int k = 0; k < 4; ++k) {
    glBindTexture(kTargets[k], names[k]);
    log_parameters(log, "new " + hex(kTargets[k]), kTargets[k]);
  }
  glDeleteTextures(4, names);
  err(log, "after delete");
}

void texture_objects(Env& env) {
  Log& log = env.log;
  GLuint names[8] = {};
  MGL_CALL(log, glGenTextures(-1, names));
  MGL_CALL(log, glGenTextures(0, names));
  MGL_CALL(log, glGenTextures(3, names));
  log.integers("generated names", reinterpret_cast<const int*>(names), 3);
  // Generated but never bound: not yet a texture.
  log.integer("glIsTexture(generated)", glIsTexture(names[0]));
  log.integer("glIsTexture(0)", glIsTexture(0));
  log.integer("glIsTexture(unused)", glIsTexture(1000));
  MGL_CALL(log, glBindTexture(GL_TEXTURE_2D, names[0]));
  log.integer("glIsTexture(bound)", glIsTexture(names[0]));
  query_all(log, StateVar{"GL_TEXTURE_BINDING_2D", GL_TEXTURE_BINDING_2D, 1});
  // A name bound to another target is GL_INVALID_OPERATION, the binding unchanged.
  MGL_CALL(log, glBindTexture(GL_TEXTURE_1D, names[0]));
  MGL_CALL(log, glBindTexture(GL_TEXTURE_CUBE_MAP, names[0]));
  query_all(log, StateVar{"GL_TEXTURE_BINDING_1D", GL_TEXTURE_BINDING_1D, 1});
  // Bad targets.
  const GLenum bad[] = {0, GL_TEXTURE, GL_PROXY_TEXTURE_2D, GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_2D + 1, 0xFFFF};
  for (GLenum b : bad) {
    glBindTexture(b, names[1]);
    err(log, "glBindTexture(" + hex(b) + ")");
  }
  log.integer("glIsTexture(after bad binds)", glIsTexture(names[1]));
  // Binding an unused name creates it; the next generated names come after it.
  MGL_CALL(log, glBindTexture(GL_TEXTURE_3D, 50));
  log.integer("glIsTexture(50)", glIsTexture(50));
  MGL_CALL(log, glGenTextures(2, names + 3));
  log.integers("names after 50", reinterpret_cast<const int*>(names + 3), 2);
  // Parameters belong to the object: they follow it through rebinding.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  MGL_CALL(log, glBindTexture(GL_TEXTURE_2D, 0));
  log_parameters(log, "default 2D after rebinding", GL_TEXTURE_2D);
  MGL_CALL(log, glBindTexture(GL_TEXTURE_2D, names[0]));
  log_parameters(log, "names[0] again", GL_TEXTURE_2D);
  // Deleting unbinds it (the binding reverts to 0); its name is free, never reused.
  MGL_CALL(log, glDeleteTextures(-1, names));
  const GLuint to_delete[] = {names[0], 0, 12345, names[0]};
  MGL_CALL(log, glDeleteTextures(4, to_delete));
  query_all(log, StateVar{"GL_TEXTURE_BINDING_2D", GL_TEXTURE_BINDING_2D, 1});
  log.integer("glIsTexture(deleted)", glIsTexture(names[0]));
  log_parameters(log, "after delete", GL_TEXTURE_2D);
  MGL_CALL(log, glGenTextures(1, names + 5));
  log.integers("name after delete", reinterpret_cast<const int*>(names + 5), 1);
  // The deleted name can be bound again: a new object with the defaults, any target.
  MGL_CALL(log, glBindTexture(GL_TEXTURE_1D, names[0]));
  log_parameters(log, "rebound deleted name", GL_TEXTURE_1D);
  // Between glBegin and glEnd.
  glBegin(GL_POINTS);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glEnd();
  err(log, "glBindTexture inside glBegin/glEnd");
  glBegin(GL_POINTS);
  glGenTextures(1, names + 6);
  glEnd();
  err(log, "glGenTextures inside glBegin/glEnd");
  glBegin(GL_POINTS);
  log.integer("glIsTexture inside glBegin/glEnd", glIsTexture(names[1]));
  glEnd();
  err(log, "glIsTexture inside glBegin/glEnd error");
}

void texture_priorities(Env& env) {
  Log& log = env.log;
  GLuint names[3];
  glGenTextures(3, names);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  const GLclampf pr[3] = {0.25f, 2.0f, -1.0f};
  MGL_CALL(log, glPrioritizeTextures(-1, names, pr));
  MGL_CALL(log, glPrioritizeTextures(3, names, pr));
  const GLuint with_zero[] = {0, 9999};
  MGL_CALL(log, glPrioritizeTextures(2, with_zero, pr));
  for (int k = 0; k < 3; ++k) {
    glBindTexture(GL_TEXTURE_2D, names[k]);
    GLfloat f = kFloatSentinel;
    GLint i = kIntSentinel;
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &f);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &i);
    log.floats("priority " + std::to_string(k), &f, 1);
    log.integers("priority iv " + std::to_string(k), &i, 1);
  }
  err(log, "after priorities");
  GLboolean res[3] = {7, 7, 7};
  log.integer("glAreTexturesResident(3)", glAreTexturesResident(3, names, res));
  err(log, "glAreTexturesResident(3) error");
  log.booleans("residences untouched", res, 3);
  log.integer("glAreTexturesResident(-1)", glAreTexturesResident(-1, names, res));
  err(log, "glAreTexturesResident(-1) error");
  const GLuint bad[] = {names[0], 0};
  log.integer("glAreTexturesResident(0 name)", glAreTexturesResident(2, bad, res));
  err(log, "glAreTexturesResident(0 name) error");
  const GLuint unused[] = {names[0], 4242};
  log.integer("glAreTexturesResident(unused)", glAreTexturesResident(2, unused, res));
  err(log, "glAreTexturesResident(unused) error");
  log.booleans("residences still untouched", res, 3);
}

void texture_parameters(Env& env) {
  Log& log = env.log;
  const GLfloat nan = std::numeric_limits<float>::quiet_NaN();
  for (GLenum t : kTargets) {
    const std::string tn = hex(t);
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(t, name);
    // Every accepted value, by each entry point.
    const GLenum mins[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                           GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    for (GLenum m : mins) {
      glTexParameteri(t, GL_TEXTURE_MIN_FILTER, GLint(m));
      err(log, tn + " min filter " + hex(m));
      GLint v = kIntSentinel;
      glGetTexParameteriv(t, GL_TEXTURE_MIN_FILTER, &v);
      log.integers(tn + " min filter read back", &v, 1);
    }
    const GLenum wraps[] = {GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_REPEAT, GL_MIRRORED_REPEAT};
    for (GLenum w : wraps) {
      glTexParameterf(t, GL_TEXTURE_WRAP_S, GLfloat(w));
      const GLfloat wf = GLfloat(w);
      glTexParameterfv(t, GL_TEXTURE_WRAP_T, &wf);
      const GLint wi = GLint(w);
      glTexParameteriv(t, GL_TEXTURE_WRAP_R, &wi);
      err(log, tn + " wrap " + hex(w));
      log_parameters(log, tn + " wrap " + hex(w), t);
    }
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST));
    // Bad values: GL_INVALID_ENUM, nothing changes.
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_MIN_FILTER, GL_REPEAT));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_WRAP_S, GL_NEAREST));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_WRAP_T, 0));
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_MIN_FILTER, nan));
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_MIN_FILTER, 1e20f));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL));
    MGL_CALL(log, glTexParameteri(t, GL_DEPTH_TEXTURE_MODE, GL_RGBA));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_BORDER_COLOR, 0));
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_BORDER_COLOR, 0.5f));
    MGL_CALL(log, glTexParameteri(t, 0x1234, 0));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_ENV_MODE, GL_MODULATE));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_BASE_LEVEL, -1));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_MAX_LEVEL, -1));
    log_parameters(log, tn + " after bad values", t);
    // Levels, lods, bias, priority; scalar float rounding versus vector truncation.
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_BASE_LEVEL, 2.5f));
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_MAX_LEVEL, 7.49f));
    log_parameters(log, tn + " rounded levels", t);
    const GLfloat lv[1] = {3.9f};
    MGL_CALL(log, glTexParameterfv(t, GL_TEXTURE_BASE_LEVEL, lv));
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_MIN_LOD, -2.75f));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_MAX_LOD, 9));
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_LOD_BIAS, 1.6f));
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_PRIORITY, 0.3f));
    MGL_CALL(log, glTexParameteri(t, GL_GENERATE_MIPMAP, 5));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE));
    MGL_CALL(log, glTexParameteri(t, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL));
    MGL_CALL(log, glTexParameteri(t, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY));
    log_parameters(log, tn + " levels lods bias", t);
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_MIN_LOD, 1e30f));
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_MAX_LOD, -1e30f));
    MGL_CALL(log, glTexParameterf(t, GL_TEXTURE_LOD_BIAS, -2.5f));
    MGL_CALL(log, glTexParameteri(t, GL_DEPTH_TEXTURE_MODE, GL_ALPHA));
    log_parameters(log, tn + " huge lods", t);
    // Border colour: clamped; integers map onto [-1, 1].
    const GLfloat bf[4] = {-0.5f, 0.25f, 1.5f, 0.75f};
    MGL_CALL(log, glTexParameterfv(t, GL_TEXTURE_BORDER_COLOR, bf));
    log_parameters(log, tn + " border fv", t);
    const GLint bi[4] = {2147483647, 0, -2147483647 - 1, 1073741824};
    MGL_CALL(log, glTexParameteriv(t, GL_TEXTURE_BORDER_COLOR, bi));
    log_parameters(log, tn + " border iv", t);
    glDeleteTextures(1, &name);
  }
  // Bad targets: GL_INVALID_ENUM for set and get.
  const GLenum bad[] = {0, GL_PROXY_TEXTURE_2D, GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_ENV, 0xFFFF};
  for (GLenum b : bad) {
    glTexParameteri(b, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    err(log, "glTexParameteri(" + hex(b) + ")");
    GLint v = kIntSentinel;
    glGetTexParameteriv(b, GL_TEXTURE_MIN_FILTER, &v);
    err(log, "glGetTexParameteriv(" + hex(b) + ")");
    log.integers("glGetTexParameteriv(" + hex(b) + ") value", &v, 1);
  }
  GLint v = kIntSentinel;
  glGetTexParameteriv(GL_TEXTURE_2D, 0x1234, &v);
  err(log, "glGetTexParameteriv(bad pname)");
  log.integers("glGetTexParameteriv(bad pname) value", &v, 1);
  glBegin(GL_POINTS);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glEnd();
  err(log, "glTexParameteri inside glBegin/glEnd");
  log_parameters(log, "after all", GL_TEXTURE_2D);
}

void texture_environment(Env& env) {
  Log& log = env.log;
  const GLenum modes[] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD, GL_COMBINE};
  for (GLenum m : modes) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(m));
    err(log, "mode " + hex(m));
    GLint v = kIntSentinel;
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
    log.integers("mode read back " + hex(m), &v, 1);
  }
  MGL_CALL(log, glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR));
  MGL_CALL(log, glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 0));
  MGL_CALL(log, glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, float(GL_DECAL)));
  const GLenum combines[] = {GL_REPLACE,  GL_MODULATE, GL_ADD,      GL_ADD_SIGNED,
                             GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
  for (GLenum c : combines) {
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GLint(c));
    err(log, "combine rgb " + hex(c));
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GLint(c));
    err(log, "combine alpha " + hex(c));
    log_env(log, "combine " + hex(c));
  }
  MGL_CALL(log, glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_BLEND));
  const GLenum sources[] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE3,
                            GL_TEXTURE7};
  for (GLenum src : sources)
    for (int k = 0; k < 3; ++k) {
      glTexEnvi(GL_TEXTURE_ENV, GLenum(GL_SOURCE0_RGB + k), GLint(src));
      glTexEnvi(GL_TEXTURE_ENV, GLenum(GL_SOURCE0_ALPHA + k), GLint(src));
      err(log, "source " + std::to_string(k) + " " + hex(src));
      log_env(log, "source " + std::to_string(k) + " " + hex(src));
    }
  MGL_CALL(log, glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_SRC_COLOR));
  MGL_CALL(log, glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_TEXTURE_2D));
  const GLenum operands[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_CONSTANT};
  for (GLenum op : operands)
    for (int k = 0; k < 3; ++k) {
      glTexEnvi(GL_TEXTURE_ENV, GLenum(GL_OPERAND0_RGB + k), GLint(op));
      err(log, "operand rgb " + std::to_string(k) + " " + hex(op));
      glTexEnvi(GL_TEXTURE_ENV, GLenum(GL_OPERAND0_ALPHA + k), GLint(op));
      err(log, "operand alpha " + std::to_string(k) + " " + hex(op));
      log_env(log, "operand " + std::to_string(k) + " " + hex(op));
    }
  const GLfloat scales[] = {1.0f, 2.0f, 4.0f, 3.0f, 0.0f, -2.0f, 1.5f};
  for (GLfloat s : scales) {
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, s);
    err(log, "rgb scale " + num(s));
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, s);
    err(log, "alpha scale " + num(s));
    log_env(log, "scale " + num(s));
  }
  // Colour: clamped; integer form maps onto [-1, 1].
  const GLfloat cf[4] = {-1.0f, 0.5f, 2.0f, 0.125f};
  MGL_CALL(log, glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, cf));
  log_env(log, "colour fv");
  const GLint ci[4] = {2147483647, 1073741824, 0, -5};
  MGL_CALL(log, glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ci));
  log_env(log, "colour iv");
  // The unit's LOD bias.
  MGL_CALL(log, glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -3.75f));
  MGL_CALL(log, glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, 1.0f));
  log_env(log, "lod bias");
  // Bad targets and names.
  MGL_CALL(log, glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_MODULATE));
  MGL_CALL(log, glTexEnvi(0, GL_TEXTURE_ENV_MODE, GL_MODULATE));
  MGL_CALL(log, glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, 1));
  MGL_CALL(log, glTexEnvi(GL_TEXTURE_ENV, 0x1234, 1));
  GLint v = kIntSentinel;
  glGetTexEnviv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, &v);
  err(log, "glGetTexEnviv(bad target)");
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, &v);
  err(log, "glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS)");
  glGetTexEnviv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, &v);
  err(log, "glGetTexEnviv(FILTER_CONTROL, ENV_MODE)");
  log.integers("value after bad queries", &v, 1);
  // Each unit has its own environment.
  glActiveTexture(GL_TEXTURE2);
  log_env(log, "unit 2");
  MGL_CALL(log, glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD));
  glActiveTexture(GL_TEXTURE0);
  log_env(log, "unit 0 again");
  glActiveTexture(GL_TEXTURE2);
  log_env(log, "unit 2 again");
  glBegin(GL_POINTS);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glEnd();
  err(log, "glTexEnvi inside glBegin/glEnd");
}

void texture_coordinate_generation(Env& env) {
  Log& log = env.log;
  const GLenum coords[] = {GL_S, GL_T, GL_R, GL_Q};
  const GLenum modes[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_NORMAL_MAP, GL_LINEAR};
  for (GLenum c : coords)
    for (GLenum m : modes) {
      glTexGeni(c, GL_TEXTURE_GEN_MODE, GLint(m));
      err(log, "glTexGeni(" + hex(c) + ", mode " + hex(m) + ")");
      GLint v = kIntSentinel;
      glGetTexGeniv(c, GL_TEXTURE_GEN_MODE, &v);
      log.integers("mode read back", &v, 1);
    }
  MGL_CALL(log, glTexGenf(GL_S, GL_TEXTURE_GEN_MODE, float(GL_OBJECT_LINEAR)));
  MGL_CALL(log, glTexGend(GL_T, GL_TEXTURE_GEN_MODE, double(GL_SPHERE_MAP)));
  const GLint mi = GL_EYE_LINEAR;
  MGL_CALL(log, glTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &mi));
  MGL_CALL(log, glTexGeni(GL_S + 4, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR));
  MGL_CALL(log, glTexGeni(0, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR));
  MGL_CALL(log, glTexGeni(GL_S, 0x1234, GL_EYE_LINEAR));
  // Planes: object planes as given, eye planes times the inverse modelview.
  const GLfloat pf[4] = {1.5f, -2.0f, 0.25f, 3.0f};
  const GLdouble pd[4] = {0.1, 0.2, 0.3, 0.4};
  const GLint pi[4] = {3, -4, 5, 6};
  MGL_CALL(log, glTexGenfv(GL_S, GL_OBJECT_PLANE, pf));
  MGL_CALL(log, glTexGendv(GL_T, GL_OBJECT_PLANE, pd));
  MGL_CALL(log, glTexGeniv(GL_Q, GL_OBJECT_PLANE, pi));
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1.0f, 2.0f, -3.0f);
  glRotatef(30.0f, 0.2f, 1.0f, 0.4f);
  glScalef(2.0f, 0.5f, 1.5f);
  MGL_CALL(log, glTexGenfv(GL_S, GL_EYE_PLANE, pf));
  MGL_CALL(log, glTexGendv(GL_R, GL_EYE_PLANE, pd));
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 10);  // a general matrix on the modelview stack
  MGL_CALL(log, glTexGeniv(GL_Q, GL_EYE_PLANE, pi));
  glLoadIdentity();
  log_gen(log, "planes");
  // Planes through the scalar commands are GL_INVALID_ENUM in GL 1.5 (§ 2.10.4); Mesa
  // takes them as (param, 0, 0, 0).
  glTexGenf(GL_S, GL_OBJECT_PLANE, 2.0f);
  log.error("glTexGenf(GL_OBJECT_PLANE)", glGetError()).spec({GL_INVALID_ENUM});
  glTexGeni(GL_T, GL_EYE_PLANE, 2);
  log.error("glTexGeni(GL_EYE_PLANE)", glGetError()).spec({GL_INVALID_ENUM});
  // Both sides back to the same planes.
  MGL_CALL(log, glTexGenfv(GL_S, GL_OBJECT_PLANE, pf));
  MGL_CALL(log, glTexGenfv(GL_T, GL_EYE_PLANE, pf));
  MGL_CALL(log, glTexGenfv(GL_S, GL_TEXTURE_GEN_MODE, pf));
  GLint v[4] = {kIntSentinel, kIntSentinel, kIntSentinel, kIntSentinel};
  glGetTexGeniv(GL_Q + 1, GL_TEXTURE_GEN_MODE, v);
  err(log, "glGetTexGeniv(bad coord)");
  glGetTexGeniv(GL_S, 0x1234, v);
  err(log, "glGetTexGeniv(bad pname)");
  log.integers("after bad queries", v, 4);
  // Per unit.
  glActiveTexture(GL_TEXTURE1);
  log_gen(log, "unit 1");
  glActiveTexture(GL_TEXTURE0);
  glBegin(GL_POINTS);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glEnd();
  err(log, "glTexGeni inside glBegin/glEnd");
  log_gen(log, "final");
}

void texture_units(Env& env) {
  Log& log = env.log;
  GLuint names[4];
  glGenTextures(4, names);
  for (int u = 0; u < 8; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    err(log, "glActiveTexture(" + std::to_string(u) + ")");
    glBindTexture(GL_TEXTURE_2D, names[u % 4]);
    glMultiTexCoord4f(GLenum(GL_TEXTURE0 + u), float(u), 1.0f, 2.0f, 3.0f);
    if (u % 2) glEnable(GL_TEXTURE_2D);
    if (u % 3 == 0) glEnable(GL_TEXTURE_CUBE_MAP);
    if (u == 5) glEnable(GL_TEXTURE_GEN_R);
    err(log, "unit set-up " + std::to_string(u));
  }
  for (int u = 0; u < 8; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    log_unit(log);
  }
  // Units beyond GL_MAX_TEXTURE_UNITS (8): GL 1.5 has none; Mesa accepts up to its 192
  // combined image units.
  glActiveTexture(GL_TEXTURE8);
  log.error("glActiveTexture(GL_TEXTURE8)", glGetError()).spec({GL_INVALID_ENUM});
  glActiveTexture(GL_TEXTURE0 + 200);
  err(log, "glActiveTexture(GL_TEXTURE0 + 200)");
  glActiveTexture(GL_TEXTURE0 - 1);
  err(log, "glActiveTexture(GL_TEXTURE0 - 1)");
  glActiveTexture(GL_TEXTURE3);
  MGL_CALL(log, glClientActiveTexture(GL_TEXTURE8));
  MGL_CALL(log, glClientActiveTexture(GL_TEXTURE5));
  log_unit(log);
  // Disabling, one by one.
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_TEXTURE_CUBE_MAP);
  err(log, "disables");
  log_unit(log);
  glBegin(GL_POINTS);
  glActiveTexture(GL_TEXTURE1);
  glEnd();
  err(log, "glActiveTexture inside glBegin/glEnd");
  query_all(log, StateVar{"GL_ACTIVE_TEXTURE", GL_ACTIVE_TEXTURE, 1});
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE

namespace mgl::apitest::MGL_SCENE_SIDE {

// glFog (§ 3.10, table 6.14): every parameter through every form, the errors, the
// queries, GL_FOG_BIT, display lists; and the texture matrix stack of each unit.
void fog_state(Env& env) {
  Log& log = env.log;
  const auto state = [&](const std::string& label) {
    query_int(log, label + " mode", GL_FOG_MODE, 1);
    query_float(log, label + " density", GL_FOG_DENSITY, 1);
    query_float(log, label + " start", GL_FOG_START, 1);
    query_float(log, label + " end", GL_FOG_END, 1);
    query_float(log, label + " index", GL_FOG_INDEX, 1);
    query_float(log, label + " color", GL_FOG_COLOR, 4);
    query_int(log, label + " color as integers", GL_FOG_COLOR, 4);
    query_int(log, label + " coordinate source", GL_FOG_COORD_SRC, 1);
  };
  state("defaults");
  for (const GLenum m : {GL_LINEAR, GL_EXP2, GL_EXP}) {
    glFogi(GL_FOG_MODE, GLint(m));
    err(log, "mode " + hex(m));
  }
  MGL_CALL(log, glFogi(GL_FOG_MODE, GL_LINEAR_MIPMAP_LINEAR));
  MGL_CALL(log, glFogf(GL_FOG_MODE, float(GL_EXP2)));
  MGL_CALL(log, glFogf(GL_FOG_DENSITY, -0.5f));
  MGL_CALL(log, glFogf(GL_FOG_DENSITY, 0.75f));
  MGL_CALL(log, glFogf(GL_FOG_START, -3.5f));
  MGL_CALL(log, glFogi(GL_FOG_END, 40));
  MGL_CALL(log, glFogf(GL_FOG_INDEX, 3.0f));
  MGL_CALL(log, glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD));
  MGL_CALL(log, glFogi(GL_FOG_COORD_SRC, GL_TEXTURE));
  MGL_CALL(log, glFogf(GL_TEXTURE_ENV_MODE, 1.0f));
  const GLfloat color[4] = {0.25f, -1.0f, 2.0f, 0.5f};
  MGL_CALL(log, glFogfv(GL_FOG_COLOR, color));
  state("after glFogf");
  const GLint icolor[4] = {0x7FFFFFFF, 0, 0x40000000, -5};
  MGL_CALL(log, glFogiv(GL_FOG_COLOR, icolor));
  const GLint iend = 12;
  MGL_CALL(log, glFogiv(GL_FOG_END, &iend));
  state("after glFogiv");
  glPushAttrib(GL_FOG_BIT);
  glFogf(GL_FOG_DENSITY, 0.125f);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glEnable(GL_FOG);
  glPopAttrib();
  err(log, "fog bit");
  state("after glPopAttrib");
  const GLint fog_enabled = glIsEnabled(GL_FOG);
  log.integers("fog enabled after glPopAttrib", &fog_enabled, 1);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glFogf(GL_FOG_START, 7.0f);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glEndList();
  state("after compiling");
  glCallList(list);
  state("after glCallList");
  glDeleteLists(list, 1);
  // One texture matrix stack per unit.
  glMatrixMode(GL_TEXTURE);
  for (int u = 0; u < 3; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    glLoadIdentity();
    glTranslatef(float(u + 1), 0.0f, 0.0f);
    glPushMatrix();
    glScalef(2.0f, 3.0f, 4.0f);
    err(log, "unit " + std::to_string(u) + " texture matrix");
  }
  for (int u = 0; u < 3; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    log_matrix(log, "unit " + std::to_string(u) + " texture matrix", GL_TEXTURE_MATRIX);
    query_int(log, "unit " + std::to_string(u) + " stack depth", GL_TEXTURE_STACK_DEPTH, 1);
    glPopMatrix();
    MGL_CALL(log, glPopMatrix());
  }
  glActiveTexture(GL_TEXTURE0);
  glMatrixMode(GL_MODELVIEW);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
