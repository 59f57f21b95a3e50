#pragma once

// Private to trajbench_algorithms (not installed): the GA's Gray coding, for ga.cc and its
// tests. Inline: the GA decodes a gene or two per child.

#include <cstdint>

namespace trajbench {

// Gray code of the integer `level`, and back.
inline std::uint64_t ToGray(std::uint64_t level) { return level ^ (level >> 1); }
inline std::uint64_t FromGray(std::uint64_t gray) {
  // Each binary bit is the XOR of all Gray bits at and above it.
  for (int shift = 1; shift < 64; shift <<= 1) gray ^= gray >> shift;
  return gray;
}

}  // namespace trajbench
