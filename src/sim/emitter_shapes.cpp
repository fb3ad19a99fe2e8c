#include "sim/emitter_shapes.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace wisp {

void orthonormal_basis(Vec3 n, Vec3& t1, Vec3& t2) {
  const Vec3 a = std::abs(n.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  t1 = normalized(cross(n, a));
  t2 = cross(n, t1);
}

Vec3 sample_ball(float radius, Pcg32& rng) {
  if (radius <= 0) return {};
  // Rejection from the cube: exact, and on average under two tries.
  for (;;) {
    const Vec3 p{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    if (dot(p, p) <= 1.0f) return p * radius;
  }
}

Vec3 sample_shape(const ShapeDef& s, Pcg32& rng) {
  switch (s.type) {
    case ShapeType::point:
    default:  // emitters have the four shapes above and below alone
      return s.center;
    case ShapeType::sphere: return s.center + sample_ball(s.radius, rng);
    case ShapeType::box:
      return s.center + Vec3{rng.uniform(-0.5f, 0.5f) * s.size.x, rng.uniform(-0.5f, 0.5f) * s.size.y,
                             rng.uniform(-0.5f, 0.5f) * s.size.z};
    case ShapeType::disc: {
      Vec3 t1, t2;
      orthonormal_basis(s.normal, t1, t2);
      const float r = s.radius * std::sqrt(rng.uniform());
      const float phi = 6.28318530718f * rng.uniform();
      return s.center + t1 * (r * std::cos(phi)) + t2 * (r * std::sin(phi));
    }
  }
  return s.center;
}

namespace {

// Lattice coordinates -k..k (odd count) or -(k-0.5)..(k-0.5) (even count) for
// `count` points centred on 0.
float lattice_offset(int i, int count, float spacing) {
  return (static_cast<float>(i) - 0.5f * static_cast<float>(count - 1)) * spacing;
}

// Points along one edge of a box. A hair of tolerance so that a box of
// exactly N spacings holds N points.
double points_across(float extent, float spacing) {
  return std::max(1.0, std::floor(static_cast<double>(extent) / spacing + 1e-3));
}

// Lattice steps from the centre to the radius.
double steps_within(float radius, float spacing) { return std::floor(static_cast<double>(radius) / spacing); }

}  // namespace

Vec3 shape_half_extent(const ShapeDef& s) {
  switch (s.type) {
    case ShapeType::box: return s.size * 0.5f;
    case ShapeType::sphere:
    case ShapeType::disc: return {s.radius, s.radius, s.radius};
    default: return {0, 0, 0};  // a point
  }
}

double lattice_count(const ShapeDef& s, float spacing) {
  constexpr double too_many = 9.0e15;
  switch (s.type) {
    case ShapeType::point:
    default:  // emitters have the four shapes above and below alone
      return 1;
    case ShapeType::box: {
      const double n = points_across(s.size.x, spacing) * points_across(s.size.y, spacing) *
                       points_across(s.size.z, spacing);
      return n < too_many ? n : std::numeric_limits<double>::infinity();
    }
    case ShapeType::sphere:
    case ShapeType::disc: {
      const double k = steps_within(s.radius, spacing);
      const bool ball = s.type == ShapeType::sphere;
      if ((ball ? (2 * k + 1) * (2 * k + 1) : 2 * k + 1) > 1e8) {
        // Too many rows to count one by one: the volume is within a few percent.
        const double r = s.radius / spacing;
        return ball ? 4.18879020479 * r * r * r : 3.14159265359 * r * r;
      }
      // Whole rows at once: the same tests as lattice_points(), in float.
      const float r2 = s.radius * s.radius * (1.0f + 1e-5f);
      const auto kk = static_cast<int64_t>(k);
      double n = 0;
      for (int64_t b = -kk; b <= kk; ++b) {
        for (int64_t a = ball ? -kk : 0; a <= (ball ? kk : 0); ++a) {
          // Points (a, b, c) of the ball, or (c, b) of the disc, inside the
          // radius: start from the square root, then settle c by the float test.
          const float u = static_cast<float>(a) * spacing, v = static_cast<float>(b) * spacing;
          const float uv = u * u + v * v;
          if (uv > r2) continue;
          auto w2 = [spacing](int64_t c) {
            const float w = static_cast<float>(c) * spacing;
            return w * w;
          };
          auto c = std::min<int64_t>(kk, static_cast<int64_t>(std::sqrt(std::max(0.0f, r2 - uv)) / spacing));
          while (c > 0 && uv + w2(c) > r2) --c;
          while (c < kk && uv + w2(c + 1) <= r2) ++c;
          n += static_cast<double>(2 * c + 1);
        }
      }
      return n;
    }
  }
  return 0;
}

void lattice_points(const ShapeDef& s, float spacing, std::vector<Vec3>& out) {
  out.clear();
  switch (s.type) {
    case ShapeType::point:
    default:  // emitters have the four shapes above and below alone
      out.push_back(s.center);
      return;
    case ShapeType::box: {
      const auto nx = static_cast<int>(points_across(s.size.x, spacing));
      const auto ny = static_cast<int>(points_across(s.size.y, spacing));
      const auto nz = static_cast<int>(points_across(s.size.z, spacing));
      out.reserve(static_cast<std::size_t>(nx) * ny * nz);
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i)
            out.push_back(s.center + Vec3{lattice_offset(i, nx, spacing), lattice_offset(j, ny, spacing),
                                          lattice_offset(k, nz, spacing)});
      return;
    }
    case ShapeType::sphere: {
      const auto k = static_cast<int>(steps_within(s.radius, spacing));
      const float r2 = s.radius * s.radius * (1.0f + 1e-5f);
      for (int c = -k; c <= k; ++c)
        for (int b = -k; b <= k; ++b)
          for (int a = -k; a <= k; ++a) {
            const Vec3 d = Vec3{static_cast<float>(a), static_cast<float>(b), static_cast<float>(c)} * spacing;
            if (dot(d, d) <= r2) out.push_back(s.center + d);
          }
      return;
    }
    case ShapeType::disc: {
      Vec3 t1, t2;
      orthonormal_basis(s.normal, t1, t2);
      const auto k = static_cast<int>(steps_within(s.radius, spacing));
      const float r2 = s.radius * s.radius * (1.0f + 1e-5f);
      for (int b = -k; b <= k; ++b)
        for (int a = -k; a <= k; ++a) {
          const float u = static_cast<float>(a) * spacing, v = static_cast<float>(b) * spacing;
          if (u * u + v * v <= r2) out.push_back(s.center + t1 * u + t2 * v);
        }
      return;
    }
  }
}

}  // namespace wisp
