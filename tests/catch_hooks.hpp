// Test cases registered at run time, before Catch2's session starts (tests/catch_main.cpp).
//
// The scene registries fill during static initialization, in an order across files that
// C++ leaves open, so a test program that wants one Catch2 case per scene (one CTest test
// each, which the suite runs in parallel) registers them from a hook instead:
//
//   static const mgl_test::BeforeSession hook([] {
//     for (const harness::SceneInfo& s : harness::scene_registry(harness::Side::minigl))
//       mgl_test::add_test_case(std::string("threads: ") + s.name, "[threads]", [fn = s.fn] { ... });
//   });
#pragma once

#include <catch2/catch.hpp>

#include <deque>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace mgl_test {

std::vector<void (*)()>& before_session();

struct BeforeSession {
  explicit BeforeSession(void (*hook)()) { before_session().push_back(hook); }
};

// Registers a Catch2 test case named `name` that runs `body`.
inline void add_test_case(std::string name, std::string tags, std::function<void()> body) {
  struct Invoker : Catch::ITestInvoker {
    std::function<void()> body;
    explicit Invoker(std::function<void()> b) : body(std::move(b)) {}
    void invoke() const override { body(); }
  };
  // Catch2 keeps references to the strings and the invoker for the whole run.
  static std::deque<std::string> strings;
  const std::string& n = strings.emplace_back(std::move(name));
  const std::string& t = strings.emplace_back(std::move(tags));
  static std::deque<Catch::AutoReg> registrations;
  registrations.emplace_back(new Invoker(std::move(body)), CATCH_INTERNAL_LINEINFO, Catch::StringRef(),
                             Catch::NameAndTags{Catch::StringRef(n), Catch::StringRef(t)});
}

}  // namespace mgl_test
