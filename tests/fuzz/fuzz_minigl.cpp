// libFuzzer target: the decoded call stream on miniGL alone, under ASan and UBSan
// (tests/fuzz/CMakeLists.txt, MINIGL_FUZZ=ON with clang).
#include "fuzz_stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mgl::fuzz::minigl::run(data, size, false, nullptr);
  return 0;
}
