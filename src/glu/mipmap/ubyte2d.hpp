// libGLU's halving and box filter for GL_UNSIGNED_BYTE images, in the user's own
// type, as gluBuild2DMipmapLevels uses them (mipmap.cpp).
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

}  // namespace mgl::glu::mipmap
