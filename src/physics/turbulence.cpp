#include "physics/turbulence.h"

#include <omp.h>

#include <cmath>

#include "core/rng.h"
#include "core/simd.h"

namespace wisp {
namespace noise {

Slice slice(uint32_t seed) {
  Slice s;
  for (uint32_t c = 0; c < 3; ++c) s.seed[c] = static_cast<uint32_t>(mix64((static_cast<uint64_t>(seed) << 2) | c));
  return s;
}

Field field_at(const TurbulenceDef& def, double t) {
  const double phase = t * def.frequency;
  const double whole = std::floor(phase);
  const auto s = static_cast<float>(phase - whole);
  // The slice number wraps at 2^32 (fmod is exact), so that any time maps to one.
  const double wrapped = std::fmod(whole, 4294967296.0);
  const uint32_t base = def.seed * 7919u + static_cast<uint32_t>(wrapped < 0 ? wrapped + 4294967296.0 : wrapped);
  Field f;
  f.a = slice(base);
  f.b = slice(base + 1u);
  f.blend = s * s * (3.0f - 2.0f * s);  // smooth in time
  f.inv_scale = 1.0f / def.scale;
  f.amplitude = def.amplitude;
  return f;
}

}  // namespace noise

Vec3 turbulence_acceleration(const TurbulenceDef& def, Vec3 x, double t) {
  if (def.amplitude == 0.0f) return {};
  const noise::Field f = noise::field_at(def, t);
  Vec3 a;
  noise::acceleration(x.x, x.y, x.z, f.inv_scale, f.blend, f.amplitude, f.a.seed[0], f.a.seed[1], f.a.seed[2],
                      f.b.seed[0], f.b.seed[1], f.b.seed[2], a.x, a.y, a.z);
  return a;
}

namespace {

// One thread's particles [lo, hi), in vector clones (core/simd.h): baseline
// SSE2 has no vector floor, so there the loop would run scalar.
WISP_VECTOR_CLONES void turbulence_run(
    const noise::Field& f, uint32_t lo, uint32_t hi, const float* x, const float* y, const float* z, float* ax,
    float* ay, float* az) {
  const float inv_scale = f.inv_scale, blend = f.blend, amplitude = f.amplitude;
  const uint32_t a0 = f.a.seed[0], a1 = f.a.seed[1], a2 = f.a.seed[2];
  const uint32_t b0 = f.b.seed[0], b1 = f.b.seed[1], b2 = f.b.seed[2];
#pragma omp simd
  for (uint32_t i = lo; i < hi; ++i) {
    float tx, ty, tz;
    noise::acceleration(x[i], y[i], z[i], inv_scale, blend, amplitude, a0, a1, a2, b0, b1, b2, tx, ty, tz);
    ax[i] += tx;
    ay[i] += ty;
    az[i] += tz;
  }
}

}  // namespace

void add_turbulence(const TurbulenceDef& def, double t, uint32_t n, const float* x, const float* y, const float* z,
                    float* ax, float* ay, float* az) {
  if (def.amplitude == 0.0f) return;
  const noise::Field f = noise::field_at(def, t);
#pragma omp parallel
  {
    const auto th = static_cast<uint64_t>(omp_get_thread_num()), nt = static_cast<uint64_t>(omp_get_num_threads());
    turbulence_run(f, static_cast<uint32_t>(n * th / nt), static_cast<uint32_t>(n * (th + 1) / nt), x, y, z, ax, ay,
                   az);
  }
}

}  // namespace wisp
