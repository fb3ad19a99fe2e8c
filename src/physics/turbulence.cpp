#include "physics/turbulence.h"

#include <cmath>

#include "core/rng.h"

namespace wisp {
namespace {

// One of the 12 cube-edge directions, picked by a hash of the lattice point.
Vec3 lattice_gradient(int32_t i, int32_t j, int32_t k, uint32_t seed) {
  static constexpr Vec3 dirs[12] = {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0},
                                    {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
                                    {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}};
  const uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(i)) * 73856093ULL) ^
                       (static_cast<uint64_t>(static_cast<uint32_t>(j)) * 19349663ULL << 20) ^
                       (static_cast<uint64_t>(static_cast<uint32_t>(k)) * 83492791ULL << 40) ^
                       (static_cast<uint64_t>(seed) << 32);
  return dirs[mix64(key) % 12];
}

}  // namespace

NoiseSample gradient_noise(Vec3 p, uint32_t seed, NoiseCorners& c) {
  const float fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
  const auto i = static_cast<int32_t>(fx), j = static_cast<int32_t>(fy), k = static_cast<int32_t>(fz);
  const Vec3 f{p.x - fx, p.y - fy, p.z - fz};
  if (!c.valid || c.i != i || c.j != j || c.k != k || c.seed != seed) {
    c.g[0] = lattice_gradient(i, j, k, seed);
    c.g[1] = lattice_gradient(i + 1, j, k, seed);
    c.g[2] = lattice_gradient(i, j + 1, k, seed);
    c.g[3] = lattice_gradient(i + 1, j + 1, k, seed);
    c.g[4] = lattice_gradient(i, j, k + 1, seed);
    c.g[5] = lattice_gradient(i + 1, j, k + 1, seed);
    c.g[6] = lattice_gradient(i, j + 1, k + 1, seed);
    c.g[7] = lattice_gradient(i + 1, j + 1, k + 1, seed);
    c.i = i; c.j = j; c.k = k; c.seed = seed; c.valid = true;
  }

  // Quintic fade u(f) = 6f^5 - 15f^4 + 10f^3 and its derivative.
  auto fade = [](float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); };
  auto dfade = [](float t) { return 30.0f * t * t * (t * (t - 2.0f) + 1.0f); };
  const Vec3 u{fade(f.x), fade(f.y), fade(f.z)};
  const Vec3 du{dfade(f.x), dfade(f.y), dfade(f.z)};

  // Corner gradients and their ramps dot(g, f - corner).
  const Vec3 ga = c.g[0], gb = c.g[1], gc = c.g[2], gd = c.g[3];
  const Vec3 ge = c.g[4], gf = c.g[5], gg = c.g[6], gh = c.g[7];
  const float va = dot(ga, f), vb = dot(gb, f - Vec3{1, 0, 0});
  const float vc = dot(gc, f - Vec3{0, 1, 0}), vd = dot(gd, f - Vec3{1, 1, 0});
  const float ve = dot(ge, f - Vec3{0, 0, 1}), vf = dot(gf, f - Vec3{1, 0, 1});
  const float vg = dot(gg, f - Vec3{0, 1, 1}), vh = dot(gh, f - Vec3{1, 1, 1});

  // Trilinear blend written as a polynomial in u, so that it differentiates term by term.
  const float k0 = va, k1 = vb - va, k2 = vc - va, k3 = ve - va;
  const float k4 = va - vb - vc + vd, k5 = va - vc - ve + vg, k6 = va - vb - ve + vf;
  const float k7 = -va + vb + vc - vd + ve - vf - vg + vh;
  const Vec3 g0 = ga, g1 = gb - ga, g2 = gc - ga, g3 = ge - ga;
  const Vec3 g4 = ga - gb - gc + gd, g5 = ga - gc - ge + gg, g6 = ga - gb - ge + gf;
  const Vec3 g7 = -ga + gb + gc - gd + ge - gf - gg + gh;

  NoiseSample s;
  s.value = k0 + k1 * u.x + k2 * u.y + k3 * u.z + k4 * u.x * u.y + k5 * u.y * u.z +
            k6 * u.z * u.x + k7 * u.x * u.y * u.z;
  s.gradient = g0 + g1 * u.x + g2 * u.y + g3 * u.z + g4 * (u.x * u.y) + g5 * (u.y * u.z) +
               g6 * (u.z * u.x) + g7 * (u.x * u.y * u.z);
  s.gradient.x += du.x * (k1 + k4 * u.y + k6 * u.z + k7 * u.y * u.z);
  s.gradient.y += du.y * (k2 + k4 * u.x + k5 * u.z + k7 * u.x * u.z);
  s.gradient.z += du.z * (k3 + k5 * u.y + k6 * u.x + k7 * u.x * u.y);
  return s;
}

NoiseSample gradient_noise(Vec3 p, uint32_t seed) {
  NoiseCorners c;
  return gradient_noise(p, seed, c);
}

Vec3 curl_noise(Vec3 u, uint32_t seed, NoiseCorners (&cache)[3]) {
  // Three decorrelated potentials: different seeds and offsets.
  auto component_seed = [seed](uint32_t c) {
    return static_cast<uint32_t>(mix64((static_cast<uint64_t>(seed) << 2) | c));
  };
  const Vec3 d1 = gradient_noise(u, component_seed(0), cache[0]).gradient;
  const Vec3 d2 = gradient_noise(u + Vec3{31.416f, 47.853f, 12.679f}, component_seed(1), cache[1]).gradient;
  const Vec3 d3 = gradient_noise(u + Vec3{-19.1f, 33.4f, 27.7f}, component_seed(2), cache[2]).gradient;
  return {d3.y - d2.z, d1.z - d3.x, d2.x - d1.y};
}

Vec3 curl_noise(Vec3 u, uint32_t seed) {
  NoiseCorners cache[3];
  return curl_noise(u, seed, cache);
}

Vec3 turbulence_acceleration(const TurbulenceDef& def, Vec3 x, double t, TurbulenceCache& cache) {
  if (def.amplitude == 0.0f) return {};
  const Vec3 u = x / def.scale;
  const double phase = t * def.frequency;
  const double slice = std::floor(phase);
  const auto s = static_cast<float>(phase - slice);
  const float blend = s * s * (3.0f - 2.0f * s);  // smooth in time
  const uint32_t base = def.seed * 7919u + static_cast<uint32_t>(static_cast<int64_t>(slice));
  const Vec3 c0 = curl_noise(u, base, cache.slice[0]);
  const Vec3 c1 = curl_noise(u, base + 1u, cache.slice[1]);
  return (c0 * (1.0f - blend) + c1 * blend) * def.amplitude;
}

Vec3 turbulence_acceleration(const TurbulenceDef& def, Vec3 x, double t) {
  TurbulenceCache cache;
  return turbulence_acceleration(def, x, t, cache);
}

}  // namespace wisp
