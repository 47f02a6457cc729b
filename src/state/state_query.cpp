#include "state/state_query.hpp"

#include "state/context.hpp"
#include "state/eval_state.hpp"

namespace mgl {

namespace {

void matrix(StateValue& out, const glm::mat4& m, bool transpose) {
  out.kind = StateValue::Kind::Float;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.push(transpose ? m[r][c] : m[c][r]);
}

void values(StateValue& out, StateValue::Kind kind, std::initializer_list<double> list) {
  out.kind = kind;
  for (double x : list) out.push(x);
}

double buffer_name(const std::shared_ptr<BufferObject>& b) { return b ? double(b->name) : 0.0; }

// Vertex-array state (table 6.8): true if `pname` is one of it.
bool query_array_state(const ClientArrayState& a, GLenum pname, StateValue& out) {
  using K = StateValue::Kind;
  const ClientArray* array = nullptr;
  enum class Field { size, type, stride, buffer } field{};
  switch (pname) {
#define MGL_ARRAY_FIELD(NAME, FIELD, ARRAY) \
  case NAME: array = &(ARRAY); field = Field::FIELD; break;
    MGL_ARRAY_FIELD(GL_VERTEX_ARRAY_SIZE, size, a.vertex)
    MGL_ARRAY_FIELD(GL_VERTEX_ARRAY_TYPE, type, a.vertex)
    MGL_ARRAY_FIELD(GL_VERTEX_ARRAY_STRIDE, stride, a.vertex)
    MGL_ARRAY_FIELD(GL_VERTEX_ARRAY_BUFFER_BINDING, buffer, a.vertex)
    MGL_ARRAY_FIELD(GL_NORMAL_ARRAY_TYPE, type, a.normal)
    MGL_ARRAY_FIELD(GL_NORMAL_ARRAY_STRIDE, stride, a.normal)
    MGL_ARRAY_FIELD(GL_NORMAL_ARRAY_BUFFER_BINDING, buffer, a.normal)
    MGL_ARRAY_FIELD(GL_COLOR_ARRAY_SIZE, size, a.color)
    MGL_ARRAY_FIELD(GL_COLOR_ARRAY_TYPE, type, a.color)
    MGL_ARRAY_FIELD(GL_COLOR_ARRAY_STRIDE, stride, a.color)
    MGL_ARRAY_FIELD(GL_COLOR_ARRAY_BUFFER_BINDING, buffer, a.color)
    MGL_ARRAY_FIELD(GL_SECONDARY_COLOR_ARRAY_SIZE, size, a.secondary_color)
    MGL_ARRAY_FIELD(GL_SECONDARY_COLOR_ARRAY_TYPE, type, a.secondary_color)
    MGL_ARRAY_FIELD(GL_SECONDARY_COLOR_ARRAY_STRIDE, stride, a.secondary_color)
    MGL_ARRAY_FIELD(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, buffer, a.secondary_color)
    MGL_ARRAY_FIELD(GL_INDEX_ARRAY_TYPE, type, a.index)
    MGL_ARRAY_FIELD(GL_INDEX_ARRAY_STRIDE, stride, a.index)
    MGL_ARRAY_FIELD(GL_INDEX_ARRAY_BUFFER_BINDING, buffer, a.index)
    MGL_ARRAY_FIELD(GL_FOG_COORD_ARRAY_TYPE, type, a.fog_coord)
    MGL_ARRAY_FIELD(GL_FOG_COORD_ARRAY_STRIDE, stride, a.fog_coord)
    MGL_ARRAY_FIELD(GL_FOG_COORD_ARRAY_BUFFER_BINDING, buffer, a.fog_coord)
    MGL_ARRAY_FIELD(GL_EDGE_FLAG_ARRAY_STRIDE, stride, a.edge_flag)
    MGL_ARRAY_FIELD(GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, buffer, a.edge_flag)
    MGL_ARRAY_FIELD(GL_TEXTURE_COORD_ARRAY_SIZE, size, a.active_texcoord())
    MGL_ARRAY_FIELD(GL_TEXTURE_COORD_ARRAY_TYPE, type, a.active_texcoord())
    MGL_ARRAY_FIELD(GL_TEXTURE_COORD_ARRAY_STRIDE, stride, a.active_texcoord())
    MGL_ARRAY_FIELD(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, buffer, a.active_texcoord())
#undef MGL_ARRAY_FIELD
    case GL_VERTEX_ARRAY:
    case GL_NORMAL_ARRAY:
    case GL_COLOR_ARRAY:
    case GL_SECONDARY_COLOR_ARRAY:
    case GL_INDEX_ARRAY:
    case GL_FOG_COORD_ARRAY:
    case GL_EDGE_FLAG_ARRAY:
    case GL_TEXTURE_COORD_ARRAY:
      values(out, K::Boolean, {a.array_for_capability(pname)->enabled ? 1.0 : 0.0});
      return true;
    case GL_CLIENT_ACTIVE_TEXTURE: values(out, K::Integer, {double(a.client_active_texture)}); return true;
    case GL_ARRAY_BUFFER_BINDING: values(out, K::Integer, {buffer_name(a.array_buffer)}); return true;
    case GL_ELEMENT_ARRAY_BUFFER_BINDING: values(out, K::Integer, {buffer_name(a.element_array_buffer)}); return true;
    case GL_ARRAY_ELEMENT_LOCK_FIRST_EXT: values(out, K::Integer, {double(a.lock_first)}); return true;
    case GL_ARRAY_ELEMENT_LOCK_COUNT_EXT: values(out, K::Integer, {double(a.lock_count)}); return true;
    // GL_EXT_vertex_array (advertised): its glXxxPointerEXT take a count that neither
    // Mesa nor miniGL keeps; Mesa 22.3 answers 0 for every count.
    case GL_VERTEX_ARRAY_COUNT_EXT:
    case GL_NORMAL_ARRAY_COUNT_EXT:
    case GL_COLOR_ARRAY_COUNT_EXT:
    case GL_INDEX_ARRAY_COUNT_EXT:
    case GL_TEXTURE_COORD_ARRAY_COUNT_EXT:
    case GL_EDGE_FLAG_ARRAY_COUNT_EXT: values(out, K::Integer, {0.0}); return true;
    default: return false;
  }
  switch (field) {
    case Field::size: values(out, K::Integer, {double(array->size)}); break;
    case Field::type: values(out, K::Integer, {double(array->type)}); break;
    case Field::stride: values(out, K::Integer, {double(array->stride)}); break;
    case Field::buffer: values(out, K::Integer, {buffer_name(array->buffer)}); break;
  }
  return true;
}

}  // namespace

bool query_state(Context& ctx, GLenum pname, StateValue& out) {
  using K = StateValue::Kind;
  out = StateValue{};
  if (Capabilities::index(pname)) {
    values(out, K::Boolean, {ctx.enabled[pname] ? 1.0 : 0.0});
    return true;
  }
  if (query_array_state(ctx.arrays, pname, out)) return true;
  if (query_texture_state(ctx, pname, out)) return true;
  const Framebuffer& fb = ctx.framebuffer;
  const TransformState& t = ctx.transform;
  switch (pname) {
    // Transformation state (table 6.6).
    case GL_MATRIX_MODE: values(out, K::Integer, {double(t.matrix_mode)}); return true;
    case GL_MODELVIEW_MATRIX: matrix(out, t.modelview.top(), false); return true;
    case GL_PROJECTION_MATRIX: matrix(out, t.projection.top(), false); return true;
    case GL_TEXTURE_MATRIX: matrix(out, t.texture[ctx.texture.active].top(), false); return true;
    case GL_TRANSPOSE_MODELVIEW_MATRIX: matrix(out, t.modelview.top(), true); return true;
    case GL_TRANSPOSE_PROJECTION_MATRIX: matrix(out, t.projection.top(), true); return true;
    case GL_TRANSPOSE_TEXTURE_MATRIX: matrix(out, t.texture[ctx.texture.active].top(), true); return true;
    case GL_MODELVIEW_STACK_DEPTH: values(out, K::Integer, {double(t.modelview.depth())}); return true;
    case GL_PROJECTION_STACK_DEPTH: values(out, K::Integer, {double(t.projection.depth())}); return true;
    case GL_TEXTURE_STACK_DEPTH: values(out, K::Integer, {double(t.texture[ctx.texture.active].depth())}); return true;
    case GL_VIEWPORT:
      values(out, K::Integer,
             {double(ctx.viewport.x), double(ctx.viewport.y), double(ctx.viewport.width), double(ctx.viewport.height)});
      return true;
    case GL_DEPTH_RANGE: values(out, K::Normalized, {ctx.viewport.depth_near, ctx.viewport.depth_far}); return true;

    // Current values (table 6.5).
    case GL_CURRENT_COLOR: {
      const glm::vec4& c = ctx.current.color;
      values(out, K::Normalized, {c.r, c.g, c.b, c.a});
      return true;
    }
    case GL_CURRENT_NORMAL: {
      const glm::vec3& n = ctx.current.normal;
      values(out, K::Normalized, {n.x, n.y, n.z});
      return true;
    }
    case GL_EDGE_FLAG: values(out, K::Boolean, {ctx.current.edge_flag ? 1.0 : 0.0}); return true;
    case GL_CURRENT_TEXTURE_COORDS: {
      const glm::vec4& t = ctx.current.texcoord[ctx.texture.active];
      values(out, K::Float, {t.s, t.t, t.p, t.q});
      return true;
    }
    case GL_CURRENT_RASTER_POSITION: {
      const glm::vec4& r = ctx.current.raster.position;
      values(out, K::Float, {r.x, r.y, r.z, r.w});
      return true;
    }
    case GL_CURRENT_RASTER_POSITION_VALID: values(out, K::Boolean, {ctx.current.raster.valid ? 1.0 : 0.0}); return true;
    case GL_CURRENT_RASTER_DISTANCE: values(out, K::Float, {ctx.current.raster.distance}); return true;
    case GL_CURRENT_RASTER_INDEX: values(out, K::Float, {ctx.current.raster.index}); return true;
    case GL_CURRENT_RASTER_COLOR: {
      const glm::vec4& c = ctx.current.raster.color;
      values(out, K::Normalized, {c.r, c.g, c.b, c.a});
      return true;
    }
    // GL 2.1's GL_CURRENT_RASTER_SECONDARY_COLOR, which Mesa answers in every context.
    case 0x845F: {
      const glm::vec4& c = ctx.current.raster.secondary_color;
      values(out, K::Normalized, {c.r, c.g, c.b, c.a});
      return true;
    }
    case GL_CURRENT_RASTER_TEXTURE_COORDS: {
      const glm::vec4& t = ctx.current.raster.texcoord[ctx.texture.active];
      values(out, K::Float, {t.s, t.t, t.p, t.q});
      return true;
    }
    case GL_CURRENT_FOG_COORD: values(out, K::Float, {ctx.current.fog_coord}); return true;

    // Display lists (table 6.30) and the attribute stacks (table 6.31).
    case GL_LIST_BASE: values(out, K::Integer, {double(ctx.lists.base)}); return true;
    // Mesa reports the list and mode being compiled, 0 otherwise.
    case GL_LIST_INDEX: values(out, K::Integer, {double(ctx.lists.building ? ctx.lists.index : 0)}); return true;
    case GL_LIST_MODE: values(out, K::Integer, {double(ctx.lists.building ? ctx.lists.mode : 0)}); return true;
    case GL_MAX_LIST_NESTING: values(out, K::Integer, {double(kMaxListNesting)}); return true;
    case GL_ATTRIB_STACK_DEPTH: values(out, K::Integer, {double(ctx.attrib_stack.server.size())}); return true;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: values(out, K::Integer, {double(ctx.attrib_stack.client.size())}); return true;
    case GL_MAX_ATTRIB_STACK_DEPTH: values(out, K::Integer, {double(kMaxAttribStackDepth)}); return true;
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: values(out, K::Integer, {double(kMaxClientAttribStackDepth)}); return true;
    case GL_CURRENT_SECONDARY_COLOR: {
      const glm::vec4& c = ctx.current.secondary_color;
      values(out, K::Normalized, {c.r, c.g, c.b, c.a});
      return true;
    }

    // Lighting (tables 6.9-6.10; lights and materials have their own queries).
    case GL_LIGHT_MODEL_AMBIENT: {
      const glm::vec4& c = ctx.lighting.model_ambient;
      values(out, K::Normalized, {c.r, c.g, c.b, c.a});
      return true;
    }
    case GL_LIGHT_MODEL_LOCAL_VIEWER: values(out, K::Boolean, {ctx.lighting.local_viewer ? 1.0 : 0.0}); return true;
    case GL_LIGHT_MODEL_TWO_SIDE: values(out, K::Boolean, {ctx.lighting.two_side ? 1.0 : 0.0}); return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL: values(out, K::Integer, {double(ctx.lighting.color_control)}); return true;
    case GL_COLOR_MATERIAL_FACE: values(out, K::Integer, {double(ctx.lighting.color_material_face)}); return true;
    case GL_COLOR_MATERIAL_PARAMETER: values(out, K::Integer, {double(ctx.lighting.color_material_mode)}); return true;

    // Render modes (table 6.29).
    case GL_RENDER_MODE: values(out, K::Integer, {double(ctx.render_mode.mode)}); return true;
    case GL_NAME_STACK_DEPTH: values(out, K::Integer, {double(ctx.render_mode.select.depth)}); return true;
    case GL_MAX_NAME_STACK_DEPTH: values(out, K::Integer, {double(kMaxNameStackDepth)}); return true;
    case GL_SELECTION_BUFFER_SIZE: values(out, K::Integer, {double(ctx.render_mode.select.size)}); return true;
    case GL_FEEDBACK_BUFFER_SIZE: values(out, K::Integer, {double(ctx.render_mode.feedback.size)}); return true;
    case GL_FEEDBACK_BUFFER_TYPE: values(out, K::Integer, {double(ctx.render_mode.feedback.type)}); return true;

    // Evaluator grids (table 6.25).
    case GL_MAP1_GRID_DOMAIN: values(out, K::Float, {ctx.eval.grids.u1_1, ctx.eval.grids.u2_1}); return true;
    case GL_MAP1_GRID_SEGMENTS: values(out, K::Integer, {double(ctx.eval.grids.un1)}); return true;
    case GL_MAP2_GRID_DOMAIN: {
      const MapGrids& g = ctx.eval.grids;
      values(out, K::Float, {g.u1_2, g.u2_2, g.v1_2, g.v2_2});
      return true;
    }
    case GL_MAP2_GRID_SEGMENTS:
      values(out, K::Integer, {double(ctx.eval.grids.un2), double(ctx.eval.grids.vn2)});
      return true;
    case GL_MAX_EVAL_ORDER: values(out, K::Integer, {double(eval::kMaxOrder)}); return true;

    // Rasterization (tables 6.11-6.12).
    case GL_CULL_FACE_MODE: values(out, K::Integer, {double(ctx.polygon.cull_face)}); return true;
    case GL_FRONT_FACE: values(out, K::Integer, {double(ctx.polygon.front_face)}); return true;
    case GL_POLYGON_MODE:
      values(out, K::Integer, {double(ctx.polygon.front_mode), double(ctx.polygon.back_mode)});
      return true;
    case GL_POINT_SIZE: values(out, K::Float, {ctx.point.size}); return true;
    case GL_POINT_SIZE_MIN: values(out, K::Float, {ctx.point.size_min}); return true;
    case GL_POINT_SIZE_MAX: values(out, K::Float, {ctx.point.size_max}); return true;
    case GL_POINT_FADE_THRESHOLD_SIZE: values(out, K::Float, {ctx.point.fade_threshold}); return true;
    case GL_POINT_DISTANCE_ATTENUATION: {
      const glm::vec3& a = ctx.point.distance_attenuation;
      values(out, K::Float, {a.x, a.y, a.z});
      return true;
    }
    case GL_LINE_WIDTH: values(out, K::Float, {ctx.line.width}); return true;
    // Fog (table 6.14).
    case GL_FOG_MODE: values(out, K::Integer, {double(ctx.fog.mode)}); return true;
    case GL_FOG_DENSITY: values(out, K::Float, {ctx.fog.density}); return true;
    case GL_FOG_START: values(out, K::Float, {ctx.fog.start}); return true;
    case GL_FOG_END: values(out, K::Float, {ctx.fog.end}); return true;
    case GL_FOG_INDEX: values(out, K::Float, {ctx.fog.index}); return true;
    case GL_FOG_COORD_SRC: values(out, K::Integer, {double(ctx.fog.coord_src)}); return true;
    case GL_FOG_COLOR: {
      const glm::vec4& c = ctx.fog.color;
      values(out, K::Normalized, {c.r, c.g, c.b, c.a});
      return true;
    }
    case GL_LINE_STIPPLE_PATTERN: values(out, K::Integer, {double(ctx.line.stipple_pattern)}); return true;
    case GL_LINE_STIPPLE_REPEAT: values(out, K::Integer, {double(ctx.line.stipple_repeat)}); return true;
    case GL_POLYGON_OFFSET_FACTOR: values(out, K::Float, {ctx.polygon.offset_factor}); return true;
    case GL_POLYGON_OFFSET_UNITS: values(out, K::Float, {ctx.polygon.offset_units}); return true;
    case GL_SCISSOR_BOX:
      values(out, K::Integer,
             {double(ctx.scissor.x), double(ctx.scissor.y), double(ctx.scissor.width), double(ctx.scissor.height)});
      return true;
    case GL_SHADE_MODEL: values(out, K::Integer, {double(ctx.lighting.shade_model)}); return true;

    // Pixel operations and framebuffer control (tables 6.17-6.18).
    case GL_DEPTH_FUNC: values(out, K::Integer, {double(ctx.depth.func)}); return true;
    case GL_BLEND_SRC:
    case GL_BLEND_SRC_RGB: values(out, K::Integer, {double(ctx.blend.src_rgb)}); return true;
    case GL_BLEND_DST:
    case GL_BLEND_DST_RGB: values(out, K::Integer, {double(ctx.blend.dst_rgb)}); return true;
    case GL_BLEND_SRC_ALPHA: values(out, K::Integer, {double(ctx.blend.src_alpha)}); return true;
    case GL_BLEND_DST_ALPHA: values(out, K::Integer, {double(ctx.blend.dst_alpha)}); return true;
    case GL_BLEND_EQUATION:  // == GL_BLEND_EQUATION_RGB_EXT
      values(out, K::Integer, {double(ctx.blend.equation_rgb)});
      return true;
    case GL_BLEND_EQUATION_ALPHA_EXT: values(out, K::Integer, {double(ctx.blend.equation_alpha)}); return true;
    case GL_BLEND_COLOR: {
      const glm::vec4& c = ctx.blend.color;
      values(out, K::Normalized, {c.r, c.g, c.b, c.a});
      return true;
    }
    case GL_COLOR_WRITEMASK: {
      const auto& m = ctx.blend.color_mask;
      values(out, K::Boolean, {double(m[0]), double(m[1]), double(m[2]), double(m[3])});
      return true;
    }
    case GL_ACCUM_CLEAR_VALUE: {
      const glm::vec4& c = ctx.accum.clear;
      values(out, K::Normalized, {c.r, c.g, c.b, c.a});
      return true;
    }
    case GL_ALPHA_TEST_FUNC: values(out, K::Integer, {double(ctx.alpha_test.func)}); return true;
    case GL_ALPHA_TEST_REF: values(out, K::Normalized, {ctx.alpha_test.ref}); return true;
    // The reference as the test uses it: clamped to the buffer's stencil range (Mesa's
    // _mesa_get_stencil_ref); the masks as given.
    case GL_STENCIL_FUNC: values(out, K::Integer, {double(ctx.stencil.func)}); return true;
    case GL_STENCIL_REF: {
      const GLint max = (1 << ctx.config.stencil_bits) - 1;
      values(out, K::Integer, {double(std::clamp(ctx.stencil.ref, 0, max))});
      return true;
    }
    // Masks are unsigned: glGetIntegerv clamps them to INT_MAX as Mesa's TYPE_UINT does.
    case GL_STENCIL_VALUE_MASK: values(out, K::Float, {double(ctx.stencil.value_mask)}); return true;
    case GL_STENCIL_FAIL: values(out, K::Integer, {double(ctx.stencil.fail)}); return true;
    case GL_STENCIL_PASS_DEPTH_FAIL: values(out, K::Integer, {double(ctx.stencil.zfail)}); return true;
    case GL_STENCIL_PASS_DEPTH_PASS: values(out, K::Integer, {double(ctx.stencil.zpass)}); return true;
    case GL_STENCIL_WRITEMASK: values(out, K::Float, {double(ctx.stencil.write_mask)}); return true;
    case GL_STENCIL_CLEAR_VALUE: values(out, K::Integer, {double(ctx.stencil.clear)}); return true;
    case GL_LOGIC_OP_MODE: values(out, K::Integer, {double(ctx.logic_op.op)}); return true;
    case GL_INDEX_WRITEMASK: values(out, K::Integer, {double(GLint(ctx.color_index.write_mask))}); return true;
    case GL_INDEX_CLEAR_VALUE: values(out, K::Integer, {double(GLint(ctx.color_index.clear))}); return true;
    case GL_CURRENT_INDEX: values(out, K::Float, {ctx.current.index}); return true;
    case GL_DEPTH_WRITEMASK: values(out, K::Boolean, {ctx.depth.write_mask ? 1.0 : 0.0}); return true;
    case GL_DEPTH_CLEAR_VALUE: values(out, K::Normalized, {ctx.depth.clear}); return true;
    case GL_DRAW_BUFFER: values(out, K::Integer, {double(ctx.color_buffer.draw_buffer)}); return true;
    case GL_READ_BUFFER: values(out, K::Integer, {double(ctx.read_buffer)}); return true;
    case GL_COLOR_CLEAR_VALUE: {
      const glm::vec4& c = ctx.color_buffer.clear_color;
      values(out, K::Normalized, {c.r, c.g, c.b, c.a});
      return true;
    }

    // Pixel store (table 6.20).
    case GL_PACK_ALIGNMENT: values(out, K::Integer, {double(ctx.pack.alignment)}); return true;
    case GL_PACK_ROW_LENGTH: values(out, K::Integer, {double(ctx.pack.row_length)}); return true;
    case GL_PACK_SKIP_PIXELS: values(out, K::Integer, {double(ctx.pack.skip_pixels)}); return true;
    case GL_PACK_SKIP_ROWS: values(out, K::Integer, {double(ctx.pack.skip_rows)}); return true;
    case GL_PACK_IMAGE_HEIGHT: values(out, K::Integer, {double(ctx.pack.image_height)}); return true;
    case GL_PACK_SKIP_IMAGES: values(out, K::Integer, {double(ctx.pack.skip_images)}); return true;
    case GL_PACK_SWAP_BYTES: values(out, K::Boolean, {ctx.pack.swap_bytes ? 1.0 : 0.0}); return true;
    case GL_PACK_LSB_FIRST: values(out, K::Boolean, {ctx.pack.lsb_first ? 1.0 : 0.0}); return true;
    case GL_UNPACK_ALIGNMENT: values(out, K::Integer, {double(ctx.unpack.alignment)}); return true;
    case GL_UNPACK_ROW_LENGTH: values(out, K::Integer, {double(ctx.unpack.row_length)}); return true;
    case GL_UNPACK_SKIP_PIXELS: values(out, K::Integer, {double(ctx.unpack.skip_pixels)}); return true;
    case GL_UNPACK_SKIP_ROWS: values(out, K::Integer, {double(ctx.unpack.skip_rows)}); return true;
    case GL_UNPACK_IMAGE_HEIGHT: values(out, K::Integer, {double(ctx.unpack.image_height)}); return true;
    case GL_UNPACK_SKIP_IMAGES: values(out, K::Integer, {double(ctx.unpack.skip_images)}); return true;
    case GL_UNPACK_SWAP_BYTES: values(out, K::Boolean, {ctx.unpack.swap_bytes ? 1.0 : 0.0}); return true;
    case GL_UNPACK_LSB_FIRST: values(out, K::Boolean, {ctx.unpack.lsb_first ? 1.0 : 0.0}); return true;

    // Pixel transfer and zoom (tables 6.17-6.18), the pixel maps' sizes.
    case GL_MAP_COLOR: values(out, K::Boolean, {ctx.pixel.map_color ? 1.0 : 0.0}); return true;
    case GL_MAP_STENCIL: values(out, K::Boolean, {ctx.pixel.map_stencil ? 1.0 : 0.0}); return true;
    case GL_INDEX_SHIFT: values(out, K::Integer, {double(ctx.pixel.index_shift)}); return true;
    case GL_INDEX_OFFSET: values(out, K::Integer, {double(ctx.pixel.index_offset)}); return true;
    case GL_RED_SCALE: values(out, K::Float, {ctx.pixel.scale[0]}); return true;
    case GL_GREEN_SCALE: values(out, K::Float, {ctx.pixel.scale[1]}); return true;
    case GL_BLUE_SCALE: values(out, K::Float, {ctx.pixel.scale[2]}); return true;
    case GL_ALPHA_SCALE: values(out, K::Float, {ctx.pixel.scale[3]}); return true;
    case GL_RED_BIAS: values(out, K::Float, {ctx.pixel.bias[0]}); return true;
    case GL_GREEN_BIAS: values(out, K::Float, {ctx.pixel.bias[1]}); return true;
    case GL_BLUE_BIAS: values(out, K::Float, {ctx.pixel.bias[2]}); return true;
    case GL_ALPHA_BIAS: values(out, K::Float, {ctx.pixel.bias[3]}); return true;
    case GL_DEPTH_SCALE: values(out, K::Float, {ctx.pixel.depth_scale}); return true;
    case GL_DEPTH_BIAS: values(out, K::Float, {ctx.pixel.depth_bias}); return true;
    case GL_ZOOM_X: values(out, K::Float, {ctx.pixel.zoom_x}); return true;
    case GL_ZOOM_Y: values(out, K::Float, {ctx.pixel.zoom_y}); return true;
    case GL_PIXEL_MAP_I_TO_I_SIZE: case GL_PIXEL_MAP_S_TO_S_SIZE: case GL_PIXEL_MAP_I_TO_R_SIZE:
    case GL_PIXEL_MAP_I_TO_G_SIZE: case GL_PIXEL_MAP_I_TO_B_SIZE: case GL_PIXEL_MAP_I_TO_A_SIZE:
    case GL_PIXEL_MAP_R_TO_R_SIZE: case GL_PIXEL_MAP_G_TO_G_SIZE: case GL_PIXEL_MAP_B_TO_B_SIZE:
    case GL_PIXEL_MAP_A_TO_A_SIZE:
      values(out, K::Integer, {double(ctx.pixel_maps[GLenum(GL_PIXEL_MAP_I_TO_I + (pname - GL_PIXEL_MAP_I_TO_I_SIZE))].size)});
      return true;
    case GL_MAX_PIXEL_MAP_TABLE: values(out, K::Integer, {double(kMaxPixelMapTable)}); return true;

    // Hints (table 6.28).
    case GL_PERSPECTIVE_CORRECTION_HINT: values(out, K::Integer, {double(ctx.hints.perspective_correction)}); return true;
    case GL_POINT_SMOOTH_HINT: values(out, K::Integer, {double(ctx.hints.point_smooth)}); return true;
    case GL_LINE_SMOOTH_HINT: values(out, K::Integer, {double(ctx.hints.line_smooth)}); return true;
    case GL_POLYGON_SMOOTH_HINT: values(out, K::Integer, {double(ctx.hints.polygon_smooth)}); return true;
    case GL_FOG_HINT: values(out, K::Integer, {double(ctx.hints.fog)}); return true;
    case GL_GENERATE_MIPMAP_HINT: values(out, K::Integer, {double(ctx.hints.generate_mipmap)}); return true;
    case GL_TEXTURE_COMPRESSION_HINT: values(out, K::Integer, {double(ctx.hints.texture_compression)}); return true;

    // Implementation limits and framebuffer-dependent values (tables 6.31-6.33).
    case GL_MAX_MODELVIEW_STACK_DEPTH: values(out, K::Integer, {double(kMaxModelviewStackDepth)}); return true;
    case GL_MAX_PROJECTION_STACK_DEPTH: values(out, K::Integer, {double(kMaxProjectionStackDepth)}); return true;
    case GL_MAX_TEXTURE_STACK_DEPTH: values(out, K::Integer, {double(kMaxTextureStackDepth)}); return true;
    case GL_MAX_VIEWPORT_DIMS: values(out, K::Integer, {double(kMaxViewportDim), double(kMaxViewportDim)}); return true;
    case GL_MAX_CLIP_PLANES: values(out, K::Integer, {double(kMaxClipPlanes)}); return true;
    case GL_MAX_TEXTURE_UNITS: values(out, K::Integer, {double(kMaxTextureUnits)}); return true;
    // Recommended glDrawRangeElements limits (§ 2.8); miniGL has no hard limit. Mesa's figures.
    case GL_MAX_ELEMENTS_VERTICES:
    case GL_MAX_ELEMENTS_INDICES: values(out, K::Integer, {3000.0}); return true;
    case GL_MAX_LIGHTS: values(out, K::Integer, {double(kMaxLights)}); return true;
    case GL_POINT_SIZE_RANGE:
    case GL_ALIASED_POINT_SIZE_RANGE: values(out, K::Float, {1.0, kMaxPointSize}); return true;
    case GL_POINT_SIZE_GRANULARITY: values(out, K::Float, {0.1f}); return true;
    case GL_LINE_WIDTH_RANGE:
    case GL_ALIASED_LINE_WIDTH_RANGE: values(out, K::Float, {1.0, kMaxLineWidth}); return true;
    case GL_LINE_WIDTH_GRANULARITY: values(out, K::Float, {0.1f}); return true;
    case GL_SUBPIXEL_BITS: values(out, K::Integer, {8.0}); return true;
    case GL_AUX_BUFFERS: values(out, K::Integer, {0.0}); return true;
    // Single-sample buffers (GL 1.5 § 3.2.1); the coverage state of table 6.16.
    case GL_SAMPLE_BUFFERS:
    case GL_SAMPLES: values(out, K::Integer, {0.0}); return true;
    case GL_SAMPLE_COVERAGE_VALUE: values(out, K::Float, {ctx.multisample.coverage_value}); return true;
    case GL_SAMPLE_COVERAGE_INVERT: values(out, K::Boolean, {ctx.multisample.coverage_invert ? 1.0 : 0.0}); return true;
    case GL_RGBA_MODE: values(out, K::Boolean, {1.0}); return true;
    case GL_INDEX_MODE: values(out, K::Boolean, {0.0}); return true;
    case GL_DOUBLEBUFFER: values(out, K::Boolean, {ctx.config.double_buffer ? 1.0 : 0.0}); return true;
    case GL_STEREO: values(out, K::Boolean, {0.0}); return true;
    case GL_RED_BITS:
    case GL_GREEN_BITS:
    case GL_BLUE_BITS:
    case GL_ALPHA_BITS: values(out, K::Integer, {8.0}); return true;
    case GL_INDEX_BITS: values(out, K::Integer, {0.0}); return true;
    case GL_DEPTH_BITS: values(out, K::Integer, {double(fb.attached() ? fb.depth_bits() : ctx.config.depth_bits)}); return true;
    case GL_STENCIL_BITS: values(out, K::Integer, {double(ctx.config.stencil_bits)}); return true;
    case GL_ACCUM_RED_BITS:
    case GL_ACCUM_GREEN_BITS:
    case GL_ACCUM_BLUE_BITS:
    case GL_ACCUM_ALPHA_BITS: values(out, K::Integer, {double(ctx.config.accum_bits)}); return true;
    default: return false;
  }
}

}  // namespace mgl
