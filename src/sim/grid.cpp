#include "sim/grid.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/morton.h"
#include "wisp/particles.h"

namespace wisp {
namespace {

// Stable LSD radix sort of (key, index) pairs on 30-bit keys, 10 bits a
// pass: O(n). Each thread counts and scatters one contiguous chunk, and the
// chunks' places in each bucket follow their order, so the result is the
// serial stable sort's whatever the thread count.
void radix_sort(std::vector<uint32_t>& keys, std::vector<uint32_t>& order,
                std::vector<uint32_t>& keys_tmp, std::vector<uint32_t>& order_tmp) {
  constexpr uint32_t kBuckets = 1024;
  const std::size_t n = keys.size();
  keys_tmp.resize(n);
  order_tmp.resize(n);
  const int threads = n >= 50000 ? omp_get_max_threads() : 1;
  std::vector<uint32_t> count(static_cast<std::size_t>(threads) * kBuckets);
  for (uint32_t shift = 0; shift < 30; shift += 10) {
    const uint32_t* k_in = keys.data();
    const uint32_t* o_in = order.data();
    uint32_t* k_out = keys_tmp.data();
    uint32_t* o_out = order_tmp.data();
#pragma omp parallel num_threads(threads)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const auto nt = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
      uint32_t* c = count.data() + t * kBuckets;
      std::fill(c, c + kBuckets, 0u);
      for (std::size_t i = lo; i < hi; ++i) ++c[(k_in[i] >> shift) & (kBuckets - 1)];
#pragma omp barrier
#pragma omp single
      {
        // Exclusive prefix over (bucket, chunk): bucket-major, chunks in order.
        uint32_t run = 0;
        for (uint32_t b = 0; b < kBuckets; ++b) {
          for (std::size_t u = 0; u < nt; ++u) {
            const uint32_t here = count[u * kBuckets + b];
            count[u * kBuckets + b] = run;
            run += here;
          }
        }
      }
      for (std::size_t i = lo; i < hi; ++i) {
        const uint32_t dst = c[(k_in[i] >> shift) & (kBuckets - 1)]++;
        k_out[dst] = k_in[i];
        o_out[dst] = o_in[i];
      }
    }
    keys.swap(keys_tmp);
    order.swap(order_tmp);
  }
}

}  // namespace

GridFrame grid_frame(const float lo[3], const float hi[3], std::size_t n, float min_cell) {
  GridFrame f;
  // A hair wider than the support, so that float rounding of a distance just
  // under the support can never put a neighbour two cells away. Wider still
  // when the box would need more than 1024 cells on an axis (the Morton key's
  // range) or far more cells than particles.
  // A validated scene always has a positive support; a hand-made one might not,
  // and a zero cell would never grow into a grid that fits.
  f.cell = (min_cell > 0 && std::isfinite(min_cell) ? min_cell : 1.0f) * 1.0001f;
  const double max_cells = std::max<double>(1 << 20, 8.0 * static_cast<double>(n));
  // The origin snaps to a multiple of the cell size, so cell faces stay fixed
  // in space as particles move: the cell_average mode then sees no partition
  // that follows the edge of the smoke (which would bias it toward -x, -y, -z).
  double dims[3];
  for (;;) {
    double total = 1;
    bool fits = true;
    for (int a = 0; a < 3; ++a) {
      f.origin[a] = std::floor(static_cast<double>(lo[a]) / f.cell) * f.cell;
      dims[a] = std::floor((static_cast<double>(hi[a]) - f.origin[a]) / f.cell) + 1;
      fits = fits && dims[a] <= 1024;
      total *= dims[a];
    }
    if (fits && total <= max_cells) break;
    f.cell *= 1.25f;
  }
  for (int a = 0; a < 3; ++a) f.dims[a] = static_cast<int32_t>(dims[a]);
  return f;
}

void particle_bounds(const Particles& particles, float lo[3], float hi[3]) {
  const std::size_t n = particles.size();
  const auto& core = particles.core();
  const float* x = particles.f32(core.x).data();
  const float* y = particles.f32(core.y).data();
  const float* z = particles.f32(core.z).data();
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::numeric_limits<float>::max();
    hi[a] = std::numeric_limits<float>::lowest();
  }
  float l0 = lo[0], l1 = lo[1], l2 = lo[2], h0 = hi[0], h1 = hi[1], h2 = hi[2];
#pragma omp parallel for reduction(min : l0, l1, l2) reduction(max : h0, h1, h2) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    l0 = std::min(l0, x[i]); h0 = std::max(h0, x[i]);
    l1 = std::min(l1, y[i]); h1 = std::max(h1, y[i]);
    l2 = std::min(l2, z[i]); h2 = std::max(h2, z[i]);
  }
  lo[0] = l0; lo[1] = l1; lo[2] = l2;
  hi[0] = h0; hi[1] = h1; hi[2] = h2;
  if (n == 0) {
    for (int a = 0; a < 3; ++a) lo[a] = hi[a] = 0;
  }
}

void build_grid(Particles& particles, float min_cell, Grid& grid, GridScratch& scratch, const GridFrame* frame,
                const uint32_t* sequence) {
  const std::size_t n = particles.size();
  const auto& core = particles.core();
  const float* x = particles.f32(core.x).data();
  const float* y = particles.f32(core.y).data();
  const float* z = particles.f32(core.z).data();
  float lo[3], hi[3];
  particle_bounds(particles, lo, hi);
  grid.set_frame(frame ? *frame : grid_frame(lo, hi, n, min_cell));
  if (frame && n > 0) {
    // The window of the frame's cells that holds the particles.
    for (int a = 0; a < 3; ++a) {
      const int32_t c0 = grid.frame_coord(lo[a], a), c1 = grid.frame_coord(hi[a], a);
      grid.base[a] = c0;
      grid.dims[a] = c1 - c0 + 1;
    }
  }

  scratch.keys.resize(n);
  scratch.order.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    scratch.keys[i] = frame_key(grid.frame_coord(x[i], 0), grid.frame_coord(y[i], 1), grid.frame_coord(z[i], 2));
    scratch.order[i] = static_cast<uint32_t>(i);
  }
  radix_sort(scratch.keys, scratch.order, scratch.keys_tmp, scratch.order_tmp);
  // Within a cell, by sequence: the order one process would hold them in,
  // for a part of a simulation spread over processes, whose particles came
  // from several (the sort is stable, so one process needs none).
  if (sequence) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0 && scratch.keys[i] == scratch.keys[i - 1]) continue;
      std::size_t e = i + 1;
      while (e < n && scratch.keys[e] == scratch.keys[i]) ++e;
      uint32_t* o = scratch.order.data();
      for (std::size_t a = i + 1; a < e; ++a) {
        const uint32_t v = o[a];
        std::size_t b = a;
        for (; b > i && sequence[o[b - 1]] > sequence[v]; --b) o[b] = o[b - 1];
        o[b] = v;
      }
    }
  }
  // Particles at rest, or slow against the cell size, are often in order
  // already: then there is nothing to move.
  bool sorted = true;
#pragma omp parallel for schedule(static) reduction(&& : sorted)
  for (std::size_t i = 0; i < n; ++i) sorted = sorted && scratch.order[i] == i;
  if (!sorted) particles.permute(scratch.order, scratch.permute);

  // Cell ranges: after the sort each cell's particles are contiguous, and
  // the first and last particle of each run of equal keys mark its range.
  grid.begin.assign(grid.cell_count(), 0);
  grid.end.assign(grid.cell_count(), 0);
  const uint32_t* key = scratch.keys.data();
  auto cell_of = [&grid](uint32_t k) {
    uint32_t j = 0, kk = 0;
    morton2_decode(k >> 10, j, kk);
    return grid.linear(static_cast<int32_t>(k & 1023u) - grid.base[0], static_cast<int32_t>(j) - grid.base[1],
                       static_cast<int32_t>(kk) - grid.base[2]);
  };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || key[i] != key[i - 1]) grid.begin[cell_of(key[i])] = static_cast<uint32_t>(i);
    if (i + 1 == n || key[i] != key[i + 1]) grid.end[cell_of(key[i])] = static_cast<uint32_t>(i + 1);
  }
  // An empty cell takes the empty range where the next non-empty cell of its
  // row starts (or where the row ends), so any run of cells in a row is one
  // range. A non-empty cell always ends past 0.
  const auto rows = static_cast<int64_t>(grid.dims[1]) * grid.dims[2];
  const auto d0 = static_cast<std::size_t>(grid.dims[0]);
#pragma omp parallel for schedule(static)
  for (int64_t row = 0; row < rows; ++row) {
    uint32_t* b = grid.begin.data() + static_cast<std::size_t>(row) * d0;
    uint32_t* e = grid.end.data() + static_cast<std::size_t>(row) * d0;
    std::size_t last = d0;
    while (last > 0 && e[last - 1] == 0) --last;
    if (last == 0) continue;  // an empty row: every range is [0, 0)
    uint32_t next = e[last - 1];
    for (std::size_t c = d0; c-- > 0;) {
      if (e[c] == 0) {
        b[c] = e[c] = next;
      } else {
        next = b[c];
      }
    }
  }
}

}  // namespace wisp
