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

// c_{j,a} of particles lo..hi-1 into their slots. The gradients are found a
// lane's worth at once, so that they run as vectors (one neighbour at a time,
// this was an eighth of an air-mode step), and summed into the slots in the
// lists' order.
WISP_VECTOR_CLONES void coefficients_range(WorldState& w, uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
  ParticleView P(w);
  CoarseScratch& c = w.scratch.dfsph.coarse;
  const CubicSpline K = w.kernel;
  const bool walls = w.scratch.dfsph.wall_terms;
  SolveLists& kept = thread_lists(w);
  for_solve_neighbours(w, kept, lo, hi, nbr, [&](uint32_t i, const uint32_t* list, uint32_t padded)
                                                 __attribute__((always_inline)) {
    int32_t* slot = &c.slot_of[static_cast<std::size_t>(i) * kSlots];
    float* coef = &c.slot_c[static_cast<std::size_t>(i) * kSlots * 3];
    std::fill(slot, slot + kSlots, -1);
    std::fill(coef, coef + 3 * kSlots, 0.0f);
    if (c.of[i] < 0) return;
    slot[0] = c.of[i];
    float sx = 0, sy = 0, sz = 0;
    const float xi = P.x[i], yi = P.y[i], zi = P.z[i];
    for (uint32_t b = 0; b < padded; b += kLanes) {
      // grad W_ij; zero for i itself and the padding.
      float gx[kLanes], gy[kLanes], gz[kLanes];
#pragma omp simd
      for (uint32_t l = 0; l < kLanes; ++l) {
        const uint32_t j = list[b + l];
        const float dx = xi - P.x[j], dy = yi - P.y[j], dz = zi - P.z[j];
        const float g = K.grad_factor(std::sqrt(dx * dx + dy * dy + dz * dz));
        gx[l] = g * dx; gy[l] = g * dy; gz[l] = g * dz;
      }
      for (uint32_t l = 0; l < kLanes; ++l) {
        const uint32_t j = list[b + l];
        if (j == i) continue;
        sx += gx[l]; sy += gy[l]; sz += gz[l];
        const int32_t a = c.of[j];
        if (a < 0) continue;
        int s = 0;
        while (s < kSlots && slot[s] != a && slot[s] >= 0) ++s;
        if (s == kSlots) continue;  // cannot happen with aggregates two supports wide
        slot[s] = a;
        coef[3 * s] += gx[l]; coef[3 * s + 1] += gy[l]; coef[3 * s + 2] += gz[l];
      }
    }
    const float bx = walls ? w.scratch.bgx[i] : 0.0f, by = walls ? w.scratch.bgy[i] : 0.0f,
                bz = walls ? w.scratch.bgz[i] : 0.0f;
    coef[0] += sx - bx; coef[1] += sy - by; coef[2] += sz - bz;
  });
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

void build_coarse_level(WorldState& w, float dt) {
  CoarseScratch& c = w.scratch.dfsph.coarse;
  assign_aggregates(w);
  const std::size_t n = w.particles.size();
  c.slot_of.resize(n * kSlots);
  c.slot_c.resize(n * kSlots * 3);
  on_owned(w, [&w](uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
    coefficients_range(w, lo, hi, nbr);
    return NeighbourCount{};
  });
  const std::size_t aggregates = static_cast<std::size_t>(c.dims[0]) * c.dims[1] * c.dims[2];
  ParticleView P(w);
  const double dt2 = static_cast<double>(dt) * dt;
  // Each owned particle's terms, twice: for their largest, then to add them.
  auto each_term = [&](auto&& take) {
    for (std::size_t j = w.own_begin; j < w.own_end; ++j) {
      const int32_t* slot = &c.slot_of[j * kSlots];
      const float* coef = &c.slot_c[j * kSlots * 3];
      const double weight = dt2 / P.m[j];
      for (int s = 0; s < kSlots && slot[s] >= 0; ++s) {
        int si, sj, sk;
        aggregate_coords(c, slot[s], si, sj, sk);
        for (int t = 0; t < kSlots && slot[t] >= 0; ++t) {
          int ti, tj, tk;
          aggregate_coords(c, slot[t], ti, tj, tk);
          const int dx = ti - si, dy = tj - sj, dz = tk - sk;
          if (std::abs(dx) > 1 || std::abs(dy) > 1 || std::abs(dz) > 1) continue;
          const double cc = double{coef[3 * s]} * coef[3 * t] + double{coef[3 * s + 1]} * coef[3 * t + 1] +
                            double{coef[3 * s + 2]} * coef[3 * t + 2];
          take(static_cast<std::size_t>(slot[s]) * 27 + static_cast<std::size_t>(offset_index(dx, dy, dz)),
               weight * cc);
        }
      }
    }
  };
  double most = 0;
  each_term([&most](std::size_t, double v) { most = std::max(most, std::fabs(v)); });
  FixedSums& sums = c.sums;
  sums.reset(aggregates * 27, largest(w, most));
  each_term([&sums](std::size_t k, double v) { sums.add(k, v); });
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
