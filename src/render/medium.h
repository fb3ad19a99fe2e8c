#pragma once
// The smoke as the ray marcher sees it: the splatted grid's extinction and
// the light each voxel scatters, sampled trilinearly between voxel centres.
//
// The grid gets a border of empty voxels, so the field falls to zero one
// voxel outside it and a ray clipped to the padded box sees all of it. It is
// stored in bricks of kBrick^3 cells: a brick holds its cells' corners,
// (kBrick + 1)^3 with the layer it shares with each upper neighbour, so a
// sample reads one brick; a brick whose corners are all zero is not stored.
// A plume fills a few percent of its box, so the marches step over the empty
// bricks at once and the memory is a few percent of a dense grid's.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "wisp/vec3.h"
#include "wisp/volume.h"

namespace wisp::render {

constexpr int kBrick = 8;               // cells a brick side
constexpr int kCorners = kBrick + 1;    // corners a brick side
constexpr std::size_t kBrickCorners = static_cast<std::size_t>(kCorners) * kCorners * kCorners;

// What a voxel scatters toward any direction, per RGB channel (1/m times
// radiance): from the light before its phase function, and from the sky.
struct InScatter {
  float sun[3] = {0, 0, 0};
  float sky[3] = {0, 0, 0};
};

struct Medium {
  Vec3 origin{0, 0, 0};        // m, the centre of padded voxel (0, 0, 0)
  float voxel = 1, inv_voxel = 1;
  int nx = 0, ny = 0, nz = 0;  // padded voxels per axis: the grid's + 2
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};  // m, the padded voxel centres' box: the field is zero outside it
  int bx = 0, by = 0, bz = 0;     // bricks per axis
  std::vector<int32_t> slot;      // per brick: where its corners are in the pools, or -1 (all zero)
  std::vector<float> sigma_t;     // 1/m, kBrickCorners a slot
  std::vector<InScatter> source;  // kBrickCorners a slot, filled by light_medium() (lighting.h)

  bool empty() const { return sigma_t.empty(); }
  std::size_t brick_index(int bi, int bj, int bk) const {
    return (static_cast<std::size_t>(bk) * static_cast<std::size_t>(by) + static_cast<std::size_t>(bj)) *
               static_cast<std::size_t>(bx) + static_cast<std::size_t>(bi);
  }
  static std::size_t corner_index(int li, int lj, int lk) {
    return (static_cast<std::size_t>(lk) * kCorners + static_cast<std::size_t>(lj)) * kCorners +
           static_cast<std::size_t>(li);
  }
};

// The grid's extinction, padded and bricked; the sources start dark. A grid
// without voxels gives an empty medium.
Medium make_medium(const VolumeGrid& grid);

// The cell of a point: its lowest corner (padded indices), where that is in
// the pools, and the fractions across it. Points outside the box land on its
// zero border, so they sample zero.
struct Cell {
  int i = 0, j = 0, k = 0;
  int32_t slot = -1;        // -1: an empty brick, the field is zero here
  std::size_t base = 0;     // the lowest corner in the pools
  float fx = 0, fy = 0, fz = 0;
};

inline Cell locate(const Medium& m, Vec3 p) {
  auto axis = [](float u, int n, int& i, float& f) {
    const float fl = std::floor(u);
    i = static_cast<int>(fl);
    f = u - fl;
    if (i < 0) { i = 0; f = 0; }
    if (i > n - 2) { i = n - 2; f = 1; }
  };
  Cell c;
  axis((p.x - m.origin.x) * m.inv_voxel, m.nx, c.i, c.fx);
  axis((p.y - m.origin.y) * m.inv_voxel, m.ny, c.j, c.fy);
  axis((p.z - m.origin.z) * m.inv_voxel, m.nz, c.k, c.fz);
  c.slot = m.slot[m.brick_index(c.i / kBrick, c.j / kBrick, c.k / kBrick)];
  if (c.slot >= 0) {
    c.base = static_cast<std::size_t>(c.slot) * kBrickCorners +
             Medium::corner_index(c.i % kBrick, c.j % kBrick, c.k % kBrick);
  }
  return c;
}

// Trilinear interpolation of v at the cell's eight corners, in one fixed
// order (the same sum for every thread count). The cell must be in a stored brick.
template <class Get>
inline float trilinear(const Cell& c, Get v) {
  constexpr std::size_t sy = kCorners, sz = static_cast<std::size_t>(kCorners) * kCorners;
  const std::size_t b = c.base;
  const float x00 = v(b) + (v(b + 1) - v(b)) * c.fx;
  const float x10 = v(b + sy) + (v(b + sy + 1) - v(b + sy)) * c.fx;
  const float x01 = v(b + sz) + (v(b + sz + 1) - v(b + sz)) * c.fx;
  const float x11 = v(b + sz + sy) + (v(b + sz + sy + 1) - v(b + sz + sy)) * c.fx;
  const float y0 = x00 + (x10 - x00) * c.fy;
  const float y1 = x01 + (x11 - x01) * c.fy;
  return y0 + (y1 - y0) * c.fz;
}

inline float sample_sigma(const Medium& m, const Cell& c) {
  if (c.slot < 0) return 0;
  const float* s = m.sigma_t.data();
  return trilinear(c, [s](std::size_t i) { return s[i]; });
}

// The in-scattered light at a cell in a stored brick, both terms, per channel.
inline InScatter sample_source(const Medium& m, const Cell& c) {
  const InScatter* s = m.source.data();
  InScatter out;
  for (int ch = 0; ch < 3; ++ch) {
    out.sun[ch] = trilinear(c, [s, ch](std::size_t i) { return s[i].sun[ch]; });
    out.sky[ch] = trilinear(c, [s, ch](std::size_t i) { return s[i].sky[ch]; });
  }
  return out;
}

// Where the ray o + t d leaves the brick of cell c (a point is in the brick
// of the cell whose lowest corner it is past).
float brick_exit(const Medium& m, const Cell& c, Vec3 o, Vec3 d);

// The step index to go on from after finding step k's sample in an empty
// brick: the step holding the brick's exit is the next one sampled, and
// every step before it lies wholly in the brick (it contributes nothing), so
// skipping changes no sum.
inline int skip_to(const Medium& m, const Cell& c, Vec3 o, Vec3 d, float t0, float step, int k) {
  // A hair short of the exit, so that rounding never skips a step past it.
  const float te = brick_exit(m, c, o, d) - 1e-4f * m.voxel;
  const float steps = std::floor((te - t0) / step);
  if (!(steps < 2e9f)) return k;
  return std::max(k, static_cast<int>(steps) - 1);
}

// The part [t0, t1] of the ray o + t d (t >= 0) inside the box; false when it
// misses. Slab test; a zero direction component is handled by IEEE infinities.
bool clip_ray(Vec3 lo, Vec3 hi, Vec3 o, Vec3 d, float& t0, float& t1);

// Optical depth of the medium along o + t d for t in [0, t_max] (d unit),
// midpoint samples `step` m apart, stopping early once it exceeds tau_stop.
float optical_depth(const Medium& m, Vec3 o, Vec3 d, float t_max, float step, float tau_stop);

}  // namespace wisp::render
