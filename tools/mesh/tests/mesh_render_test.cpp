// mgl-mesh's view rendered by miniGL and by Mesa in one run: the lit, smooth,
// depth-tested triangles and the wireframe's lines must cover the same pixels and agree
// within +-1 on 99.9 % of them (measured: 100 %, at most 3 pixels of 30000 off by 1).
#include "harness.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace mgl::harness;

namespace {

Image check(const char* scene, unsigned seed = 1) {
  SceneParams params;
  params.width = 200;
  params.height = 150;
  params.seed = seed;
  Image ours, ref;
  const Agreement a = render_and_compare(scene, params, RenderConfig{}, &ours, &ref, 0xFF332B26u);
  std::printf("%-24s %s\n", scene, describe(a).c_str());
  INFO(scene << ": " << describe(a));
  const bool ok = !a.size_mismatch && ours.gl_error == 0 && ref.gl_error == 0 &&
                  a.coverage_mismatches == 0 && a.within1 >= 0.999 && a.covered > 0;
  if (!ok) std::printf("images: %s\n", write_failure_images(scene, ours, ref, 0xFF332B26u).c_str());
  CHECK(ok);
  return ours;
}

}  // namespace

TEST_CASE("mesh view: every primitive agrees with Mesa") {
  for (const char* s : {"mesh_cube", "mesh_pyramid", "mesh_cylinder", "mesh_cone", "mesh_uvsphere", "mesh_icosphere",
                        "mesh_torus", "mesh_disk"})
    check(s);
}

TEST_CASE("mesh view: an OBJ file with materials and the wireframe over the fill agree with Mesa") {
  check("mesh_torus_wireframe");
  check("mesh_obj_materials");
}

TEST_CASE("mesh view: map_Kd textures agree with Mesa, through buffers, arrays and a list") {
  const Image plain = check("mesh_obj_textured", 4);
  for (unsigned seed : {1u, 2u, 3u}) {
    const Image textured = check("mesh_obj_textured", seed);
    // The texture shows: the same view untextured differs.
    const Agreement a = compare(textured, plain, 0xFF332B26u);
    std::printf("mesh_obj_textured seed %u against untextured: %s\n", seed, describe(a).c_str());
    CHECK(a.exact < 0.9);
  }
}
