// stats.jsonl: one JSON object per frame. Sums run serially in double, in
// particle order, so they are the same for any thread count.
#include <algorithm>
#include <limits>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "wisp/io.h"

namespace wisp {

FrameStats measure(const Particles& P, const SceneDef& scene) {
  FrameStats s;
  const auto& c = P.core();
  const auto x = P.f32(c.x), y = P.f32(c.y), z = P.f32(c.z);
  const auto vx = P.f32(c.vx), vy = P.f32(c.vy), vz = P.f32(c.vz);
  const auto T = P.f32(c.temperature);
  const auto comp = P.u8(c.composition);
  const std::size_t n = P.size();
  // Particles made by a World carry their masses; a bare table has the solver's one.
  std::vector<float> uniform;
  std::span<const float> mass;
  if (P.find("mass") < P.attributes().size()) {
    mass = P.f32(P.find("mass"));
  } else {
    uniform.assign(n, scene.solver.particle_mass());
    mass = uniform;
  }
  s.particles = n;
  std::vector<std::size_t> counts(scene.compositions.size(), 0);
  // In air mode the smoke's figures leave the air out; the air has its own.
  const int air = scene.air_composition();
  double ke = 0, cx = 0, cy = 0, cz = 0, tsum = 0;
  double tmin = std::numeric_limits<double>::max(), tmax = std::numeric_limits<double>::lowest();
  std::size_t smoke = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = 0.5 * mass[i] * (double(vx[i]) * vx[i] + double(vy[i]) * vy[i] + double(vz[i]) * vz[i]);
    if (comp[i] < counts.size()) ++counts[comp[i]];
    s.mass += mass[i];
    if (comp[i] == air) {
      s.air_kinetic_energy += e;
      continue;
    }
    ++smoke;
    ke += e;
    cx += x[i]; cy += y[i]; cz += z[i];
    tsum += T[i];
    tmin = std::min<double>(tmin, T[i]);
    tmax = std::max<double>(tmax, T[i]);
  }
  for (const CompositionDef& cd : scene.compositions) {
    const AttrId a = P.find("aerosol_" + cd.name);
    if (a >= P.attributes().size()) continue;
    const auto f = P.f32(a);
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += double(mass[i]) * f[i];
    s.aerosol_mass.emplace_back(cd.name, sum);
  }
  s.kinetic_energy = ke;
  s.air = air >= 0;
  if (smoke > 0) {
    const auto dn = static_cast<double>(smoke);
    s.centroid[0] = cx / dn; s.centroid[1] = cy / dn; s.centroid[2] = cz / dn;
    s.t_min = tmin; s.t_mean = tsum / dn; s.t_max = tmax;
  } else {
    s.t_min = s.t_mean = s.t_max = scene.ambient.temperature;
  }
  for (std::size_t k = 0; k < counts.size(); ++k) s.by_composition.emplace_back(scene.compositions[k].name, counts[k]);
  return s;
}

std::string stats_json_line(const FrameStats& s) {
  nlohmann::ordered_json j;
  j["frame"] = s.frame;
  j["time"] = s.time;
  j["particles"] = s.particles;
  j["steps"] = s.steps;
  j["dt"] = s.dt;
  j["kinetic_energy"] = s.kinetic_energy;
  j["centroid"] = {s.centroid[0], s.centroid[1], s.centroid[2]};
  j["temperature"] = {{"min", s.t_min}, {"mean", s.t_mean}, {"max", s.t_max}};
  nlohmann::ordered_json by = nlohmann::ordered_json::object();
  for (const auto& [name, count] : s.by_composition) by[name] = count;
  j["by_composition"] = by;
  j["mass"] = s.mass;
  nlohmann::ordered_json am = nlohmann::ordered_json::object();
  for (const auto& [name, kg] : s.aerosol_mass) am[name] = kg;
  j["aerosol_mass"] = am;
  j["aerosol"] = {{"emitted", s.aerosol.emitted}, {"airborne", s.aerosol.airborne},
                  {"deposited", s.aerosol.deposited}, {"filtered", s.aerosol.filtered},
                  {"retired", s.aerosol.retired}};
  if (!s.colliders.empty()) {
    nlohmann::ordered_json cols = nlohmann::ordered_json::array();
    for (const ColliderTake& c : s.colliders) cols.push_back({{"deposited", c.deposited}, {"filtered", c.filtered}});
    j["colliders"] = cols;
    j["collision_tests"] = {{"made", s.culling.tests}, {"unculled", s.culling.unculled}};
  }
  j["wall_seconds"] = s.wall_seconds;
  if (s.dfsph_iterations >= 0) j["dfsph_iterations"] = s.dfsph_iterations;
  if (s.dfsph_divergence_iterations >= 0) {
    j["dfsph_divergence_iterations"] = s.dfsph_divergence_iterations;
    j["dfsph_density_iterations"] = s.dfsph_density_iterations;
    j["dfsph_density_error"] = s.dfsph_density_error;
  }
  if (s.air) {
    std::size_t count = 0;
    for (const auto& [name, n] : s.by_composition) {
      if (name == kAirComposition) count = n;
    }
    j["air"] = {{"particles", count}, {"kinetic_energy", s.air_kinetic_energy}};
  }
  return j.dump();
}

}  // namespace wisp
