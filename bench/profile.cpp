// One side alone, for profilers: minigl-profile [WORKLOAD [WIDTHxHEIGHT [FRAMES]]] runs
// FRAMES frames of one workload through miniGL only (no Mesa in the process), after one
// warm-up frame, and prints the median frame time. Under `perf record` or
// `valgrind --tool=callgrind` every sample or instruction is miniGL's. Speed is
// compared with Mesa only by minigl-bench; this is for finding where the time goes.
#include "bench_side.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  const std::string workload = argc > 1 ? argv[1] : "triangles";
  int width = 512, height = 512;
  if (argc > 2 && std::sscanf(argv[2], "%dx%d", &width, &height) != 2) {
    std::fprintf(stderr, "usage: %s [WORKLOAD [WIDTHxHEIGHT [FRAMES]]]\n", argv[0]);
    return 2;
  }
  const int frames = argc > 3 ? std::max(1, std::atoi(argv[3])) : 20;
  auto side = mgl::bench::make_side_minigl();
  if (!side->create(width, height) || !side->prepare(workload)) {
    std::fprintf(stderr, "%s: cannot prepare %s at %dx%d\n", argv[0], workload.c_str(), width, height);
    return 1;
  }
  side->frame();
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    side->frame();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + frames / 2, ms.end());
  std::printf("%s %dx%d: %.3f ms per frame (median of %d)%s\n", workload.c_str(), width, height, ms[frames / 2],
              frames, side->error() ? ", GL error" : "");
  side->destroy();
  return 0;
}
