// The table of differential sequences and the runner, plus the scenes the thread and
// two-library tests draw. Compiled twice, against miniGL's headers and Mesa's (see
// diff_util.hpp); the driver reaches each side through api_log.hpp's declarations.
// Mesa's gl.h declares GL 1.4 and 1.5 commands only with GL_GLEXT_PROTOTYPES.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

const std::vector<Sequence>& sequences() {
  SequenceConfig no_depth;
  no_depth.depth_bits = 0;
  no_depth.stencil_bits = 0;
  SequenceConfig own;
  own.own_context = true;
  SequenceConfig accum;
  accum.accum_bits = 16;
  SequenceConfig render_modes;  // not square, so that a flipped y shows
  render_modes.width = 64;
  render_modes.height = 48;
  SequenceConfig render_modes_accum = render_modes;
  render_modes_accum.accum_bits = 16;
  static const std::vector<Sequence> table = {
      {"errors: glEnable/glDisable/glIsEnabled", "[errors]", errors_enable, {}},
      {"errors: glMatrixMode", "[errors]", errors_matrix_mode, {}},
      {"errors: matrix stack overflow and underflow", "[errors]", errors_matrix_stacks, {}},
      {"errors: glFrustum and glOrtho", "[errors]", errors_frustum_ortho, {}},
      {"errors: glBegin/glEnd", "[errors]", errors_begin_end, {}},
      {"errors: commands between glBegin and glEnd", "[errors]", errors_inside_begin_end, {}},
      {"errors: glViewport and glScissor", "[errors]", errors_viewport_scissor, {}},
      {"errors: state enums", "[errors]", errors_state_enums, {}},
      {"errors: glClear", "[errors]", errors_clear, {}},
      {"errors: glReadPixels", "[errors]", errors_read_pixels, {}},
      {"errors: glReadPixels GL_COLOR_INDEX in RGBA mode", "[errors]", errors_read_pixels_color_index, {}},
      {"readpixels: colour and depth conversions", "[readpixels]", read_pixels_values, {}},
      {"readpixels: every format and type", "[readpixels]", read_pixels_formats, {}},
      {"readpixels: pack parameters and clipping", "[readpixels]", read_pixels_pack_state, {}},
      {"readpixels: pixel transfer", "[readpixels]", read_pixels_transfer, {}},
      {"errors: glPixelTransfer, glPixelMap, glPixelZoom", "[errors]", errors_pixel_transfer, {}},
      {"errors: glDrawPixels and glCopyPixels, in lists", "[errors][pixels]", errors_draw_copy_pixels, {}},
      {"errors: glBitmap, in lists, between glBegin and glEnd, in feedback", "[errors][pixels]", errors_bitmap, {}},
      {"errors: glDrawPixels and glCopyPixels without depth and stencil", "[errors][pixels]",
       errors_draw_copy_pixels_no_depth, no_depth},
      {"errors: glReadPixels without depth and stencil", "[errors]", errors_read_pixels_no_depth, no_depth},
      {"errors: glPixelStore", "[errors]", errors_pixel_store, {}},
      {"errors: glGetString", "[errors]", errors_get_string, {}},
      {"errors: line width and point size and point parameters", "[errors]", errors_line_point, {}},
      {"errors: clip planes", "[errors]", errors_clip_plane, {}},
      {"errors: first error kept and bad glGet names", "[errors]", errors_first_kept, {}},
      {"blend: state, errors and queries", "[errors][state][blend]", blend_state, {}},
      {"fragment: alpha, stencil, logic op and index state, errors and queries", "[errors][state][fragment]",
       fragment_state, {}},
      {"clear: write masks and the scissor", "[clear]", clear_masks_scissor, {}},
      {"lighting: defaults of lights, materials and the light model", "[lighting]", lighting_defaults, {}},
      {"lighting: glLight values in eye coordinates", "[lighting]", lighting_light_values, {}},
      {"lighting: glLight errors", "[lighting][errors]", lighting_light_errors, {}},
      {"lighting: glLightModel values and errors", "[lighting][errors]", lighting_light_model, {}},
      {"lighting: glMaterial values and errors", "[lighting][errors]", lighting_materials, {}},
      {"lighting: glColorMaterial values and errors", "[lighting][errors]", lighting_color_material, {}},
      {"lighting: glNormal and glSecondaryColor conversions", "[lighting]", lighting_normal_secondary, {}},
      {"lighting: non-finite parameters", "[lighting][robustness]", lighting_nonfinite, {}},
      {"lighting: lit vertex colours as floats through feedback", "[lighting]", lighting_feedback_colors, {}},
      {"state: defaults of the core state", "[state]", defaults_core, {}},
      {"state: other GL 1.5 state (gaps)", "[state]", defaults_other_gl15_state, {}},
      {"state: glGet conversions", "[state]", queries_conversions, {}},
      {"state: glGet conversions where Mesa departs from GL 1.5", "[state]", queries_spec_conversions, {}},
      {"state: float-to-integer rounding ties", "[state]", queries_rounding_ties, {}},
      {"state: viewport at the first MakeCurrent", "[state]", queries_first_make_current, own},
      {"matrices: load and multiply", "[matrix]", matrices_load_mult, {}},
      {"matrices: translate and rotate and scale", "[matrix]", matrices_transformations, {}},
      {"matrices: frustum and ortho", "[matrix]", matrices_projection, {}},
      {"matrices: push and pop", "[matrix]", matrices_push_pop, {}},
      {"matrices: glClipPlane through Mesa's inverse of each kind of modelview", "[matrix]",
       matrices_clip_plane_inverse, {}},
      {"osmesa: create with each format", "[osmesa]", osmesa_create_formats, own},
      {"osmesa: OSMesaCreateContextExt buffer sizes", "[osmesa]", osmesa_create_ext, own},
      {"osmesa: OSMesaCreateContextAttribs", "[osmesa]", osmesa_create_attribs, own},
      {"osmesa: OSMesaMakeCurrent", "[osmesa]", osmesa_make_current, own},
      {"osmesa: current context", "[osmesa]", osmesa_current_context, own},
      {"osmesa: OSMesaPixelStore row length and y-up", "[osmesa]", osmesa_pixel_store, own},
      {"osmesa: OSMesaGetIntegerv", "[osmesa]", osmesa_get_integerv, own},
      {"osmesa: every colour format and type, y-up and row length", "[osmesa]", osmesa_formats_render, own},
      {"osmesa: a caller's buffer that changes between frames", "[osmesa]", osmesa_changing_buffers, own},
      {"osmesa: OSMesaGetColorBuffer", "[osmesa]", osmesa_color_buffer, own},
      {"osmesa: OSMesaGetDepthBuffer", "[osmesa]", osmesa_depth_buffer, own},
      {"osmesa: OSMesaGetProcAddress", "[osmesa]", osmesa_proc_address, own},
      {"lists: errors and names", "[lists]", lists_errors, {}},
      {"lists: compiled errors, GL_COMPILE_AND_EXECUTE, nesting, glCallLists types", "[lists]",
       lists_compile_and_execute, {}},
      {"lists: state after a list", "[lists]", lists_state_changes, {}},
      {"lists: current vertex attributes are compiled, set only at glCallList", "[lists]", lists_current_values, {}},
      {"attrib: stack overflow and underflow", "[attrib]", attrib_stack_errors, {}},
      {"attrib: every attribute group pushed and popped", "[attrib]", attrib_groups, {}},
      {"attrib: a change under two pushed levels", "[attrib]", attrib_nested_pop, {}},
      {"arrays: the vertex-array state by every glGet and glGetPointerv", "[arrays][state]", arrays_state_queries, {}},
      {"arrays: glPushClientAttrib of the vertex-array state", "[arrays][attrib]", arrays_push_pop, {}},
      {"arrays: buffers deleted while the vertex-array state is pushed", "[arrays][attrib]",
       arrays_push_pop_deleted_buffers, {}},
      {"arrays: every array draw compiled into lists", "[arrays][lists]", arrays_in_lists, {}},
      {"render modes: glRenderMode, glSelectBuffer, the name stack, glFeedbackBuffer errors", "[rendermode][errors]",
       render_mode_errors, {}},
      {"render modes: selection hit records", "[rendermode][select]", select_hits, render_modes},
      {"render modes: feedback buffers", "[rendermode][feedback]", feedback_buffers, render_modes},
      {"render modes: no pixels written by glClear, glAccum or draws in selection and feedback", "[rendermode]",
       render_mode_pixels, render_modes_accum},
      {"render modes: edge flags in selection and feedback", "[rendermode]", render_mode_edge_flags, render_modes},
      {"render modes: raster positions and bitmaps in selection and feedback", "[rendermode][rasterpos]",
       render_modes_raster_pos, render_modes},
      {"render modes: each vertex's texture coordinates in feedback", "[rendermode][feedback]", feedback_texcoords,
       render_modes},
      {"evaluators: glMap errors, glGetMap, grids, GL_EVAL_BIT", "[eval][errors]", eval_errors_and_queries, {}},
      {"evaluators: evaluated vertices through feedback", "[eval]", eval_feedback_values, render_modes},
      {"buffers: glDrawBuffer and glReadBuffer names, queries, groups and lists", "[buffers][errors]",
       buffers_draw_read_state, {}},
      {"buffers: drawing into and reading from GL_NONE", "[buffers]", buffers_draw_read_none, {}},
      {"buffers: glAccum with GL_NONE read and draw buffers", "[buffers]", buffers_accum_none, accum},
      {"queries: occlusion query objects, errors and names", "[queries][errors]", queries_errors, {}},
      {"queries: GL_SAMPLES_PASSED counts", "[queries]", queries_counts, {}},
      {"queries: names generated after 0xFFFFFFFF was used, of queries, textures, lists, buffers", "[queries]",
       object_names_near_max, {}},
      {"multisample: enables, glSampleCoverage, queries, GL_MULTISAMPLE_BIT", "[multisample][errors]",
       multisample_state, {}},
      {"multisample: no effect on single-sample buffers", "[multisample]", multisample_rendering, {}},
      {"raster position: lit", "[rasterpos][lighting]", raster_pos_lit, {}},
      {"raster position: texture coordinates and fog distance", "[rasterpos]", raster_pos_textured_fogged, {}},
      {"imaging: GL_ARB_imaging's commands and enums as Mesa 22.3 answers", "[imaging][errors]", imaging_commands,
       {}},
      {"robustness: non-finite and huge vertices", "[robustness]", robust_nonfinite_vertices, {}},
      {"robustness: non-finite state values", "[robustness]", robust_nonfinite_state, {}},
      {"robustness: glVertex outside glBegin/glEnd", "[robustness]", robust_vertex_outside_begin_end, {}},
      {"robustness: glReadPixels partly outside the window", "[robustness]", robust_read_pixels_outside, {}},
  };
  return table;
}

bool run(const std::string& name, Log& log) {
  for (const Sequence& s : sequences()) {
    if (name != s.name) continue;
    const SequenceConfig& c = s.config;
    std::vector<std::uint8_t> buffer(static_cast<std::size_t>(c.width) * c.height * 4, 0);
    Env env{log, buffer, c.width, c.height};
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    if (c.own_context) {
      s.fn(env);
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
      return true;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, c.depth_bits, c.stencil_bits, c.accum_bits, nullptr);
    if (!ctx) return false;
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, c.width, c.height)) {
      OSMesaDestroyContext(ctx);
      return false;
    }
    s.fn(env);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return true;
  }
  return false;
}

void* open_context(int width, int height, std::uint8_t* rgba) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (ctx && OSMesaMakeCurrent(ctx, rgba, GL_UNSIGNED_BYTE, width, height)) return ctx;
  if (ctx) OSMesaDestroyContext(ctx);
  return nullptr;
}

void make_current(void* context, int width, int height, std::uint8_t* rgba) {
  OSMesaMakeCurrent(static_cast<OSMesaContext>(context), rgba, GL_UNSIGNED_BYTE, width, height);
}

void close_context(void* context) {
  if (!context) return;
  if (OSMesaGetCurrentContext() == context) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(static_cast<OSMesaContext>(context));
}

unsigned gl_error() { return glGetError(); }

int scene_count() { return 3; }

// Geometry placed away from pixel-centre ties, so any two conforming rasterizers agree
// on coverage; the render tests compare the hard cases.
void draw_scene(int k, int width, int height) {
  window_projection(width, height);
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  switch (k) {
    case 0:  // one smooth triangle
      glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      glBegin(GL_TRIANGLES);
      glColor3f(1, 0, 0);
      glVertex2f(0.13f * w, 0.11f * h);
      glColor3f(0, 1, 0);
      glVertex2f(0.91f * w, 0.27f * h);
      glColor3f(0, 0, 1);
      glVertex2f(0.43f * w, 0.87f * h);
      glEnd();
      break;
    case 1:  // depth-tested, flat-shaded overlapping quads
      glClearColor(0, 0, 0, 0);
      glClearDepth(1.0);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      glShadeModel(GL_FLAT);
      glBegin(GL_QUADS);
      glColor3f(1, 1, 0);
      glVertex3f(0.1f * w + 0.3f, 0.1f * h + 0.3f, 0.5f);
      glVertex3f(0.7f * w + 0.3f, 0.1f * h + 0.3f, -0.5f);
      glVertex3f(0.7f * w + 0.3f, 0.7f * h + 0.3f, -0.5f);
      glVertex3f(0.1f * w + 0.3f, 0.7f * h + 0.3f, 0.5f);
      glColor3f(0, 1, 1);
      glVertex3f(0.3f * w + 0.3f, 0.3f * h + 0.3f, 0.0f);
      glVertex3f(0.9f * w + 0.3f, 0.3f * h + 0.3f, 0.0f);
      glVertex3f(0.9f * w + 0.3f, 0.9f * h + 0.3f, 0.0f);
      glVertex3f(0.3f * w + 0.3f, 0.9f * h + 0.3f, 0.0f);
      glEnd();
      glDisable(GL_DEPTH_TEST);
      break;
    default:  // a triangle fan and a polygon, both smooth
      glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      glBegin(GL_TRIANGLE_FAN);
      glColor3f(1, 1, 1);
      glVertex2f(0.5f * w + 0.2f, 0.5f * h + 0.1f);
      for (int i = 0; i <= 6; ++i) {
        const float a = 0.9f * static_cast<float>(i);
        glColor3f(0.15f * static_cast<float>(i), 0.3f, 1.0f - 0.1f * static_cast<float>(i));
        glVertex2f(0.5f * w + 0.4f * w * std::cos(a) + 0.2f, 0.5f * h + 0.4f * h * std::sin(a) + 0.1f);
      }
      glEnd();
      break;
  }
  glFinish();
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
