#include "wisp/estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <sys/statvfs.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "scene/json_reader.h"
#include "sim/emitter_shapes.h"
#include "sim/pair_terms.h"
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

// A box around an emitter shape (emitters are points, spheres, discs and boxes).
struct Bounds {
  Vec3 lo, hi;
};
Bounds emitter_bounds(const ShapeDef& sh) {
  const Vec3 half = shape_half_extent(sh);
  return {sh.center - half, sh.center + half};
}

bool overlap(const Bounds& a, const Bounds& b) {
  for (int k = 0; k < 3; ++k) {
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  }
  return true;
}

// Two continuous emitters that share space and send their streams into each
// other faster than half the sound speed place new particles on top of the
// other's: the weakly compressible pressure then throws them apart at many
// times their speed.
void overlapping_streams(const SceneDef& s, double duration, std::vector<std::string>& out) {
  const double sound = std::sqrt(static_cast<double>(s.solver.stiffness));
  const auto& em = s.emitters;
  for (std::size_t k = 0; k < em.size(); ++k) {
    for (std::size_t l = k + 1; l < em.size(); ++l) {
      const EmitterDef &a = em[k], &b = em[l];
      if (a.mode != EmitMode::continuous || b.mode != EmitMode::continuous) continue;
      if (a.rate <= 0 || b.rate <= 0 || a.start >= duration || b.start >= duration) continue;
      if (a.stop <= b.start || b.stop <= a.start) continue;
      if (!overlap(emitter_bounds(a.shape), emitter_bounds(b.shape))) continue;
      const double closing = length(a.velocity - b.velocity);
      if (closing <= 0.5 * sound) continue;
      out.push_back(fmt::format(
          "/emitters/{} and /emitters/{}: their shapes overlap and their streams meet at {:.3g} m/s, over half the "
          "sound speed ({:.3g} m/s, sqrt(solver.stiffness)): their particles land tighter than the particle spacing "
          "allows and the pressure will throw them apart; move the shapes apart, bring the velocities closer, or "
          "raise solver.stiffness",
          k, l, closing, sound));
    }
  }
}

std::vector<std::string> scene_warnings(const SceneDef& s, double duration) {
  std::vector<std::string> out;
  if (s.emitters.empty() && !s.ambient.air) out.push_back("/emitters: the scene has no emitters, so every frame is empty");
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
    if (e.mode == EmitMode::continuous && e.rate > 0 && e.start < duration) {
      // The volume its particles stand for, against the volume its flow carries
      // away (at 0.1 m/s at least, about how fast smoke drifts off a source at
      // rest): packed much tighter than the spacing, the pressure throws them apart.
      const double sp = s.solver.particle_spacing;
      const double area = round ? std::max(std::numbers::pi * e.shape.radius * e.shape.radius, sp * sp)
                          : e.shape.type == ShapeType::box ? std::max(double{e.shape.size.x} * e.shape.size.z, sp * sp)
                                                           : sp * sp;
      const double speed = length(e.velocity) + e.velocity_jitter;
      const double packing = e.rate * sp * sp * sp / (std::max(speed, 0.1) * area);
      // Fewer than one particle per spacing squared a step spreads out before
      // the next arrive, however slowly it drifts.
      const TimeStepDef& ts = s.solver.time_step;
      const double per_step = e.rate * (ts.adaptive ? ts.max : ts.fixed) * sp * sp / area;
      // In air mode the gas cannot be compressed: what a source adds beyond
      // what its flow carries off pushes the air round it aside at once, and
      // its particles with it (scenes/closed_bottle_air.json's source, 6.8
      // times over, threw them out sideways at 1.5-2 m/s from 0.3 m/s).
      const double most = s.ambient.air ? 2.0 : 16.0;
      if (packing > most && per_step > 0.5) {
        out.push_back(fmt::format(
            "{}/rate: {:g} particles/s leaving at {:.3g} m/s through about {:.3g} m^2 packs them {:.0f} times "
            "tighter than the particle spacing allows, and the pressure will throw them apart; lower the rate to "
            "about {:.3g}, or raise the velocity, or enlarge the shape",
            at, e.rate, std::max(speed, 0.1), area, packing, e.rate / packing));
      }
    }
    if (round && e.shape.radius < 0.5f * s.solver.particle_spacing) {
      out.push_back(fmt::format("{}/shape/radius: {:g} m is under half the particle spacing ({:g} m); the shape is "
                                "about a point", at, e.shape.radius, s.solver.particle_spacing));
    }
  }
  overlapping_streams(s, duration, out);
  // What is drawn and exported as density is the aerosol; a gas alone is
  // clear, and a user who gives a smoke a colour and sees an empty picture
  // has no other clue why.
  for (std::size_t c = 0; c < s.compositions.size(); ++c) {
    const CompositionDef& comp = s.compositions[c];
    const bool emitted = std::any_of(s.emitters.begin(), s.emitters.end(),
                                     [&](const EmitterDef& e) { return e.composition == static_cast<int>(c); });
    if (!emitted || comp.aerosol.loading > 0) continue;
    out.push_back(fmt::format(
        "{}: composition \"{}\" carries no aerosol (aerosol.loading is 0), so it is invisible in renders and has "
        "no density in VDB and VTK exports; set compositions.{}.aerosol.loading (kg of aerosol per kg of gas, e.g. "
        "0.005) to see it", pointer_join("/compositions", comp.name) + "/aerosol/loading", excerpt(comp.name),
        excerpt(comp.name)));
  }
  return out;
}

// Voxels of a grid over the domain at `voxel` (0: half the spacing), as the
// volume code caps it.
double domain_voxels(const SceneDef& s, float voxel, double cap) {
  const double v = voxel > 0 ? voxel : 0.5 * s.solver.particle_spacing;
  const Vec3 d = s.domain.max - s.domain.min;
  return std::min(cap, std::ceil(d.x / v + 1) * std::ceil(d.y / v + 1) * std::ceil(d.z / v + 1));
}

// What the pictures and volumes a run writes hold while it writes them: a
// float RGB image and its PNG rows for a preview or a render, and the
// render's and the VDB export's grids (each at most what their code allows).
std::size_t image_bytes(const SceneDef& s) {
  // Float RGB, the 8-bit PNG bytes, and the 64-bit sums the light is added in.
  constexpr double kPixel = 3 * 4 + 3 + 3 * 8;
  // The grids are summed a chunk of at most 1M voxels at a time, 64 bits a field.
  const double chunk = double(std::size_t{1} << 20) * 8;
  const OutputDef& o = s.output;
  double most = kPixel * o.preview_width * o.preview_height;  // frame 0 has one, whatever preview_every says
  if (o.render.enabled) {
    // Five floats a voxel (density, extinction, RGB scattering), and the
    // lighting's medium about as much again, at most 16M voxels.
    const double voxels = domain_voxels(s, o.render.voxel, double(std::size_t{16} << 20));
    most = std::max(most, kPixel * o.render.width * o.render.height + 2 * 5 * 4 * voxels +
                              5 * std::min(voxels * 8, chunk));
  }
  if (o.exports.vdb) {
    // Ten floats a voxel with the fields, at most 64M voxels.
    const double voxels = domain_voxels(s, o.exports.voxel, double(std::size_t{64} << 20));
    most = std::max(most, 10 * 4 * voxels + 10 * std::min(voxels * 8, chunk));
  }
  return static_cast<std::size_t>(most);
}

}  // namespace

std::size_t bytes_per_particle(const SceneDef& scene) {
  // Attributes from the registry, with the scene's mixture, plus the step
  // scratch (and the mixture's rates), the sort buffers and the solves' own.
  Particles probe;
  const Mixture m = make_mixture(scene, probe);
  std::size_t attrs = 0;
  for (const auto& a : probe.attributes()) attrs += a.bytes();
  const std::size_t rates = m.fractions_change ? 4 * m.fraction_count() : 0;
  std::size_t solves = 0;
  if (scene.solver.pressure_solver == PressureSolver::dfsph) {
    // inv_d, beta and the error, the warm start's copy of the velocities and
    // the passes' packed positions and velocities (sim/world_state.h:
    // DfsphScratch).
    solves = 14 * sizeof(float);
    // With cell averages, the number density the solves correct (sim/solve_density.h).
    if (scene.solver.neighbours == NeighbourMode::cell_average) solves += sizeof(float);
    bool open = scene.ambient.air && scene.ambient.air_band > 0;
    for (int f = 0; f < kFaceCount; ++f) open = open || (scene.ambient.air && !scene.domain.is_wall(f));
    // The coarse level (sim/coarse_level.h): the rate and the error it
    // predicts, the aggregate and the slots with their coefficients.
    if (open) solves += 3 * sizeof(float) + CoarseScratch::kSlots * (sizeof(int32_t) + 3 * sizeof(float));
    // Each wall's part of the rate with a moving collider (StepScratch::bgv).
    for (const ColliderDef& c : scene.colliders) {
      if (c.motion.moves()) {
        solves += sizeof(float);
        break;
      }
    }
  }
  // A band of air sorts the particles by lattice point each step, and marks
  // those it keeps (sim/world_state.h: AirBand).
  const std::size_t band = scene.ambient.air && scene.ambient.air_band > 0 ? 2 * sizeof(uint32_t) + 1 : 0;
  return attrs + rates + StepScratch::bytes_per_particle + GridScratch::bytes_per_particle + solves + band;
}

std::size_t neighbour_list_bytes_per_particle(const SceneDef& scene) {
  if (scene.solver.pressure_solver != PressureSolver::dfsph) return 0;
  // The particles within a support of one, at the rest density: a sphere's
  // volume in spacings (i itself among them; 113 at smoothing_ratio 1.5,
  // where the air block of the benchmark has 100 on average, its walls' layers
  // fewer).
  const double reach = scene.solver.support() / scene.solver.particle_spacing;
  const double neighbours = 4.0 / 3.0 * std::numbers::pi * reach * reach * reach;
  // Padded to whole lanes (half a lane on average), with the room the kept
  // lists may hold before they are copied into less (half as much again,
  // sim/solve_lists.h: keep_room), and the count.
  const double padded = neighbours + 0.5 * kLanes;
  return static_cast<std::size_t>(std::ceil(1.5 * padded * sizeof(uint32_t))) + sizeof(uint32_t);
}

SpreadEstimate spread_estimate(const SceneDef& s, const SceneEstimate& e, int ranks) {
  SpreadEstimate r;
  r.ranks = std::max(1, ranks);
  const auto n = static_cast<double>(e.peak_particles);
  const double own = std::ceil(n / r.ranks);
  r.particles_per_rank = static_cast<std::size_t>(own);
  if (r.ranks > 1 && own > 0) {
    // A cube of `own` particles, a side of cbrt(own) spacings, grown by a
    // cell (a support) on each side.
    const double side = std::cbrt(own) * s.solver.particle_spacing;
    const double halo = s.solver.support();
    const double ghosts = own * (std::pow(1.0 + 2.0 * halo / side, 3.0) - 1.0);
    r.ghosts_per_rank = static_cast<std::size_t>(std::min(ghosts, n - own));
  }
  const double per = static_cast<double>(bytes_per_particle(s));
  const double lists = static_cast<double>(neighbour_list_bytes_per_particle(s));
  const double cell_bytes = s.solver.neighbours == NeighbourMode::cell_average ? 8 + 11 * 4 : 8;
  const double local = static_cast<double>(r.particles_per_rank + r.ghosts_per_rank);
  // As estimate(): growth by doubling, the lists, and up to 8 cells a particle.
  r.memory_per_rank = static_cast<std::size_t>(2 * local * per + local * lists + cell_bytes * 8 * local);
  // The first process holds the joined pictures; no process gathers particles.
  r.memory_first_rank = r.memory_per_rank + image_bytes(s);
  return r;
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
  // Air mode fills the domain (colliders' solids left out, so this is an
  // upper bound) and the buffer layers of its open faces, about one support
  // deep, and keeps it full.
  if (s.ambient.air) {
    const double sp = s.solver.particle_spacing, depth = 2.0 * s.solver.smoothing_ratio * sp + sp;
    double volume = 1;
    for (int a = 0; a < 3; ++a) {
      double extent = double{s.domain.max[a]} - s.domain.min[a];
      for (int f : {2 * a, 2 * a + 1}) extent += s.domain.is_wall(f) ? 0.0 : depth;
      volume *= extent;
    }
    peak += volume / (sp * sp * sp);
  }
  // Emission stops at solver.max_particles, whatever the emitters ask for.
  peak = std::min(peak, static_cast<double>(s.solver.max_particles));
  // Far beyond any machine, but keeps the byte counts below from overflowing.
  est.peak_particles = static_cast<std::size_t>(std::ceil(std::min(peak, 1e15)));

  double vmax = 0;
  for (const auto& e : s.emitters) vmax = std::max(vmax, double(length(e.velocity)) + e.velocity_jitter);
  // A moving collider's surface counts as the solver counts it; its turning
  // at half a spacing from the pivot at least, so the count stays a lower bound.
  for (const auto& c : s.colliders) {
    vmax = std::max(vmax, double(length(c.motion.velocity)) +
                              double(length(c.motion.angular_velocity)) * 0.5 * s.solver.particle_spacing);
  }
  est.dt = stable_dt_bound(s.solver, vmax, 0.0);
  // A double: a step of 1e-30 s asks for more steps than a size_t holds.
  est.steps = est.dt > 0 ? std::ceil(est.duration / est.dt) : std::numeric_limits<double>::infinity();

  // Vectors grow by doubling, so allow up to twice the peak (the solves'
  // lists count their own room); the grid holds two uint32 per cell (eleven
  // floats more in cell_average mode) and has at most max(2^20, 8 n) cells.
  const std::size_t n = est.peak_particles;
  const std::size_t cell_bytes = s.solver.neighbours == NeighbourMode::cell_average ? 8 + 11 * 4 : 8;
  est.memory_bytes = 2 * n * bytes_per_particle(s) + n * neighbour_list_bytes_per_particle(s) +
                     cell_bytes * std::max<std::size_t>(1u << 20, 8 * n) + image_bytes(s);
  Particles probe;
  make_mixture(s, probe);
  const std::size_t row = probe.exported_bytes();
  est.output_bytes = (static_cast<std::size_t>(s.output.frames) + 1) * (n * row + 512);
  est.warnings = scene_warnings(s, est.duration);
  return est;
}

}  // namespace wisp

namespace wisp {

std::size_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream fields(line.substr(13));
    std::size_t kib = 0;
    fields >> kib;
    return kib * 1024;
  }
  return 0;
}

std::size_t free_disk_bytes(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(path, ec);
  while (!p.empty() && !std::filesystem::exists(p, ec)) {
    if (p == p.parent_path()) break;
    p = p.parent_path();
  }
  struct statvfs fs {};
  if (p.empty() || ::statvfs(p.c_str(), &fs) != 0) return 0;
  return static_cast<std::size_t>(fs.f_bavail) * fs.f_frsize;
}

namespace {

std::string size_text(double bytes) {
  const char* unit[] = {"B", "KB", "MB", "GB", "TB", "PB"};
  int k = 0;
  while (bytes >= 1000 && k < 5) { bytes /= 1000; ++k; }
  return fmt::format("{:.3g} {}", bytes, unit[k]);
}

}  // namespace

std::string steps_text(double steps) {
  if (steps < 1e15) return fmt::format("{:.0f}", steps);
  return std::isfinite(steps) ? fmt::format("{:.2g}", steps) : std::string("more than any count");
}

std::string too_many_steps(const SceneDef& scene, const SceneEstimate& e) {
  if (!(e.steps > kMaxRunSteps)) return {};
  const TimeStepDef& ts = scene.solver.time_step;
  const std::string change =
      ts.adaptive ? "the time step is set by the fastest speed (lower the emitters' velocity and velocity_jitter, or "
                    "the colliders' motion) and by solver.time_step.max and cfl"
                  : "raise solver.time_step.fixed";
  return fmt::format("the run needs at least {} time steps ({:.3g} s each for {:.3g} s), more than the {:.0e} "
                     "wisp runs without --force, and would not finish; {}, or run fewer output.frames, or run with "
                     "--force",
                     steps_text(e.steps), e.dt, e.duration, kMaxRunSteps, change);
}

Status check_resources(const std::string& scene_path, const SceneDef& scene, const SceneEstimate& e,
                       const std::string& out_dir) {
  if (const std::size_t avail = available_memory_bytes(); avail > 0 && e.memory_bytes > avail) {
    return Error{Error::Kind::invalid_input, scene_path,
                 fmt::format("the run would need about {} of memory at its peak ({} particles at t = {:.3g} s), "
                             "and this machine has {} available; use a coarser solver.particle_spacing, a lower "
                             "emitter rate or a shorter lifetime, or run with --force",
                             size_text(double(e.memory_bytes)), e.peak_particles, e.peak_time, size_text(double(avail)))};
  }
  if (const std::size_t free = free_disk_bytes(out_dir); free > 0 && e.output_bytes > free) {
    return Error{Error::Kind::io, out_dir,
                 fmt::format("the run writes up to {} of frame files, and the disk holding this folder has {} free; "
                             "free some space, write elsewhere with --out, run fewer output.frames, or run with --force",
                             size_text(double(e.output_bytes)), size_text(double(free)))};
  }
  if (std::string m = too_many_steps(scene, e); !m.empty()) return Error{Error::Kind::invalid_input, scene_path, m};
  return std::nullopt;
}

}  // namespace wisp
