// libFuzzer target: the decoded call stream on Mesa and on miniGL; aborts where miniGL
// reports an error Mesa does not (fuzz_check.cpp), so libFuzzer keeps the input.
#include "fuzz_check.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string finding = mgl::fuzz::differential_finding(data, size);
  if (!finding.empty()) {
    std::fprintf(stderr, "miniGL differs from Mesa: %s\n", finding.c_str());
    std::abort();
  }
  return 0;
}
