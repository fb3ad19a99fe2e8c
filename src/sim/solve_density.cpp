// sim/solve_density.h: the solves' own number density, with cell averages.
// In a file of its own on purpose: put in pressure_solve.cpp beside the
// solves' passes, this code, which exact mode never calls, made the default
// air scene's solves run 4.7 times slower (2.37 s against 0.50 s over its
// first 0.3 s). Here it leaves them as fast as before.
#include "sim/solve_density.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/simd.h"
#include "sim/pair_loop.h"
#include "sim/pair_terms.h"
#include "sim/solve_lists.h"
#include "sim/view.h"

namespace wisp {
namespace {

WISP_VECTOR_CLONES NeighbourCount particle_density_range(WorldState& w, uint32_t lo, uint32_t hi,
                                                        std::vector<uint32_t>& nbr) {
  ParticleView P(w);
  const CubicSpline K = w.kernel;
  float* delta = w.scratch.dfsph.delta.data();
  const float* walls = w.scratch.bdelta.data();
  for_solve_neighbours(
      w, thread_lists(w), lo, hi, nbr, [&](uint32_t i, const uint32_t* list, uint32_t count, uint32_t padded) __attribute__((always_inline)) {
        const float xi = P.x[i], yi = P.y[i], zi = P.z[i];
        float sum[kLanes] = {};
        for (uint32_t b = 0; b < padded; b += kLanes) {
#pragma omp simd
          for (uint32_t l = 0; l < kLanes; ++l) {
            const uint32_t j = list[b + l];
            const float dx = xi - P.x[j], dy = yi - P.y[j], dz = zi - P.z[j];
            const float n = b + l < count ? 1.0f : 0.0f;  // padding counts nothing
            sum[l] += n * K.w(std::sqrt(dx * dx + dy * dy + dz * dz));
          }
        }
        delta[i] = std::max(sum_lanes(sum) + walls[i], K.w(0.0f));
      });
  return {};
}

}  // namespace

void find_solve_number_density(WorldState& w) {
  if (w.scene.solver.neighbours != NeighbourMode::cell_average) return;
  w.scratch.dfsph.delta.resize(w.particles.size());
  on_owned(w, [&w](uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) { return particle_density_range(w, lo, hi, nbr); });
}

}  // namespace wisp
