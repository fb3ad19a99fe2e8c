// The coarse level of the two-signed solves (sim/coarse_level.h).
//
// The operator, from the solve's passes (sim/pressure_solve.cpp): a beta
// moves particle j at
//     v_j = -dt / m_j g_j,   g_j = sum_k (beta_j + beta_k) gradW_jk - beta_j b_j
// (b_j: the walls' density gradient, b = 0 without wall terms), and the
// rate it measures is rate_i = sum_k (v_i - v_k) . gradW_ik - v_i . b_i; the
// solve's product is q = -dt rate. With beta = P y, one y_a per aggregate,
//     g_j = sum_a c_{j,a} y_a,
//     c_{j,a} = [a = a(j)] (S_j - b_j) + T_{j,a},
// S_j = sum over all neighbours of gradW_jk, T_{j,a} = the same sum over the
// neighbours in aggregate a (buffer particles, whose beta is held at 0, in
// none). Summing rate over aggregate I and exchanging the double sum
// (gradW_ik = -gradW_ki) gives P^T rate = sum_j v_j . c_{j,I}, so
//     A_c(I, J) = (P^T A P)(I, J) = dt^2 sum_j c_{j,I} . c_{j,J} / m_j,
// symmetric and positive semi-definite as A is.
//
// With aggregates two supports wide, a particle's neighbours lie in its own
// aggregate or the next one along each axis: at most eight aggregates, each
// pair of them within one of each other, so A_c has 27 entries a row. It and
// the aggregates' summed error are summed in fixed point (FixedSums below),
// so that they are the same bits for any thread count and any split of the
// particles over processes, whose pieces add as integers; every process then
// solves the same coarse system.
#include "sim/coarse_level.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "sim/pair_loop.h"
#include "sim/solve_lists.h"
#include "sim/view.h"

namespace wisp {
namespace {

constexpr int kSlots = CoarseScratch::kSlots;

// The largest of the local `most`s of every process.
double largest(WorldState& w, double most) { return w.part ? -w.part->min(-most) : most; }

int offset_index(int dx, int dy, int dz) { return (dx + 1) + 3 * ((dy + 1) + 3 * (dz + 1)); }

// The aggregate of the cell (i, j, k) of the aggregate grid.
int32_t aggregate_at(const CoarseScratch& c, int i, int j, int k) { return i + c.dims[0] * (j + c.dims[1] * k); }

void aggregate_coords(const CoarseScratch& c, int32_t a, int& i, int& j, int& k) {
  i = a % c.dims[0];
  j = (a / c.dims[0]) % c.dims[1];
  k = a / (c.dims[0] * c.dims[1]);
}

// Each particle's aggregate: its cell in a grid of width two supports over
// the domain, those outside it (a buffer beyond an open face) in the nearest.
void assign_aggregates(WorldState& w) {
  CoarseScratch& c = w.scratch.dfsph.coarse;
  const DomainDef& dom = w.scene.domain;
  // As many whole aggregates along each axis as fit at two supports or more,
  // so that none is a sliver at the far wall.
  const float least = 2.0f * w.kernel.support;
  for (int a = 0; a < 3; ++a) {
    const float extent = dom.max[a] - dom.min[a];
    c.origin[a] = dom.min[a];
    c.dims[a] = std::max(1, static_cast<int>(std::floor(extent / least)));
    c.inv_width[a] = static_cast<float>(c.dims[a]) / extent;
  }
  ParticleView P(w);
  c.of.resize(P.n);
  const int8_t* buffer = w.open.active ? w.scratch.buffer_face.data() : nullptr;
  const float* pos[3] = {P.x, P.y, P.z};
#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < P.n; ++i) {
    if (buffer && buffer[i] >= 0) {
      c.of[i] = -1;
      continue;
    }
    int cell[3];
    for (int a = 0; a < 3; ++a) {
      const auto k = static_cast<int>(std::floor((pos[a][i] - c.origin[a]) * c.inv_width[a]));
      cell[a] = std::clamp(k, 0, c.dims[a] - 1);
    }
    c.of[i] = aggregate_at(c, cell[0], cell[1], cell[2]);
  }
}

// y = A_c x over the 27 offsets.
void coarse_multiply(const CoarseScratch& c, const std::vector<double>& x, std::vector<double>& y) {
  const auto n = static_cast<int32_t>(x.size());
#pragma omp parallel for schedule(static)
  for (int32_t a = 0; a < n; ++a) {
    int i, j, k;
    aggregate_coords(c, a, i, j, k);
    double sum = 0;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int ii = i + dx, jj = j + dy, kk = k + dz;
          if (ii < 0 || jj < 0 || kk < 0 || ii >= c.dims[0] || jj >= c.dims[1] || kk >= c.dims[2]) continue;
          sum += c.a[static_cast<std::size_t>(a) * 27 + static_cast<std::size_t>(offset_index(dx, dy, dz))] *
                 x[static_cast<std::size_t>(aggregate_at(c, ii, jj, kk))];
        }
      }
    }
    y[static_cast<std::size_t>(a)] = sum;
  }
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// A_c x = b by conjugate gradients with A_c's diagonal, to a relative
// residual of 1e-10. Aggregates with no particle have a zero row and are
// left at 0.
void coarse_solve(CoarseScratch& c) {
  const std::size_t n = c.b.size();
  c.x.assign(n, 0.0);
  c.r = c.b;
  c.z.resize(n);
  c.q.resize(n);
  auto precondition = [&] {
    for (std::size_t a = 0; a < n; ++a) {
      const double d = c.a[a * 27 + static_cast<std::size_t>(offset_index(0, 0, 0))];
      c.z[a] = d > 0 ? c.r[a] / d : 0.0;
    }
  };
  precondition();
  c.p = c.z;
  double rz = dot(c.r, c.z);
  const double stop = 1e-20 * dot(c.r, c.r);
  for (std::size_t it = 0; it < 4 * n + 50 && rz > 0 && dot(c.r, c.r) > stop; ++it) {
    coarse_multiply(c, c.p, c.q);
    const double pq = dot(c.p, c.q);
    if (!(pq > 0)) break;
    const double alpha = rz / pq;
    for (std::size_t a = 0; a < n; ++a) {
      c.x[a] += alpha * c.p[a];
      c.r[a] -= alpha * c.q[a];
    }
    precondition();
    const double rz_next = dot(c.r, c.z);
    const double beta = rz_next / rz;
    rz = rz_next;
    for (std::size_t a = 0; a < n; ++a) c.p[a] = c.z[a] + beta * c.p[a];
  }
}

}  // namespace

void start_coarse_level(WorldState& w) {
  CoarseScratch& c = w.scratch.dfsph.coarse;
  assign_aggregates(w);
  const std::size_t n = w.particles.size();
  c.slot_of.resize(n * kSlots);
  c.slot_c.resize(n * kSlots * 3);
}

void build_coarse_level(WorldState& w, float dt) {
  CoarseScratch& c = w.scratch.dfsph.coarse;
  const std::size_t aggregates = static_cast<std::size_t>(c.dims[0]) * c.dims[1] * c.dims[2];
  ParticleView P(w);
  const double dt2 = static_cast<double>(dt) * dt;
  // Owned particle j's terms, twice: for their largest, then to add them.
  auto each_term = [&](std::size_t j, auto&& take) {
    const int32_t* slot = &c.slot_of[j * kSlots];
    const float* coef = &c.slot_c[j * kSlots * 3];
    const double weight = dt2 / P.m[j];
    int at[kSlots][3];
    int used = 0;
    for (; used < kSlots && slot[used] >= 0; ++used) aggregate_coords(c, slot[used], at[used][0], at[used][1], at[used][2]);
    for (int s = 0; s < used; ++s) {
      for (int t = 0; t < used; ++t) {
        const int dx = at[t][0] - at[s][0], dy = at[t][1] - at[s][1], dz = at[t][2] - at[s][2];
        if (std::abs(dx) > 1 || std::abs(dy) > 1 || std::abs(dz) > 1) continue;
        const double cc = double{coef[3 * s]} * coef[3 * t] + double{coef[3 * s + 1]} * coef[3 * t + 1] +
                          double{coef[3 * s + 2]} * coef[3 * t + 2];
        take(static_cast<std::size_t>(slot[s]) * 27 + static_cast<std::size_t>(offset_index(dx, dy, dz)),
             weight * cc);
      }
    }
  };
  const auto lo = static_cast<int64_t>(w.own_begin), hi = static_cast<int64_t>(w.own_end);
  double most = 0;
#pragma omp parallel for schedule(static) reduction(max : most)
  for (int64_t j = lo; j < hi; ++j) {
    each_term(static_cast<std::size_t>(j), [&most](std::size_t, double v) { most = std::max(most, std::fabs(v)); });
  }
  most = largest(w, most);
  // Each thread sums its particles' terms; integer sums add alike in any grouping.
  c.thread_sums.resize(static_cast<std::size_t>(omp_get_max_threads()));
  for (FixedSums& part : c.thread_sums) part.reset(aggregates * 27, most);
#pragma omp parallel
  {
    FixedSums& mine = c.thread_sums[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
    for (int64_t j = lo; j < hi; ++j) {
      each_term(static_cast<std::size_t>(j), [&mine](std::size_t k, double v) { mine.add(k, v); });
    }
  }
  FixedSums& sums = c.sums;
  sums.reset(aggregates * 27, most);
  for (const FixedSums& part : c.thread_sums) sums.add(part);
  sums.join(w.part.get());
  c.a.resize(aggregates * 27);
  for (std::size_t k = 0; k < c.a.size(); ++k) c.a[k] = sums.value(k);
  c.b.assign(aggregates, 0.0);
}

void add_coarse_correction(WorldState& w, const std::vector<float>& r, std::vector<float>& z) {
  CoarseScratch& c = w.scratch.dfsph.coarse;
  double most = 0;
  for (std::size_t i = w.own_begin; i < w.own_end; ++i) {
    if (c.of[i] >= 0) most = std::max(most, std::fabs(double{r[i]}));
  }
  FixedSums& sums = c.sums;
  sums.reset(c.b.size(), largest(w, most));
  for (std::size_t i = w.own_begin; i < w.own_end; ++i) {
    if (c.of[i] >= 0) sums.add(static_cast<std::size_t>(c.of[i]), r[i]);
  }
  sums.join(w.part.get());
  for (std::size_t k = 0; k < c.b.size(); ++k) c.b[k] = sums.value(k);
  coarse_solve(c);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (c.of[i] >= 0) z[i] += static_cast<float>(c.x[static_cast<std::size_t>(c.of[i])]);
  }
}

}  // namespace wisp
