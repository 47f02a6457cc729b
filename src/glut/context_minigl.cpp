// Window surfaces on miniGL's own context API (include/minigl/minigl.h): each window a
// context rendering into a buffer this surface owns (the front of a double-buffered
// context, whose back the context owns), so rebinding it (glutSetWindow) keeps the
// pixels.
#include "glut_internal.hpp"

#include <minigl.h>

namespace miniglut {
namespace {

class MiniglSurface final : public Surface {
public:
  MiniglSurface(MGLcontext *ctx, int w, int h) : ctx_(ctx) { allocate(w, h); }
  ~MiniglSurface() override {
    if (mglGetCurrentContext() == ctx_)
      mglMakeCurrent(nullptr, nullptr, 0, 0);
    mglDestroyContext(ctx_);
  }
  bool make_current() override { return mglMakeCurrent(ctx_, buffer_.data(), width_, height_) != 0; }
  bool resize(int w, int h) override {
    allocate(w, h);
    return make_current();
  }
  void read(std::vector<std::uint8_t> &rgba) override {
    rgba.resize(static_cast<size_t>(width_) * height_ * 4);
    mglReadColor(ctx_, rgba.data());
  }
  // The front is buffer_, bottom row first and tightly packed as read() returns pixels.
  void swap(std::vector<std::uint8_t> &rgba) override {
    mglSwapBuffers(ctx_);
    rgba = buffer_;
  }

private:
  void allocate(int w, int h) {
    width_ = w;
    height_ = h;
    buffer_.assign(static_cast<size_t>(w) * h * 4, 0);
  }
  MGLcontext *ctx_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;
};

} // namespace

std::unique_ptr<Surface> create_surface(unsigned mode, int width, int height, std::string &error) {
  MGLconfig config;
  mglDefaultConfig(&config);
  config.depth_bits = (mode & GLUT_DEPTH) ? 24 : 0;
  config.stencil_bits = (mode & GLUT_STENCIL) ? 8 : 0;
  config.accum_bits = (mode & GLUT_ACCUM) ? 16 : 0;
  config.double_buffer = (mode & GLUT_DOUBLE) ? 1 : 0;
  MGLcontext *ctx = mglCreateContext(&config);
  if (!ctx) {
    error = "mglCreateContext refused the configuration";
    return nullptr;
  }
  auto surface = std::make_unique<MiniglSurface>(ctx, width, height);
  if (!surface->make_current()) {
    error = "mglMakeCurrent failed";
    return nullptr;
  }
  return surface;
}

void release_current() { mglMakeCurrent(nullptr, nullptr, 0, 0); }
const char *backend_name() { return "miniGL"; }

} // namespace miniglut
