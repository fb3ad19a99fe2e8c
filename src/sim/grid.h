#pragma once
// A compact uniform grid over the particles' bounding box, with cells at least
// the kernel support wide, so every neighbour of a particle lies in the 27
// cells around its own. build_grid() sorts the particles by cell: rows of
// cells along x in the Z-order of their (y, z), and along each row by x. Each
// cell's particles are then one contiguous index range, and so are the three
// cells of a row around a particle: a neighbour query walks 9 contiguous
// ranges instead of 27.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/morton.h"
#include "wisp/vec3.h"

namespace wisp {

class Particles;

// Where the cells lie: the same for every part of a simulation spread over
// processes (sim/partition.h), so that each part sorts its particles as one
// process would sort them all.
struct GridFrame {
  float cell = 1;  // m, edge length
  double origin[3] = {0, 0, 0};
  int32_t dims[3] = {1, 1, 1};
};

// The frame of a grid over particles in the box [lo, hi] (n of them) with
// cells at least `min_cell` wide.
GridFrame grid_frame(const float lo[3], const float hi[3], std::size_t n, float min_cell);

// The particles' bounding box (all zero when there are none); min and max
// are exact in any order, so threads do not change it.
void particle_bounds(const Particles& particles, float lo[3], float hi[3]);

struct Grid {
  float cell = 1;            // m, edge length
  double inv_cell = 1;       // 1 / cell
  double origin[3] = {0, 0, 0};
  // The cells this grid holds: dims of them along each axis from cell
  // `base` of its frame (all of the frame in a single process; a part
  // spread over processes holds the window round its own particles).
  int32_t dims[3] = {1, 1, 1};
  int32_t base[3] = {0, 0, 0};
  int32_t frame_dims[3] = {1, 1, 1};

  // The whole of frame f, its cell ranges left as they are.
  void set_frame(const GridFrame& f) {
    cell = f.cell;
    inv_cell = 1.0 / static_cast<double>(f.cell);
    for (int a = 0; a < 3; ++a) {
      origin[a] = f.origin[a];
      frame_dims[a] = dims[a] = f.dims[a];
      base[a] = 0;
    }
  }
  // Per cell (x fastest), the particle range [begin, end). An empty cell
  // holds an empty range at the place its particles would be, so cells a..b
  // of one row are the single range [begin[a], end[b]).
  std::vector<uint32_t> begin;
  std::vector<uint32_t> end;

  std::size_t cell_count() const {
    return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  }
  // The frame's cell of p along an axis, and this grid's.
  int32_t frame_coord(float p, int axis) const {
    const auto c = static_cast<int32_t>(std::floor((static_cast<double>(p) - origin[axis]) * inv_cell));
    return c < 0 ? 0 : (c >= frame_dims[axis] ? frame_dims[axis] - 1 : c);
  }
  int32_t coord(float p, int axis) const {
    const int32_t c = frame_coord(p, axis) - base[axis];
    return c < 0 ? 0 : (c >= dims[axis] ? dims[axis] - 1 : c);
  }
  std::size_t linear(int32_t i, int32_t j, int32_t k) const {
    return (static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i;
  }
  // The frame's index of this grid's cell `linear`: the order one process
  // would keep cells in.
  uint64_t frame_linear(std::size_t linear) const {
    const auto d0 = static_cast<std::size_t>(dims[0]), d1 = static_cast<std::size_t>(dims[1]);
    const auto i = static_cast<uint64_t>(linear % d0) + base[0];
    const auto j = static_cast<uint64_t>(linear / d0 % d1) + base[1];
    const auto k = static_cast<uint64_t>(linear / (d0 * d1)) + base[2];
    return (k * static_cast<uint64_t>(frame_dims[1]) + j) * static_cast<uint64_t>(frame_dims[0]) + i;
  }
};

// A particle's sort key in a frame: its cell's (y, z) in Z-order, then x.
inline uint32_t frame_key(int32_t i, int32_t j, int32_t k) {
  return (morton2(static_cast<uint32_t>(j), static_cast<uint32_t>(k)) << 10) | static_cast<uint32_t>(i);
}

// Scratch the build reuses between steps, so a steady state allocates nothing.
struct GridScratch {
  std::vector<uint32_t> keys, keys_tmp, order, order_tmp;
  std::vector<std::byte> permute;  // 4 bytes per particle
  static constexpr std::size_t bytes_per_particle = 4 * sizeof(uint32_t) + 4;
};

// Sorts `particles` by cell, keeping their order within a cell, and fills
// `grid`. `min_cell` is the kernel support. With `frame`, the cells are the
// frame's (which must hold every particle) and the grid the window of them
// round the particles; without, the frame is grid_frame() of the particles.
// With `sequence` (one per particle), a cell's particles are in its order
// instead of their own.
void build_grid(Particles& particles, float min_cell, Grid& grid, GridScratch& scratch,
                const GridFrame* frame = nullptr, const uint32_t* sequence = nullptr);

// The particle ranges that can hold neighbours of the point (x, y, z): one
// per row of the 3 x 3 rows of cells around its cell.
struct NeighbourSpans {
  uint32_t begin[9], end[9];
  int count = 0;
  uint32_t total = 0;  // particles in all ranges
};

inline NeighbourSpans neighbour_spans(const Grid& g, float x, float y, float z) {
  NeighbourSpans s;
  const int32_t ci = g.coord(x, 0), cj = g.coord(y, 1), ck = g.coord(z, 2);
  const int32_t i0 = ci > 0 ? ci - 1 : 0, i1 = ci + 1 < g.dims[0] ? ci + 1 : ci;
  const int32_t j0 = cj > 0 ? cj - 1 : 0, j1 = cj + 1 < g.dims[1] ? cj + 1 : cj;
  const int32_t k0 = ck > 0 ? ck - 1 : 0, k1 = ck + 1 < g.dims[2] ? ck + 1 : ck;
  for (int32_t k = k0; k <= k1; ++k) {
    for (int32_t j = j0; j <= j1; ++j) {
      const uint32_t b = g.begin[g.linear(i0, j, k)], e = g.end[g.linear(i1, j, k)];
      if (b == e) continue;
      s.begin[s.count] = b;
      s.end[s.count] = e;
      ++s.count;
      s.total += e - b;
    }
  }
  return s;
}

// Calls f(j, dx, dy, dz, r2) for every particle j (i itself included) with
// r2 = |x_i - x_j|^2 < r2max, in a fixed order that does not depend on threads.
template <class F>
inline void for_each_neighbour(const Grid& g, const float* x, const float* y, const float* z,
                               uint32_t i, float r2max, F&& f) {
  const float xi = x[i], yi = y[i], zi = z[i];
  const NeighbourSpans s = neighbour_spans(g, xi, yi, zi);
  for (int r = 0; r < s.count; ++r) {
    for (uint32_t n = s.begin[r]; n < s.end[r]; ++n) {
      const float dx = xi - x[n], dy = yi - y[n], dz = zi - z[n];
      const float r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < r2max) f(n, dx, dy, dz, r2);
    }
  }
}

}  // namespace wisp
