#pragma once
// Heat conduction in the form of Cleary & Monaghan (1999) with the volumes
// of viscosity.h (number density, V = 1/delta):
//   m_i dT_i/dt = sum_j alpha_ij (m_i V_j + m_j V_i) F_ij (T_i - T_j)
// Antisymmetric in i and j at any masses and densities, so sum m T (the
// heat, at one heat capacity) is conserved by the exchange. With equal masses
// it is m alpha (1/rho_i + 1/rho_j), which agrees with Cleary & Monaghan's
// 4 / (rho_i + rho_j) and the physics notes' 2 / rho_j at equal densities.
// The same exchange moves species and aerosol mass fractions (mixing).

namespace wisp {

// m_i dT_i/dt per unit F_ij (T_i - T_j).
inline float conduction_coefficient(float alpha, float m_i, float volume_i, float m_j, float volume_j) {
  return alpha * (m_i * volume_j + m_j * volume_i);
}

}  // namespace wisp
