// libGLU's halving of volumes in the user's own type, as gluBuild3DMipmapLevels uses it
// (mipmap.cpp): width x height x depth to half size (each side above 1 halved). Rows
// are row_size bytes apart and images image_size bytes apart on input; the output is
// tightly packed.
#pragma once

#include <GL/gl.h>

namespace mgl::glu::mipmap {

// The seven basic types average 8 (4, 2) elements in double and truncate to the type
// (halveImage3D, halveImageSlice), or, with a depth of 1, halve as
// gluBuild2DMipmapLevels does (native2d.hpp); the packed-pixel types average the
// fields of 8 (4, 2) pixels in float (halveImagePackedPixel3D and ...Slice), with a
// depth of 1 as in 2D. swap is GL_UNPACK_SWAP_BYTES for the user's image.
void halve_image_3d(GLenum type, GLint components, GLint width, GLint height, GLint depth, const GLubyte* in,
                    void* out, GLint element_size, GLint group_size, GLint row_size, GLint image_size, bool swap);

}  // namespace mgl::glu::mipmap
