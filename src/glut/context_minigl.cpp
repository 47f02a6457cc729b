// Window surfaces on miniGL's own context API (include/minigl/minigl.h): each window a
// context rendering into a buffer this surface owns (the front of a double-buffered
// context, whose back the context owns), so rebinding it (glutSetWindow) keeps the
// pixels. A glFlush of front-buffer drawing hands the front to the window
// (mglFrontBufferFunc), as GLX presents it.
#include "glut_internal.hpp"

#include <minigl.h>

namespace miniglut {
namespace {

class MiniglSurface final : public Surface {
public:
  MiniglSurface(MGLcontext *ctx, int w, int h) : ctx_(ctx) {
    allocate(w, h);
    mglFrontBufferFunc(ctx_, front_flushed, this);
  }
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
    front_pending_ = false;
  }
  bool take_front(std::vector<std::uint8_t> &rgba) override {
    if (!front_pending_)
      return false;
    front_pending_ = false;
    rgba.swap(front_);
    return true;
  }

private:
  // glFlush or glFinish with the front drawn into: what the window shows now.
  static void front_flushed(MGLcontext *, void *data) {
    auto *self = static_cast<MiniglSurface *>(data);
    self->front_ = self->buffer_;
    self->front_pending_ = true;
  }
  void allocate(int w, int h) {
    front_pending_ = false;
    width_ = w;
    height_ = h;
    buffer_.assign(static_cast<size_t>(w) * h * 4, 0);
  }
  MGLcontext *ctx_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::vector<std::uint8_t> front_; // the front as the last glFlush of front drawing left it
  bool front_pending_ = false;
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
