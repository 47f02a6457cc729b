// miniGL + miniGL's GLU against Mesa + Debian's libGLU, in one process: every scene of
// glu_scenes.cpp rendered by both, images and recorded values compared.
#include "harness.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace mgl::harness;

namespace {

// Renders `name` on both sides at two sizes; checks the images' agreement and, when
// `values_exact`, that every recorded value is identical (else within 1e-6 relative).
void check(const std::string& name, double min_within1, bool zero_coverage, double value_tolerance = 0.0) {
  for (auto [w, h] : {std::pair{256, 256}, std::pair{333, 199}}) {
    SceneParams params;
    params.width = w, params.height = h;
    Image a, b;
    const Agreement agr = render_and_compare(name, params, RenderConfig{}, &a, &b);
    std::printf("%s %dx%d: %s | %zu values\n", name.c_str(), w, h, describe(agr).c_str(), a.values.size());
    INFO(name << " " << w << "x" << h << ": " << describe(agr));
    REQUIRE(!agr.size_mismatch);
    const bool image_ok = agr.within1 >= min_within1 && (!zero_coverage || agr.coverage_mismatches == 0);
    if (!image_ok || std::getenv("MGL_GLU_WRITE_IMAGES")) INFO("images: " << write_failure_images(name, a, b));
    CHECK(image_ok);
    CHECK(a.gl_error == b.gl_error);
    REQUIRE(a.values.size() == b.values.size());
    std::size_t bad = 0;
    double worst = 0;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      const double x = a.values[i], y = b.values[i];
      const double d = std::fabs(x - y) / std::fmax(1.0, std::fabs(y));
      if (!(x == y) && !(d <= value_tolerance)) ++bad;
      if (d > worst) worst = d;
    }
    INFO("values differing: " << bad << " of " << a.values.size() << ", worst relative " << worst);
    CHECK(bad == 0);
  }
}

}  // namespace

TEST_CASE("render: matrices read back through glGetFloatv equal libGLU's bit for bit", "[glu][matrix]") {
  check("glu_matrices", 1.0, true);
  check("glu_matrices_composed", 1.0, true);
}

TEST_CASE("render: gluProject, gluUnProject, gluUnProject4 agree with libGLU within 1e-6", "[glu][matrix]") {
  check("glu_project", 0.999, true, 1e-6);
}

TEST_CASE("render: error strings, version, gluCheckExtension as libGLU's", "[glu][strings]") { check("glu_strings", 1.0, true); }

TEST_CASE("render: quadrics filled, lit, smooth and flat, both orientations, agree with Mesa + libGLU", "[glu][quadric]") {
  for (const char* s : {"glu_quadric_fill_smooth", "glu_quadric_fill_flat", "glu_quadric_fill_inside",
                        "glu_quadric_fill_flat_inside", "glu_quadric_fill_none"})
    check(s, 0.999, true);
}

TEST_CASE("render: quadrics as lines, points and silhouettes agree with Mesa + libGLU", "[glu][quadric]") {
  for (const char* s : {"glu_quadric_line_smooth", "glu_quadric_line_flat", "glu_quadric_point_smooth",
                        "glu_quadric_silhouette_smooth", "glu_quadric_silhouette_none"})
    check(s, 0.999, true);
}

TEST_CASE("render: tessellated concave, holed, self-intersecting polygons agree with Mesa + libGLU", "[glu][tess]") {
  for (const char* s : {"glu_tess_odd", "glu_tess_nonzero", "glu_tess_positive", "glu_tess_abs_geq_two"})
    check(s, 1.0, true);
  for (const char* s : {"glu_tess_edge_flags", "glu_tess_boundary"}) check(s, 0.999, true);
}

TEST_CASE("render: mipmaps built by each GLU into its GL read back equal, level by level", "[glu][mipmap]") {
  check("glu_mipmaps_read_back", 1.0, true);
}

TEST_CASE("render: NURBS curves through the evaluators agree with Mesa + libGLU", "[glu][nurbs]") {
  check("glu_nurbs_curves", 1.0, true);
}

TEST_CASE("render: NURBS surfaces, GLU_DOMAIN_DISTANCE filled and outlined, agree with Mesa + libGLU",
          "[glu][nurbs]") {
  check("glu_nurbs_surface_domain", 1.0, true);
  check("glu_nurbs_surface_outline_polygon", 1.0, true);
}

TEST_CASE("render: NURBS surfaces as GLU_OUTLINE_PATCH agree with Mesa + libGLU", "[glu][nurbs]") {
  check("glu_nurbs_surface_outline_patch", 1.0, true);
}

TEST_CASE("render: NURBS surfaces, GLU_PATH_LENGTH filled (libGLU's border fans), agree with Mesa + libGLU",
          "[glu][nurbs]") {
  check("glu_nurbs_surface_path_length", 1.0, true);
}

// libGLU tessellates a trimmed domain with its slicer; miniGL follows it (libGLU's pieces
// of each crossed patch, each piece's grid and sampleMonoPoly's triangles, the
// zero-area loops its split leaves): the filled surface is exact at both sizes, the
// outline (libGLU's trimming-curve points, the cuts between patches) too. Without the
// split's zero-area loops the filled scene falls to 99.85 % at 256x256, with the
// polygon tessellator's triangles instead of libGLU's near the loops to 91.1 %.
TEST_CASE("render: trimmed NURBS surfaces agree with Mesa + libGLU", "[glu][nurbs]") {
  check("glu_nurbs_trimmed", 1.0, true);
  check("glu_nurbs_trimmed_outline_patch", 1.0, true);
}
