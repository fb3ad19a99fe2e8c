// Walls in the SPH sums (physics/boundary_density.h): before the density
// pass, each particle near a collider or a wall face of the domain gets the number
// density the walls stand in for and its gradient; after the pair forces, the
// walls' pressure push, -(p_i / delta_i^2) grad(wall density) (Akinci et al.
// 2012, with the walls' density from the map instead of sampled particles).
// With a moving collider the pressure solves also need the rate at which its
// motion raises each particle's wall density (bgv), as the wall's sampled
// particles would carry its velocity into the sums.
// In air mode the domain's walls are the air lattice's continuation instead
// (physics/lattice_walls.h).
#include <algorithm>

#include "sim/air.h"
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
  float coming = 0;          // each wall's part of push, dotted with its velocity
  // A wall of share phi whose -grad phi is `away`, moving at v.
  void add(float phi, Vec3 away, Vec3 v = {0, 0, 0}) {
    // grad(P f) = grad P f + P grad f, with f = 1 - phi.
    push = push * (1.0f - phi) + away * fluid;
    coming = coming * (1.0f - phi) + dot(away, v) * fluid;
    fluid *= 1.0f - phi;
  }
};

// One collider's share. A solid that is an intersection of faces (a box, a
// capped cylinder) is combined face by face: an obstacle's share is the
// product of its faces' (the solid is beyond every face), a container's
// faces are each a wall. Other solids are one wall at their distance.
void add_collider(const Collider& col, const BoundaryKernel& bk, Vec3 x, float eps, WallShare& share) {
  Solid::Face faces[Solid::kMaxFaces];
  const int count = col.solid.faces(col.to_rest(x), eps, faces);
  const float solid_part = 1.0f - col.material.porosity;  // a porous wall stands in for that part of the fluid
  const auto to_world = [&](Vec3 n) { return col.moves ? rotate(col.now.rotation, n) : n; };
  // The body's rigid velocity at x rather than at the nearest point of its
  // surface: the same for a translation, and for a turn within a kernel
  // support's lever arm of it.
  const Vec3 v = col.moves ? col.surface_velocity(x) : Vec3{0, 0, 0};
  if (col.sign < 0 || count == 1) {
    for (int f = 0; f < count; ++f) {
      const float d = col.sign * faces[f].distance;
      if (d >= bk.reach()) continue;
      share.add(solid_part * bk.phi(d), to_world(faces[f].normal) * (col.sign * solid_part * bk.slope(d)), v);
    }
    return;
  }
  float phi = 1;
  Vec3 away{0, 0, 0};
  for (int f = 0; f < count; ++f) {
    const float d = faces[f].distance;
    if (d >= bk.reach()) return;  // beyond one face's reach: the solid is out of it
    // -grad(prod phi_g) = sum_f slope_f n_f prod_{g != f} phi_g
    const float pf = bk.phi(d);
    away = away * pf + to_world(faces[f].normal) * (bk.slope(d) * phi);
    phi *= pf;
  }
  share.add(solid_part * phi, away * solid_part, v);
}

// The domain's walls in air mode: the air lattice continued behind them
// (physics/lattice_walls.h), with the max walls at wall_hi.
void add_lattice_walls(const LatticeWalls& lattice, const DomainDef& dom, const float wall_hi[3], Vec3 x, float n0,
                       WallShare& share) {
  const float lo[3] = {dom.wall_lo(0), dom.wall_lo(1), dom.wall_lo(2)}, at[3] = {x.x, x.y, x.z};
  const LatticeWalls::Share walls = lattice.share_at(lo, wall_hi, at);
  if (walls.density == 0) return;
  const float to_share = 1.0f / n0;
  share.add(walls.density * to_share, Vec3{walls.gradient[0], walls.gradient[1], walls.gradient[2]} * -to_share);
}

// The domain's walls otherwise: each a flat wall of the density map.
void add_plane_walls(const BoundaryKernel& bk, const DomainDef& dom, Vec3 x, WallShare& share) {
  const float reach = bk.reach();
  for (int a = 0; a < 3; ++a) {
    const Vec3 e{a == 0 ? 1.0f : 0.0f, a == 1 ? 1.0f : 0.0f, a == 2 ? 1.0f : 0.0f};
    const float lo = x[a] - dom.wall_lo(a), hi = dom.wall_hi(a) - x[a];
    if (lo < reach) share.add(bk.phi(lo), e * bk.slope(lo));
    if (hi < reach) share.add(bk.phi(hi), e * -bk.slope(hi));
  }
}

}  // namespace

void boundary_density(WorldState& w) {
  // Without walls nothing ever writes the arrays, and they stay the zeros
  // they were sized with: no need to clear them every step.
  if (w.colliders.empty() && !w.scene.domain.any_wall()) return;
  StepScratch& s = w.scratch;
  const std::size_t n = w.particles.size();
  std::fill_n(s.bdelta.begin(), n, 0.0f);
  std::fill_n(s.bgx.begin(), n, 0.0f);
  std::fill_n(s.bgy.begin(), n, 0.0f);
  std::fill_n(s.bgz.begin(), n, 0.0f);
  // Only the solves read it, and only a moving wall makes it other than 0.
  const bool moving = w.scratch.dfsph.wall_terms &&
                      std::any_of(w.colliders.begin(), w.colliders.end(), [](const Collider& c) { return c.moves; });
  if (moving) {
    s.bgv.assign(n, 0.0f);
  } else {
    s.bgv.clear();
  }
  if (w.collider_cells.marked.empty()) return;
  ParticleView P(w);
  const BoundaryKernel& bk = w.boundary;
  const LatticeWalls& lattice = w.lattice_walls;
  const float reach = bk.reach();
  const float n0 = w.rest_number_density;
  const float eps = 1e-3f * w.scene.solver.particle_spacing;
  const DomainDef& dom = w.scene.domain;
  // In air mode a max wall stands where the air lattice stops (sim/air.h).
  float wall_hi[3];
  for (int a = 0; a < 3; ++a) {
    wall_hi[a] = lattice.built() && dom.is_wall(2 * a + 1) ? air_lattice_end(dom, w.scene.solver.particle_spacing, a)
                                                           : dom.wall_hi(a);
  }
  for_marked_particles(w, [&](uint32_t i, uint64_t mask) {
    const Vec3 x{P.x[i], P.y[i], P.z[i]};
    WallShare share;
    for (std::size_t c = 0; c < w.colliders.size(); ++c) {
      if (collider_marked(mask, c) && w.colliders[c].distance(x) < reach) add_collider(w.colliders[c], bk, x, eps, share);
    }
    if ((mask >> kWallBit) & 1u) {
      if (lattice.built()) {
        add_lattice_walls(lattice, dom, wall_hi, x, n0, share);
      } else {
        add_plane_walls(bk, dom, x, share);
      }
    }
    s.bdelta[i] = n0 * (1.0f - share.fluid);
    s.bgx[i] = n0 * share.push.x;
    s.bgy[i] = n0 * share.push.y;
    s.bgz[i] = n0 * share.push.z;
    if (moving) s.bgv[i] = n0 * share.coming;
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
