// The differential fuzzer's verdict, shared by the libFuzzer target and the corpus
// replay test: the same input decoded on Mesa and on miniGL; a finding is an operation
// after which miniGL reports an error and Mesa does not (miniGL crashing or hanging is
// found by the sanitizers and libFuzzer's timeout themselves).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace mgl::fuzz {

// An empty string when the sides agree, else what differed.
std::string differential_finding(const std::uint8_t* data, std::size_t size);

}  // namespace mgl::fuzz
