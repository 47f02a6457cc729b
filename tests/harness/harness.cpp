// The side-neutral part of the harness: dispatch to the two renderers, the image
// comparison, the summary line and the failure images (PNG through libpng).
#include "harness.hpp"

#include "render_side.hpp"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#ifndef MGL_TEST_OUTPUT_DIR
#define MGL_TEST_OUTPUT_DIR "test-output"
#endif

namespace mgl::harness {

namespace {

std::uint32_t pixel(const Image& img, std::size_t i) {
  std::uint32_t v;
  std::memcpy(&v, img.rgba.data() + i * 4, 4);
  return v;
}

int channel_diff(std::uint32_t a, std::uint32_t b, int c) {
  const int x = static_cast<int>((a >> (8 * c)) & 0xFFu), y = static_cast<int>((b >> (8 * c)) & 0xFFu);
  return x > y ? x - y : y - x;
}

std::uint32_t depth_diff24(std::uint32_t a, std::uint32_t b) {
  a >>= 8;
  b >>= 8;
  return a > b ? a - b : b - a;
}

bool valid(const Image& img) {
  return img.width > 0 && img.height > 0 &&
         img.rgba.size() == static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4;
}

// Directory names from free-form labels: keep [A-Za-z0-9._-], replace the rest.
std::string sanitize(const std::string& label) {
  std::string s = label.empty() ? std::string("unnamed") : label;
  for (char& c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    if (!ok) c = '_';
  }
  return s;
}

}  // namespace

bool render(Side side, const std::string& name, const SceneParams& params, const RenderConfig& config, Image& out) {
  const SceneInfo* scene = find_scene(side, name);
  if (!scene) {
    out = Image{};
    return false;
  }
  return render_scene(side, scene->fn, params, config, out);
}

bool render_scene(Side side, SceneFn fn, const SceneParams& params, const RenderConfig& config, Image& out) {
  return side == Side::minigl ? minigl_side::render(fn, params, config, out)
                              : mesa_side::render(fn, params, config, out);
}

Agreement compare(const Image& minigl, const Image& mesa, std::uint32_t background_rgba) {
  Agreement a;
  if (!valid(minigl) || !valid(mesa) || minigl.width != mesa.width || minigl.height != mesa.height) {
    a.size_mismatch = true;
    return a;
  }
  const std::size_t n = static_cast<std::size_t>(minigl.width) * static_cast<std::size_t>(minigl.height);
  std::size_t exact = 0, within1 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t p = pixel(minigl, i), q = pixel(mesa, i);
    int worst = 0;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, channel_diff(p, q, c));
    exact += worst == 0;
    within1 += worst <= 1;
    a.max_channel_diff = std::max(a.max_channel_diff, worst);
    const bool touched_p = p != background_rgba, touched_q = q != background_rgba;
    a.coverage_mismatches += touched_p != touched_q;
    a.covered += touched_p || touched_q;
  }
  a.pixels = n;
  a.exact = static_cast<double>(exact) / static_cast<double>(n);
  a.within1 = static_cast<double>(within1) / static_cast<double>(n);
  if (minigl.depth.size() == n && mesa.depth.size() == n) {
    a.has_depth = true;
    std::size_t ok = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t d = depth_diff24(minigl.depth[i], mesa.depth[i]);
      ok += d <= 2;
      a.max_depth_diff = std::max(a.max_depth_diff, d);
    }
    a.depth_within2 = static_cast<double>(ok) / static_cast<double>(n);
  }
  return a;
}

Agreement render_and_compare(const std::string& name, const SceneParams& params, const RenderConfig& config,
                             Image* minigl_out, Image* mesa_out, std::uint32_t background_rgba) {
  Image local_minigl, local_mesa;
  Image& m = minigl_out ? *minigl_out : local_minigl;
  Image& r = mesa_out ? *mesa_out : local_mesa;
  const bool ok_minigl = render(Side::minigl, name, params, config, m);
  const bool ok_mesa = render(Side::mesa, name, params, config, r);
  if (!ok_minigl || !ok_mesa) {
    std::fprintf(stderr, "harness: cannot render scene '%s' (%dx%d) on %s\n", name.c_str(), params.width,
                 params.height, !ok_minigl ? (!ok_mesa ? "either side" : "miniGL") : "Mesa");
    Agreement a;
    a.size_mismatch = true;
    return a;
  }
  return compare(m, r, background_rgba);
}

std::string describe(const Agreement& a) {
  if (a.size_mismatch) return "no comparison: an image is missing or the sizes differ";
  char buf[256];
  int len = std::snprintf(buf, sizeof buf, "%zu px | exact %.3f%% | +-1 %.3f%% | max %d | coverage %zu of %zu",
                          a.pixels, 100.0 * a.exact, 100.0 * a.within1, a.max_channel_diff, a.coverage_mismatches,
                          a.covered);
  if (a.has_depth && len > 0 && static_cast<std::size_t>(len) < sizeof buf)
    std::snprintf(buf + len, sizeof buf - static_cast<std::size_t>(len), " | depth<=2 %.3f%% (max %u)",
                  100.0 * a.depth_within2, a.max_depth_diff);
  return buf;
}

std::string output_root() {
  if (const char* env = std::getenv("MGL_TEST_OUTPUT"); env && *env) return env;
  return MGL_TEST_OUTPUT_DIR;
}

bool write_png(const std::string& path, const Image& image) {
  if (!valid(image)) return false;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    std::fclose(f);
    return false;
  }
  // libpng reports errors by longjmp; nothing with a destructor lives in this frame
  // between here and the end of writing.
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // The image is bottom row first; PNG wants the top row first.
  const std::size_t stride = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.rgba.data()) +
                                        static_cast<std::size_t>(image.height - 1 - y) * stride;
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(f) == 0;
}

std::string write_failure_images(const std::string& label, const Image& minigl, const Image& mesa,
                                 std::uint32_t background_rgba) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(output_root()) / sanitize(label);
  std::error_code ec;
  fs::create_directories(dir, ec);
  write_png((dir / "minigl.png").string(), minigl);
  write_png((dir / "mesa.png").string(), mesa);
  if (valid(minigl) && valid(mesa) && minigl.width == mesa.width && minigl.height == mesa.height) {
    const std::size_t n = static_cast<std::size_t>(minigl.width) * static_cast<std::size_t>(minigl.height);
    Image diff;
    diff.width = minigl.width;
    diff.height = minigl.height;
    diff.rgba.assign(n * 4, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t p = pixel(minigl, i), q = pixel(mesa, i);
      std::uint8_t* out = diff.rgba.data() + i * 4;
      out[3] = 255;
      const bool touched_p = p != background_rgba, touched_q = q != background_rgba;
      if (touched_p != touched_q) {
        out[0] = touched_p ? 255 : 0;  // red: only miniGL drew here; green: only Mesa
        out[1] = touched_q ? 255 : 0;
        continue;
      }
      int worst = 0;
      for (int c = 0; c < 4; ++c) worst = std::max(worst, channel_diff(p, q, c));
      out[0] = out[1] = out[2] = static_cast<std::uint8_t>(std::min(255, worst * 32));
    }
    write_png((dir / "diff.png").string(), diff);
    if (minigl.depth.size() == n && mesa.depth.size() == n) {
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t d = depth_diff24(minigl.depth[i], mesa.depth[i]);
        std::uint8_t* out = diff.rgba.data() + i * 4;
        out[0] = out[1] = out[2] = static_cast<std::uint8_t>(std::min<std::uint32_t>(255, d * 32));
      }
      write_png((dir / "depth_diff.png").string(), diff);
    }
    if (std::FILE* f = std::fopen((dir / "summary.txt").string().c_str(), "w")) {
      std::fprintf(f, "%s\nminiGL: %s\nMesa: %s\n", describe(compare(minigl, mesa, background_rgba)).c_str(),
                   minigl.renderer.c_str(), mesa.renderer.c_str());
      std::fclose(f);
    }
  }
  return dir.string();
}

}  // namespace mgl::harness
