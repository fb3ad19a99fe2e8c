#include "sim/neighbour_gather.h"

#include <immintrin.h>

#include <array>
#include <cstdlib>
#include <cstring>

namespace wisp {
namespace {

// Each path computes r^2 as (dx dx + dy dy) + dz dz with no fused
// multiply-add, so the comparisons, and hence the neighbour sets, agree
// bit for bit.

uint32_t gather_scalar(const NeighbourSpans& s, const float* x, const float* y, const float* z, float xi, float yi,
                       float zi, float r2max, uint32_t* o) {
  uint32_t n = 0;
  for (int r = 0; r < s.count; ++r) {
    for (uint32_t j = s.begin[r]; j < s.end[r]; ++j) {
      const float dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
      // Branch-free append: about one candidate in seven is a neighbour, a
      // branch the CPU would often mispredict.
      o[n] = j;
      n += (dx * dx + dy * dy + dz * dz < r2max) ? 1u : 0u;
    }
  }
  return n;
}

// For each 8-bit mask, the lanes that are set, packed to the front.
struct CompressTable {
  alignas(32) uint32_t lanes[256][8];
  CompressTable() {
    for (int m = 0; m < 256; ++m) {
      int n = 0;
      for (int b = 0; b < 8; ++b) {
        if ((m >> b) & 1) lanes[m][n++] = static_cast<uint32_t>(b);
      }
      for (; n < 8; ++n) lanes[m][n] = 0;
    }
  }
};
const CompressTable compress_table;

__attribute__((target("avx2,popcnt"))) uint32_t gather_avx2(const NeighbourSpans& s, const float* x, const float* y,
                                                            const float* z, float xi, float yi, float zi,
                                                            float r2max, uint32_t* o) {
  const __m256 vx = _mm256_set1_ps(xi), vy = _mm256_set1_ps(yi), vz = _mm256_set1_ps(zi);
  const __m256 vr = _mm256_set1_ps(r2max);
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  uint32_t n = 0;
  for (int r = 0; r < s.count; ++r) {
    const uint32_t e = s.end[r];
    for (uint32_t k = s.begin[r]; k < e; k += 8) {
      const uint32_t left = e - k;
      __m256 px, py, pz;
      int valid = 0xff;
      if (left >= 8) {
        px = _mm256_loadu_ps(x + k); py = _mm256_loadu_ps(y + k); pz = _mm256_loadu_ps(z + k);
      } else {
        // Masked loads never touch memory past the range.
        const __m256i lm = _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(left)), iota);
        px = _mm256_maskload_ps(x + k, lm); py = _mm256_maskload_ps(y + k, lm); pz = _mm256_maskload_ps(z + k, lm);
        valid = (1 << left) - 1;
      }
      const __m256 dx = _mm256_sub_ps(vx, px), dy = _mm256_sub_ps(vy, py), dz = _mm256_sub_ps(vz, pz);
      const __m256 r2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz));
      const int m = _mm256_movemask_ps(_mm256_cmp_ps(r2, vr, _CMP_LT_OQ)) & valid;
      const __m256i idx = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(k)), iota);
      const __m256i perm = _mm256_load_si256(reinterpret_cast<const __m256i*>(compress_table.lanes[m]));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(o + n), _mm256_permutevar8x32_epi32(idx, perm));
      n += static_cast<uint32_t>(__builtin_popcount(static_cast<unsigned>(m)));
    }
  }
  return n;
}

__attribute__((target("avx512f,popcnt"))) uint32_t gather_avx512(const NeighbourSpans& s, const float* x,
                                                                 const float* y, const float* z, float xi, float yi,
                                                                 float zi, float r2max, uint32_t* o) {
  const __m512 vx = _mm512_set1_ps(xi), vy = _mm512_set1_ps(yi), vz = _mm512_set1_ps(zi);
  const __m512 vr = _mm512_set1_ps(r2max);
  const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  uint32_t n = 0;
  for (int r = 0; r < s.count; ++r) {
    const uint32_t e = s.end[r];
    for (uint32_t k = s.begin[r]; k < e; k += 16) {
      const uint32_t left = e - k;
      const auto lm = static_cast<__mmask16>(left >= 16 ? 0xffffu : (1u << left) - 1u);
      const __m512 dx = _mm512_sub_ps(vx, _mm512_maskz_loadu_ps(lm, x + k));
      const __m512 dy = _mm512_sub_ps(vy, _mm512_maskz_loadu_ps(lm, y + k));
      const __m512 dz = _mm512_sub_ps(vz, _mm512_maskz_loadu_ps(lm, z + k));
      const __m512 r2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz));
      const __mmask16 m = _mm512_mask_cmp_ps_mask(lm, r2, vr, _CMP_LT_OQ);
      const __m512i idx = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(k)), iota);
      // Compress into a register, then a plain store: faster than a
      // compressing store on several CPUs.
      _mm512_storeu_si512(o + n, _mm512_maskz_compress_epi32(m, idx));
      n += static_cast<uint32_t>(__builtin_popcount(static_cast<unsigned>(m)));
    }
  }
  return n;
}

GatherPath choose_path() {
  GatherPath best = GatherPath::scalar;
  if (gather_path_supported(GatherPath::avx512)) {
    best = GatherPath::avx512;
  } else if (gather_path_supported(GatherPath::avx2)) {
    best = GatherPath::avx2;
  }
  if (const char* want = std::getenv("WISP_GATHER")) {
    for (const GatherPath p : {GatherPath::scalar, GatherPath::avx2, GatherPath::avx512}) {
      if (std::strcmp(want, gather_path_name(p)) == 0 && gather_path_supported(p)) best = p;
    }
  }
  return best;
}

}  // namespace

bool gather_path_supported(GatherPath path) {
  switch (path) {
    case GatherPath::scalar: return true;
    case GatherPath::avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
    case GatherPath::avx512: return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("popcnt");
  }
  return false;
}

const char* gather_path_name(GatherPath path) {
  switch (path) {
    case GatherPath::scalar: return "scalar";
    case GatherPath::avx2: return "avx2";
    case GatherPath::avx512: return "avx512";
  }
  return "?";
}

GatherPath gather_path() {
  static const GatherPath path = choose_path();
  return path;
}

uint32_t gather_in_spans(GatherPath path, const NeighbourSpans& spans, const float* x, const float* y,
                         const float* z, float xi, float yi, float zi, float r2max, uint32_t* out) {
  switch (path) {
    case GatherPath::avx512: return gather_avx512(spans, x, y, z, xi, yi, zi, r2max, out);
    case GatherPath::avx2: return gather_avx2(spans, x, y, z, xi, yi, zi, r2max, out);
    case GatherPath::scalar: break;
  }
  return gather_scalar(spans, x, y, z, xi, yi, zi, r2max, out);
}

}  // namespace wisp
