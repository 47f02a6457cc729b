// A recording GL for GLU tests: the test executable defines the GL commands GLU calls,
// under both names (gl* as Debian's libGLU calls them, mgl* as miniGL's GLU calls
// them), and each records its call with its arguments' bits instead of drawing. The
// dynamic linker binds both GLU libraries' calls to these definitions (the executable
// comes first in symbol lookup), so one test sees exactly what each GLU sends to GL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mgl::glu_test {

// One recorded call: the command's name, which library's name was called (gl or mgl),
// and the arguments as 64-bit patterns (floats widened bit-exactly to their own bits).
struct Call {
  const char* name;
  bool mgl;
  std::vector<std::uint64_t> args;
  std::vector<std::uint8_t> data;  // pixel data passed by pointer (glTexImage*)
  bool operator==(const Call& o) const;
};

struct Recording {
  std::vector<Call> calls;
  // The GL state GLU queries: the pixel-store modes (glPixelStorei sets them,
  // glGetIntegerv reads them), the largest texture, and whether proxies report it.
  int max_texture_size = 1024;
  int unpack[8] = {4, 0, 0, 0, 0, 0, 0, 0};  // alignment, row length, skip rows, skip pixels, lsb, swap, skip images, image height
  int pack[8] = {4, 0, 0, 0, 0, 0, 0, 0};
  int proxy_width = 0;  // what the last proxy glTexImage would hold
  // What NURBS asks GL for (GLU_AUTO_LOAD_MATRIX): the matrices and the viewport.
  float modelview[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float projection[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  int viewport[4] = {0, 0, 100, 100};
  int polygon_mode[2] = {0x1B02, 0x1B02};  // GL_FILL
};

extern Recording* g_recording;

// Starts recording into `r` (nullptr: stop).
void record_into(Recording* r);

std::string describe(const Call& c);

// The index of the first call where a and b differ (a.size() if equal, i.e. same length
// and no difference); a readable line about it in `why`.
std::size_t first_difference(const std::vector<Call>& a, const std::vector<Call>& b, std::string& why);

}  // namespace mgl::glu_test
