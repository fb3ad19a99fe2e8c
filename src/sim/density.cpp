// Stage: density, pressure and vorticity from the neighbours (exact SPH sums).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/cell_average.h"
#include "sim/neighbour_gather.h"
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
#pragma omp parallel reduction(+ : nsum) reduction(max : nmax)
  {
    std::vector<uint32_t>& nbr = w.scratch.neighbours[static_cast<std::size_t>(omp_get_thread_num())];
    NeighbourQuery query(g, w.grid_scratch, P.x, P.y, P.z, K.support2);
#pragma omp for schedule(static)
    for (uint32_t i = 0; i < P.n; ++i) {
      const uint32_t count = query.gather(i, nbr);
      const uint32_t padded = pad_to_lanes(nbr.data(), count, i);
      const float xi = P.x[i], yi = P.y[i], zi = P.z[i];
      const float vxi = P.vx[i], vyi = P.vy[i], vzi = P.vz[i];
      float rho[kLanes] = {}, ox[kLanes] = {}, oy[kLanes] = {}, oz[kLanes] = {};
      for (uint32_t b = 0; b < padded; b += kLanes) {
#pragma omp simd
        for (uint32_t l = 0; l < kLanes; ++l) {
          const uint32_t j = nbr[b + l];
          const float dx = xi - P.x[j], dy = yi - P.y[j], dz = zi - P.z[j];
          const float r = std::sqrt(dx * dx + dy * dy + dz * dz);
          const float n = b + l < count ? 1.0f : 0.0f;  // padding counts nothing
          add_density_pair(K, n, r, dx, dy, dz, P.vx[j] - vxi, P.vy[j] - vyi, P.vz[j] - vzi, rho[l], ox[l], oy[l],
                           oz[l]);
        }
      }
      const DensitySums sum{sum_lanes(rho), sum_lanes(ox), sum_lanes(oy), sum_lanes(oz)};
      finish_density(P, i, sum, m, K, sv);
      nsum += count;
      nmax = std::max(nmax, count);
    }
  }
  record_neighbours(w, nsum, nmax);
}

}  // namespace wisp
