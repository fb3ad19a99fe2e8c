// Walls in the SPH sums (physics/boundary_density.h): before the density
// pass, each particle near a collider or a closed domain wall gets the number
// density the walls stand in for and its gradient; after the pair forces, the
// walls' pressure push, -(p_i / delta_i^2) grad(wall density) (Akinci et al.
// 2012, with the walls' density from the map instead of sampled particles).
#include <algorithm>

#include "sim/collider_cells.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {

namespace {

// The walls near one particle, combined: their share of its kernel, and the
// push, -grad of that share (physics/boundary_density.h: the fluid's share is
// the product of each wall's).
struct WallShare {
  float fluid = 1;           // prod (1 - phi_c)
  Vec3 push{0, 0, 0};        // grad of the product, pointing into the fluid
  void add(float phi, float slope, Vec3 n) {
    // d(P f) = dP f + P df, with f = 1 - phi and grad f = slope n.
    push = push * (1.0f - phi) + n * (fluid * slope);
    fluid *= 1.0f - phi;
  }
};

}  // namespace

void boundary_density(WorldState& w) {
  StepScratch& s = w.scratch;
  const std::size_t n = w.particles.size();
  std::fill_n(s.bdelta.begin(), n, 0.0f);
  std::fill_n(s.bgx.begin(), n, 0.0f);
  std::fill_n(s.bgy.begin(), n, 0.0f);
  std::fill_n(s.bgz.begin(), n, 0.0f);
  if (w.collider_cells.marked.empty()) return;
  ParticleView P(w);
  const BoundaryKernel& bk = w.boundary;
  const float reach = bk.reach();
  const float n0 = w.rest_number_density;
  const float eps = 1e-3f * w.scene.solver.particle_spacing;
  const DomainDef& dom = w.scene.domain;
  for_marked_particles(w, [&](uint32_t i, uint64_t mask) {
    const Vec3 x{P.x[i], P.y[i], P.z[i]};
    WallShare share;
    for (std::size_t c = 0; c < w.colliders.size(); ++c) {
      if (!collider_marked(mask, c)) continue;
      const Collider& col = w.colliders[c];
      const float d = col.distance(x);
      if (d >= reach) continue;
      // A porous wall is part solid: it stands in for that part of the fluid.
      const float solid = 1.0f - col.material.porosity;
      share.add(solid * bk.phi(d), solid * bk.slope(d), col.normal(x, eps));
    }
    if ((mask >> kWallBit) & 1u) {
      for (int a = 0; a < 3; ++a) {
        const Vec3 e{a == 0 ? 1.0f : 0.0f, a == 1 ? 1.0f : 0.0f, a == 2 ? 1.0f : 0.0f};
        const float lo = x[a] - dom.min[a], hi = dom.max[a] - x[a];
        if (lo < reach) share.add(bk.phi(lo), bk.slope(lo), e);
        if (hi < reach) share.add(bk.phi(hi), bk.slope(hi), -e);
      }
    }
    s.bdelta[i] = n0 * (1.0f - share.fluid);
    s.bgx[i] = n0 * share.push.x;
    s.bgy[i] = n0 * share.push.y;
    s.bgz[i] = n0 * share.push.z;
  });
}

void boundary_forces(WorldState& w) {
  if (w.collider_cells.marked.empty()) return;
  if (w.scene.solver.pressure_solver == PressureSolver::dfsph) return;  // its solves hold the density
  ParticleView P(w);
  const StepScratch& s = w.scratch;
  for_marked_particles(w, [&](uint32_t i, uint64_t) {
    // The wall's pressure is the particle's own (mirrored), one term of the
    // symmetric pair sum.
    const float f = P.p_d2[i] / P.m[i];
    P.ax[i] += f * s.bgx[i];
    P.ay[i] += f * s.bgy[i];
    P.az[i] += f * s.bgz[i];
  });
}

}  // namespace wisp
