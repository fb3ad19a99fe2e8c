#include "sim/cell_average.h"

#include <algorithm>
#include <cmath>

#include "physics/vorticity.h"
#include "sim/pair_loop.h"
#include "sim/pair_terms.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

// Calls f(cell, dx, dy, dz, r2) for each non-empty cell of the 27 around
// particle i whose mean position lies within the support.
template <class F>
void for_each_cell_mean(const Grid& g, const CellAverages& c, float xi, float yi, float zi,
                        float r2max, F&& f) {
  const int32_t ci = g.coord(xi, 0), cj = g.coord(yi, 1), ck = g.coord(zi, 2);
  for (int32_t k = ck - 1; k <= ck + 1; ++k) {
    if (k < 0 || k >= g.dims[2]) continue;
    for (int32_t j = cj - 1; j <= cj + 1; ++j) {
      if (j < 0 || j >= g.dims[1]) continue;
      for (int32_t i = ci - 1; i <= ci + 1; ++i) {
        if (i < 0 || i >= g.dims[0]) continue;
        const std::size_t cell = g.linear(i, j, k);
        if (c.count[cell] == 0) continue;
        const float dx = xi - c.x[cell], dy = yi - c.y[cell], dz = zi - c.z[cell];
        const float r2 = dx * dx + dy * dy + dz * dz;
        if (r2 < r2max) f(cell, dx, dy, dz, r2);
      }
    }
  }
}

void resize_cells(CellAverages& c, std::size_t cells) {
  for (auto* v : {&c.count, &c.x, &c.y, &c.z, &c.vx, &c.vy, &c.vz, &c.temperature, &c.number_density,
                  &c.pressure, &c.omega_mag, &c.mass, &c.alpha}) {
    v->assign(cells, 0.0f);
  }
}

}  // namespace

void cell_means(WorldState& w) {
  ParticleView P(w);
  const Grid& g = w.grid;
  CellAverages& c = w.cells;
  resize_cells(c, g.cell_count());

  // Means of position, velocity and temperature per cell; each cell is one
  // contiguous particle range, summed in index order.
  const auto cells = static_cast<int64_t>(g.cell_count());
#pragma omp parallel for schedule(static)
  for (int64_t cell = 0; cell < cells; ++cell) {
    const uint32_t b = g.begin[cell], e = g.end[cell];
    if (b == e) continue;
    float sx = 0, sy = 0, sz = 0, svx = 0, svy = 0, svz = 0, sT = 0;
    for (uint32_t n = b; n < e; ++n) {
      sx += P.x[n]; sy += P.y[n]; sz += P.z[n];
      svx += P.vx[n]; svy += P.vy[n]; svz += P.vz[n];
      sT += P.T[n];
    }
    const auto count = static_cast<float>(e - b);
    const float inv = 1.0f / count;
    c.count[cell] = count;
    c.x[cell] = sx * inv; c.y[cell] = sy * inv; c.z[cell] = sz * inv;
    c.vx[cell] = svx * inv; c.vy[cell] = svy * inv; c.vz[cell] = svz * inv;
    c.temperature[cell] = sT * inv;
  }
}

NeighbourCount cell_average_density(WorldState& w, PassPart part) {
  ParticleView P(w);
  const Grid& g = w.grid;
  const CellAverages& c = w.cells;
  const SolverDef& sv = w.scene.solver;
  const CubicSpline K = w.kernel;
  const DensityConstants dc = density_constants(w);
  uint64_t nsum = 0;
  uint32_t nmax = 0;
  // The owned particles' (sim/partition.h: the ghosts' come from their owners).
#pragma omp parallel for schedule(static) reduction(+ : nsum) reduction(max : nmax)
  for (uint32_t i = w.own_begin; i < w.own_end; ++i) {
    if (!part.takes(i)) continue;
    DensitySums sum;
    uint32_t count = 0;
    for_each_cell_mean(g, c, P.x[i], P.y[i], P.z[i], K.support2,
                       [&](std::size_t cell, float dx, float dy, float dz, float r2) {
                         sum.add(K, c.count[cell], std::sqrt(r2), dx, dy, dz, c.vx[cell] - P.vx[i],
                                 c.vy[cell] - P.vy[i], c.vz[cell] - P.vz[i]);
                         ++count;
                       });
    finish_density(P, i, sum, K, sv, dc);
    nsum += count;
    nmax = std::max(nmax, count);
  }
  return {nsum, nmax};
}

void cell_average_forces(WorldState& w) {
  ParticleView P(w);
  const Grid& g = w.grid;
  CellAverages& c = w.cells;

  const auto cells = static_cast<int64_t>(g.cell_count());
#pragma omp parallel for schedule(static)
  for (int64_t cell = 0; cell < cells; ++cell) {
    const uint32_t b = g.begin[cell], e = g.end[cell];
    if (b == e) continue;
    float sd = 0, sp = 0, sw = 0, sm = 0, sa = 0;
    for (uint32_t n = b; n < e; ++n) {
      sd += 1.0f / P.inv_delta[n]; sp += P.p[n]; sw += P.wmag[n]; sm += P.m[n]; sa += P.alpha[n];
    }
    const float inv = 1.0f / static_cast<float>(e - b);
    c.number_density[cell] = sd * inv;
    c.pressure[cell] = sp * inv;
    c.omega_mag[cell] = sw * inv;
    c.mass[cell] = sm * inv;
    c.alpha[cell] = sa * inv;
  }

  const SolverDef& sv = w.scene.solver;
  const CubicSpline K = w.kernel;
  const PairConstants pc{sv.viscosity, 0.01f * K.h * K.h};
  const bool eos = sv.pressure_solver == PressureSolver::wcsph;
  // The owned particles' forces: no ghost's is read (sim/partition.h).
#pragma omp parallel for schedule(static)
  for (uint32_t i = w.own_begin; i < w.own_end; ++i) {
    const PairSide pi{P.inv_delta[i], P.p_d2[i], P.m[i], P.vx[i], P.vy[i], P.vz[i], P.T[i], P.wmag[i], P.alpha[i]};
    ForceSums sum;
    for_each_cell_mean(g, c, P.x[i], P.y[i], P.z[i], K.support2,
                       [&](std::size_t cell, float dx, float dy, float dz, float r2) {
                         // With dfsph the pressure is the solves', not a force term.
                         const float delta = c.number_density[cell];
                         const float pd2 = eos ? pressure_factor(c.pressure[cell], delta) : 0.0f;
                         const PairSide pj{1.0f / delta, pd2, c.mass[cell], c.vx[cell], c.vy[cell], c.vz[cell],
                                           c.temperature[cell], c.omega_mag[cell], c.alpha[cell]};
                         sum.add(pc, pi, pj, c.count[cell], dx, dy, dz, r2, K.grad_factor(std::sqrt(r2)));
                       });
    finish_forces(P, i, sum, sv.vorticity_confinement, K.h);
  }
}

}  // namespace wisp
