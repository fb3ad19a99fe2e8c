#include "physics/lattice_walls.h"

#include <algorithm>
#include <cmath>

namespace wisp {
namespace {

// Samples per spacing: the lattice's distances, (m + 1/2) spacings, are samples.
constexpr int kPerSpacing = 8;

}  // namespace

LatticeWalls::LatticeWalls(const CubicSpline& k, float spacing) {
  const double s = spacing, step = s / kPerSpacing, support = k.support;
  // A particle is kept inside the walls; half a spacing past one is as far
  // as the table goes (held there beyond). At hi_ the nearest point behind
  // the wall, half a spacing past it, is at the kernel's support. One sample
  // below and one above that range complete the splines' stencils.
  const double lo = -0.5 * s;
  const int inside = kPerSpacing + static_cast<int>(std::ceil((support - s) / step));  // steps from lo to hi_
  base_ = static_cast<float>(lo - step);
  hi_ = static_cast<float>(lo + inside * step);
  n_ = inside + 3;
  inv_step_ = static_cast<float>(1.0 / step);
  const int layers = static_cast<int>(std::ceil(support / s)) + 1;
  // Points behind a wall at the distance of sample i: d + (k + 1/2) s,
  // k >= 0; along an axis with no wall: m s, any m.
  auto behind = [&](int i, int layer) { return base_ + i * step + (layer + 0.5) * s; };
  auto w = [&](double a, double b, double c) {
    const double r = std::sqrt(a * a + b * b + c * c);
    return r < support ? static_cast<double>(k.w(static_cast<float>(r))) : 0.0;
  };
  const auto n = static_cast<std::size_t>(n_);
  v1_.assign(n, 0);
  v2_.assign(n * n, 0);
  v3_.assign(n * n * n, 0);
  for (int i = 0; i < n_; ++i) {
    double v = 0;
    for (int p = 0; p < layers; ++p)
      for (int q = -layers; q <= layers; ++q)
        for (int r = -layers; r <= layers; ++r) v += w(behind(i, p), q * s, r * s);
    v1_[static_cast<std::size_t>(i)] = static_cast<float>(v);
  }
  // The tables in their storage order, [a][b] and [a][b][c].
  auto* two = v2_.data();
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      double v = 0;
      for (int p = 0; p < layers; ++p)
        for (int q = 0; q < layers; ++q)
          for (int r = -layers; r <= layers; ++r) v += w(behind(i, p), behind(j, q), r * s);
      *two++ = static_cast<float>(v);
    }
  }
  auto* three = v3_.data();
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      for (int l = 0; l < n_; ++l) {
        double v = 0;
        for (int p = 0; p < layers; ++p)
          for (int q = 0; q < layers; ++q)
            for (int r = 0; r < layers; ++r) v += w(behind(i, p), behind(j, q), behind(l, r));
        *three++ = static_cast<float>(v);
      }
    }
  }
}

namespace {

// The four samples round one distance: the first's index, their weights and
// those weights' derivatives in the distance (Catmull-Rom).
struct Stencil {
  std::size_t first = 0;
  float w[4] = {}, dw[4] = {};
};

// Samples i-1 .. i+2 round u = i + t, u held in [1, n - 2].
Stencil stencil(float d, float base, float inv_step, int n) {
  const float u = std::clamp((d - base) * inv_step, 1.0f, static_cast<float>(n - 2));
  const int i = std::min(static_cast<int>(u), n - 3);
  const float t = u - static_cast<float>(i), tt = t * t, ttt = tt * t;
  Stencil st;
  st.first = static_cast<std::size_t>(i - 1);
  st.w[0] = 0.5f * (-ttt + 2.0f * tt - t);
  st.w[1] = 0.5f * (3.0f * ttt - 5.0f * tt + 2.0f);
  st.w[2] = 0.5f * (-3.0f * ttt + 4.0f * tt + t);
  st.w[3] = 0.5f * (ttt - tt);
  const float g = 0.5f * inv_step;
  st.dw[0] = g * (-3.0f * tt + 4.0f * t - 1.0f);
  st.dw[1] = g * (9.0f * tt - 10.0f * t);
  st.dw[2] = g * (-9.0f * tt + 8.0f * t + 1.0f);
  st.dw[3] = g * (3.0f * tt - 2.0f * t);
  return st;
}

// Along one distance: the spline's value and slope through four samples.
struct Along {
  float v = 0, d = 0;
};
Along along(const Stencil& s, const float* x) {
  Along r;
  for (int p = 0; p < 4; ++p) {
    r.v += s.w[p] * x[p];
    r.d += s.dw[p] * x[p];
  }
  return r;
}

// Over two distances, rows `stride` apart along the first: the value and its
// slopes along each.
struct Across {
  float v = 0, da = 0, db = 0;
};
Across across(const Stencil& sa, const Stencil& sb, const float* x, std::size_t stride) {
  Across r;
  for (std::size_t p = 0; p < 4; ++p) {
    const Along row = along(sb, x + p * stride);
    r.v += sa.w[p] * row.v;
    r.da += sa.dw[p] * row.v;
    r.db += sa.w[p] * row.d;
  }
  return r;
}

}  // namespace

LatticeWalls::Share LatticeWalls::share_at(const float lo[3], const float hi[3], const float x[3]) const {
  Wall near[6];
  int count = 0;
  for (int a = 0; a < 3; ++a) {
    if (x[a] - lo[a] < hi_) near[count++] = {a, x[a] - lo[a], 1.0f};
    if (hi[a] - x[a] < hi_) near[count++] = {a, hi[a] - x[a], -1.0f};
  }
  return count == 0 ? Share{} : share(near, count);
}

LatticeWalls::Share LatticeWalls::share(const Wall* walls, int count) const {
  Share out;
  const auto n = static_cast<std::size_t>(n_);
  Stencil st[6];
  for (int p = 0; p < count; ++p) st[p] = stencil(walls[p].distance, base_, inv_step_, n_);
  auto grad = [&](int p, float dd) {
    out.gradient[static_cast<std::size_t>(walls[p].axis)] += walls[p].sign * dd;
  };
  for (int p = 0; p < count; ++p) {
    const Along one = along(st[p], &v1_[st[p].first]);
    out.density += one.v;
    grad(p, one.d);
    for (int q = p + 1; q < count; ++q) {
      if (walls[q].axis == walls[p].axis) continue;  // beyond opposite walls: no overlap
      const Across two = across(st[p], st[q], &v2_[st[p].first * n + st[q].first], n);
      out.density -= two.v;
      grad(p, -two.da);
      grad(q, -two.db);
      for (int r = q + 1; r < count; ++r) {
        if (walls[r].axis == walls[p].axis || walls[r].axis == walls[q].axis) continue;
        // Plane by plane along the first distance, each over the other two.
        float v = 0, da = 0, db = 0, dc = 0;
        for (std::size_t a = 0; a < 4; ++a) {
          const Across plane = across(st[q], st[r], &v3_[((st[p].first + a) * n + st[q].first) * n + st[r].first], n);
          v += st[p].w[a] * plane.v;
          da += st[p].dw[a] * plane.v;
          db += st[p].w[a] * plane.da;
          dc += st[p].w[a] * plane.db;
        }
        out.density += v;
        grad(p, da);
        grad(q, db);
        grad(r, dc);
      }
    }
  }
  return out;
}

}  // namespace wisp
