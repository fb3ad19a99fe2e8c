#include "sim/emitter_shapes.h"

#include <cmath>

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
    case ShapeType::plane: return s.center;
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

int points_across(float extent, float spacing) {
  // A hair of tolerance so that a box of exactly N spacings holds N points.
  return std::max(1, static_cast<int>(std::floor(extent / spacing + 1e-3f)));
}

}  // namespace

void lattice_points(const ShapeDef& s, float spacing, std::vector<Vec3>& out) {
  out.clear();
  switch (s.type) {
    case ShapeType::point:
    case ShapeType::plane: out.push_back(s.center); return;
    case ShapeType::box: {
      const int nx = points_across(s.size.x, spacing), ny = points_across(s.size.y, spacing),
                nz = points_across(s.size.z, spacing);
      out.reserve(static_cast<std::size_t>(nx) * ny * nz);
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i)
            out.push_back(s.center + Vec3{lattice_offset(i, nx, spacing), lattice_offset(j, ny, spacing),
                                          lattice_offset(k, nz, spacing)});
      return;
    }
    case ShapeType::sphere: {
      const int k = static_cast<int>(std::floor(s.radius / spacing));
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
      const int k = static_cast<int>(std::floor(s.radius / spacing));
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
