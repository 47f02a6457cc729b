// A scene is a function of plain GL calls, written once and compiled twice: against
// miniGL's headers (GL/gl.h maps gl* onto mgl*) and against Mesa's. Each compilation
// registers the scene under the same name in its own side's registry, so the harness
// can render it through both implementations in one process.
//
// A scene file includes <GL/gl.h> and this header and defines scenes with MGL_SCENE:
//
//   MGL_SCENE(smooth_triangle, "One smooth-shaded triangle") {
//     glClear(GL_COLOR_BUFFER_BIT);
//     glBegin(GL_TRIANGLES); ... glEnd();
//   }
//
// The body sees `const SceneParams& p` (size, seed). The context is already current
// with the viewport set to the whole drawable; the scene sets all other state it needs.
// The build defines MGL_SCENE_SIDE to `minigl` or `mesa` for the two compilations.
#pragma once

#include <string>
#include <vector>

namespace mgl::harness {

struct SceneParams {
  int width = 256;
  int height = 256;
  unsigned seed = 1;
};

using SceneFn = void (*)(const SceneParams&);

struct SceneInfo {
  const char* name;
  const char* description;
  SceneFn fn;
};

enum class Side { minigl, mesa };

// Scenes registered by one side, in registration order.
std::vector<SceneInfo>& scene_registry(Side side);
const SceneInfo* find_scene(Side side, const std::string& name);

struct SceneRegistrar {
  SceneRegistrar(Side side, const char* name, const char* description, SceneFn fn) {
    scene_registry(side).push_back(SceneInfo{name, description, fn});
  }
};

}  // namespace mgl::harness

#ifndef MGL_SCENE_SIDE
#error "MGL_SCENE_SIDE must be defined to minigl or mesa by the build"
#endif

#define MGL_SCENE(name, description)                                                                   \
  static void mgl_scene_##name(const ::mgl::harness::SceneParams& p);                                 \
  static const ::mgl::harness::SceneRegistrar mgl_scene_registrar_##name(                             \
      ::mgl::harness::Side::MGL_SCENE_SIDE, #name, description, &mgl_scene_##name);                    \
  static void mgl_scene_##name([[maybe_unused]] const ::mgl::harness::SceneParams& p)
