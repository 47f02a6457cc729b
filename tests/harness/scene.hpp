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
// The build defines MGL_SCENE_SIDE to `minigl` or `mesa` for the two compilations
// (CMake: mgl_add_scenes(<target> <sources...>), see tests/harness/MglScenes.cmake).
// Helpers shared by scene files belong in an anonymous namespace: the same inline
// function compiled against both headers would otherwise be one symbol with two bodies.
#pragma once

#include "scene_types.hpp"

#ifndef MGL_SCENE_SIDE
#error "MGL_SCENE_SIDE must be defined to minigl or mesa by the build"
#endif

#define MGL_SCENE(name, description)                                                                   \
  static void mgl_scene_##name(const ::mgl::harness::SceneParams& p);                                 \
  static const ::mgl::harness::SceneRegistrar mgl_scene_registrar_##name(                             \
      ::mgl::harness::Side::MGL_SCENE_SIDE, #name, description, &mgl_scene_##name);                    \
  static void mgl_scene_##name([[maybe_unused]] const ::mgl::harness::SceneParams& p)
