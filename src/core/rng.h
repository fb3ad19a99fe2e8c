#pragma once
// PCG32 (O'Neill 2014): small, fast, and one independent stream per emitter
// and seed, so emission never depends on thread count or on other emitters.

#include <cstdint>

namespace wisp {

class Pcg32 {
 public:
  Pcg32(uint64_t seed, uint64_t stream) : inc_((stream << 1u) | 1u) {
    next_u32();
    state_ += seed;
    next_u32();
  }

  uint32_t next_u32() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    const auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

  // Uniform in [0, 1).
  float uniform() { return static_cast<float>(next_u32() >> 8) * (1.0f / 16777216.0f); }
  // Uniform in [lo, hi).
  float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }

  // The whole generator, for checkpoints.
  struct State {
    uint64_t state, inc;
  };
  State save() const { return {state_, inc_}; }
  void load(State s) { state_ = s.state; inc_ = s.inc; }

 private:
  uint64_t state_ = 0;
  uint64_t inc_;
};

// SplitMix64 finaliser: hashes integers into well-mixed bits.
constexpr uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace wisp
