#include "wisp/estimate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "sim/emitter_shapes.h"
#include "sim/world_state.h"
#include "sim/timestep.h"
#include "wisp/particles.h"

namespace wisp {
namespace {

// Particles alive at time t from one emitter, ignoring removal at borders.
double alive(const EmitterDef& e, double t, double burst_count) {
  if (e.mode == EmitMode::burst) return (t >= e.start && t < e.start + e.lifetime) ? burst_count : 0.0;
  const double from = std::max(e.start, t - e.lifetime), to = std::min(e.stop, t);
  return to > from ? e.rate * (to - from) : 0.0;
}

bool inside(const DomainDef& d, Vec3 p) {
  return p.x >= d.min.x && p.x <= d.max.x && p.y >= d.min.y && p.y <= d.max.y && p.z >= d.min.z && p.z <= d.max.z;
}

std::vector<std::string> scene_warnings(const SceneDef& s, double duration) {
  std::vector<std::string> out;
  if (s.emitters.empty()) out.push_back("/emitters: the scene has no emitters, so every frame is empty");
  for (std::size_t k = 0; k < s.emitters.size(); ++k) {
    const EmitterDef& e = s.emitters[k];
    const std::string at = fmt::format("/emitters/{}", k);
    const Vec3 c = e.shape.center;
    if (!inside(s.domain, c)) {
      out.push_back(fmt::format("{}/shape/center: ({:g}, {:g}, {:g}) is outside the domain; {}", at, c.x, c.y, c.z,
                                s.domain.boundary == Boundary::open ? "its particles are removed as soon as they appear"
                                                                    : "its particles are pushed onto the walls"));
    }
    if (e.start >= duration) {
      out.push_back(fmt::format("{}/start: {:g} s is not before the end of the run ({:g} s), so it emits nothing", at,
                                e.start, duration));
    } else if (e.mode == EmitMode::continuous && (e.rate == 0 || e.stop <= e.start)) {
      out.push_back(fmt::format("{}: emits nothing ({})", at, e.rate == 0 ? "rate is 0" : "stop is not after start"));
    }
    const bool round = e.shape.type == ShapeType::sphere || e.shape.type == ShapeType::disc;
    if (round && e.shape.radius < 0.5f * s.solver.particle_spacing) {
      out.push_back(fmt::format("{}/shape/radius: {:g} m is under half the particle spacing ({:g} m); the shape is "
                                "about a point", at, e.shape.radius, s.solver.particle_spacing));
    }
  }
  return out;
}

}  // namespace

std::size_t bytes_per_particle(const SceneDef& scene) {
  // Attributes from the registry, with the scene's mixture, plus the step
  // scratch (and the mixture's rates) and the sort buffers.
  Particles probe;
  const Mixture m = make_mixture(scene, probe);
  std::size_t attrs = 0;
  for (const auto& a : probe.attributes()) attrs += a.type == AttrType::u8 ? 1 : 4;
  const std::size_t rates = m.fractions_change ? 4 * m.fraction_count() : 0;
  return attrs + rates + StepScratch::bytes_per_particle + GridScratch::bytes_per_particle;
}

SceneEstimate estimate(const SceneDef& s) {
  SceneEstimate est;
  est.duration = s.output.frames / static_cast<double>(s.output.fps);

  std::vector<double> bursts;
  std::vector<double> events{0.0, est.duration};
  for (const auto& e : s.emitters) {
    bursts.push_back(e.mode == EmitMode::burst ? lattice_count(e.shape, s.solver.particle_spacing) : 0.0);
    // The count of alive particles is piecewise linear; its maximum is at one of these.
    for (double t : {e.start, e.stop, e.start + e.lifetime, e.stop + e.lifetime}) {
      if (std::isfinite(t) && t <= est.duration) events.push_back(t);
    }
  }
  // In time order, so that the peak time is where a plateau begins.
  std::sort(events.begin(), events.end());
  double peak = 0;
  for (double t : events) {
    for (double tt : {t, std::nextafter(t, -1.0)}) {
      double n = 0;
      for (std::size_t k = 0; k < s.emitters.size(); ++k) n += alive(s.emitters[k], tt, bursts[k]);
      if (n > peak) {
        peak = n;
        est.peak_time = std::max(tt, 0.0);
      }
    }
  }
  // Far beyond any machine, but keeps the byte counts below from overflowing.
  est.peak_particles = static_cast<std::size_t>(std::ceil(std::min(peak, 1e15)));

  double vmax = 0;
  for (const auto& e : s.emitters) vmax = std::max(vmax, double(length(e.velocity) + e.velocity_jitter));
  est.dt = stable_dt_bound(s.solver, vmax, 0.0);
  est.steps = static_cast<std::size_t>(std::ceil(est.duration / est.dt));

  // Vectors grow by doubling, so allow up to twice the peak; the grid holds
  // two uint32 per cell (eleven floats more in cell_average mode) and has at
  // most max(2^20, 8 n) cells.
  const std::size_t n = est.peak_particles;
  const std::size_t cell_bytes = s.solver.neighbours == NeighbourMode::cell_average ? 8 + 11 * 4 : 8;
  est.memory_bytes = 2 * n * bytes_per_particle(s) + cell_bytes * std::max<std::size_t>(1u << 20, 8 * n);
  std::size_t row = 0;
  Particles probe;
  make_mixture(s, probe);
  for (const auto& a : probe.attributes()) {
    if (a.exported) row += a.type == AttrType::u8 ? 1 : 4;
  }
  est.output_bytes = (static_cast<std::size_t>(s.output.frames) + 1) * (n * row + 512);
  est.warnings = scene_warnings(s, est.duration);
  return est;
}

}  // namespace wisp
