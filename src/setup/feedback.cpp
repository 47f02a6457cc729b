#include "setup/feedback.hpp"

#include "state/context.hpp"
#include "state/render_mode.hpp"

#include <cmath>

namespace mgl::setup {

namespace {

// Mesa's SATURATE and MAX2, NaN included.
float saturate(float x) { return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x); }
float max2(float a, float b) { return a > b ? a : b; }

// The back colours in the front slots, as draw's two-side stage copies them.
WindowVertex back_colors(const WindowVertex& v) {
  WindowVertex r = v;
  for (int k = 0; k < kFaceColorVaryings; ++k)
    r.varying[static_cast<std::size_t>(kVaryingColorR + k)] = v.varying[static_cast<std::size_t>(kVaryingBackColorR + k)];
  return r;
}

}  // namespace

FeedbackSink::FeedbackSink(Context& ctx)
    : out_(ctx.render_mode),
      select_(ctx.render_mode.mode == GL_SELECT),
      height_(static_cast<float>(ctx.framebuffer.height())) {
  switch (out_.feedback.type) {
    case GL_3D: with_z_ = true; break;
    case GL_3D_COLOR: with_z_ = with_color_ = true; break;
    case GL_3D_COLOR_TEXTURE: with_z_ = with_color_ = with_texture_ = true; break;
    case GL_4D_COLOR_TEXTURE: with_z_ = with_w_ = with_color_ = with_texture_ = true; break;
    default: break;
  }
  const PolygonState& poly = ctx.polygon;
  if (ctx.enabled[GL_CULL_FACE]) {
    cull_front_ = poly.cull_face == GL_FRONT || poly.cull_face == GL_FRONT_AND_BACK;
    cull_back_ = poly.cull_face == GL_BACK || poly.cull_face == GL_FRONT_AND_BACK;
  }
  front_ccw_ = poly.front_face == GL_CCW;
  const PolygonState::DrawnModes modes = poly.drawn_modes(ctx.enabled[GL_CULL_FACE]);
  fill_front_ = modes.front;
  fill_back_ = modes.back;
  unfilled_ = fill_front_ != GL_FILL || fill_back_ != GL_FILL;
  two_side_ = ctx.enabled[GL_LIGHTING] && ctx.lighting.two_side;
  offset_fill_ = ctx.enabled[GL_POLYGON_OFFSET_FILL];
  offset_line_ = ctx.enabled[GL_POLYGON_OFFSET_LINE];
  offset_point_ = ctx.enabled[GL_POLYGON_OFFSET_POINT];
  offset_ = offset_fill_ || offset_line_ || offset_point_;
  offset_factor_ = poly.offset_factor;
}

void FeedbackSink::triangle(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c, const bool edge[3],
                            bool restart) {
  // draw_pipe_cull: det of the edges v0 - v2 and v1 - v2 in y-down window space, where
  // a negative det is counter-clockwise in GL's.
  const float ex = a.x - c.x, ey = a.y_down - c.y_down;
  const float fx = b.x - c.x, fy = b.y_down - c.y_down;
  const float det = ex * fy - ey * fx;
  const bool cull_stage = unfilled_ || offset_ || two_side_ || cull_front_ || cull_back_;
  if (cull_stage) {
    if (det != 0.0f) {
      const bool front = (det < 0.0f) == front_ccw_;
      if (front ? cull_front_ : cull_back_) return;
    } else if (cull_back_) {
      return;  // zero area is back-facing
    }
  }
  WindowVertex v[3] = {a, b, c};
  if (two_side_ && det * (front_ccw_ ? -1.0f : 1.0f) < 0.0f)
    for (WindowVertex& x : v) x = back_colors(x);
  if (offset_) {
    // draw_pipe_offset: the fill mode of the face (front unless det says otherwise).
    GLenum mode = fill_front_;
    if (fill_back_ != fill_front_ && (det < 0.0f) != front_ccw_) mode = fill_back_;
    const bool on = mode == GL_FILL ? offset_fill_ : mode == GL_LINE ? offset_line_ : offset_point_;
    if (on) {
      const float inv_det = 1.0f / det;
      const float ez = v[0].z - v[2].z, fz = v[1].z - v[2].z;
      const float pa = ey * fz - ez * fy;
      const float pb = ez * fx - ex * fz;
      const float dzdx = std::fabs(pa * inv_det), dzdy = std::fabs(pb * inv_det);
      const float zoffset = 0.0f + max2(dzdx, dzdy) * offset_factor_;
      for (WindowVertex& x : v) x.z = saturate(x.z + zoffset);
    }
  }
  if (!unfilled_) return emit_triangle(v[0], v[1], v[2]);
  // draw_pipe_unfilled: clockwise in y-down space (det >= 0) is mode[1].
  const bool cw = det >= 0.0f;
  const GLenum mode = (cw == front_ccw_) ? fill_back_ : fill_front_;
  switch (mode) {
    case GL_LINE:
      if (restart && !select_) out_.feedback.line_reset = true;
      if (edge[2]) emit_line(v[2], v[0]);
      if (edge[0]) emit_line(v[0], v[1]);
      if (edge[1]) emit_line(v[1], v[2]);
      return;
    case GL_POINT:
      for (int i = 0; i < 3; ++i)
        if (edge[i]) emit_point(v[i]);
      return;
    default: return emit_triangle(v[0], v[1], v[2]);
  }
}

void FeedbackSink::line(const WindowVertex& v0, const WindowVertex& v1, bool) { emit_line(v0, v1); }

void FeedbackSink::point(const WindowVertex& v) { emit_point(v); }

void FeedbackSink::hit(float z) { out_.select.hit_at(z); }

void FeedbackSink::emit_vertex(const WindowVertex& v) {
  FeedbackState& f = out_.feedback;
  f.write(v.x);
  f.write(height_ - v.y_down);
  if (with_z_) f.write(v.z);
  if (with_w_) f.write(1.0f / v.oow);
  if (with_color_)
    for (int k = 0; k < 4; ++k) f.write(v.varying[static_cast<std::size_t>(kVaryingColorR + k)]);
  if (with_texture_)
    for (int k = 0; k < 4; ++k) f.write(v.varying[static_cast<std::size_t>(kVaryingTexCoord0 + k)]);
}

void FeedbackSink::emit_triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2) {
  if (select_) {
    hit(v0.z);
    hit(v1.z);
    hit(v2.z);
    return;
  }
  out_.feedback.write(static_cast<GLfloat>(GL_POLYGON_TOKEN));
  out_.feedback.write(3.0f);
  emit_vertex(v0);
  emit_vertex(v1);
  emit_vertex(v2);
}

void FeedbackSink::emit_line(const WindowVertex& v0, const WindowVertex& v1) {
  if (select_) {
    hit(v0.z);
    hit(v1.z);
    return;
  }
  FeedbackState& f = out_.feedback;
  f.write(static_cast<GLfloat>(f.line_reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
  f.line_reset = false;
  emit_vertex(v0);
  emit_vertex(v1);
}

void FeedbackSink::emit_point(const WindowVertex& v) {
  if (select_) return hit(v.z);
  out_.feedback.write(static_cast<GLfloat>(GL_POINT_TOKEN));
  emit_vertex(v);
}

}  // namespace mgl::setup
