#include "wisp/world.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "colliders/outline.h"
#include "wisp/gas.h"
#include "sim/air.h"
#include "sim/air_band.h"
#include "sim/deposits.h"
#include "sim/stages.h"
#include "sim/world_state.h"

namespace wisp {
namespace {

bool env_is(const char* name, const char* value) {
  const char* v = std::getenv(name);
  return v != nullptr && std::strcmp(v, value) == 0;
}

}  // namespace

World::World(std::shared_ptr<const CompiledScene> compiled) : World(std::move(compiled), nullptr) {}

World::World(std::shared_ptr<const CompiledScene> compiled, std::unique_ptr<Partition> part)
    : s_(std::make_unique<WorldState>()) {
  WorldState& w = *s_;
  w.part = std::move(part);
  w.building_share = w.part != nullptr;
  if (w.part && w.part->rank() != 0) w.collider_cells.tests = w.collider_cells.unculled = 0;
  w.compiled = std::move(compiled);
  w.scene = w.compiled->def();
  const SceneDef& scene = w.scene;
  w.kernel = CubicSpline(scene.solver.h());
  const float s = scene.solver.particle_spacing;
  w.air = scene.air_composition();
  // Air fills the domain as a lattice, which must be at rest at its own
  // number density; smoke alone is never a full lattice.
  w.rest_number_density = w.air >= 0 ? lattice_number_density(w.kernel, s) : 1.0f / (s * s * s);
  w.physical_mass = static_cast<float>(
      ideal_gas_density(scene.ambient.pressure, kMolarMassAir, scene.ambient.temperature, 0.0) /
      scene.solver.rest_density);
  w.mixture = make_mixture(scene, w.particles);
  w.scratch.dfraction.resize(w.mixture.fractions_change ? w.mixture.fraction_count() : 0);
  for (std::size_t k = 0; k < scene.emitters.size(); ++k) {
    const EmitterDef& e = scene.emitters[k];
    // A particle's mass is its gas's share of the reference: rest_density
    // for ambient air, more for cold or heavy gas, less for hot gas.
    const float ratio = parcel_density_ratio(w.mixture.start[static_cast<std::size_t>(e.composition)], e.temperature,
                                             scene.ambient.temperature);
    // One independent stream per emitter: its seed, and its index as the stream.
    w.emitters.push_back({Pcg32(e.seed, k), 0.0, false, scene.solver.particle_mass() * ratio});
  }
  w.boundary = BoundaryKernel(w.kernel, scene.solver.particle_spacing);
  if (w.air >= 0) w.lattice_walls = LatticeWalls(w.kernel, scene.solver.particle_spacing);
  w.passage = w.particles.add("passage", AttrType::u8, false);
  w.carry_x = w.particles.add("carry_x", AttrType::f32, false);
  w.carry_y = w.particles.add("carry_y", AttrType::f32, false);
  w.carry_z = w.particles.add("carry_z", AttrType::f32, false);
  if (scene.solver.pressure_solver == PressureSolver::dfsph) {
    // Per-particle, so they follow the particles through the sort, retirement and checkpoints.
    w.kappa_divergence = w.particles.add("kappa_divergence", AttrType::f32, false);
    w.kappa_density = w.particles.add("kappa_density", AttrType::f32, false);
    w.scratch.dfsph.warm_start = !env_is("WISP_DFSPH_WARM_START", "off");
    w.scratch.dfsph.reuse_lists = !env_is("WISP_DFSPH_LISTS", "search");
    w.scratch.dfsph.relaxation = scene.ambient.air ? 0.5f : 1.0f;
    w.scratch.dfsph.wall_terms = scene.ambient.air;
  }
  // A copy of each compiled solid: its nodes are small, its mesh fields shared.
  for (std::size_t c = 0; c < scene.colliders.size(); ++c) {
    w.colliders.push_back(make_collider(scene.colliders[c], w.compiled->solid(c)));
  }
  w.ledgers.resize(w.colliders.size());
  w.open.active = false;
  for (int f = 0; f < kFaceCount; ++f) w.open.active = w.open.active || (w.air >= 0 && !scene.domain.is_wall(f));
  // The band's edge is open to the still air beyond it.
  w.band.active = w.air >= 0 && scene.ambient.air_band > 0;
  w.open.active = w.open.active || w.band.active;
  // The buffers: whole lattice layers, at least one kernel support deep.
  w.open.depth = std::ceil(scene.solver.support() / s - 1e-4f) * s;
  // Air that can leave and enter needs pulling together as well as pushing
  // apart (sim/coarse_level.h). In a closed box it is not used: there its
  // operator is singular along a pressure uniform over the box, and what is
  // nearly so, a pressure rising into the corners, grew until a 1 m box of
  // still air blew up at its corner within 2 s.
  w.scratch.dfsph.coarse_level = w.open.active && scene.solver.pressure_solver == PressureSolver::dfsph &&
                                 !env_is("WISP_DFSPH_COARSE", "off");
  fill_air(w);
  emit_initial(w);
  start_air_band(w);
  w.building_share = false;
  if (!w.part) {
    update();
    return;
  }
  // The first exchange takes each particle to its owner, with its ghosts.
  w.children_from = w.replicated_from = w.particles.size();
  w.part->exchange(w);
  build_grid(w);
  w.sequence.clear();
  mark_collider_cells(w);
  update_buffers(w, true);
  boundary_density(w);
  compute_density(w);
  drop_ghosts(w);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::update() {
  build_grid(*s_);
  mark_collider_cells(*s_);
  update_buffers(*s_, false);
  boundary_density(*s_);
  compute_density(*s_);
}

Status World::step(double dt) {
  WorldState& w = *s_;
  Profile& prof = w.profile;
  {
    StageTimer t(prof, Stage::emit);
    follow_smoke(w);
    if (w.part && !w.replicated_all) {
      const uint64_t mine = w.particles.size();
      w.alive_elsewhere = w.part->sum(mine) - mine;
    }
    w.children_from = w.replicated_all ? 0 : w.particles.size();
    split_grown(w);
    w.replicated_from = w.replicated_all ? 0 : w.particles.size();
    emit(w, dt);
    feed_inflow(w, dt);
  }
  {
    StageTimer t(prof, Stage::grid);
    if (w.part) {
      w.part->exchange(w);
      w.replicated_all = false;
    }
    build_grid(w);
    w.sequence.clear();  // used: a later World::update sorts as one process
    mark_collider_cells(w);
    update_buffers(w, w.part != nullptr);
  }
  {
    StageTimer t(prof, Stage::density);
    boundary_density(w);
    compute_density(w);
  }
  const bool dfsph = w.scene.solver.pressure_solver == PressureSolver::dfsph;
  if (dfsph) { StageTimer t(prof, Stage::pressure); solve_divergence(w, dt); }
  {
    StageTimer t(prof, Stage::forces);
    compute_forces(w);
    boundary_forces(w);
  }
  // Ghosts go after the last stage that reads them: the forces, or the
  // density solve, whose passes read the neighbours' velocities.
  if (w.part && !dfsph) drop_ghosts(w);
  {
    StageTimer t(prof, Stage::integrate);
    integrate_velocity(w, dt);
    hold_buffers(w);
  }
  if (dfsph) { StageTimer t(prof, Stage::pressure); solve_density(w, dt); }
  if (w.part && dfsph) drop_ghosts(w);
  Status diverged;
  {
    StageTimer t(prof, Stage::integrate);
    update_settling(w);
    diverged = integrate_position(w, dt);
    note_buffer_crossings(w);
    integrate_composition(w, dt);
    if (w.air >= 0) update_air_mass(w);
    entrain(w, dt);
  }
  if (w.part) diverged = w.part->agree(std::move(diverged));
  if (diverged) return diverged;
  { StageTimer t(prof, Stage::collide); collide(w, dt); }
  {
    StageTimer t(prof, Stage::retire);
    retire(w);
    refill_buffers(w);
  }
  w.time += dt;
  w.last_dt = dt;
  ++w.steps;
  ++prof.steps;
  return std::nullopt;
}

Status World::advance_to(double t_end, const std::function<bool()>& should_stop) {
  WorldState& w = *s_;
  while (w.time < t_end) {
    // Split what is left into equal steps no longer than the stable one, so
    // the last step lands on t_end exactly instead of leaving a sliver.
    const double remaining = t_end - w.time;
    const double limit = w.part ? w.part->min(wisp::stable_dt(w)) : wisp::stable_dt(w);
    const double steps = std::max(1.0, std::ceil(remaining / limit - 1e-9));
    const double dt = steps <= 1.0 ? remaining : remaining / steps;
    if (Status e = step(dt)) return e;
    if (steps <= 1.0) w.time = t_end;  // no round-off drift across frames
    if (should_stop && w.time < t_end && should_stop()) return std::nullopt;
  }
  return std::nullopt;
}

double World::stable_dt() const { return wisp::stable_dt(*s_); }

void World::set_partition(std::unique_ptr<Partition> part) {
  s_->part = std::move(part);
  // Every process built the same world: the first step's exchange keeps of
  // it only what each owns.
  s_->replicated_all = s_->part != nullptr;
  // The first process's counts so far stand for the whole simulation's.
  if (s_->part && s_->part->rank() != 0) s_->collider_cells.tests = s_->collider_cells.unculled = 0;
}

Partition* World::partition() { return s_->part.get(); }

bool World::collect_parts(bool particles) {
  return s_->part ? s_->part->collect(*s_, particles) : true;
}

void World::release_parts() {
  if (s_->part) s_->part->release(*s_);
}
const SceneDef& World::scene() const { return s_->scene; }
const std::shared_ptr<const CompiledScene>& World::compiled() const { return s_->compiled; }
const Particles& World::particles() const { return s_->particles; }
Particles& World::edit_particles() { return s_->particles; }

Vec3 World::vorticity(std::size_t i) const {
  const StepScratch& s = s_->scratch;
  return {s.wx.at(i), s.wy.at(i), s.wz.at(i)};
}
double World::rest_number_density() const { return s_->rest_number_density; }
double World::time() const { return s_->time; }
uint64_t World::step_count() const { return s_->steps; }
double World::last_dt() const { return s_->last_dt; }
const Profile& World::profile() const { return s_->profile; }
void World::reset_profile() { s_->profile = Profile{}; }

double World::mean_neighbours() const {
  const WorldState& w = *s_;
  return w.neighbour_particles ? static_cast<double>(w.neighbour_sum) / static_cast<double>(w.neighbour_particles) : 0.0;
}

uint32_t World::max_neighbours() const { return s_->neighbour_max; }

uint64_t World::pressure_iterations() const {
  return s_->dfsph_divergence_iterations + s_->dfsph_density_iterations;
}

SolverStats World::take_solver_stats() {
  const SolverTally t = std::exchange(s_->tally, {});
  return {t.steps, t.divergence_iterations, t.density_iterations, t.density_error};
}

float World::collider_distance(std::size_t c, Vec3 p) const { return s_->colliders.at(c).distance(p); }

std::vector<ColliderTake> World::collider_takes() const {
  std::vector<ColliderTake> out;
  for (const ColliderLedger& l : s_->ledgers) out.push_back({l.deposited, l.filtered});
  return out;
}

std::vector<DepositPoint> World::deposits(std::size_t c) const {
  std::vector<DepositPoint> out;
  const Collider& col = s_->colliders.at(c);
  for (const auto& [key, bin] : s_->ledgers.at(c).bins) {
    const double inv = bin.mass > 0 ? 1.0 / bin.mass : 0.0;
    const Vec3 rest{static_cast<float>(bin.x * inv), static_cast<float>(bin.y * inv), static_cast<float>(bin.z * inv)};
    out.push_back({col.to_world(rest), bin.mass});
  }
  return out;
}

AerosolBalance World::aerosol_balance() const {
  AerosolBalance b = aerosol_ledger();
  b.airborne = airborne_aerosol(*s_);
  return b;
}

AerosolBalance World::aerosol_ledger() const {
  const WorldState& w = *s_;
  AerosolBalance b{w.aerosol.emitted, 0, 0, 0, w.aerosol.retired};
  for (const ColliderLedger& l : w.ledgers) {
    b.deposited += l.deposited;
    b.filtered += l.filtered;
  }
  return b;
}

std::vector<std::vector<Vec3>> World::collider_surfaces(int resolution) const {
  std::vector<std::vector<Vec3>> all;
  for (std::size_t c = 0; c < scene().colliders.size(); ++c) all.push_back(collider_surface(c, resolution));
  return all;
}

std::vector<Vec3> World::collider_surface(std::size_t c, int resolution) const {
  const DomainDef& d = s_->scene.domain;
  return surface_points(s_->colliders.at(c), Aabb{d.min, d.max}, resolution);
}

CullingCount World::culling() const { return {s_->collider_cells.tests, s_->collider_cells.unculled}; }

std::vector<std::string> World::take_warnings() { return std::exchange(s_->warnings, {}); }

std::size_t World::memory_bytes() const {
  const WorldState& w = *s_;
  std::size_t b = w.particles.memory_bytes();
  auto add = [&b](const auto& v) { b += v.capacity() * sizeof(v[0]); };
  add(w.grid.begin); add(w.grid.end);
  add(w.grid_scratch.keys); add(w.grid_scratch.keys_tmp);
  add(w.grid_scratch.order); add(w.grid_scratch.order_tmp); add(w.grid_scratch.permute);
  for (const auto* v : {&w.scratch.ax, &w.scratch.ay, &w.scratch.az, &w.scratch.dtemp, &w.scratch.wx,
                        &w.scratch.wy, &w.scratch.wz, &w.scratch.wmag, &w.scratch.inv_delta, &w.scratch.p_d2,
                        &w.scratch.alpha, &w.scratch.bdelta, &w.scratch.bgx, &w.scratch.bgy, &w.scratch.bgz,
                        &w.scratch.bgv}) add(*v);
  add(w.scratch.takes);
  add(w.collider_cells.mask); add(w.collider_cells.marked);
  for (const auto& v : w.scratch.dfraction) add(v);
  for (const auto& v : w.scratch.neighbours) add(v);
  add(w.scratch.dfsph.inv_d); add(w.scratch.dfsph.beta); add(w.scratch.dfsph.error);
  add(w.scratch.dfsph.rate); add(w.scratch.dfsph.predicted); add(w.scratch.dfsph.kept_v);
  add(w.scratch.dfsph.pos4); add(w.scratch.dfsph.vel4); add(w.scratch.dfsph.delta);
  const CoarseScratch& coarse = w.scratch.dfsph.coarse;
  add(coarse.of); add(coarse.slot_of); add(coarse.slot_c);
  for (const auto* v : {&coarse.a, &coarse.b, &coarse.x, &coarse.r, &coarse.p, &coarse.q, &coarse.z}) add(*v);
  b += coarse.sums.memory_bytes();
  for (const FixedSums& t : coarse.thread_sums) b += t.memory_bytes();
  for (const SolveLists& l : w.scratch.dfsph.lists) {
    add(l.list); add(l.count);
  }
  add(w.scratch.keep);
  add(w.band.dist2); add(w.band.taken); add(w.band.near_taken); add(w.band.steps); add(w.band.keep); add(w.band.filled); add(w.band.fill);
  for (const auto* v : {&w.band.cell_start, &w.band.cell_order, &w.band.cell, &w.band.next}) add(*v);
  for (const auto& q : w.band.buckets) add(q);
  for (const auto* v : {&w.cells.count, &w.cells.x, &w.cells.y, &w.cells.z, &w.cells.vx, &w.cells.vy,
                        &w.cells.vz, &w.cells.temperature, &w.cells.number_density, &w.cells.pressure,
                        &w.cells.omega_mag, &w.cells.mass, &w.cells.alpha}) add(*v);
  return b;
}

}  // namespace wisp
