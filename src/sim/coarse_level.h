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

#include <cstdint>
#include <vector>

#include "sim/world_state.h"

namespace wisp {

// Assembles A_c for this step's positions and time step into
// w.scratch.dfsph.coarse. Needs the solve's wall terms (bgx..) and, for the
// buffers, w.scratch.buffer_face.
void build_coarse_level(WorldState& w, float dt);

// z += P A_c^-1 P^T r: the beta that takes away the aggregates' summed error
// r. Only with an open face, whose buffers fix the pressure: in a domain of
// walls A_c is singular along a uniform beta (sim/world.cpp).
void add_coarse_correction(WorldState& w, const std::vector<float>& r, std::vector<float>& z);

}  // namespace wisp
