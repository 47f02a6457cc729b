// The GL context: every piece of GL state, grouped the way glPushAttrib groups it
// (GL 1.5 § 6.1.14, tables 6.5 and following), plus the drawable and the vertex batch
// under construction. Entry points in src/api read and write it; the stages of the
// pipeline receive what they need from it.
//
// The current context is thread-local: each thread makes its own context current, and
// several contexts may be alive and current on different threads at once.
#pragma once

#include "state/buffer_state.hpp"
#include "state/blend_state.hpp"
#include "state/list_state.hpp"
#include "state/attrib_stack.hpp"
#include "state/capabilities.hpp"
#include "state/dirty.hpp"
#include "state/fragment_state.hpp"
#include "state/client_arrays.hpp"
#include "state/eval_state.hpp"
#include "state/lighting_state.hpp"
#include "state/matrix_stack.hpp"
#include "state/pixel_state.hpp"
#include "state/query_state.hpp"
#include "state/render_mode.hpp"
#include "state/texture_state.hpp"
#include "state/vertex_batch.hpp"
#include "surface/framebuffer.hpp"

#include <GL/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <memory>
#include <utility>
#include <cstdint>
#include <vector>

namespace mgl {

namespace backend {
class TileBins;
}

// Implementation limits (GL 1.5 table 6.31 minimums or more).
inline constexpr int kMaxModelviewStackDepth = 32;
inline constexpr int kMaxProjectionStackDepth = 2;
inline constexpr int kMaxTextureStackDepth = 2;
inline constexpr int kMaxViewportDim = 16384;
inline constexpr int kMaxClipPlanes = kMaxUserClipPlanes;  // state/capabilities.hpp
inline constexpr float kMaxPointSize = 255.0f;  // as llvmpipe
inline constexpr float kMaxLineWidth = 255.0f;

// Outside glBegin/glEnd, Context::begin_mode holds this value (no primitive mode uses it).
inline constexpr GLenum kOutsideBeginEnd = 0xFFFF;

struct TransformState {
  GLenum matrix_mode = GL_MODELVIEW;
  MatrixStack modelview{kMaxModelviewStackDepth};
  MatrixStack projection{kMaxProjectionStackDepth};
  // One texture matrix stack per unit (§ 2.11.2): GL_TEXTURE mode addresses the active unit's.
  std::array<MatrixStack, kMaxTextureUnits> texture = [] {
    return []<std::size_t... I>(std::index_sequence<I...>) {
      return std::array<MatrixStack, kMaxTextureUnits>{((void)I, MatrixStack{kMaxTextureStackDepth})...};
    }(std::make_index_sequence<kMaxTextureUnits>{});
  }();
  // User clip planes in eye coordinates (transformed by the inverse modelview when given).
  std::array<glm::vec4, kMaxClipPlanes> clip_plane{};
};

struct ViewportState {
  GLint x = 0, y = 0;
  GLsizei width = 0, height = 0;
  GLclampd depth_near = 0.0, depth_far = 1.0;
};

struct ColorBufferState {
  glm::vec4 clear_color{0.0f};
  // glDrawBuffer's argument as given (§ 4.2.1; Mesa reports GL_BACK of a single-buffered
  // context as GL_BACK although it draws into the front). GL_NONE writes no colour.
  GLenum draw_buffer = GL_FRONT;
};

struct DepthBufferState {
  GLenum func = GL_LESS;
  bool write_mask = true;
  GLclampd clear = 1.0;
};

struct PolygonState {
  GLenum cull_face = GL_BACK;
  GLenum front_face = GL_CCW;
  GLenum front_mode = GL_FILL;
  GLenum back_mode = GL_FILL;
  GLfloat offset_factor = 0.0f;
  GLfloat offset_units = 0.0f;
  std::array<GLubyte, 128> stipple;  // 32 rows of 32 bits, bottom row first, MSB leftmost
  PolygonState() { stipple.fill(0xFF); }

  // The modes faces are drawn in once culling is applied: a culled face takes the other
  // face's mode (Mesa's st_atom_rasterizer), so a culled GL_LINE face does not bring in
  // Mesa's draw module (its unfilled stage, its q1-q3 quad split, its offset stage).
  struct DrawnModes {
    GLenum front, back;
  };
  DrawnModes drawn_modes(bool cull_enabled) const {
    const bool cull_front = cull_enabled && (cull_face == GL_FRONT || cull_face == GL_FRONT_AND_BACK);
    const bool cull_back = cull_enabled && (cull_face == GL_BACK || cull_face == GL_FRONT_AND_BACK);
    const GLenum front = cull_front ? back_mode : front_mode;
    return {front, cull_back ? front : back_mode};
  }
};

struct PointState {
  GLfloat size = 1.0f;
  GLfloat size_min = 0.0f;
  GLfloat size_max = kMaxPointSize;
  GLfloat fade_threshold = 1.0f;
  glm::vec3 distance_attenuation{1.0f, 0.0f, 0.0f};
};

struct LineState {
  GLfloat width = 1.0f;
  GLint stipple_repeat = 1;
  GLushort stipple_pattern = 0xFFFF;
};

struct ScissorState {
  GLint x = 0, y = 0;
  GLsizei width = 0, height = 0;
};

struct PixelStoreState {
  GLint alignment = 4;
  GLint row_length = 0;
  GLint skip_pixels = 0;
  GLint skip_rows = 0;
  GLint image_height = 0;
  GLint skip_images = 0;
  bool swap_bytes = false;
  bool lsb_first = false;
};

struct HintState {
  GLenum perspective_correction = GL_DONT_CARE;
  GLenum point_smooth = GL_DONT_CARE;
  GLenum line_smooth = GL_DONT_CARE;
  GLenum polygon_smooth = GL_DONT_CARE;
  GLenum fog = GL_DONT_CARE;
  GLenum generate_mipmap = GL_DONT_CARE;
  GLenum texture_compression = GL_DONT_CARE;
};

// glSampleCoverage (GL 1.5 § 4.1.3, table 6.16): the value clamped to [0, 1].
struct MultisampleState {
  GLfloat coverage_value = 1.0f;
  bool coverage_invert = false;
};

// Fog (GL 1.5 § 3.10, table 6.14).
struct FogState {
  GLenum mode = GL_EXP;
  GLfloat density = 1.0f, start = 0.0f, end = 1.0f;
  GLfloat index = 0.0f;
  glm::vec4 color{0.0f};  // clamped to [0, 1] when specified
  GLenum coord_src = GL_FRAGMENT_DEPTH;
};

// The current raster position (GL 1.5 § 2.13): window coordinates with the clip w, and
// the attributes glRasterPos / glWindowPos computed for it.
struct RasterPosState {
  glm::vec4 position{0.0f, 0.0f, 0.0f, 1.0f};
  bool valid = true;
  GLfloat distance = 0.0f;
  glm::vec4 color{1.0f};
  glm::vec4 secondary_color{0.0f, 0.0f, 0.0f, 1.0f};
  std::array<glm::vec4, kMaxTextureUnits> texcoord = [] {
    std::array<glm::vec4, kMaxTextureUnits> t;
    t.fill(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    return t;
  }();
  GLfloat index = 1.0f;
};

// The state derived from the rest at validation (pipeline/validate.hpp).
struct DerivedState;
struct DerivedStateDeleter {
  void operator()(DerivedState* d) const;
};

// Mesa's immediate-mode vertex format (vbo_exec_api.c), as far as it decides whether a
// draw's colours are varyings (VertexBatch::color_varies): glColor adds the colour to
// the format inside glBegin/glEnd and outside it; glBegin drops a format that has
// attributes but no position yet; a flush of stored vertices (a state change after
// glEnd, an array draw: FLUSH_VERTICES) drops it; a colour added outside glBegin/glEnd
// while more than 8 vertices are stored drops the rest of the format first
// (vbo_exec_wrap_upgrade_vertex's heuristic).
struct ImmediateFormat {
  bool position = false, color = false, secondary = false;
  bool stored = false;                 // vertices stored since the last flush (FLUSH_STORED_VERTICES)
  std::size_t stored_vertices = 0;     // how many, since the last flush or format change
  std::size_t pair_start = 0;          // the batch's size at the current glBegin
  void reset() { *this = ImmediateFormat{}; }
};

struct CurrentState {
  glm::vec4 color{1.0f};
  glm::vec4 secondary_color{0.0f, 0.0f, 0.0f, 0.0f};
  GLfloat fog_coord = 0.0f;
  GLfloat index = 1.0f;  // glIndex: kept, unused by an RGBA context
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  // Per texture unit (glMultiTexCoord).
  std::array<glm::vec4, kMaxTextureUnits> texcoord = [] {
    std::array<glm::vec4, kMaxTextureUnits> t;
    t.fill(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    return t;
  }();
  RasterPosState raster;  // in GL_CURRENT_BIT with the rest
  std::uint8_t edge_flag = 1;  // a byte, not bool: the list compiler marks it unset (lists/compiler.hpp)
};

struct Context {
  // Defined with the context API (api/context.cpp), above the back end whose tile bins
  // the context owns: this header names only their type.
  explicit Context(const SurfaceConfig& config);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  SurfaceConfig config;
  void* handle = nullptr;  // the MGLcontext (context API object) that owns this context
  Framebuffer framebuffer;
  // Before `bins`: binned draws hold the active query's counter, so the objects outlive them.
  QueryState queries;
  // Deferred rendering into `framebuffer` (src/backend): anything that reads or rebinds
  // the framebuffer calls bins.flush() first.
  std::unique_ptr<backend::TileBins> own_bins;
  backend::TileBins& bins;
  bool ever_current = false;  // the first MakeCurrent sets the viewport to the drawable

  GLenum error = GL_NO_ERROR;

  Capabilities enabled;
  TransformState transform;
  ViewportState viewport;
  ColorBufferState color_buffer;
  BlendState blend;
  DepthBufferState depth;
  AlphaTestState alpha_test;
  StencilState stencil;
  LogicOpState logic_op;
  ColorIndexState color_index;
  AccumBufferState accum;
  PolygonState polygon;
  PointState point;
  LineState line;
  FogState fog;
  MultisampleState multisample;
  ScissorState scissor;
  LightingState lighting;
  TextureState texture;
  CurrentState current;
  PixelStoreState pack, unpack;
  PixelTransferState pixel;
  PixelMaps pixel_maps;
  GLenum read_buffer = GL_FRONT;  // glReadBuffer's argument as given (GL_PIXEL_MODE_BIT)
  HintState hints;
  ClientArrayState arrays;   // client state (glPushClientAttrib)
  BufferObjectTable buffers;  // buffer object names and stores
  ListState lists;
  AttribStacks attrib_stack;
  RenderModeState render_mode;  // selection and feedback (§ 5.2, 5.3)
  EvalState eval;               // evaluators (§ 5.1)

  GLenum begin_mode = kOutsideBeginEnd;
  VertexBatch batch;
  std::vector<GLuint> element_indices;  // glDrawElements scratch, reused
  // Outside glBegin/glEnd: `batch` holds vertices not drawn yet (api/entry.hpp).
  bool batch_pending = false;
  ImmediateFormat immediate_format;
  // The colours the draw being validated reads as constants (bit 0 primary, bit 1
  // secondary: VertexBatch::color_varies), which setup interpolates flat.
  unsigned uniform_colors = 0;

  // The attribute groups changed since the last validation (state/dirty.hpp), and what
  // validation derived from them, made at the first draw.
  std::uint32_t dirty = dirty::kAll;
  std::unique_ptr<DerivedState, DerivedStateDeleter> derived;

  // The pixels of line stipple pattern consumed since the last restart (§ 3.4.2). It
  // outlives a draw, as the counter of Mesa's stipple stage does (draw_pipe_stipple.c):
  // a strip whose first segment is clipped away continues the last stippled line's
  // pattern (setup/line.cpp).
  float line_stipple_counter = 0.0f;

  bool inside_begin_end() const { return begin_mode != kOutsideBeginEnd; }
  MatrixStack& current_matrix_stack();
};

// The calling thread's current context, or null. Every GL call reads it, so the read is
// inline: one %fs-relative load (initial-exec, state/context.cpp), no call.
namespace detail {
[[gnu::tls_model("initial-exec")]] extern constinit thread_local Context* t_current;
}
inline Context* current_context() { return detail::t_current; }
void set_current_context(Context* ctx);

}  // namespace mgl
