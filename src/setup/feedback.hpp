// The primitive sink of the GL_SELECT and GL_FEEDBACK render modes (GL 1.5 § 5.2,
// § 5.3): what the clipper hands on goes through the stages Mesa's draw module runs
// before its selection and feedback stages (st_cb_feedback.c), then becomes hits or
// feedback tokens instead of fragments.
//
// Mesa's draw pipeline for these modes is clip → cull → two-side → offset → flat
// shade → unfilled → select/feedback (draw_pipe_validate.c): facing comes from the
// float determinant of the y-down window positions (zero area counts as back, but only
// the cull stage drops anything), polygon offset moves z by the slope term alone (the
// state tracker's draw context has no depth format, so its minimum resolvable
// difference is 0), and the unfilled stage turns a triangle into its flagged edges or
// corners. Wide points and lines are not expanded and line stipple is off.
#pragma once

#include "setup/window_vertex.hpp"

#include <GL/gl.h>

namespace mgl {
struct Context;
struct RenderModeState;
}  // namespace mgl

namespace mgl::setup {

class FeedbackSink {
 public:
  explicit FeedbackSink(Context& ctx);

  // As Setup's: vertices in the application's order, `edge[i]` the edge from vertex i,
  // `restart` set on the triangles Mesa marks DRAW_PIPE_RESET_STIPPLE.
  void triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2, const bool edge[3],
                bool restart);
  void line(const WindowVertex& v0, const WindowVertex& v1, bool restart);
  void point(const WindowVertex& v);

  // Mesa's clipper flat-shades what it cuts, but its flat-shade stage runs only in
  // front of the unfilled stage (measured: under GL_FILL an unclipped line or triangle
  // keeps each vertex's colour in feedback; with a polygon mode of GL_LINE, lines too
  // take the provoking vertex's).
  bool flat_shades_unclipped() const { return unfilled_; }

 private:
  void emit_triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2);
  void emit_line(const WindowVertex& v0, const WindowVertex& v1);
  void emit_point(const WindowVertex& v);
  void emit_vertex(const WindowVertex& v);
  void hit(float z);

  RenderModeState& out_;
  bool select_;  // GL_SELECT, else GL_FEEDBACK
  // What a feedback vertex holds (glFeedbackBuffer's type).
  bool with_z_ = false, with_w_ = false, with_color_ = false, with_texture_ = false;
  float height_;  // of the drawable: feedback y is measured from the bottom
  // The stages' state, as Mesa's rasterizer state gives it to the draw module.
  bool cull_front_ = false, cull_back_ = false, front_ccw_ = true;
  GLenum fill_front_ = GL_FILL, fill_back_ = GL_FILL;
  bool unfilled_ = false, two_side_ = false, offset_ = false;
  bool offset_fill_ = false, offset_line_ = false, offset_point_ = false;
  float offset_factor_ = 0.0f;
};

}  // namespace mgl::setup
