// Differential sequences, part 8: display lists and the attribute stacks (GL 1.5 § 5.4,
// § 6.1.14). Every call is followed by glGetError; list state, stack depths and the
// whole core state are queried between the steps. Compiled twice, against miniGL's
// headers and Mesa's; see diff_util.hpp.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

void list_state(Log& log, const std::string& label) {
  query_int(log, label + " GL_LIST_INDEX", GL_LIST_INDEX, 1);
  query_int(log, label + " GL_LIST_MODE", GL_LIST_MODE, 1);
  query_int(log, label + " GL_LIST_BASE", GL_LIST_BASE, 1);
  err(log, label + " list queries");
}

void stack_depths(Log& log, const std::string& label) {
  query_int(log, label + " GL_ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH, 1);
  query_int(log, label + " GL_CLIENT_ATTRIB_STACK_DEPTH", GL_CLIENT_ATTRIB_STACK_DEPTH, 1);
  err(log, label + " stack depth queries");
}

// Every core state variable by the four glGets, the capabilities and the clip planes.
void all_state(Log& log, const std::string& label) {
  for (const StateVar& v : core_state_vars()) {
    StateVar named = v;
    const std::string name = label + " " + v.name;
    named.name = name.c_str();
    query_all(log, named);
  }
  log_capabilities(log, label);
  for (int i = 0; i < 6; ++i) log_clip_plane(log, label + " clip plane " + std::to_string(i), GL_CLIP_PLANE0 + i);
  GLubyte stipple[128];
  glGetPolygonStipple(stipple);
  log.bytes(label + " polygon stipple", stipple, sizeof stipple);
  err(log, label + " state queries");
}

// Sets every piece of core state to a value other than its default.
void change_state() {
  glColor4f(0.25f, 0.5f, 0.75f, 0.125f);
  glNormal3f(0.6f, 0.0f, 0.8f);
  glEdgeFlag(GL_FALSE);
  glPointSize(3.0f);
  glEnable(GL_POINT_SMOOTH);
  glLineWidth(2.5f);
  glLineStipple(3, 0xF0F0);
  glEnable(GL_LINE_STIPPLE);
  glEnable(GL_LINE_SMOOTH);
  glCullFace(GL_FRONT);
  glFrontFace(GL_CW);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  glPolygonOffset(1.5f, 2.0f);
  glEnable(GL_CULL_FACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_POLYGON_STIPPLE);
  GLubyte stipple[128];
  for (int i = 0; i < 128; ++i) stipple[i] = static_cast<GLubyte>(i * 37 + 11);
  glPolygonStipple(stipple);
  glShadeModel(GL_FLAT);
  glDepthFunc(GL_GEQUAL);
  glDepthMask(GL_FALSE);
  glClearDepth(0.25);
  glEnable(GL_DEPTH_TEST);
  glViewport(3, 4, 50, 40);
  glDepthRange(0.2, 0.7);
  glMatrixMode(GL_PROJECTION);
  const GLdouble plane[4] = {1.0, -2.0, 0.5, 3.0};
  glClipPlane(GL_CLIP_PLANE2, plane);
  glEnable(GL_CLIP_PLANE2);
  glEnable(GL_NORMALIZE);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glDisable(GL_DITHER);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glHint(GL_LINE_SMOOTH_HINT, GL_FASTEST);
  glHint(GL_FOG_HINT, GL_NICEST);
  glScissor(5, 6, 20, 30);
  glEnable(GL_SCISSOR_TEST);
  glListBase(7);
  glPixelStorei(GL_PACK_ALIGNMENT, 2);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
}

// The GL 1.5 initial value of everything change_state() changes.
void default_state(const Env& env) {
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glEdgeFlag(GL_TRUE);
  glPointSize(1.0f);
  glDisable(GL_POINT_SMOOTH);
  glLineWidth(1.0f);
  glLineStipple(1, 0xFFFF);
  glDisable(GL_LINE_STIPPLE);
  glDisable(GL_LINE_SMOOTH);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPolygonOffset(0.0f, 0.0f);
  glDisable(GL_CULL_FACE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_POLYGON_STIPPLE);
  GLubyte stipple[128];
  for (GLubyte& b : stipple) b = 0xFF;
  glPolygonStipple(stipple);
  glShadeModel(GL_SMOOTH);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glDisable(GL_DEPTH_TEST);
  glViewport(0, 0, env.width, env.height);
  glDepthRange(0.0, 1.0);
  const GLdouble plane[4] = {0.0, 0.0, 0.0, 0.0};
  glClipPlane(GL_CLIP_PLANE2, plane);
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_CLIP_PLANE2);
  glDisable(GL_NORMALIZE);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_DITHER);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_DONT_CARE);
  glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
  glHint(GL_FOG_HINT, GL_DONT_CARE);
  glScissor(0, 0, env.width, env.height);
  glDisable(GL_SCISSOR_TEST);
  glListBase(0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
}

}  // namespace

void lists_errors(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  list_state(log, "initial");
  // glNewList (§ 5.4): name 0, bad modes, nesting.
  MGL_CALL(log, glNewList(0, GL_COMPILE));
  MGL_CALL(log, glNewList(1, GL_FRONT));
  MGL_CALL(log, glNewList(1, 0));
  MGL_CALL(log, glEndList());
  MGL_CALL(log, glNewList(5, GL_COMPILE));
  list_state(log, "compiling 5");
  MGL_CALL(log, glNewList(6, GL_COMPILE));
  list_state(log, "after the nested glNewList");
  MGL_CALL(log, glEndList());
  MGL_CALL(log, glEndList());
  log.flag("glIsList(5)", glIsList(5) != GL_FALSE);
  log.flag("glIsList(6)", glIsList(6) != GL_FALSE);
  err(log, "glIsList");
  list_state(log, "after glEndList");
  // Name ranges.
  MGL_CALL(log, glGenLists(-1));
  log.integer("glGenLists(0)", static_cast<long long>(glGenLists(0)));
  err(log, "glGenLists(0)");
  const GLuint first = glGenLists(3);
  err(log, "glGenLists(3)");
  log.flag("glGenLists(3) is not 0", first != 0);
  log.flag("glIsList of generated names", glIsList(first) && glIsList(first + 1) && glIsList(first + 2));
  MGL_CALL(log, glDeleteLists(first, -1));
  MGL_CALL(log, glDeleteLists(first, 0));
  log.flag("glIsList after glDeleteLists(first, 0)", glIsList(first) != GL_FALSE);
  MGL_CALL(log, glDeleteLists(first, 2));
  log.flag("glIsList(first) after deleting", glIsList(first) != GL_FALSE);
  log.flag("glIsList(first + 2) after deleting two", glIsList(first + 2) != GL_FALSE);
  MGL_CALL(log, glDeleteLists(0, 100000));
  log.flag("glIsList(5) after deleting all", glIsList(5) != GL_FALSE);
  log.flag("glIsList(0)", glIsList(0) != GL_FALSE);
  err(log, "glIsList");
  // glCallList(s) of names that are no list, every bad type, negative counts.
  MGL_CALL(log, glCallList(12345));
  const GLuint names[4] = {1, 2, 3, 4};
  MGL_CALL(log, glCallLists(-1, GL_UNSIGNED_INT, names));
  MGL_CALL(log, glCallLists(4, GL_DOUBLE, names));
  MGL_CALL(log, glCallLists(4, GL_RGBA, names));
  MGL_CALL(log, glCallLists(0, GL_UNSIGNED_INT, names));
  MGL_CALL(log, glCallLists(0, GL_DOUBLE, names));
  MGL_CALL(log, glCallLists(-1, GL_DOUBLE, names));
  // Between glBegin and glEnd: the list-management commands fail; glCallList does not.
  glBegin(GL_POINTS);
  MGL_CALL(log, glNewList(7, GL_COMPILE));
  MGL_CALL(log, glEndList());
  MGL_CALL(log, glGenLists(1));
  MGL_CALL(log, glDeleteLists(1, 1));
  MGL_CALL(log, glListBase(3));
  MGL_CALL(log, glCallList(12345));
  MGL_CALL(log, glCallLists(1, GL_UNSIGNED_INT, names));
  glEnd();
  err(log, "glEnd");
  log.flag("glIsList(7) after glNewList inside glBegin/glEnd", glIsList(7) != GL_FALSE);
  list_state(log, "after glBegin/glEnd");
}

// Errors of compiled commands are raised when the list executes, not when it is compiled;
// under GL_COMPILE_AND_EXECUTE both; commands § 5.4 executes at once are not compiled.
void lists_compile_and_execute(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  MGL_CALL(log, glNewList(1, GL_COMPILE));
  MGL_CALL(log, glMatrixMode(GL_FRONT));
  MGL_CALL(log, glEnable(GL_DEPTH_TEST));
  MGL_CALL(log, glLineWidth(-1.0f));
  MGL_CALL(log, glPixelStorei(GL_UNPACK_ALIGNMENT, 3));  // executed now: GL_INVALID_VALUE
  MGL_CALL(log, glPixelStorei(GL_UNPACK_ALIGNMENT, 2));  // executed now, not compiled
  log.flag("glIsEnabled(GL_DEPTH_TEST) while compiling", glIsEnabled(GL_DEPTH_TEST) != GL_FALSE);
  MGL_CALL(log, glBegin(GL_TRIANGLES));
  MGL_CALL(log, glVertex2f(0.0f, 0.0f));
  MGL_CALL(log, glLineWidth(3.0f));  // illegal inside glBegin/glEnd when executed
  MGL_CALL(log, glEnd());
  MGL_CALL(log, glEndList());
  query_int(log, "GL_UNPACK_ALIGNMENT after compiling", GL_UNPACK_ALIGNMENT, 1);
  query_float(log, "GL_LINE_WIDTH after compiling", GL_LINE_WIDTH, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  MGL_CALL(log, glCallList(1));  // the first error is GL_INVALID_ENUM
  err(log, "after glCallList(1) (the later errors were lost)");
  query_float(log, "GL_LINE_WIDTH after glCallList(1)", GL_LINE_WIDTH, 1);
  log.flag("glIsEnabled(GL_DEPTH_TEST) after glCallList(1)", glIsEnabled(GL_DEPTH_TEST) != GL_FALSE);
  query_int(log, "GL_UNPACK_ALIGNMENT after glCallList(1)", GL_UNPACK_ALIGNMENT, 1);
  glDisable(GL_DEPTH_TEST);
  // GL_COMPILE_AND_EXECUTE: the errors now and again at each call.
  MGL_CALL(log, glNewList(2, GL_COMPILE_AND_EXECUTE));
  list_state(log, "compiling 2");
  MGL_CALL(log, glScissor(0, 0, -1, 4));
  MGL_CALL(log, glEnable(GL_CULL_FACE));
  log.flag("glIsEnabled(GL_CULL_FACE) while compiling and executing", glIsEnabled(GL_CULL_FACE) != GL_FALSE);
  MGL_CALL(log, glTranslatef(1.0f, 2.0f, 3.0f));
  MGL_CALL(log, glPushMatrix());
  MGL_CALL(log, glEndList());
  log_matrix(log, "GL_MODELVIEW_MATRIX after compiling 2", GL_MODELVIEW_MATRIX);
  query_int(log, "GL_MODELVIEW_STACK_DEPTH after compiling 2", GL_MODELVIEW_STACK_DEPTH, 1);
  glDisable(GL_CULL_FACE);
  MGL_CALL(log, glCallList(2));
  log.flag("glIsEnabled(GL_CULL_FACE) after glCallList(2)", glIsEnabled(GL_CULL_FACE) != GL_FALSE);
  log_matrix(log, "GL_MODELVIEW_MATRIX after glCallList(2)", GL_MODELVIEW_MATRIX);
  query_int(log, "GL_MODELVIEW_STACK_DEPTH after glCallList(2)", GL_MODELVIEW_STACK_DEPTH, 1);
  // Redefining a list replaces it at glEndList.
  MGL_CALL(log, glNewList(2, GL_COMPILE));
  MGL_CALL(log, glCallList(2));  // compiled: calls the new list 2 when it runs
  MGL_CALL(log, glPopMatrix());
  MGL_CALL(log, glEndList());
  query_int(log, "GL_MODELVIEW_STACK_DEPTH before the recursive list", GL_MODELVIEW_STACK_DEPTH, 1);
  MGL_CALL(log, glCallList(2));  // calls itself until the nesting limit, popping each time
  query_int(log, "GL_MODELVIEW_STACK_DEPTH after the recursive list", GL_MODELVIEW_STACK_DEPTH, 1);
  query_int(log, "GL_MAX_LIST_NESTING", GL_MAX_LIST_NESTING, 1);
  err(log, "GL_MAX_LIST_NESTING");
  // glListBase and glCallLists are compiled; the base applies when the list runs.
  glNewList(10, GL_COMPILE);
  glTranslatef(10.0f, 0.0f, 0.0f);
  glEndList();
  glNewList(11, GL_COMPILE);
  glTranslatef(0.0f, 11.0f, 0.0f);
  glEndList();
  glNewList(3, GL_COMPILE);
  glListBase(10);
  const GLubyte two[2] = {0, 1};
  glCallLists(2, GL_UNSIGNED_BYTE, two);
  glEndList();
  err(log, "compiling 3");
  query_int(log, "GL_LIST_BASE after compiling 3", GL_LIST_BASE, 1);
  glLoadIdentity();
  MGL_CALL(log, glCallList(3));
  query_int(log, "GL_LIST_BASE after glCallList(3)", GL_LIST_BASE, 1);
  log_matrix(log, "GL_MODELVIEW_MATRIX after glCallList(3)", GL_MODELVIEW_MATRIX);
  glLoadIdentity();
  // Every name type of glCallLists, with base 10: offsets 0 and 1.
  const GLbyte b[2] = {0, 1};
  const GLshort s[2] = {0, 1};
  const GLushort us[2] = {0, 1};
  const GLint i[2] = {0, 1};
  const GLuint ui[2] = {0, 1};
  const GLfloat f[2] = {0.0f, 1.0f};
  const GLubyte b2[4] = {0, 0, 0, 1}, b3[6] = {0, 0, 0, 0, 0, 1}, b4[8] = {0, 0, 0, 0, 0, 0, 0, 1};
  const std::pair<GLenum, const void*> types[] = {{GL_BYTE, b},       {GL_UNSIGNED_BYTE, two}, {GL_SHORT, s},
                                                  {GL_UNSIGNED_SHORT, us}, {GL_INT, i},     {GL_UNSIGNED_INT, ui},
                                                  {GL_FLOAT, f},      {GL_2_BYTES, b2},    {GL_3_BYTES, b3},
                                                  {GL_4_BYTES, b4}};
  for (const auto& [type, data] : types) {
    glLoadIdentity();
    glCallLists(2, type, data);
    err(log, "glCallLists type " + hex(type));
    log_matrix(log, "GL_MODELVIEW_MATRIX after glCallLists type " + hex(type), GL_MODELVIEW_MATRIX);
  }
  glListBase(0);
  glLoadIdentity();
  glDeleteLists(1, 20);
}

void attrib_stack_errors(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  stack_depths(log, "initial");
  query_int(log, "GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH, 1).informative();
  query_int(log, "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 1).informative();
  MGL_CALL(log, glPopAttrib());
  MGL_CALL(log, glPopClientAttrib());
  // 16 levels each (the GL 1.5 minimum, and Mesa's), then overflow.
  for (int k = 0; k < 16; ++k) {
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    err(log, "glPushAttrib level " + std::to_string(k + 1));
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    err(log, "glPushClientAttrib level " + std::to_string(k + 1));
  }
  stack_depths(log, "full");
  MGL_CALL(log, glPushAttrib(GL_CURRENT_BIT));
  MGL_CALL(log, glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT));
  stack_depths(log, "after overflow");
  for (int k = 0; k < 16; ++k) {
    glPopAttrib();
    glPopClientAttrib();
  }
  err(log, "16 pops");
  MGL_CALL(log, glPopAttrib());
  MGL_CALL(log, glPopClientAttrib());
  stack_depths(log, "after underflow");
  // Between glBegin and glEnd.
  glBegin(GL_LINES);
  MGL_CALL(log, glPushAttrib(GL_ALL_ATTRIB_BITS));
  MGL_CALL(log, glPopAttrib());
  MGL_CALL(log, glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS));
  MGL_CALL(log, glPopClientAttrib());
  glEnd();
  err(log, "glEnd");
  stack_depths(log, "after glBegin/glEnd");
  // Compiled: glPushAttrib runs when the list does; glPushClientAttrib at once (§ 5.4).
  glNewList(1, GL_COMPILE);
  MGL_CALL(log, glPushAttrib(GL_LINE_BIT));
  MGL_CALL(log, glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT));
  glLineWidth(4.0f);
  glEndList();
  stack_depths(log, "after compiling");
  MGL_CALL(log, glCallList(1));
  stack_depths(log, "after glCallList");
  query_float(log, "GL_LINE_WIDTH after glCallList", GL_LINE_WIDTH, 1);
  MGL_CALL(log, glPopAttrib());
  MGL_CALL(log, glPopClientAttrib());
  query_float(log, "GL_LINE_WIDTH after glPopAttrib", GL_LINE_WIDTH, 1);
  stack_depths(log, "at the end");
  glDeleteLists(1, 1);
}

// Each attribute group alone: push it, change everything, pop, and compare all state.
void attrib_groups(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const std::pair<GLbitfield, const char*> groups[] = {
      {GL_CURRENT_BIT, "GL_CURRENT_BIT"},         {GL_POINT_BIT, "GL_POINT_BIT"},
      {GL_LINE_BIT, "GL_LINE_BIT"},               {GL_POLYGON_BIT, "GL_POLYGON_BIT"},
      {GL_POLYGON_STIPPLE_BIT, "GL_POLYGON_STIPPLE_BIT"}, {GL_PIXEL_MODE_BIT, "GL_PIXEL_MODE_BIT"},
      {GL_LIGHTING_BIT, "GL_LIGHTING_BIT"},       {GL_FOG_BIT, "GL_FOG_BIT"},
      {GL_DEPTH_BUFFER_BIT, "GL_DEPTH_BUFFER_BIT"}, {GL_ACCUM_BUFFER_BIT, "GL_ACCUM_BUFFER_BIT"},
      {GL_STENCIL_BUFFER_BIT, "GL_STENCIL_BUFFER_BIT"}, {GL_VIEWPORT_BIT, "GL_VIEWPORT_BIT"},
      {GL_TRANSFORM_BIT, "GL_TRANSFORM_BIT"},     {GL_ENABLE_BIT, "GL_ENABLE_BIT"},
      {GL_COLOR_BUFFER_BIT, "GL_COLOR_BUFFER_BIT"}, {GL_HINT_BIT, "GL_HINT_BIT"},
      {GL_EVAL_BIT, "GL_EVAL_BIT"},               {GL_LIST_BIT, "GL_LIST_BIT"},
      {GL_TEXTURE_BIT, "GL_TEXTURE_BIT"},         {GL_SCISSOR_BIT, "GL_SCISSOR_BIT"},
      {GL_MULTISAMPLE_BIT, "GL_MULTISAMPLE_BIT"}, {GL_ALL_ATTRIB_BITS, "GL_ALL_ATTRIB_BITS"}};
  // One level at a time: Mesa 22.3 loses what changed under a nested push when the
  // inner level pops (attrib_nested_pop); the state is reset by hand between groups.
  for (const auto& [bit, name] : groups) {
    default_state(env);
    glPushAttrib(bit);
    err(log, std::string("glPushAttrib(") + name + ")");
    change_state();
    err(log, std::string("changes under ") + name);
    glPopAttrib();
    err(log, std::string("glPopAttrib of ") + name);
    all_state(log, std::string("after popping ") + name);
  }
  const std::pair<GLbitfield, const char*> client[] = {{GL_CLIENT_PIXEL_STORE_BIT, "GL_CLIENT_PIXEL_STORE_BIT"},
                                                       {GL_CLIENT_VERTEX_ARRAY_BIT, "GL_CLIENT_VERTEX_ARRAY_BIT"},
                                                       {GL_CLIENT_ALL_ATTRIB_BITS, "GL_CLIENT_ALL_ATTRIB_BITS"}};
  for (const auto& [bit, name] : client) {
    default_state(env);
    glPushClientAttrib(bit);
    err(log, std::string("glPushClientAttrib(") + name + ")");
    change_state();
    glPopClientAttrib();
    err(log, std::string("glPopClientAttrib of ") + name);
    all_state(log, std::string("after popping ") + name);
  }
  default_state(env);
  all_state(log, "at the end");
}

// A change made under two pushed levels is undone by the outer pop (§ 6.1.14). Mesa 22.3
// restores only the groups changed since the latest push, and forgets at the inner pop
// what changed before it.
void attrib_nested_pop(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glPushAttrib(GL_CURRENT_BIT);
  glPointSize(3.0f);
  glEnable(GL_CULL_FACE);
  glPopAttrib();
  glPopAttrib();
  err(log, "pushes and pops");
  GLfloat size = 0.0f;
  glGetFloatv(GL_POINT_SIZE, &size);
  log.floats("GL_POINT_SIZE after both pops", &size, 1).spec({1.0});
  log.flag("GL_CULL_FACE after both pops", glIsEnabled(GL_CULL_FACE) != GL_FALSE).spec({0.0});
  glPointSize(1.0f);
  glDisable(GL_CULL_FACE);
  err(log, "at the end");
}

// The core state after a list that changes it, compiled and then called, against the
// same calls made directly (in Mesa and miniGL alike).
namespace {

// The current vertex attributes (§ 2.7): colour, secondary colour (red, green, blue:
// alpha is 0 by § 2.7, Mesa keeps 1; see log_secondary), normal, texture coordinates of
// unit 0, fog coordinate, edge flag.
std::vector<float> current_values() {
  std::vector<float> v(17, kFloatSentinel);
  glGetFloatv(GL_CURRENT_COLOR, v.data());
  GLfloat secondary[4];
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, secondary);
  std::copy(secondary, secondary + 3, v.begin() + 4);
  glGetFloatv(GL_CURRENT_NORMAL, v.data() + 7);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, v.data() + 10);
  glGetFloatv(GL_CURRENT_FOG_COORD, v.data() + 14);
  GLboolean edge = GL_TRUE;
  glGetBooleanv(GL_EDGE_FLAG, &edge);
  v[15] = edge ? 1.0f : 0.0f;
  v[16] = 0.0f;
  return v;
}

void reset_current_values() {
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glSecondaryColor3f(0.0f, 0.0f, 0.0f);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glTexCoord4f(0.0f, 0.0f, 0.0f, 1.0f);
  glFogCoordf(0.0f);
  glEdgeFlag(GL_TRUE);
}

// glColor, glSecondaryColor and glNormal of bytes and shorts: Mesa's vbo converts them in
// float times the reciprocal of 2^n - 1, one ulp from table 2.9's quotient for some
// values (glColor3b of 60: 0.474509835, miniGL 0.474509805); miniGL's commands give the
// bits its arrays give (render: "every array type ... renders what the commands render").
bool converts_by_reciprocal(const std::string& name) {
  const bool normalized = name.starts_with("glColor") || name.starts_with("glSecondaryColor") ||
                          name.starts_with("glNormal");
  const std::size_t digit = name.find_first_of("1234");
  if (digit == std::string::npos) return false;
  const std::string type = name.substr(digit + 1);
  return normalized && (type == "b" || type == "bv" || type == "s" || type == "sv" || type == "us" || type == "usv");
}

}  // namespace

// Every command that sets a current vertex attribute (the table is generated from the
// registry), compiled outside and inside glBegin/glEnd (before the primitive's vertex:
// Mesa's replay of a primitive without vertices loses the values): under GL_COMPILE the
// current values stay until glCallList (§ 5.4), then become what the command gives when
// called directly; under GL_COMPILE_AND_EXECUTE they change at once.
void lists_current_values(Env& env) {
  Log& log = env.log;
  for (const CommandCase& c : current_value_commands()) {
    const std::string name = c.name;
    reset_current_values();
    const std::vector<float> before = current_values();
    c.call();
    const std::vector<float> direct = current_values();
    Entry& e = log.floats(name + " called directly", direct.data(), int(direct.size()));
    if (converts_by_reciprocal(name)) e.informative();
    log.flag(name + " changes the current values", direct != before);
    err(log, name + " called directly");
    for (const GLenum mode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE}) {
      for (const bool inside : {false, true}) {
        const std::string label = name + (mode == GL_COMPILE ? " GL_COMPILE" : " GL_COMPILE_AND_EXECUTE") +
                                  (inside ? " inside glBegin/glEnd" : "");
        reset_current_values();
        glNewList(1, mode);
        if (inside) glBegin(GL_POINTS);
        c.call();
        if (inside) {
          glVertex2f(0.0f, 0.0f);
          glEnd();
        }
        glEndList();
        err(log, label + " compiled");
        const std::vector<float> compiled = current_values();
        log.flag(label + ": after compiling, the values before", compiled == before);
        log.flag(label + ": after compiling, the command's values", compiled == direct);
        reset_current_values();
        glCallList(1);
        err(log, label + " called");
        log.flag(label + ": after glCallList, the command's values", current_values() == direct);
      }
    }
  }
}

void lists_state_changes(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glNewList(1, GL_COMPILE);
  change_state();
  glEndList();
  err(log, "compiling");
  all_state(log, "after compiling (unchanged)");
  glCallList(1);
  err(log, "glCallList");
  all_state(log, "after glCallList");
  glDeleteLists(1, 1);
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
