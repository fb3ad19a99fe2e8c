#include "physics/lattice_walls.h"

#include <algorithm>
#include <cmath>

namespace wisp {
namespace {

// Samples per spacing: the lattice's distances, (m + 1/2) spacings, are samples.
constexpr int kPerSpacing = 16;

}  // namespace

LatticeWalls::LatticeWalls(const CubicSpline& k, float spacing) {
  const double s = spacing, step = s / kPerSpacing, support = k.support;
  // A particle is kept inside the walls; half a spacing past one is as far
  // as the table goes (held there beyond). At hi_ the nearest point behind
  // the wall, half a spacing past it, is at the kernel's support.
  const int below = kPerSpacing;  // samples from -s/2 up to +s/2
  lo_ = static_cast<float>(0.5 * s - below * step);
  n_ = below + static_cast<int>(std::ceil((support - s) / step)) + 1;
  hi_ = static_cast<float>(lo_ + (n_ - 1) * step);
  inv_step_ = static_cast<float>(1.0 / step);
  const int layers = static_cast<int>(std::ceil(support / s)) + 1;
  // Points behind a wall at distance d: d + (k + 1/2) s, k >= 0; along an
  // axis with no wall: m s, any m.
  auto behind = [&](int i, int layer) { return lo_ + i * step + (layer + 0.5) * s; };
  const auto n = static_cast<std::size_t>(n_);
  v1_.assign(n, 0); d1_.assign(n, 0);
  v2_.assign(n * n, 0); d2_.assign(n * n, 0);
  v3_.assign(n * n * n, 0); d3_.assign(n * n * n, 0);
  // W and dW/d(first distance) at offset (a, b, c); d(a)/d(distance) = 1.
  auto add = [&](double a, double b, double c, double& v, double& da) {
    const double r = std::sqrt(a * a + b * b + c * c);
    if (r >= support) return;
    v += k.w(static_cast<float>(r));
    da += k.grad_factor(static_cast<float>(r)) * a;
  };
  for (int i = 0; i < n_; ++i) {
    double v = 0, da = 0;
    for (int p = 0; p < layers; ++p)
      for (int q = -layers; q <= layers; ++q)
        for (int r = -layers; r <= layers; ++r) add(behind(i, p), q * s, r * s, v, da);
    v1_[static_cast<std::size_t>(i)] = static_cast<float>(v);
    d1_[static_cast<std::size_t>(i)] = static_cast<float>(da);
  }
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      double v = 0, da = 0;
      for (int p = 0; p < layers; ++p)
        for (int q = 0; q < layers; ++q)
          for (int r = -layers; r <= layers; ++r) add(behind(i, p), behind(j, q), r * s, v, da);
      const auto at = static_cast<std::size_t>(i * n_ + j);
      v2_[at] = static_cast<float>(v);
      d2_[at] = static_cast<float>(da);
    }
  }
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      for (int l = 0; l < n_; ++l) {
        double v = 0, da = 0;
        for (int p = 0; p < layers; ++p)
          for (int q = 0; q < layers; ++q)
            for (int r = 0; r < layers; ++r) add(behind(i, p), behind(j, q), behind(l, r), v, da);
        const auto at = static_cast<std::size_t>((i * n_ + j) * n_ + l);
        v3_[at] = static_cast<float>(v);
        d3_[at] = static_cast<float>(da);
      }
    }
  }
}

void LatticeWalls::locate(float d, int& i, float& f) const {
  const float u = std::max(d - lo_, 0.0f) * inv_step_;
  i = std::min(static_cast<int>(u), n_ - 2);
  f = std::min(u - static_cast<float>(i), 1.0f);
}

float LatticeWalls::t1(float d, float& dd) const {
  int i;
  float f;
  locate(d, i, f);
  const auto a = static_cast<std::size_t>(i);
  dd = d1_[a] + (d1_[a + 1] - d1_[a]) * f;
  return v1_[a] + (v1_[a + 1] - v1_[a]) * f;
}

float LatticeWalls::t2(float a, float b, float& da, float& db) const {
  int i, j;
  float fa, fb;
  locate(a, i, fa);
  locate(b, j, fb);
  const auto n = static_cast<std::size_t>(n_);
  // Bilinear in (a, b); d/db is d/da of the table with its arguments
  // swapped (the sum is symmetric in them).
  auto lerp2 = [&](const std::vector<float>& t, int x, int y, float fx, float fy) {
    const std::size_t p = static_cast<std::size_t>(x) * n + static_cast<std::size_t>(y);
    const float lo = t[p] + (t[p + 1] - t[p]) * fy, hi = t[p + n] + (t[p + n + 1] - t[p + n]) * fy;
    return lo + (hi - lo) * fx;
  };
  da = lerp2(d2_, i, j, fa, fb);
  db = lerp2(d2_, j, i, fb, fa);
  return lerp2(v2_, i, j, fa, fb);
}

float LatticeWalls::t3(float a, float b, float c, float& da, float& db, float& dc) const {
  int i, j, l;
  float fa, fb, fc;
  locate(a, i, fa);
  locate(b, j, fb);
  locate(c, l, fc);
  const auto n = static_cast<std::size_t>(n_);
  auto lerp3 = [&](const std::vector<float>& t, int x, int y, int z, float fx, float fy, float fz) {
    const std::size_t p = (static_cast<std::size_t>(x) * n + static_cast<std::size_t>(y)) * n + static_cast<std::size_t>(z);
    auto row = [&](std::size_t q) { return t[q] + (t[q + 1] - t[q]) * fz; };
    const float y0 = row(p) + (row(p + n) - row(p)) * fy;
    const float y1 = row(p + n * n) + (row(p + n * n + n) - row(p + n * n)) * fy;
    return y0 + (y1 - y0) * fx;
  };
  da = lerp3(d3_, i, j, l, fa, fb, fc);
  db = lerp3(d3_, j, i, l, fb, fa, fc);
  dc = lerp3(d3_, l, j, i, fc, fb, fa);
  return lerp3(v3_, i, j, l, fa, fb, fc);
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
