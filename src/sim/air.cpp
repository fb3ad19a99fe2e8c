#include "sim/air.h"

#include <algorithm>
#include <cmath>

#include "colliders/collider.h"
#include "sim/deposits.h"
#include "sim/emitter_shapes.h"
#include "sim/open_faces.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

// Whether x is in the volume a burst of `shape` fills. Its lattice points
// lie inside the shape and each stands for a cube one spacing wide, so
// their cubes fill the shape itself; a disc is one layer of them, half a
// spacing to each side of its plane.
bool in_burst_volume(const ShapeDef& s, Vec3 x, float spacing) {
  const Vec3 d = x - s.center;
  const float half = 0.5f * spacing;
  switch (s.type) {
    case ShapeType::sphere: return length(d) < s.radius;
    case ShapeType::box:
      return std::abs(d.x) < 0.5f * s.size.x && std::abs(d.y) < 0.5f * s.size.y && std::abs(d.z) < 0.5f * s.size.z;
    case ShapeType::disc: {
      const float along = dot(d, s.normal);
      return std::abs(along) < half && length(d - s.normal * along) < s.radius + half;
    }
    default: return length(d) < half;  // a point
  }
}

}  // namespace

int air_lattice_count(float extent, float spacing) {
  return std::max(1, static_cast<int>(std::floor(extent / spacing + 1e-3f)));
}

bool air_point_taken(std::span<const Collider> colliders, Vec3 x, float spacing) {
  // A point that far out, as the first layer off a face aligned with the
  // lattice is, belongs to the air (the factor absorbs the distance's rounding).
  const float margin = 0.499f * spacing;
  return std::any_of(colliders.begin(), colliders.end(), [&](const Collider& c) { return c.distance(x) < margin; });
}

void air_lattice_range(const WorldState& w, int lo[3], int hi[3]) {
  const DomainDef& d = w.scene.domain;
  const float s = w.scene.solver.particle_spacing;
  const int buffer = w.open.active ? static_cast<int>(std::ceil(w.open.depth / s - 1e-4f)) : 0;
  for (int a = 0; a < 3; ++a) {
    const int n = air_lattice_count(d.max[a] - d.min[a], s);
    lo[a] = d.is_wall(2 * a) ? 0 : -buffer;
    hi[a] = n + (d.is_wall(2 * a + 1) ? 0 : buffer);
  }
}

void fill_air(WorldState& w) {
  if (w.air < 0) return;
  const DomainDef& d = w.scene.domain;
  const float s = w.scene.solver.particle_spacing;
  int lo[3], hi[3];
  air_lattice_range(w, lo, hi);
  std::vector<Vec3> points;
  for (int k = lo[2]; k < hi[2]; ++k) {
    for (int j = lo[1]; j < hi[1]; ++j) {
      for (int i = lo[0]; i < hi[0]; ++i) {
        // The edges and corners beyond two or three open faces are filled
        // too (one face's buffer: buffer_face): left empty, the air next to
        // them missed part of its neighbours and a box open on four sides
        // stirred at 6 cm/s.
        const Vec3 x = air_lattice_point(d, s, i, j, k);
        if (!air_point_taken(w.colliders, x, s)) points.push_back(x);
      }
    }
  }
  if (!w.building_share) {
    add_air(w, points, {0, 0, 0});
    return;
  }
  // Every process finds every point (a point costs a distance to each
  // collider) and keeps its run; the ids follow the whole fill's.
  const std::size_t all = room_for(w, points.size(), "filling with air");
  const auto r = static_cast<std::size_t>(w.part->rank()), n = static_cast<std::size_t>(w.part->size());
  const std::size_t from = all * r / n, to = all * (r + 1) / n;
  const uint32_t first_id = w.next_id;
  w.next_id = first_id + static_cast<uint32_t>(from);
  w.alive_elsewhere = all - (to - from);
  add_air(w, std::span<const Vec3>(points).subspan(from, to - from), {0, 0, 0});
  w.next_id = first_id + static_cast<uint32_t>(all);
}

std::size_t add_air(WorldState& w, std::span<const Vec3> points, Vec3 v) {
  const std::size_t room = room_for(w, points.size(), "filling with air");
  if (room == 0) return 0;
  Particles& P = w.particles;
  const std::size_t first = P.size();
  P.resize(first + room);
  ParticleView V(w);
  const Mixture& mx = w.mixture;
  const auto air = static_cast<std::size_t>(w.air);
  const Mixture::Start& start = mx.start[air];
  const float T = w.scene.ambient.temperature;
  const float mass = w.scene.solver.particle_mass() * parcel_density_ratio(start, T, T);
  std::vector<float*> fraction;
  for (std::size_t k = 0; k < mx.fraction_count(); ++k) fraction.push_back(P.f32(mx.fraction(k)).data());
  for (std::size_t k = 0; k < room; ++k) {
    const std::size_t i = first + k;
    V.x[i] = points[k].x; V.y[i] = points[k].y; V.z[i] = points[k].z;
    V.vx[i] = v.x; V.vy[i] = v.y; V.vz[i] = v.z;
    V.m[i] = mass;
    V.rho[i] = mass * w.rest_number_density;
    V.p[i] = 0;
    V.T[i] = T;
    V.age[i] = 0;
    V.lifetime[i] = kAirLifetime;
    V.comp[i] = static_cast<uint8_t>(air);
    V.id[i] = w.next_id++;
    for (std::size_t f = 0; f < fraction.size(); ++f) fraction[f][i] = start.fractions[f];
    V.molar_mass[i] = start.molar_mass;
    V.loading[i] = 0;
    V.settling[i] = 0;
    V.visibility[i] = 1;
  }
  return room;
}

void clear_air_in(WorldState& w, const ShapeDef& shape) {
  if (w.air < 0) return;
  ParticleView P(w);
  const float s = w.scene.solver.particle_spacing;
  std::vector<uint8_t> keep(P.n, 1);
  bool any = false;
  for (uint32_t i = 0; i < P.n; ++i) {
    if (P.comp[i] == w.air && in_burst_volume(shape, {P.x[i], P.y[i], P.z[i]}, s)) {
      keep[i] = 0;
      any = true;
    }
  }
  if (any) w.particles.compact(keep);
}

void air_burst_points(const WorldState& w, const ShapeDef& shape, std::vector<Vec3>& out, std::vector<Vec3>& taken) {
  out.clear();
  taken.clear();
  const DomainDef& d = w.scene.domain;
  const float s = w.scene.solver.particle_spacing;
  // Only the lattice points within the shape's bounds, with a spacing and
  // more to spare (a disc reaches half a spacing past its radius).
  const Vec3 half = shape_half_extent(shape);
  int lo[3], hi[3];
  air_lattice_range(w, lo, hi);
  for (int a = 0; a < 3; ++a) {
    // Clamped as floats first: a shape far off must not overflow the int.
    const float first = static_cast<float>(lo[a]), last = static_cast<float>(hi[a]);
    const auto index = [&](float at) { return std::clamp((at - d.min[a]) / s, first, last); };
    lo[a] = static_cast<int>(std::floor(index(shape.center[a] - half[a] - 1.5f * s)));
    hi[a] = static_cast<int>(std::ceil(index(shape.center[a] + half[a] + 1.5f * s)));
  }
  for (int k = lo[2]; k < hi[2]; ++k) {
    for (int j = lo[1]; j < hi[1]; ++j) {
      for (int i = lo[0]; i < hi[0]; ++i) {
        const Vec3 x = air_lattice_point(d, s, i, j, k);
        if (!in_burst_volume(shape, x, s)) continue;
        (air_point_taken(w.colliders, x, s) ? taken : out).push_back(x);
      }
    }
  }
}

void update_air_mass(WorldState& w) {
  ParticleView P(w);
  const float m0 = w.scene.solver.particle_mass(), T0 = w.scene.ambient.temperature;
  std::vector<float*> aerosol;
  for (const Mixture::Aerosol& a : w.mixture.aerosols) aerosol.push_back(w.particles.f32(a.attr).data());
#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < P.n; ++i) {
    const float m = m0 / ambient_over_parcel_density(P.molar_mass[i], P.T[i], P.loading[i], T0);
    // The gas the particle's volume holds changes with its temperature; the
    // aerosol it carries does not, so its fraction of the new mass changes.
    const float keep = P.m[i] / m;
    for (float* x : aerosol) x[i] *= keep;
    P.m[i] = m;
  }
}

void turn_into_air(WorldState& w, uint32_t i) {
  const Mixture& mx = w.mixture;
  Particles& P = w.particles;
  if (!mx.aerosols.empty()) count_retired(w, aerosol_mass(w, i), false);
  for (const Mixture::Aerosol& a : mx.aerosols) P.f32(a.attr)[i] = 0;
  float gas = 0;
  for (const Mixture::Species& s : mx.species) gas += std::max(P.f32(s.attr)[i], 0.0f);
  const Mixture::Start& air = mx.start[static_cast<std::size_t>(w.air)];
  for (std::size_t k = 0; k < mx.species.size(); ++k) {
    float& y = P.f32(mx.species[k].attr)[i];
    y = gas > 1e-12f ? std::max(y, 0.0f) / gas : air.fractions[k];
  }
  const auto& c = P.core();
  P.u8(c.composition)[i] = static_cast<uint8_t>(w.air);
  P.f32(c.lifetime)[i] = kAirLifetime;
  P.f32(mx.settling)[i] = 0;
}

}  // namespace wisp
