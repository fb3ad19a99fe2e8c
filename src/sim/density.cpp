// Stage: density, pressure and vorticity from the neighbours (exact SPH sums).
#include <algorithm>
#include <cmath>

#include "sim/cell_average.h"
#include "sim/stages.h"
#include "sim/pair_terms.h"
#include "sim/view.h"

namespace wisp {

void compute_density(WorldState& w) {
  if (w.scene.solver.neighbours == NeighbourMode::cell_average) {
    cell_average_density(w);
    return;
  }
  ParticleView P(w);
  const SolverDef& sv = w.scene.solver;
  const CubicSpline K = w.kernel;
  const float m = w.mass;
  const Grid& g = w.grid;

  uint64_t nsum = 0;
  uint32_t nmax = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : nsum) reduction(max : nmax)
  for (uint32_t i = 0; i < P.n; ++i) {
    DensitySums sum;
    uint32_t count = 0;
    const float vxi = P.vx[i], vyi = P.vy[i], vzi = P.vz[i];
    for_each_neighbour(g, P.x, P.y, P.z, i, K.support2,
                       [&](uint32_t j, float dx, float dy, float dz, float r2) {
                         sum.add(K, 1.0f, std::sqrt(r2), dx, dy, dz, P.vx[j] - vxi, P.vy[j] - vyi, P.vz[j] - vzi);
                         ++count;
                       });
    finish_density(P, i, sum, m, K, sv);
    nsum += count;
    nmax = std::max(nmax, count);
  }
  record_neighbours(w, nsum, nmax);
}

}  // namespace wisp
