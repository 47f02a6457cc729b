// Unpacking a pixel rectangle from client memory for glDrawPixels (GL 1.5 § 3.6.4), into
// the values Mesa's state tracker samples from the texture it makes of the image
// (st_cb_drawpixels.c make_texture): colours as float RGBA at the precision of that
// texture's format (32-bit integer types through 16 bits), depths as floats clamped to
// [0, 1], colour and stencil indices as integers. The transfer operations, which apply
// when the image is drawn, are not applied here, so that a display list can keep the
// result (§ 5.4: the unpack state at compile time, the transfer state at execution).
#pragma once

#include "state/context.hpp"

#include <GL/gl.h>

#include <vector>

namespace mgl::pixel {

// The width x height image at `pixels` under `store`: 4 floats per pixel for colour
// formats, 1 for GL_DEPTH_COMPONENT, GL_STENCIL_INDEX and GL_COLOR_INDEX; rows bottom
// first. `format` and `type` are a valid pair.
std::vector<float> unpack_image(const PixelStoreState& store, GLenum format, GLenum type, int width, int height,
                                const void* pixels);

}  // namespace mgl::pixel
