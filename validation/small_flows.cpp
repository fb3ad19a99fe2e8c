// Small flows with exact answers (validation/experiments.h): a rigid
// rotation's vorticity, heat across two media, lone drops settling.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "validation/experiments.h"
#include "wisp/scene_load.h"
#include "wisp/world.h"

namespace wisp::validation {
namespace {

World world_of(const nlohmann::json& j) {
  auto s = parse_scene(j.dump());
  if (!s) throw std::runtime_error(s.error().text());
  auto c = compile_scene(std::move(*s));
  if (!c) throw std::runtime_error(c.error().text());
  return World(*c);
}

void advance(World& w, double t) {
  if (auto e = w.advance_to(t)) throw std::runtime_error(e->text());
}

}  // namespace

RigidRotation rigid_rotation(double omega) {
  World w = world_of(nlohmann::json::parse(R"({
    "name": "rigid rotation",
    "domain": {"min": [-1, -1, -1], "max": [1, 1, 1]},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "drag": 0, "turbulence": {"amplitude": 0}},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0, 0, 0], "size": [0.4, 0.4, 0.4]},
                  "lifetime": 100}]
  })"));
  Particles& P = w.edit_particles();
  const auto& c = P.core();
  for (std::size_t i = 0; i < P.size(); ++i) {
    const float x = P.f32(c.x)[i], y = P.f32(c.y)[i];
    P.f32(c.vx)[i] = static_cast<float>(-omega) * y;
    P.f32(c.vy)[i] = static_cast<float>(omega) * x;
    P.f32(c.vz)[i] = 0;
  }
  w.update();
  // Beyond a support from the free surface, where the sums have every neighbour.
  const float inner = 0.2f - w.scene().solver.support();
  RigidRotation r;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const float x = P.f32(c.x)[i], y = P.f32(c.y)[i], z = P.f32(c.z)[i];
    if (std::abs(x) > inner || std::abs(y) > inner || std::abs(z) > inner) continue;
    ++r.interior;
    const Vec3 o = w.vorticity(i);
    const double expected = 2 * omega;
    r.largest_error = std::max(r.largest_error, std::abs(o.z - expected) / expected);
    r.largest_cross = std::max(r.largest_cross, std::hypot(o.x, o.y) / expected);
  }
  return r;
}

CompositeSlabs composite_slabs(double a1, double a2, double seconds) {
  constexpr double T1 = 303.15, T2 = 293.15;
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "two slabs",
    "domain": {"min": [-0.4, 0, 0], "max": [0.4, 0.2, 0.2], "boundary": "closed"},
    "ambient": {"gravity": [0, 0, 0], "temperature": 293.15},
    "solver": {"particle_spacing": 0.02, "drag": 0, "turbulence": {"amplitude": 0}, "vorticity_confinement": 0,
               "cooling_rate": 0, "thermal_diffusivity": 0, "mixing_diffusivity": 0},
    "emitters": [
      {"mode": "burst", "composition": "fast", "lifetime": 100,
       "shape": {"type": "box", "center": [-0.2, 0.1, 0.1], "size": [0.4, 0.2, 0.2]}},
      {"mode": "burst", "composition": "slow", "lifetime": 100,
       "shape": {"type": "box", "center": [0.2, 0.1, 0.1], "size": [0.4, 0.2, 0.2]}}
    ]
  })");
  j["compositions"]["fast"] = {{"thermal_diffusivity", a1}, {"cooling_rate", 0}};
  j["compositions"]["slow"] = {{"thermal_diffusivity", a2}, {"cooling_rate", 0}};
  World w = world_of(j);
  // Both slabs are emitted at the ambient temperature, so their particles
  // weigh the same; then the left one is heated in place.
  Particles& P = w.edit_particles();
  const auto& c = P.core();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.f32(c.x)[i] < 0) P.f32(c.temperature)[i] = static_cast<float>(T1);
  }
  w.update();
  advance(w, seconds);
  CompositeSlabs r;
  const double e1 = std::sqrt(a1), e2 = std::sqrt(a2);
  r.interface_temperature = (e1 * T1 + e2 * T2) / (e1 + e2);
  r.profile.columns = {"x_m", "temperature_K", "theory_K"};
  const double Ts = r.interface_temperature;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double x = P.f32(c.x)[i];
    // Away from the far walls, which hold the heat in, and a support from the
    // side walls, where the sums lack neighbours: the one-dimensional problem.
    const float y = P.f32(c.y)[i], z = P.f32(c.z)[i];
    if (std::abs(x) > 0.3 || std::abs(y - 0.1f) > 0.04f || std::abs(z - 0.1f) > 0.04f) continue;
    const double expected = x < 0 ? Ts + (T1 - Ts) * std::erf(-x / (2 * std::sqrt(a1 * seconds)))
                                  : Ts + (T2 - Ts) * std::erf(x / (2 * std::sqrt(a2 * seconds)));
    const double T = P.f32(c.temperature)[i];
    r.largest_error = std::max(r.largest_error, std::abs(T - expected) / (T1 - T2));
    if (std::abs(y - 0.11f) < 0.005f && std::abs(z - 0.11f) < 0.005f) r.profile.rows.push_back({x, T, expected});
  }
  std::sort(r.profile.rows.begin(), r.profile.rows.end());
  return r;
}

std::vector<double> lone_drop_speeds(double diameter, double particle_density, double temperature,
                                     double pressure, const std::vector<double>& heights, double offset,
                                     double fall) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "lone drops",
    "solver": {"particle_spacing": 0.02, "buoyancy_scale": 0, "drag": 0, "cooling_rate": 0,
               "turbulence": {"amplitude": 0}, "vorticity_confinement": 0, "time_step": {"fixed": 0.05}},
    "output": {"fps": 10},
    "emitters": []
  })");
  double top = 0;
  for (double h : heights) top = std::max(top, h);
  j["ambient"] = {{"temperature", temperature}, {"pressure", pressure}};
  j["domain"] = {{"min", {offset - 1, offset, offset - 1}}, {"max", {offset + 1, offset + top + 1, offset + 1}}};
  j["compositions"]["drops"] = {{"temperature", temperature}, {"cooling_rate", 0}};
  j["compositions"]["drops"]["aerosol"] = {{"loading", 1e-6}, {"diameter", diameter}, {"density", particle_density}};
  // One drop per height, 0.1 m apart sideways: out of each other's reach.
  for (std::size_t k = 0; k < heights.size(); ++k) {
    j["emitters"].push_back({{"mode", "burst"}, {"composition", "drops"}, {"lifetime", 1e7},
                             {"shape", {{"type", "point"}, {"center", {offset + 0.1 * double(k) - 0.5,
                                                                       offset + heights[k], offset}}}}});
  }
  World w = world_of(j);
  if (w.particles().size() != heights.size()) throw std::runtime_error("lone drops: a drop was not emitted");
  // The time to fall `fall` metres at the speed the first step gives, in whole steps.
  advance(w, 0.05);
  const Particles& P = w.particles();
  const double first = P.f32(P.find("settling_speed"))[0];
  const double seconds = std::max(1.0, std::round(fall / first / 0.05)) * 0.05 + 0.05;
  advance(w, seconds);
  std::vector<double> speed(heights.size(), 0.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const auto k = static_cast<std::size_t>(std::lround((P.f32(P.core().x)[i] - offset + 0.5) / 0.1));
    if (k >= heights.size()) throw std::runtime_error("lone drops: a drop moved sideways");
    // Its start is the float nearest offset + height, as the emitter placed it.
    const double start = static_cast<float>(offset + heights[k]);
    speed[k] = (start - P.f32(P.core().y)[i]) / seconds;
  }
  return speed;
}

double wall_cooling(double seconds) {
  constexpr double T0 = 400, Tw = 250, h = 5, spacing = 0.02;
  World w = world_of(nlohmann::json::parse(R"({
    "name": "cold wall",
    "domain": {"min": [-0.3, -0.3, -0.3], "max": [0.3, 0.3, 0.3]},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "cooling_rate": 0, "thermal_diffusivity": 0, "mixing_diffusivity": 0,
               "drag": 0, "vorticity_confinement": 0, "turbulence": {"amplitude": 0}},
    "compositions": {"air": {"cooling_rate": 0, "thermal_diffusivity": 0}},
    "emitters": [{"mode": "burst", "shape": {"type": "point", "center": [0, 0.01, 0]}, "temperature": 400,
                  "lifetime": 100}],
    "colliders": [{"shape": {"type": "box", "center": [0, -0.1, 0], "size": [0.4, 0.2, 0.4]}, "material": "smooth",
                   "temperature": 250, "heat_transfer": 5}]
  })"));
  advance(w, seconds);
  const Particles& P = w.particles();
  // The gas it stands for: c_p of air at 300 K (Incropera & DeWitt, Table
  // A.4) and the ideal-gas density at its starting temperature.
  const double rho = 101325.0 * 0.028965 / (8.314462618 * T0);
  const double newton = Tw + (T0 - Tw) * std::exp(-h / (rho * 1007.0 * spacing) * seconds);
  return (P.f32(P.core().temperature)[0] - Tw) / (newton - Tw);
}

}  // namespace wisp::validation
