#pragma once
// The coarse level of air mode's two-signed pressure solves
// (sim/pressure_solve.cpp). Their operator A = dt^2 D M^-1 G is a pressure
// Poisson operator over the whole domain; a diagonal preconditioner removes
// only the error that varies from particle to particle, so conjugate
// gradients took 20 to 60 iterations a solve, about the domain's width in
// kernel supports, to carry a correction across it. Here the particles are
// grouped into aggregates, the cells of a grid two supports wide, and the
// solve's correction is also sought as one beta per aggregate: the Galerkin
// operator A_c = P^T A P (P: an aggregate's beta to each of its particles) is
// assembled once per step and solved exactly enough to be linear, so that
// the preconditioner
//     z = D^-1 r + P A_c^-1 P^T r
// (two-level additive Schwarz with a Jacobi smoother) removes the smooth,
// domain-wide error that the diagonal cannot.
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

// z += P A_c^-1 P^T r. In a domain with no open face A_c is singular along a
// uniform beta (it cannot change the mean density of air that fills a closed
// box): the coarse right-hand side's mean is taken out and the coarse
// solution found with zero mean.
void add_coarse_correction(WorldState& w, const std::vector<float>& r, std::vector<float>& z);

}  // namespace wisp
