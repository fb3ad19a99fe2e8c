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

// The hashed gradients at the 8 corners of the last lattice cell asked for.
// Particles come in sorted order, so long runs of them share a noise cell
// (it is `scale` wide, many particle spacings), and hashing the corners was
// most of the noise's cost.
struct NoiseCorners {
  int32_t i = 0, j = 0, k = 0;
  uint32_t seed = 0;
  bool valid = false;
  Vec3 g[8];
};

NoiseSample gradient_noise(Vec3 p, uint32_t seed, NoiseCorners& cache);
NoiseSample gradient_noise(Vec3 p, uint32_t seed);

// curl psi at the dimensionless point u = x / scale, for one time slice.
// `cache` holds one NoiseCorners per potential.
Vec3 curl_noise(Vec3 u, uint32_t seed, NoiseCorners (&cache)[3]);
Vec3 curl_noise(Vec3 u, uint32_t seed);

// One per thread: the corners of both time slices' three potentials. The
// results are those without a cache, bit for bit.
struct TurbulenceCache {
  NoiseCorners slice[2][3];
};

// The turbulence acceleration at position x and time t (m/s^2).
Vec3 turbulence_acceleration(const TurbulenceDef& def, Vec3 x, double t, TurbulenceCache& cache);
Vec3 turbulence_acceleration(const TurbulenceDef& def, Vec3 x, double t);

}  // namespace wisp
