// Object names as Mesa hands them out (_mesa_HashFindFreeKeyBlock, hash.c): a block of n
// after the largest name ever used while it fits below 0xFFFFFFFF; past that the first
// run of n unused names from 1 (glBindTexture, glBindBuffer, glBeginQuery and glNewList
// take any name, 0xFFFFFFFF too).
#pragma once

#include <cstdint>

namespace mgl {

// The first of n > 0 consecutive unused names, 0 if there is no such run; `used(name)`
// says whether a name is in use.
template <class Used>
std::uint32_t free_name_block(std::uint32_t max_name, std::uint32_t n, const Used& used) {
  constexpr std::uint32_t kMaxKey = 0xFFFFFFFEu;
  if (kMaxKey - n > max_name) return max_name + 1;
  std::uint32_t run = 0, start = 1;
  for (std::uint32_t key = 1; key != kMaxKey; ++key) {
    if (used(key)) {
      run = 0;
      start = key + 1;
    } else if (++run == n) {
      return start;
    }
  }
  return 0;
}

}  // namespace mgl
