#include "sim/air_band.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/air.h"
#include "sim/deposits.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

// Squared distance (spacings^2) of a point no smoke is near.
constexpr float kFar = 1e12f;
// Air this much warmer or colder than the ambient is buoyant enough to
// matter (0.5 K: 1.7 cm/s^2 at 293 K), and air whose molar mass is off the
// ambient's by this fraction (from the smoke's gas) is as buoyant.
constexpr float kDisturbedKelvin = 0.5f;
constexpr float kDisturbedMolarMass = 1.7e-3f;
// Aerosol, as a fraction of the most any composition starts with, that
// makes air smoke: less is not seen, and counting every trace the exchange
// spreads would grow the band by a neighbourhood each step.
constexpr float kDisturbedLoading = 1e-3f;
// Inside the band, an empty lattice point is filled only where no particle
// is this close (spacings): a void the band has just reached (round a
// burst). Air that flows leaves gaps of three quarters of a spacing often
// enough that filling them there was a source of air, which pushed the
// band's air out at ten times the emitter's rate.
constexpr float kVoidRadius = 1.5f;
// The buffer's air moves as the air next to it does, not by its own
// pressure, so where that flow converges it crowds (to a third over its
// rest density where the band's edge met the plume's outflow), and the air
// inside next to it is compressed as much: air of the buffer more than this
// over its rest density (as the last step found it) is removed, and the
// gap filled from the lattice.
constexpr float kCrowded = 0.03f;

float width2(const AirBand& b, float s) { return (b.width / s) * (b.width / s); }
// Air is kept to a spacing past the buffer, so that air at the band's edge
// is not removed and refilled as the smoke's distance from it flickers.
float keep2(const AirBand& b, float s) { const float r = (b.width + b.depth) / s + 1.0f; return r * r; }
float fill2(const AirBand& b, float s) { const float r = (b.width + b.depth) / s; return r * r; }

bool is_disturbed(const WorldState& w, const ParticleView& P, uint32_t i) {
  if (P.comp[i] != w.air) return true;
  const AirBand& b = w.band;
  return std::abs(P.T[i] - w.scene.ambient.temperature) > kDisturbedKelvin ||
         std::abs(P.molar_mass[i] - b.ambient_molar_mass) > kDisturbedMolarMass * b.ambient_molar_mass ||
         P.loading[i] > b.disturbed_loading;
}

// The lattice point whose cell holds x, clamped to the lattice.
std::size_t point_of(const WorldState& w, float x, float y, float z) {
  const AirBand& b = w.band;
  const DomainDef& d = w.scene.domain;
  const float inv = 1.0f / w.scene.solver.particle_spacing;
  const float at[3] = {x, y, z};
  int c[3];
  for (int a = 0; a < 3; ++a) {
    // Clamped as a float first: a position far off must not overflow the int.
    const float f = std::floor((at[a] - d.min[a]) * inv) - static_cast<float>(b.lo[a]);
    c[a] = static_cast<int>(std::clamp(f, 0.0f, static_cast<float>(b.dims[a] - 1)));
  }
  return (static_cast<std::size_t>(c[2]) * b.dims[1] + c[1]) * b.dims[0] + c[0];
}

Vec3 point_at(const WorldState& w, int i, int j, int k) {
  const AirBand& b = w.band;
  return air_lattice_point(w.scene.domain, w.scene.solver.particle_spacing, b.lo[0] + i, b.lo[1] + j, b.lo[2] + k);
}

// Marks the lattice points round an emitter that is emitting or about to,
// so that the air its first particles enter is there.
void mark_emitters(WorldState& w) {
  const SolverDef& sv = w.scene.solver;
  const double lead = 2.0 * std::max(sv.time_step.max, sv.time_step.fixed);
  const float s = sv.particle_spacing;
  AirBand& b = w.band;
  for (const EmitterDef& e : w.scene.emitters) {
    const bool continuous = e.mode == EmitMode::continuous;
    if (w.time + lead < e.start) continue;
    if (continuous ? (e.rate <= 0 || w.time >= e.stop) : w.time > e.start) continue;
    const ShapeDef& sh = e.shape;
    float r = 0;
    switch (sh.type) {
      case ShapeType::sphere: case ShapeType::disc: r = sh.radius; break;
      case ShapeType::box: r = 0.5f * length(sh.size); break;
      default: break;
    }
    const int reach = static_cast<int>(std::ceil(r / s)) + 1;
    const std::size_t c = point_of(w, sh.center.x, sh.center.y, sh.center.z);
    const int ci = static_cast<int>(c % b.dims[0]), cj = static_cast<int>((c / b.dims[0]) % b.dims[1]),
              ck = static_cast<int>(c / (static_cast<std::size_t>(b.dims[0]) * b.dims[1]));
    for (int k = std::max(0, ck - reach); k <= std::min(b.dims[2] - 1, ck + reach); ++k) {
      for (int j = std::max(0, cj - reach); j <= std::min(b.dims[1] - 1, cj + reach); ++j) {
        for (int i = std::max(0, ci - reach); i <= std::min(b.dims[0] - 1, ci + reach); ++i) {
          if (length(point_at(w, i, j, k) - sh.center) > r + 0.5f * s) continue;
          b.dist2[(static_cast<std::size_t>(k) * b.dims[1] + j) * b.dims[0] + i] = 0;
        }
      }
    }
  }
}

// Each lattice point's squared distance from the smoke, as the air goes:
// round the colliders, not through them (air beyond a thin plate is not
// near the smoke under it). A shortest path over the lattice's steps to its
// 26 neighbours, in tenths of a spacing (10, 14, 17: a face, an edge, a
// corner), found by Dial's bucketed Dijkstra out to the distance the band
// keeps air at.
void measure(WorldState& w) {
  AirBand& b = w.band;
  std::fill(b.dist2.begin(), b.dist2.end(), kFar);
  ParticleView P(w);
  for (uint32_t i = 0; i < P.n; ++i) {
    if (is_disturbed(w, P, i)) b.dist2[point_of(w, P.x[i], P.y[i], P.z[i])] = 0;
  }
  mark_emitters(w);
  const int reach = static_cast<int>(std::ceil(10.0f * std::sqrt(keep2(b, w.scene.solver.particle_spacing)))) + 1;
  constexpr uint16_t kUnreached = 0xffff;
  b.steps.assign(b.dist2.size(), kUnreached);
  b.buckets.resize(static_cast<std::size_t>(reach) + 1);
  for (auto& q : b.buckets) q.clear();
  for (std::size_t c = 0; c < b.dist2.size(); ++c) {
    if (b.dist2[c] == 0) {
      b.steps[c] = 0;
      b.buckets[0].push_back(static_cast<uint32_t>(c));
    }
  }
  const std::size_t nx = static_cast<std::size_t>(b.dims[0]), nxy = nx * static_cast<std::size_t>(b.dims[1]);
  for (int d = 0; d <= reach; ++d) {
    for (std::size_t q = 0; q < b.buckets[static_cast<std::size_t>(d)].size(); ++q) {
      const uint32_t c = b.buckets[static_cast<std::size_t>(d)][q];
      if (b.steps[c] != d) continue;  // reached more closely since
      const int i = static_cast<int>(c % nx), j = static_cast<int>((c / nx) % b.dims[1]),
                k = static_cast<int>(c / nxy);
      for (int dk = -1; dk <= 1; ++dk) {
        for (int dj = -1; dj <= 1; ++dj) {
          for (int di = -1; di <= 1; ++di) {
            const int ni = i + di, nj = j + dj, nk = k + dk;
            if (ni < 0 || nj < 0 || nk < 0 || ni >= b.dims[0] || nj >= b.dims[1] || nk >= b.dims[2]) continue;
            const int axes = (di != 0) + (dj != 0) + (dk != 0);
            if (axes == 0) continue;
            const std::size_t n = static_cast<std::size_t>(nk) * nxy + static_cast<std::size_t>(nj) * nx +
                                  static_cast<std::size_t>(ni);
            if (b.taken[n]) continue;
            const int nd = d + (axes == 1 ? 10 : axes == 2 ? 14 : 17);
            if (nd > reach || nd >= b.steps[n]) continue;
            b.steps[n] = static_cast<uint16_t>(nd);
            b.buckets[static_cast<std::size_t>(nd)].push_back(static_cast<uint32_t>(n));
          }
        }
      }
    }
  }
  for (std::size_t c = 0; c < b.dist2.size(); ++c) {
    if (b.steps[c] == kUnreached) continue;
    const float d = 0.1f * static_cast<float>(b.steps[c]);
    b.dist2[c] = d * d;
  }
}

// Removes the air beyond the band, and the buffer's air that is crowded.
void remove_far_air(WorldState& w) {
  AirBand& b = w.band;
  ParticleView P(w);
  const float s = w.scene.solver.particle_spacing;
  const float far2 = keep2(b, s), band2 = width2(b, s);
  const float crowded = (1.0f + kCrowded) * w.rest_number_density;
  b.keep.assign(P.n, 1);
  bool any = false;
  for (uint32_t i = 0; i < P.n; ++i) {
    const float d2 = b.dist2[point_of(w, P.x[i], P.y[i], P.z[i])];
    if (d2 <= band2 || is_disturbed(w, P, i)) continue;
    if (d2 <= far2 && P.rho[i] <= crowded * P.m[i]) continue;
    b.keep[i] = 0;
    any = true;
    // What trace of aerosol it holds leaves the simulation with it.
    if (!w.mixture.aerosols.empty()) count_retired(w, aerosol_mass(w, i), true);
  }
  if (any) w.particles.compact(b.keep);
}

// What the domain's walls add to the number density at x in air mode
// (physics/lattice_walls.h; the boundary stage's own sum, sim/boundary.cpp).
float wall_density(const WorldState& w, Vec3 x) {
  const DomainDef& d = w.scene.domain;
  float lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = d.wall_lo(a);
    hi[a] = d.is_wall(2 * a + 1) ? air_lattice_end(d, w.scene.solver.particle_spacing, a)
                                 : std::numeric_limits<float>::infinity();
  }
  const float at[3] = {x.x, x.y, x.z};
  return w.lattice_walls.share_at(lo, hi, at).density;
}

// Fills the band's empty lattice points with still ambient air: in the
// buffer, each point where one more particle would leave the air there no
// denser than at rest; inside the band, only voids (kVoidRadius).
void fill_band(WorldState& w) {
  AirBand& b = w.band;
  ParticleView P(w);
  const float s = w.scene.solver.particle_spacing;
  const CubicSpline K = w.kernel;
  const std::size_t points = b.dist2.size();
  // The particles by lattice cell (a counting sort).
  b.cell_start.assign(points + 1, 0);
  b.cell_order.resize(P.n);
  b.cell.resize(P.n);
  for (uint32_t i = 0; i < P.n; ++i) {
    b.cell[i] = static_cast<uint32_t>(point_of(w, P.x[i], P.y[i], P.z[i]));
    ++b.cell_start[b.cell[i] + 1];
  }
  for (std::size_t c = 0; c < points; ++c) b.cell_start[c + 1] += b.cell_start[c];
  b.next.assign(b.cell_start.begin(), b.cell_start.end() - 1);
  for (uint32_t i = 0; i < P.n; ++i) b.cell_order[b.next[b.cell[i]]++] = i;
  b.filled.assign(points, 0);
  const float void2 = kVoidRadius * kVoidRadius * s * s;
  const float inside2 = fill2(b, s), band2 = width2(b, s);
  const int reach = static_cast<int>(std::ceil(K.support / s));
  const float room = w.rest_number_density - K.w(0);  // what the others may add to a new particle's sum
  std::vector<Vec3>& fill = b.fill;
  fill.clear();
  for (int k = 0; k < b.dims[2]; ++k) {
    for (int j = 0; j < b.dims[1]; ++j) {
      for (int i = 0; i < b.dims[0]; ++i) {
        const std::size_t c = (static_cast<std::size_t>(k) * b.dims[1] + j) * b.dims[0] + i;
        if (b.dist2[c] > inside2 || b.cell_start[c + 1] > b.cell_start[c]) continue;
        const Vec3 x = point_at(w, i, j, k);
        const bool buffer = b.dist2[c] > band2;
        const int r = buffer ? reach : 1;
        // The buffer's number density at x (the domain's walls standing in
        // for the lattice beyond them, as they do for the particles), or
        // inside the band whether any particle is near.
        float sum = buffer ? wall_density(w, x) : 0.0f;
        const bool near_solid = band_near_solid(w, x);
        for (int dk = std::max(0, k - r); dk <= std::min(b.dims[2] - 1, k + r); ++dk) {
          for (int dj = std::max(0, j - r); dj <= std::min(b.dims[1] - 1, j + r); ++dj) {
            const std::size_t row = (static_cast<std::size_t>(dk) * b.dims[1] + dj) * b.dims[0];
            const int i0 = std::max(0, i - r), i1 = std::min(b.dims[0] - 1, i + r);
            for (uint32_t q = b.cell_start[row + static_cast<std::size_t>(i0)];
                 q < b.cell_start[row + static_cast<std::size_t>(i1) + 1]; ++q) {
              const uint32_t p = b.cell_order[q];
              const float dx = P.x[p] - x.x, dy = P.y[p] - x.y, dz = P.z[p] - x.z;
              const float r2 = dx * dx + dy * dy + dz * dz;
              // Air beyond a thin plate does not fill this side of it.
              if (r2 >= (buffer ? K.support2 : void2) || (near_solid && !band_sees(w, x, {P.x[p], P.y[p], P.z[p]}))) {
                continue;
              }
              sum += buffer ? K.w(std::sqrt(r2)) : room + 1;
            }
            // The points this pass has filled already count as particles.
            for (int di = i0; di <= i1 && buffer; ++di) {
              if (!b.filled[row + static_cast<std::size_t>(di)]) continue;
              sum += K.w(length(point_at(w, di, dj, dk) - x));
            }
          }
        }
        if (sum > room) continue;
        if (b.taken[c]) continue;
        b.filled[c] = 1;
        fill.push_back(x);
      }
    }
  }
  if (!fill.empty()) add_air(w, fill, {0, 0, 0});
}

// The points within a kernel support of a taken one, along each axis in
// turn (a box about each, which holds the support's ball).
void mark_near_taken(WorldState& w) {
  AirBand& b = w.band;
  const int reach = static_cast<int>(std::ceil(w.kernel.support / w.scene.solver.particle_spacing)) + 1;
  b.near_taken = b.taken;
  std::vector<uint8_t> line;
  const std::size_t stride[3] = {1, static_cast<std::size_t>(b.dims[0]),
                                 static_cast<std::size_t>(b.dims[0]) * b.dims[1]};
  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, v = (a + 2) % 3, n = b.dims[a];
    line.resize(static_cast<std::size_t>(n));
    for (int iv = 0; iv < b.dims[v]; ++iv) {
      for (int iu = 0; iu < b.dims[u]; ++iu) {
        const std::size_t base = static_cast<std::size_t>(iu) * stride[u] + static_cast<std::size_t>(iv) * stride[v];
        for (int q = 0; q < n; ++q) line[static_cast<std::size_t>(q)] = b.near_taken[base + static_cast<std::size_t>(q) * stride[a]];
        for (int q = 0; q < n; ++q) {
          uint8_t any = 0;
          for (int r = std::max(0, q - reach); r <= std::min(n - 1, q + reach) && !any; ++r) any = line[static_cast<std::size_t>(r)];
          b.near_taken[base + static_cast<std::size_t>(q) * stride[a]] = any;
        }
      }
    }
  }
}

}  // namespace

void start_air_band(WorldState& w) {
  AirBand& b = w.band;
  if (!b.active) return;
  const SceneDef& sc = w.scene;
  b.width = sc.ambient.air_band;
  b.depth = w.open.depth;
  int lo[3], hi[3];
  air_lattice_range(w, lo, hi);
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = lo[a];
    b.dims[a] = hi[a] - lo[a];
  }
  const std::size_t points = static_cast<std::size_t>(b.dims[0]) * b.dims[1] * b.dims[2];
  b.dist2.assign(points, kFar);
  b.taken.assign(points, 0);
  const int64_t count = static_cast<int64_t>(points);
#pragma omp parallel for schedule(dynamic, 1024)
  for (int64_t c = 0; c < count; ++c) {
    const auto u = static_cast<std::size_t>(c);
    const int i = static_cast<int>(u % b.dims[0]), j = static_cast<int>((u / b.dims[0]) % b.dims[1]),
              k = static_cast<int>(u / (static_cast<std::size_t>(b.dims[0]) * b.dims[1]));
    b.taken[u] = air_point_taken(w.colliders, point_at(w, i, j, k), sc.solver.particle_spacing) ? 1 : 0;
  }
  mark_near_taken(w);
  b.ambient_molar_mass = w.mixture.start[static_cast<std::size_t>(w.air)].molar_mass;
  float most = 0;
  for (const CompositionDef& c : sc.compositions) most = std::max(most, c.aerosol.loading);
  b.disturbed_loading = kDisturbedLoading * most;
  follow_smoke(w);
}

void follow_smoke(WorldState& w) {
  if (!w.band.active) return;
  measure(w);
  remove_far_air(w);
  fill_band(w);
}

bool band_near_solid(const WorldState& w, Vec3 a) { return w.band.near_taken[point_of(w, a.x, a.y, a.z)] != 0; }

bool band_sees(const WorldState& w, Vec3 a, Vec3 b) {
  if (!band_near_solid(w, a)) return true;
  // The solid round a taken point reaches half a spacing past it on each
  // side, so points a quarter of a pair's distance (at most 3/4 of a
  // spacing) apart cannot step over it.
  for (const float t : {0.25f, 0.5f, 0.75f}) {
    const Vec3 x = a + (b - a) * t;
    if (w.band.taken[point_of(w, x.x, x.y, x.z)]) return false;
  }
  return true;
}

bool in_band_buffer(const WorldState& w, Vec3 x) {
  const AirBand& b = w.band;
  return b.active && b.dist2[point_of(w, x.x, x.y, x.z)] > width2(b, w.scene.solver.particle_spacing);
}

}  // namespace wisp
