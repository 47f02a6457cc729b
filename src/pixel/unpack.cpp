#include "pixel/unpack.hpp"

#include "pixel/bitmap.hpp"
#include "pixel/convert.hpp"
#include "pixel/depth.hpp"
#include "pixel/pixel_format.hpp"

#include <cstring>

namespace mgl::pixel {

namespace {

// An index of `type` at `p` (already byte-swapped) as Mesa's extract_uint_indexes reads it.
float read_index(GLenum type, const std::uint8_t* p) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return float(*p);
    case GL_BYTE: return float(std::uint32_t(std::int32_t(std::int8_t(*p))));
    case GL_UNSIGNED_SHORT: { std::uint16_t v; std::memcpy(&v, p, 2); return float(v); }
    case GL_SHORT: { std::int16_t v; std::memcpy(&v, p, 2); return float(std::uint32_t(std::int32_t(v))); }
    case GL_UNSIGNED_INT:
    case GL_INT: { std::uint32_t v; std::memcpy(&v, p, 4); return float(v); }
    default: {
      float f;
      std::memcpy(&f, p, 4);
      // (GLuint) of the float, as x86-64 converts it.
      return float(std::uint32_t(f > -9.2e18f && f < 9.2e18f ? std::int64_t(f) : 0));
    }
  }
}

}  // namespace

std::vector<float> unpack_image(const PixelStoreState& store, GLenum format, GLenum type, int width, int height,
                                const void* pixels) {
  const std::size_t w = std::size_t(width), h = std::size_t(height);
  const bool index = format == GL_STENCIL_INDEX || format == GL_COLOR_INDEX;
  const bool depth = format == GL_DEPTH_COMPONENT;
  std::vector<float> out((index || depth ? 1 : 4) * w * h, 0.0f);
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
        bool clamp = false;
        float d = depth_to_float(type, row.data() + x * layout.pixel_bytes, clamp);
        out[y * w + x] = d < 0.0f ? 0.0f : (d > 1.0f ? 1.0f : d);  // NaN stays (Mesa's CLAMP keeps it)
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
