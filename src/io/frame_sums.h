#pragma once
// stats.jsonl's figures of one frame as sums (io/stats.cpp): exact, so that
// they are the same bits over any thread count and for any split of the
// particles over processes, whose pieces add element by element
// (src/mpi/: a spread run's stats without gathering its particles).

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/exact_sum.h"
#include "wisp/io.h"

namespace wisp {

struct FrameSums {
  uint64_t particles = 0, smoke = 0;  // smoke: every particle but the air's
  std::vector<uint64_t> by_composition;
  WideSum mass, kinetic, air_kinetic, x, y, z, temperature, airborne;
  std::vector<std::string> aerosol_names;  // compositions that carry an aerosol column
  std::vector<WideSum> aerosol;            // kg, by aerosol_names
  double t_min = std::numeric_limits<double>::max(), t_max = std::numeric_limits<double>::lowest();  // the smoke's

  // The counts and sums as words that add element by element (each sum as
  // its limbs), and back; the names and extremes travel apart.
  std::vector<uint64_t> words() const;
  void set_words(const std::vector<uint64_t>& words);
};

FrameSums frame_sums(const Particles& particles, const SceneDef& scene);
// The stats line's particle figures (the rest is the runner's).
FrameStats frame_figures(const FrameSums& sums, const SceneDef& scene);

}  // namespace wisp
