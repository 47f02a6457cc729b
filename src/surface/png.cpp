#include "surface/png.hpp"

#include <png.h>

#include <cstdio>
#include <vector>

namespace mgl {

bool write_png(const char* path, int width, int height, const std::uint8_t* rgba, bool rows_bottom_up) {
  if (!path || !rgba || width <= 0 || height <= 0) return false;
  std::FILE* file = std::fopen(path, "wb");
  if (!file) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  bool ok = false;
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    const int src = rows_bottom_up ? height - 1 - y : y;
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(rgba + static_cast<std::size_t>(src) * static_cast<std::size_t>(width) * 4);
  }
  if (info && !setjmp(png_jmpbuf(png))) {
    png_init_io(png, file);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
    ok = true;
  }
  png_destroy_write_struct(png ? &png : nullptr, info ? &info : nullptr);
  return std::fclose(file) == 0 && ok;
}

}  // namespace mgl
