// stats.jsonl: one JSON object per frame. Its sums are exact
// (io/frame_sums.h), so they are the same for any thread or process count.
#include <algorithm>
#include <limits>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/frame_sums.h"
#include "wisp/io.h"

namespace wisp {

FrameSums frame_sums(const Particles& P, const SceneDef& scene) {
  FrameSums s;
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
  std::vector<std::span<const float>> aerosol;
  for (const CompositionDef& cd : scene.compositions) {
    const AttrId a = P.find("aerosol_" + cd.name);
    if (a >= P.attributes().size()) continue;
    s.aerosol_names.push_back(cd.name);
    aerosol.push_back(P.f32(a));
  }
  s.aerosol.resize(aerosol.size());
  s.particles = n;
  s.by_composition.assign(scene.compositions.size(), 0);
  // In air mode the smoke's figures leave the air out; the air has its own.
  const int air = scene.air_composition();
  for (std::size_t i = 0; i < n; ++i) {
    const double e = 0.5 * mass[i] * (double(vx[i]) * vx[i] + double(vy[i]) * vy[i] + double(vz[i]) * vz[i]);
    if (comp[i] < s.by_composition.size()) ++s.by_composition[comp[i]];
    s.mass.add(mass[i]);
    // As the world's ledger weighs a particle's aerosol (sim/deposits.cpp).
    float carried = 0;
    for (std::size_t a = 0; a < aerosol.size(); ++a) {
      s.aerosol[a].add(double(mass[i]) * aerosol[a][i]);
      carried += aerosol[a][i];
    }
    s.airborne.add(mass[i] * carried);
    if (comp[i] == air) {
      s.air_kinetic.add(e);
      continue;
    }
    ++s.smoke;
    s.kinetic.add(e);
    s.x.add(x[i]); s.y.add(y[i]); s.z.add(z[i]);
    s.temperature.add(T[i]);
    s.t_min = std::min<double>(s.t_min, T[i]);
    s.t_max = std::max<double>(s.t_max, T[i]);
  }
  return s;
}

FrameStats frame_figures(const FrameSums& sums, const SceneDef& scene) {
  FrameStats s;
  s.particles = sums.particles;
  s.mass = sums.mass.value();
  for (std::size_t a = 0; a < sums.aerosol.size(); ++a) {
    s.aerosol_mass.emplace_back(sums.aerosol_names[a], sums.aerosol[a].value());
  }
  s.aerosol.airborne = sums.airborne.value();
  s.kinetic_energy = sums.kinetic.value();
  s.air = scene.air_composition() >= 0;
  s.air_kinetic_energy = sums.air_kinetic.value();
  if (sums.smoke > 0) {
    const auto dn = static_cast<double>(sums.smoke);
    s.centroid[0] = sums.x.value() / dn; s.centroid[1] = sums.y.value() / dn; s.centroid[2] = sums.z.value() / dn;
    s.t_min = sums.t_min; s.t_mean = sums.temperature.value() / dn; s.t_max = sums.t_max;
  } else {
    s.t_min = s.t_mean = s.t_max = scene.ambient.temperature;
  }
  for (std::size_t k = 0; k < sums.by_composition.size() && k < scene.compositions.size(); ++k) {
    s.by_composition.emplace_back(scene.compositions[k].name, sums.by_composition[k]);
  }
  return s;
}

FrameStats measure(const Particles& P, const SceneDef& scene) { return frame_figures(frame_sums(P, scene), scene); }

std::vector<uint64_t> FrameSums::words() const {
  std::vector<uint64_t> out{particles, smoke};
  out.insert(out.end(), by_composition.begin(), by_composition.end());
  auto put = [&out](const WideSum& w) {
    uint64_t l[WideSum::kLimbs];
    w.to_limbs(l);
    out.insert(out.end(), l, l + WideSum::kLimbs);
  };
  for (const WideSum* w : {&mass, &kinetic, &air_kinetic, &x, &y, &z, &temperature, &airborne}) put(*w);
  for (const WideSum& w : aerosol) put(w);
  return out;
}

void FrameSums::set_words(const std::vector<uint64_t>& words) {
  const uint64_t* p = words.data();
  particles = *p++;
  smoke = *p++;
  for (uint64_t& c : by_composition) c = *p++;
  auto take = [&p](WideSum& w) {
    w = WideSum::from_limbs(p);
    p += WideSum::kLimbs;
  };
  for (WideSum* w : {&mass, &kinetic, &air_kinetic, &x, &y, &z, &temperature, &airborne}) take(*w);
  for (WideSum& w : aerosol) take(w);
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
