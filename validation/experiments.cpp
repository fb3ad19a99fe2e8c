#include "validation/experiments.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "wisp/scene_load.h"
#include "wisp/world.h"

namespace wisp::validation {
namespace {

// The times an experiment samples at: from, from + every, ... up to `to`,
// summed step by step as the experiments' figures were first made.
std::vector<double> sample_times(double from, double to, double every) {
  std::vector<double> out;
  const auto n = static_cast<std::size_t>((to - from) / every) + 2;
  double t = from;
  for (std::size_t k = 0; k < n; ++k, t += every) {
    if (t <= to + 1e-9) out.push_back(t);
  }
  return out;
}

constexpr double kMolarMassAir = 0.028965;  // kg/mol (physics.md)

std::span<const float> column(const Particles& P, const char* name) {
  const AttrId a = P.find(name);
  if (a >= P.attributes().size()) throw std::runtime_error(std::string("no particle attribute ") + name);
  return P.f32(a);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// Whether particle i is what the experiment follows: in air mode the air
// particles are the ambient, not the released fluid.
struct Released {
  std::span<const uint8_t> composition;
  int air = -1;
  Released(const Particles& P, const SceneDef& scene)
      : composition(P.u8(P.core().composition)), air(scene.air_composition()) {}
  bool operator()(std::size_t i) const { return composition[i] != air; }
};

// Least-squares line y = a + b x.
struct Line {
  double a = 0, b = 0;
};
Line fit(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  if (x.size() < 2) return {};
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i]; sy += y[i]; sxx += x[i] * x[i]; sxy += x[i] * y[i];
  }
  const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {(sy - b * sx) / n, b};
}

void advance(World& w, double t) {
  if (auto e = w.advance_to(t)) throw std::runtime_error(e->text());
}

SceneDef scene_from_json(const nlohmann::json& j) {
  auto s = parse_scene(j.dump());
  if (!s) throw std::runtime_error(s.error().text());
  return *s;
}

std::shared_ptr<const CompiledScene> compiled(SceneDef scene) {
  auto s = compile_scene(std::move(scene));
  if (!s) throw std::runtime_error(s.error().text());
  return *s;
}

}  // namespace

double settling_theory(double d, double rho_s) {
  // Air at 293.15 K and 1 atm: Sutherland's viscosity and Hinds's 66 nm.
  const double T = 293.15, mu = 1.458e-6 * T * std::sqrt(T) / (T + 110.4), lambda = 66e-9, g = 9.81;
  const double rho_a = 101325 * kMolarMassAir / (8.314462618 * T);
  const double kn = 2 * lambda / d;
  const double stokes = (rho_s - rho_a) * g * d * d * (1 + kn * (1.257 + 0.4 * std::exp(-1.1 / kn))) / (18 * mu);
  double v = stokes;  // v (1 + 0.15 Re^0.687) = stokes at every Re, by fixed-point iteration
  for (int k = 0; k < 500; ++k) v = stokes / (1 + 0.15 * std::pow(rho_a * v * d / mu, 0.687));
  return v;
}

double cloud_fall_speed(double diameter, double particle_density, double seconds) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "settling cloud",
    "domain": {"min": [-10, -20, -10], "max": [10, 10, 10]},
    "solver": {"particle_spacing": 0.02, "buoyancy_scale": 0, "turbulence": {"amplitude": 0}},
    "compositions": {"aerosol": {"aerosol": {"loading": 0.001}}},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0, 0, 0], "size": [0.12, 0.12, 0.12]},
                  "lifetime": 100}]
  })");
  j["compositions"]["aerosol"]["aerosol"]["diameter"] = diameter;
  j["compositions"]["aerosol"]["aerosol"]["density"] = particle_density;
  World w(compiled(scene_from_json(j)));
  auto centroid = [&w] {
    const auto y = w.particles().f32(w.particles().core().y);
    double sum = 0;
    for (float v : y) sum += v;
    return sum / static_cast<double>(y.size());
  };
  const double y0 = centroid();
  advance(w, seconds);
  return (y0 - centroid()) / seconds;
}

double parcel_acceleration(const std::string& preset, double temperature) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "lone parcel",
    "domain": {"min": [-100, -100, -100], "max": [100, 100, 100]},
    "ambient": {"temperature": 293.15},
    "solver": {"particle_spacing": 0.02, "drag": 0, "turbulence": {"amplitude": 0}, "vorticity_confinement": 0},
    "emitters": [{"mode": "burst", "composition": "c", "shape": {"type": "point", "center": [0, 0, 0]},
                  "lifetime": 100}]
  })");
  j["compositions"]["c"] = {{"preset", preset}, {"cooling_rate", 0}, {"entrainment", 0}};
  j["compositions"]["c"]["aerosol"] = {{"evaporation_rate", 0}};
  j["emitters"][0]["temperature"] = temperature;
  World w(compiled(scene_from_json(j)));
  const double t = 0.1;
  advance(w, t);
  return w.particles().f32(w.particles().core().vy)[0] / t;
}

double parcel_density(const std::string& preset, double temperature) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "parcel density",
    "domain": {"min": [-1, -1, -1], "max": [1, 1, 1]},
    "ambient": {"temperature": 293.15, "pressure": 101325},
    "solver": {"particle_spacing": 0.02},
    "emitters": [{"mode": "burst", "composition": "c", "shape": {"type": "point", "center": [0, 0, 0]}}]
  })");
  j["solver"]["rest_density"] = 101325 * kMolarMassAir / (8.314462618 * 293.15);
  j["compositions"]["c"] = {{"preset", preset}};
  j["emitters"][0]["temperature"] = temperature;
  World w(compiled(scene_from_json(j)));
  return column(w.particles(), "mass")[0] / std::pow(0.02, 3.0);
}

Mixing mixing(const SceneDef& scene, double seconds) {
  World w(compiled(scene));
  Mixing mx;
  std::vector<std::string> names;
  for (const auto& a : w.particles().attributes()) {
    if (a.name.rfind("Y_", 0) == 0 || a.name.rfind("aerosol_", 0) == 0) names.push_back(a.name);
  }
  auto total = [&w](const std::string& name) {
    const Particles& P = w.particles();
    const auto m = column(P, "mass"), x = column(P, name.c_str());
    double s = 0;
    for (std::size_t i = 0; i < P.size(); ++i) s += double(m[i]) * x[i];
    return s;
  };
  std::vector<double> start;
  start.reserve(names.size());
  for (const auto& n : names) start.push_back(total(n));
  // The mixed share: the first aerosol's mean fraction in particles of the
  // second composition, over its mean in the first's at the start.
  const std::string first = names.back().rfind("aerosol_", 0) == 0 ? "aerosol_" + scene.compositions.at(0).name : "";
  double first_start = 0;
  if (!first.empty()) first_start = column(w.particles(), first.c_str())[0];
  mx.history.columns = {"time_s"};
  for (const auto& n : names) mx.history.columns.push_back(n + "_drift");
  mx.history.columns.push_back("mixed_share");
  for (double t : sample_times(0, seconds, 0.05)) {
    advance(w, t);
    std::vector<double> row{t};
    for (std::size_t k = 0; k < names.size(); ++k) {
      const double d = start[k] > 0 ? std::abs(total(names[k]) / start[k] - 1) : 0.0;
      mx.largest_drift = std::max(mx.largest_drift, d);
      row.push_back(d);
    }
    double share = 0;
    if (!first.empty() && first_start > 0) {
      const Particles& P = w.particles();
      const auto comp = P.u8(P.core().composition);
      const auto f = column(P, first.c_str());
      double sum = 0;
      int n = 0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (comp[i] == 1) { sum += f[i]; ++n; }
      }
      share = n ? sum / n / first_start : 0.0;
    }
    row.push_back(share);
    mx.history.rows.push_back(row);
  }
  return mx;
}

std::string Series::csv() const {
  std::ostringstream out;
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
  out << "\n";
  out.precision(9);
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < r.size(); ++c) out << (c ? "," : "") << r[c];
    out << "\n";
  }
  return out.str();
}

GravityCurrent gravity_current(const SceneDef& scene, double seconds) {
  World w(compiled(scene));
  GravityCurrent g;
  const EmitterDef& lock = scene.emitters.at(0);
  g.lock_height = lock.shape.size.y;
  {
    // g' as the model applies it to the released fog (physics/buoyancy.h):
    // g (1 - rho_a / rho_p), rho_p / rho_a = M T_a (1 + phi) / (M_air T).
    const Particles& P = w.particles();
    const Released released(P, scene);
    std::size_t first = 0;
    while (first < P.size() && !released(first)) ++first;
    if (first == P.size()) throw std::runtime_error("the gravity current's lock released nothing");
    const double M = column(P, "molar_mass")[first], phi = column(P, "loading")[first];
    const double T = P.f32(P.core().temperature)[first];
    const double ratio = M * scene.ambient.temperature * (1 + phi) / (kMolarMassAir * T);
    g.reduced_gravity = length(scene.ambient.gravity) * (1 - 1 / ratio) * scene.solver.buoyancy_scale;
  }
  // The front's speed is fitted over its whole run from clear of the lock to
  // 0.1 m short of the end wall; its depth is averaged while it is resolved,
  // at least three particle layers deep.
  const double run_from = lock.shape.center.x + 0.5 * lock.shape.size.x + 0.05;
  const double run_to = scene.domain.max.x - 0.1, resolved = 3 * scene.solver.particle_spacing;
  g.front.columns = {"time_s", "front_m", "depth_m"};
  std::vector<double> ts, xs, depths;
  double return_flow_sum = 0, return_flow_samples = 0;
  for (double t : sample_times(0, seconds, 0.05)) {
    advance(w, t);
    const Particles& P = w.particles();
    const auto x = P.f32(P.core().x), y = P.f32(P.core().y);
    const Released released(P, scene);
    std::vector<double> xv;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (released(i)) xv.push_back(x[i]);
    }
    const double front = percentile(xv, 0.995);
    // The depth behind the head: the top of the fog between half and four fifths of the way to the front.
    std::vector<double> ys;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (released(i) && x[i] > 0.5 * front && x[i] < 0.8 * front) ys.push_back(y[i]);
    }
    const double depth = percentile(ys, 0.95) - scene.domain.min.y;
    g.front.rows.push_back({t, front, depth});
    if (front > run_from && front < run_to) {
      ts.push_back(t); xs.push_back(front);
      if (depth >= resolved) depths.push_back(depth);
      if (scene.ambient.air) {
        const auto vx = P.f32(P.core().vx);
        const double upper = 0.5 * (scene.domain.min.y + scene.domain.max.y);
        double sum = 0, n = 0;
        for (std::size_t i = 0; i < P.size(); ++i) {
          if (!released(i) && y[i] > upper && x[i] < front) { sum += vx[i]; n += 1; }
        }
        if (n > 0) { return_flow_sum += sum / n; return_flow_samples += 1; }
      }
    }
  }
  const Line l = fit(ts, xs);
  g.speed = l.b;
  g.intercept = l.a;
  for (double d : depths) g.depth += d / static_cast<double>(depths.size());
  if (g.depth > 0) g.froude = g.speed / std::sqrt(g.reduced_gravity * g.depth);
  g.froude_lock = g.speed / std::sqrt(g.reduced_gravity * g.lock_height);
  if (return_flow_samples > 0) g.return_flow = return_flow_sum / return_flow_samples;
  return g;
}

Plume plume(const SceneDef& scene, double seconds, double average_from) {
  World w(compiled(scene));
  Plume p;
  const double source = scene.emitters.at(0).shape.center.y, dz = 0.1;
  const auto bins = static_cast<std::size_t>(std::ceil((scene.domain.max.y - source) / dz));
  std::vector<double> count(bins, 0), r2(bins, 0), w_sum(bins, 0), w_count(bins, 0);
  for (double t : sample_times(average_from, seconds, 0.1)) {
    advance(w, t);
    const Particles& P = w.particles();
    const Released released(P, scene);
    const auto x = P.f32(P.core().x), y = P.f32(P.core().y), z = P.f32(P.core().z), vy = P.f32(P.core().vy);
    std::vector<double> n(bins, 0), sx(bins, 0), sz(bins, 0), sr(bins, 0);
    auto slab = [&](std::size_t i) { return std::min(bins - 1, static_cast<std::size_t>((y[i] - source) / dz)); };
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!released(i) || y[i] < source) continue;
      const auto b = slab(i);
      n[b] += 1; sx[b] += x[i]; sz[b] += z[i]; sr[b] += double(x[i]) * x[i] + double(z[i]) * z[i];
    }
    // <r^2> about this sample's own axis in each slab, weighted by its particles.
    std::vector<double> mx(bins, 0), mz(bins, 0), half_b2(bins, 0);
    for (std::size_t b = 0; b < bins; ++b) {
      if (n[b] < 2) continue;
      mx[b] = sx[b] / n[b]; mz[b] = sz[b] / n[b];
      const double spread = sr[b] - n[b] * (mx[b] * mx[b] + mz[b] * mz[b]);
      count[b] += n[b];
      r2[b] += spread;
      half_b2[b] = 0.25 * 2 * spread / n[b];  // (b / 2)^2, b = sqrt(2 <r^2>)
    }
    // The centreline velocity: the mean upward speed within half the top-hat radius of the axis.
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!released(i) || y[i] < source) continue;
      const auto b = slab(i);
      if (n[b] < 2) continue;
      const double ex = x[i] - mx[b], ez = z[i] - mz[b];
      if (ex * ex + ez * ez <= half_b2[b]) { w_sum[b] += vy[i]; w_count[b] += 1; }
    }
  }
  p.profile.columns = {"height_m", "tophat_radius_m", "particles", "centreline_velocity_m_per_s"};
  const double peak = *std::max_element(count.begin(), count.end());
  // The far field the theory covers, fixed before any run. Smoke-only mode:
  // from five source radii above the source to 0.4 m below the top of the
  // domain. Air mode (the ambient-air issue): from five source diameters to
  // 80 % of the domain's height.
  const double r_source = scene.emitters.at(0).shape.radius;
  const double fit_from = scene.ambient.air ? 10 * r_source : 5 * r_source;
  const double fit_to = scene.ambient.air
                            ? scene.domain.min.y + 0.8 * (scene.domain.max.y - scene.domain.min.y) - source
                            : scene.domain.max.y - source - 0.4;
  std::vector<double> zs, bs, ws;
  for (std::size_t b = 0; b < bins; ++b) {
    if (count[b] <= 0) continue;
    const double z = (static_cast<double>(b) + 0.5) * dz, radius = std::sqrt(2 * r2[b] / count[b]);
    const double wc = w_count[b] > 0 ? w_sum[b] / w_count[b] : 0;
    p.profile.rows.push_back({z, radius, count[b], wc});
    if (count[b] < 0.02 * peak) continue;  // too few particles to measure
    if (z >= fit_from && z <= fit_to) {
      zs.push_back(z);
      bs.push_back(radius);
      ws.push_back(wc);
    }
  }
  const Line l = fit(zs, bs);
  p.spreading_rate = l.b;
  p.origin = l.b != 0 ? -l.a / l.b : 0;
  p.alpha = 5.0 / 6.0 * l.b;
  // w_c ~ (z - z_v)^m about the fitted virtual origin (Morton, Taylor & Turner: m = -1/3).
  std::vector<double> logz, logw;
  for (std::size_t k = 0; k < zs.size(); ++k) {
    if (zs[k] - p.origin > 0 && ws[k] > 0) { logz.push_back(std::log(zs[k] - p.origin)); logw.push_back(std::log(ws[k])); }
  }
  p.velocity_exponent = fit(logz, logw).b;
  return p;
}

Thermal thermal(const SceneDef& scene, double seconds) {
  World w(compiled(scene));
  Thermal th;
  th.path.columns = {"time_s", "height_m", "radius_m"};
  std::vector<double> zs, rs, logt, logz;
  double z0 = 0;
  // The fit's window, fixed before the runs: in air mode the ambient-air
  // issue's rise from 2 to 8 initial radii; smoke-only mode keeps its first
  // one, from 0.3 s to 0.5 m below the top.
  const double r0 = scene.emitters.at(0).shape.radius;
  for (double t : sample_times(0, seconds, 0.05)) {
    advance(w, t);
    const Particles& P = w.particles();
    const Released released(P, scene);
    const auto x = P.f32(P.core().x), y = P.f32(P.core().y), z = P.f32(P.core().z);
    double mx = 0, my = 0, mz = 0, n = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!released(i)) continue;
      mx += x[i]; my += y[i]; mz += z[i]; n += 1;
    }
    if (n == 0) break;
    mx /= n; my /= n; mz /= n;
    double s = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (released(i)) s += (x[i] - mx) * (x[i] - mx) + (z[i] - mz) * (z[i] - mz);
    }
    // The radius of a uniform sphere with this horizontal spread: <x^2 + z^2> = 2 R^2 / 5.
    const double radius = std::sqrt(2.5 * s / n);
    th.path.rows.push_back({t, my, radius});
    if (t == 0) z0 = my;
    const bool in_window = scene.ambient.air ? (my - z0 >= 2 * r0 && my - z0 <= 8 * r0)
                                             : (t >= 0.3 && my < scene.domain.max.y - 0.5);
    if (in_window) {
      zs.push_back(my); rs.push_back(radius);
      logt.push_back(std::log(t)); logz.push_back(std::log(my - z0));
    }
  }
  th.radius_over_height = fit(zs, rs).b;
  th.height_exponent = fit(logt, logz).b;
  return th;
}

StillAir still_air(const SceneDef& scene, double seconds) {
  World w(compiled(scene));
  StillAir sa;
  const float s = scene.solver.particle_spacing;
  const double rest = w.rest_number_density();
  sa.history.columns = {"time_s", "largest_speed_m_s", "median_speed_m_s"};
  std::vector<double> speed;
  for (double t : sample_times(0, seconds, 0.5)) {
    advance(w, t);
    const Particles& P = w.particles();
    const auto vx = P.f32(P.core().vx), vy = P.f32(P.core().vy), vz = P.f32(P.core().vz);
    speed.resize(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) speed[i] = std::sqrt(vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]);
    std::sort(speed.begin(), speed.end());
    sa.largest_speed = speed.empty() ? 0 : speed.back();
    sa.history.rows.push_back({t, sa.largest_speed, speed.empty() ? 0 : speed[speed.size() / 2]});
  }
  const Particles& P = w.particles();
  const auto rho = P.f32(P.core().density), m = P.f32(P.find("mass"));
  const float* pos[3] = {P.f32(P.core().x).data(), P.f32(P.core().y).data(), P.f32(P.core().z).data()};
  double err = 0, layer[6] = {}, count[6] = {};
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double r = rho[i] / (m[i] * rest) - 1.0;
    err += std::abs(r);
    for (int a = 0; a < 3; ++a) {
      // The first lattice layer off each wall, half a spacing out.
      if (pos[a][i] - scene.domain.min[a] < s) layer[2 * a] += r, ++count[2 * a];
      if (scene.domain.max[a] - pos[a][i] < s) layer[2 * a + 1] += r, ++count[2 * a + 1];
    }
  }
  sa.mean_density_error = err / static_cast<double>(std::max<std::size_t>(1, P.size()));
  for (int f = 0; f < 6; ++f) {
    if (count[f] > 0) sa.worst_wall_layer = std::max(sa.worst_wall_layer, std::abs(layer[f] / count[f]));
  }
  return sa;
}

TwoLayer two_layer(const SceneDef& scene, double seconds) {
  World w(compiled(scene));
  TwoLayer tl;
  // The interface is where the first (lower) emitter's box ends.
  const ShapeDef& lower = scene.emitters.at(0).shape;
  tl.interface = lower.center.y + 0.5 * lower.size.y;
  std::unordered_map<uint32_t, std::array<float, 3>> start;
  {
    const Particles& P = w.particles();
    const auto id = P.u32(P.core().id);
    for (std::size_t i = 0; i < P.size(); ++i) {
      start[id[i]] = {P.f32(P.core().x)[i], P.f32(P.core().y)[i], P.f32(P.core().z)[i]};
    }
  }
  tl.history.columns = {"time_s", "largest_crossing_m", "largest_move_m"};
  for (double t : sample_times(0, seconds, 0.1)) {
    advance(w, t);
    const Particles& P = w.particles();
    const auto id = P.u32(P.core().id);
    const auto comp = P.u8(P.core().composition);
    const auto x = P.f32(P.core().x), y = P.f32(P.core().y), z = P.f32(P.core().z);
    double crossing = 0, move = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const double past = comp[i] == 0 ? y[i] - tl.interface : tl.interface - y[i];
      crossing = std::max(crossing, past);
      const auto& s = start.at(id[i]);
      const double dx = x[i] - s[0], dy = y[i] - s[1], dzz = z[i] - s[2];
      move = std::max(move, std::sqrt(dx * dx + dy * dy + dzz * dzz));
    }
    tl.history.rows.push_back({t, crossing, move});
    tl.largest_crossing = std::max(tl.largest_crossing, crossing);
    tl.largest_move = std::max(tl.largest_move, move);
  }
  return tl;
}

}  // namespace wisp::validation
