// The side-neutral half of the scene interface: parameters, the scene function type,
// the two registries. Code that only drives the harness (tests, tools) includes this
// through harness.hpp; scene files include scene.hpp, which adds the MGL_SCENE macro
// and needs MGL_SCENE_SIDE.
#pragma once

#include <string>
#include <vector>

namespace mgl::harness {

struct SceneParams {
  int width = 256;
  int height = 256;
  unsigned seed = 1;
  // Where a scene may record values it queried (glGet*, glGetError); the harness points
  // it at Image::values, so query results can be compared between the two sides too.
  std::vector<double>* values = nullptr;
  // Scenes made of numbered batches (the random-state scenes) draw only batches
  // first_batch to end_batch - 1: reducing a disagreement asks for a prefix, then one.
  int first_batch = 0;
  int end_batch = 1 << 30;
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
