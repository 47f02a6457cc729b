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

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>
#include <vector>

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

// A feature group's scene (random_state.hpp): the first group's batches plus its state.
struct Group {
  unsigned bits;
  std::string scene;
};

harness::Agreement run(const Group& g, unsigned seed, int first, int end) {
  harness::SceneParams params;
  params.width = params.height = kSize;
  params.seed = seed;
  params.first_batch = first;
  params.end_batch = end;
  harness::RenderConfig config;
  if (g.bits & random_state::kRaster) config.accum_bits = 16;
  return harness::render_and_compare(g.scene, params, config);
}

// Whether batches first..end-1 of the seed are all flat-shaded.
bool all_flat(unsigned seed, int first, int end) {
  for (int i = first; i < end; ++i)
    if (!random_state::make_batch(seed, i).flat) return false;
  return true;
}

// Returns whether the seed agrees; prints the reduced state when it does not.
// For a group's seed, the reduction goes one step further: the reduced batch without
// the group's state, which tells whether the group's state is needed for the disagreement.
bool check_seed(const Group& g, unsigned seed) {
  const harness::Agreement whole = run(g, seed, 0, kBatches);
  if (agrees(whole, all_flat(seed, 0, kBatches))) return true;
  int part = kBatches - 1;
  for (int k = 1; k <= kBatches; ++k)
    if (!agrees(run(g, seed, 0, k), all_flat(seed, 0, k))) {
      part = k - 1;
      break;
    }
  const harness::Agreement alone = run(g, seed, part, part + 1);
  const bool alone_agrees = agrees(alone, all_flat(seed, part, part + 1));
  const random_state::Batch batch = random_state::make_batch(seed, part);
  std::printf("%s seed %u disagrees: %s\n  first at batch %d; that batch alone %s: %s\n", g.scene.c_str(), seed,
              harness::describe(whole).c_str(), part, alone_agrees ? "agrees" : "disagrees",
              harness::describe(alone).c_str());
  if (g.bits != 0) {
    const harness::Agreement base = run(Group{0, "random_state"}, seed, part, part + 1);
    std::printf("  without the group's state it %s: %s\n", agrees(base, batch.flat) ? "agrees" : "disagrees",
                harness::describe(base).c_str());
  }
  // The group of every feature: the reduced batch with each group's state alone, which
  // sorts the disagreements by the group they need (none alone: an interaction).
  for (std::size_t i = 1; i + 1 < std::size(random_state::kGroups); ++i) {
    const unsigned bit = random_state::kGroups[i];
    if (g.bits == bit || (g.bits & bit) == 0) continue;
    const Group one{bit, std::string("random_state_") + random_state::kGroupNames[i]};
    const harness::Agreement a = run(one, seed, part, part + 1);
    std::printf("  with the %s state alone it %s: %s\n", random_state::kGroupNames[i],
                agrees(a, batch.flat) ? "agrees" : "disagrees", harness::describe(a).c_str());
  }
  std::printf("%s%s", random_state::describe(batch).c_str(),
              random_state::describe(random_state::make_extras(seed, part, g.bits, batch)).c_str());
  std::fflush(stdout);
  return false;
}

int check_seeds(const Group& g, int first, int count) {
  int failed = 0;
  for (int s = first; s < first + count; ++s) failed += check_seed(g, static_cast<unsigned>(s)) ? 0 : 1;
  std::printf("%s: seeds %d-%d, %d disagree\n", g.scene.c_str(), first, first + count - 1, failed);
  std::fflush(stdout);
  return failed;
}

// The scenes of the generator's findings (tests/scenes/finding_scenes.cpp) at 128x128:
// each settled one must agree with Mesa pixel for pixel, and each documented departure
// must still depart by its recorded figure (expected-differences.txt), so that the figure
// is measured again when either side changes.
struct Finding {
  const char* scene;
  unsigned seed;
  double exact;  // 1: settled in miniGL; below 1: the departure's recorded fraction
  // Where Mesa's image reads memory it never wrote (valgrind: uninitialised values from a
  // stack allocation in libOSMesa reach these scenes), a few of its pixels change from run
  // to run: about 1 run in 20 for seed 5, 1 in 60 for seed 3, under load or not, with
  // LP_NUM_THREADS=0 too. Then Mesa renders kMesaRuns times and each pixel takes the value
  // most runs gave, and the recorded fraction is against that.
  bool mesa_undefined = false;
};

constexpr int kMesaRuns = 5;

// Per pixel, the colour and depth most of `runs` agree on (the first of a tie).
harness::Image majority(const std::vector<harness::Image>& runs) {
  harness::Image out = runs.front();
  const std::size_t n = out.rgba.size() / 4;
  const auto same = [&](const harness::Image& a, const harness::Image& b, std::size_t i) {
    return std::equal(a.rgba.begin() + 4 * i, a.rgba.begin() + 4 * i + 4, b.rgba.begin() + 4 * i) &&
           (a.depth.empty() || a.depth[i] == b.depth[i]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t best = 0, best_votes = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      std::size_t votes = 0;
      for (const harness::Image& other : runs) votes += same(runs[r], other, i) ? 1 : 0;
      if (votes > best_votes) best = r, best_votes = votes;
    }
    std::copy_n(runs[best].rgba.begin() + 4 * i, 4, out.rgba.begin() + 4 * i);
    if (!out.depth.empty()) out.depth[i] = runs[best].depth[i];
  }
  return out;
}

constexpr Finding kFindings[] = {
    {"finding_color_material_after_material", 1, 5980 / 16384.0},  // color-material-after-material
    {"finding_rect_flat_lit", 1, 10976 / 16384.0},                 // rect-flat-provoking-vertex
    {"finding_multidraw_quads_list", 1, 14879 / 16384.0},          // multidraw-quads-in-a-list
    {"finding_color_material_back_only", 1, 11233 / 16384.0},      // color-material-back-only
    {"finding_smooth_lines_filled_faces", 1, 11894 / 16384.0, true},  // smooth-outlines-with-filled-faces
    {"finding_smooth_lines_filled_faces", 2, 1.0},                 // the outline alone
    {"finding_smooth_lines_filled_faces", 3, 12214 / 16384.0, true},  // with smooth points
    {"finding_smooth_lines_filled_faces", 4, 1.0},                 // the corners alone
    {"finding_smooth_lines_filled_faces", 5, 16288 / 16384.0, true},  // the other faces GL_POINT
    {"finding_stipple_unfilled_faces", 1, 13726 / 16384.0},        // stipple-on-unfilled-faces
    {"finding_stipple_unfilled_faces", 2, 15379 / 16384.0},        // front faces GL_LINE
    {"finding_stipple_unfilled_faces", 3, 1.0},                    // no stipple
    {"finding_bitmap_fog", 1, 1.0},  // 88.892 % exact before bitmaps were fogged
    {"finding_bitmap_fog", 2, 1.0},  // 88.892 %
    {"finding_bitmap_fog", 3, 1.0},
    {"finding_bitmap_textured_varying", 1, 0.9150390625},  // bitmap-texture-coordinates
    {"finding_bitmap_textured_varying", 2, 0.830078125},
    {"finding_bitmap_overlap", 1, 0.98828125},  // bitmap-cache-overlap
    {"finding_bitmap_overlap", 2, 1.0},         // with a glFlush after each bitmap
    {"finding_quads_trailing_clipped", 1, 1.0},
    {"finding_quads_trailing_clipped", 2, 1.0},
    {"finding_quads_trailing_clipped", 3, 1.0},
    {"finding_quads_stipple_offset", 1, 1.0},
    {"finding_quads_stipple_offset", 2, 1.0},
    {"finding_quads_stipple_offset", 3, 1.0},
    {"finding_offset_draw_stage", 1, 1.0},  // 97.479 % before the draw module's offset stage
    {"finding_offset_draw_stage", 2, 1.0},
    {"finding_offset_draw_stage", 3, 1.0},
    {"finding_quads_culled_unfilled", 1, 1.0},  // 77.350 % exact before: a culled face takes the other face's mode
    {"finding_quads_culled_unfilled", 2, 1.0},
    {"finding_quads_culled_unfilled", 3, 1.0},
    {"finding_stipple_counter_across_draws", 1, 1.0},  // 99.316 % exact with a counter per draw
    {"finding_stipple_counter_across_draws", 2, 1.0},
    {"finding_stipple_counter_across_draws", 3, 1.0},
    {"finding_sliver_facing", 1, 1.0},  // 98.169 % exact when the snapped area chose the face
    {"finding_sliver_facing", 2, 1.0},  // 97.778 %
    {"finding_sliver_facing", 3, 1.0},  // 97.778 %
    {"finding_anti_lines_twice", 1, 1.0},  // 99.731 % exact (max 64) with the direction as dx / length
    {"finding_anti_lines_twice", 2, 1.0},  // 99.597 %
    {"finding_anti_lines_twice", 3, 1.0},  // 99.677 %
    {"finding_lit_two_sided_flat_polygon_greater", 1, 1.0},  // agreed at 2fd6db1 too: not reproduced
    {"finding_lit_two_sided_flat_polygon_greater", 2, 1.0},
    {"finding_lit_two_sided_flat_polygon_greater", 3, 1.0},
    {"finding_lit_two_sided_flat_polygon_greater", 4, 1.0},
    {"finding_lit_two_sided_flat_polygon_greater", 5, 1.0},
    {"finding_lit_two_sided_flat_polygon_greater", 6, 1.0},
    {"finding_clamp_nearest_beside_linear", 1, 1.0},  // 99.268 % exact before the vector's snapped weights
    {"finding_clamp_nearest_beside_linear", 2, 1.0},
    {"finding_clamp_nearest_beside_linear", 3, 1.0},
};

TEST_CASE("random-state findings: settled scenes agree with Mesa, departures keep their figures", "[random-findings]") {
  for (const Finding& f : kFindings) {
    harness::SceneParams params;
    params.width = params.height = 128;
    params.seed = f.seed;
    harness::Agreement a;
    if (f.mesa_undefined) {
      harness::Image minigl;
      std::vector<harness::Image> mesa(kMesaRuns);
      REQUIRE(harness::render(harness::Side::minigl, f.scene, params, {}, minigl));
      for (harness::Image& m : mesa) REQUIRE(harness::render(harness::Side::mesa, f.scene, params, {}, m));
      a = harness::compare(minigl, majority(mesa));
    } else {
      a = harness::render_and_compare(f.scene, params, {});
    }
    std::printf("%s seed %u: %s\n", f.scene, f.seed, harness::describe(a).c_str());
    CHECK_FALSE(a.size_mismatch);
    CHECK(a.exact == Approx(f.exact).margin(1e-9));
  }
}

const mgl_test::BeforeSession register_cases([] {
  for (int c = 0; c < kCases; ++c)
    mgl_test::add_test_case("random state: seeds of case " + std::to_string(c + 1) + " agree with Mesa",
                            "[.][random]", [c] {
                              const int per_case = env_int("MGL_RANDOM_SEEDS", kSeedsPerCase);
                              const int first = env_int("MGL_RANDOM_FIRST_SEED", 1) + c * per_case;
                              CHECK(check_seeds(Group{0, "random_state"}, first, per_case) == 0);
                            });
  // The feature groups that joined later, one case each: MGL_RANDOM_SEEDS seeds from
  // MGL_RANDOM_FIRST_SEED on.
  for (std::size_t i = 1; i < std::size(random_state::kGroups); ++i) {
    const Group g{random_state::kGroups[i], std::string("random_state_") + random_state::kGroupNames[i]};
    mgl_test::add_test_case("random state " + std::string(random_state::kGroupNames[i]) + ": seeds agree with Mesa",
                            "[.][random][" + std::string(random_state::kGroupNames[i]) + "]", [g] {
                              const int count = env_int("MGL_RANDOM_SEEDS", kSeedsPerCase);
                              const int first = env_int("MGL_RANDOM_FIRST_SEED", 1);
                              CHECK(check_seeds(g, first, count) == 0);
                            });
  }
});

}  // namespace
