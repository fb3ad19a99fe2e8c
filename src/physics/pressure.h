#pragma once
// Weakly compressible equation of state and the symmetric pressure term, in
// the number-density form of Solenthaler & Pajarola (2008): delta_i =
// sum_j W_ij, rho_i = m_i delta_i, rest density rho0_i = m_i delta_0, and
//   p_i = k (rho_i - rho0_i), optionally clamped at 0 (sparse smoke is not pulled together)
//   a_i = - (1/m_i) sum_j (p_i / delta_i^2 + p_j / delta_j^2) grad W_ij
// A light particle beside heavy ones counts their number, not their mass,
// so a density contrast makes no false pressure at an interface. The pair
// forces are equal and opposite (linear momentum is conserved); with equal
// masses this is the familiar -sum_j m (p_i/rho_i^2 + p_j/rho_j^2) grad W_ij.
// (The original's -M sum (p_i + p_j) / (2 rho_j) grad W is Mueller et al.
// 2003's force density; it is neither symmetric nor divided by rho_i.)

namespace wisp {

inline float equation_of_state(float rho, float rho0, float stiffness, bool clamp) {
  const float p = stiffness * (rho - rho0);
  return clamp && p < 0.0f ? 0.0f : p;
}

// p / delta^2, the per-particle factor of the symmetric pressure term.
inline float pressure_factor(float p, float delta) { return p / (delta * delta); }

}  // namespace wisp
