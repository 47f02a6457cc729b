// The two scene registries. Side-neutral: it sees no GL header, so both compilations
// of every scene file register into the same pair of lists.
#include "scene_types.hpp"

namespace mgl::harness {

std::vector<SceneInfo>& scene_registry(Side side) {
  // Function-local statics, so registrars in any translation unit may run first.
  static std::vector<SceneInfo> minigl_scenes;
  static std::vector<SceneInfo> mesa_scenes;
  return side == Side::minigl ? minigl_scenes : mesa_scenes;
}

const SceneInfo* find_scene(Side side, const std::string& name) {
  for (const SceneInfo& s : scene_registry(side))
    if (name == s.name) return &s;
  return nullptr;
}

}  // namespace mgl::harness
