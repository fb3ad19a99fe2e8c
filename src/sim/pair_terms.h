#pragma once
// What one neighbour does to a particle, written once for both neighbour
// modes: in "exact" the neighbour is another particle, in "cell_average" the
// averaged particle of a cell. The physics of each term is in src/physics/.

#include <algorithm>
#include <cmath>

#include "core/kernel.h"
#include "physics/heat_conduction.h"
#include "physics/pressure.h"
#include "physics/viscosity.h"
#include "physics/vorticity.h"
#include "sim/view.h"

namespace wisp {

// What one neighbour standing for n particles (1 for a particle, the count
// for a cell) at x_i - x_j = (dx, dy, dz), |x_ij| = r, moving at dv = v_j -
// v_i, adds to the number density sum delta = sum_j W_ij and the vorticity
// sum sum_j (v_i - v_j) x grad_i W_ij (physics/vorticity.h).
inline void add_density_pair(const CubicSpline& k, float n, float r, float dx, float dy, float dz, float dvx,
                             float dvy, float dvz, float& rho, float& ox, float& oy, float& oz) {
  rho += n * k.w(r);
  // The SPH curl: n (v_i - v_j) x grad_i W_ij with grad_i W_ij = (x_i - x_j)
  // * grad_factor. With dv = v_j - v_i that is -dv x grad_i W_ij; the other
  // sign is minus the curl, and confinement would then damp rotation.
  const float gf = n * k.grad_factor(r);
  ox += gf * (dvz * dy - dvy * dz);
  oy += gf * (dvx * dz - dvz * dx);
  oz += gf * (dvy * dx - dvx * dy);
}

struct DensitySums {
  float rho = 0, ox = 0, oy = 0, oz = 0;

  void add(const CubicSpline& k, float n, float r, float dx, float dy, float dz, float dvx, float dvy, float dvz) {
    add_density_pair(k, n, r, dx, dy, dz, dvx, dvy, dvz, rho, ox, oy, oz);
  }
};

// Sums over a neighbour list kLanes at a time: lane l takes neighbours l,
// l + kLanes, ... and the lanes are added in a fixed order at the end. The
// compiler runs the lanes as vectors of any width, and the rounding depends
// only on the list, not on the vector width or the thread count. A list is
// padded to whole lanes with the particle itself, whose terms are zero
// (density masks it out).
constexpr uint32_t kLanes = 8;

inline uint32_t pad_to_lanes(uint32_t* list, uint32_t count, uint32_t self) {
  const uint32_t padded = (count + kLanes - 1) / kLanes * kLanes;
  for (uint32_t k = count; k < padded; ++k) list[k] = self;
  return padded;
}

template <class T>
inline T sum_lanes(const T (&lane)[kLanes]) {
  T s = lane[0];
  for (uint32_t l = 1; l < kLanes; ++l) s += lane[l];
  return s;
}

// Density, pressure, vorticity and |vorticity| of particle i from its sums
// (number-density SPH, physics/pressure.h: delta_i = sum_j W_ij, rho_i =
// m_i delta_i), and the per-particle factors every pair reads: the volume
// 1/delta, p/delta^2 and the conduction diffusivity. A particle always counts
// at least itself (in cell_average mode the mean of its own cell can lie
// beyond the support).
struct DensityConstants {
  float rest_number_density;  // delta_0 (WorldState::rest_number_density)
  const float* diffusivity;   // per composition: the solver's effective value plus the composition's
};

inline DensityConstants density_constants(const WorldState& w) {
  return {w.rest_number_density, w.mixture.conduction.data()};
}

inline void finish_density(const ParticleView& P, uint32_t i, const DensitySums& sum, const CubicSpline& k,
                           const SolverDef& sv, const DensityConstants& dc) {
  // Walls stand in for the neighbours beyond them (physics/boundary_density.h).
  const float delta = std::max(sum.rho + P.bdelta[i], k.w(0.0f));
  const float m = P.m[i];
  const float rho = m * delta;
  P.rho[i] = rho;
  P.p[i] = equation_of_state(rho, m * dc.rest_number_density, sv.stiffness, sv.clamp_pressure);
  const float volume = 1.0f / delta;
  P.inv_delta[i] = volume;
  // With dfsph the pressure is not a force term: its solves move the velocities.
  P.p_d2[i] = sv.pressure_solver == PressureSolver::dfsph ? 0.0f : pressure_factor(P.p[i], delta);
  P.alpha[i] = dc.diffusivity[P.comp[i]];
  P.wx[i] = sum.ox * volume; P.wy[i] = sum.oy * volume; P.wz[i] = sum.oz * volume;
  P.wmag[i] = std::sqrt(P.wx[i] * P.wx[i] + P.wy[i] * P.wy[i] + P.wz[i] * P.wz[i]);
}

// One side of a pair as the force terms see it.
struct PairSide {
  float volume;       // 1 / delta
  float p_d2;         // p / delta^2
  float m;            // kg
  float vx, vy, vz;
  float T;            // K
  float omega_mag;    // |omega|
  float alpha;        // m^2/s, thermal diffusivity
};

struct PairConstants {
  float nu;      // kinematic viscosity
  float eps_h2;  // 0.01 h^2, keeps F_ij finite at r -> 0
};

// What a neighbour j standing for n particles (1, or a cell's count) at
// x_i - x_j = (dx, dy, dz), |x_ij|^2 = r2, with the kernel's grad_factor gf
// at that distance, adds to particle i's m_i a (ma), m_i dT/dt (mdT) and
// grad |omega| (e).
inline void add_force_pair(const PairConstants& c, const PairSide& i, const PairSide& j, float n, float dx,
                           float dy, float dz, float r2, float gf, float& max, float& may, float& maz, float& mdT,
                           float& ex, float& ey, float& ez) {
  // Pressure, symmetric form.
  const float sp = -n * (i.p_d2 + j.p_d2) * gf;
  max += sp * dx; may += sp * dy; maz += sp * dz;
  // Viscosity and heat conduction.
  const float F = n * morris_f(r2, gf, c.eps_h2);
  const float s_v = viscosity_coefficient(c.nu, i.m, i.volume, j.m, j.volume) * F;
  max += s_v * (i.vx - j.vx); may += s_v * (i.vy - j.vy); maz += s_v * (i.vz - j.vz);
  mdT += conduction_coefficient(pair_diffusivity(i.alpha, j.alpha), i.m, i.volume, j.m, j.volume) * F * (i.T - j.T);
  // grad |omega|, for vorticity confinement.
  const float se = n * j.volume * (j.omega_mag - i.omega_mag) * gf;
  ex += se * dx; ey += se * dy; ez += se * dz;
}

// m_i a, m_i dT/dt and grad |omega| of one particle.
struct ForceSums {
  float max = 0, may = 0, maz = 0, mdT = 0, ex = 0, ey = 0, ez = 0;

  void add(const PairConstants& c, const PairSide& i, const PairSide& j, float n, float dx, float dy, float dz,
           float r2, float gf) {
    add_force_pair(c, i, j, n, dx, dy, dz, r2, gf, max, may, maz, mdT, ex, ey, ez);
  }
};

// Stores particle i's pair accelerations and dT/dt, with vorticity
// confinement from its grad |omega| sum (physics/vorticity.h).
inline void finish_forces(const ParticleView& P, uint32_t i, const ForceSums& sum, float epsilon, float h) {
  const Vec3 a_vc = confinement_acceleration({sum.ex, sum.ey, sum.ez}, {P.wx[i], P.wy[i], P.wz[i]}, epsilon, h);
  const float inv_m = 1.0f / P.m[i];
  P.ax[i] = sum.max * inv_m + a_vc.x;
  P.ay[i] = sum.may * inv_m + a_vc.y;
  P.az[i] = sum.maz * inv_m + a_vc.z;
  P.dT[i] = sum.mdT * inv_m;
}

}  // namespace wisp
