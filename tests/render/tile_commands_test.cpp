// The back end's open set of tile commands (src/backend/tiles.hpp), driven directly:
// a command with a payload runs once in every tile its rectangle reaches, in order with
// clears and across submissions forced by the memory limits, with the same bytes on 1
// and 2 worker threads; masked clears keep what came before them; equal state
// snapshots of one submission share a slot. The expected pixels come from the
// commands' definitions, computed here per pixel.
#include "backend/tiles.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

using namespace mgl;

namespace {

constexpr int kW = 200, kH = 150;

// Copies an image of its rectangle's size (the payload) into the colour buffer,
// XORed with a constant: a stand-in for the pixel-rectangle commands.
struct ImageBody {
  raster::Rect rect;
  const std::uint32_t* image;
  std::uint32_t xor_value;
};

// It counts its pixels in the depth buffer too, as a fragment's depth write would.
void run_image(const void* body, Framebuffer& fb, const raster::Rect& r) {
  const ImageBody& b = *static_cast<const ImageBody*>(body);
  const int w = b.rect.x1 - b.rect.x0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      fb.color_row(y)[x] ^= b.image[(y - b.rect.y0) * w + (x - b.rect.x0)] ^ b.xor_value;
      ++fb.depth_row(y)[x];
    }
}

struct Reference {
  std::vector<std::uint32_t> color = std::vector<std::uint32_t>(kW * kH, 0);
  std::vector<std::uint32_t> depth = std::vector<std::uint32_t>(kW * kH, 0);
  void clear(const raster::Rect& r, std::uint32_t value, std::uint32_t mask) {
    for (int y = std::max(r.y0, 0); y < std::min(r.y1, kH); ++y)
      for (int x = std::max(r.x0, 0); x < std::min(r.x1, kW); ++x)
        color[y * kW + x] = (color[y * kW + x] & ~mask) | (value & mask);
  }
};

struct Drawn {
  std::vector<std::uint32_t> color, front, depth;  // front: with both buffers drawn
};

Drawn draw(int threads, Reference& ref, int commands, bool both_buffers = false) {
  Framebuffer fb;
  SurfaceConfig cfg;
  cfg.double_buffer = both_buffers;
  fb.attach(cfg, nullptr, kW, kH, 0, true);
  if (both_buffers) {
    fb.attach_front(nullptr, 0, true);
    fb.select_color(true, true, false);
  }
  backend::TileBins bins(fb);
  bins.set_threads(threads);
  ref = Reference{};
  std::uint32_t seed = 12345;
  const auto next = [&seed] { return seed = seed * 1664525u + 1013904223u; };
  for (int i = 0; i < commands; ++i) {
    const int x0 = static_cast<int>(next() % (kW + 40)) - 20, y0 = static_cast<int>(next() % (kH + 40)) - 20;
    const raster::Rect r{x0, y0, x0 + 1 + static_cast<int>(next() % 90), y0 + 1 + static_cast<int>(next() % 70)};
    if (i % 7 == 3) {
      backend::ClearCommand c;
      c.rect = r;
      c.color = true;
      c.color_value = next();
      c.color_mask = i % 2 ? 0xFFFFFFFFu : 0x00FF00FFu;
      bins.add_clear(c);
      ref.clear(r, c.color_value, c.color_mask);
      continue;
    }
    const int w = r.x1 - r.x0, h = r.y1 - r.y0;
    auto* image = static_cast<std::uint32_t*>(bins.add_payload(sizeof(std::uint32_t) * w * h));
    REQUIRE(reinterpret_cast<std::uintptr_t>(image) % 16 == 0);
    for (int k = 0; k < w * h; ++k) image[k] = next();
    const ImageBody body{r, image, next()};
    for (int y = std::max(r.y0, 0); y < std::min(r.y1, kH); ++y)
      for (int x = std::max(r.x0, 0); x < std::min(r.x1, kW); ++x)
      {
        ref.color[y * kW + x] ^= image[(y - r.y0) * w + (x - r.x0)] ^ body.xor_value;
        ++ref.depth[y * kW + x];
      }
    bins.add_command(r, sizeof body, run_image, false, [&](void* at) { new (at) ImageBody(body); });
  }
  bins.flush();
  Drawn out;
  const auto rows = [](std::vector<std::uint32_t>& v, auto row) {
    v.resize(kW * kH);
    for (int y = 0; y < kH; ++y) std::memcpy(&v[y * kW], row(y), kW * sizeof(std::uint32_t));
  };
  rows(out.color, [&](int y) { return fb.color_row(y); });
  rows(out.depth, [&](int y) { return fb.depth_row(y); });
  if (both_buffers) {
    fb.select_color(true, false, true);
    rows(out.front, [&](int y) { return fb.read_row(y); });
  }
  return out;
}

}  // namespace

TEST_CASE("backend: tile commands with payloads, in order with masked clears", "[backend]") {
  for (int threads : {1, 2}) {
    // 3,000 commands pass the entry limit (2^17 bin entries), so the bins are
    // submitted on the way and binning goes on in the other set.
    Reference ref;
    const Drawn got = draw(threads, ref, 3000);
    int differ = 0;
    for (std::size_t i = 0; i < got.color.size(); ++i) differ += got.color[i] != ref.color[i];
    INFO("threads " << threads);
    CHECK(differ == 0);
    CHECK(got.depth == ref.depth);
  }
}

// Two colour buffers drawn (GL_FRONT_AND_BACK): every command reaches each buffer once,
// through the submissions forced on the way too, and the depth buffer once.
TEST_CASE("backend: commands run once per colour buffer with two drawn", "[backend]") {
  for (int threads : {1, 2}) {
    Reference ref;
    const Drawn got = draw(threads, ref, 3000, true);
    int differ_back = 0, differ_front = 0;
    for (std::size_t i = 0; i < ref.color.size(); ++i) {
      differ_back += got.color[i] != ref.color[i];
      differ_front += got.front[i] != ref.color[i];
    }
    INFO("threads " << threads);
    CHECK(differ_back == 0);
    CHECK(differ_front == 0);
    CHECK(got.depth == ref.depth);
  }
}

TEST_CASE("backend: equal state snapshots share a slot per submission", "[backend]") {
  Framebuffer fb;
  fb.attach(SurfaceConfig{}, nullptr, 64, 64, 0, true);
  backend::TileBins bins(fb);
  fragment::RasterState a, b;
  b.depth_test = true;
  const raster::Rect clip{0, 0, 64, 64}, other{0, 0, 32, 64};
  const std::uint32_t sa = bins.add_state(a, clip), sb = bins.add_state(b, clip), sc = bins.add_state(a, other);
  CHECK(sa != sb);
  CHECK(sa != sc);
  CHECK(bins.add_state(a, clip) == sa);
  CHECK(bins.add_state(b, clip) == sb);
  fragment::RasterState a2 = a;
  a2.polygon_stipple[77] = 1;  // beyond the fields the hash mixes first
  CHECK(bins.add_state(a2, clip) != sa);
  for (int i = 0; i < 1000; ++i) {
    fragment::RasterState s;
    s.blend.color = static_cast<std::uint32_t>(i);
    const std::uint32_t slot = bins.add_state(s, clip);
    CHECK(bins.add_state(s, clip) == slot);
  }
  bins.flush();
  CHECK(bins.add_state(b, clip) == 0);  // a new submission starts empty
}
