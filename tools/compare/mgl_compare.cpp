// mgl-compare: one GLUT program (or a built-in scene, or a directory of programs)
// rendered through miniGL and through Mesa, compared. See usage() for the interface.
//
// A program is compiled twice from the same sources with the same GLUT layer (miniglut
// on miniGL; miniglut_mesa on OSMesa, llvmpipe), both binaries run headless with the same
// MINIGLUT_* script, and the last frames are compared with the test suite's harness.
// How to compile each side comes from a small configuration file written by the build
// (beside the executable in the build tree, share/minigl/mgl-compare.conf when
// installed), so the one binary works in both places.
#include "harness.hpp"
#include "image.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;
using namespace mgl;

namespace {

int usage(int status) {
  std::fputs(R"(usage: mgl-compare [options] SOURCE... [-- PROGRAM-ARGS...]
       mgl-compare [options] DIRECTORY
       mgl-compare [options] --scene NAME        (mgl-compare --list: the built-in scenes)

Builds a GLUT program (C or C++ sources) against miniGL and against Mesa with the same
GLUT layer, runs both headless at the program's own window size and compares the last
frames. Writes OUT/side_by_side.png (miniGL | Mesa | difference: grey = largest channel
difference x32, red = drawn by miniGL only, green = by Mesa only), OUT/minigl.png,
OUT/mesa.png and OUT/summary.json, and prints the figures.
A DIRECTORY compares every program in it (each C/C++ file on its own, each subdirectory
as one program of all its sources) into OUT/<name>/, with OUT/report.json and
OUT/index.html over all.

  -o, --output DIR     where to write (default mgl-compare-out)
  -f, --flags FLAGS    extra compiler flags for both sides (repeatable), e.g. "-DFAST -O2";
                       libraries and objects among them (-lX, -Wl,..., .a, .so, .o) are
                       linked after the sources
  --frames N           MINIGLUT_FRAMES: frames to run (default: the environment's, else 1)
  --events SCRIPT      MINIGLUT_EVENTS: the scripted input (see src/glut/main_loop.cpp)
  --min-exact P        exit 1 when fewer than P % of the pixels are exactly equal
  --min-within1 P      exit 1 when fewer than P % are within +-1 in every channel
  --timeout S          seconds each run may take (default 60)
  --size WxH           the size of a built-in scene (default 256x256)
  -q, --quiet          no figures on stdout (the JSON has them)

Exit status: 0 compared (and above the thresholds), 1 below a threshold, 2 usage,
3 a program failed to build or run on a side (or its frames differ in size).
)", status ? stderr : stdout);
  return status;
}

// ---- configuration: how to build each side ----

struct Config {
  std::string cc = "cc", cxx = "c++";
  std::vector<std::string> minigl_cflags, minigl_libs, mesa_cflags, mesa_libs;
  std::string path;
};

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> words;
  std::istringstream in(s);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

fs::path self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

bool load_config(Config& c, std::string& error) {
  const fs::path dir = self_dir();
  const fs::path installed = dir.parent_path() / "share/minigl/mgl-compare.conf";
  const fs::path build_tree = dir / "mgl-compare.conf";
  const fs::path file = fs::exists(installed) ? installed : build_tree;
  std::ifstream in(file);
  if (!in) {
    error = "cannot read its configuration " + build_tree.string() + " or " + installed.string();
    return false;
  }
  c.path = file.string();
  // @PREFIX@ is the installation prefix: the directory above bin/.
  const std::string prefix = dir.parent_path().string();
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    for (std::size_t at; (at = value.find("@PREFIX@")) != std::string::npos;) value.replace(at, 8, prefix);
    if (key == "cc") c.cc = value;
    else if (key == "cxx") c.cxx = value;
    else if (key == "minigl_cflags") c.minigl_cflags = split_words(value);
    else if (key == "minigl_libs") c.minigl_libs = split_words(value);
    else if (key == "mesa_cflags") c.mesa_cflags = split_words(value);
    else if (key == "mesa_libs") c.mesa_libs = split_words(value);
  }
  if (const char* e = std::getenv("CC"); e && *e) c.cc = e;
  if (const char* e = std::getenv("CXX"); e && *e) c.cxx = e;
  return true;
}

// ---- processes ----

struct RunResult {
  bool started = false;
  bool timed_out = false;
  int exit_code = -1;  // when exited normally
  int signal = 0;      // when killed by a signal
  double ms = 0.0;
  std::string out, err;
  std::string start_error;
  bool ok() const { return started && !timed_out && signal == 0 && exit_code == 0; }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs argv with extra environment variables, stdout and stderr captured into files of
// `work` (programs may write a lot), killed after timeout_s.
RunResult run(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
              const fs::path& work, const std::string& tag, double timeout_s) {
  RunResult r;
  const fs::path out_path = work / (tag + ".stdout"), err_path = work / (tag + ".stderr");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);  // its own group, so a timeout ends its children too
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);

  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    const std::string s = *e;
    const std::string key = s.substr(0, s.find('='));
    if (!env.count(key)) env_strings.push_back(s);
  }
  for (const auto& [k, v] : env) env_strings.push_back(k + "=" + v);
  std::vector<char*> envp, args;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_copy = argv;
  for (auto& s : argv_copy) args.push_back(s.data());
  args.push_back(nullptr);

  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, &attr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    r.start_error = std::string("cannot start ") + argv[0] + ": " + std::strerror(rc);
    return r;
  }
  r.started = true;
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (elapsed > timeout_s) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(elapsed < 0.05 ? 1 : 5));
  }
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!r.timed_out) {
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  }
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  return r;
}

// The last lines of a program's message, enough to show what went wrong.
std::string tail(const std::string& text, std::size_t max_lines = 12) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out;
  const std::size_t from = lines.size() > max_lines ? lines.size() - max_lines : 0;
  for (std::size_t i = from; i < lines.size(); ++i) out += "    " + lines[i] + "\n";
  return out;
}

// ---- one program ----

enum class SideId { minigl, mesa };
const char* side_name(SideId s) { return s == SideId::minigl ? "miniGL" : "Mesa"; }
const char* side_tag(SideId s) { return s == SideId::minigl ? "minigl" : "mesa"; }

struct Options {
  fs::path out = "mgl-compare-out";
  std::vector<std::string> flags;
  std::vector<std::string> program_args;
  std::optional<std::string> frames, events;
  double min_exact = -1, min_within1 = -1;
  double timeout_s = 60;
  harness::SceneParams scene_params;
  bool quiet = false;
};

struct SideOutcome {
  bool built = false, ran = false;
  double ms = 0.0;
  std::string stdout_text;
  std::string failure;  // the message to show: which stage, and the tool's or program's words
};

struct Outcome {
  std::string name;
  bool scene = false;  // a built-in scene: times are the render alone, not a process run
  SideOutcome side[2];
  bool compared = false;
  std::string problem;  // a failure not tied to one side (sizes differ, images unreadable)
  int width = 0, height = 0;
  harness::Agreement agreement;
  double psnr_db = 0;
  std::uint32_t background = 0;
  bool stdout_equal = true;
  std::string stdout_difference;
  bool below_threshold = false;
  std::string threshold_note;
  fs::path dir;
};

bool is_cxx(const fs::path& p) {
  const std::string e = p.extension().string();
  return e == ".cpp" || e == ".cc" || e == ".cxx" || e == ".C" || e == ".c++";
}
bool is_source(const fs::path& p) { return p.extension() == ".c" || is_cxx(p); }

std::string describe_death(const RunResult& r, double timeout_s) {
  if (!r.started) return r.start_error;
  if (r.timed_out) return "did not finish within " + std::to_string(static_cast<int>(timeout_s)) + " s (killed)";
  if (r.signal) return std::string("crashed: killed by signal ") + std::to_string(r.signal) + " (" + strsignal(r.signal) + ")";
  return "exited with status " + std::to_string(r.exit_code);
}

SideOutcome build_and_run(SideId id, const Config& cfg, const std::vector<fs::path>& sources, const Options& o,
                          const fs::path& dir) {
  SideOutcome s;
  const bool cxx = std::any_of(sources.begin(), sources.end(), is_cxx);
  const fs::path exe = dir / (std::string("program.") + side_tag(id));
  std::vector<std::string> cmd{cxx ? cfg.cxx : cfg.cc};
  const auto& cflags = id == SideId::minigl ? cfg.minigl_cflags : cfg.mesa_cflags;
  const auto& libs = id == SideId::minigl ? cfg.minigl_libs : cfg.mesa_libs;
  cmd.insert(cmd.end(), cflags.begin(), cflags.end());
  // The user's libraries and objects go after the sources (a linker reads in order), the
  // other flags before them.
  std::vector<std::string> link_items;
  for (const std::string& f : o.flags)
    for (const std::string& w : split_words(f)) {
      const bool link = w.rfind("-l", 0) == 0 || w.rfind("-Wl,", 0) == 0 || w.ends_with(".a") || w.ends_with(".so") ||
                        w.ends_with(".o");
      (link ? link_items : cmd).push_back(w);
    }
  for (const fs::path& src : sources) cmd.push_back(fs::absolute(src).string());
  cmd.insert(cmd.end(), link_items.begin(), link_items.end());
  cmd.push_back("-o");
  cmd.push_back(exe.string());
  cmd.insert(cmd.end(), libs.begin(), libs.end());
  const std::string tag = std::string("build.") + side_tag(id);
  RunResult b = run(cmd, {}, dir, tag, 300);
  if (!b.ok()) {
    s.failure = std::string("does not build against ") + side_name(id) + " (" + cmd[0] + " " +
                describe_death(b, 300) + "):\n" + tail(b.err + b.out, 20);
    return s;
  }
  s.built = true;

  std::map<std::string, std::string> env{{"MINIGLUT_HEADLESS", "1"},
                                         {"MINIGLUT_OUTPUT", (dir / (std::string(side_tag(id)) + ".png")).string()}};
  if (o.frames) env["MINIGLUT_FRAMES"] = *o.frames;
  if (o.events) env["MINIGLUT_EVENTS"] = *o.events;
  std::vector<std::string> argv{exe.string()};
  argv.insert(argv.end(), o.program_args.begin(), o.program_args.end());
  RunResult r = run(argv, env, dir, std::string("run.") + side_tag(id), o.timeout_s);
  s.ms = r.ms;
  s.stdout_text = r.out;
  if (!r.ok()) {
    std::string what = describe_death(r, o.timeout_s);
    // The GLUT layer ends a program whose callback leaves a GL error pending; say so plainly.
    if (r.err.find("left pending after the") != std::string::npos) what = "left a GL error pending (" + what + ")";
    s.failure = std::string("fails on ") + side_name(id) + ": " + what + "; its stderr ends:\n" + tail(r.err);
    return s;
  }
  if (!fs::exists(env["MINIGLUT_OUTPUT"])) {
    s.failure = std::string("on ") + side_name(id) + " the program ended before its first frame (it exited from a "
                "callback or never called glutMainLoop): no image to compare";
    return s;
  }
  s.ran = true;
  return s;
}

// The program's own output, without the GLUT layer's "miniglut: wrote FILE" lines,
// which name each side's file.
std::string program_output(const std::string& text) {
  std::string kept;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("miniglut: wrote ", 0) != 0) kept += line + "\n";
  return kept;
}

void compare_stdout(Outcome& o) {
  const std::string a = program_output(o.side[0].stdout_text);
  const std::string b = program_output(o.side[1].stdout_text);
  o.stdout_equal = a == b;
  if (o.stdout_equal) return;
  std::istringstream ia(a), ib(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(ia, la)), gb = static_cast<bool>(std::getline(ib, lb));
    if (!ga && !gb) break;
    if (!ga) la = "(end of output)";
    if (!gb) lb = "(end of output)";
    if (!ga || !gb || la != lb) {
      o.stdout_difference = "line " + std::to_string(line) + ": miniGL \"" + la + "\", Mesa \"" + lb + "\"";
      return;
    }
  }
}

void finish_comparison(Outcome& out, const harness::Image& ours, const harness::Image& ref, const Options& o) {
  if (ours.width != ref.width || ours.height != ref.height) {
    out.problem = "the two images differ in size: miniGL " + std::to_string(ours.width) + "x" +
                  std::to_string(ours.height) + ", Mesa " + std::to_string(ref.width) + "x" + std::to_string(ref.height);
    return;
  }
  out.width = ours.width;
  out.height = ours.height;
  out.background = compare::background_of(ref);
  out.agreement = harness::compare(ours, ref, out.background);
  out.psnr_db = compare::psnr(ours, ref);
  out.compared = true;
  harness::write_png((out.dir / "minigl.png").string(), ours);
  harness::write_png((out.dir / "mesa.png").string(), ref);
  compare::write_side_by_side((out.dir / "side_by_side.png").string(), ours, ref, out.background);
  char note[160];
  if (o.min_exact >= 0 && 100.0 * out.agreement.exact < o.min_exact) {
    out.below_threshold = true;
    std::snprintf(note, sizeof note, "exact %.3f%% is below --min-exact %g%%", 100.0 * out.agreement.exact, o.min_exact);
    out.threshold_note = note;
  }
  if (o.min_within1 >= 0 && 100.0 * out.agreement.within1 < o.min_within1) {
    out.below_threshold = true;
    std::snprintf(note, sizeof note, "+-1 %.3f%% is below --min-within1 %g%%", 100.0 * out.agreement.within1,
                  o.min_within1);
    out.threshold_note += (out.threshold_note.empty() ? "" : "; ") + std::string(note);
  }
}

Outcome compare_program(const std::string& name, const std::vector<fs::path>& sources, const Config& cfg,
                        const Options& o, const fs::path& dir) {
  Outcome out;
  out.name = name;
  out.dir = dir;
  fs::create_directories(dir);
  for (SideId id : {SideId::minigl, SideId::mesa}) out.side[static_cast<int>(id)] = build_and_run(id, cfg, sources, o, dir);
  if (!out.side[0].ran || !out.side[1].ran) return out;
  compare_stdout(out);
  harness::Image ours, ref;
  std::string err;
  if (!compare::read_png((dir / "minigl.png").string(), ours, err) ||
      !compare::read_png((dir / "mesa.png").string(), ref, err)) {
    out.problem = "cannot read a frame the program wrote: " + err;
    return out;
  }
  finish_comparison(out, ours, ref, o);
  return out;
}

Outcome compare_scene(const std::string& name, const Options& o, const fs::path& dir) {
  Outcome out;
  out.name = name;
  out.scene = true;
  out.dir = dir;
  fs::create_directories(dir);
  harness::Image img[2];
  for (SideId id : {SideId::minigl, SideId::mesa}) {
    const harness::Side hs = id == SideId::minigl ? harness::Side::minigl : harness::Side::mesa;
    SideOutcome& s = out.side[static_cast<int>(id)];
    const harness::SceneInfo* info = harness::find_scene(hs, name);
    if (!info) {
      s.failure = std::string("no built-in scene named ") + name + " for " + side_name(id) + " (mgl-compare --list)";
      continue;
    }
    s.built = true;
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = harness::render_scene(hs, info->fn, o.scene_params, harness::RenderConfig{}, img[static_cast<int>(id)]);
    s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!ok) {
      s.failure = std::string("the scene cannot be rendered on ") + side_name(id) + " (no context)";
      continue;
    }
    if (img[static_cast<int>(id)].gl_error)
      s.failure = std::string("the scene left a GL error pending on ") + side_name(id) + " (0x" + [&] {
        char b[16];
        std::snprintf(b, sizeof b, "%04X", img[static_cast<int>(id)].gl_error);
        return std::string(b);
      }() + ")";
    else
      s.ran = true;
  }
  if (out.side[0].ran && out.side[1].ran) finish_comparison(out, img[0], img[1], o);
  return out;
}

// ---- reporting ----

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += static_cast<char>(c);
    else if (c == '\n') o += "\\n";
    else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else o += static_cast<char>(c);
  }
  return o + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string verdict(const Outcome& o) {
  if (!o.compared) return "failed";
  const auto& a = o.agreement;
  if (a.exact == 1.0) return "exact";
  if (a.within1 == 1.0 && a.coverage_mismatches == 0) return "within +-1";
  return "differs";
}

bool failed(const Outcome& o) { return !o.compared; }

std::string json(const Outcome& o, const std::string& indent) {
  std::ostringstream j;
  const std::string in = indent + "  ";
  j << "{\n" << in << "\"name\": " << json_string(o.name) << ",\n" << in << "\"verdict\": " << json_string(verdict(o));
  for (int i = 0; i < 2; ++i) {
    const SideOutcome& s = o.side[i];
    j << ",\n" << in << "\"" << (i ? "mesa" : "minigl") << "\": {\"built\": " << (s.built ? "true" : "false")
      << ", \"ran\": " << (s.ran ? "true" : "false") << ", \"render_ms\": " << number(s.ms)
      << ", \"failure\": " << (s.failure.empty() ? "null" : json_string(s.failure)) << "}";
  }
  if (!o.problem.empty()) j << ",\n" << in << "\"problem\": " << json_string(o.problem);
  if (o.compared) {
    const auto& a = o.agreement;
    j << ",\n" << in << "\"width\": " << o.width << ", \"height\": " << o.height << ", \"pixels\": " << a.pixels
      << ",\n" << in << "\"exact\": " << number(a.exact) << ", \"within1\": " << number(a.within1)
      << ", \"max_channel_diff\": " << a.max_channel_diff << ",\n"
      << in << "\"coverage_mismatches\": " << a.coverage_mismatches << ", \"covered\": " << a.covered
      << ", \"psnr_db\": " << number(o.psnr_db) << ", \"identical\": " << (a.exact == 1.0 ? "true" : "false") << ",\n"
      << in << "\"stdout_equal\": " << (o.stdout_equal ? "true" : "false")
      << ", \"stdout_difference\": " << (o.stdout_difference.empty() ? "null" : json_string(o.stdout_difference))
      << ",\n" << in << "\"below_threshold\": " << (o.below_threshold ? "true" : "false")
      << ", \"threshold\": " << (o.threshold_note.empty() ? "null" : json_string(o.threshold_note)) << ",\n"
      << in << "\"side_by_side\": " << json_string((o.dir / "side_by_side.png").string());
  }
  j << "\n" << indent << "}";
  return j.str();
}

std::string one_line(const Outcome& o) {
  if (!o.compared) return "FAILED";
  char b[256];
  const auto& a = o.agreement;
  std::snprintf(b, sizeof b, "%s (exact %.3f%%, +-1 %.3f%%, max diff %d, coverage mismatches %zu of %zu, PSNR %s dB)",
                verdict(o).c_str(), 100 * a.exact, 100 * a.within1, a.max_channel_diff, a.coverage_mismatches,
                a.covered, std::isfinite(o.psnr_db) ? number(o.psnr_db).c_str() : "inf");
  return b;
}

void print(const Outcome& o) {
  std::printf("%s (%dx%d): %s\n", o.name.c_str(), o.width, o.height, one_line(o).c_str());
  std::printf("  render time%s: miniGL %.1f ms, Mesa %.1f ms\n", o.scene ? "" : " (the whole run)", o.side[0].ms,
              o.side[1].ms);
  std::printf("  stdout: %s\n", o.stdout_equal ? "equal" : ("differs, " + o.stdout_difference).c_str());
  std::printf("  side by side: %s\n", (o.dir / "side_by_side.png").c_str());
}

// Failures go to stderr with the side and the compiler's or program's own words.
void report_failure(const Outcome& o) {
  for (const SideOutcome& s : o.side)
    if (!s.failure.empty()) std::fprintf(stderr, "mgl-compare: %s: %s\n", o.name.c_str(), s.failure.c_str());
  if (!o.problem.empty()) std::fprintf(stderr, "mgl-compare: %s: %s\n", o.name.c_str(), o.problem.c_str());
}

bool write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  return static_cast<bool>(f.flush());
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

// The directory's report as a page: one row per program, worst first, its side-by-side
// picture and figures, or what failed. Relative paths, no network: opens from the disk.
std::string html_report(std::vector<const Outcome*> rows, const fs::path& out) {
  auto rank = [](const Outcome* o) {
    const std::string v = verdict(*o);
    return v == "failed" ? 0 : v == "differs" ? 1 : v == "within +-1" ? 2 : 3;
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const Outcome* a, const Outcome* b) { return rank(a) < rank(b); });
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>mgl-compare: miniGL vs Mesa</title>"
    << "<style>body{font-family:sans-serif;margin:1em}td{border-bottom:1px solid #ddd;padding:4px 8px;vertical-align:top}"
    << "img{image-rendering:pixelated;max-width:900px}.failed,.differs{background:#f8d0d0}.close{background:#f5f0c8}"
    << ".exact{background:#d8f5d8}pre{white-space:pre-wrap;max-width:60em}</style></head><body>\n"
    << "<h1>mgl-compare: miniGL vs Mesa</h1><p>" << rows.size()
    << " programs; each picture is miniGL | Mesa | difference (grey: largest channel difference &times;32, red: drawn by "
       "miniGL only, green: by Mesa only).</p>\n<table>\n";
  for (const Outcome* o : rows) {
    const std::string v = verdict(*o);
    const std::string cls = v == "exact" ? "exact" : v == "within +-1" ? "close" : v;
    h << "<tr><td class=\"" << cls << "\"><b>" << html_escape(o->name) << "</b><br>" << html_escape(v) << "</td><td>";
    if (o->compared) {
      h << html_escape(one_line(*o)) << "<br>render time (the whole run): miniGL " << number(o->side[0].ms) << " ms, Mesa "
        << number(o->side[1].ms) << " ms<br>stdout: "
        << (o->stdout_equal ? std::string("equal") : html_escape("differs, " + o->stdout_difference)) << "<br><img src=\""
        << html_escape(fs::relative(o->dir / "side_by_side.png", out).generic_string()) << "\" alt=\"" << html_escape(o->name)
        << "\">";
    } else {
      for (const SideOutcome& s : o->side)
        if (!s.failure.empty()) h << "<pre>" << html_escape(s.failure) << "</pre>";
      if (!o->problem.empty()) h << "<pre>" << html_escape(o->problem) << "</pre>";
    }
    h << "</td></tr>\n";
  }
  h << "</table></body></html>\n";
  return h.str();
}

// The programs of a directory: each source file alone, each subdirectory of sources as one.
std::vector<std::pair<std::string, std::vector<fs::path>>> programs_in(const fs::path& dir) {
  std::vector<std::pair<std::string, std::vector<fs::path>>> list;
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  for (const fs::path& p : entries) {
    if (fs::is_regular_file(p) && is_source(p)) {
      list.push_back({p.stem().string(), {p}});
    } else if (fs::is_directory(p)) {
      std::vector<fs::path> srcs;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file() && is_source(e.path())) srcs.push_back(e.path());
      std::sort(srcs.begin(), srcs.end());
      if (!srcs.empty()) list.push_back({p.filename().string(), srcs});
    }
  }
  return list;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::vector<std::string> inputs;
  std::string scene;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "mgl-compare: %s needs a value\n", a.c_str());
        std::exit(usage(2));
      }
      return argv[++i];
    };
    auto percent = [&]() {
      const char* v = value();
      char* end = nullptr;
      const double p = std::strtod(v, &end);
      if (*end || p < 0 || p > 100) {
        std::fprintf(stderr, "mgl-compare: %s wants a percentage, not \"%s\"\n", a.c_str(), v);
        std::exit(2);
      }
      return p;
    };
    if (a == "-h" || a == "--help") return usage(0);
    else if (a == "-o" || a == "--output") o.out = value();
    else if (a == "-f" || a == "--flags") o.flags.push_back(value());
    else if (a == "--frames") o.frames = value();
    else if (a == "--events") o.events = value();
    else if (a == "--min-exact") o.min_exact = percent();
    else if (a == "--min-within1") o.min_within1 = percent();
    else if (a == "--timeout") o.timeout_s = std::atof(value());
    else if (a == "--scene") scene = value();
    else if (a == "--list") list = true;
    else if (a == "-q" || a == "--quiet") o.quiet = true;
    else if (a == "--size") {
      int w = 0, h = 0;
      char t = 0;
      if (std::sscanf(value(), "%dx%d%c", &w, &h, &t) != 2 || w <= 0 || h <= 0 || w > 4096 || h > 4096) return usage(2);
      o.scene_params.width = w;
      o.scene_params.height = h;
    } else if (a == "--") {
      o.program_args.assign(argv + i + 1, argv + argc);
      break;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "mgl-compare: unknown option %s\n", a.c_str());
      return usage(2);
    } else inputs.push_back(a);
  }
  if (list) {
    for (const auto& s : harness::scene_registry(harness::Side::minigl)) std::printf("%-32s %s\n", s.name, s.description);
    return 0;
  }
  // A lone argument that is no file but a scene's name is that scene.
  if (scene.empty() && inputs.size() == 1 && !fs::exists(inputs[0]) && harness::find_scene(harness::Side::minigl, inputs[0]))
    scene = inputs[0], inputs.clear();
  if (scene.empty() == inputs.empty()) {
    std::fprintf(stderr, "mgl-compare: give program sources, a directory, or --scene NAME\n");
    return usage(2);
  }
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) {
    std::fprintf(stderr, "mgl-compare: cannot create %s: %s\n", o.out.c_str(), ec.message().c_str());
    return 2;
  }
  o.out = fs::absolute(o.out);

  auto finish_one = [&](const Outcome& r) {
    write_text(r.dir / "summary.json", json(r, "") + "\n");
    if (failed(r)) {
      report_failure(r);
      return 3;
    }
    if (!o.quiet) print(r);
    if (r.below_threshold) {
      std::fprintf(stderr, "mgl-compare: %s: %s\n", r.name.c_str(), r.threshold_note.c_str());
      return 1;
    }
    return 0;
  };

  if (!scene.empty()) return finish_one(compare_scene(scene, o, o.out));

  Config cfg;
  std::string err;
  if (!load_config(cfg, err)) {
    std::fprintf(stderr, "mgl-compare: %s\n", err.c_str());
    return 3;
  }
  if (inputs.size() == 1 && fs::is_directory(inputs[0])) {
    const auto programs = programs_in(inputs[0]);
    if (programs.empty()) {
      std::fprintf(stderr, "mgl-compare: no C or C++ programs in %s\n", inputs[0].c_str());
      return 2;
    }
    std::vector<Outcome> results;
    std::size_t n = 0, n_failed = 0, n_below = 0;
    for (const auto& [name, sources] : programs) {
      ++n;
      results.push_back(compare_program(name, sources, cfg, o, o.out / name));
      const Outcome& r = results.back();
      write_text(r.dir / "summary.json", json(r, "") + "\n");
      n_failed += failed(r);
      n_below += r.below_threshold;
      std::printf("[%zu/%zu] %-24s %s\n", n, programs.size(), name.c_str(), one_line(r).c_str());
      std::fflush(stdout);
      if (failed(r)) report_failure(r);
    }
    std::size_t exact = 0, close = 0;
    std::string body;
    for (const Outcome& r : results) {
      exact += verdict(r) == "exact";
      close += verdict(r) == "within +-1";
      body += (body.empty() ? "    " : ",\n    ") + json(r, "    ");
    }
    std::ostringstream rep;
    rep << "{\n  \"programs\": " << results.size() << ", \"exact\": " << exact << ", \"within1\": " << close
        << ", \"differ\": " << results.size() - exact - close - n_failed << ", \"failed\": " << n_failed
        << ", \"below_threshold\": " << n_below << ",\n  \"results\": [\n" << body << "\n  ]\n}\n";
    write_text(o.out / "report.json", rep.str());
    std::vector<const Outcome*> rows;
    for (const Outcome& r : results) rows.push_back(&r);
    write_text(o.out / "index.html", html_report(rows, o.out));
    std::printf("%zu programs: %zu exact, %zu within +-1, %zu differ, %zu failed\nReport: %s and %s\n", results.size(),
                exact, close, results.size() - exact - close - n_failed, n_failed, (o.out / "report.json").c_str(),
                (o.out / "index.html").c_str());
    return n_failed ? 3 : n_below ? 1 : 0;
  }

  std::vector<fs::path> sources;
  for (const std::string& in : inputs) {
    if (!fs::is_regular_file(in)) {
      std::fprintf(stderr, "mgl-compare: %s: no such file\n", in.c_str());
      return 2;
    }
    if (!is_source(in)) {
      std::fprintf(stderr, "mgl-compare: %s: not a C or C++ source (.c, .cpp, .cc, .cxx)\n", in.c_str());
      return 2;
    }
    sources.emplace_back(in);
  }
  return finish_one(compare_program(sources.front().stem().string(), sources, cfg, o, o.out));
}
