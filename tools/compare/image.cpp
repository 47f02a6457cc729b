#include "image.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace mgl::compare {

bool read_png(const std::string& path, harness::Image& out, std::string& error) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    error = png.message;
    return false;
  }
  png.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> top_first(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, top_first.data(), 0, nullptr)) {
    error = png.message;
    png_image_free(&png);
    return false;
  }
  out.width = static_cast<int>(png.width);
  out.height = static_cast<int>(png.height);
  out.rgba.resize(top_first.size());
  const std::size_t row = static_cast<std::size_t>(out.width) * 4;
  for (int y = 0; y < out.height; ++y)
    std::memcpy(out.rgba.data() + static_cast<std::size_t>(out.height - 1 - y) * row, top_first.data() + y * row, row);
  out.depth.clear();
  return true;
}

namespace {

std::uint32_t pixel(const harness::Image& img, std::size_t i) {
  std::uint32_t v;
  std::memcpy(&v, img.rgba.data() + i * 4, 4);
  return v;
}

}  // namespace

bool write_side_by_side(const std::string& path, const harness::Image& minigl, const harness::Image& mesa,
                        std::uint32_t background) {
  constexpr int gap = 4;
  const int w = minigl.width, h = minigl.height;
  harness::Image sheet;
  sheet.width = 3 * w + 2 * gap;
  sheet.height = h;
  sheet.rgba.assign(static_cast<std::size_t>(sheet.width) * h * 4, 0x80);
  auto put = [&](int panel, int x, int y, std::uint32_t rgba) {
    std::uint8_t* p = sheet.rgba.data() + (static_cast<std::size_t>(y) * sheet.width + panel * (w + gap) + x) * 4;
    std::memcpy(p, &rgba, 4);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const std::uint32_t a = pixel(minigl, i), b = pixel(mesa, i);
      put(0, x, y, a);
      put(1, x, y, b);
      const bool in_a = a != background, in_b = b != background;
      std::uint32_t d;
      if (in_a && !in_b) {
        d = 0xFF0000FFu;  // red: only miniGL drew here
      } else if (in_b && !in_a) {
        d = 0xFF00FF00u;  // green: only Mesa drew here
      } else {
        int m = 0;
        for (int c = 0; c < 4; ++c) {
          const int x0 = static_cast<int>((a >> (8 * c)) & 0xFFu), x1 = static_cast<int>((b >> (8 * c)) & 0xFFu);
          m = std::max(m, std::abs(x0 - x1));
        }
        const std::uint32_t g = static_cast<std::uint32_t>(std::min(255, m * 32));
        d = g | g << 8 | g << 16 | 0xFF000000u;
      }
      put(2, x, y, d);
    }
  return harness::write_png(path, sheet);
}

double psnr(const harness::Image& a, const harness::Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const double d = static_cast<double>(a.rgba[i]) - b.rgba[i];
    sum += d * d;
  }
  if (sum == 0.0 || a.rgba.empty()) return std::numeric_limits<double>::infinity();
  const double mse = sum / static_cast<double>(a.rgba.size());
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

std::uint32_t background_of(const harness::Image& img) {
  auto at = [&](int x, int y) { return pixel(img, static_cast<std::size_t>(y) * img.width + x); };
  const int r = img.width - 1, t = img.height - 1;
  const std::uint32_t c = at(0, 0);
  return at(r, 0) == c && at(0, t) == c && at(r, t) == c ? c : 0xFF000000u;
}

}  // namespace mgl::compare
