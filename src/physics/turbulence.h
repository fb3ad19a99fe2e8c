#pragma once
// Turbulence as curl noise (Bridson, Hourihan & Nordenstam 2007):
//   a = amplitude * curl(psi)(x / scale, t),
// with psi a vector of three smooth gradient-noise fields. A curl has no
// divergence, so the noise stirs the smoke without compressing it. The field
// evolves by blending independent noise fields at integer multiples of
// 1/frequency; a blend of curls is still a curl.

#include <cstdint>

#include "wisp/scene.h"
#include "wisp/vec3.h"

namespace wisp {

// Gradient noise (Perlin 2002 with quintic fade) and its analytic gradient.
struct NoiseSample {
  float value;
  Vec3 gradient;
};
NoiseSample gradient_noise(Vec3 p, uint32_t seed);

// curl psi at the dimensionless point u = x / scale, for one time slice.
Vec3 curl_noise(Vec3 u, uint32_t seed);

// The turbulence acceleration at position x and time t (m/s^2).
Vec3 turbulence_acceleration(const TurbulenceDef& def, Vec3 x, double t);

}  // namespace wisp
