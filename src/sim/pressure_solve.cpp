// Stage (pressure_solver "dfsph" only): the divergence and density solves of
// physics/dfsph.h, each a loop of two passes over the neighbours until the
// mean error is small enough.
#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/dfsph.h"
#include "sim/pair_loop.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

enum class Solve { divergence, density };

// Sum of err[] in fixed blocks added in order: the same for any thread count,
// so the iteration count is too.
double deterministic_sum(const std::vector<float>& err) {
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (err.size() + kBlock - 1) / kBlock;
  std::vector<double> part(blocks);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    double s = 0;
    for (std::size_t i = b * kBlock; i < std::min(err.size(), (b + 1) * kBlock); ++i) s += err[i];
    part[b] = s;
  }
  double total = 0;
  for (double s : part) total += s;
  return total;
}

// D delta / Dt of particles lo..hi-1, and from it beta and the error; the
// first pass of a step also finds the diagonal D (physics/dfsph.h).
WISP_VECTOR_CLONES NeighbourCount source_range(WorldState& w, Solve solve, float dt, bool with_diagonal, uint32_t lo,
                                               uint32_t hi, std::vector<uint32_t>& nbr) {
  ParticleView P(w);
  DfsphScratch& d = w.scratch.dfsph;
  const CubicSpline K = w.kernel;
  const float delta0 = w.rest_number_density;
  return for_range_and_neighbours(
      w, P.x, P.y, P.z, lo, hi, nbr,
      [&](uint32_t i, const uint32_t* list, uint32_t, uint32_t padded) __attribute__((always_inline)) {
        const float xi = P.x[i], yi = P.y[i], zi = P.z[i];
        const float vxi = P.vx[i], vyi = P.vy[i], vzi = P.vz[i];
        float div[kLanes] = {}, gx[kLanes] = {}, gy[kLanes] = {}, gz[kLanes] = {}, g2[kLanes] = {};
        for (uint32_t b = 0; b < padded; b += kLanes) {
#pragma omp simd
          for (uint32_t l = 0; l < kLanes; ++l) {
            const uint32_t j = list[b + l];
            const float dx = xi - P.x[j], dy = yi - P.y[j], dz = zi - P.z[j];
            // grad W_ij; zero for i itself and the padding.
            const float s = K.grad_factor(std::sqrt(dx * dx + dy * dy + dz * dz));
            const float ax = s * dx, ay = s * dy, az = s * dz;
            div[l] += (vxi - P.vx[j]) * ax + (vyi - P.vy[j]) * ay + (vzi - P.vz[j]) * az;
            gx[l] += ax; gy[l] += ay; gz[l] += az;
            g2[l] += (ax * ax + ay * ay + az * az) / P.m[j];
          }
        }
        const float delta = 1.0f / P.inv_delta[i];
        if (with_diagonal) {
          d.inv_d[i] = dfsph_inverse_diagonal(delta, P.m[i], sum_lanes(gx), sum_lanes(gy), sum_lanes(gz), sum_lanes(g2));
        }
        const float rate = sum_lanes(div);
        if (solve == Solve::divergence) {
          d.beta[i] = divergence_beta(rate, d.inv_d[i], dt);
          d.error[i] = std::max(rate, 0.0f) * dt / delta0;
        } else {
          const float delta_star = delta + dt * rate;
          d.beta[i] = density_beta(delta_star, delta0, d.inv_d[i], dt);
          d.error[i] = std::max(delta_star - delta0, 0.0f) / delta0;
        }
      });
}

// Returns the mean error.
double source_pass(WorldState& w, Solve solve, float dt, bool with_diagonal) {
  on_threads(w, [&](uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
    return source_range(w, solve, dt, with_diagonal, lo, hi, nbr);
  });
  return deterministic_sum(w.scratch.dfsph.error) / static_cast<double>(std::max<std::size_t>(1, w.particles.size()));
}

// v_i -= (dt / m_i) sum_j (beta_i + beta_j) grad W_ij. It reads beta and
// positions only, so velocities change in place. With add_pressure, the
// pressure this correction applied, p = delta^2 beta, is added to the
// output's pressure.
WISP_VECTOR_CLONES NeighbourCount apply_range(WorldState& w, float dt, bool add_pressure, uint32_t lo, uint32_t hi,
                                              std::vector<uint32_t>& nbr) {
  ParticleView P(w);
  const DfsphScratch& d = w.scratch.dfsph;
  const CubicSpline K = w.kernel;
  return for_range_and_neighbours(
      w, P.x, P.y, P.z, lo, hi, nbr,
      [&](uint32_t i, const uint32_t* list, uint32_t, uint32_t padded) __attribute__((always_inline)) {
        const float xi = P.x[i], yi = P.y[i], zi = P.z[i], bi = d.beta[i];
        float ax[kLanes] = {}, ay[kLanes] = {}, az[kLanes] = {};
        for (uint32_t b = 0; b < padded; b += kLanes) {
#pragma omp simd
          for (uint32_t l = 0; l < kLanes; ++l) {
            const uint32_t j = list[b + l];
            const float dx = xi - P.x[j], dy = yi - P.y[j], dz = zi - P.z[j];
            const float s = (bi + d.beta[j]) * K.grad_factor(std::sqrt(dx * dx + dy * dy + dz * dz));
            ax[l] += s * dx; ay[l] += s * dy; az[l] += s * dz;
          }
        }
        const float k = dt / P.m[i];
        P.vx[i] -= k * sum_lanes(ax);
        P.vy[i] -= k * sum_lanes(ay);
        P.vz[i] -= k * sum_lanes(az);
        if (add_pressure) P.p[i] += bi / (P.inv_delta[i] * P.inv_delta[i]);
      });
}

void apply_pass(WorldState& w, float dt, bool add_pressure) {
  on_threads(w, [&](uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
    return apply_range(w, dt, add_pressure, lo, hi, nbr);
  });
}

// At least two corrections, as in the paper, then until the mean error is
// below the bound or the iterations run out. Returns the corrections made.
int solve(WorldState& w, Solve which, double dt_d, bool with_diagonal, float max_error) {
  const auto dt = static_cast<float>(dt_d);
  const int most = w.scene.solver.dfsph.max_iterations;
  int iterations = 0;
  for (;;) {
    const double err = source_pass(w, which, dt, with_diagonal && iterations == 0);
    if ((iterations >= 2 && err <= max_error) || iterations >= most) break;
    // The density solve's corrections are the pressure the output shows.
    apply_pass(w, dt, which == Solve::density);
    ++iterations;
  }
  return iterations;
}

}  // namespace

void solve_divergence(WorldState& w, double dt) {
  w.scratch.dfsph.resize(w.particles.size());
  w.dfsph_divergence_iterations += static_cast<uint64_t>(
      solve(w, Solve::divergence, dt, true, w.scene.solver.dfsph.max_divergence_error));
}

void solve_density(WorldState& w, double dt) {
  ParticleView P(w);
#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < P.n; ++i) P.p[i] = 0;
  w.dfsph_density_iterations +=
      static_cast<uint64_t>(solve(w, Solve::density, dt, false, w.scene.solver.dfsph.max_density_error));
}

}  // namespace wisp
