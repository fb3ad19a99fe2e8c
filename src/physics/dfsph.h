#pragma once
// The divergence-free SPH solver of Bender & Koschier (2015), per particle,
// in number-density form (physics/pressure.h) so that particles of
// different masses share one solve. With delta_i = sum_j W_ij and the
// symmetric pressure update
//   v_i -= (dt / m_i) sum_j (beta_i + beta_j) grad W_ij     (beta = p / delta^2),
// one particle's beta changes its own number density by
//   -dt^2 beta_i D_i,   D_i = |sum_j grad W_ij|^2 / m_i + sum_j |grad W_ij|^2 / m_j,
// so the solves set beta_i = (the change wanted) / (dt^2 D_i):
//   divergence: D delta_i/Dt = sum_j (v_i - v_j) . grad W_ij, beta_i = (D delta/Dt) dt / (dt^2 D_i);
//   density: delta*_i = delta_i + dt D delta_i/Dt, beta_i = (delta*_i - delta_0) / (dt^2 D_i).
// With equal masses this is the paper's alpha_i = rho_i / (|sum_j m grad W|^2 + sum_j |m grad W|^2).
// Only compression is corrected (beta >= 0), as with clamp_pressure: smoke
// is not pulled together where it is sparse.

#include <algorithm>

namespace wisp {

// 1 / D_i; 0 for an isolated particle, which has no neighbours to push against.
inline float dfsph_inverse_diagonal(float delta, float m, float gx, float gy, float gz, float g2_over_m) {
  const float d = (gx * gx + gy * gy + gz * gz) / m + g2_over_m;
  return d * m > 1e-12f * delta * delta ? 1.0f / d : 0.0f;
}

// beta of the divergence solve, from D delta / Dt.
inline float divergence_beta(float ddelta_dt, float inv_d, float dt) {
  return std::max(ddelta_dt, 0.0f) * inv_d / dt;
}

// beta of the density solve, from the predicted number density.
inline float density_beta(float delta_star, float delta0, float inv_d, float dt) {
  return std::max(delta_star - delta0, 0.0f) * inv_d / (dt * dt);
}

}  // namespace wisp
