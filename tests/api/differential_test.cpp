// The differential API tests: every sequence of diff_table.cpp becomes one Catch2 test
// case (one CTest test), run on Mesa and on miniGL and compared entry by entry. Each
// prints how many error codes and values it compared, and its notes: where Mesa departs
// from the specification, implementation-defined differences and known miniGL gaps.
//
// This file sees no GL header; it reaches the two compilations of the sequences through
// api_log.hpp.
#include "api_log.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <deque>
#include <set>
#include <string>

namespace {

using namespace mgl::apitest;

struct Outcome {
  bool ran = false;
  CompareResult result;
};

Outcome compare_sequence(const std::string& name) {
  Outcome o;
  Log on_mesa, on_minigl;
  const bool mesa_ran = mesa::run(name, on_mesa);
  const bool minigl_ran = minigl::run(name, on_minigl);
  if (!mesa_ran) o.result.failures.push_back("Mesa could not run the sequence (no context?)");
  if (!minigl_ran) o.result.failures.push_back("miniGL could not run the sequence (no context?)");
  o.ran = mesa_ran && minigl_ran;
  if (o.ran) o.result = compare_logs(on_minigl, on_mesa);
  return o;
}

void print_figures(const std::string& name, const CompareResult& r) {
  std::printf("[%s] %zu error codes and %zu values compared with Mesa; %zu values checked against the "
              "specification (Mesa departs in %zu); %zu implementation-defined differences; %zu known gaps; "
              "%zu mismatches\n",
              name.c_str(), r.errors_compared, r.values_compared, r.spec_checked, r.mesa_deviations,
              r.informative_differences, r.known_gaps, r.failures.size());
  for (const std::string& n : r.notes) std::printf("  note: %s\n", n.c_str());
  std::fflush(stdout);
}

void check_sequence(const std::string& name) {
  const Outcome o = compare_sequence(name);
  print_figures(name, o.result);
  for (const std::string& f : o.result.failures) FAIL_CHECK(f);
  CHECK(o.result.failures.empty());
  // A sequence that compares nothing tests nothing.
  CHECK(o.result.errors_compared + o.result.values_compared + o.result.spec_checked > 0);
}

class SequenceInvoker : public Catch::ITestInvoker {
 public:
  explicit SequenceInvoker(std::string name) : name_(std::move(name)) {}
  void invoke() const override { check_sequence(name_); }

 private:
  std::string name_;
};

// One test case per sequence, registered from the table at static initialization
// (sequences() is a function-local table, safe to call then).
struct Registrar {
  std::deque<std::string> names, tags;
  std::deque<Catch::AutoReg> regs;
  Registrar() {
    for (const Sequence& s : minigl::sequences()) {
      names.push_back(std::string("diff: ") + s.name);
      tags.push_back(std::string("[differential]") + s.tags);
      regs.emplace_back(new SequenceInvoker(s.name), Catch::SourceLineInfo(__FILE__, __LINE__), Catch::StringRef(),
                        Catch::NameAndTags{names.back(), tags.back()});
    }
  }
};
const Registrar registrar;

}  // namespace

TEST_CASE("diff: both compilations list the same sequences", "[differential]") {
  std::set<std::string> a, b;
  for (const Sequence& s : minigl::sequences()) a.insert(s.name);
  for (const Sequence& s : mesa::sequences()) b.insert(s.name);
  CHECK(a == b);
  CHECK(a.size() == minigl::sequences().size());
}

// Hidden from CTest (each sequence is its own test there); run it by hand for the
// table of figures: api_tests "[summary]".
TEST_CASE("diff: totals over all sequences", "[.][summary]") {
  CompareResult total;
  std::size_t failing = 0;
  for (const Sequence& s : minigl::sequences()) {
    const Outcome o = compare_sequence(s.name);
    std::printf("  %-58s errors %4zu  values %6zu  spec %3zu (Mesa departs %2zu)  impl-defined %3zu  gaps %3zu  "
                "mismatches %zu\n",
                s.name, o.result.errors_compared, o.result.values_compared, o.result.spec_checked,
                o.result.mesa_deviations, o.result.informative_differences, o.result.known_gaps,
                o.result.failures.size());
    if (!o.result.failures.empty()) ++failing;
    total += o.result;
  }
  std::printf("TOTAL over %zu sequences: %zu error codes and %zu values compared with Mesa, %zu specification "
              "checks (Mesa departs in %zu), %zu implementation-defined differences, %zu known gaps, %zu mismatches "
              "in %zu sequences\n",
              minigl::sequences().size(), total.errors_compared, total.values_compared, total.spec_checked,
              total.mesa_deviations, total.informative_differences, total.known_gaps, total.failures.size(),
              failing);
  std::fflush(stdout);
  // The per-sequence tests fail on mismatches; this one checks the suite compares enough.
  CHECK(total.errors_compared > 500);
  CHECK(total.values_compared > 5000);
}
