// Building the bricked medium, and the two queries every ray makes of it.
#include "render/medium.h"

#include <omp.h>

#include <limits>

namespace wisp::render {
namespace {

// The grid's extinction at padded voxel (i, j, k): zero on the border and past it.
float padded_sigma(const VolumeGrid& g, int i, int j, int k) {
  if (i < 1 || j < 1 || k < 1 || i > g.nx || j > g.ny || k > g.nz) return 0;
  return g.extinction[g.index(i - 1, j - 1, k - 1)];
}

}  // namespace

Medium make_medium(const VolumeGrid& g) {
  Medium m;
  if (g.nx <= 0 || g.ny <= 0 || g.nz <= 0 || g.voxel <= 0 || g.extinction.size() != g.size()) return m;
  m.voxel = g.voxel;
  m.inv_voxel = 1.0f / g.voxel;
  m.nx = g.nx + 2;
  m.ny = g.ny + 2;
  m.nz = g.nz + 2;
  m.origin = g.origin - Vec3{g.voxel, g.voxel, g.voxel};
  m.lo = m.origin;
  m.hi = m.origin + Vec3{static_cast<float>(m.nx - 1), static_cast<float>(m.ny - 1), static_cast<float>(m.nz - 1)} * g.voxel;
  // Cells have lowest corners 0 .. n-2.
  m.bx = (m.nx - 2) / kBrick + 1;
  m.by = (m.ny - 2) / kBrick + 1;
  m.bz = (m.nz - 2) / kBrick + 1;
  const int bricks = m.bx * m.by * m.bz;
  std::vector<uint8_t> occupied(static_cast<std::size_t>(bricks), 0);
#pragma omp parallel for schedule(dynamic, 16)
  for (int b = 0; b < bricks; ++b) {
    const int bi = b % m.bx, bj = (b / m.bx) % m.by, bk = b / (m.bx * m.by);
    bool any = false;
    for (int lk = 0; lk < kCorners && !any; ++lk) {
      for (int lj = 0; lj < kCorners && !any; ++lj) {
        for (int li = 0; li < kCorners && !any; ++li) {
          any = padded_sigma(g, bi * kBrick + li, bj * kBrick + lj, bk * kBrick + lk) > 0;
        }
      }
    }
    occupied[static_cast<std::size_t>(b)] = any ? 1 : 0;
  }
  // Slots in brick order: the same layout for every thread count.
  m.slot.assign(static_cast<std::size_t>(bricks), -1);
  int32_t slots = 0;
  for (std::size_t b = 0; b < occupied.size(); ++b) {
    if (occupied[b] != 0) m.slot[b] = slots++;
  }
  m.sigma_t.assign(static_cast<std::size_t>(slots) * kBrickCorners, 0.0f);
  m.source.assign(static_cast<std::size_t>(slots) * kBrickCorners, InScatter{});
#pragma omp parallel for schedule(dynamic, 16)
  for (int b = 0; b < bricks; ++b) {
    const int32_t s = m.slot[static_cast<std::size_t>(b)];
    if (s < 0) continue;
    const int bi = b % m.bx, bj = (b / m.bx) % m.by, bk = b / (m.bx * m.by);
    float* out = &m.sigma_t[static_cast<std::size_t>(s) * kBrickCorners];
    for (int lk = 0; lk < kCorners; ++lk) {
      for (int lj = 0; lj < kCorners; ++lj) {
        for (int li = 0; li < kCorners; ++li) {
          out[Medium::corner_index(li, lj, lk)] = padded_sigma(g, bi * kBrick + li, bj * kBrick + lj, bk * kBrick + lk);
        }
      }
    }
  }
  return m;
}

float brick_exit(const Medium& m, const Cell& c, Vec3 o, Vec3 d) {
  const int cell[3] = {c.i, c.j, c.k};
  float t = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) continue;
    const int b = cell[a] / kBrick;
    const int face = d[a] > 0 ? (b + 1) * kBrick : b * kBrick;
    const float x = m.origin[a] + static_cast<float>(face) * m.voxel;
    t = std::min(t, (x - o[a]) / d[a]);
  }
  return t;
}

bool clip_ray(Vec3 lo, Vec3 hi, Vec3 o, Vec3 d, float& t0, float& t1) {
  t0 = 0;
  t1 = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    const float inv = 1.0f / d[a];
    float ta = (lo[a] - o[a]) * inv, tb = (hi[a] - o[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    // NaN (a zero component with o on the slab's face) leaves the bounds as they are.
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
    if (t0 > t1) return false;
  }
  return true;
}

float optical_depth(const Medium& m, Vec3 o, Vec3 d, float t_max, float step, float tau_stop) {
  if (m.empty()) return 0;
  float t0, t1;
  if (!clip_ray(m.lo, m.hi, o, d, t0, t1)) return 0;
  t1 = std::min(t1, t_max);
  float tau = 0;
  for (int k = 0;; ++k) {
    const float a = t0 + static_cast<float>(k) * step;
    if (a >= t1) break;
    const float len = std::min(step, t1 - a);
    const Cell c = locate(m, o + d * (a + 0.5f * len));
    if (c.slot < 0) {
      k = skip_to(m, c, o, d, t0, step, k);
      continue;
    }
    tau += sample_sigma(m, c) * len;
    if (tau > tau_stop) break;
  }
  return tau;
}

}  // namespace wisp::render
