// Unpacking a pixel rectangle from client memory for glDrawPixels (GL 1.5 § 3.6.4), into
// the values Mesa's state tracker samples from the texture it makes of the image
// (st_cb_drawpixels.c make_texture): colours as float RGBA at the precision of that
// texture's format (32-bit integer types through 16 bits); depths as two floats, the
// client value as Mesa converts it (unclamped: the depth scale and bias come before the
// clamp) and the depth drawn when no scale or bias applies (pixel/depth.hpp
// drawpixels_depth); colour and stencil indices as integers. The transfer operations, which apply
// when the image is drawn, are not applied here, so that a display list can keep the
// result (§ 5.4: the unpack state at compile time, the transfer state at execution).
#pragma once

#include "state/context.hpp"

#include <GL/gl.h>

#include <vector>

namespace mgl::pixel {

// The width x height image at `pixels` under `store`: 4 floats per pixel for colour
// formats, 2 for GL_DEPTH_COMPONENT, 1 for GL_STENCIL_INDEX and GL_COLOR_INDEX; rows
// bottom first. `format` and `type` are a valid pair.
std::vector<float> unpack_image(const PixelStoreState& store, GLenum format, GLenum type, int width, int height,
                                const void* pixels);

}  // namespace mgl::pixel
