// The attribute stacks of glPushAttrib/glPopAttrib and glPushClientAttrib/
// glPopClientAttrib (GL 1.5 § 6.1.14). A frame stores the state of the groups its mask
// named; which state belongs to which group is written once, in src/api/attrib.cpp
// (`transfer_groups`), so new state joins its group there and nowhere else.
#pragma once

#include <GL/gl.h>

#include <memory>
#include <vector>

namespace mgl {

inline constexpr int kMaxAttribStackDepth = 16;        // GL_MAX_ATTRIB_STACK_DEPTH, as Mesa
inline constexpr int kMaxClientAttribStackDepth = 16;  // GL_MAX_CLIENT_ATTRIB_STACK_DEPTH

struct AttribFrame;        // the server groups' state (src/api/attrib.cpp)
struct ClientAttribFrame;  // the client groups' state

struct AttribStacks {
  std::vector<std::unique_ptr<AttribFrame>> server;
  std::vector<std::unique_ptr<ClientAttribFrame>> client;

  AttribStacks();
  ~AttribStacks();
  AttribStacks(const AttribStacks&) = delete;
  AttribStacks& operator=(const AttribStacks&) = delete;
};

}  // namespace mgl
