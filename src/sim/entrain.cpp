// Entrainment of the ambient air (Morton, Taylor & Turner 1956), for the
// compositions that set an entrainment coefficient alpha. The ambient air is
// not simulated: it is where the particles are not. A particle at the
// smoke's edge, whose kernel support is partly empty (empty share e = 1 -
// delta / delta_0), takes in air at
//   dm/dt = rho_a alpha |v - wind| A,  A = 2 e spacing^2
// (a particle on a flat edge has e = 1/2 and faces the air with one
// spacing^2). The air brings its momentum (the wind), its temperature and its
// composition, mixed in by mass, so momentum, heat and every species and
// aerosol are conserved by the mixing; only mass is added. A particle whose
// mass has grown to twice what its gas would weigh at the particle spacing
// stands for two particles' volume and splits in two: the smoke's volume
// grows with what it entrains, and a plume widens with height. A particle
// diluted a hundredfold, both in what it carries that is not air and in its
// buoyancy, is ambient air to within the model and takes in no more: that
// keeps a turbulent edge from splitting without end into particles of air.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.h"
#include "wisp/gas.h"
#include "sim/emitter_shapes.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

// The mass particle i's gas would have at the particle spacing: its share of
// rest_density spacing^3, as at emission.
float nominal_mass(const WorldState& w, const ParticleView& P, uint32_t i) {
  const float s = w.scene.solver.particle_spacing;
  const float ratio = ambient_over_parcel_density(P.molar_mass[i], P.T[i], P.loading[i], w.scene.ambient.temperature);
  return w.scene.solver.rest_density * s * s * s / ratio;
}

constexpr float kDiluted = 0.01f;  // a hundredfold

}  // namespace

void entrain(WorldState& w, double dt_d) {
  const Mixture& mx = w.mixture;
  if (!mx.entrains) return;
  ParticleView P(w);
  const auto dt = static_cast<float>(dt_d);
  const float s = w.scene.solver.particle_spacing, delta0 = w.rest_number_density;
  const float air_mass_rate = w.scene.solver.rest_density * 2.0f * s * s;  // rho_a times the area per unit e
  const Vec3 wind = w.scene.ambient.wind;
  const float Ta = w.scene.ambient.temperature;
  std::vector<float*> X;
  for (std::size_t k = 0; k < mx.fraction_count(); ++k) X.push_back(w.particles.f32(mx.fraction(k)).data());
  const auto air = static_cast<std::size_t>(mx.air);
#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < P.n; ++i) {
    const Mixture::Start& st = mx.start[P.comp[i]];
    const float alpha = st.entrainment;
    if (alpha <= 0) continue;
    const float not_air = 1.0f - X[air][i];
    const float anomaly = std::abs(1.0f - ambient_over_parcel_density(P.molar_mass[i], P.T[i], P.loading[i], Ta));
    if (not_air <= kDiluted * st.not_air && anomaly <= kDiluted * st.anomaly) continue;
    const float empty = std::clamp(1.0f - 1.0f / (P.inv_delta[i] * delta0), 0.0f, 1.0f);
    const Vec3 rel{P.vx[i] - wind.x, P.vy[i] - wind.y, P.vz[i] - wind.z};
    const float dm = air_mass_rate * alpha * empty * length(rel) * dt;
    if (!(dm > 0)) continue;
    const float f = dm / P.m[i], keep = 1.0f / (1.0f + f);
    P.vx[i] = (P.vx[i] + f * wind.x) * keep;
    P.vy[i] = (P.vy[i] + f * wind.y) * keep;
    P.vz[i] = (P.vz[i] + f * wind.z) * keep;
    P.T[i] = (P.T[i] + f * Ta) * keep;
    for (std::size_t k = 0; k < X.size(); ++k) X[k][i] = (X[k][i] + (k == air ? f : 0.0f)) * keep;
    P.m[i] += dm;
  }
  update_mixture_state(w, 0, P.n);
}

void split_grown(WorldState& w) {
  if (!w.mixture.entrains) return;
  std::vector<uint32_t> grown;
  {
    ParticleView P(w);
    for (uint32_t i = 0; i < P.n; ++i) {
      if (P.m[i] >= 2.0f * nominal_mass(w, P, i)) grown.push_back(i);
    }
  }
  // Spread over processes, the children take their ids in the order one
  // process would give them: the processes in order, each's in order.
  uint32_t next_id = w.next_id;
  if (w.part && !w.replicated_all) {
    const uint64_t mine = grown.size(), before = w.part->prefix(mine);
    const uint64_t fits = room_for(w, w.part->sum(mine), "splitting of particles that entrained air");
    const uint64_t kept = before >= fits ? 0 : std::min(mine, fits - before);
    grown.resize(kept);
    next_id += static_cast<uint32_t>(std::min(before, fits));
    w.next_id += static_cast<uint32_t>(fits);
    w.alive_elsewhere += fits - kept;
  } else {
    grown.resize(room_for(w, grown.size(), "splitting of particles that entrained air"));
    w.next_id += static_cast<uint32_t>(grown.size());
  }
  if (grown.empty()) return;
  const auto first = static_cast<uint32_t>(w.particles.size());
  w.particles.append_copies(grown);
  ParticleView P(w);
  const float quarter = 0.25f * w.scene.solver.particle_spacing;
  for (std::size_t k = 0; k < grown.size(); ++k) {
    const uint32_t i = grown[k], j = first + static_cast<uint32_t>(k);
    // The two halves stand a half spacing apart about the old centre (mass
    // and momentum unchanged), in a direction that depends only on the
    // particle and the step; the pressure then spaces them.
    Pcg32 rng(P.id[i], w.steps);
    Vec3 u = sample_ball(1.0f, rng);
    const float l = length(u);
    u = l > 1e-3f ? u * (quarter / l) : Vec3{quarter, 0, 0};
    P.m[i] *= 0.5f;
    P.m[j] = P.m[i];
    P.x[j] = P.x[i] - u.x; P.y[j] = P.y[i] - u.y; P.z[j] = P.z[i] - u.z;
    P.x[i] += u.x; P.y[i] += u.y; P.z[i] += u.z;
    P.id[j] = next_id++;
  }
}

}  // namespace wisp
