#pragma once
// Shared by the benchmarks in src/run/bench*.cpp.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "wisp/bench.h"

namespace wisp::bench {

inline double seconds_per_step(const Profile& p) {
  return p.total() / static_cast<double>(std::max<uint64_t>(1, p.steps));
}

// The repeat with the median step time.
inline const Profile& median_profile(std::vector<Profile>& runs) {
  std::sort(runs.begin(), runs.end(),
            [](const Profile& a, const Profile& b) { return seconds_per_step(a) < seconds_per_step(b); });
  return runs[runs.size() / 2];
}

// Step time, stage split and rates from one profile, for r.particles.
inline void fill_step_figures(BenchResult& r, const Profile& p) {
  const double sps = seconds_per_step(p);
  r.step_ms = sps * 1e3;
  for (int s = 0; s < static_cast<int>(Stage::count); ++s) {
    r.stage_ms[s] = p.seconds[s] / static_cast<double>(std::max<uint64_t>(1, p.steps)) * 1e3;
  }
  r.steps_per_second = sps > 0 ? 1.0 / sps : 0;
  r.particle_steps_per_second = sps > 0 ? static_cast<double>(r.particles) / sps : 0;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace wisp::bench
