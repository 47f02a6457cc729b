// The gallery's HTML page: one self-contained index.html (inline CSS, no scripts, no
// network) that refers to the PNGs next to it by relative paths, so the directory can be
// copied or served anywhere. Images are scaled up with nearest-neighbour sampling, so
// single-pixel differences stay visible.
#include "report.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace mgl::gallery {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f%%", 100.0 * fraction);
  return buf;
}

std::string hex_error(unsigned e) {
  if (e == 0) return "none";
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", e);
  return buf;
}

std::string colour(std::uint32_t rgba) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "(%u, %u, %u, %u)", rgba & 0xFFu, (rgba >> 8) & 0xFFu, (rgba >> 16) & 0xFFu,
                rgba >> 24);
  return buf;
}

std::string css_class(const std::string& v) {
  if (v == "exact") return "exact";
  if (v == "within +-1" || v == "depth differs") return "close";
  return "bad";
}

std::string depth_cell(const harness::Agreement& a) {
  if (!a.has_depth) return "&mdash;";
  return percent(a.depth_within2) + " (max " + std::to_string(a.max_depth_diff) + ")";
}

const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; margin-bottom: 2em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; }
th { background: #f0f0f0; }
td.name, td.desc { text-align: left; }
td { white-space: nowrap; }
td.desc { white-space: normal; }
.exact { background: #d8f5d8; }
.close { background: #f5f0c8; }
.bad { background: #f8d0d0; }
section { border-top: 2px solid #ddd; padding-top: 0.5em; margin-top: 1.5em; }
.images { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; }
figcaption { font-size: 0.9em; color: #555; }
img { image-rendering: pixelated; border: 1px solid #888; background: #000; }
.note { color: #555; font-size: 0.9em; max-width: 60em; }
)";

}  // namespace

std::string verdict(const SceneResult& r) {
  if (!r.rendered || r.agreement.size_mismatch) return "not rendered";
  const harness::Agreement& a = r.agreement;
  if (r.gl_error_minigl != r.gl_error_mesa || a.coverage_mismatches > 0 || a.within1 < 1.0) return "differs";
  if (a.has_depth && a.depth_within2 < 1.0) return "depth differs";
  return a.exact == 1.0 ? "exact" : "within +-1";
}

bool write_report(const std::filesystem::path& dir, const ReportInfo& info, const std::vector<SceneResult>& scenes) {
  std::ostringstream h;
  std::size_t n_exact = 0, n_close = 0;
  for (const SceneResult& r : scenes) {
    const std::string v = verdict(r);
    n_exact += v == "exact";
    n_close += v == "within +-1";
  }
  // Small images are shown at twice their size (whole pixels stay sharp); a click opens one.
  const int scale = info.width > 0 && info.width <= 160 ? 2 : 1;
  const int shown_w = info.width * scale, shown_h = info.height * scale;

  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>miniGL gallery: miniGL vs Mesa</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n"
    << "<h1>miniGL gallery: miniGL vs Mesa</h1>\n"
    << "<p>" << scenes.size() << " scenes at " << info.width << "&times;" << info.height << ", each rendered in one run by "
    << "<b>miniGL</b> (" << escape(info.renderer_minigl) << ") and <b>Mesa</b> (" << escape(info.renderer_mesa)
    << ") through the same OSMesa calls. " << n_exact << " exact, " << n_close << " within &plusmn;1, "
    << scenes.size() - n_exact - n_close << " differ.</p>\n"
    << "<p class=\"note\">Exact and &plusmn;1: share of pixels whose four channels are all equal, or all within 1. "
    << "Coverage: pixels that one side drew (differ from the background, taken from the corners of Mesa's image) "
    << "and the other did not, out of the pixels either drew. Depth: share of pixels whose depth values agree "
    << "within 2 units of a 24-bit buffer. In the diff images a pixel is grey by its largest channel difference "
    << "&times;32, red where only miniGL drew and green where only Mesa drew.</p>\n";

  h << "<table>\n<tr><th>scene</th><th>verdict</th><th>exact</th><th>&plusmn;1</th><th>max diff</th>"
    << "<th>coverage mismatches</th><th>depth &le;2</th><th>GL error miniGL / Mesa</th><th>description</th></tr>\n";
  for (const SceneResult& r : scenes) {
    const std::string v = verdict(r);
    const harness::Agreement& a = r.agreement;
    h << "<tr class=\"" << css_class(v) << "\"><td class=\"name\"><a href=\"#" << escape(r.name) << "\">"
      << escape(r.name) << "</a></td><td>" << v << "</td>";
    if (r.rendered && !a.size_mismatch) {
      h << "<td>" << percent(a.exact) << "</td><td>" << percent(a.within1) << "</td><td>" << a.max_channel_diff
        << "</td><td>" << a.coverage_mismatches << " of " << a.covered << "</td><td>" << depth_cell(a) << "</td>";
    } else {
      h << "<td colspan=\"5\">" << escape(r.problem) << "</td>";
    }
    h << "<td>" << hex_error(r.gl_error_minigl) << " / " << hex_error(r.gl_error_mesa) << "</td><td class=\"desc\">"
      << escape(r.description) << "</td></tr>\n";
  }
  h << "</table>\n";

  for (const SceneResult& r : scenes) {
    const std::string v = verdict(r);
    h << "<section id=\"" << escape(r.name) << "\">\n<h2>" << escape(r.name) << " <small class=\"" << css_class(v)
      << "\">" << v << "</small></h2>\n<p>" << escape(r.description) << "</p>\n";
    if (!r.problem.empty()) h << "<p class=\"bad\">" << escape(r.problem) << "</p>\n";
    if (r.rendered && !r.agreement.size_mismatch) {
      h << "<p>" << escape(harness::describe(r.agreement)) << "; background " << colour(r.background)
        << "; GL error miniGL " << hex_error(r.gl_error_minigl) << ", Mesa " << hex_error(r.gl_error_mesa) << "</p>\n";
      h << "<div class=\"images\">\n";
      auto figure = [&](const std::string& src, const char* caption) {
        if (src.empty()) return;
        h << "<figure><a href=\"" << escape(src) << "\"><img src=\"" << escape(src) << "\" width=\"" << shown_w
          << "\" height=\"" << shown_h << "\" alt=\"" << caption << "\"></a><figcaption>" << caption
          << "</figcaption></figure>\n";
      };
      figure(r.minigl_png, "miniGL");
      figure(r.mesa_png, "Mesa");
      figure(r.diff_png, "colour difference");
      figure(r.depth_diff_png, "depth difference");
      h << "</div>\n";
    }
    h << "</section>\n";
  }
  h << "</body>\n</html>\n";

  std::ofstream out(dir / "index.html", std::ios::binary);
  out << h.str();
  return static_cast<bool>(out.flush());
}

}  // namespace mgl::gallery
