// Stage: density, pressure and vorticity from the neighbours (exact SPH sums).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/cell_average.h"
#include "sim/packed_lanes.h"
#include "sim/pair_loop.h"
#include "sim/solve_lists.h"
#include "sim/stages.h"
#include "sim/pair_terms.h"
#include "sim/view.h"

namespace wisp {
namespace {

// With dfsph (kept_lists), the pass keeps the lists it finds for the solves
// and the stages between them (sim/solve_lists.h), and loads its neighbours'
// positions and velocities packed (sim/packed_lanes.h). A template inlined
// into the two vector-cloned entries below.
template <bool kept_lists>
inline __attribute__((always_inline)) NeighbourCount density_range(WorldState& w, PassPart part, uint32_t lo,
                                                                   uint32_t hi, std::vector<uint32_t>& nbr) {
  ParticleView P(w);
  const SolverDef& sv = w.scene.solver;
  const CubicSpline K = w.kernel;
  const DensityConstants dc = density_constants(w);
  const float *pos4 = w.scratch.dfsph.pos4.data(), *vel4 = w.scratch.dfsph.vel4.data();
  NeighbourCount counted;
  auto body = [&](uint32_t i, const uint32_t* list, uint32_t count, uint32_t padded) __attribute__((always_inline)) {
    const float xi = P.x[i], yi = P.y[i], zi = P.z[i];
    const float vxi = P.vx[i], vyi = P.vy[i], vzi = P.vz[i];
    float rho[kLanes] = {}, ox[kLanes] = {}, oy[kLanes] = {}, oz[kLanes] = {};
    for (uint32_t b = 0; b < padded; b += kLanes) {
      if constexpr (kept_lists) {
        float nx[kLanes], ny[kLanes], nz[kLanes], unused[kLanes], nvx[kLanes], nvy[kLanes], nvz[kLanes];
        load_lanes(pos4, list + b, nx, ny, nz, unused);
        load_lanes(vel4, list + b, nvx, nvy, nvz, unused);
#pragma omp simd
        for (uint32_t l = 0; l < kLanes; ++l) {
          const float dx = xi - nx[l], dy = yi - ny[l], dz = zi - nz[l];
          const float r = std::sqrt(dx * dx + dy * dy + dz * dz);
          const float n = b + l < count ? 1.0f : 0.0f;  // padding counts nothing
          add_density_pair(K, n, r, dx, dy, dz, nvx[l] - vxi, nvy[l] - vyi, nvz[l] - vzi, rho[l], ox[l], oy[l],
                           oz[l]);
        }
      } else {
#pragma omp simd
        for (uint32_t l = 0; l < kLanes; ++l) {
          const uint32_t j = list[b + l];
          const float dx = xi - P.x[j], dy = yi - P.y[j], dz = zi - P.z[j];
          const float r = std::sqrt(dx * dx + dy * dy + dz * dz);
          const float n = b + l < count ? 1.0f : 0.0f;  // padding counts nothing
          add_density_pair(K, n, r, dx, dy, dz, P.vx[j] - vxi, P.vy[j] - vyi, P.vz[j] - vzi, rho[l], ox[l],
                           oy[l], oz[l]);
        }
      }
    }
    const DensitySums sum{sum_lanes(rho), sum_lanes(ox), sum_lanes(oy), sum_lanes(oz)};
    finish_density(P, i, sum, K, sv, dc);
    counted.sum += count;  // on_owned's ranges hold no ghosts
    counted.max = std::max(counted.max, count);
  };
  if constexpr (kept_lists) {
    for_solve_neighbours(w, thread_lists(w), lo, hi, nbr, body, part);
    return counted;
  } else {
    return for_range_and_neighbours(w, P.x, P.y, P.z, lo, hi, nbr, body, part);
  }
}

WISP_VECTOR_CLONES NeighbourCount density_range_searching(WorldState& w, PassPart part, uint32_t lo, uint32_t hi,
                                                          std::vector<uint32_t>& nbr) {
  return density_range<false>(w, part, lo, hi, nbr);
}

WISP_VECTOR_CLONES NeighbourCount density_range_keeping(WorldState& w, PassPart part, uint32_t lo, uint32_t hi,
                                                        std::vector<uint32_t>& nbr) {
  return density_range<true>(w, part, lo, hi, nbr);
}

}  // namespace

void compute_density(WorldState& w) {
  const bool cells = w.scene.solver.neighbours == NeighbourMode::cell_average;
  if (cells) cell_means(w);
  // The particles moved: lists kept in the last step are stale. The exact
  // pass loads what it packs; with cell averages it loads nothing packed.
  const bool dfsph = w.scene.solver.pressure_solver == PressureSolver::dfsph;
  if (dfsph) start_solve_lists(w, omp_get_max_threads());
  if (dfsph && !cells) {
    pack_positions(w);
    pack_velocities(w);
  }
  // What the later passes read on a neighbour (pair_terms.h: PairSide; the
  // cell means of cell_average_forces read the pressure): a ghost lacks the
  // cells beyond it to sum its own, so its owner's comes.
  ParticleView P(w);
  NeighbourCount counted;
  pass_with_ghost_values(w, {P.inv_delta, P.p_d2, P.alpha, P.wmag, P.p}, [&](PassPart part) {
    const NeighbourCount c =
        cells ? cell_average_density(w, part) : on_owned(w, [&w, part, dfsph](uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
          return dfsph ? density_range_keeping(w, part, lo, hi, nbr) : density_range_searching(w, part, lo, hi, nbr);
        });
    counted.sum += c.sum;
    counted.max = std::max(counted.max, c.max);
  });
  record_neighbours(w, counted.sum, counted.max);
}

}  // namespace wisp
