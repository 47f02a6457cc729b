// The windowed backend where GLFW is not built in (and in the Mesa build of this layer):
// every run is headless.
#include "glut_internal.hpp"

namespace miniglut {

bool windowed_start() { return false; }
long long windowed_elapsed_ms() { return 0; }
void windowed_poll(double) {}
void windowed_present(Window &, const std::vector<std::uint8_t> &) {}
bool windowed_screenshot(Window &, std::vector<std::uint8_t> &, int &, int &) { return false; }
void windowed_destroy(Window &) {}

} // namespace miniglut
