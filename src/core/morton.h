#pragma once
// Z-order (Morton) keys of cell coordinates: sorting particles by them keeps
// particles that are close in space close in memory.

#include <cstdint>

namespace wisp {

// 20-bit key of a cell row (y, z) with coordinates below 1024.
constexpr uint32_t morton2(uint32_t j, uint32_t k) {
  auto spread = [](uint32_t v) {
    v &= 0x3ffu;
    v = (v | (v << 8)) & 0x00ff00ffu;
    v = (v | (v << 4)) & 0x0f0f0f0fu;
    v = (v | (v << 2)) & 0x33333333u;
    v = (v | (v << 1)) & 0x55555555u;
    return v;
  };
  return spread(j) | (spread(k) << 1);
}

// Inverse of morton2.
constexpr void morton2_decode(uint32_t key, uint32_t& j, uint32_t& k) {
  auto compact = [](uint32_t v) {
    v &= 0x55555555u;
    v = (v | (v >> 1)) & 0x33333333u;
    v = (v | (v >> 2)) & 0x0f0f0f0fu;
    v = (v | (v >> 4)) & 0x00ff00ffu;
    v = (v | (v >> 8)) & 0x0000ffffu;
    return v;
  };
  j = compact(key);
  k = compact(key >> 1);
}

}  // namespace wisp
