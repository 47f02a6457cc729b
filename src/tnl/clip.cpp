#include "tnl/clip.hpp"

#include "state/matrix_inverse.hpp"

namespace mgl::tnl {

glm::vec4 clip_space_plane(const glm::vec4& e, const glm::mat4& projection, unsigned& flags) {
  return row_times(e, gl_inverse(projection, flags));
}

}  // namespace mgl::tnl
