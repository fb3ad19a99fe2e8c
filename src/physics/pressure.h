#pragma once
// Weakly compressible equation of state and the symmetric pressure term.
//   p = k (rho - rho0), optionally clamped at 0 (sparse smoke is not pulled together)
//   a_i = - sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad W_ij
// The symmetric form makes the pair forces equal and opposite, so it conserves
// linear momentum. (The original's -M sum (p_i + p_j) / (2 rho_j) grad W is
// Mueller et al. 2003's force density; it is neither symmetric nor divided by rho_i.)

namespace wisp {

inline float equation_of_state(float rho, float rho0, float stiffness, bool clamp) {
  const float p = stiffness * (rho - rho0);
  return clamp && p < 0.0f ? 0.0f : p;
}

// p / rho^2, the per-particle factor of the symmetric pressure term.
inline float pressure_factor(float p, float rho) { return p / (rho * rho); }

}  // namespace wisp
