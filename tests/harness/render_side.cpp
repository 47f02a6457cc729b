// The renderer of one side, compiled twice: with miniGL's include directories and
// MGL_SCENE_SIDE=minigl (so OSMesa* and gl* mean miniGL's mgl* exports), and with the
// system headers and MGL_SCENE_SIDE=mesa (Mesa's libOSMesa). The text is identical so
// that both sides are driven by exactly the same call sequence.
#include <GL/osmesa.h>

#include "render_side.hpp"

#include <cstddef>
#include <vector>

#ifndef MGL_SCENE_SIDE
#error "MGL_SCENE_SIDE must be defined to minigl or mesa by the build"
#endif

#define MGL_HARNESS_CAT2(a, b) a##b
#define MGL_HARNESS_CAT(a, b) MGL_HARNESS_CAT2(a, b)

namespace mgl::harness::MGL_HARNESS_CAT(MGL_SCENE_SIDE, _side) {

bool render(SceneFn fn, const SceneParams& params, const RenderConfig& config, Image& out) {
  out = Image{};
  if (!fn || params.width <= 0 || params.height <= 0) return false;
  OSMesaContext ctx =
      OSMesaCreateContextExt(OSMESA_RGBA, config.depth_bits, config.stencil_bits, config.accum_bits, nullptr);
  if (!ctx) return false;
  const std::size_t count = static_cast<std::size_t>(params.width) * static_cast<std::size_t>(params.height);
  // Cleared to a value no scene uses, so a scene that forgets glClear shows up.
  std::vector<GLubyte> buffer(count * 4, 0x5A);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, params.width, params.height)) {
    OSMesaDestroyContext(ctx);
    return false;
  }
  if (const GLubyte* r = glGetString(GL_RENDERER)) out.renderer = reinterpret_cast<const char*>(r);

  SceneParams scene_params = params;
  scene_params.values = &out.values;
  fn(scene_params);
  out.gl_error = glGetError();
  glFinish();

  out.width = params.width;
  out.height = params.height;
  out.rgba.assign(count * 4, 0);
  // Whatever pixel-store state the scene left, read back tightly packed.
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
  glReadPixels(0, 0, params.width, params.height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  GLint depth_bits = 0, stencil_bits = 0;
  glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
  glGetIntegerv(GL_STENCIL_BITS, &stencil_bits);
  out.depth_bits = depth_bits;
  out.stencil_bits = stencil_bits;
  if (config.depth_bits > 0 && depth_bits > 0) {
    out.depth.assign(count, 0);
    glReadPixels(0, 0, params.width, params.height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, out.depth.data());
  }
  const bool read_ok = glGetError() == GL_NO_ERROR;

  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(ctx);
  return read_ok;
}

}  // namespace mgl::harness::MGL_HARNESS_CAT(MGL_SCENE_SIDE, _side)
