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
  // below and two above that range complete the splines' stencils.
  const double lo = -0.5 * s;
  const int inside = kPerSpacing + static_cast<int>(std::ceil((support - s) / step));  // steps from lo to hi_
  base_ = static_cast<float>(lo - step);
  hi_ = static_cast<float>(lo + inside * step);
  n_ = inside + 4;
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
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      double v = 0;
      for (int p = 0; p < layers; ++p)
        for (int q = 0; q < layers; ++q)
          for (int r = -layers; r <= layers; ++r) v += w(behind(i, p), behind(j, q), r * s);
      v2_[static_cast<std::size_t>(i * n_ + j)] = static_cast<float>(v);
    }
  }
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      for (int l = 0; l < n_; ++l) {
        double v = 0;
        for (int p = 0; p < layers; ++p)
          for (int q = 0; q < layers; ++q)
            for (int r = 0; r < layers; ++r) v += w(behind(i, p), behind(j, q), behind(l, r));
        v3_[static_cast<std::size_t>((i * n_ + j) * n_ + l)] = static_cast<float>(v);
      }
    }
  }
}

LatticeWalls::Stencil LatticeWalls::stencil(float d) const {
  // Samples i-1 .. i+2 round u = i + t, u in [1, n - 3].
  const float u = std::clamp((d - base_) * inv_step_, 1.0f, static_cast<float>(n_ - 3));
  const int i = std::min(static_cast<int>(u), n_ - 4);
  const float t = u - static_cast<float>(i), t2 = t * t, t3 = t2 * t;
  Stencil st{i - 1, {}, {}};
  st.w[0] = 0.5f * (-t3 + 2.0f * t2 - t);
  st.w[1] = 0.5f * (3.0f * t3 - 5.0f * t2 + 2.0f);
  st.w[2] = 0.5f * (-3.0f * t3 + 4.0f * t2 + t);
  st.w[3] = 0.5f * (t3 - t2);
  const float g = 0.5f * inv_step_;
  st.dw[0] = g * (-3.0f * t2 + 4.0f * t - 1.0f);
  st.dw[1] = g * (9.0f * t2 - 10.0f * t);
  st.dw[2] = g * (-9.0f * t2 + 8.0f * t + 1.0f);
  st.dw[3] = g * (3.0f * t2 - 2.0f * t);
  return st;
}

float LatticeWalls::t1(float a, float& da) const {
  const Stencil sa = stencil(a);
  float v = 0;
  da = 0;
  for (int p = 0; p < 4; ++p) {
    const float x = v1_[static_cast<std::size_t>(sa.first + p)];
    v += sa.w[p] * x;
    da += sa.dw[p] * x;
  }
  return v;
}

float LatticeWalls::t2(float a, float b, float& da, float& db) const {
  const Stencil sa = stencil(a), sb = stencil(b);
  float v = 0;
  da = db = 0;
  for (int p = 0; p < 4; ++p) {
    const float* row = &v2_[static_cast<std::size_t>((sa.first + p) * n_ + sb.first)];
    float r = 0, dr = 0;
    for (int q = 0; q < 4; ++q) {
      r += sb.w[q] * row[q];
      dr += sb.dw[q] * row[q];
    }
    v += sa.w[p] * r;
    da += sa.dw[p] * r;
    db += sa.w[p] * dr;
  }
  return v;
}

float LatticeWalls::t3(float a, float b, float c, float& da, float& db, float& dc) const {
  const Stencil sa = stencil(a), sb = stencil(b), sc = stencil(c);
  float v = 0;
  da = db = dc = 0;
  for (int p = 0; p < 4; ++p) {
    float plane = 0, dplane_b = 0, dplane_c = 0;
    for (int q = 0; q < 4; ++q) {
      const float* row = &v3_[static_cast<std::size_t>(((sa.first + p) * n_ + sb.first + q) * n_ + sc.first)];
      float r = 0, dr = 0;
      for (int l = 0; l < 4; ++l) {
        r += sc.w[l] * row[l];
        dr += sc.dw[l] * row[l];
      }
      plane += sb.w[q] * r;
      dplane_b += sb.dw[q] * r;
      dplane_c += sb.w[q] * dr;
    }
    v += sa.w[p] * plane;
    da += sa.dw[p] * plane;
    db += sa.w[p] * dplane_b;
    dc += sa.w[p] * dplane_c;
  }
  return v;
}

LatticeWalls::Share LatticeWalls::share(const Wall* walls, int count) const {
  Share out;
  float v = 0;
  auto grad = [&](const Wall& w, float dd) { out.gradient[static_cast<std::size_t>(w.axis)] += w.sign * dd; };
  for (int p = 0; p < count; ++p) {
    float dd;
    v += t1(walls[p].distance, dd);
    grad(walls[p], dd);
    for (int q = p + 1; q < count; ++q) {
      if (walls[q].axis == walls[p].axis) continue;  // beyond opposite walls: no overlap
      float dp, dq;
      v -= t2(walls[p].distance, walls[q].distance, dp, dq);
      grad(walls[p], -dp);
      grad(walls[q], -dq);
      for (int r = q + 1; r < count; ++r) {
        if (walls[r].axis == walls[p].axis || walls[r].axis == walls[q].axis) continue;
        float ep, eq, er;
        v += t3(walls[p].distance, walls[q].distance, walls[r].distance, ep, eq, er);
        grad(walls[p], ep);
        grad(walls[q], eq);
        grad(walls[r], er);
      }
    }
  }
  out.density = v;
  return out;
}

}  // namespace wisp
