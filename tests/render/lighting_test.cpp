// Lighting agreement: every scene of tests/scenes/lighting_scenes.cpp drawn by
// miniGL and by Mesa, at a square and an odd size. Every lit colour must equal Mesa's,
// the same pixels be covered and every depth value be equal (user clip planes included:
// lit_clipped and lit_color_material cut by them); the lines printed give each scene's
// exact and +-1 figures.
#include <catch2/catch.hpp>

#include "render_check.hpp"

#include <cstdio>

using namespace mgl;

namespace {

void check_all(const char* group, std::initializer_list<const char*> scenes) {
  render_test::Totals totals;
  for (const char* scene : scenes)
    for (const auto& s : render_test::feature_sizes()) {
      bool passed = false;
      render_test::Expectation e = render_test::aliased();
      e.max_depth_diff = 0;
      e.min_exact = 1.0;
      const harness::Agreement a = render_test::check_scene(scene, harness::SceneParams{s.width, s.height, 1}, e,
                                                            harness::RenderConfig{}, &passed);
      totals.add(a, passed);
    }
  std::printf("%s: %s\n", group, totals.describe().c_str());
  std::fflush(stdout);
}

}  // namespace

TEST_CASE("light types: directional, positional, attenuation, spot", "[lighting]") {
  check_all("light types", {"lit_directional_sphere", "lit_default_light", "lit_positional_sphere", "lit_attenuation",
                            "lit_spot", "lit_spot_directional", "lit_spot_light_moved", "lit_eight_lights"});
}

TEST_CASE("light model: two-sided, local viewer, separate specular, ambient", "[lighting]") {
  check_all("light model", {"lit_two_side", "lit_one_side_back", "lit_two_side_cw", "lit_local_viewer",
                            "lit_separate_specular", "lit_separate_specular_two_side", "lit_shininess_range"});
}

TEST_CASE("materials: colour material and glMaterial inside glBegin/glEnd", "[lighting]") {
  check_all("materials", {"lit_color_material", "lit_color_material_constant", "lit_material_in_begin_end"});
}

TEST_CASE("normals: GL_NORMALIZE and GL_RESCALE_NORMAL under scaled modelviews", "[lighting]") {
  check_all("normals", {"lit_normalize_off", "lit_normalize_on", "lit_normalize_unit_normals", "lit_rescale_normal",
                        "lit_scaled_no_rescale"});
}

TEST_CASE("shapes and pipeline: torus, flat polyhedron, polygon modes, clipping, quads", "[lighting]") {
  check_all("shapes", {"lit_torus", "lit_flat_polyhedron", "lit_flat_sphere", "lit_polygon_modes", "lit_clipped",
                       "lit_quads", "lit_many_spheres"});
}

TEST_CASE("colour sum: unlit secondary colour and lighting with GL_COLOR_SUM", "[lighting][color_sum]") {
  check_all("colour sum", {"color_sum_unlit", "lit_color_sum_single_color"});
}
