// World::save_state and load_state: the state a run continues from, byte for
// byte. The particles keep their order (the grid's sort is stable, so the
// order decides the next steps' rounding), and everything the next step reads
// from the last one is kept: the emitters' random streams and fractional
// counts, the time, and the largest acceleration, which bounds the next step.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "sim/world_state.h"
#include "wisp/world.h"

namespace wisp {
namespace {

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void bytes(const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }
  void text(const std::string& s) {
    put(static_cast<uint32_t>(s.size()));
    out += s;
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <class T>
  T get() {
    T v{};
    take(&v, sizeof v);
    return v;
  }
  void take(void* p, std::size_t n) {
    if (n > in_.size() - at_) throw std::string("it ends early");
    std::memcpy(p, in_.data() + at_, n);
    at_ += n;
  }
  std::string text() {
    const auto n = get<uint32_t>();
    if (n > in_.size() - at_) throw std::string("it ends early");
    std::string s(in_.substr(at_, n));
    at_ += n;
    return s;
  }
  bool done() const { return at_ == in_.size(); }
  std::size_t left() const { return in_.size() - at_; }

 private:
  std::string_view in_;
  std::size_t at_ = 0;
};

void* column_data(Particles& P, AttrId a) {
  return const_cast<std::byte*>(std::as_const(P).column_bytes(a).data());
}

// What no step can have produced: the checksum guards against damage, this
// against a checkpoint made by hand, which the next step would trust.
// buffer_depth: air mode's buffers beyond its open faces (sim/open_faces.h),
// where particles lie outside the domain by design.
std::optional<std::string> implausible(const Particles& P, const SceneDef& scene, float buffer_depth) {
  const Particles::Core& c = P.core();
  const auto x = P.f32(c.x), y = P.f32(c.y), z = P.f32(c.z);
  const DomainDef& d = scene.domain;
  Vec3 lo = d.min, hi = d.max;
  for (int f = 0; f < kFaceCount; ++f) {
    const float slack = scene.solver.particle_spacing + (d.is_wall(f) ? 0.0f : buffer_depth);
    const int a = face_axis(f);
    if (face_is_max(f)) {
      hi[a] += slack;
    } else {
      lo[a] -= slack;
    }
  }
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!(x[i] >= lo.x && x[i] <= hi.x && y[i] >= lo.y && y[i] <= hi.y && z[i] >= lo.z && z[i] <= hi.z)) {
      return fmt::format("particle {} lies outside the domain", i);
    }
  }
  const auto comp = P.u8(c.composition);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (comp[i] >= scene.compositions.size()) return fmt::format("particle {} has no composition {}", i, comp[i]);
  }
  if (const AttrId a = P.find("passage"); a < P.attributes().size()) {
    const auto passage = P.u8(a);
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (passage[i] > scene.colliders.size()) return fmt::format("particle {} passes through no collider {}", i, passage[i] - 1);
    }
  }
  for (AttrId a = 0; a < P.attributes().size(); ++a) {
    if (P.attributes()[a].type != AttrType::f32) continue;
    for (float v : P.f32(a)) {
      if (!std::isfinite(v)) return fmt::format("a particle's {} is not finite", P.attributes()[a].name);
    }
  }
  return std::nullopt;
}

}  // namespace

World::StatePieces World::state_pieces(uint64_t particles) const {
  const WorldState& w = *s_;
  StatePieces pieces;
  Writer o;
  o.put(w.time); o.put(w.steps); o.put(w.last_dt); o.put(w.next_id); o.put(w.max_accel);
  o.put(w.neighbour_sum); o.put(w.neighbour_max); o.put(static_cast<uint64_t>(w.neighbour_particles));
  o.put(w.dfsph_divergence_iterations); o.put(w.dfsph_density_iterations);
  if (w.scene.solver.pressure_solver == PressureSolver::dfsph) {
    o.put(w.tally.steps); o.put(w.tally.divergence_iterations); o.put(w.tally.density_iterations);
    o.put(w.tally.density_error);
  }
  o.put(static_cast<uint8_t>(w.particle_limit_reached));
  o.put(static_cast<uint32_t>(w.emitters.size()));
  for (const EmitterState& e : w.emitters) {
    o.put(e.rng.save()); o.put(e.carry); o.put(static_cast<uint8_t>(e.fired)); o.put(e.mass);
  }
  const Particles& P = w.particles;
  o.put(particles);
  o.put(static_cast<uint32_t>(P.attributes().size()));
  pieces.head = std::move(o.out);
  for (const AttrInfo& info : P.attributes()) {
    Writer c;
    c.text(info.name);
    c.put(static_cast<uint8_t>(info.type));
    pieces.before_column.push_back(std::move(c.out));
  }
  Writer t;
  t.put(w.aerosol.emitted); t.put(w.aerosol.retired);
  t.put(static_cast<uint32_t>(w.ledgers.size()));
  for (const ColliderLedger& l : w.ledgers) {
    t.put(l.deposited); t.put(l.filtered);
    t.put(static_cast<uint64_t>(l.bins.size()));
    for (const auto& [key, bin] : l.bins) {
      t.put(key); t.put(bin.mass); t.put(bin.x); t.put(bin.y); t.put(bin.z);
    }
  }
  pieces.tail = std::move(t.out);
  return pieces;
}

std::string World::save_state() const { return save_state_rows(0, s_->particles.size()); }

std::string World::save_state_rows(std::size_t first, std::size_t last) const {
  const Particles& P = s_->particles;
  last = std::min(last, P.size());
  first = std::min(first, last);
  StatePieces pieces = state_pieces(last - first);
  std::string out = std::move(pieces.head);
  for (AttrId a = 0; a < P.attributes().size(); ++a) {
    out += pieces.before_column[a];
    const std::size_t bytes = P.attributes()[a].bytes();
    const auto column = P.column_bytes(a).subspan(first * bytes, (last - first) * bytes);
    out.append(reinterpret_cast<const char*>(column.data()), column.size());
  }
  return out + pieces.tail;
}

Status World::load_share(std::string_view bytes) {
  if (Status e = load_state(bytes)) return e;
  s_->replicated_all = false;
  return std::nullopt;
}

Status World::load_state(std::string_view bytes) {
  WorldState& w = *s_;
  auto refuse = [](const std::string& why) {
    return Error{Error::Kind::invalid_input, "checkpoint", "does not fit this scene: " + why};
  };
  try {
    Reader in(bytes);
    WorldState next;  // the scalars, applied only once everything has read
    next.time = in.get<double>(); next.steps = in.get<uint64_t>(); next.last_dt = in.get<double>();
    next.next_id = in.get<uint32_t>(); next.max_accel = in.get<float>();
    next.neighbour_sum = in.get<uint64_t>(); next.neighbour_max = in.get<uint32_t>();
    next.neighbour_particles = static_cast<std::size_t>(in.get<uint64_t>());
    next.dfsph_divergence_iterations = in.get<uint64_t>(); next.dfsph_density_iterations = in.get<uint64_t>();
    if (w.scene.solver.pressure_solver == PressureSolver::dfsph) {
      next.tally.steps = in.get<uint64_t>(); next.tally.divergence_iterations = in.get<uint64_t>();
      next.tally.density_iterations = in.get<uint64_t>(); next.tally.density_error = in.get<double>();
    }
    next.particle_limit_reached = in.get<uint8_t>() != 0;
    if (in.get<uint32_t>() != w.emitters.size()) return refuse("a different number of emitters");
    std::vector<EmitterState> emitters = w.emitters;
    for (EmitterState& e : emitters) {
      e.rng.load(in.get<Pcg32::State>());
      e.carry = in.get<double>(); e.fired = in.get<uint8_t>() != 0; e.mass = in.get<float>();
    }
    for (const EmitterState& e : emitters) {
      if (!std::isfinite(e.carry) || !std::isfinite(e.mass) || e.mass <= 0) return refuse("an emitter's state is not finite");
      // emit() keeps only the fraction of a particle still owed; anything else
      // would ask it for a count no size_t holds.
      if (e.carry < 0 || e.carry >= 1) return refuse("an emitter owes a fraction of a particle outside [0, 1)");
    }
    if (!std::isfinite(next.time) || next.time < 0 || !std::isfinite(next.last_dt) || next.last_dt < 0 ||
        !std::isfinite(next.max_accel) || next.max_accel < 0) {
      return refuse("its time, time step or acceleration is not a finite, positive number");
    }
    const auto n = in.get<uint64_t>();
    Particles& P = w.particles;
    if (in.get<uint32_t>() != P.attributes().size()) return refuse("a different set of particle attributes");
    // Bounds the allocation by what the bytes can hold, before making it.
    std::size_t row_bytes = 0;
    for (const AttrInfo& info : P.attributes()) row_bytes += info.bytes();
    if (row_bytes == 0 || n > in.left() / row_bytes) throw std::string("it ends early");
    Particles loaded = P;
    loaded.resize(static_cast<std::size_t>(n));
    for (AttrId a = 0; a < loaded.attributes().size(); ++a) {
      const AttrInfo& info = loaded.attributes()[a];
      if (in.text() != info.name || in.get<uint8_t>() != static_cast<uint8_t>(info.type)) {
        return refuse(fmt::format("particle attribute {} is not \"{}\"", a, info.name));
      }
      if (n > 0) in.take(column_data(loaded, a), n * info.bytes());
    }
    AerosolLedger aerosol;
    aerosol.emitted = in.get<double>(); aerosol.retired = in.get<double>();
    if (in.get<uint32_t>() != w.ledgers.size()) return refuse("a different number of colliders");
    std::vector<ColliderLedger> ledgers(w.ledgers.size());
    for (ColliderLedger& l : ledgers) {
      l.deposited = in.get<double>(); l.filtered = in.get<double>();
      const auto bins = in.get<uint64_t>();
      constexpr std::size_t kBinBytes = sizeof(int64_t) + 4 * sizeof(double);
      if (bins > in.left() / kBinBytes) throw std::string("it ends early");
      for (uint64_t b = 0; b < bins; ++b) {
        const auto key = in.get<int64_t>();
        DepositBin& bin = l.bins[key];
        bin.mass = in.get<double>(); bin.x = in.get<double>(); bin.y = in.get<double>(); bin.z = in.get<double>();
      }
    }
    if (!in.done()) return refuse("it has bytes beyond its particles and deposits");
    if (auto why = implausible(loaded, w.scene, w.open.active ? w.open.depth : 0.0f)) return refuse(*why);
    w.time = next.time; w.steps = next.steps; w.last_dt = next.last_dt; w.next_id = next.next_id;
    w.max_accel = next.max_accel; w.neighbour_sum = next.neighbour_sum; w.neighbour_max = next.neighbour_max;
    w.neighbour_particles = next.neighbour_particles;
    w.dfsph_divergence_iterations = next.dfsph_divergence_iterations;
    w.dfsph_density_iterations = next.dfsph_density_iterations;
    w.tally = next.tally;
    w.particle_limit_reached = next.particle_limit_reached;
    w.emitters = std::move(emitters);
    w.particles = std::move(loaded);
    w.aerosol = aerosol;
    w.ledgers = std::move(ledgers);
    for (Collider& c : w.colliders) {
      move_collider(c, w.time);
      c.before = c.now;
    }
    // Every process of a spread simulation loads the whole state.
    w.replicated_all = w.part != nullptr;
    w.deposit_events.clear();
    w.retire_events.clear();
  } catch (const std::string& why) {
    return refuse(why);
  }
  return std::nullopt;
}

}  // namespace wisp
