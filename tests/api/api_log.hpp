// The record of one differential call sequence. A sequence (diff_sequences.cpp) is
// compiled twice, against miniGL's headers and against Mesa's, and runs the same GL calls
// on both sides; every glGetError result and every queried value goes into a Log in call
// order. The driver (differential_test.cpp) then compares the two logs entry by entry.
//
// Each entry carries the rule it is judged by. Most must agree exactly; matrices agree
// within a few float ulps; where Mesa departs from the GL 1.5 specification the entry
// carries the specification's answer, miniGL must give it, and Mesa's answer is only
// reported. Implementation-defined values and documented miniGL gaps are reported,
// never failed.
//
// This header sees no GL header at all, so both compilations and the driver share it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mgl::apitest {

// How an entry is judged when the two sides are compared.
enum class Rule {
  exact,        // identical values (NaN equals NaN)
  as_float,     // identical once rounded to float: state Mesa keeps in float, miniGL in double
  matrix_ulps,  // each element within `ulps` float ulps of the largest magnitude of either matrix
  absolute,     // each value within `tolerance` of the other side's (feedback buffers: 1e-4)
  spec,         // miniGL must equal `expected` (the specification); Mesa's value is only reported
  informative,  // implementation-defined: printed when the sides differ, never a failure
  known_gap,    // a documented miniGL limitation (Mesa succeeds, miniGL refuses): printed, not failed
};

enum class Kind { error, integer, boolean, real, text, flag };

struct Entry {
  std::string label;
  Kind kind = Kind::integer;
  Rule rule = Rule::exact;
  int ulps = 0;
  double tolerance = 0.0;  // Rule::absolute
  std::vector<double> values;
  std::vector<double> expected;  // Rule::spec only
  std::string text;

  // Fluent rule setters: log.error("...", glGetError()).spec({GL_INVALID_ENUM}).
  Entry& spec(std::vector<double> want) {
    rule = Rule::spec;
    expected = std::move(want);
    return *this;
  }
  Entry& informative() {
    rule = Rule::informative;
    return *this;
  }
  Entry& gap() {
    rule = Rule::known_gap;
    return *this;
  }
  Entry& as_float() {
    rule = Rule::as_float;
    return *this;
  }
  Entry& within(double tol) {
    rule = Rule::absolute;
    tolerance = tol;
    return *this;
  }
  Entry& within_ulps(int n) {
    rule = Rule::matrix_ulps;
    ulps = n;
    return *this;
  }
};

class Log {
 public:
  // A glGetError result.
  Entry& error(const std::string& label, unsigned code) { return add(label, Kind::error, {double(code)}); }
  Entry& integers(const std::string& label, const int* v, int n);
  Entry& integer(const std::string& label, long long v) { return add(label, Kind::integer, {double(v)}); }
  Entry& booleans(const std::string& label, const unsigned char* v, int n);
  Entry& floats(const std::string& label, const float* v, int n);
  Entry& doubles(const std::string& label, const double* v, int n);
  // A yes/no outcome: "context created", "pointer is null", "buffer untouched".
  Entry& flag(const std::string& label, bool value) { return add(label, Kind::flag, {value ? 1.0 : 0.0}); }
  Entry& text(const std::string& label, const char* s);
  // Raw bytes (pixels, buffers), one value per byte.
  Entry& bytes(const std::string& label, const void* data, std::size_t n);

  const std::vector<Entry>& entries() const { return entries_; }

 private:
  Entry& add(const std::string& label, Kind kind, std::vector<double> values);
  std::vector<Entry> entries_;
};

// What a sequence receives: its log and, unless it makes its own contexts, the colour
// buffer of the context made current for it (width x height RGBA8, bottom row first).
struct Env {
  Log& log;
  std::vector<std::uint8_t>& buffer;
  int width, height;
};

struct SequenceConfig {
  int depth_bits = 24, stencil_bits = 8, accum_bits = 0;
  int width = 32, height = 32;
  bool own_context = false;  // the sequence creates (and destroys) its contexts itself
};

using SequenceFn = void (*)(Env&);

struct Sequence {
  const char* name;
  const char* tags;  // Catch2 tags, e.g. "[errors]"
  SequenceFn fn;
  SequenceConfig config;
};

// Totals of one comparison, for the figures the tests print.
struct CompareResult {
  std::size_t errors_compared = 0;  // glGetError results compared exactly between the sides
  std::size_t values_compared = 0;  // queried values, flags, bytes compared between the sides
  std::size_t spec_checked = 0;     // values miniGL must give by the specification (Rule::spec)
  std::size_t mesa_deviations = 0;  // of those, how many Mesa answers differently
  std::size_t informative_differences = 0;
  std::size_t known_gaps = 0;
  std::vector<std::string> failures;  // one line per mismatch
  std::vector<std::string> notes;     // Mesa deviations, informative differences and known gaps

  CompareResult& operator+=(const CompareResult& o);
};

CompareResult compare_logs(const Log& minigl, const Log& mesa);

std::string format_values(Kind kind, const std::vector<double>& values, const std::string& text = {});

}  // namespace mgl::apitest

// Each side's sequence table and runner, defined by the two compilations of
// diff_sequences.cpp (namespaces mgl::apitest::minigl and mgl::apitest::mesa).
#define MGL_APITEST_DECLARE_SIDE(side)                                                          \
  namespace mgl::apitest::side {                                                                \
  /* Safe to call during static initialization (a function-local table). */                    \
  const std::vector<Sequence>& sequences();                                                     \
  /* Runs the named sequence into `log`; false if it is unknown or no context could be made. */ \
  bool run(const std::string& name, Log& log);                                                  \
  /* Scene k (0 .. scene_count() - 1) drawn into the current context, which is width x height; \
     the scene sets every state it depends on. */                                               \
  int scene_count();                                                                            \
  void draw_scene(int k, int width, int height);                                                \
  /* A context of this side rendering into `rgba` (width x height), made current; NULL if it   \
     could not be made. close_context releases and destroys it. */                             \
  void* open_context(int width, int height, std::uint8_t* rgba);                                \
  void make_current(void* context, int width, int height, std::uint8_t* rgba);                  \
  void close_context(void* context);                                                            \
  /* glGetError of this side's current context. */                                             \
  unsigned gl_error();                                                                          \
  }
MGL_APITEST_DECLARE_SIDE(minigl)
MGL_APITEST_DECLARE_SIDE(mesa)
#undef MGL_APITEST_DECLARE_SIDE
