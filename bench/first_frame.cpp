// The first frame of a fresh process: create an OSMesa context, render one frame of the
// triangle workload, exit. Built twice, as minigl-first-frame (linked with miniGL only)
// and mesa-first-frame (linked with Mesa only), so each process pays exactly its own
// library's loading and start-up; bench/run.sh measures their wall time and peak memory
// from outside. It also prints its own split of the time from main() on, as wall time
// and as the process's CPU time (all threads), which a loaded machine inflates less,
// and the page faults of each part (ru_minflt: each costs microseconds on these machines).
#include "bench_side.hpp"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>

#define MGL_BENCH_CAT2(a, b) a##b
#define MGL_BENCH_CAT(a, b) MGL_BENCH_CAT2(a, b)

int main(int argc, char** argv) {
  int width = 512, height = 512;
  if (argc == 3) {
    width = std::atoi(argv[1]);
    height = std::atoi(argv[2]);
  }
  if (argc != 1 && argc != 3) {
    std::fprintf(stderr, "usage: %s [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  struct Stamp {
    double wall_ms, cpu_ms;
    long faults;
  };
  const auto now = [] {
    timespec wall{}, cpu{};
    clock_gettime(CLOCK_MONOTONIC, &wall);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu);
    const auto ms = [](const timespec& t) {
      return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
    };
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return Stamp{ms(wall), ms(cpu), usage.ru_minflt};
  };

  const Stamp t0 = now();
  auto side = mgl::bench::MGL_BENCH_CAT(make_side_, MGL_BENCH_SIDE)();
  if (!side->create(width, height)) {
    std::fprintf(stderr, "%s: cannot create a %dx%d context\n", argv[0], width, height);
    return 1;
  }
  const Stamp t1 = now();
  if (!side->prepare("triangles")) {
    std::fprintf(stderr, "%s: GL error while preparing\n", argv[0]);
    return 1;
  }
  const Stamp t2 = now();
  side->frame();
  const Stamp t3 = now();
  const unsigned error = side->error();
  side->destroy();
  const Stamp t4 = now();
  std::printf("%s: ms wall/CPU: context %.1f/%.1f, vertex data %.1f/%.1f, first frame %.1f/%.1f, "
              "main to exit %.1f/%.1f; page faults: before main %ld, context %ld, vertex data %ld, first frame %ld, "
              "exit %ld%s\n",
              side->name(), t1.wall_ms - t0.wall_ms, t1.cpu_ms - t0.cpu_ms, t2.wall_ms - t1.wall_ms,
              t2.cpu_ms - t1.cpu_ms, t3.wall_ms - t2.wall_ms, t3.cpu_ms - t2.cpu_ms, t4.wall_ms - t0.wall_ms,
              t4.cpu_ms - t0.cpu_ms, t0.faults, t1.faults - t0.faults, t2.faults - t1.faults, t3.faults - t2.faults,
              t4.faults - t3.faults, error ? ", GL error" : "");
  return error ? 1 : 0;
}
