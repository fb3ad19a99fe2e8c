#pragma once
// The neighbour query of the exact passes: the indices of every particle
// within the support of particle i, written to a per-thread buffer that the
// pair loop then walks. The distance test runs 8 or 16 candidates at a time
// where the CPU can (chosen once, at run time); every path writes the same
// indices in the same order, so results do not depend on the path.

#include <cstdint>
#include <vector>

#include "sim/grid.h"

namespace wisp {

enum class GatherPath { scalar, avx2, avx512 };

// The fastest path this CPU runs; WISP_GATHER=scalar|avx2|avx512 in the
// environment picks a slower one (for comparisons).
GatherPath gather_path();
bool gather_path_supported(GatherPath path);
const char* gather_path_name(GatherPath path);

// Writes to out[] (which has room for spans.total + 16) the index of every
// particle in `spans` with |x_j - (xi, yi, zi)|^2 < r2max, in span order.
uint32_t gather_in_spans(GatherPath path, const NeighbourSpans& spans, const float* x, const float* y,
                         const float* z, float xi, float yi, float zi, float r2max, uint32_t* out);

// Walks particles in sorted order: neighbours of particles in one cell come
// from the same spans, so the spans are looked up once per cell.
class NeighbourQuery {
 public:
  NeighbourQuery(const Grid& g, const GridScratch& sorted, const float* x, const float* y, const float* z,
                 float r2max)
      : g_(g), keys_(sorted.keys.data()), x_(x), y_(y), z_(z), r2max_(r2max), path_(gather_path()) {}

  // Neighbours of particle i (i included) into out, which grows when it must
  // (so once warm the query allocates nothing); returns how many.
  uint32_t gather(uint32_t i, std::vector<uint32_t>& out) {
    const NeighbourSpans& s = spans(i);
    if (out.size() < s.total + 16) out.resize(s.total + s.total / 2 + 16);
    return gather_in_spans(path_, s, x_, y_, z_, x_[i], y_[i], z_[i], r2max_, out.data());
  }

 private:
  // The ranges of particle i's cell.
  const NeighbourSpans& spans(uint32_t i) {
    if (keys_[i] != key_ || !have_) {
      spans_ = neighbour_spans(g_, x_[i], y_[i], z_[i]);
      key_ = keys_[i];
      have_ = true;
    }
    return spans_;
  }

  const Grid& g_;
  const uint32_t* keys_;
  const float *x_, *y_, *z_;
  float r2max_;
  GatherPath path_;
  NeighbourSpans spans_{};
  uint32_t key_ = 0;
  bool have_ = false;
};

}  // namespace wisp
