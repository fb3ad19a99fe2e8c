// Stage (pressure_solver "dfsph" only): the divergence and density solves of
// physics/dfsph.h, each a loop of two passes over the neighbours until the
// mean error is small enough.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/exact_sum.h"
#include "physics/dfsph.h"
#include "sim/coarse_level.h"
#include "sim/open_faces.h"
#include "sim/packed_lanes.h"
#include "sim/pair_loop.h"
#include "sim/solve_density.h"
#include "sim/solve_lists.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

// The share of the coarse correction applied (coarse_correction below).
constexpr float kCoarseShare = 0.5f;

enum class Solve { divergence, density };

// The mean error of the simulation's particles (of all processes of a spread
// one) from an exact sum: the same bits for any thread or process count, and
// with it the number of corrections.
double mean_error(WorldState& w) {
  const float* err = w.scratch.dfsph.error.data();
  const auto lo = static_cast<int64_t>(w.own_begin), hi = static_cast<int64_t>(w.own_end);
  ExactSum total;
#pragma omp parallel
  {
    ExactSum mine;
#pragma omp for schedule(static) nowait
    for (int64_t i = lo; i < hi; ++i) mine.add(err[i]);
#pragma omp critical(wisp_mean_error)
    total.add(mine);
  }
  auto count = static_cast<uint64_t>(hi - lo);
  if (w.part) {
    uint64_t words[ExactSum::kLimbs + 1];
    total.to_limbs(words);
    words[ExactSum::kLimbs] = count;
    w.part->sum(words, ExactSum::kLimbs + 1);
    total = ExactSum::from_limbs(words);
    count = words[ExactSum::kLimbs];
  }
  return total.value() / static_cast<double>(std::max<uint64_t>(1, count));
}

// Whether test(i) holds for any particle of the simulation.
template <class Test>
bool any_particle(WorldState& w, Test&& test) {
  int found = 0;
  const auto lo = static_cast<int64_t>(w.own_begin), hi = static_cast<int64_t>(w.own_end);
#pragma omp parallel for schedule(static) reduction(max : found)
  for (int64_t i = lo; i < hi; ++i) found = std::max(found, test(i) ? 1 : 0);
  if (w.part) found = w.part->max(static_cast<float>(found)) > 0.0f ? 1 : 0;
  return found != 0;
}

// A spread simulation's ghosts take their owners' velocities: each pass
// reads on the neighbours what the last wrote.
void refresh_ghost_velocities(WorldState& w) {
  ParticleView P(w);
  refresh_ghosts(w, {P.vx, P.vy, P.vz});
}

// The number density of particle i the solves correct (sim/solve_density.h).
[[gnu::always_inline]] inline float number_density(const WorldState& w, const ParticleView& P, std::size_t i) {
  const std::vector<float>& own = w.scratch.dfsph.delta;
  return own.empty() ? 1.0f / P.inv_delta[i] : own[i];
}

// D delta / Dt of particles lo..hi-1, and from it beta and the error; the
// first pass of a step also finds the diagonal D (physics/dfsph.h). With the
// coarse level, that first pass also sums each particle's c_{j,a} from the
// same gradients (sim/coarse_level.h), and every pass keeps D delta / Dt (0
// in the buffers): a solve's last pass measures the state the coarse
// correction starts from.
// A template inlined into the two vector-cloned entries below, one per value
// of with_diagonal (function templates cannot be cloned themselves).
template <bool with_diagonal>
inline __attribute__((always_inline)) void source_range(WorldState& w, Solve solve, float dt, PassPart part,
                                                        uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
  ParticleView P(w);
  DfsphScratch& d = w.scratch.dfsph;
  const CubicSpline K = w.kernel;
  const float delta0 = w.rest_number_density;
  const float omega = d.relaxation;
  const bool walls = d.wall_terms;
  const float* coming = w.scratch.bgv.empty() ? nullptr : w.scratch.bgv.data();
  const int8_t* buffer = w.open.active ? w.scratch.buffer_face.data() : nullptr;
  float* kept_rate = d.coarse_level ? d.rate.data() : nullptr;
  CoarseScratch* coarse = with_diagonal && d.coarse_level ? &d.coarse : nullptr;
  const float *pos4 = d.pos4.data(), *vel4 = d.vel4.data();
  for_solve_neighbours(
      w, thread_lists(w), lo, hi, nbr, [&](uint32_t i, const uint32_t* list, uint32_t, uint32_t padded) __attribute__((always_inline)) {
        const float xi = P.x[i], yi = P.y[i], zi = P.z[i];
        const float vxi = P.vx[i], vyi = P.vy[i], vzi = P.vz[i];
        float div[kLanes] = {}, gx[kLanes] = {}, gy[kLanes] = {}, gz[kLanes] = {}, g2[kLanes] = {};
        std::optional<CoarseTerms> terms;  // constructed for every particle: it clears i's slots
        if constexpr (with_diagonal) {
          if (coarse) {
            terms.emplace(*coarse, i);
            if (!terms->wanted()) terms.reset();
          }
        }
        for (uint32_t b = 0; b < padded; b += kLanes) {
          float lx[kLanes], ly[kLanes], lz[kLanes];  // each neighbour's gradient, for the coarse terms
          float nx[kLanes], ny[kLanes], nz[kLanes], unused[kLanes], nvx[kLanes], nvy[kLanes], nvz[kLanes];
          load_lanes(pos4, list + b, nx, ny, nz, unused);
          load_lanes(vel4, list + b, nvx, nvy, nvz, unused);
#pragma omp simd
          for (uint32_t l = 0; l < kLanes; ++l) {
            const float dx = xi - nx[l], dy = yi - ny[l], dz = zi - nz[l];
            // grad W_ij; zero for i itself and the padding.
            const float s = K.grad_factor(std::sqrt(dx * dx + dy * dy + dz * dz));
            const float ax = s * dx, ay = s * dy, az = s * dz;
            div[l] += (vxi - nvx[l]) * ax + (vyi - nvy[l]) * ay + (vzi - nvz[l]) * az;
            if constexpr (with_diagonal) {
              gx[l] += ax; gy[l] += ay; gz[l] += az;
              g2[l] += (ax * ax + ay * ay + az * az) / P.m[list[b + l]];
              lx[l] = ax; ly[l] = ay; lz[l] = az;
            }
          }
          if constexpr (with_diagonal) {
            if (terms) terms->take(list + b, kLanes, lx, ly, lz);
          }
        }
        const float delta = number_density(w, P, i);
        // The walls' share of the number density (sim/boundary.cpp) has
        // gradient -bg: it grows as a particle nears a wall.
        const float bx = walls ? w.scratch.bgx[i] : 0.0f, by = walls ? w.scratch.bgy[i] : 0.0f,
                    bz = walls ? w.scratch.bgz[i] : 0.0f;
        if constexpr (with_diagonal) {
          d.inv_d[i] = dfsph_inverse_diagonal(delta, P.m[i], sum_lanes(gx) - bx, sum_lanes(gy) - by,
                                              sum_lanes(gz) - bz, sum_lanes(g2));
          if (terms) terms->finish(bx, by, bz);
        }
        // A moving wall compresses what it comes toward: the rate is of the
        // velocity relative to the wall's, (v_i - v_wall) . bg.
        float rate = sum_lanes(div) - (vxi * bx + vyi * by + vzi * bz);
        if (coming) rate += coming[i];
        if (buffer && buffer[i] >= 0) {
          // A buffer particle stands at the ambient pressure: it pushes on nothing.
          d.beta[i] = 0;
          d.error[i] = 0;
          if (kept_rate) kept_rate[i] = 0;
          return;
        }
        if (kept_rate) kept_rate[i] = rate;
        if (solve == Solve::divergence) {
          d.beta[i] = omega * divergence_beta(rate, d.inv_d[i], dt);
          d.error[i] = std::max(rate, 0.0f) * dt / delta0;
        } else {
          const float delta_star = delta + dt * rate;
          d.beta[i] = omega * density_beta(delta_star, delta0, d.inv_d[i], dt);
          d.error[i] = std::max(delta_star - delta0, 0.0f) / delta0;
        }
      },
      part);
}

WISP_VECTOR_CLONES void source_range_with_diagonal(WorldState& w, Solve solve, float dt, PassPart part, uint32_t lo,
                                                   uint32_t hi, std::vector<uint32_t>& nbr) {
  source_range<true>(w, solve, dt, part, lo, hi, nbr);
}

WISP_VECTOR_CLONES void source_range_without_diagonal(WorldState& w, Solve solve, float dt, PassPart part, uint32_t lo,
                                                      uint32_t hi, std::vector<uint32_t>& nbr) {
  source_range<false>(w, solve, dt, part, lo, hi, nbr);
}

// Returns the mean error. The ghosts then hold their owners' beta, which the
// apply pass reads.
double source_pass(WorldState& w, Solve solve, float dt, bool with_diagonal) {
  pack_velocities(w);
  pass_with_ghost_values(w, {w.scratch.dfsph.beta.data()}, [&](PassPart part) {
    on_owned(w, [&](uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
      if (with_diagonal) {
        source_range_with_diagonal(w, solve, dt, part, lo, hi, nbr);
      } else {
        source_range_without_diagonal(w, solve, dt, part, lo, hi, nbr);
      }
      return NeighbourCount{};
    });
  });
  return mean_error(w);
}

// v_i -= (dt / m_i) sum_j (beta_i + beta_j) grad W_ij. It reads beta and
// positions only, so velocities change in place. Each particle's beta, times
// kappa_scale (dt or dt^2), is added to its kappa (unless null), for the next step's warm
// start. With add_pressure, the pressure this correction applied,
// p = delta^2 beta, is added to the output's pressure.
WISP_VECTOR_CLONES void apply_range(WorldState& w, float dt, float* kappa, float kappa_scale, bool add_pressure,
                                    PassPart part, uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
  ParticleView P(w);
  const DfsphScratch& d = w.scratch.dfsph;
  const CubicSpline K = w.kernel;
  const float *bgx = w.scratch.bgx.data(), *bgy = w.scratch.bgy.data(), *bgz = w.scratch.bgz.data();
  const float wall_share = d.wall_terms ? 1.0f : 0.0f;
  const float* pos4 = d.pos4.data();
  const float* own = d.delta.empty() ? nullptr : d.delta.data();  // number_density()
  for_solve_neighbours(
      w, thread_lists(w), lo, hi, nbr, [&](uint32_t i, const uint32_t* list, uint32_t, uint32_t padded) __attribute__((always_inline)) {
        const float xi = P.x[i], yi = P.y[i], zi = P.z[i], bi = d.beta[i];
        float ax[kLanes] = {}, ay[kLanes] = {}, az[kLanes] = {};
        for (uint32_t b = 0; b < padded; b += kLanes) {
          float nx[kLanes], ny[kLanes], nz[kLanes], nb[kLanes];
          load_lanes(pos4, list + b, nx, ny, nz, nb);
#pragma omp simd
          for (uint32_t l = 0; l < kLanes; ++l) {
            const float dx = xi - nx[l], dy = yi - ny[l], dz = zi - nz[l];
            const float s = (bi + nb[l]) * K.grad_factor(std::sqrt(dx * dx + dy * dy + dz * dz));
            ax[l] += s * dx; ay[l] += s * dy; az[l] += s * dz;
          }
        }
        // The walls push with the particle's own beta (mirrored pressure,
        // Akinci et al. 2012) along -grad of their density, bg.
        const float k = dt / P.m[i];
        const float bw = bi * wall_share;
        P.vx[i] -= k * (sum_lanes(ax) - bw * bgx[i]);
        P.vy[i] -= k * (sum_lanes(ay) - bw * bgy[i]);
        P.vz[i] -= k * (sum_lanes(az) - bw * bgz[i]);
        if (kappa != nullptr) kappa[i] += bi * kappa_scale;
        if (add_pressure) P.p[i] += own != nullptr ? bi * own[i] * own[i] : bi / (P.inv_delta[i] * P.inv_delta[i]);
      },
      part);
}

// The ghosts then hold their owners' velocities, which the next source pass reads.
void apply_pass(WorldState& w, float dt, float* kappa, float kappa_scale, bool add_pressure) {
  pack_beta(w);
  ParticleView P(w);
  pass_with_ghost_values(w, {P.vx, P.vy, P.vz}, [&](PassPart part) {
    on_owned(w, [&](uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
      apply_range(w, dt, kappa, kappa_scale, add_pressure, part, lo, hi, nbr);
      return NeighbourCount{};
    });
  });
}

// Warm start (Bender & Koschier 2017, "Divergence-free SPH for incompressible
// and viscous fluids", IEEE TVCG 23(3), sec. 4; Bender & Koschier 2015): each
// solve begins by applying once what the same solve applied to the particle
// in the last step, its stiffness summed over the corrections. It is kept
// with the time step taken out (kappa = beta dt for the divergence solve,
// whose beta goes as 1/dt, and beta dt^2 for the density solve, 1/dt^2), so a
// step of another length applies beta = kappa / dt or kappa / dt^2: the last
// beta scaled by the ratio of the time steps. It is applied only to particles
// that are compressing at the start of the solve, as the authors'
// implementation does: the corrections only push (beta >= 0), so a push
// applied where none is needed would stay, and step by step the sums would
// only grow (unconditionally, the settled layer of tests/test_dfsph.cpp
// ended with no compression at all, blown apart). New particles have kappa 0.

// The share of the last step's stiffness a warm start applies. Whole, the
// start overshot where the flow changed from one step to the next: 1 in 25 of
// the random scenes of tests/test_random_scenes.cpp blew up with it (none
// without a warm start), and with half and the undo below none did; on the
// settled layer of tests/test_dfsph.cpp half cost 2.2 density corrections a
// step against 2.0 whole. Half is also what the authors' implementation
// applies in its divergence solve.
constexpr float kWarmShare = 0.5f;

void keep_velocities(WorldState& w, DfsphScratch& d) {
  const Particles& P = w.particles;
  const auto& c = P.core();
  const std::size_t n = P.size();
  d.kept_v.resize(3 * n);
  std::copy_n(P.f32(c.vx).data(), n, d.kept_v.data());
  std::copy_n(P.f32(c.vy).data(), n, d.kept_v.data() + n);
  std::copy_n(P.f32(c.vz).data(), n, d.kept_v.data() + 2 * n);
}

void restore_velocities(WorldState& w, const DfsphScratch& d) {
  Particles& P = w.particles;
  const auto& c = P.core();
  const std::size_t n = P.size();
  std::copy_n(d.kept_v.data(), n, P.f32(c.vx).data());
  std::copy_n(d.kept_v.data() + n, n, P.f32(c.vy).data());
  std::copy_n(d.kept_v.data() + 2 * n, n, P.f32(c.vz).data());
}

// At least two corrections, as in the paper, then until the mean error is
// below the bound or the iterations run out. with_diagonal: this is the
// step's first solve, whose first pass finds the diagonal D. Returns the
// corrections made (the warm start not counted) and sets the mean error left.
int solve(WorldState& w, Solve which, double dt_d, bool with_diagonal, float max_error, AttrId kappa_attr,
          double& error_left) {
  const auto dt = static_cast<float>(dt_d);
  const int most = w.scene.solver.dfsph.max_iterations;
  const bool density = which == Solve::density;
  float* kappa = w.particles.f32(kappa_attr).data();
  const float scale = density ? dt * dt : dt;
  DfsphScratch& d = w.scratch.dfsph;
  bool diagonal_due = with_diagonal;
  const auto n = static_cast<int64_t>(w.particles.size());
  pack_positions(w);
  double err = -1;  // the mean error of the state as it is, once a source pass has measured it
  if (d.warm_start && any_particle(w, [kappa](int64_t i) { return kappa[i] > 0; })) {
    // Only where the particle is compressing now: elsewhere the last step's
    // push would drive apart what nothing pulls back together.
    err = source_pass(w, which, dt, diagonal_due);
    diagonal_due = false;
    const float* error = d.error.data();
    const bool applies = any_particle(w, [error, kappa](int64_t i) { return error[i] > 0 && kappa[i] > 0; });
    float* beta = d.beta.data();
    const float inv_scale = kWarmShare / scale;
#pragma omp parallel for schedule(static)
    for (int64_t i = 0; i < n; ++i) {
      if (applies) beta[i] = error[i] > 0 ? kappa[i] * inv_scale : 0.0f;
      kappa[i] = 0;  // the apply pass adds back what it applies
    }
    if (applies) refresh_ghosts(w, {beta});
    if (applies) {
      // Undone if it leaves the state further from the goal than it found
      // it: a push that fit the last step can overshoot this one (after a
      // jump in the time step, or where the flow turned), and kept it would
      // feed the next step's warm start with more of the same.
      const double before = err;
      keep_velocities(w, d);
      apply_pass(w, dt, kappa, scale, density);
      hold_buffers(w);
      err = source_pass(w, which, dt, false);
      if (err > before) {
        restore_velocities(w, d);
        std::fill(kappa, kappa + n, 0.0f);
        if (density) std::fill(w.particles.f32(w.particles.core().pressure).begin(), w.particles.f32(w.particles.core().pressure).end(), 0.0f);
        err = -1;
        ++d.warm_starts_undone;
      }
    }
  } else {
    std::fill(kappa, kappa + n, 0.0f);
  }
  int iterations = 0;
  for (;;) {
    // Nothing to start from: the measurement above is the first iteration's.
    if (err < 0) err = source_pass(w, which, dt, diagonal_due);
    diagonal_due = false;
    error_left = err;
    if ((iterations >= 2 && err <= max_error) || iterations >= most) break;
    // The density solve's corrections are the pressure the output shows.
    apply_pass(w, dt, kappa, scale, density);
    hold_buffers(w);  // buffer particles move as their face says
    ++iterations;
    err = -1;
  }
  return iterations;
}

// Air mode's coarse correction (sim/coarse_level.h), after each push-only
// solve, whose last pass measured D delta / Dt of the state it left: the
// error the solve leaves predicted (divergence: dt D delta / Dt;
// density: delta + dt D delta / Dt - delta_0), summed over each aggregate, is
// half taken away (kCoarseShare) by one beta per aggregate, of either sign,
// applied once. The push-only solve alone cannot pull air together where it
// spreads apart: air blown through the domain opened voids in wakes that were
// never closed (a third of it lost), and a box of still air open at its top
// drifted out of it at 4.6 mm/s. A two-signed solve at the particles' scale
// (conjugate gradients on the same operator) closed them but took 20 to 60
// iterations a solve, and grew: the particle-scale part of the error is in the
// operator's near-null space (a pressure alternating from particle to particle
// moves none), and what it asks for is a large, alternating beta that stirs the
// particles and makes more of it. At the aggregates' scale there is no such
// part. Last rather than first, so that what the push-only solve's pushing adds
// at the aggregates' scale is taken away too: the open box drifted at 2.4 mm/s
// with the correction first, 1.5 mm/s with it last.
void coarse_correction(WorldState& w, Solve which, float dt, bool add_pressure) {
  DfsphScratch& d = w.scratch.dfsph;
  ParticleView P(w);
  const std::size_t n = P.n;
  const float delta0 = w.rest_number_density;
  d.predicted.resize(n);
  const bool density = which == Solve::density;
  // At half strength (the correction is linear in the error it takes away):
  // the outflow buffers take the fluid's velocity next to them at the next
  // step (sim/open_faces.h), which the coarse operator, holding them, cannot
  // see, and whole the correction overshot through them: a box of still air
  // open on five or six faces grew from the float's rounding to 0.1-0.4 m/s
  // within 0.4 s. At half (and at 0.7) it holds still; what is left carries
  // into the next step's solves.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    d.predicted[i] = kCoarseShare * (density ? number_density(w, P, i) + dt * d.rate[i] - delta0 : dt * d.rate[i]);
  }
  std::fill(d.beta.begin(), d.beta.end(), 0.0f);
  add_coarse_correction(w, d.predicted, d.beta);
  refresh_ghosts(w, {d.beta.data()});
  apply_pass(w, dt, nullptr, 0.0f, add_pressure);
  hold_buffers(w);
}

}  // namespace

void solve_divergence(WorldState& w, double dt) {
  // The lists the density stage kept (with cell averages, those of the
  // solves' own density, which are the first to walk them).
  w.scratch.dfsph.resize(w.particles.size());
  find_solve_number_density(w);
  // Its terms are summed by the solve's first pass.
  if (w.scratch.dfsph.coarse_level) start_coarse_level(w);
  double left = 0;
  const int iterations =
      solve(w, Solve::divergence, dt, true, w.scene.solver.dfsph.max_divergence_error, w.kappa_divergence, left);
  if (w.scratch.dfsph.coarse_level) {
    build_coarse_level(w, static_cast<float>(dt));  // for both solves: the positions and dt are the step's
    coarse_correction(w, Solve::divergence, static_cast<float>(dt), false);
  }
  w.dfsph_divergence_iterations += static_cast<uint64_t>(iterations);
  w.tally.divergence_iterations += static_cast<uint64_t>(iterations);
}

void solve_density(WorldState& w, double dt) {
  // Ghosts make no forces: their velocities are their owners' after them.
  refresh_ghost_velocities(w);
  ParticleView P(w);
#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < P.n; ++i) P.p[i] = 0;
  double left = 0;
  const int iterations =
      solve(w, Solve::density, dt, false, w.scene.solver.dfsph.max_density_error, w.kappa_density, left);
  if (w.scratch.dfsph.coarse_level) coarse_correction(w, Solve::density, static_cast<float>(dt), true);
  w.dfsph_density_iterations += static_cast<uint64_t>(iterations);
  w.tally.density_iterations += static_cast<uint64_t>(iterations);
  w.tally.density_error += left;
  ++w.tally.steps;
}

}  // namespace wisp
