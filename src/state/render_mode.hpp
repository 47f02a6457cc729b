// The render mode (GL 1.5 § 5.2, § 5.3): rendering, selection or feedback, and the
// state of the two modes that return values to the application instead of pixels.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstddef>

namespace mgl {

inline constexpr int kMaxNameStackDepth = 64;

// glSelectBuffer's buffer, the hits written to it and the name stack. Values are
// counted always and written while the buffer has room, so that glRenderMode can tell
// an overflow (-1) from a full buffer.
struct SelectionState {
  GLuint* buffer = nullptr;
  std::size_t size = 0;
  std::size_t count = 0;  // values written or that would have been
  GLint hits = 0;
  std::array<GLuint, kMaxNameStackDepth> names{};
  int depth = 0;
  // A primitive reached the sink since the last hit record; the window depths it
  // covered. Mesa resets the range to (1, 0) when the stack is emptied and to (1, -1)
  // after it writes a record; both read the same for depths in [0, 1].
  bool hit = false;
  float min_z = 1.0f, max_z = 0.0f;

  void write(GLuint v) {
    if (count < size && buffer) buffer[count] = v;
    ++count;
  }
  // Mesa's _mesa_update_hitflag: something reached the sink at window depth z.
  void hit_at(float z) {
    hit = true;
    if (z < min_z) min_z = z;
    if (z > max_z) max_z = z;
  }
};

// glFeedbackBuffer's buffer and type, and what has been written to it.
struct FeedbackState {
  GLfloat* buffer = nullptr;
  std::size_t size = 0;
  std::size_t count = 0;
  GLenum type = GL_2D;
  // Mesa's feedback stage marks the next line as a GL_LINE_RESET_TOKEN when the
  // unfilled stage starts a new polygon outline; the mark lives as long as the context.
  bool line_reset = false;

  void write(GLfloat v) {
    if (count < size && buffer) buffer[count] = v;
    ++count;
  }
  // Mesa's _mesa_feedback_vertex: x, y, then z, w, the colour and the texture
  // coordinates as the buffer's type has them.
  void write_vertex(const float window[4], const float color[4], const float texcoord[4]) {
    write(window[0]);
    write(window[1]);
    if (type != GL_2D) write(window[2]);
    if (type == GL_4D_COLOR_TEXTURE) write(window[3]);
    if (type != GL_2D && type != GL_3D)
      for (int k = 0; k < 4; ++k) write(color[k]);
    if (type == GL_3D_COLOR_TEXTURE || type == GL_4D_COLOR_TEXTURE)
      for (int k = 0; k < 4; ++k) write(texcoord[k]);
  }
  // GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN or GL_COPY_PIXEL_TOKEN, then the current raster
  // position with its colour and unit 0's coordinates (§ 5.3).
  void write_pixel_token(GLenum token, const float window[4], const float color[4], const float texcoord[4]) {
    write(static_cast<GLfloat>(token));
    write_vertex(window, color, texcoord);
  }
};

struct RenderModeState {
  GLenum mode = GL_RENDER;
  SelectionState select;
  FeedbackState feedback;
};

}  // namespace mgl
