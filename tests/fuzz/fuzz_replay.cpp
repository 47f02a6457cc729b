// The corpus as a regression test, in every build (no libFuzzer needed): each file of
// tests/fuzz/corpus/ (the seeds and every finding, named after it) runs on miniGL alone
// and through the differential check. The suite's ASan+UBSan build makes a memory error
// in any of them fatal.
//   fuzz_replay DIR...   or   fuzz_replay FILE...
#include "fuzz_check.hpp"
#include "fuzz_stream.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path p(argv[i]);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  int failures = 0;
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    mgl::fuzz::minigl::run(bytes.data(), bytes.size(), false, nullptr);
    const std::string finding = mgl::fuzz::differential_finding(bytes.data(), bytes.size());
    if (!finding.empty()) {
      std::printf("FAIL %s: %s\n", f.filename().c_str(), finding.c_str());
      ++failures;
    }
  }
  std::printf("fuzz_replay: %zu inputs, %d differ from Mesa\n", files.size(), failures);
  return files.empty() || failures ? 1 : 0;
}
