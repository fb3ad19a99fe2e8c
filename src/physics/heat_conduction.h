#pragma once
// Heat conduction in the form of Cleary & Monaghan (1999), with one thermal
// diffusivity alpha and a symmetric density factor:
//   dT_i/dt = sum_j m_j alpha (1/rho_i + 1/rho_j) * F_ij * (T_i - T_j)
// with F_ij as in viscosity.h. Their 4 / (rho_i + rho_j) and the physics notes'
// 2 / rho_j agree with (1/rho_i + 1/rho_j) at equal densities; this one is
// antisymmetric in i and j at any densities, so sum m T is conserved by the
// exchange.

namespace wisp {

inline float conduction_coefficient(float mass, float alpha, float inv_rho_i, float inv_rho_j) {
  return mass * alpha * (inv_rho_i + inv_rho_j);
}

}  // namespace wisp
