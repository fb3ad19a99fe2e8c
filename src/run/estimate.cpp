#include "wisp/estimate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/emitter_shapes.h"
#include "sim/timestep.h"
#include "wisp/particles.h"

namespace wisp {
namespace {

// Particles alive at time t from one emitter, ignoring removal at borders.
double alive(const EmitterDef& e, double t, std::size_t burst_count) {
  if (e.mode == EmitMode::burst) return (t >= e.start && t < e.start + e.lifetime) ? double(burst_count) : 0.0;
  const double from = std::max(e.start, t - e.lifetime), to = std::min(e.stop, t);
  return to > from ? e.rate * (to - from) : 0.0;
}

}  // namespace

std::size_t bytes_per_particle() {
  // Attributes from the registry, plus the step scratch (8 floats, a uint16
  // neighbour count and a keep flag) and the sort (4 uint32 arrays and a
  // 4-byte permutation buffer).
  Particles probe;
  std::size_t attrs = 0;
  for (const auto& a : probe.attributes()) attrs += a.type == AttrType::u8 ? 1 : 4;
  return attrs + 8 * 4 + 2 + 1 + 4 * 4 + 4;
}

SceneEstimate estimate(const SceneDef& s) {
  SceneEstimate est;
  est.duration = s.output.frames / static_cast<double>(s.output.fps);

  std::vector<std::size_t> bursts;
  std::vector<double> events{0.0, est.duration};
  std::vector<Vec3> pts;
  for (const auto& e : s.emitters) {
    if (e.mode == EmitMode::burst) {
      lattice_points(e.shape, s.solver.particle_spacing, pts);
      bursts.push_back(pts.size());
    } else {
      bursts.push_back(0);
    }
    // The count of alive particles is piecewise linear; its maximum is at one of these.
    for (double t : {e.start, e.stop, e.start + e.lifetime, e.stop + e.lifetime}) {
      if (std::isfinite(t) && t <= est.duration) events.push_back(t);
    }
  }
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
  est.peak_particles = static_cast<std::size_t>(std::ceil(peak));

  double vmax = 0;
  for (const auto& e : s.emitters) vmax = std::max(vmax, double(length(e.velocity) + e.velocity_jitter));
  est.dt = stable_dt_bound(s.solver, vmax, 0.0);
  est.steps = static_cast<std::size_t>(std::ceil(est.duration / est.dt));

  // Vectors grow by doubling, so allow up to twice the peak; the grid holds
  // two uint32 per cell and has at most max(2^20, 8 n) cells.
  const std::size_t n = est.peak_particles;
  est.memory_bytes = 2 * n * bytes_per_particle() + 8 * std::max<std::size_t>(1u << 20, 8 * n);
  std::size_t row = 0;
  Particles probe;
  for (const auto& a : probe.attributes()) {
    if (a.exported) row += a.type == AttrType::u8 ? 1 : 4;
  }
  est.output_bytes = (static_cast<std::size_t>(s.output.frames) + 1) * (n * row + 512);
  return est;
}

}  // namespace wisp
