// libGLU's halving and box filter for images of the seven basic types and the packed
// ones, in the user's own type, as gluBuild2DMipmapLevels uses them (mipmap.cpp): width x height (not
// both 1) to half size, or the box filter to any size; rows ysize bytes apart, groups
// group_size bytes, components element_size bytes; swap is GL_UNPACK_SWAP_BYTES,
// which changes a few of libGLU's roundings.
#pragma once

#include <GL/gl.h>

namespace mgl::glu::mipmap {

// Any of GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT,
// GL_INT, GL_FLOAT, each with libGLU's arithmetic for that type, or a packed-pixel
// type (components and element_size are then 1 group of group_size bytes, the fields
// averaged in float); out holds elements of the type.
void halve_native_image(GLenum type, GLint components, GLuint width, GLuint height, const GLubyte* in, void* out,
                        GLint element_size, GLint ysize, GLint group_size, bool swap);
void scale_native_image(GLenum type, GLint components, GLint width_in, GLint height_in, const GLubyte* in,
                        GLint width_out, GLint height_out, void* out, GLint element_size, GLint ysize,
                        GLint group_size, bool swap);

}  // namespace mgl::glu::mipmap
