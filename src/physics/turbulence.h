#pragma once
// Turbulence as curl noise (Bridson, Hourihan & Nordenstam 2007):
//   a = amplitude * curl(psi)(x / scale, t),
// with psi a vector of three smooth gradient-noise fields. A curl has no
// divergence, so the noise stirs the smoke without compressing it. The field
// evolves by blending independent noise fields at integer multiples of
// 1/frequency; a blend of curls is still a curl.
//
// The noise is written branch-free and inline so that add_turbulence() runs
// it as vectors across particles; the one-point functions below compute the
// same values bit for bit.

#include <cmath>
#include <cstdint>

#include "wisp/scene.h"
#include "wisp/vec3.h"

namespace wisp {

namespace noise {

// A 32-bit hash of a lattice point (lowbias32 finaliser): 32-bit arithmetic
// only, so that it vectorises on any x86-64.
[[gnu::always_inline]] inline uint32_t hash(int32_t i, int32_t j, int32_t k, uint32_t seed) {
  uint32_t h = seed ^ (static_cast<uint32_t>(i) * 0x8da6b343u) ^ (static_cast<uint32_t>(j) * 0xd8163841u) ^
               (static_cast<uint32_t>(k) * 0xcb1ab31fu);
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

// One of the 12 cube-edge directions (4 of them twice), picked by the hash's
// low 4 bits as in Perlin 2002: the first axis is x for b < 8, else y; the
// second is y for b < 4, x for b = 12 or 14, else z; bits 0 and 1 are their
// signs. Selects, not a table, so that it vectorises without gathers.
[[gnu::always_inline]] inline void corner(uint32_t h, float& x, float& y, float& z) {
  const uint32_t b = h & 15u;
  const float su = (b & 1u) ? -1.0f : 1.0f, sv = (b & 2u) ? -1.0f : 1.0f;
  const bool u_is_x = b < 8u, v_is_y = b < 4u, v_is_x = b == 12u || b == 14u;
  x = (u_is_x ? su : 0.0f) + (v_is_x ? sv : 0.0f);
  y = (u_is_x ? 0.0f : su) + (v_is_y ? sv : 0.0f);
  z = (!v_is_y && !v_is_x) ? sv : 0.0f;
}

// The gradient of gradient noise (quintic fade) at p, analytically. Plain
// floats throughout: the compiler vectorises this across particles only
// without aggregate temporaries.
[[gnu::always_inline]] inline void noise_gradient(float px, float py, float pz, uint32_t seed, float& ox, float& oy, float& oz) {
  const float fx0 = std::floor(px), fy0 = std::floor(py), fz0 = std::floor(pz);
  const auto i = static_cast<int32_t>(fx0), j = static_cast<int32_t>(fy0), k = static_cast<int32_t>(fz0);
  const float fx = px - fx0, fy = py - fy0, fz = pz - fz0;
  // Quintic fade u(f) = 6f^5 - 15f^4 + 10f^3 and its derivative.
  const float ux = fx * fx * fx * (fx * (fx * 6.0f - 15.0f) + 10.0f);
  const float uy = fy * fy * fy * (fy * (fy * 6.0f - 15.0f) + 10.0f);
  const float uz = fz * fz * fz * (fz * (fz * 6.0f - 15.0f) + 10.0f);
  const float dux = 30.0f * fx * fx * (fx * (fx - 2.0f) + 1.0f);
  const float duy = 30.0f * fy * fy * (fy * (fy - 2.0f) + 1.0f);
  const float duz = 30.0f * fz * fz * (fz * (fz - 2.0f) + 1.0f);

  // Corner gradients g and ramps v = g . (f - corner), corners a..h at
  // (0,0,0) (1,0,0) (0,1,0) (1,1,0) (0,0,1) (1,0,1) (0,1,1) (1,1,1).
  float gax, gay, gaz, gbx, gby, gbz, gcx, gcy, gcz, gdx, gdy, gdz;
  float gex, gey, gez, gfx, gfy, gfz, ggx, ggy, ggz, ghx, ghy, ghz;
  corner(hash(i, j, k, seed), gax, gay, gaz);
  corner(hash(i + 1, j, k, seed), gbx, gby, gbz);
  corner(hash(i, j + 1, k, seed), gcx, gcy, gcz);
  corner(hash(i + 1, j + 1, k, seed), gdx, gdy, gdz);
  corner(hash(i, j, k + 1, seed), gex, gey, gez);
  corner(hash(i + 1, j, k + 1, seed), gfx, gfy, gfz);
  corner(hash(i, j + 1, k + 1, seed), ggx, ggy, ggz);
  corner(hash(i + 1, j + 1, k + 1, seed), ghx, ghy, ghz);
  const float fx1 = fx - 1.0f, fy1 = fy - 1.0f, fz1 = fz - 1.0f;
  const float va = gax * fx + gay * fy + gaz * fz, vb = gbx * fx1 + gby * fy + gbz * fz;
  const float vc = gcx * fx + gcy * fy1 + gcz * fz, vd = gdx * fx1 + gdy * fy1 + gdz * fz;
  const float ve = gex * fx + gey * fy + gez * fz1, vf = gfx * fx1 + gfy * fy + gfz * fz1;
  const float vg = ggx * fx + ggy * fy1 + ggz * fz1, vh = ghx * fx1 + ghy * fy1 + ghz * fz1;

  // Trilinear blend written as a polynomial in u, differentiated term by term.
  const float k1 = vb - va, k2 = vc - va, k3 = ve - va;
  const float k4 = va - vb - vc + vd, k5 = va - vc - ve + vg, k6 = va - vb - ve + vf;
  const float k7 = -va + vb + vc - vd + ve - vf - vg + vh;
  const float uxy = ux * uy, uyz = uy * uz, uzx = uz * ux, uxyz = ux * uy * uz;
  auto blend = [&](float a, float b, float c, float d, float e, float f, float g, float h) {
    return a + (b - a) * ux + (c - a) * uy + (e - a) * uz + (a - b - c + d) * uxy + (a - c - e + g) * uyz +
           (a - b - e + f) * uzx + (-a + b + c - d + e - f - g + h) * uxyz;
  };
  ox = blend(gax, gbx, gcx, gdx, gex, gfx, ggx, ghx) + dux * (k1 + k4 * uy + k6 * uz + k7 * uyz);
  oy = blend(gay, gby, gcy, gdy, gey, gfy, ggy, ghy) + duy * (k2 + k4 * ux + k5 * uz + k7 * uzx);
  oz = blend(gaz, gbz, gcz, gdz, gez, gfz, ggz, ghz) + duz * (k3 + k5 * uy + k6 * ux + k7 * uxy);
}

// The seeds of one time slice's three potentials.
struct Slice {
  uint32_t seed[3];
};
Slice slice(uint32_t seed);

// curl psi at the dimensionless point u for one time slice: three
// decorrelated potentials, by seed and by offset.
[[gnu::always_inline]] inline void curl(float ux, float uy, float uz, uint32_t s0, uint32_t s1, uint32_t s2, float& cx, float& cy,
                 float& cz) {
  float d1x, d1y, d1z, d2x, d2y, d2z, d3x, d3y, d3z;
  noise_gradient(ux, uy, uz, s0, d1x, d1y, d1z);
  noise_gradient(ux + 31.416f, uy + 47.853f, uz + 12.679f, s1, d2x, d2y, d2z);
  noise_gradient(ux - 19.1f, uy + 33.4f, uz + 27.7f, s2, d3x, d3y, d3z);
  cx = d3y - d2z;
  cy = d1z - d3x;
  cz = d2x - d1y;
}

// What the field is at time t: the two slices around it and the blend.
struct Field {
  Slice a, b;
  float blend;      // 0 at slice a, 1 at slice b
  float inv_scale;  // 1 / scale
  float amplitude;
};
Field field_at(const TurbulenceDef& def, double t);

// The acceleration at (x, y, z), with the field's parts passed as scalars.
[[gnu::always_inline]] inline void acceleration(float x, float y, float z, float inv_scale, float blend, float amplitude, uint32_t a0,
                         uint32_t a1, uint32_t a2, uint32_t b0, uint32_t b1, uint32_t b2, float& ax, float& ay,
                         float& az) {
  const float ux = x * inv_scale, uy = y * inv_scale, uz = z * inv_scale;
  float cax, cay, caz, cbx, cby, cbz;
  curl(ux, uy, uz, a0, a1, a2, cax, cay, caz);
  curl(ux, uy, uz, b0, b1, b2, cbx, cby, cbz);
  const float wa = 1.0f - blend;
  ax = (cax * wa + cbx * blend) * amplitude;
  ay = (cay * wa + cby * blend) * amplitude;
  az = (caz * wa + cbz * blend) * amplitude;
}

}  // namespace noise

// The turbulence acceleration at position x and time t (m/s^2).
Vec3 turbulence_acceleration(const TurbulenceDef& def, Vec3 x, double t);

// Adds the turbulence acceleration to (ax, ay, az) for n particles: the
// values of turbulence_acceleration(), computed as vectors across particles.
void add_turbulence(const TurbulenceDef& def, double t, uint32_t n, const float* x, const float* y, const float* z,
                    float* ax, float* ay, float* az);

}  // namespace wisp
