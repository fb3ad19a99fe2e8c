#include "sim/deposits.h"

#include <cmath>

#include "core/exact_sum.h"
#include "sim/mixture.h"

namespace wisp {
namespace {

// A bin's key: the rest-frame cell of the point, 21 bits per axis.
int64_t bin_key(Vec3 rest, float spacing) {
  int64_t key = 0;
  for (int a = 0; a < 3; ++a) {
    const auto c = static_cast<int64_t>(std::floor(rest[a] / spacing));
    key = (key << 21) | ((c + (int64_t{1} << 20)) & ((int64_t{1} << 21) - 1));
  }
  return key;
}

}  // namespace

void add_deposit(ColliderLedger& ledger, float deposit, float filtered, Vec3 rest, float spacing) {
  ledger.deposited += deposit;
  ledger.filtered += filtered;
  DepositBin& bin = ledger.bins[bin_key(rest, spacing)];
  const double m = static_cast<double>(deposit) + filtered;
  bin.mass += m;
  bin.x += m * rest.x;
  bin.y += m * rest.y;
  bin.z += m * rest.z;
}

AerosolColumns aerosol_columns(WorldState& w) {
  AerosolColumns a{w.particles.f32(w.mixture.mass).data(), {}, {}};
  for (const auto& ae : w.mixture.aerosols) a.aerosol.push_back(w.particles.f32(ae.attr).data());
  for (const auto& sp : w.mixture.species) a.species.push_back(w.particles.f32(sp.attr).data());
  return a;
}

float aerosol_mass(const WorldState& w, std::size_t i) {
  float f = 0;
  for (const auto& ae : w.mixture.aerosols) f += w.particles.f32(ae.attr)[i];
  return w.particles.f32(w.mixture.mass)[i] * f;
}

void count_retired(WorldState& w, float aerosol, bool removed) {
  if (w.part) {
    w.retire_events.push_back({w.steps, removed ? 1u : 0u, aerosol});
  } else {
    w.aerosol.retired += aerosol;
  }
}

double airborne_aerosol(const WorldState& w) {
  // Exact, as stats.jsonl sums it (io/frame_sums.h).
  WideSum sum;
  for (std::size_t i = 0; i < w.particles.size(); ++i) sum.add(aerosol_mass(w, i));
  return sum.value();
}

void record_deposits(WorldState& w) {
  const StepScratch& s = w.scratch;
  const Particles& P = w.particles;
  const auto& c = P.core();
  const float spacing = w.scene.solver.particle_spacing;
  bool any = false;
  for (uint32_t cell : w.collider_cells.marked) {
    for (uint32_t i = w.grid.begin[cell]; i < w.grid.end[cell]; ++i) {
      for (int t = 0; t < kTakeSlots; ++t) {
        const Take& take = s.takes[kTakeSlots * static_cast<std::size_t>(i) + t];
        if (take.collider == 0 || (take.deposit <= 0 && take.filtered <= 0)) continue;
        any = true;
        const std::size_t k = take.collider - 1u;
        const Vec3 rest = w.colliders[k].to_rest({P.f32(c.x)[i], P.f32(c.y)[i], P.f32(c.z)[i]});
        if (w.part) {
          w.deposit_events.push_back(
              {w.steps, w.grid.frame_linear(cell), take.collider, take.deposit, take.filtered, {rest.x, rest.y, rest.z}});
        } else {
          add_deposit(w.ledgers[k], take.deposit, take.filtered, rest, spacing);
        }
      }
    }
  }
  if (any) update_mixture_state(w, 0, P.size());
}

}  // namespace wisp
