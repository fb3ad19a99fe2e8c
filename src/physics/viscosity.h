#pragma once
// Laminar viscosity of Morris, Fox & Zhu (1997), eq. 8, with the dynamic
// viscosities mu = rho nu of both particles:
//   a_i = sum_j m_j (mu_i + mu_j) / (rho_i rho_j) * F_ij * (v_i - v_j),
//   F_ij = (x_ij . grad W_ij) / (|x_ij|^2 + 0.01 h^2)
// For one kinematic viscosity nu, (mu_i + mu_j)/(rho_i rho_j) = nu (1/rho_i + 1/rho_j):
// symmetric in i and j, so the pair exchanges momentum and creates none.
// It uses the kernel gradient, not its second derivative, which is noisy and
// changes sign inside the support.

namespace wisp {

// F_ij from r^2 and grad_factor (dW/dr / r): x_ij . grad W_ij = r^2 * grad_factor.
inline float morris_f(float r2, float grad_factor, float eps_h2) {
  return r2 * grad_factor / (r2 + eps_h2);
}

inline float viscosity_coefficient(float mass, float nu, float inv_rho_i, float inv_rho_j) {
  return mass * nu * (inv_rho_i + inv_rho_j);
}

}  // namespace wisp
