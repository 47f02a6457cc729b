// Bitmaps in client memory (GL 1.5 § 3.6.4, the GL_BITMAP type of table 3.5): rows of
// bits laid out by the unpack or pack state, MSB first unless LSB_FIRST. glBitmap,
// glPolygonStipple and glDrawPixels read them; glGetPolygonStipple and glReadPixels
// (stencil indices as bits, § 4.3.2) write them.
#pragma once

#include "state/context.hpp"

#include <cstdint>
#include <vector>

namespace mgl::pixel {

// Bytes per row of a bitmap `width` bits wide under `ps` (ROW_LENGTH, ALIGNMENT).
std::size_t bitmap_row_stride(const PixelStoreState& ps, int width);

// The width x height bitmap at `data` as one byte (0 or 1) per pixel, rows bottom
// first, honouring SKIP_PIXELS, SKIP_ROWS, ROW_LENGTH, ALIGNMENT and LSB_FIRST.
std::vector<std::uint8_t> unpack_bitmap(const PixelStoreState& ps, const GLubyte* data, int width, int height);

// Writes a width x height bitmap (one byte, 0 or not, per pixel, rows bottom first) to
// `data` under `ps`, from bit SKIP_PIXELS of each row on; the other bits of the bytes
// it touches keep their values.
void pack_bitmap(const PixelStoreState& ps, const std::uint8_t* bits, int width, int height, GLubyte* data);

}  // namespace mgl::pixel
