// Differential sequences, parts 2 and 3: state queries (defaults of the GL 1.5 state
// tables, the glGet conversions of § 6.1.2) and the matrix commands of § 2.11.2 compared
// numerically. Compiled twice, against miniGL's headers and Mesa's; see diff_util.hpp.
// Mesa's gl.h declares GL 1.4 and 1.5 commands only with GL_GLEXT_PROTOTYPES.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

#define MGL_CAP(name) {#name, name}

void log_capabilities(Log& log, const std::string& label) {
  static const std::pair<const char*, GLenum> caps[] = {
      MGL_CAP(GL_ALPHA_TEST), MGL_CAP(GL_AUTO_NORMAL), MGL_CAP(GL_BLEND), MGL_CAP(GL_CLIP_PLANE0),
      MGL_CAP(GL_CLIP_PLANE1), MGL_CAP(GL_CLIP_PLANE2), MGL_CAP(GL_CLIP_PLANE3), MGL_CAP(GL_CLIP_PLANE4),
      MGL_CAP(GL_CLIP_PLANE5), MGL_CAP(GL_COLOR_LOGIC_OP), MGL_CAP(GL_COLOR_MATERIAL), MGL_CAP(GL_COLOR_SUM),
      MGL_CAP(GL_CULL_FACE), MGL_CAP(GL_DEPTH_TEST), MGL_CAP(GL_DITHER), MGL_CAP(GL_FOG),
      MGL_CAP(GL_INDEX_LOGIC_OP), MGL_CAP(GL_LIGHT0), MGL_CAP(GL_LIGHT1), MGL_CAP(GL_LIGHT2), MGL_CAP(GL_LIGHT3),
      MGL_CAP(GL_LIGHT4), MGL_CAP(GL_LIGHT5), MGL_CAP(GL_LIGHT6), MGL_CAP(GL_LIGHT7), MGL_CAP(GL_LIGHTING),
      MGL_CAP(GL_LINE_SMOOTH), MGL_CAP(GL_LINE_STIPPLE), MGL_CAP(GL_MAP1_COLOR_4), MGL_CAP(GL_MAP1_INDEX),
      MGL_CAP(GL_MAP1_NORMAL), MGL_CAP(GL_MAP1_TEXTURE_COORD_1), MGL_CAP(GL_MAP1_TEXTURE_COORD_2),
      MGL_CAP(GL_MAP1_TEXTURE_COORD_3), MGL_CAP(GL_MAP1_TEXTURE_COORD_4), MGL_CAP(GL_MAP1_VERTEX_3),
      MGL_CAP(GL_MAP1_VERTEX_4), MGL_CAP(GL_MAP2_COLOR_4), MGL_CAP(GL_MAP2_INDEX), MGL_CAP(GL_MAP2_NORMAL),
      MGL_CAP(GL_MAP2_TEXTURE_COORD_1), MGL_CAP(GL_MAP2_TEXTURE_COORD_2), MGL_CAP(GL_MAP2_TEXTURE_COORD_3),
      MGL_CAP(GL_MAP2_TEXTURE_COORD_4), MGL_CAP(GL_MAP2_VERTEX_3), MGL_CAP(GL_MAP2_VERTEX_4),
      MGL_CAP(GL_MULTISAMPLE), MGL_CAP(GL_NORMALIZE), MGL_CAP(GL_POINT_SMOOTH), MGL_CAP(GL_POLYGON_OFFSET_FILL),
      MGL_CAP(GL_POLYGON_OFFSET_LINE), MGL_CAP(GL_POLYGON_OFFSET_POINT), MGL_CAP(GL_POLYGON_SMOOTH),
      MGL_CAP(GL_POLYGON_STIPPLE), MGL_CAP(GL_RESCALE_NORMAL), MGL_CAP(GL_SAMPLE_ALPHA_TO_COVERAGE),
      MGL_CAP(GL_SAMPLE_ALPHA_TO_ONE), MGL_CAP(GL_SAMPLE_COVERAGE), MGL_CAP(GL_SCISSOR_TEST),
      MGL_CAP(GL_STENCIL_TEST), MGL_CAP(GL_TEXTURE_1D), MGL_CAP(GL_TEXTURE_2D), MGL_CAP(GL_TEXTURE_3D),
      MGL_CAP(GL_TEXTURE_CUBE_MAP), MGL_CAP(GL_TEXTURE_GEN_Q), MGL_CAP(GL_TEXTURE_GEN_R), MGL_CAP(GL_TEXTURE_GEN_S),
      MGL_CAP(GL_TEXTURE_GEN_T)};
  for (const auto& [name, cap] : caps) {
    log.flag(label + " glIsEnabled(" + name + ")", glIsEnabled(cap) != GL_FALSE);
    GLboolean b = 0xA5;
    glGetBooleanv(cap, &b);
    log.integer(label + " glGetBooleanv(" + name + ")", b);
  }
  err(log, label + " capability queries");
}


const std::vector<StateVar>& core_state_vars() {
  using R = Rule;
  static const std::vector<StateVar> vars = {
      // Transformation (table 6.6).
      // Matrices are not among the values § 6.1.2 maps linearly onto the integers; Mesa
      // maps them (identity reads as 2^31 - 1), the specification rounds them.
      MGL_STATE_VAR(GL_MATRIX_MODE, 1), MGL_STATE_VAR(GL_MODELVIEW_MATRIX, 16, R::exact, R::spec),
      MGL_STATE_VAR(GL_PROJECTION_MATRIX, 16, R::exact, R::spec), MGL_STATE_VAR(GL_TEXTURE_MATRIX, 16, R::exact, R::spec),
      MGL_STATE_VAR(GL_TRANSPOSE_MODELVIEW_MATRIX, 16, R::exact, R::spec),
      MGL_STATE_VAR(GL_TRANSPOSE_PROJECTION_MATRIX, 16, R::exact, R::spec),
      MGL_STATE_VAR(GL_TRANSPOSE_TEXTURE_MATRIX, 16, R::exact, R::spec),
      MGL_STATE_VAR(GL_MODELVIEW_STACK_DEPTH, 1), MGL_STATE_VAR(GL_PROJECTION_STACK_DEPTH, 1), MGL_STATE_VAR(GL_TEXTURE_STACK_DEPTH, 1),
      MGL_STATE_VAR(GL_VIEWPORT, 4), MGL_STATE_VAR(GL_DEPTH_RANGE, 2), MGL_STATE_VAR(GL_NORMALIZE, 1), MGL_STATE_VAR(GL_RESCALE_NORMAL, 1),
      // Current values (table 6.5).
      MGL_STATE_VAR(GL_CURRENT_COLOR, 4), MGL_STATE_VAR(GL_CURRENT_NORMAL, 3), MGL_STATE_VAR(GL_EDGE_FLAG, 1),
      MGL_STATE_VAR(GL_CURRENT_TEXTURE_COORDS, 4), MGL_STATE_VAR(GL_CURRENT_FOG_COORD, 1),
      // Display lists and attribute stacks (tables 6.30-6.31).
      MGL_STATE_VAR(GL_LIST_BASE, 1), MGL_STATE_VAR(GL_LIST_INDEX, 1), MGL_STATE_VAR(GL_LIST_MODE, 1),
      MGL_STATE_VAR(GL_ATTRIB_STACK_DEPTH, 1), MGL_STATE_VAR(GL_CLIENT_ATTRIB_STACK_DEPTH, 1),
      MGL_STATE_VAR(GL_MAX_LIST_NESTING, 1), MGL_STATE_VAR(GL_MAX_ATTRIB_STACK_DEPTH, 1),
      MGL_STATE_VAR(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 1),
      // Rasterization (tables 6.11-6.12).
      MGL_STATE_VAR(GL_POINT_SIZE, 1), MGL_STATE_VAR(GL_POINT_SMOOTH, 1), MGL_STATE_VAR(GL_POINT_SIZE_MIN, 1),
      MGL_STATE_VAR(GL_POINT_SIZE_MAX, 1), MGL_STATE_VAR(GL_POINT_FADE_THRESHOLD_SIZE, 1),
      MGL_STATE_VAR(GL_POINT_DISTANCE_ATTENUATION, 3), MGL_STATE_VAR(GL_LINE_WIDTH, 1), MGL_STATE_VAR(GL_LINE_SMOOTH, 1),
      MGL_STATE_VAR(GL_LINE_STIPPLE_PATTERN, 1), MGL_STATE_VAR(GL_LINE_STIPPLE_REPEAT, 1), MGL_STATE_VAR(GL_LINE_STIPPLE, 1),
      MGL_STATE_VAR(GL_CULL_FACE, 1), MGL_STATE_VAR(GL_CULL_FACE_MODE, 1), MGL_STATE_VAR(GL_FRONT_FACE, 1),
      MGL_STATE_VAR(GL_POLYGON_SMOOTH, 1), MGL_STATE_VAR(GL_POLYGON_MODE, 2), MGL_STATE_VAR(GL_POLYGON_OFFSET_FACTOR, 1),
      MGL_STATE_VAR(GL_POLYGON_OFFSET_UNITS, 1), MGL_STATE_VAR(GL_POLYGON_OFFSET_POINT, 1), MGL_STATE_VAR(GL_POLYGON_OFFSET_LINE, 1),
      MGL_STATE_VAR(GL_POLYGON_OFFSET_FILL, 1), MGL_STATE_VAR(GL_POLYGON_STIPPLE, 1), MGL_STATE_VAR(GL_SHADE_MODEL, 1),
      // Pixel operations and framebuffer control (tables 6.17-6.18).
      MGL_STATE_VAR(GL_SCISSOR_TEST, 1), MGL_STATE_VAR(GL_SCISSOR_BOX, 4), MGL_STATE_VAR(GL_DEPTH_TEST, 1), MGL_STATE_VAR(GL_DEPTH_FUNC, 1),
      MGL_STATE_VAR(GL_DEPTH_WRITEMASK, 1), MGL_STATE_VAR(GL_DEPTH_CLEAR_VALUE, 1), MGL_STATE_VAR(GL_COLOR_CLEAR_VALUE, 4),
      MGL_STATE_VAR(GL_DITHER, 1), MGL_STATE_VAR(GL_MULTISAMPLE, 1),
      // Pixel store (table 6.20).
      MGL_STATE_VAR(GL_PACK_SWAP_BYTES, 1), MGL_STATE_VAR(GL_PACK_LSB_FIRST, 1), MGL_STATE_VAR(GL_PACK_ROW_LENGTH, 1),
      MGL_STATE_VAR(GL_PACK_SKIP_ROWS, 1), MGL_STATE_VAR(GL_PACK_SKIP_PIXELS, 1), MGL_STATE_VAR(GL_PACK_ALIGNMENT, 1),
      MGL_STATE_VAR(GL_PACK_IMAGE_HEIGHT, 1), MGL_STATE_VAR(GL_PACK_SKIP_IMAGES, 1), MGL_STATE_VAR(GL_UNPACK_SWAP_BYTES, 1),
      MGL_STATE_VAR(GL_UNPACK_LSB_FIRST, 1), MGL_STATE_VAR(GL_UNPACK_ROW_LENGTH, 1), MGL_STATE_VAR(GL_UNPACK_SKIP_ROWS, 1),
      MGL_STATE_VAR(GL_UNPACK_SKIP_PIXELS, 1), MGL_STATE_VAR(GL_UNPACK_ALIGNMENT, 1), MGL_STATE_VAR(GL_UNPACK_IMAGE_HEIGHT, 1),
      MGL_STATE_VAR(GL_UNPACK_SKIP_IMAGES, 1),
      // Hints (table 6.28).
      MGL_STATE_VAR(GL_PERSPECTIVE_CORRECTION_HINT, 1), MGL_STATE_VAR(GL_POINT_SMOOTH_HINT, 1), MGL_STATE_VAR(GL_LINE_SMOOTH_HINT, 1),
      MGL_STATE_VAR(GL_POLYGON_SMOOTH_HINT, 1), MGL_STATE_VAR(GL_FOG_HINT, 1), MGL_STATE_VAR(GL_GENERATE_MIPMAP_HINT, 1),
      MGL_STATE_VAR(GL_TEXTURE_COMPRESSION_HINT, 1),
      // Implementation limits (tables 6.31-6.32). GL 1.5 minimums where miniGL chose them
      // on purpose, larger in Mesa: stacks and clip planes.
      MGL_STATE_VAR(GL_MAX_MODELVIEW_STACK_DEPTH, 1), MGL_STATE_VAR(GL_MAX_PROJECTION_STACK_DEPTH, 1, R::informative, R::informative),
      MGL_STATE_VAR(GL_MAX_TEXTURE_STACK_DEPTH, 1, R::informative, R::informative),
      MGL_STATE_VAR(GL_MAX_CLIP_PLANES, 1, R::informative, R::informative), MGL_STATE_VAR(GL_MAX_VIEWPORT_DIMS, 2),
      MGL_STATE_VAR(GL_SUBPIXEL_BITS, 1), MGL_STATE_VAR(GL_POINT_SIZE_RANGE, 2), MGL_STATE_VAR(GL_POINT_SIZE_GRANULARITY, 1),
      MGL_STATE_VAR(GL_ALIASED_POINT_SIZE_RANGE, 2), MGL_STATE_VAR(GL_LINE_WIDTH_RANGE, 2), MGL_STATE_VAR(GL_LINE_WIDTH_GRANULARITY, 1),
      MGL_STATE_VAR(GL_ALIASED_LINE_WIDTH_RANGE, 2), MGL_STATE_VAR(GL_AUX_BUFFERS, 1),
      // The per-fragment tests, the logic op and the colour-index state (tables 6.17-6.18).
      MGL_STATE_VAR(GL_ALPHA_TEST_FUNC, 1), MGL_STATE_VAR(GL_ALPHA_TEST_REF, 1), MGL_STATE_VAR(GL_STENCIL_FUNC, 1),
      MGL_STATE_VAR(GL_STENCIL_VALUE_MASK, 1), MGL_STATE_VAR(GL_STENCIL_REF, 1), MGL_STATE_VAR(GL_STENCIL_FAIL, 1),
      MGL_STATE_VAR(GL_STENCIL_PASS_DEPTH_FAIL, 1), MGL_STATE_VAR(GL_STENCIL_PASS_DEPTH_PASS, 1),
      MGL_STATE_VAR(GL_STENCIL_WRITEMASK, 1), MGL_STATE_VAR(GL_STENCIL_CLEAR_VALUE, 1), MGL_STATE_VAR(GL_LOGIC_OP_MODE, 1),
      MGL_STATE_VAR(GL_INDEX_WRITEMASK, 1), MGL_STATE_VAR(GL_INDEX_CLEAR_VALUE, 1), MGL_STATE_VAR(GL_CURRENT_INDEX, 1),
      // Framebuffer-dependent values (table 6.33) for the RGBA8, depth 24, stencil 8 context.
      MGL_STATE_VAR(GL_RGBA_MODE, 1), MGL_STATE_VAR(GL_INDEX_MODE, 1), MGL_STATE_VAR(GL_DOUBLEBUFFER, 1), MGL_STATE_VAR(GL_STEREO, 1),
      MGL_STATE_VAR(GL_RED_BITS, 1), MGL_STATE_VAR(GL_GREEN_BITS, 1), MGL_STATE_VAR(GL_BLUE_BITS, 1), MGL_STATE_VAR(GL_ALPHA_BITS, 1),
      MGL_STATE_VAR(GL_INDEX_BITS, 1), MGL_STATE_VAR(GL_DEPTH_BITS, 1), MGL_STATE_VAR(GL_STENCIL_BITS, 1),
      MGL_STATE_VAR(GL_ACCUM_RED_BITS, 1), MGL_STATE_VAR(GL_ACCUM_GREEN_BITS, 1), MGL_STATE_VAR(GL_ACCUM_BLUE_BITS, 1),
      MGL_STATE_VAR(GL_ACCUM_ALPHA_BITS, 1),
  };
  return vars;
}

// GL 1.5 state outside miniGL's query table so far. Limits are implementation-defined:
// only whether the query is accepted is compared for them.
const std::vector<StateVar>& other_gl15_state_vars() {
  using R = Rule;
  static const std::vector<StateVar> vars = {
      MGL_STATE_VAR(GL_CURRENT_SECONDARY_COLOR, 4),
      MGL_STATE_VAR(GL_CURRENT_RASTER_POSITION, 4), MGL_STATE_VAR(GL_CURRENT_RASTER_COLOR, 4),
      MGL_STATE_VAR(GL_CURRENT_RASTER_INDEX, 1),
      MGL_STATE_VAR(GL_CURRENT_RASTER_TEXTURE_COORDS, 4), MGL_STATE_VAR(GL_CURRENT_RASTER_POSITION_VALID, 1),
      // The vertex-array state (table 6.8) is compared by diff_arrays.cpp.
      MGL_STATE_VAR(GL_CURRENT_RASTER_DISTANCE, 1),
      MGL_STATE_VAR(GL_FOG_COLOR, 4), MGL_STATE_VAR(GL_FOG_INDEX, 1), MGL_STATE_VAR(GL_FOG_DENSITY, 1), MGL_STATE_VAR(GL_FOG_START, 1),
      MGL_STATE_VAR(GL_FOG_END, 1), MGL_STATE_VAR(GL_FOG_MODE, 1), MGL_STATE_VAR(GL_FOG_COORD_SRC, 1),
      MGL_STATE_VAR(GL_LIGHT_MODEL_AMBIENT, 4), MGL_STATE_VAR(GL_LIGHT_MODEL_LOCAL_VIEWER, 1), MGL_STATE_VAR(GL_LIGHT_MODEL_TWO_SIDE, 1),
      MGL_STATE_VAR(GL_LIGHT_MODEL_COLOR_CONTROL, 1), MGL_STATE_VAR(GL_COLOR_MATERIAL_FACE, 1),
      MGL_STATE_VAR(GL_COLOR_MATERIAL_PARAMETER, 1), MGL_STATE_VAR(GL_ACTIVE_TEXTURE, 1), MGL_STATE_VAR(GL_TEXTURE_BINDING_1D, 1),
      MGL_STATE_VAR(GL_TEXTURE_BINDING_2D, 1), MGL_STATE_VAR(GL_TEXTURE_BINDING_3D, 1), MGL_STATE_VAR(GL_TEXTURE_BINDING_CUBE_MAP, 1),
      // The blend state and GL_COLOR_WRITEMASK are compared by diff_blend.cpp.
      MGL_STATE_VAR(GL_DRAW_BUFFER, 1), MGL_STATE_VAR(GL_READ_BUFFER, 1),
      MGL_STATE_VAR(GL_MAP_COLOR, 1), MGL_STATE_VAR(GL_MAP_STENCIL, 1),
      MGL_STATE_VAR(GL_INDEX_SHIFT, 1), MGL_STATE_VAR(GL_INDEX_OFFSET, 1), MGL_STATE_VAR(GL_RED_SCALE, 1), MGL_STATE_VAR(GL_RED_BIAS, 1),
      MGL_STATE_VAR(GL_ZOOM_X, 1), MGL_STATE_VAR(GL_ZOOM_Y, 1), MGL_STATE_VAR(GL_PIXEL_MAP_I_TO_I_SIZE, 1),
      MGL_STATE_VAR(GL_RENDER_MODE, 1),
      MGL_STATE_VAR(GL_NAME_STACK_DEPTH, 1),
      MGL_STATE_VAR(GL_SELECTION_BUFFER_SIZE, 1), MGL_STATE_VAR(GL_FEEDBACK_BUFFER_SIZE, 1), MGL_STATE_VAR(GL_MAP1_GRID_DOMAIN, 2),
      MGL_STATE_VAR(GL_MAP1_GRID_SEGMENTS, 1), MGL_STATE_VAR(GL_SAMPLE_COVERAGE_VALUE, 1), MGL_STATE_VAR(GL_SAMPLE_COVERAGE_INVERT, 1),
      MGL_STATE_VAR(GL_SAMPLE_BUFFERS, 1), MGL_STATE_VAR(GL_SAMPLES, 1),
      MGL_STATE_VAR(GL_MAX_LIGHTS, 1, R::informative), MGL_STATE_VAR(GL_MAX_TEXTURE_SIZE, 1, R::informative),
      MGL_STATE_VAR(GL_MAX_3D_TEXTURE_SIZE, 1, R::informative), MGL_STATE_VAR(GL_MAX_CUBE_MAP_TEXTURE_SIZE, 1, R::informative),
      MGL_STATE_VAR(GL_MAX_PIXEL_MAP_TABLE, 1, R::informative), MGL_STATE_VAR(GL_MAX_NAME_STACK_DEPTH, 1, R::informative),
      MGL_STATE_VAR(GL_MAX_EVAL_ORDER, 1, R::informative),
      MGL_STATE_VAR(GL_MAX_ELEMENTS_VERTICES, 1, R::informative), MGL_STATE_VAR(GL_MAX_ELEMENTS_INDICES, 1, R::informative),
      MGL_STATE_VAR(GL_MAX_TEXTURE_UNITS, 1, R::informative), MGL_STATE_VAR(GL_MAX_TEXTURE_LOD_BIAS, 1, R::informative),
      MGL_STATE_VAR(GL_NUM_COMPRESSED_TEXTURE_FORMATS, 1, R::informative),
  };
  return vars;
}

// --- 2. State queries -----------------------------------------------------------------

void defaults_core(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  for (const StateVar& v : core_state_vars()) query_all(log, v);
  log_capabilities(log, "default");
  for (int i = 0; i < 6; ++i) log_clip_plane(log, "default clip plane " + std::to_string(i), GL_CLIP_PLANE0 + i);
  err(log, "after the default queries");
}

void defaults_other_gl15_state(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  // GL 1.5 state miniGL does not report yet. Each is a known gap until the feature lands
  // (the note then says the gap agrees and the marking can go).
  for (const StateVar& v : other_gl15_state_vars()) {
    GLfloat f[32];
    std::fill(std::begin(f), std::end(f), -12345.5f);
    glGetFloatv(v.pname, f);
    const GLenum e = glGetError();
    log.error(std::string(v.name) + " glGetFloatv error", e).gap();
    if (v.rule != Rule::informative) log.floats(std::string(v.name) + " glGetFloatv", f, v.count).gap();
  }
}

// glGet{Boolean,Integer,Float,Double}v of values set to what the conversions of
// § 6.1.2 treat differently: normalized colours, rounding of floats, enums, booleans.
void queries_conversions(Env& env) {
  using R = Rule;
  Log& log = env.log;
  err(log, "initial");
  glClearColor(0.1f, 0.5f, 0.75f, 1.0f);
  query_all(log, {"GL_COLOR_CLEAR_VALUE 0.1 0.5 0.75 1", GL_COLOR_CLEAR_VALUE, 4});
  glClearColor(2.0f, -1.0f, 0.0f, 0.3f);
  query_all(log, {"GL_COLOR_CLEAR_VALUE clamped", GL_COLOR_CLEAR_VALUE, 4});
  glColor4f(0.25f, 0.6f, 1.0f, 0.0f);
  query_all(log, {"GL_CURRENT_COLOR 0.25 0.6 1 0", GL_CURRENT_COLOR, 4});
  // Integers of values outside [-1, 1] overflow the linear mapping; implementations clamp or wrap.
  glColor4f(2.0f, -0.5f, 0.5f, 1.5f);
  query_all(log, {"GL_CURRENT_COLOR outside [0, 1]", GL_CURRENT_COLOR, 4, R::exact, R::informative});
  glColor4ub(0, 128, 255, 64);
  query_all(log, {"GL_CURRENT_COLOR from glColor4ub", GL_CURRENT_COLOR, 4});
  glColor3us(0, 32768, 65535);
  query_all(log, {"GL_CURRENT_COLOR from glColor3us", GL_CURRENT_COLOR, 4});
  glColor3d(0.1, 0.2, 0.3);
  query_all(log, {"GL_CURRENT_COLOR from glColor3d", GL_CURRENT_COLOR, 4});
  glNormal3f(0.6f, 0.8f, 0.0f);
  query_all(log, {"GL_CURRENT_NORMAL 0.6 0.8 0", GL_CURRENT_NORMAL, 3});
  glNormal3f(3.0f, -2.0f, 0.5f);
  query_all(log, {"GL_CURRENT_NORMAL 3 -2 0.5 (unnormalized)", GL_CURRENT_NORMAL, 3, R::exact, R::informative});
  glDepthRange(0.25, 0.75);
  query_all(log, {"GL_DEPTH_RANGE 0.25 0.75", GL_DEPTH_RANGE, 2});
  // Mesa keeps the depth range in float, miniGL in double: the same once rounded to
  // float; the integers differ in the low bits (mapped from 0.3f by Mesa, from 0.3 by miniGL).
  glDepthRange(0.3, -2.0);
  query_all(log, {"GL_DEPTH_RANGE 0.3 -2 (clamped)", GL_DEPTH_RANGE, 2, R::as_float, R::informative});
  glClearDepth(0.6);
  query_all(log, {"GL_DEPTH_CLEAR_VALUE 0.6", GL_DEPTH_CLEAR_VALUE, 1, R::as_float});
  glClearDepth(7.0);
  query_all(log, {"GL_DEPTH_CLEAR_VALUE 7 (clamped)", GL_DEPTH_CLEAR_VALUE, 1});
  for (float w : {2.4f, 2.6f, 1.49f, 7.0f}) {
    glLineWidth(w);
    query_all(log, {("GL_LINE_WIDTH " + num(w)).c_str(), GL_LINE_WIDTH, 1});
    glPointSize(w);
    query_all(log, {("GL_POINT_SIZE " + num(w)).c_str(), GL_POINT_SIZE, 1});
  }
  for (float u : {-2.4f, -2.6f, 0.0f, 0.3f}) {
    glPolygonOffset(u, -u);
    query_all(log, {("GL_POLYGON_OFFSET_FACTOR " + num(u)).c_str(), GL_POLYGON_OFFSET_FACTOR, 1});
    query_all(log, {("GL_POLYGON_OFFSET_UNITS " + num(-u)).c_str(), GL_POLYGON_OFFSET_UNITS, 1});
  }
  // Beyond the integer range the conversion is undefined (Mesa wraps, miniGL clamps).
  glPolygonOffset(1e10f, -1e10f);
  query_all(log, {"GL_POLYGON_OFFSET_FACTOR 1e10", GL_POLYGON_OFFSET_FACTOR, 1, R::exact, R::informative});
  query_all(log, {"GL_POLYGON_OFFSET_UNITS -1e10", GL_POLYGON_OFFSET_UNITS, 1, R::exact, R::informative});
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(2.4f, -1.6f, 0.4f);
  glScalef(0.7f, 3.49f, -7.51f);
  query_all(log, {"GL_MODELVIEW_MATRIX translate+scale", GL_MODELVIEW_MATRIX, 16, R::exact, R::spec});
  query_all(log, {"GL_TRANSPOSE_MODELVIEW_MATRIX translate+scale", GL_TRANSPOSE_MODELVIEW_MATRIX, 16, R::exact,
                  R::spec});
  glLoadIdentity();
  glViewport(-3, 7, 11, 13);
  query_all(log, {"GL_VIEWPORT", GL_VIEWPORT, 4});
  glScissor(-1, 2, 0, 5);
  query_all(log, {"GL_SCISSOR_BOX", GL_SCISSOR_BOX, 4});
  glDepthMask(GL_FALSE);
  query_all(log, {"GL_DEPTH_WRITEMASK false", GL_DEPTH_WRITEMASK, 1});
  glDepthMask(GL_TRUE);
  query_all(log, {"GL_DEPTH_WRITEMASK true", GL_DEPTH_WRITEMASK, 1});
  glEdgeFlag(GL_FALSE);
  query_all(log, {"GL_EDGE_FLAG false", GL_EDGE_FLAG, 1});
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT_AND_BACK);
  query_all(log, {"GL_CULL_FACE", GL_CULL_FACE, 1});
  query_all(log, {"GL_CULL_FACE_MODE", GL_CULL_FACE_MODE, 1});
  glLineStipple(3, 0x8001);
  query_all(log, {"GL_LINE_STIPPLE_PATTERN 0x8001", GL_LINE_STIPPLE_PATTERN, 1});
  query_all(log, {"GL_LINE_STIPPLE_REPEAT 3", GL_LINE_STIPPLE_REPEAT, 1});
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  query_all(log, {"GL_UNPACK_SWAP_BYTES", GL_UNPACK_SWAP_BYTES, 1});
  err(log, "after the conversions");
}

// Where Mesa departs from § 6.1.2 and miniGL follows it.
void queries_spec_conversions(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  // -1.0 maps to the most negative integer, -2^31; Mesa returns -(2^31 - 1).
  GLint ci[4] = {};
  glColor4f(-1.0f, 1.0f, 0.0f, 1.0f);
  glGetIntegerv(GL_CURRENT_COLOR, ci);
  log.integers("GL_CURRENT_COLOR -1 as an integer", ci, 1).spec({-2147483648.0});
  log.integers("GL_CURRENT_COLOR 1 0 1 as integers", ci + 1, 3);
  glColor4b(-128, 0, 127, 64);  // -128 is -1.0 by table 2.9
  glGetIntegerv(GL_CURRENT_COLOR, ci);
  log.integers("glColor4b -128 as an integer", ci, 1).spec({-2147483648.0});
  log.integers("glColor4b 0 127 64 as integers", ci + 1, 3);
  glColor3i(-2147483647 - 1, 0, 2147483647);
  glGetIntegerv(GL_CURRENT_COLOR, ci);
  log.integers("glColor3i INT_MIN as an integer", ci, 1).spec({-2147483648.0});
  log.integers("glColor3i 0 INT_MAX as integers", ci + 1, 3);
  // The linear mapping ((2^32 - 1) c - 1) / 2 of -0.8f is -1717986944.4; Mesa's
  // (2^31 - 1) c gives -1717986943.
  glNormal3f(0.6f, -0.8f, 0.0f);
  glGetIntegerv(GL_CURRENT_NORMAL, ci);
  log.integers("GL_CURRENT_NORMAL 0.6 as an integer", ci, 1);
  log.integers("GL_CURRENT_NORMAL -0.8 as an integer", ci + 1, 1).spec({-1717986944.0});
  // GL_TRUE and GL_FALSE are what a boolean state variable holds, whatever non-zero
  // value glDepthMask was given; Mesa stores the byte as given.
  glDepthMask(77);
  GLboolean b = 0;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &b);
  log.integer("glDepthMask(77) by glGetBooleanv", b).spec({1.0});
  GLint i = 0;
  glGetIntegerv(GL_DEPTH_WRITEMASK, &i);
  log.integer("glDepthMask(77) by glGetIntegerv", i).spec({1.0});
  GLdouble d = 0;
  glGetDoublev(GL_DEPTH_WRITEMASK, &d);
  log.doubles("glDepthMask(77) by glGetDoublev", &d, 1).spec({1.0});
  err(log, "after the queries");
}

// Floats to integers round to nearest; at ties miniGL should agree with Mesa, which
// rounds half away from zero.
void queries_rounding_ties(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  for (float w : {0.5f, 2.5f, 3.5f}) {
    glLineWidth(w);
    query_int(log, "GL_LINE_WIDTH " + num(w) + " as an integer", GL_LINE_WIDTH, 1);
    glPointSize(w);
    query_int(log, "GL_POINT_SIZE " + num(w) + " as an integer", GL_POINT_SIZE, 1);
  }
  for (float u : {-2.5f, -0.5f, 1.5f}) {
    glPolygonOffset(u, -u);
    query_int(log, "GL_POLYGON_OFFSET_FACTOR " + num(u) + " as an integer", GL_POLYGON_OFFSET_FACTOR, 1);
    query_int(log, "GL_POLYGON_OFFSET_UNITS " + num(-u) + " as an integer", GL_POLYGON_OFFSET_UNITS, 1);
  }
  err(log, "after the queries");
}

// The viewport and scissor box take the drawable's size at the first MakeCurrent only.
void queries_first_make_current(Env& env) {
  Log& log = env.log;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  log.flag("context created", ctx != nullptr);
  if (!ctx) return;
  std::vector<std::uint8_t> a(40 * 30 * 4), b(64 * 50 * 4);
  log.flag("first MakeCurrent 40x30", OSMesaMakeCurrent(ctx, a.data(), GL_UNSIGNED_BYTE, 40, 30) == GL_TRUE);
  query_int(log, "viewport after the first MakeCurrent", GL_VIEWPORT, 4);
  query_int(log, "scissor box after the first MakeCurrent", GL_SCISSOR_BOX, 4);
  log.flag("second MakeCurrent 64x50", OSMesaMakeCurrent(ctx, b.data(), GL_UNSIGNED_BYTE, 64, 50) == GL_TRUE);
  // § 2.11.1: only the first MakeCurrent sets them; a resize leaves them alone.
  query_int(log, "viewport after a resize", GL_VIEWPORT, 4);
  query_int(log, "scissor box after a resize", GL_SCISSOR_BOX, 4);
  glViewport(1, 2, 3, 4);
  log.flag("third MakeCurrent 40x30", OSMesaMakeCurrent(ctx, a.data(), GL_UNSIGNED_BYTE, 40, 30) == GL_TRUE);
  query_int(log, "viewport kept across MakeCurrent", GL_VIEWPORT, 4);
  err(log, "after the MakeCurrents");
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

// --- 3. Matrix commands, compared numerically --------------------------------------------

constexpr int kMatrixUlps = 4;

void matrices_load_mult(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  const GLfloat a[16] = {1.5f, -2.0f, 0.25f, 0.0f, 3.0f, 0.5f, -1.0f, 0.0f,
                         0.1f, 0.2f,  4.0f,  0.0f, 7.0f, -8.0f, 9.0f, 1.0f};
  const GLdouble b[16] = {0.3, 1.0 / 3.0, -0.7, 0.01, 2.0, -1.0, 0.5, 0.0,
                          -3.0, 0.125, 1.0, 0.2, 1e-3, 5.0, -6.5, 1.0};
  const GLenum modes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
  const GLenum matrices[] = {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX};
  const GLenum transposed[] = {GL_TRANSPOSE_MODELVIEW_MATRIX, GL_TRANSPOSE_PROJECTION_MATRIX,
                               GL_TRANSPOSE_TEXTURE_MATRIX};
  for (int k = 0; k < 3; ++k) {
    const std::string m = hex(modes[k]);
    glMatrixMode(modes[k]);
    glLoadMatrixf(a);
    log_matrix(log, m + " glLoadMatrixf", matrices[k]);
    log_matrix(log, m + " glLoadMatrixf transposed", transposed[k]);
    glLoadMatrixd(b);
    log_matrix(log, m + " glLoadMatrixd", matrices[k]);
    glLoadTransposeMatrixf(a);
    log_matrix(log, m + " glLoadTransposeMatrixf", matrices[k]);
    glLoadTransposeMatrixd(b);
    log_matrix(log, m + " glLoadTransposeMatrixd", matrices[k]);
    glLoadMatrixf(a);
    glMultMatrixd(b);
    log_matrix(log, m + " a * b", matrices[k], kMatrixUlps);
    glMultMatrixf(a);
    log_matrix(log, m + " a * b * a", matrices[k], kMatrixUlps);
    glMultTransposeMatrixd(b);
    log_matrix(log, m + " a * b * a * b^T", matrices[k], kMatrixUlps);
    glMultTransposeMatrixf(a);
    log_matrix(log, m + " a * b * a * b^T * a^T", matrices[k], kMatrixUlps);
    glLoadIdentity();
    log_matrix(log, m + " identity", matrices[k]);
    err(log, m + " loads and products");
  }
  glMatrixMode(GL_MODELVIEW);
}

void matrices_transformations(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(1.0f, -2.0f, 3.5f);
  log_matrix(log, "glTranslatef", GL_MODELVIEW_MATRIX);
  glTranslated(0.1, 0.2, -0.3);
  log_matrix(log, "glTranslated", GL_MODELVIEW_MATRIX, kMatrixUlps);
  glScalef(2.0f, -0.5f, 3.0f);
  log_matrix(log, "glScalef", GL_MODELVIEW_MATRIX, kMatrixUlps);
  glScaled(1.0 / 3.0, 7.0, 0.0);
  log_matrix(log, "glScaled (z 0)", GL_MODELVIEW_MATRIX, kMatrixUlps);
  struct Rot {
    float angle, x, y, z;
  };
  const Rot rotations[] = {{90, 0, 0, 1},    {90, 1, 0, 0},   {90, 0, 1, 0},   {30, 0, 0, 1},    {-45, 1, 0, 0},
                           {180, 0, 1, 0},   {37.5f, 1, 2, 3}, {360, 1, 1, 1},  {1e-3f, 0, 0, 5}, {720.25f, -2, 0.5f, 4},
                           {45, 0, 0, -1},   {10, 3, 4, 0},    {0, 1, 0, 0},    {33, 1e-20f, 0, 0}};
  for (const Rot& r : rotations) {
    glLoadIdentity();
    glRotatef(r.angle, r.x, r.y, r.z);
    const std::string what = "glRotatef(" + num(r.angle) + ", " + num(r.x) + ", " + num(r.y) + ", " + num(r.z) + ")";
    log_matrix(log, what, GL_MODELVIEW_MATRIX, kMatrixUlps);
    glLoadIdentity();
    glRotated(r.angle, r.x, r.y, r.z);
    log_matrix(log, "glRotated" + what.substr(9), GL_MODELVIEW_MATRIX, kMatrixUlps);
  }
  // A zero axis: Mesa leaves the matrix alone.
  glLoadIdentity();
  glTranslatef(1, 2, 3);
  glRotatef(45, 0, 0, 0);
  err(log, "glRotatef about a zero axis");
  log_matrix(log, "glRotatef about a zero axis", GL_MODELVIEW_MATRIX);
  // A chain, to compare accumulated rounding.
  glLoadIdentity();
  for (int i = 0; i < 20; ++i) {
    glRotatef(17.0f * i, 1.0f, 0.5f * i, 2.0f);
    glTranslatef(0.5f, -0.25f * i, 1.0f);
    glScalef(1.01f, 0.99f, 1.0f);
  }
  // Sixty products: miniGL builds and multiplies matrices in float as Mesa does, so the
  // rounding accumulates alike.
  log_matrix(log, "20 rotate/translate/scale steps", GL_MODELVIEW_MATRIX, kMatrixUlps);
  err(log, "transformations");
}

void matrices_projection(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glMatrixMode(GL_PROJECTION);
  struct Args {
    double l, r, b, t, n, f;
  };
  const Args frustums[] = {{-1, 1, -1, 1, 1, 100}, {-0.1, 0.1, -0.075, 0.075, 0.1, 1000},
                           {-2, 1, -0.5, 3, 0.5, 2}, {1, -1, 1, -1, 2, 1}, {-1e-3, 1e-3, -1e-3, 1e-3, 1e-3, 1e6}};
  for (const Args& a : frustums) {
    glLoadIdentity();
    glFrustum(a.l, a.r, a.b, a.t, a.n, a.f);
    const std::string what = "glFrustum(" + num(a.l) + ", " + num(a.r) + ", " + num(a.b) + ", " + num(a.t) + ", " +
                             num(a.n) + ", " + num(a.f) + ")";
    log_matrix(log, what, GL_PROJECTION_MATRIX, kMatrixUlps);
  }
  const Args orthos[] = {{0, 64, 0, 64, -1, 1}, {-1, 1, -1, 1, -1, 1}, {-3.5, 7.25, 100, -20, 0.5, 1000},
                         {0, 1e-4, 0, 1e5, -1e4, 1e4}, {10, 20, 30, 40, 50, 60}};
  for (const Args& a : orthos) {
    glLoadIdentity();
    glOrtho(a.l, a.r, a.b, a.t, a.n, a.f);
    const std::string what = "glOrtho(" + num(a.l) + ", " + num(a.r) + ", " + num(a.b) + ", " + num(a.t) + ", " +
                             num(a.n) + ", " + num(a.f) + ")";
    log_matrix(log, what, GL_PROJECTION_MATRIX, kMatrixUlps);
  }
  // Frustum and ortho multiply the current matrix.
  glLoadIdentity();
  glScalef(2, 3, 4);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glOrtho(-2, 2, -2, 2, -2, 2);
  log_matrix(log, "scale * frustum * ortho", GL_PROJECTION_MATRIX, kMatrixUlps);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  err(log, "projection commands");
}

void matrices_push_pop(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  std::vector<std::string> labels;
  for (int i = 0; i < 8; ++i) {
    glRotatef(10.0f * i + 5.0f, 0.0f, 1.0f, 1.0f);
    glTranslatef(float(i), 1.0f, -float(i));
    log_matrix(log, "pushed level " + std::to_string(i), GL_MODELVIEW_MATRIX, kMatrixUlps);
    glPushMatrix();
    query_int(log, "depth", GL_MODELVIEW_STACK_DEPTH, 1);
    log_matrix(log, "copy on push " + std::to_string(i), GL_MODELVIEW_MATRIX, kMatrixUlps);
  }
  for (int i = 7; i >= 0; --i) {
    glLoadIdentity();
    glPopMatrix();
    log_matrix(log, "popped to level " + std::to_string(i), GL_MODELVIEW_MATRIX, kMatrixUlps);
  }
  // The projection stack holds one pushed matrix in GL 1.5.
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 10, 0, 10, -1, 1);
  glPushMatrix();
  glFrustum(-1, 1, -1, 1, 1, 3);
  log_matrix(log, "projection pushed and changed", GL_PROJECTION_MATRIX, kMatrixUlps);
  glPopMatrix();
  log_matrix(log, "projection popped", GL_PROJECTION_MATRIX, kMatrixUlps);
  glLoadIdentity();
  glMatrixMode(GL_TEXTURE);
  glScalef(2, 2, 1);
  glPushMatrix();
  glTranslatef(0.5f, 0.5f, 0);
  log_matrix(log, "texture pushed and changed", GL_TEXTURE_MATRIX, kMatrixUlps);
  glPopMatrix();
  log_matrix(log, "texture popped", GL_TEXTURE_MATRIX, kMatrixUlps);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  err(log, "push/pop");
}

// glClipPlane stores the plane times the inverse of the modelview, and Mesa inverts each
// kind of matrix its own way in float (main/math m_matrix.c): a rotation is transposed,
// a scale takes reciprocals, a general matrix goes through Gaussian elimination. Which
// way follows the flags of the commands that built the matrix, and glLoadIdentity keeps
// them: the cases run in order, so the scales below come after rotations and take the
// general affine inverse. The planes must come back bit for bit: the clipper cuts by them.
void matrices_clip_plane_inverse(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  glMatrixMode(GL_MODELVIEW);
  const GLfloat general[16] = {0.9f, 0.2f, -0.1f, 0.05f, -0.3f, 1.1f, 0.4f, 0.0f,
                               0.25f, -0.6f, 0.8f, -0.02f, 1.5f, -2.0f, 0.7f, 1.0f};
  const GLfloat perspective[16] = {1.3f, 0, 0, 0, 0, 1.7f, 0, 0, 0.1f, -0.2f, -1.2f, -1.0f, 0, 0, -2.2f, 0};
  struct Case {
    const char* what;
    void (*load)(const GLfloat*, const GLfloat*);
  };
  const Case cases[] = {
      {"identity", [](const GLfloat*, const GLfloat*) {}},
      {"translation", [](const GLfloat*, const GLfloat*) { glTranslatef(0.3f, -1.7f, -4.2f); }},
      {"rotations and a translation",
       [](const GLfloat*, const GLfloat*) {
         glTranslatef(0.0f, 0.0f, -1.9f);
         glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
         glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
       }},
      {"rotation about z (2D)",
       [](const GLfloat*, const GLfloat*) {
         glTranslatef(0.7f, 0.1f, 0.0f);
         glRotatef(33.0f, 0.0f, 0.0f, 1.0f);
       }},
      {"uniform scale and rotation",
       [](const GLfloat*, const GLfloat*) {
         glTranslatef(1.0f, 2.0f, -3.0f);
         glRotatef(40.0f, 1.0f, 2.0f, 3.0f);
         glScalef(1.7f, 1.7f, 1.7f);
       }},
      {"general scale and rotation",
       [](const GLfloat*, const GLfloat*) {
         glRotatef(-70.0f, 0.3f, 1.0f, 0.2f);
         glScalef(0.7f, 1.3f, 2.9f);
       }},
      {"scale and translation (3D)",
       [](const GLfloat*, const GLfloat*) {
         glTranslatef(0.5f, -0.25f, 3.0f);
         glScalef(3.0f, 0.7f, 1.1f);
       }},
      {"scale and translation (2D)",
       [](const GLfloat*, const GLfloat*) {
         glTranslatef(0.5f, -0.25f, 0.0f);
         glScalef(3.0f, 0.7f, 1.0f);
       }},
      {"shear (glLoadMatrixf)", [](const GLfloat* g, const GLfloat*) { glLoadMatrixf(g); }},
      {"projective (glMultMatrixf)", [](const GLfloat*, const GLfloat* p) { glMultMatrixf(p); }},
      {"glFrustum", [](const GLfloat*, const GLfloat*) { glFrustum(-0.6, 0.4, -0.5, 0.5, 1.0, 10.0); }},
      {"singular (scale 0)", [](const GLfloat*, const GLfloat*) { glScalef(1.0f, 0.0f, 1.0f); }},
  };
  const GLdouble eq[2][4] = {{1.0, 0.3, 0.0, 0.4}, {-0.2, 0.9, 1.3, -0.15}};
  for (const Case& c : cases) {
    glLoadIdentity();
    c.load(general, perspective);
    for (int k = 0; k < 2; ++k) glClipPlane(GL_CLIP_PLANE0 + k, eq[k]);
    glLoadIdentity();
    for (int k = 0; k < 2; ++k) log_clip_plane(log, std::string(c.what) + ": plane " + std::to_string(k), GL_CLIP_PLANE0 + k);
  }
  err(log, "glClipPlane under each modelview");
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
