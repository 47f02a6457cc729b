#include "pixel/unpack.hpp"

#include "pixel/bitmap.hpp"
#include "pixel/convert.hpp"
#include "pixel/depth.hpp"
#include "pixel/pixel_format.hpp"

#include <cstring>

namespace mgl::pixel {

namespace {

// An index of `type` at `p` (already byte-swapped) as Mesa's extract_uint_indexes reads it,
// kept to its low 24 bits, which a float holds exactly: stencil indices keep 8, and
// colour indices and the maps (of at most 256 entries) use no more.
float read_index(GLenum type, const std::uint8_t* p) {
  std::uint32_t v = 0;
  switch (type) {
    case GL_UNSIGNED_BYTE: v = *p; break;
    case GL_BYTE: v = std::uint32_t(std::int32_t(std::int8_t(*p))); break;
    case GL_UNSIGNED_SHORT: { std::uint16_t u; std::memcpy(&u, p, 2); v = u; break; }
    case GL_SHORT: { std::int16_t u; std::memcpy(&u, p, 2); v = std::uint32_t(std::int32_t(u)); break; }
    case GL_UNSIGNED_INT:
    case GL_INT: std::memcpy(&v, p, 4); break;
    default: {
      float f;
      std::memcpy(&f, p, 4);
      v = std::uint32_t(trunc_u64(f));  // (GLuint) of the float, as x86-64 converts it
    }
  }
  return float(v & 0xffffffu);
}

}  // namespace

std::vector<float> unpack_image(const PixelStoreState& store, GLenum format, GLenum type, int width, int height,
                                const void* pixels) {
  const std::size_t w = std::size_t(width), h = std::size_t(height);
  const bool index = format == GL_STENCIL_INDEX || format == GL_COLOR_INDEX;
  const bool depth = format == GL_DEPTH_COMPONENT;
  std::vector<float> out((index ? 1 : depth ? 2 : 4) * w * h, 0.0f);
  if (!pixels || w == 0 || h == 0) return out;
  if (type == GL_BITMAP) {
    const std::vector<std::uint8_t> bits = unpack_bitmap(store, static_cast<const GLubyte*>(pixels), width, height);
    for (std::size_t i = 0; i < bits.size(); ++i) out[i] = bits[i];
    return out;
  }
  const PixelDesc desc = *client_desc(index || depth ? GL_DEPTH_COMPONENT : format, type);
  const ImageLayout layout = image_layout(store, desc, width, height, 2);
  // Mesa's texture for 32-bit integer colours is 16 bits a channel (RGBA16, RGBA16_SNORM);
  // llvmpipe samples packed fields of at most 8 bits widened to 8 by bit replication.
  PixelDesc via = desc;
  bool narrowed = false;
  if (!index && !depth && !desc.packed && (desc.elem == Elem::u32 || desc.elem == Elem::s32)) {
    narrowed = true;
    via.elem = desc.elem == Elem::u32 ? Elem::u16 : Elem::s16;
  } else if (!index && !depth && desc.packed && desc.max_bits() <= 8) {
    narrowed = true;
    via = *client_desc(GL_RGBA, GL_UNSIGNED_BYTE);
  }
  static const PixelDesc rgba_float = *client_desc(GL_RGBA, GL_FLOAT);
  std::vector<std::uint8_t> row(layout.pixel_bytes * w), mid(std::size_t(via.bytes()) * w);
  for (std::size_t y = 0; y < h; ++y) {
    std::memcpy(row.data(), static_cast<const std::uint8_t*>(pixels) + layout.offset + y * layout.row_stride, row.size());
    if (store.swap_bytes) swap_bytes(row.data(), desc, w);
    if (index) {
      for (std::size_t x = 0; x < w; ++x) out[y * w + x] = read_index(type, row.data() + x * layout.pixel_bytes);
    } else if (depth) {
      for (std::size_t x = 0; x < w; ++x) {
        const std::uint8_t* v = row.data() + x * layout.pixel_bytes;
        bool clamp = false;
        out[2 * (y * w + x)] = depth_to_float(type, v, clamp);
        out[2 * (y * w + x) + 1] = drawpixels_depth(type, v);
      }
    } else {
      const std::uint8_t* src = row.data();
      const PixelDesc* from = &desc;
      if (narrowed) {
        convert_row(desc, row.data(), via, mid.data(), w);
        src = mid.data();
        from = &via;
      }
      convert_row(*from, src, rgba_float, reinterpret_cast<std::uint8_t*>(out.data() + 4 * y * w), w);
    }
  }
  return out;
}

}  // namespace mgl::pixel
