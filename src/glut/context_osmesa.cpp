// Window surfaces on Mesa's OSMesa, for the Mesa build of this GLUT layer (the same
// sources compiled against Mesa's headers): the reference a GLUT program's miniGL
// rendering is compared with.
#include "glut_internal.hpp"

#include <GL/osmesa.h>

namespace miniglut {
namespace {

class OSMesaSurface final : public Surface {
public:
  OSMesaSurface(OSMesaContext ctx, int w, int h) : ctx_(ctx) { allocate(w, h); }
  ~OSMesaSurface() override {
    if (OSMesaGetCurrentContext() == ctx_)
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  bool make_current() override {
    return OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) != 0;
  }
  bool resize(int w, int h) override {
    allocate(w, h);
    return make_current();
  }
  void read(std::vector<std::uint8_t> &rgba) override {
    if (OSMesaGetCurrentContext() == ctx_)
      glFinish();
    rgba = buffer_;
  }

private:
  void allocate(int w, int h) {
    width_ = w;
    height_ = h;
    buffer_.assign(static_cast<size_t>(w) * h * 4, 0);
  }
  OSMesaContext ctx_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;
};

} // namespace

std::unique_ptr<Surface> create_surface(unsigned mode, int width, int height, std::string &error) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, (mode & GLUT_DEPTH) ? 24 : 0, (mode & GLUT_STENCIL) ? 8 : 0,
                                             (mode & GLUT_ACCUM) ? 16 : 0, nullptr);
  if (!ctx) {
    error = "OSMesaCreateContextExt failed";
    return nullptr;
  }
  auto surface = std::make_unique<OSMesaSurface>(ctx, width, height);
  if (!surface->make_current()) {
    error = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  return surface;
}

void release_current() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
const char *backend_name() { return "Mesa"; }

} // namespace miniglut
