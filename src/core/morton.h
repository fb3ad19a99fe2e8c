#pragma once
// Z-order (Morton) keys of cell coordinates: sorting particles by them keeps
// particles that are close in space close in memory.

#include <cstdint>

namespace wisp {

// Spreads the low 10 bits of v so that two zero bits separate each.
constexpr uint32_t morton_spread10(uint32_t v) {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x030000ffu;
  v = (v | (v << 8)) & 0x0300f00fu;
  v = (v | (v << 4)) & 0x030c30c3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

// 30-bit key of a cell with coordinates below 1024 on each axis.
constexpr uint32_t morton3(uint32_t i, uint32_t j, uint32_t k) {
  return morton_spread10(i) | (morton_spread10(j) << 1) | (morton_spread10(k) << 2);
}

}  // namespace wisp
