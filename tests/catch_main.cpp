// The one Catch2 main of every test executable (compiled once, see tests/CMakeLists.txt).
// Test programs whose cases depend on what registers at static initialization (one case
// per registered scene) add them from a hook that runs here, after all of it.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "catch_hooks.hpp"

namespace mgl_test {

std::vector<void (*)()>& before_session() {
  static std::vector<void (*)()> hooks;
  return hooks;
}

}  // namespace mgl_test

int main(int argc, char** argv) {
  for (void (*hook)() : mgl_test::before_session()) hook();
  return Catch::Session().run(argc, argv);
}
