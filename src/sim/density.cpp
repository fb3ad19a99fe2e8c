// Stage: density, pressure and vorticity from the neighbours (exact SPH sums).
#include <algorithm>
#include <cmath>

#include "physics/pressure.h"
#include "sim/cell_average.h"
#include "sim/stages.h"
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
    float rho = 0, ox = 0, oy = 0, oz = 0;
    uint32_t count = 0;
    const float vxi = P.vx[i], vyi = P.vy[i], vzi = P.vz[i];
    for_each_neighbour(g, P.x, P.y, P.z, i, K.support2,
                       [&](uint32_t j, float dx, float dy, float dz, float r2) {
                         const float r = std::sqrt(r2);
                         rho += K.w(r);
                         // (v_j - v_i) x grad W_ij, grad W_ij = (x_i - x_j) * grad_factor
                         const float gf = K.grad_factor(r);
                         const float dvx = P.vx[j] - vxi, dvy = P.vy[j] - vyi, dvz = P.vz[j] - vzi;
                         ox += gf * (dvy * dz - dvz * dy);
                         oy += gf * (dvz * dx - dvx * dz);
                         oz += gf * (dvx * dy - dvy * dx);
                         ++count;
                       });
    rho *= m;
    P.rho[i] = rho;
    P.p[i] = equation_of_state(rho, sv.rest_density, sv.stiffness, sv.clamp_pressure);
    const float s = m / rho;
    P.wx[i] = ox * s; P.wy[i] = oy * s; P.wz[i] = oz * s;
    P.wmag[i] = std::sqrt(P.wx[i] * P.wx[i] + P.wy[i] * P.wy[i] + P.wz[i] * P.wz[i]);
    nsum += count;
    nmax = std::max(nmax, count);
  }
  record_neighbours(w, nsum, nmax);
}

}  // namespace wisp
