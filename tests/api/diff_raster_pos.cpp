// Differential sequence for the current raster position's attributes (GL 1.5 § 2.13):
// glRasterPos lit (directional, positional, attenuated and spot lights, local viewer,
// separate specular, colour material, two-sided models, modelviews that do and do not
// keep lengths), textured (every texgen mode with and without a texture, the texture
// matrix) and fogged (eye distance or the fog coordinate). GL_CURRENT_RASTER_COLOR,
// _SECONDARY_COLOR, _TEXTURE_COORDS, _DISTANCE and _POSITION are compared exactly with
// Mesa's (its rastpos.c computes them in float on the CPU). Compiled twice like the
// other diff_*.cpp files.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <string>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

constexpr GLenum kCurrentRasterSecondaryColor = 0x845F;  // GL 2.1, answered by Mesa

void log_raster(Log& log, const std::string& label) {
  query_float(log, label + " position", GL_CURRENT_RASTER_POSITION, 4);
  query_int(log, label + " valid", GL_CURRENT_RASTER_POSITION_VALID, 1);
  query_float(log, label + " colour", GL_CURRENT_RASTER_COLOR, 4);
  query_float(log, label + " secondary", kCurrentRasterSecondaryColor, 4);
  query_float(log, label + " texcoords", GL_CURRENT_RASTER_TEXTURE_COORDS, 4);
  query_float(log, label + " distance", GL_CURRENT_RASTER_DISTANCE, 1);
  err(log, label + " error");
}

// Positions around the view, as a lit textbook scene places its labels.
void positions(Log& log, const std::string& label) {
  const float p[][4] = {{0.0f, 0.0f, 0.0f, 1.0f},  {0.3f, -0.2f, 0.5f, 1.0f}, {-0.7f, 0.4f, -0.3f, 1.0f},
                        {0.2f, 0.6f, 0.9f, 2.0f}, {1.5f, 0.0f, 0.0f, 1.0f}};
  for (int i = 0; i < 5; ++i) {
    glRasterPos4fv(p[i]);
    log_raster(log, label + " #" + std::to_string(i));
  }
}

void lit_setup() {
  glEnable(GL_LIGHTING);
  const GLfloat amb[4] = {0.1f, 0.15f, 0.2f, 1.0f}, dif[4] = {0.9f, 0.7f, 0.5f, 0.6f}, spe[4] = {0.8f, 0.9f, 1.0f, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
  glMaterialfv(GL_FRONT, GL_SPECULAR, spe);
  glMaterialf(GL_FRONT, GL_SHININESS, 17.0f);
  const GLfloat emi[4] = {0.05f, 0.0f, 0.02f, 1.0f};
  glMaterialfv(GL_FRONT, GL_EMISSION, emi);
  const GLfloat back[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  glMaterialfv(GL_BACK, GL_DIFFUSE, back);  // unused: the front material alone lights
  glNormal3f(0.3f, 0.4f, 0.9f);              // not unit length: Mesa never normalizes it
}

}  // namespace

void raster_pos_lit(Env& env) {
  Log& log = env.log;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.1f, -0.2f, -3.0f);
  glColor4f(0.25f, 0.5f, 0.75f, 0.4f);
  glSecondaryColor3f(0.1f, 0.2f, 0.3f);
  positions(log, "unlit");
  lit_setup();
  glEnable(GL_LIGHT0);
  positions(log, "light 0 directional, rotation and translation");
  glLoadIdentity();
  glTranslatef(0.1f, -0.2f, -3.0f);
  glRotatef(30.0f, 0.2f, 1.0f, 0.1f);
  positions(log, "rotated");
  glScalef(1.5f, 0.8f, 1.2f);
  positions(log, "scaled: eye coordinates");
  // A positional light with attenuation, and a spot light; light 2 directional coloured.
  glPushMatrix();
  glLoadIdentity();
  const GLfloat p1[4] = {1.0f, 2.0f, 1.0f, 1.0f}, d1[4] = {0.3f, 0.9f, 0.2f, 1.0f};
  glLightfv(GL_LIGHT1, GL_POSITION, p1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.05f);
  const GLfloat p2[4] = {-1.0f, 0.5f, 2.0f, 1.0f}, s2[3] = {0.3f, -0.1f, -1.0f}, a2[4] = {0.2f, 0.2f, 0.1f, 1.0f};
  glLightfv(GL_LIGHT2, GL_POSITION, p2);
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, s2);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 40.0f);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 3.0f);
  glLightfv(GL_LIGHT2, GL_AMBIENT, a2);
  glLightfv(GL_LIGHT2, GL_SPECULAR, d1);
  const GLfloat p3[4] = {0.0f, -1.0f, 1.0f, 0.0f}, s3[3] = {0.0f, 1.0f, -1.0f};
  glLightfv(GL_LIGHT3, GL_POSITION, p3);
  glLightfv(GL_LIGHT3, GL_DIFFUSE, d1);
  glLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, s3);
  glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 60.0f);
  glPopMatrix();
  glEnable(GL_LIGHT1);
  positions(log, "positional light");
  glEnable(GL_LIGHT2);
  positions(log, "spot light");
  glEnable(GL_LIGHT3);
  positions(log, "directional spot light");
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  positions(log, "local viewer");
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  positions(log, "separate specular");
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  positions(log, "two-sided model");
  glEnable(GL_COLOR_MATERIAL);
  glColor4f(0.9f, 0.1f, 0.4f, 0.7f);
  positions(log, "colour material");
  glDisable(GL_COLOR_MATERIAL);
  // Only directional lights, a length-preserving modelview: object space.
  glDisable(GL_LIGHT1);
  glDisable(GL_LIGHT2);
  glDisable(GL_LIGHT3);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -2.5f);
  glRotatef(-40.0f, 1.0f, 0.0f, 0.3f);
  positions(log, "directional light, object space");
  glNormal3f(0.0f, 0.0f, -1.0f);
  positions(log, "normal facing away");
  glDisable(GL_LIGHTING);
}

void raster_pos_textured_fogged(Env& env) {
  Log& log = env.log;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
  glTranslatef(0.1f, 0.0f, -0.5f);
  glTexCoord4f(0.3f, 0.6f, 0.9f, 1.0f);
  glNormal3f(0.2f, -0.5f, 0.8f);
  positions(log, "current coordinates");
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.25f, 0.0f);
  glScalef(2.0f, 0.5f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  positions(log, "texture matrix");
  const GLfloat sp[4] = {1.0f, 0.5f, 0.0f, 0.25f}, tp[4] = {0.0f, 2.0f, 1.0f, -0.5f};
  const GLfloat rp[4] = {0.5f, 0.5f, 0.5f, 0.0f}, qp[4] = {0.0f, 0.0f, 0.25f, 1.0f};
  for (GLenum coord : {GL_S, GL_T, GL_R, GL_Q}) {
    const GLfloat* plane = coord == GL_S ? sp : coord == GL_T ? tp : coord == GL_R ? rp : qp;
    glTexGenfv(coord, GL_OBJECT_PLANE, plane);
    glTexGenfv(coord, GL_EYE_PLANE, plane);
  }
  auto with_modes = [&](const std::string& label, GLenum st, GLenum r) {
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, st);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, st);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, r);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, st == GL_SPHERE_MAP || st == GL_REFLECTION_MAP || st == GL_NORMAL_MAP ? GL_EYE_LINEAR : st);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    positions(log, label);
  };
  auto all_modes = [&](const std::string& label) {
    with_modes(label + " object linear", GL_OBJECT_LINEAR, GL_OBJECT_LINEAR);
    with_modes(label + " eye linear", GL_EYE_LINEAR, GL_EYE_LINEAR);
    with_modes(label + " sphere map", GL_SPHERE_MAP, GL_EYE_LINEAR);
    with_modes(label + " reflection map", GL_REFLECTION_MAP, GL_REFLECTION_MAP);
    with_modes(label + " normal map", GL_NORMAL_MAP, GL_NORMAL_MAP);
  };
  all_modes("texgen, no texture:");
  // A complete texture on unit 0: Mesa's texgen then sees the normal in eye space.
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const GLubyte texel[4] = {200, 100, 50, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  all_modes("texgen, textured:");
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &tex);
  for (GLenum cap : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q}) glDisable(cap);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  // Unit 1's coordinates, reported with the active unit.
  glActiveTexture(GL_TEXTURE1);
  glMultiTexCoord4f(GL_TEXTURE1, 0.7f, 0.1f, 0.2f, 0.5f);
  glMatrixMode(GL_TEXTURE);
  glScalef(3.0f, 1.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  positions(log, "unit 1");
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glActiveTexture(GL_TEXTURE0);
  // Fog: the eye distance, or the current fog coordinate.
  glEnable(GL_FOG);
  positions(log, "fog, eye distance");
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  glFogCoordf(2.5f);
  positions(log, "fog coordinate");
  glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
  glDisable(GL_FOG);
  // Distance attenuation of points asks for eye coordinates too.
  const GLfloat att[3] = {1.0f, 0.5f, 0.0f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  positions(log, "point attenuation, sphere map");
  glDisable(GL_TEXTURE_GEN_S);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
