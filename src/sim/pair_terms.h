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

// What one neighbour of n particle masses (1 for a particle, the count for a
// cell) at x_i - x_j = (dx, dy, dz), |x_ij| = r, moving at dv = v_j - v_i,
// adds to the density sum and the vorticity sum (physics/vorticity.h), in
// units of the particle mass.
inline void add_density_pair(const CubicSpline& k, float n, float r, float dx, float dy, float dz, float dvx,
                             float dvy, float dvz, float& rho, float& ox, float& oy, float& oz) {
  rho += n * k.w(r);
  // n (v_j - v_i) x grad W_ij, grad W_ij = (x_i - x_j) * grad_factor
  const float gf = n * k.grad_factor(r);
  ox += gf * (dvy * dz - dvz * dy);
  oy += gf * (dvz * dx - dvx * dz);
  oz += gf * (dvx * dy - dvy * dx);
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

// Density, pressure, vorticity and |vorticity| of particle i from its sums,
// and the per-particle factors every pair reads (1/rho, p/rho^2). A
// particle always counts at least itself (in cell_average mode the mean of its
// own cell can lie beyond the support).
inline void finish_density(const ParticleView& P, uint32_t i, const DensitySums& sum, float m, const CubicSpline& k,
                           const SolverDef& sv) {
  const float rho = std::max(sum.rho * m, m * k.w(0.0f));
  P.rho[i] = rho;
  P.p[i] = equation_of_state(rho, sv.rest_density, sv.stiffness, sv.clamp_pressure);
  P.inv_rho[i] = 1.0f / rho;
  // With dfsph the pressure is not a force term: its solves move the velocities.
  P.p_rho2[i] = sv.pressure_solver == PressureSolver::dfsph ? 0.0f : pressure_factor(P.p[i], rho);
  const float s = m / rho;
  P.wx[i] = sum.ox * s; P.wy[i] = sum.oy * s; P.wz[i] = sum.oz * s;
  P.wmag[i] = std::sqrt(P.wx[i] * P.wx[i] + P.wy[i] * P.wy[i] + P.wz[i] * P.wz[i]);
}

// One side of a pair as the force terms see it.
struct PairSide {
  float inv_rho;      // 1 / rho
  float p_over_rho2;  // p / rho^2
  float vx, vy, vz;
  float T;            // K
  float omega_mag;    // |omega|
};

struct PairConstants {
  float nu;      // kinematic viscosity
  float alpha;   // thermal diffusivity
  float eps_h2;  // 0.01 h^2, keeps F_ij finite at r -> 0
};

// What neighbour j of mass m at x_i - x_j = (dx, dy, dz), |x_ij|^2 = r2, with
// the kernel's grad_factor gf at that distance, adds to particle i's
// acceleration a, dT/dt and grad |omega| (e).
inline void add_force_pair(const PairConstants& c, const PairSide& i, const PairSide& j, float m, float dx, float dy,
                           float dz, float r2, float gf, float& ax, float& ay, float& az, float& dT, float& ex,
                           float& ey, float& ez) {
  // Pressure, symmetric form.
  const float sp = -m * (i.p_over_rho2 + j.p_over_rho2) * gf;
  ax += sp * dx; ay += sp * dy; az += sp * dz;
  // Viscosity and heat conduction.
  const float F = morris_f(r2, gf, c.eps_h2);
  const float s_v = viscosity_coefficient(m, c.nu, i.inv_rho, j.inv_rho) * F;
  ax += s_v * (i.vx - j.vx); ay += s_v * (i.vy - j.vy); az += s_v * (i.vz - j.vz);
  dT += conduction_coefficient(m, c.alpha, i.inv_rho, j.inv_rho) * F * (i.T - j.T);
  // grad |omega|, for vorticity confinement.
  const float se = m * j.inv_rho * (j.omega_mag - i.omega_mag) * gf;
  ex += se * dx; ey += se * dy; ez += se * dz;
}

// Accelerations, dT/dt and grad |omega| of one particle.
struct ForceSums {
  float ax = 0, ay = 0, az = 0, dT = 0, ex = 0, ey = 0, ez = 0;

  void add(const PairConstants& c, const PairSide& i, const PairSide& j, float m, float dx, float dy, float dz,
           float r2, float gf) {
    add_force_pair(c, i, j, m, dx, dy, dz, r2, gf, ax, ay, az, dT, ex, ey, ez);
  }
};

// Stores particle i's pair accelerations and dT/dt, with vorticity
// confinement from its grad |omega| sum (physics/vorticity.h).
inline void finish_forces(const ParticleView& P, uint32_t i, const ForceSums& sum, float epsilon, float h) {
  const Vec3 a_vc = confinement_acceleration({sum.ex, sum.ey, sum.ez}, {P.wx[i], P.wy[i], P.wz[i]}, epsilon, h);
  P.ax[i] = sum.ax + a_vc.x;
  P.ay[i] = sum.ay + a_vc.y;
  P.az[i] = sum.az + a_vc.z;
  P.dT[i] = sum.dT;
}

}  // namespace wisp
