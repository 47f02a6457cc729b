// glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib (GL 1.5 § 6.1.14,
// the "attribute" column of tables 6.5-6.33). `transfer_groups` is the one place that
// says which state belongs to which group: it copies each group named by the mask from
// the context into a frame (push) or back (pop).
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "state/attrib_stack.hpp"
#include "state/buffer_state.hpp"

#include <initializer_list>

namespace mgl {

// Everything a server attribute frame may hold; each group fills its part.
struct AttribFrame {
  GLbitfield mask = 0;
  Capabilities enabled;
  CurrentState current;
  PointState point;
  LineState line;
  FogState fog;
  PolygonState polygon;
  LightingState lighting;
  DepthBufferState depth;
  ViewportState viewport;
  GLenum matrix_mode = GL_MODELVIEW;
  std::array<glm::vec4, kMaxClipPlanes> clip_plane{};
  ColorBufferState color_buffer;
  BlendState blend;
  AlphaTestState alpha_test;
  LogicOpState logic_op;
  ColorIndexState color_index;
  StencilState stencil;
  AccumBufferState accum;
  PixelTransferState pixel;
  HintState hints;
  GLuint list_base = 0;
  GLenum read_buffer = GL_FRONT;
  ScissorState scissor;
  MultisampleState multisample;
  MapGrids map_grids;  // GL_EVAL_BIT, with the evaluator enables
  // GL_TEXTURE_BIT: the units (bindings, enables, environments, texgen), the active
  // unit, and the parameters of every object bound then (GL 1.5 table 6.20's "texture"
  // attribute). GL_ENABLE_BIT: the units' enables alone.
  GLuint active_texture = 0;
  std::array<TextureUnit, kMaxTextureUnits> texture_units{};
  std::array<std::array<TextureParams, kTextureTargets>, kMaxTextureUnits> texture_params{};
  std::array<std::array<bool, kTextureTargets>, kMaxTextureUnits> texture_enabled{};
  std::array<std::array<bool, 4>, kMaxTextureUnits> texgen_enabled{};
};

struct ClientAttribFrame {
  GLbitfield mask = 0;
  PixelStoreState pack, unpack;
  // The arrays hold their buffer objects: one deleted while pushed stays alive here.
  ClientArrayState arrays;
};

AttribStacks::AttribStacks() = default;
AttribStacks::~AttribStacks() = default;

namespace {

enum class Direction { save, restore };

template <typename T>
void transfer(Direction d, T& in_context, T& in_frame) {
  if (d == Direction::save)
    in_frame = in_context;
  else
    in_context = in_frame;
}

void transfer_groups(Context& c, AttribFrame& f, GLbitfield mask, Direction d) {
  auto caps = [&](std::initializer_list<GLenum> list) {
    for (GLenum cap : list) {
      if (d == Direction::save)
        f.enabled.set(cap, c.enabled[cap]);
      else
        c.enabled.set(cap, f.enabled[cap]);
    }
  };
  if (mask & GL_CURRENT_BIT) transfer(d, c.current, f.current);
  if (mask & GL_POINT_BIT) {
    transfer(d, c.point, f.point);
    caps({GL_POINT_SMOOTH});
  }
  if (mask & GL_LINE_BIT) {
    transfer(d, c.line, f.line);
    caps({GL_LINE_SMOOTH, GL_LINE_STIPPLE});
  }
  if (mask & GL_POLYGON_BIT) {
    PolygonState& p = c.polygon;
    PolygonState& q = f.polygon;
    transfer(d, p.cull_face, q.cull_face);
    transfer(d, p.front_face, q.front_face);
    transfer(d, p.front_mode, q.front_mode);
    transfer(d, p.back_mode, q.back_mode);
    transfer(d, p.offset_factor, q.offset_factor);
    transfer(d, p.offset_units, q.offset_units);
    caps({GL_CULL_FACE, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_POLYGON_OFFSET_POINT, GL_POLYGON_OFFSET_LINE,
          GL_POLYGON_OFFSET_FILL});
  }
  if (mask & GL_POLYGON_STIPPLE_BIT) transfer(d, c.polygon.stipple, f.polygon.stipple);
  // GL_PIXEL_MODE_BIT: the pixel transfer state and the zoom (not the maps).
  if (mask & GL_PIXEL_MODE_BIT) transfer(d, c.pixel, f.pixel);
  if (mask & GL_PIXEL_MODE_BIT) transfer(d, c.read_buffer, f.read_buffer);
  if (mask & GL_ACCUM_BUFFER_BIT) transfer(d, c.accum, f.accum);
  if (mask & GL_LIGHTING_BIT) {
    transfer(d, c.lighting, f.lighting);
    caps({GL_COLOR_MATERIAL, GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5,
          GL_LIGHT6, GL_LIGHT7});
  }
  if (mask & GL_FOG_BIT) {
    transfer(d, c.fog, f.fog);
    caps({GL_FOG});
  }
  if (mask & GL_DEPTH_BUFFER_BIT) {
    transfer(d, c.depth, f.depth);
    caps({GL_DEPTH_TEST});
  }
  if (mask & GL_STENCIL_BUFFER_BIT) {
    transfer(d, c.stencil, f.stencil);
    caps({GL_STENCIL_TEST});
  }
  if (mask & GL_VIEWPORT_BIT) transfer(d, c.viewport, f.viewport);
  if (mask & GL_TRANSFORM_BIT) {
    transfer(d, c.transform.matrix_mode, f.matrix_mode);
    transfer(d, c.transform.clip_plane, f.clip_plane);
    caps({GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5,
          GL_NORMALIZE, GL_RESCALE_NORMAL});
  }
  if (mask & GL_ENABLE_BIT) {
    transfer(d, c.enabled, f.enabled);
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      TextureUnit& unit = c.texture.units[std::size_t(u)];
      transfer(d, unit.enabled, f.texture_enabled[std::size_t(u)]);
      transfer(d, unit.gen_enabled, f.texgen_enabled[std::size_t(u)]);
    }
  }
  if (mask & GL_COLOR_BUFFER_BIT) {
    transfer(d, c.color_buffer, f.color_buffer);
    transfer(d, c.blend, f.blend);
    transfer(d, c.alpha_test, f.alpha_test);
    transfer(d, c.logic_op, f.logic_op);
    transfer(d, c.color_index, f.color_index);
    caps({GL_ALPHA_TEST, GL_BLEND, GL_DITHER, GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP});
  }
  if (mask & GL_HINT_BIT) transfer(d, c.hints, f.hints);
  if (mask & GL_EVAL_BIT) {
    transfer(d, c.eval.grids, f.map_grids);
    caps({GL_AUTO_NORMAL, GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1,
          GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3,
          GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1,
          GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3,
          GL_MAP2_VERTEX_4});
  }
  if (mask & GL_LIST_BIT) transfer(d, c.lists.base, f.list_base);
  if (mask & GL_TEXTURE_BIT) {
    transfer(d, c.texture.active, f.active_texture);
    // Units first (their bindings), then the parameters into the objects bound.
    transfer(d, c.texture.units, f.texture_units);
    for (int u = 0; u < kMaxTextureUnits; ++u)
      for (int t = 0; t < kTextureTargets; ++t)
        transfer(d, c.texture.units[std::size_t(u)].bound[std::size_t(t)]->params,
                 f.texture_params[std::size_t(u)][std::size_t(t)]);
  }
  if (mask & GL_SCISSOR_BIT) {
    transfer(d, c.scissor, f.scissor);
    caps({GL_SCISSOR_TEST});
  }
  if (mask & GL_MULTISAMPLE_BIT) {
    transfer(d, c.multisample, f.multisample);
    caps({GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE});
  }
}

void transfer_client_groups(Context& c, ClientAttribFrame& f, GLbitfield mask, Direction d) {
  if (mask & GL_CLIENT_PIXEL_STORE_BIT) {
    transfer(d, c.pack, f.pack);
    transfer(d, c.unpack, f.unpack);
  }
  if (mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    if (d == Direction::save) {
      f.arrays = c.arrays;
    } else {
      // Each array gets back the object its pointer was an offset into (deleted or not,
      // it keeps the name, and the data, it had), but the two bindings are restored by
      // name, as Mesa's restore_array_attrib does: a buffer deleted while pushed comes
      // back as a new, empty object of that name, as glBindBuffer creates it.
      const auto name = [](const std::shared_ptr<BufferObject>& b) { return b ? b->name : 0u; };
      const GLuint array_buffer = name(f.arrays.array_buffer), element_array_buffer = name(f.arrays.element_array_buffer);
      c.arrays = f.arrays;
      mglBindBuffer(GL_ARRAY_BUFFER, array_buffer);
      mglBindBuffer(GL_ELEMENT_ARRAY_BUFFER, element_array_buffer);
    }
  }
}

}  // namespace
}  // namespace mgl

using namespace mgl;

// A mask is any set of the groups' bits (GL_ALL_ATTRIB_BITS all of them; bits no group
// has are ignored, as in Mesa): each group is saved when its bit is set.
MGLAPI void APIENTRY mglPushAttrib(GLbitfield mask) {
  MGL_COMPILE(mglPushAttrib, mask);
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  auto& stack = ctx->attrib_stack.server;
  if (stack.size() >= std::size_t(kMaxAttribStackDepth)) return record_error(*ctx, GL_STACK_OVERFLOW);
  auto frame = std::make_unique<AttribFrame>();
  frame->mask = mask;
  transfer_groups(*ctx, *frame, mask, Direction::save);
  stack.push_back(std::move(frame));
}

MGLAPI void APIENTRY mglPopAttrib(void) {
  MGL_COMPILE(mglPopAttrib);
  Context* ctx = api::context_changing(dirty::kAll);
  if (!ctx) return;
  auto& stack = ctx->attrib_stack.server;
  if (stack.empty()) return record_error(*ctx, GL_STACK_UNDERFLOW);
  transfer_groups(*ctx, *stack.back(), stack.back()->mask, Direction::restore);
  stack.pop_back();
  api::select_color_buffers(*ctx);  // GL_DRAW_BUFFER and GL_READ_BUFFER may be restored
}

// Client state is never compiled into display lists (§ 5.4). GL_CLIENT_ALL_ATTRIB_BITS
// holds both groups' bits.
MGLAPI void APIENTRY mglPushClientAttrib(GLbitfield mask) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  auto& stack = ctx->attrib_stack.client;
  if (stack.size() >= std::size_t(kMaxClientAttribStackDepth)) return record_error(*ctx, GL_STACK_OVERFLOW);
  auto frame = std::make_unique<ClientAttribFrame>();
  frame->mask = mask;
  transfer_client_groups(*ctx, *frame, mask, Direction::save);
  stack.push_back(std::move(frame));
}

MGLAPI void APIENTRY mglPopClientAttrib(void) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  auto& stack = ctx->attrib_stack.client;
  if (stack.empty()) return record_error(*ctx, GL_STACK_UNDERFLOW);
  transfer_client_groups(*ctx, *stack.back(), stack.back()->mask, Direction::restore);
  stack.pop_back();
}
