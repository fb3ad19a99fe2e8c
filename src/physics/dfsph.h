#pragma once
// The divergence-free SPH solver of Bender & Koschier (2015), per particle.
// With grad_ij = m_j grad W_ij:
//   alpha_i = rho_i / (|sum_j grad_ij|^2 + sum_j |grad_ij|^2)
//   D rho_i / Dt = sum_j (v_i - v_j) . grad_ij
// The divergence solve sets kappa_i = (D rho_i/Dt) alpha_i / dt; the density
// solve predicts rho*_i = rho_i + dt D rho_i/Dt and sets
// kappa_i = (rho*_i - rho0) alpha_i / dt^2. Both then move every particle by
//   v_i -= dt sum_j (kappa_i / rho_i + kappa_j / rho_j) grad_ij,
// a symmetric (momentum-conserving) pressure with p_i / rho_i^2 = kappa_i / rho_i.
// Only compression is corrected (kappa >= 0), as with clamp_pressure: smoke
// is not pulled together where it is sparse.

#include <algorithm>

namespace wisp {

inline float dfsph_alpha(float rho, float gx, float gy, float gz, float g2) {
  const float denom = gx * gx + gy * gy + gz * gz + g2;
  // An isolated particle has no neighbours to push against.
  return denom > 1e-12f * rho * rho ? rho / denom : 0.0f;
}

// kappa / rho of the divergence solve, from D rho / Dt.
inline float divergence_kappa_over_rho(float drho_dt, float alpha, float rho, float dt) {
  return std::max(drho_dt, 0.0f) * alpha / (dt * rho);
}

// kappa / rho of the density solve, from the predicted density.
inline float density_kappa_over_rho(float rho_star, float rho0, float alpha, float rho, float dt) {
  return std::max(rho_star - rho0, 0.0f) * alpha / (dt * dt * rho);
}

}  // namespace wisp
