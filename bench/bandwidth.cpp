// The machine's physical limit for clears and fills: memset and memcpy bandwidth over
// buffers the size of a colour + depth buffer (8 bytes per pixel) at the bench's two
// sizes, on one thread and on every core. docs/performance.md compares miniGL's clear
// and fill figures with these.
#include <algorithm>
#include <barrier>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

// Median over `reps` of one pass over `bytes` split among `threads` threads, in GB/s.
// The threads are started once; each pass begins and ends at a barrier.
template <typename Pass>
double measure(std::size_t bytes, int threads, int reps, Pass pass) {
  std::vector<double> rates;
  const std::size_t chunk = bytes / static_cast<std::size_t>(threads);
  std::barrier sync(threads);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int r = 0; r < reps; ++r) {
        sync.arrive_and_wait();
        pass(static_cast<std::size_t>(t) * chunk, chunk);
        sync.arrive_and_wait();
      }
    });
  for (int r = 0; r < reps; ++r) {
    sync.arrive_and_wait();
    const auto t0 = Clock::now();
    pass(0, chunk);
    sync.arrive_and_wait();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    rates.push_back(static_cast<double>(chunk * static_cast<std::size_t>(threads)) / s * 1e-9);
  }
  for (std::thread& t : pool) t.join();
  std::sort(rates.begin(), rates.end());
  return rates[rates.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(3, std::atoi(argv[1])) : 21;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::printf("# memory bandwidth, GB/s (median of %d passes; a thread per core = %d); buffers of 8 bytes per pixel\n",
              reps, cores);
  std::printf("size,bytes,threads,memset_gbs,memcpy_gbs,clear_bound_ms\n");
  for (const auto& [w, h] : {std::pair{512, 512}, std::pair{1920, 1080}}) {
    const std::size_t bytes = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 8u;
    std::vector<unsigned char> a(bytes, 1), b(bytes, 2);  // touched before timing
    for (const int threads : {1, cores}) {
      const double set = measure(bytes, threads, reps, [&](std::size_t at, std::size_t n) {
        std::memset(a.data() + at, static_cast<int>(at & 0x7F), n);
      });
      const double copy = measure(bytes, threads, reps, [&](std::size_t at, std::size_t n) {
        std::memcpy(b.data() + at, a.data() + at, n);
      });
      // A colour + depth clear writes `bytes` once: its time at memset speed.
      std::printf("%dx%d,%zu,%d,%.1f,%.1f,%.3f\n", w, h, bytes, threads, set, copy,
                  static_cast<double>(bytes) / (set * 1e9) * 1e3);
      if (threads == cores) break;
    }
  }
  return 0;
}
