// Helpers of the differential sequences and the list of them. The sequence files
// (diff_*.cpp) are compiled twice, against miniGL's headers (MGL_SCENE_SIDE=minigl:
// gl* and OSMesa* map onto mgl*) and against Mesa's system headers (MGL_SCENE_SIDE=mesa),
// so everything here lives in the side's own namespace and the two compilations never
// share a symbol. Include after <GL/gl.h> and <GL/osmesa.h>.
//
// A sequence makes the same calls on either side and logs what it observes; it never
// branches on the side. Where answers may legitimately differ the entry says so by its
// rule (api_log.hpp).
#pragma once

#include "api_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#ifndef MGL_SCENE_SIDE
#error "MGL_SCENE_SIDE must be defined to minigl or mesa by the build"
#endif

namespace mgl::apitest::MGL_SCENE_SIDE {

inline std::string hex(unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%X", v);
  return buf;
}

inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

inline Entry& err(Log& log, const std::string& label) { return log.error(label, glGetError()); }

// The viewport over the whole width x height drawable and an orthographic projection in
// which a unit is a pixel: window coordinates, with the modelview the identity.
inline void window_projection(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// A call and the error it leaves, logged under the call's own text.
#define MGL_CALL(log, call) \
  do {                      \
    call;                   \
    err(log, #call);        \
  } while (0)

// Sentinels that no query answers, so that what a glGet writes can be told apart.
inline constexpr GLint kIntSentinel = -123456789;
inline constexpr GLfloat kFloatSentinel = -12345.5f;

inline Entry& query_int(Log& log, const std::string& label, GLenum pname, int n) {
  GLint v[32];
  std::fill(std::begin(v), std::end(v), kIntSentinel);
  glGetIntegerv(pname, v);
  return log.integers(label, v, n);
}

inline Entry& query_float(Log& log, const std::string& label, GLenum pname, int n) {
  GLfloat v[32];
  std::fill(std::begin(v), std::end(v), kFloatSentinel);
  glGetFloatv(pname, v);
  return log.floats(label, v, n);
}

// A matrix by glGetFloatv; `ulps` > 0 compares within that many float ulps of its
// largest element, 0 exactly.
inline Entry& log_matrix(Log& log, const std::string& label, GLenum pname, int ulps = 0) {
  Entry& e = query_float(log, label, pname, 16);
  return ulps > 0 ? e.within_ulps(ulps) : e;
}

inline Entry& log_clip_plane(Log& log, const std::string& label, GLenum plane, int ulps = 0) {
  GLdouble eq[4] = {-7, -7, -7, -7};
  glGetClipPlane(plane, eq);
  Entry& e = log.doubles(label, eq, 4);
  return ulps > 0 ? e.within_ulps(ulps) : e;
}

// The whole colour buffer: as glReadPixels returns it and as the bound buffer holds it.
// The caller has called glFinish (OSMesa copies to the caller's buffer then).
inline void log_pixels(Log& log, Env& env, const std::string& label) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(env.width) * env.height * 4, 0xA5);
  glReadPixels(0, 0, env.width, env.height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  log.bytes(label + " (glReadPixels)", px.data(), px.size());
  log.bytes(label + " (bound buffer)", env.buffer.data(), env.buffer.size());
}

// `count` client-memory values of a pixel type, decoded, so mismatches read as numbers.
inline Entry& log_typed(Log& log, const std::string& label, const void* data, GLenum type, int count) {
  std::vector<double> v(static_cast<std::size_t>(count));
  auto decode = [&](auto tag) {
    using T = decltype(tag);
    for (int i = 0; i < count; ++i) {
      T x;
      std::memcpy(&x, static_cast<const unsigned char*>(data) + static_cast<std::size_t>(i) * sizeof(T), sizeof(T));
      v[static_cast<std::size_t>(i)] = static_cast<double>(x);
    }
  };
  switch (type) {
    case GL_BYTE: decode(GLbyte{}); break;
    case GL_UNSIGNED_SHORT: decode(GLushort{}); break;
    case GL_SHORT: decode(GLshort{}); break;
    case GL_UNSIGNED_INT: decode(GLuint{}); break;
    case GL_INT: decode(GLint{}); break;
    case GL_FLOAT: {
      std::vector<float> f(static_cast<std::size_t>(count));
      std::memcpy(f.data(), data, f.size() * sizeof(float));
      return log.floats(label, f.data(), count);
    }
    default: decode(GLubyte{}); break;
  }
  std::vector<int> iv;
  for (double x : v) iv.push_back(static_cast<int>(static_cast<long long>(x)));
  if (type == GL_UNSIGNED_INT) {
    // Beyond int: keep exact values through the bytes of the log.
    Entry& e = log.integers(label, iv.data(), count);
    e.values = v;
    return e;
  }
  return log.integers(label, iv.data(), count);
}

// The whole depth buffer (as 32-bit integers) and stencil buffer, read back.
inline void log_depth_stencil(Log& log, Env& env, const std::string& label) {
  const std::size_t n = static_cast<std::size_t>(env.width) * env.height;
  std::vector<GLuint> depth(n, 0xA5A5A5A5u);
  glReadPixels(0, 0, env.width, env.height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth.data());
  log_typed(log, label + " depth", depth.data(), GL_UNSIGNED_INT, static_cast<int>(n));
  std::vector<GLubyte> stencil(n, 0xA5);
  glReadPixels(0, 0, env.width, env.height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil.data());
  log.bytes(label + " stencil", stencil.data(), stencil.size());
}

// A state variable for query_all: its glGet name, value count and comparison rules.
struct StateVar {
  const char* name;
  GLenum pname;
  int count;
  Rule rule = Rule::exact;      // floats and doubles
  Rule int_rule = Rule::exact;  // integers and booleans; Rule::spec: rounded floats, as § 6.1.2 says
};

// One StateVar named by its enum: MGL_STATE_VAR(GL_FOG_MODE, 1[, rule[, int_rule]]).
#define MGL_STATE_VAR(name, n, ...) StateVar{#name, name, n __VA_OPT__(, ) __VA_ARGS__}

// How many leading elements a glGet wrote: each query runs twice into buffers holding
// two different sentinels, so a value equal to one sentinel is still seen.
template <typename T, typename Get>
int fetch(Get get, GLenum pname, T (&out)[32], T s1, T s2) {
  T other[32];
  std::fill(std::begin(out), std::end(out), s1);
  std::fill(std::begin(other), std::end(other), s2);
  get(pname, out);
  get(pname, other);
  int written = 0;
  for (int i = 0; i < 32; ++i)
    if (!(out[i] == s1) || !(other[i] == s2)) written = i + 1;
  for (int i = 0; i < 32; ++i)
    if (out[i] == s1) out[i] = other[i];
  return written;
}

inline Entry& with_rule(Entry& e, Rule r) {
  if (r == Rule::informative) return e.informative();
  if (r == Rule::known_gap) return e.gap();
  if (r == Rule::as_float) return e.as_float();
  return e;
}

// The value by all four of glGet{Boolean,Integer,Float,Double}v, how many values each
// wrote, and the error they left.
inline void query_all(Log& log, const StateVar& v) {
  const std::string n = v.name;
  GLboolean b[32];
  GLint i[32];
  GLfloat f[32];
  GLdouble d[32];
  const int nb = fetch<GLboolean>([](GLenum p, GLboolean* o) { glGetBooleanv(p, o); }, v.pname, b, 0xA5, 0x5A);
  const int ni = fetch<GLint>([](GLenum p, GLint* o) { glGetIntegerv(p, o); }, v.pname, i, kIntSentinel, 987654321);
  const int nf = fetch<GLfloat>([](GLenum p, GLfloat* o) { glGetFloatv(p, o); }, v.pname, f, kFloatSentinel, 98765.25f);
  const int nd = fetch<GLdouble>([](GLenum p, GLdouble* o) { glGetDoublev(p, o); }, v.pname, d, -12345.5, 98765.25);
  with_rule(err(log, n + " error"), v.int_rule == Rule::informative ? Rule::informative : Rule::exact);
  const int counts[4] = {nb, ni, nf, nd};
  with_rule(log.integers(n + " values written (b, i, f, d)", counts, 4),
            v.int_rule == Rule::informative || v.rule == Rule::informative ? Rule::informative : Rule::exact);
  const int shown = std::max(v.count, 1);
  if (v.int_rule == Rule::spec) {
    // § 6.1.2 for values that are neither colours nor normals nor depths: integers are
    // the floats rounded to nearest (the tables avoid ties), booleans whether they are 0.
    std::vector<double> want_i, want_b;
    for (int k = 0; k < shown; ++k) {
      want_i.push_back(static_cast<double>(std::lround(f[k])));
      want_b.push_back(f[k] != 0.0f ? 1.0 : 0.0);
    }
    log.booleans(n + " glGetBooleanv", b, shown).spec(want_b);
    log.integers(n + " glGetIntegerv", i, shown).spec(want_i);
  } else {
    with_rule(log.booleans(n + " glGetBooleanv", b, shown), v.int_rule);
    with_rule(log.integers(n + " glGetIntegerv", i, shown), v.int_rule);
  }
  with_rule(log.floats(n + " glGetFloatv", f, shown), v.rule);
  with_rule(log.doubles(n + " glGetDoublev", d, shown), v.rule);
}

// Every GL 1.5 capability of glEnable, by glIsEnabled (planes 6 and 7 are Mesa's alone).
void log_capabilities(Log& log, const std::string& label);

// The state tables of the query sequences (diff_state.cpp).
const std::vector<StateVar>& core_state_vars();
const std::vector<StateVar>& other_gl15_state_vars();

// The sequences. Part 1, errors (diff_errors.cpp).
void errors_enable(Env&);
void blend_state(Env&);
void fragment_state(Env&);
void clear_masks_scissor(Env&);
void errors_matrix_mode(Env&);
void errors_matrix_stacks(Env&);
void errors_frustum_ortho(Env&);
void errors_begin_end(Env&);
void errors_inside_begin_end(Env&);
void errors_viewport_scissor(Env&);
void errors_state_enums(Env&);
void errors_clear(Env&);
void errors_read_pixels(Env&);
void read_pixels_values(Env&);
void errors_read_pixels_color_index(Env&);
void errors_read_pixels_no_depth(Env&);
void errors_pixel_store(Env&);
void errors_get_string(Env&);
void errors_line_point(Env&);
void errors_clip_plane(Env&);
void errors_first_kept(Env&);
// Part 2, state queries, and part 3, matrices (diff_state.cpp).
void defaults_core(Env&);
void defaults_other_gl15_state(Env&);
void queries_conversions(Env&);
void queries_spec_conversions(Env&);
void queries_rounding_ties(Env&);
void queries_first_make_current(Env&);
void matrices_load_mult(Env&);
void matrices_transformations(Env&);
void matrices_projection(Env&);
void matrices_push_pop(Env&);
void matrices_clip_plane_inverse(Env&);
// Part 5, the OSMesa API (diff_osmesa.cpp).
void osmesa_create_formats(Env&);
void osmesa_create_ext(Env&);
void osmesa_create_attribs(Env&);
void osmesa_make_current(Env&);
void osmesa_current_context(Env&);
void osmesa_pixel_store(Env&);
void osmesa_get_integerv(Env&);
void osmesa_formats_render(Env&);
void osmesa_changing_buffers(Env&);
void osmesa_color_buffer(Env&);
void osmesa_depth_buffer(Env&);
void osmesa_proc_address(Env&);
// Part 8, display lists and attribute stacks (diff_lists.cpp).
void lists_errors(Env&);
void lists_compile_and_execute(Env&);
void lists_state_changes(Env&);
void lists_current_values(Env&);
// A GL command called once with fixed arguments (a table generated from gl.xml).
struct CommandCase {
  const char* name;
  void (*call)();
};
// Every command that sets a current vertex attribute (generated: diff_list_current.cpp).
const std::vector<CommandCase>& current_value_commands();
void attrib_stack_errors(Env&);
void attrib_groups(Env&);
void attrib_nested_pop(Env&);
// Part 7, robustness (diff_robustness.cpp).
void robust_nonfinite_vertices(Env&);
void robust_nonfinite_state(Env&);
void robust_vertex_outside_begin_end(Env&);
void robust_read_pixels_outside(Env&);
// Part 8, lighting state (diff_lighting.cpp).
void lighting_defaults(Env&);
void lighting_light_values(Env&);
void lighting_light_errors(Env&);
void lighting_light_model(Env&);
void lighting_materials(Env&);
void lighting_color_material(Env&);
void lighting_normal_secondary(Env&);
void lighting_nonfinite(Env&);
void lighting_feedback_colors(Env&);

// Part 9, vertex arrays and the client attribute stack (diff_arrays.cpp).
void arrays_state_queries(Env&);
void arrays_push_pop(Env&);
void arrays_push_pop_deleted_buffers(Env&);
void arrays_in_lists(Env&);

// Part 10, render modes: selection and feedback (diff_render_modes.cpp).
void render_mode_errors(Env&);
void select_hits(Env&);
void feedback_buffers(Env&);
void render_mode_pixels(Env&);
void render_mode_edge_flags(Env&);
void render_modes_raster_pos(Env&);
void feedback_texcoords(Env&);

// Part 12, pixel rectangles and pixel transfer (diff_pixels.cpp).
void read_pixels_formats(Env&);
void read_pixels_pack_state(Env&);
void read_pixels_transfer(Env&);
void errors_pixel_transfer(Env&);
void errors_draw_copy_pixels(Env&);
void errors_bitmap(Env&);
void errors_draw_copy_pixels_no_depth(Env&);

// Part 11, evaluators (diff_eval.cpp).
void eval_errors_and_queries(Env&);
void eval_feedback_values(Env&);

// Part 12, the colour buffers (diff_buffers.cpp).
void buffers_draw_read_state(Env&);
void buffers_draw_read_none(Env&);
void buffers_accum_none(Env&);
// Part 13, occlusion queries (diff_queries.cpp).
void queries_errors(Env&);
void queries_counts(Env&);
void object_names_near_max(Env&);
// Part 14, multisample state (diff_multisample.cpp) and GL_ARB_imaging (diff_imaging.cpp).
void multisample_state(Env&);
void multisample_rendering(Env&);
void imaging_commands(Env&);
// Part 15, the raster position's attributes (diff_raster_pos.cpp).
void raster_pos_lit(Env&);
void raster_pos_textured_fogged(Env&);

}  // namespace mgl::apitest::MGL_SCENE_SIDE
