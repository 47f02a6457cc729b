// PNG output for the context API and the tools (libpng).
#pragma once

#include <cstdint>

namespace mgl {

// Writes width x height RGBA8 pixels; `rows_bottom_up` says row 0 of `rgba` is the
// bottom of the image (GL's order), which the file stores last.
bool write_png(const char* path, int width, int height, const std::uint8_t* rgba, bool rows_bottom_up);

}  // namespace mgl
