#pragma once
// The coarse level of air mode's pressure solves (sim/pressure_solve.cpp).
// The solves' Jacobi iteration only pushes: it takes compression away where
// it is, particle by particle, but cannot pull air together where it has
// spread apart, and air that fills the domain must be both pushed and pulled
// (blown round an obstacle, it opens a void in the wake; in a box open at the
// top, it drifts out). Here the particles are grouped into aggregates, the
// cells of a grid two kernel supports wide, and after each push-only solve
// the error summed over each aggregate is taken away (half of it:
// sim/pressure_solve.cpp) by one beta per aggregate, of either sign: the
// Galerkin operator A_c = P^T A P (P: an aggregate's beta to each of its
// particles; A = dt^2 D M^-1 G, the solves' operator) is assembled once per
// step and solved to round-off.
//
// A_c follows from the pair sums (derivation in sim/coarse_level.cpp): with
// c_{j,a} the coefficient of aggregate a's beta in particle j's pressure
// force sum, A_c(I, J) = dt^2 sum_j c_{j,I} . c_{j,J} / m_j. Particles in an
// open face's buffer hold beta at 0 and belong to no aggregate.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/world_state.h"

namespace wisp {

// Each particle's aggregate for this step's positions, and room for its
// c_{j,a}. Before the step's first solve pass, which sums c_{j,a} as it finds
// the gradients (CoarseTerms below). Needs, for the buffers,
// w.scratch.buffer_face.
void start_coarse_level(WorldState& w);

// Particle i's c_{j,a}, summed by the pass that walks its neighbours: take()
// each lane's worth of gradients grad W_ij in the list's order, then finish()
// with the walls' term. Inline, so that it runs inside the pass's vector clone.
class CoarseTerms {
 public:
  static constexpr int kSlots = CoarseScratch::kSlots;
  [[gnu::always_inline]] CoarseTerms(CoarseScratch& c, uint32_t i)
      : c_(c), i_(i), slot_(&c.slot_of[std::size_t{i} * kSlots]), coef_(&c.slot_c[std::size_t{i} * kSlots * 3]) {
    std::fill(slot_, slot_ + kSlots, -1);
    std::fill(coef_, coef_ + 3 * kSlots, 0.0f);
    if (c.of[i] >= 0) slot_[0] = c.of[i];
  }
  // Particles in a buffer belong to no aggregate and have no terms.
  [[gnu::always_inline]] bool wanted() const { return slot_[0] >= 0; }
  [[gnu::always_inline]] void take(const uint32_t* list, uint32_t lanes, const float* gx, const float* gy,
                                   const float* gz) {
    for (uint32_t l = 0; l < lanes; ++l) {
      const uint32_t j = list[l];
      if (j == i_) continue;
      sx_ += gx[l]; sy_ += gy[l]; sz_ += gz[l];
      const int32_t a = c_.of[j];
      if (a < 0) continue;
      int s = 0;
      while (s < kSlots && slot_[s] != a && slot_[s] >= 0) ++s;
      if (s == kSlots) continue;  // cannot happen with aggregates two supports wide
      slot_[s] = a;
      coef_[3 * s] += gx[l]; coef_[3 * s + 1] += gy[l]; coef_[3 * s + 2] += gz[l];
    }
  }
  // b: the walls' density gradient at i (0 without wall terms).
  [[gnu::always_inline]] void finish(float bx, float by, float bz) {
    coef_[0] += sx_ - bx; coef_[1] += sy_ - by; coef_[2] += sz_ - bz;
  }

 private:
  CoarseScratch& c_;
  uint32_t i_;
  int32_t* slot_;
  float* coef_;
  float sx_ = 0, sy_ = 0, sz_ = 0;
};

// Assembles A_c for this step's time step into w.scratch.dfsph.coarse, from
// the c_{j,a} the step's first solve pass summed.
void build_coarse_level(WorldState& w, float dt);

// z += P A_c^-1 P^T r: the beta that takes away the aggregates' summed error
// r. Only with an open face, whose buffers fix the pressure: in a domain of
// walls A_c is singular along a uniform beta (sim/world.cpp).
void add_coarse_correction(WorldState& w, const std::vector<float>& r, std::vector<float>& z);

}  // namespace wisp
