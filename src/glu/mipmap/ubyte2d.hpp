// libGLU's halving and box filter for GL_UNSIGNED_BYTE and GL_FLOAT images, in the
// user's own type, as gluBuild2DMipmapLevels uses them (mipmap.cpp).
#pragma once

#include <GL/gl.h>

namespace mgl::glu::mipmap {

// width x height (not both 1) to half size; rows ysize bytes apart, groups
// group_size bytes, components element_size bytes.
void halve_image_ubyte(GLint components, GLuint width, GLuint height, const GLubyte* in, GLubyte* out,
                       GLint element_size, GLint ysize, GLint group_size);
// Box filter to any size, halving exactly when it can.
void scale_internal_ubyte(GLint components, GLint width_in, GLint height_in, const GLubyte* in, GLint width_out,
                          GLint height_out, GLubyte* out, GLint element_size, GLint ysize, GLint group_size);

// The same for GL_FLOAT images (in: the user's bytes; swap: GL_UNPACK_SWAP_BYTES, which
// changes libGLU's one-row and one-column halving).
void halve_image_float(GLint components, GLuint width, GLuint height, const GLubyte* in, GLfloat* out,
                       GLint element_size, GLint ysize, GLint group_size, bool swap);
void scale_internal_float(GLint components, GLint width_in, GLint height_in, const GLubyte* in, GLint width_out,
                          GLint height_out, GLfloat* out, GLint element_size, GLint ysize, GLint group_size,
                          bool swap);

}  // namespace mgl::glu::mipmap
