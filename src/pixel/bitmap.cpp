#include "pixel/bitmap.hpp"

namespace mgl::pixel {

std::size_t bitmap_row_stride(const PixelStoreState& ps, int width) {
  const std::size_t row_pixels = static_cast<std::size_t>(ps.row_length > 0 ? ps.row_length : width);
  const std::size_t bytes = (row_pixels + 7) / 8;
  const std::size_t align = static_cast<std::size_t>(ps.alignment);
  return (bytes + align - 1) / align * align;
}

std::vector<std::uint8_t> unpack_bitmap(const PixelStoreState& ps, const GLubyte* data, int width, int height) {
  std::vector<std::uint8_t> bits(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  if (!data) return bits;
  const std::size_t stride = bitmap_row_stride(ps, width);
  for (int row = 0; row < height; ++row) {
    const GLubyte* src = data + static_cast<std::size_t>(ps.skip_rows + row) * stride;
    for (int col = 0; col < width; ++col) {
      const std::size_t bit_index = static_cast<std::size_t>(ps.skip_pixels) + static_cast<std::size_t>(col);
      const int shift = ps.lsb_first ? static_cast<int>(bit_index % 8) : 7 - static_cast<int>(bit_index % 8);
      bits[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col)] =
          static_cast<std::uint8_t>((src[bit_index / 8] >> shift) & 1u);
    }
  }
  return bits;
}

void pack_bitmap(const PixelStoreState& ps, const std::uint8_t* bits, int width, int height, GLubyte* data) {
  const std::size_t stride = bitmap_row_stride(ps, width);
  for (int row = 0; row < height; ++row) {
    GLubyte* dst = data + static_cast<std::size_t>(ps.skip_rows + row) * stride;
    for (int col = 0; col < width; ++col) {
      const bool on = bits[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col)] != 0;
      const std::size_t bit_index = static_cast<std::size_t>(ps.skip_pixels) + static_cast<std::size_t>(col);
      const unsigned shift = ps.lsb_first ? unsigned(bit_index % 8) : 7u - unsigned(bit_index % 8);
      GLubyte& byte = dst[bit_index / 8];
      byte = on ? static_cast<GLubyte>(byte | (1u << shift)) : static_cast<GLubyte>(byte & ~(1u << shift));
    }
  }
}

}  // namespace mgl::pixel
