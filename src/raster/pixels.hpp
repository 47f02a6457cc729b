// glDrawPixels' tile command (GL 1.5 § 3.6.4-3.6.5, § 4.3.3's glCopyPixels drawn the
// same way): the image's fragments as llvmpipe draws them, as a quad from the raster
// position to (x + w zoom_x, y + h zoom_y) whose pixels take the texel under their
// centre (the image is a NEAREST-sampled texture to Mesa's state tracker), through the
// per-fragment operations of the state in force. Colour images carry their texels after
// pixel transfer, as float RGBA or, when 8-bit values survive exactly, as RGBA8; depth
// images their depths (the colour is the raster colour); stencil images their indices,
// written by REPLACE under the stencil write mask with no other operation.
#pragma once

#include "raster/primitives.hpp"
#include "fragment/raster_state.hpp"
#include "surface/framebuffer.hpp"
#include "state/varyings.hpp"

#include <cstdint>

namespace mgl::raster {

struct DrawPixelsCommand {
  enum class Kind : std::uint8_t { color, depth, stencil };
  fragment::RasterState state;
  Kind kind = Kind::color;
  int x = 0, y = 0;                  // the rounded raster position: the image's first texel
  float zoom_x = 1.0f, zoom_y = 1.0f;
  int width = 0, height = 0;         // the image
  Rect covered;                      // the pixels whose centres the quad covers
  float z = 0.0f;                    // window depth (colour and stencil images)
  float color[kVaryingCount] = {};   // the raster colour (depth images)
  const float* rgba = nullptr;       // colour: 4 floats per texel (a payload), rows bottom first
  const std::uint32_t* rgba8 = nullptr;  // or RGBA8 texels
  const float* depth = nullptr;      // depth: one float per texel
  const std::uint8_t* stencil = nullptr;  // stencil: one index per texel
  std::uint8_t stencil_write_mask = 0xFF;
  // glCopyPixels' blit (colour, zoom 1, no fragment state that changes the copy): the
  // texels written as they are, every channel, whatever the colour mask.
  bool raw = false;
  // Texturing and fog (state.shade) as Mesa's drawpixels shader runs them: the texel as
  // the primary colour, unit 0 at the current texture coordinates (constant over the
  // quad), the other units' coordinates and the fog coordinate 0.
  float texcoord[4] = {0.0f, 0.0f, 0.0f, 1.0f};
};

// backend::RunCommand for a DrawPixelsCommand body.
void run_draw_pixels(const void* body, Framebuffer& fb, const Rect& r);

}  // namespace mgl::raster
