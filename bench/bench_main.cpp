// minigl-bench: times miniGL and Mesa (OSMesa, llvmpipe) on the same workloads in one
// process and prints both and their ratio. Each side has its own context on its own
// buffer; after warm-up frames, rounds alternate between the sides (which side goes
// first alternates too) so that the machine's drift and noise hit both alike. A side's
// figure is the median over rounds of the median frame time within each round.
// See docs/performance.md for how to read the figures and bench/run.sh for the full run.
#include "bench_side.hpp"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

namespace {

using mgl::bench::Side;

struct Size {
  int width, height;
};

struct Options {
  std::vector<Size> sizes;
  std::vector<std::string> workloads;
  int rounds = 5;
  bool rounds_set = false;
  int frames = 0;  // 0: chosen per workload from the warm-up frames
  int warmup = 2;
  bool csv = false;
};

// Automatic frame counts aim at this much time per side and round, within these bounds.
// Workloads whose frames take seconds keep the run to minutes: one frame per round,
// fewer rounds, and warm-up stops after one frame (the first frame's one-off costs are
// what warm-up is for; later frames are steady).
constexpr double kRoundTargetSeconds = 0.25;
constexpr int kMinAutoFrames = 3, kMaxAutoFrames = 50;
constexpr double kOneFrameSeconds = kRoundTargetSeconds;  // at or above: 1 frame per round
constexpr double kSlowFrameSeconds = 1.0;                 // at or above: 1 warm-up frame
constexpr double kSlowRoundSeconds = 2.0;  // a round (both sides) above this: kSlowRounds rounds
constexpr int kSlowRounds = 3;

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: minigl-bench [options]\n"
               "  --size WxH[,WxH...]      sizes to run (repeatable; default 512x512,1920x1080)\n"
               "  --workload NAME[,NAME]   workloads to run (repeatable; default all; see --list)\n"
               "  --rounds N               rounds per workload and size (default 5; 3 when a\n"
               "                           round of both sides takes over %.0f s)\n"
               "  --frames N               timed frames per side and round (default: automatic,\n"
               "                           about %.2f s per round, %d to %d frames; 1 for frames\n"
               "                           over %.2f s)\n"
               "  --warmup N               untimed frames per side first (default 2; 1 for frames\n"
               "                           over %.0f s)\n"
               "  --quick                  smoke test: 1 warm-up frame, 2 rounds of 1 frame\n"
               "  --csv                    comma-separated output, machine details as # comments\n"
               "  --list                   list the workloads and exit\n",
               kSlowRoundSeconds, kRoundTargetSeconds, kMinAutoFrames, kMaxAutoFrames, kOneFrameSeconds,
               kSlowFrameSeconds);
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = s.find(',', start);
    const std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool parse_int(const char* s, int min, int& out) {
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (!end || *end || v < min || v > 1000000) return false;
  out = static_cast<int>(v);
  return true;
}

bool parse_size(const std::string& s, Size& out) {
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384)
    return false;
  out = {w, h};
  return true;
}

bool known_workload(const std::string& name) {
  return std::any_of(mgl::bench::kWorkloads.begin(), mgl::bench::kWorkloads.end(),
                     [&](const auto& w) { return w.name == name; });
}

// Returns 0 to run, 1 for a clean exit (--help, --list), 2 for a usage error.
int parse(int argc, char** argv, Options& o) {
  bool quick = false, rounds_set = false, frames_set = false, warmup_set = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "minigl-bench: %s needs a value\n", a.c_str());
        return nullptr;
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 1;
    } else if (a == "--list") {
      for (const auto& w : mgl::bench::kWorkloads)
        std::printf("%-14.*s %.*s\n", static_cast<int>(w.name.size()), w.name.data(),
                    static_cast<int>(w.description.size()), w.description.data());
      return 1;
    } else if (a == "--size") {
      const char* v = value();
      if (!v) return 2;
      for (const std::string& item : split_list(v)) {
        Size s{};
        if (!parse_size(item, s)) {
          std::fprintf(stderr, "minigl-bench: bad size '%s' (want WxH)\n", item.c_str());
          return 2;
        }
        o.sizes.push_back(s);
      }
    } else if (a == "--workload") {
      const char* v = value();
      if (!v) return 2;
      for (const std::string& item : split_list(v)) {
        if (item == "all") {
          for (const auto& w : mgl::bench::kWorkloads) o.workloads.emplace_back(w.name);
        } else if (!known_workload(item)) {
          std::fprintf(stderr, "minigl-bench: unknown workload '%s' (see --list)\n", item.c_str());
          return 2;
        } else {
          o.workloads.push_back(item);
        }
      }
    } else if (a == "--rounds" || a == "--frames" || a == "--warmup") {
      const char* v = value();
      int n = 0;
      if (!v || !parse_int(v, a == "--warmup" ? 0 : 1, n)) {
        std::fprintf(stderr, "minigl-bench: bad value for %s\n", a.c_str());
        return 2;
      }
      if (a == "--rounds") o.rounds = n, rounds_set = o.rounds_set = true;
      if (a == "--frames") o.frames = n, frames_set = true;
      if (a == "--warmup") o.warmup = n, warmup_set = true;
    } else if (a == "--quick") {
      quick = true;
    } else if (a == "--csv") {
      o.csv = true;
    } else {
      std::fprintf(stderr, "minigl-bench: unknown option '%s'\n", a.c_str());
      usage(stderr);
      return 2;
    }
  }
  if (quick) {
    if (!rounds_set) o.rounds = 2;
    if (!frames_set) o.frames = 1;
    if (!warmup_set) o.warmup = 1;
  }
  if (o.sizes.empty()) o.sizes = {{512, 512}, {1920, 1080}};
  if (o.workloads.empty())
    for (const auto& w : mgl::bench::kWorkloads) o.workloads.emplace_back(w.name);
  return 0;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return in ? one + " " + five + " " + fifteen : "unknown";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

int cpu_count() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
  return 0;
}

const char* env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

double time_frame(Side& side) {
  const auto t0 = std::chrono::steady_clock::now();
  side.frame();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(t1 - t0).count();
}

struct Measurement {
  double median_ms = 0, min_round_ms = 0, max_round_ms = 0;
};

Measurement summarize(const std::vector<double>& round_medians) {
  Measurement m;
  m.median_ms = median(round_medians) * 1e3;
  m.min_round_ms = *std::min_element(round_medians.begin(), round_medians.end()) * 1e3;
  m.max_round_ms = *std::max_element(round_medians.begin(), round_medians.end()) * 1e3;
  return m;
}

double equal_pixel_percent(const Side& a, const Side& b, const Size& s) {
  const std::size_t n = static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height);
  std::size_t equal = 0;
  for (std::size_t i = 0; i < n; ++i) equal += std::memcmp(a.pixels() + 4 * i, b.pixels() + 4 * i, 4) == 0;
  return 100.0 * static_cast<double>(equal) / static_cast<double>(n);
}

void print_header(const Options& o, const Side& minigl, const Side& mesa) {
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  const char* p = o.csv ? "# " : "";
  std::printf("%sminigl-bench: miniGL vs Mesa in one process, %s\n", p, date);
  std::printf("%smachine: %d CPUs available (nproc), CPU model \"%s\", load average %s\n", p, cpu_count(),
              cpu_model().c_str(), load_average().c_str());
  std::printf("%sMesa: GL_RENDERER \"%s\", GL_VERSION \"%s\"\n", p, mesa.gl_string(1).c_str(),
              mesa.gl_string(2).c_str());
  std::printf("%sminiGL: GL_RENDERER \"%s\", GL_VERSION \"%s\"\n", p, minigl.gl_string(1).c_str(),
              minigl.gl_string(2).c_str());
  std::printf("%senvironment: GLIBC_TUNABLES=%s LP_NUM_THREADS=%s\n", p, env_or("GLIBC_TUNABLES", "(unset)"),
              env_or("LP_NUM_THREADS", "(unset)"));
  if (o.frames > 0)
    std::printf("%smethod: %d warm-up frames, %d rounds of %d frames per side", p, o.warmup, o.rounds, o.frames);
  else
    std::printf("%smethod: %d warm-up frames, %d rounds of %d-%d frames per side (about %.2f s; slow workloads "
                "fewer, see rounds x frames)",
                p, o.warmup, o.rounds, kMinAutoFrames, kMaxAutoFrames, kRoundTargetSeconds);
  std::printf(", sides alternating and taking turns to go first\n%smethod: frame = glClear(colour|depth) + "
              "workload + glFinish; ms per frame = median over rounds of the per-round medians\n",
              p);
  std::printf("%smethod: equal px = pixels of the last frame identical on both sides (an agreement check, not "
              "a test)\n",
              p);
  if (o.csv) {
    std::printf("workload,width,height,minigl_ms,mesa_ms,ratio,equal_pixels_pct,rounds,frames,"
                "minigl_min_round_ms,minigl_max_round_ms,mesa_min_round_ms,mesa_max_round_ms\n");
  } else {
    std::printf("\n%-14s %-10s %11s %11s %9s %10s %8s\n", "workload", "size", "miniGL ms", "Mesa ms",
                "ratio", "equal px", "rounds");
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int r = parse(argc, argv, o); r != 0) return r == 1 ? 0 : 2;

  const auto minigl = mgl::bench::make_side_minigl();
  const auto mesa = mgl::bench::make_side_mesa();
  Side* sides[2] = {minigl.get(), mesa.get()};
  bool header_done = false, failed = false;
  int results = 0;

  for (const Size& size : o.sizes) {
    for (Side* s : sides) {
      if (!s->create(size.width, size.height)) {
        std::fprintf(stderr, "minigl-bench: cannot create the %s context at %dx%d\n", s->name(), size.width,
                     size.height);
        return 1;
      }
    }
    if (!header_done) {
      print_header(o, *minigl, *mesa);
      header_done = true;
    }
    char size_name[32];
    std::snprintf(size_name, sizeof size_name, "%dx%d", size.width, size.height);

    for (const std::string& workload : o.workloads) {
      for (Side* s : sides) {
        if (!s->prepare(workload)) {
          std::fprintf(stderr, "minigl-bench: %s: GL error while preparing %s\n", s->name(), workload.c_str());
          failed = true;
        }
      }
      // Warm-up; its last frame also sizes the rounds. With --warmup 0 that frame is
      // still run (and not counted) when the frame count is automatic.
      double last[2] = {0, 0};
      const int warmup = (o.warmup == 0 && o.frames == 0) ? 1 : o.warmup;
      for (int i = 0; i < warmup; ++i) {
        for (int k = 0; k < 2; ++k) last[k] = time_frame(*sides[k]);
        if (o.frames == 0 && std::max(last[0], last[1]) >= kSlowFrameSeconds) break;
      }

      int frames = o.frames, rounds = o.rounds;
      if (frames == 0) {
        const double slowest = std::max(last[0], last[1]);
        if (slowest >= kOneFrameSeconds)
          frames = 1;
        else
          frames = std::clamp(slowest > 0 ? static_cast<int>(std::ceil(kRoundTargetSeconds / slowest)) : 0,
                              kMinAutoFrames, kMaxAutoFrames);
        if (!o.rounds_set && frames * (last[0] + last[1]) > kSlowRoundSeconds) rounds = std::min(rounds, kSlowRounds);
      }

      std::vector<double> round_medians[2];
      std::vector<double> times;
      for (int r = 0; r < rounds; ++r) {
        for (int j = 0; j < 2; ++j) {
          const int k = (r % 2 == 0) ? j : 1 - j;  // alternate which side goes first
          times.clear();
          for (int f = 0; f < frames; ++f) times.push_back(time_frame(*sides[k]));
          round_medians[k].push_back(median(times));
        }
      }
      for (Side* s : sides) {
        if (const unsigned e = s->error(); e != 0) {
          std::fprintf(stderr, "minigl-bench: %s: GL error 0x%04X after %s at %s\n", s->name(), e,
                       workload.c_str(), size_name);
          failed = true;
        }
      }

      const Measurement mg = summarize(round_medians[0]), me = summarize(round_medians[1]);
      const double ratio = me.median_ms > 0 ? mg.median_ms / me.median_ms : 0.0;
      const double equal = equal_pixel_percent(*minigl, *mesa, size);
      if (o.csv) {
        std::printf("%s,%d,%d,%.4f,%.4f,%.4f,%.2f,%d,%d,%.4f,%.4f,%.4f,%.4f\n", workload.c_str(), size.width,
                    size.height, mg.median_ms, me.median_ms, ratio, equal, rounds, frames, mg.min_round_ms,
                    mg.max_round_ms, me.min_round_ms, me.max_round_ms);
      } else {
        char plan[32];
        std::snprintf(plan, sizeof plan, "%dx%d", rounds, frames);
        std::printf("%-14s %-10s %11.3f %11.3f %8.3fx %9.2f%% %8s\n", workload.c_str(), size_name, mg.median_ms,
                    me.median_ms, ratio, equal, plan);
      }
      std::fflush(stdout);
      ++results;
    }
    for (Side* s : sides) s->destroy();
  }

  std::printf("%sminigl-bench: %d results (ratio = miniGL ms / Mesa ms; below 1 means miniGL is faster); "
              "load average %s\n",
              o.csv ? "# " : "\n", results, load_average().c_str());
  return failed ? 1 : 0;
}
