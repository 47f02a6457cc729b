// Random differential scenes (#19): each seed draws the batches of random state that
// tests/scenes/random_state.hpp makes of it, through miniGL and through Mesa, and the
// images must agree: at least 99.9 % of the pixels within +-1 and, when every batch
// is flat-shaded, no pixel covered by one side only. A seed that disagrees is reduced
// to the first batch at which the images part, then to that batch alone, and printed as
// the GL state that reproduces it.
//
// The cases are hidden ([.]): CI runs case 1 over the seeds in which every seed agrees
// (tests/render/CMakeLists.txt sets MGL_RANDOM_FIRST_SEED and MGL_RANDOM_SEEDS per
// shard); the disagreements that keep the range short are in docs/random-state.md. Run by hand:
//   build-release/tests/render/random_state_test "[random]"
//   MGL_RANDOM_SEEDS=2000 MGL_RANDOM_FIRST_SEED=1 build-release/tests/render/random_state_test "[random]"
// (MGL_RANDOM_SEEDS seeds per case, from MGL_RANDOM_FIRST_SEED on).
#include <catch2/catch.hpp>

#include "catch_hooks.hpp"
#include "harness.hpp"
#include "random_state.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace mgl;

namespace {

constexpr int kCases = 6;
constexpr int kSeedsPerCase = 50;
constexpr int kBatches = random_state::kBatches;
constexpr int kSize = 64;

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

bool agrees(const harness::Agreement& a, bool flat) {
  if (a.size_mismatch) return false;
  if (flat && a.coverage_mismatches != 0) return false;
  return a.within1 >= 0.999;
}

harness::Agreement run(unsigned seed, int first, int end) {
  harness::SceneParams params;
  params.width = params.height = kSize;
  params.seed = seed;
  params.first_batch = first;
  params.end_batch = end;
  return harness::render_and_compare("random_state", params, harness::RenderConfig{});
}

// Whether batches first..end-1 of the seed are all flat-shaded.
bool all_flat(unsigned seed, int first, int end) {
  for (int i = first; i < end; ++i)
    if (!random_state::make_batch(seed, i).flat) return false;
  return true;
}

// Returns whether the seed agrees; prints the reduced state when it does not.
bool check_seed(unsigned seed) {
  const harness::Agreement whole = run(seed, 0, kBatches);
  if (agrees(whole, all_flat(seed, 0, kBatches))) return true;
  int part = kBatches - 1;
  for (int k = 1; k <= kBatches; ++k)
    if (!agrees(run(seed, 0, k), all_flat(seed, 0, k))) {
      part = k - 1;
      break;
    }
  const harness::Agreement alone = run(seed, part, part + 1);
  const bool alone_agrees = agrees(alone, all_flat(seed, part, part + 1));
  std::printf("random state seed %u disagrees: %s\n  first at batch %d; that batch alone %s: %s\n%s", seed,
              harness::describe(whole).c_str(), part, alone_agrees ? "agrees" : "disagrees",
              harness::describe(alone).c_str(), random_state::describe(random_state::make_batch(seed, part)).c_str());
  std::fflush(stdout);
  return false;
}

const mgl_test::BeforeSession register_cases([] {
  for (int c = 0; c < kCases; ++c)
    mgl_test::add_test_case("random state: seeds of case " + std::to_string(c + 1) + " agree with Mesa",
                            "[.][random]", [c] {
                              const int per_case = env_int("MGL_RANDOM_SEEDS", kSeedsPerCase);
                              const int first = env_int("MGL_RANDOM_FIRST_SEED", 1) + c * per_case;
                              int failed = 0;
                              for (int s = first; s < first + per_case; ++s)
                                failed += check_seed(static_cast<unsigned>(s)) ? 0 : 1;
                              std::printf("random state: seeds %d-%d, %d disagree\n", first, first + per_case - 1,
                                          failed);
                              CHECK(failed == 0);
                            });
});

}  // namespace
