// The gallery's HTML pages: index.html (summary, filters and one row of pictures and
// figures per scene, differing scenes first) and scenes/<name>.html (one scene at full
// size). Inline CSS and a small inline script, no network, PNGs by relative paths: the
// directory can be opened from the file system, copied or served anywhere.
//
// The script does two things: the filters (by verdict and by feature area), and a check
// of every image on the page once it has loaded (fetched, with a size, decoding), kept on
// the <html> element as data-images-ok / data-images-bad and logged with console.error
// for each failure, so a browser test can tell that the page a user sees is whole.
#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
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

std::string ms(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10 ? "%.2f ms" : "%.1f ms", v);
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

// The verdict as a CSS class and filter key.
std::string verdict_key(const std::string& v) {
  if (v == "exact") return "exact";
  if (v == "within +-1") return "close";
  if (v == "depth differs") return "depth";
  if (v == "differs") return "differs";
  return "failed";
}

// Worst first: the order of the rows.
int verdict_rank(const std::string& v) {
  const std::string k = verdict_key(v);
  return k == "failed" ? 0 : k == "differs" ? 1 : k == "depth" ? 2 : k == "close" ? 3 : 4;
}

std::string verdict_html(const std::string& v) { return v == "within +-1" ? "within &plusmn;1" : escape(v); }

const char* kStyle = R"(
body { font-family: sans-serif; margin: 1em 1.5em; color: #222; }
h1 { font-size: 1.4em; margin: 0 0 0.3em; }
.summary { display: flex; gap: 0.8em; align-items: stretch; flex-wrap: wrap; margin-bottom: 0.6em; }
.count { padding: 0.3em 0.9em; border-radius: 4px; font-size: 1.1em; }
.count b { font-size: 1.5em; }
a.count { color: inherit; text-decoration: none; }
.filters { margin: 0.4em 0 0.8em; display: flex; gap: 1.5em; flex-wrap: wrap; align-items: center; }
.note { color: #555; font-size: 0.85em; max-width: 80em; margin: 0.3em 0; }
.exact { background: #d8f5d8; }
.close { background: #f5f0c8; }
.depth { background: #f5e0c0; }
.differs, .failed { background: #f8d0d0; }
table.rows { border-collapse: collapse; }
table.rows td, table.rows th { border-bottom: 1px solid #ddd; padding: 4px 8px; vertical-align: top; text-align: left; }
table.rows th { background: #f0f0f0; position: sticky; top: 0; }
td.scene { width: 17em; }
td.scene a.name { font-weight: bold; word-break: break-all; }
td.scene .desc { font-size: 0.85em; color: #444; margin-top: 0.3em; }
.verdict { display: inline-block; padding: 0 0.4em; border-radius: 3px; font-size: 0.85em; margin-top: 0.2em; }
.area { font-size: 0.8em; color: #666; }
td.pics { white-space: nowrap; }
td.pics figure { display: inline-block; margin: 0 4px 0 0; text-align: center; }
td.pics figcaption { font-size: 0.75em; color: #555; }
img { border: 1px solid #888; background: #000; }
img.full { image-rendering: pixelated; }
table.figures td { border: none; padding: 0 0.6em 0 0; font-size: 0.85em; white-space: nowrap; }
table.figures td:first-child { color: #555; }
.problem { color: #900; font-weight: bold; }
.known { font-size: 0.8em; margin-top: 0.3em; }
.hidden { display: none; }
)";

const char* kScript = R"(
function applyFilters() {
  var v = document.getElementById('verdict').value, a = document.getElementById('area').value, shown = 0;
  document.querySelectorAll('tr.scene-row').forEach(function (row) {
    var d = row.dataset.verdict;
    var ok = (v === 'all' || d === v || (v === 'notexact' && d !== 'exact') || (v === 'worse' && d !== 'exact' && d !== 'close'))
          && (a === 'all' || row.dataset.area === a);
    row.classList.toggle('hidden', !ok);
    if (ok) shown++;
  });
  document.getElementById('shown').textContent = shown;
}
window.addEventListener('load', function () {
  // After the load event every image has been fetched and its header read: a missing or
  // broken file has no size. Full decoding runs on; a failure there is logged too.
  var ok = 0, bad = 0;
  Array.prototype.forEach.call(document.images, function (img) {
    if (img.complete && img.naturalWidth > 0 && img.naturalHeight > 0) ok++;
    else { bad++; console.error('image did not load: ' + img.src); }
    img.decode().catch(function () { console.error('image does not decode: ' + img.src); });
  });
  document.documentElement.dataset.imagesOk = ok;
  document.documentElement.dataset.imagesBad = bad;
  if (bad) document.getElementById('broken').textContent = bad + ' images failed to load.';
  if (document.getElementById('verdict')) applyHash();
});
// A link may choose the filters: index.html#verdict=differs&area=lighting
function applyHash() {
  var params = new URLSearchParams(location.hash.slice(1));
  ['verdict', 'area'].forEach(function (k) {
    var el = document.getElementById(k);
    if (el && params.get(k) && Array.prototype.some.call(el.options, function (o) { return o.value === params.get(k); }))
      el.value = params.get(k);
  });
  applyFilters();
}
window.addEventListener('hashchange', function () {
  if (document.getElementById('verdict')) applyHash();
});
)";

void page_head(std::ostringstream& h, const std::string& title) {
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(title)
    << "</title>\n<style>" << kStyle << "</style>\n<script>" << kScript << "</script>\n</head>\n<body>\n";
}

// Figures of one scene, as rows of a small two-column table.
void figures(std::ostringstream& h, const SceneResult& r) {
  const harness::Agreement& a = r.agreement;
  auto row = [&](const char* label, const std::string& value) {
    h << "<tr><td>" << label << "</td><td>" << value << "</td></tr>";
  };
  h << "<table class=\"figures\">";
  if (r.rendered && !a.size_mismatch) {
    row("exact", percent(a.exact));
    row("&plusmn;1", percent(a.within1));
    row("max diff", std::to_string(a.max_channel_diff));
    row("coverage", std::to_string(a.coverage_mismatches) + " mismatches of " + std::to_string(a.covered));
    row("depth &le;2", a.has_depth ? percent(a.depth_within2) + " (max " + std::to_string(a.max_depth_diff) + ")"
                                    : std::string("&mdash;"));
  }
  row("render", "miniGL " + ms(r.ms_minigl) + ", Mesa " + ms(r.ms_mesa));
  if (r.gl_error_minigl || r.gl_error_mesa)
    row("GL error", "miniGL " + hex_error(r.gl_error_minigl) + ", Mesa " + hex_error(r.gl_error_mesa));
  h << "</table>";
}

bool write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  return static_cast<bool>(out.flush());
}

std::string scene_page(const SceneResult& r) { return "scenes/" + r.name + ".html"; }

bool write_scene_page(const std::filesystem::path& dir, const ReportInfo& info, const SceneResult& r) {
  std::ostringstream h;
  const std::string v = verdict(r);
  page_head(h, r.name + ": miniGL vs Mesa");
  h << "<p><a href=\"../index.html\">&larr; all scenes</a></p>\n<h1>" << escape(r.name) << " <span class=\"verdict "
    << verdict_key(v) << "\">" << verdict_html(v) << "</span></h1>\n<p>" << escape(r.description) << " <span class=\"area\">("
    << escape(feature_area(r.name)) << ")</span></p>\n<p id=\"broken\" class=\"problem\"></p>\n";
  if (!r.problem.empty()) h << "<p class=\"problem\">" << escape(r.problem) << "</p>\n";
  if (!r.known_differences.empty()) {
    h << "<div id=\"known\" class=\"note\">";
    for (const auto& [entry, text] : r.known_differences)
      h << "<p><b>Known difference " << escape(entry) << "</b> (tests/render/expected-differences.txt): " << escape(text)
        << "</p>";
    h << "</div>\n";
  }
  figures(h, r);
  if (r.rendered && !r.agreement.size_mismatch)
    h << "<p class=\"note\">background " << colour(r.background) << " (Mesa's corners), used for coverage</p>\n";
  // Shown at twice their size at most, whole pixels: single-pixel differences stay visible.
  const int scale = info.width <= 320 ? 2 : 1;
  h << "<div>\n";
  auto figure = [&](const std::string& src, const char* caption) {
    if (src.empty()) return;
    const std::string rel = "../" + src;
    h << "<figure style=\"display:inline-block;margin:0 8px 8px 0\"><a href=\"" << escape(rel) << "\"><img class=\"full\" src=\""
      << escape(rel) << "\" width=\"" << info.width * scale << "\" height=\"" << info.height * scale << "\" alt=\""
      << caption << "\"></a><figcaption>" << caption << "</figcaption></figure>\n";
  };
  figure(r.minigl_png, "miniGL");
  figure(r.mesa_png, "Mesa");
  figure(r.diff_png, "colour difference (grey: |d| &times; 32; red: miniGL only; green: Mesa only)");
  figure(r.depth_diff_png, "depth difference");
  h << "</div>\n</body>\n</html>\n";
  return write_file(dir / scene_page(r), h.str());
}

}  // namespace

std::string verdict(const SceneResult& r) {
  if (!r.rendered || r.agreement.size_mismatch) return "not rendered";
  const harness::Agreement& a = r.agreement;
  if (r.gl_error_minigl != r.gl_error_mesa || a.coverage_mismatches > 0 || a.within1 < 1.0) return "differs";
  if (a.has_depth && a.depth_within2 < 1.0) return "depth differs";
  return a.exact == 1.0 ? "exact" : "within +-1";
}

std::vector<std::pair<std::string, std::string>> read_known_differences(const std::filesystem::path& file) {
  std::vector<std::pair<std::string, std::string>> entries;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] != ' ' && line[0] != '\t') {
      entries.emplace_back(line, std::string());
    } else if (!entries.empty()) {
      const std::size_t start = line.find_first_not_of(" \t");
      if (start == std::string::npos) continue;
      std::string& text = entries.back().second;
      if (!text.empty()) text.push_back(' ');
      text.append(line, start, std::string::npos);
    }
  }
  return entries;
}

std::string feature_area(const std::string& name) {
  // By the scene's name: the scene files name scenes after the feature they exercise.
  static const std::pair<const char*, const char*> prefixes[] = {
      {"lit_", "lighting"},          {"color_sum", "lighting"},       {"smooth_", "antialiasing"},
      {"lines_", "lines and points"}, {"points_", "lines and points"}, {"blend_", "blending"},
      {"polygon_stipple", "blending"}, {"arrays_", "vertex arrays"},    {"attributes_", "vertex arrays"},
      {"lists_", "display lists"},   {"clip_", "clipping"},           {"cov_", "rasterization"},
      {"own_", "rasterization"},     {"triangle_box", "rasterization"}, {"degenerate", "rasterization"},
      {"depth_", "depth"},           {"random_smooth_depth", "depth"}, {"perspective_", "depth"},
      {"clear_", "clears"},          {"matrix_", "transforms"},       {"viewport_", "transforms"},
      {"cull_", "polygon modes and culling"}, {"polygon_mode", "polygon modes and culling"},
      {"random_state", "random state"}, {"finding_", "regressions"}};
  for (const auto& [prefix, area] : prefixes)
    if (name.rfind(prefix, 0) == 0) return area;
  return "primitives and shading";
}

bool write_report(const std::filesystem::path& dir, const ReportInfo& info, const std::vector<SceneResult>& scenes) {
  std::vector<const SceneResult*> rows;
  for (const SceneResult& r : scenes) rows.push_back(&r);
  std::stable_sort(rows.begin(), rows.end(), [](const SceneResult* a, const SceneResult* b) {
    return verdict_rank(verdict(*a)) < verdict_rank(verdict(*b));
  });
  std::map<std::string, std::size_t> by_verdict, by_area;
  for (const SceneResult* r : rows) {
    ++by_verdict[verdict_key(verdict(*r))];
    ++by_area[feature_area(r->name)];
  }
  const std::size_t n_exact = by_verdict["exact"], n_close = by_verdict["close"];
  const std::size_t n_other = scenes.size() - n_exact - n_close;
  double total_minigl = 0, total_mesa = 0;
  for (const SceneResult* r : rows) total_minigl += r->ms_minigl, total_mesa += r->ms_mesa;

  std::ostringstream h;
  page_head(h, "miniGL gallery: miniGL vs Mesa");
  h << "<h1>miniGL gallery: miniGL vs Mesa</h1>\n<div class=\"summary\">"
    << "<a class=\"count exact\" href=\"#verdict=exact\"><b>" << n_exact << "</b> exact</a>"
    << "<a class=\"count close\" href=\"#verdict=close\"><b>" << n_close << "</b> within &plusmn;1</a>"
    << "<a class=\"count differs\" href=\"#verdict=worse\"><b>" << n_other << "</b> differ</a>"
    << "<div class=\"note\">" << scenes.size() << " scenes at " << info.width << "&times;" << info.height
    << ", each rendered in one run by <b>miniGL</b> (" << escape(info.renderer_minigl) << ") and <b>Mesa</b> ("
    << escape(info.renderer_mesa) << ") through the same OSMesa calls; render time in all: miniGL " << ms(total_minigl)
    << ", Mesa " << ms(total_mesa) << ".</div></div>\n<p id=\"broken\" class=\"problem\"></p>\n";
  h << "<div class=\"filters\"><label>verdict <select id=\"verdict\" onchange=\"applyFilters()\">"
    << "<option value=\"all\">all (" << scenes.size() << ")</option><option value=\"notexact\">not exact ("
    << scenes.size() - n_exact << ")</option><option value=\"worse\">beyond &plusmn;1 (" << n_other << ")</option>";
  for (const auto& [key, label] : std::vector<std::pair<std::string, std::string>>{
           {"exact", "exact"}, {"close", "within &plusmn;1"}, {"depth", "depth differs"}, {"differs", "differs"},
           {"failed", "not rendered"}})
    if (by_verdict.count(key)) h << "<option value=\"" << key << "\">" << label << " (" << by_verdict[key] << ")</option>";
  h << "</select></label><label>feature area <select id=\"area\" onchange=\"applyFilters()\"><option value=\"all\">all</option>";
  for (const auto& [area, n] : by_area)
    h << "<option value=\"" << escape(area) << "\">" << escape(area) << " (" << n << ")</option>";
  h << "</select></label><span>showing <span id=\"shown\">" << scenes.size() << "</span></span></div>\n";
  h << "<p class=\"note\">Exact and &plusmn;1: share of pixels whose four channels are all equal, or all within 1. "
    << "Coverage: pixels one side drew (differ from the background, Mesa's corners) and the other did not. Depth: "
    << "share of pixels whose depth agrees within 2 units of a 24-bit buffer. Difference: grey by the largest channel "
    << "difference &times;32, red where only miniGL drew, green where only Mesa drew. A scene's name opens it at full "
    << "size.</p>\n";

  // Thumbnails at half size (at most 128 pixels wide), scaled smoothly.
  const double thumb_scale = info.width > 128 ? 128.0 / info.width : 1.0;
  const int tw = static_cast<int>(std::lround(info.width * thumb_scale));
  const int th = static_cast<int>(std::lround(info.height * thumb_scale));
  h << "<table class=\"rows\">\n<tr><th>scene</th><th>pictures</th>"
    << "<th>figures</th></tr>\n";
  for (const SceneResult* rp : rows) {
    const SceneResult& r = *rp;
    const std::string v = verdict(r);
    h << "<tr class=\"scene-row\" id=\"" << escape(r.name) << "\" data-verdict=\"" << verdict_key(v) << "\" data-area=\""
      << escape(feature_area(r.name)) << "\"><td class=\"scene\"><a class=\"name\" href=\"" << escape(scene_page(r))
      << "\">" << escape(r.name) << "</a><br><span class=\"verdict " << verdict_key(v) << "\">" << verdict_html(v)
      << "</span> <span class=\"area\">" << escape(feature_area(r.name)) << "</span><div class=\"desc\">"
      << escape(r.description) << "</div>";
    for (const auto& [entry, text] : r.known_differences)
      h << "<div class=\"known\" title=\"" << escape(text) << "\">known difference: <a href=\"" << escape(scene_page(r))
        << "#known\">" << escape(entry) << "</a></div>";
    h << "</td><td class=\"pics\">";
    auto thumb = [&](const std::string& src, const char* caption) {
      if (src.empty()) return;
      h << "<figure><a href=\"" << escape(scene_page(r)) << "\"><img src=\"" << escape(src) << "\" width=\"" << tw
        << "\" height=\"" << th << "\" alt=\"" << caption << "\"></a><figcaption>" << caption << "</figcaption></figure>";
    };
    thumb(r.minigl_png, "miniGL");
    thumb(r.mesa_png, "Mesa");
    thumb(r.diff_png, "difference");
    if (!r.problem.empty()) h << "<span class=\"problem\">" << escape(r.problem) << "</span>";
    h << "</td><td>";
    figures(h, r);
    h << "</td></tr>\n";
  }
  h << "</table>\n</body>\n</html>\n";

  std::error_code ec;
  std::filesystem::create_directories(dir / "scenes", ec);
  for (const SceneResult& r : scenes)
    if (!write_scene_page(dir, info, r)) return false;
  return write_file(dir / "index.html", h.str());
}

}  // namespace mgl::gallery
