// minigl-gallery: renders every scene of the built-in gallery through miniGL and through
// Mesa (llvmpipe, via OSMesa) in one process, measures how far they agree with the
// comparison harness, and writes a side-by-side HTML report.
//
//   minigl-gallery [--size WxH] [--scene NAME]... [--list] [OUTDIR]
//
// OUTDIR (default ./gallery-report) receives index.html, scenes/<name>.html (full size)
// and scenes/<name>/{minigl,mesa,diff,depth_diff}.png. The exit status is 0 when every scene rendered on both sides,
// whatever the agreement: the report shows that, the render tests assert it.
#include "harness.hpp"
#include "report.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace mgl;

namespace {

struct Options {
  fs::path out = "gallery-report";
  fs::path differences = MGL_EXPECTED_DIFFERENCES;
  harness::SceneParams params;
  std::vector<std::string> only;
  bool list = false;
};

int usage(const char* argv0, int status) {
  std::fprintf(status ? stderr : stdout,
               "usage: %s [--size WxH] [--scene NAME]... [--differences FILE] [--list] [OUTDIR]\n"
               "Renders the gallery's scenes through miniGL and Mesa and writes OUTDIR/index.html\n"
               "(default OUTDIR: gallery-report; default size 256x256). Scenes named in the entries\n"
               "of FILE (default: the tree's tests/render/expected-differences.txt) show them.\n",
               argv0);
  return status;
}

bool parse(int argc, char** argv, Options& o) {
  bool have_out = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--size" && i + 1 < argc) {
      int w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(argv[++i], "%dx%d%c", &w, &h, &tail) != 2 || w <= 0 || h <= 0 || w > 4096 || h > 4096)
        return false;
      o.params.width = w;
      o.params.height = h;
    } else if (arg == "--scene" && i + 1 < argc) {
      o.only.emplace_back(argv[++i]);
    } else if (arg == "--differences" && i + 1 < argc) {
      o.differences = argv[++i];
    } else if (arg == "--list") {
      o.list = true;
    } else if (!arg.empty() && arg[0] != '-' && !have_out) {
      o.out = arg;
      have_out = true;
    } else {
      return false;
    }
  }
  return true;
}

// The clear colour, for coverage: what all four corners of Mesa's image share, or
// opaque black when they disagree (a scene that draws into a corner).
std::uint32_t background_of(const harness::Image& img) {
  auto at = [&](int x, int y) {
    const std::uint8_t* p = img.rgba.data() + (static_cast<std::size_t>(y) * img.width + x) * 4;
    return static_cast<std::uint32_t>(p[0]) | p[1] << 8 | p[2] << 16 | static_cast<std::uint32_t>(p[3]) << 24;
  };
  const int r = img.width - 1, t = img.height - 1;
  const std::uint32_t c = at(0, 0);
  return at(r, 0) == c && at(0, t) == c && at(r, t) == c ? c : 0xFF000000u;
}

gallery::SceneResult run_scene(const harness::SceneInfo& mine, const harness::SceneInfo* theirs, const Options& o,
                               gallery::ReportInfo& info) {
  gallery::SceneResult r;
  r.name = mine.name;
  r.description = mine.description;
  if (!theirs) {
    r.problem = "registered for miniGL only: the scene file was not compiled for Mesa";
    return r;
  }
  harness::Image ours, ref;
  const harness::RenderConfig config;
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  const bool ok_ours = harness::render_scene(harness::Side::minigl, mine.fn, o.params, config, ours);
  auto t1 = clock::now();
  const bool ok_ref = harness::render_scene(harness::Side::mesa, theirs->fn, o.params, config, ref);
  auto t2 = clock::now();
  r.ms_minigl = std::chrono::duration<double, std::milli>(t1 - t0).count();
  r.ms_mesa = std::chrono::duration<double, std::milli>(t2 - t1).count();
  if (info.renderer_minigl.empty()) info.renderer_minigl = ours.renderer;
  if (info.renderer_mesa.empty()) info.renderer_mesa = ref.renderer;
  r.gl_error_minigl = ours.gl_error;
  r.gl_error_mesa = ref.gl_error;
  if (!ok_ours || !ok_ref) {
    r.problem = std::string("rendering failed on ") + (!ok_ours ? (!ok_ref ? "both sides" : "miniGL") : "Mesa");
    return r;
  }
  r.rendered = true;
  r.background = background_of(ref);
  r.agreement = harness::compare(ours, ref, r.background);

  const std::string dir = harness::write_failure_images(r.name, ours, ref, r.background);
  const fs::path rel = fs::relative(dir, o.out);
  auto image = [&](const char* file) {
    return fs::exists(fs::path(dir) / file) ? (rel / file).generic_string() : std::string();
  };
  r.minigl_png = image("minigl.png");
  r.mesa_png = image("mesa.png");
  r.diff_png = image("diff.png");
  r.depth_diff_png = image("depth_diff.png");
  if (r.minigl_png.empty() || r.mesa_png.empty()) r.problem = "could not write the images to " + dir;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return usage(argv[0], 0);
  if (!parse(argc, argv, o)) return usage(argv[0], 2);

  const auto& ours = harness::scene_registry(harness::Side::minigl);
  const auto& theirs = harness::scene_registry(harness::Side::mesa);
  if (o.list) {
    for (const auto& s : ours) std::printf("%-32s %s\n", s.name, s.description);
    return 0;
  }

  std::error_code ec;
  fs::create_directories(o.out, ec);
  o.out = fs::absolute(o.out);
  if (ec || !fs::is_directory(o.out)) {
    std::fprintf(stderr, "minigl-gallery: cannot create %s\n", o.out.string().c_str());
    return 1;
  }
  // The harness writes its comparison images under MGL_TEST_OUTPUT, one folder per label.
  const fs::path images = o.out / "scenes";
  setenv("MGL_TEST_OUTPUT", images.string().c_str(), 1);

  std::map<std::string, const harness::SceneInfo*> mesa_by_name;
  for (const auto& s : theirs) mesa_by_name[s.name] = &s;

  const auto known = gallery::read_known_differences(o.differences);
  auto names_scene = [](const std::string& text, const std::string& scene) {
    for (std::size_t at = text.find(scene); at != std::string::npos; at = text.find(scene, at + 1)) {
      auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
      const bool starts = at == 0 || !word(text[at - 1]);
      const bool ends = at + scene.size() == text.size() || !word(text[at + scene.size()]);
      if (starts && ends) return true;
    }
    return false;
  };

  gallery::ReportInfo info;
  info.width = o.params.width;
  info.height = o.params.height;
  std::vector<gallery::SceneResult> results;
  bool all_rendered = true;
  for (const auto& s : ours) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), s.name) == o.only.end()) continue;
    auto it = mesa_by_name.find(s.name);
    results.push_back(run_scene(s, it == mesa_by_name.end() ? nullptr : it->second, o, info));
    for (const auto& [entry, text] : known)
      if (names_scene(entry + " " + text, s.name)) results.back().known_differences.emplace_back(entry, text);
    mesa_by_name.erase(s.name);
    const gallery::SceneResult& r = results.back();
    all_rendered = all_rendered && r.rendered;
    std::printf("%-32s %-13s %s\n", r.name.c_str(), gallery::verdict(r).c_str(),
                r.rendered ? harness::describe(r.agreement).c_str() : r.problem.c_str());
  }
  for (const auto& [name, s] : mesa_by_name) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), name) == o.only.end()) continue;
    gallery::SceneResult r;
    r.name = name;
    r.description = s->description;
    r.problem = "registered for Mesa only: the scene file was not compiled for miniGL";
    std::printf("%-32s %s\n", name.c_str(), r.problem.c_str());
    results.push_back(r);
    all_rendered = false;
  }
  for (const std::string& name : o.only) {
    bool found = false;
    for (const auto& r : results) found = found || r.name == name;
    if (!found) {
      std::fprintf(stderr, "minigl-gallery: no scene named %s\n", name.c_str());
      all_rendered = false;
    }
  }
  if (results.empty()) {
    std::fprintf(stderr, "minigl-gallery: no scenes to render\n");
    all_rendered = false;
  }

  if (!gallery::write_report(o.out, info, results)) {
    std::fprintf(stderr, "minigl-gallery: cannot write %s\n", (o.out / "index.html").string().c_str());
    return 1;
  }
  std::size_t exact = 0, close = 0;
  for (const auto& r : results) {
    const std::string v = gallery::verdict(r);
    exact += v == "exact";
    close += v == "within +-1";
  }
  std::printf("%zu scenes: %zu exact, %zu within +-1, %zu differ or failed\nReport: %s\n", results.size(), exact,
              close, results.size() - exact - close, (o.out / "index.html").string().c_str());
  return all_rendered ? 0 : 1;
}
