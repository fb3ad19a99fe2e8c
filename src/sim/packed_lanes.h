#pragma once
// Four floats of each particle side by side, (x, y, z, w), so that a pass
// loads a neighbour's four with one load and transposes a lane's worth into
// one vector per component. Gathered one float at a time (the compiler
// builds each vector from scalar loads and inserts: the targets' gathers are
// no faster), a lane of the solves' apply pass took 32 loads and 28 inserts
// for its positions and stiffness, most of the pass's instructions. The
// values are the same floats, so every sum is the same bit for bit.

#include <cstdint>
#include <cstring>
#include <vector>

#include "sim/pair_terms.h"
#include "sim/view.h"
#include "sim/world_state.h"

namespace wisp {

static_assert(kLanes == 8, "the transpose below is written for eight lanes");

// x[l], y[l], z[l], w[l] = packed[4 j[l] + 0..3] for the kLanes lanes.
[[gnu::always_inline]] inline void load_lanes(const float* packed, const uint32_t* j, float (&x)[kLanes],
                                              float (&y)[kLanes], float (&z)[kLanes], float (&w)[kLanes]) {
  using V4 = float __attribute__((vector_size(16)));
  using V8 = float __attribute__((vector_size(32)));
  V4 q[kLanes];
  for (uint32_t l = 0; l < kLanes; ++l) std::memcpy(&q[l], packed + 4 * std::size_t{j[l]}, sizeof(V4));
  // Lanes l and l + 4 in the two halves of one vector, then a 4 x 4
  // transpose within each half.
  const V8 a04 = __builtin_shufflevector(q[0], q[4], 0, 1, 2, 3, 4, 5, 6, 7);
  const V8 a15 = __builtin_shufflevector(q[1], q[5], 0, 1, 2, 3, 4, 5, 6, 7);
  const V8 a26 = __builtin_shufflevector(q[2], q[6], 0, 1, 2, 3, 4, 5, 6, 7);
  const V8 a37 = __builtin_shufflevector(q[3], q[7], 0, 1, 2, 3, 4, 5, 6, 7);
  const V8 t0 = __builtin_shufflevector(a04, a15, 0, 8, 1, 9, 4, 12, 5, 13);   // x0 x1 y0 y1 | x4 x5 y4 y5
  const V8 t1 = __builtin_shufflevector(a04, a15, 2, 10, 3, 11, 6, 14, 7, 15);  // z0 z1 w0 w1 | z4 z5 w4 w5
  const V8 t2 = __builtin_shufflevector(a26, a37, 0, 8, 1, 9, 4, 12, 5, 13);
  const V8 t3 = __builtin_shufflevector(a26, a37, 2, 10, 3, 11, 6, 14, 7, 15);
  const V8 vx = __builtin_shufflevector(t0, t2, 0, 1, 8, 9, 4, 5, 12, 13);
  const V8 vy = __builtin_shufflevector(t0, t2, 2, 3, 10, 11, 6, 7, 14, 15);
  const V8 vz = __builtin_shufflevector(t1, t3, 0, 1, 8, 9, 4, 5, 12, 13);
  const V8 vw = __builtin_shufflevector(t1, t3, 2, 3, 10, 11, 6, 7, 14, 15);
  std::memcpy(x, &vx, sizeof(V8));
  std::memcpy(y, &vy, sizeof(V8));
  std::memcpy(z, &vz, sizeof(V8));
  std::memcpy(w, &vw, sizeof(V8));
}

// What the dfsph passes load of each neighbour, ghosts included
// (DfsphScratch::pos4, vel4): the positions with beta as the fourth, which the
// apply pass reads, and the velocities, which the density and source passes
// read. Each pass packs what the passes before it changed (the positions:
// the density pass, and each solve, before its first).
inline void pack_positions(WorldState& w) {
  ParticleView P(w);
  std::vector<float>& pos4 = w.scratch.dfsph.pos4;
  pos4.resize(4 * std::size_t{P.n});
#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < P.n; ++i) {
    pos4[4 * std::size_t{i}] = P.x[i];
    pos4[4 * std::size_t{i} + 1] = P.y[i];
    pos4[4 * std::size_t{i} + 2] = P.z[i];
  }
}

inline void pack_beta(WorldState& w) {
  DfsphScratch& d = w.scratch.dfsph;
  const auto n = static_cast<uint32_t>(w.particles.size());
#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < n; ++i) d.pos4[4 * std::size_t{i} + 3] = d.beta[i];
}

inline void pack_velocities(WorldState& w) {
  ParticleView P(w);
  std::vector<float>& vel4 = w.scratch.dfsph.vel4;
  vel4.resize(4 * std::size_t{P.n});
#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < P.n; ++i) {
    vel4[4 * std::size_t{i}] = P.vx[i];
    vel4[4 * std::size_t{i} + 1] = P.vy[i];
    vel4[4 * std::size_t{i} + 2] = P.vz[i];
    vel4[4 * std::size_t{i} + 3] = 0.0f;
  }
}

}  // namespace wisp
