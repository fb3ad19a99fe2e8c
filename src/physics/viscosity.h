#pragma once
// Laminar viscosity of Morris, Fox & Zhu (1997), eq. 8, in the number-density
// form of Solenthaler & Pajarola (2008), where a particle's volume is
// 1/delta (delta = sum_j W_ij) instead of m/rho, so that particles of
// different masses (heavy fog beside light smoke) see no false density at
// their interface:
//   a_i = (1/m_i) sum_j (mu_i + mu_j) V_i V_j F_ij (v_i - v_j),  V = 1/delta,
//   F_ij = (x_ij . grad W_ij) / (|x_ij|^2 + 0.01 h^2)
// With mu = rho nu and rho = m delta, (mu_i + mu_j) V_i V_j = nu (m_i V_j + m_j V_i):
// symmetric in i and j, so the pair exchanges momentum and creates none. With
// equal masses it is the familiar m nu (1/rho_i + 1/rho_j). It uses the
// kernel gradient, not its second derivative, which is noisy and changes
// sign inside the support.

namespace wisp {

// F_ij from r^2 and grad_factor (dW/dr / r): x_ij . grad W_ij = r^2 * grad_factor.
inline float morris_f(float r2, float grad_factor, float eps_h2) {
  return r2 * grad_factor / (r2 + eps_h2);
}

// m_i a_i per unit F_ij (v_i - v_j): nu (m_i V_j + m_j V_i).
inline float viscosity_coefficient(float nu, float m_i, float volume_i, float m_j, float volume_j) {
  return nu * (m_i * volume_j + m_j * volume_i);
}

}  // namespace wisp
