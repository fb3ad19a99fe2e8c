// Stage: retirement. Particles past their lifetime, and those that left the
// domain through an open face, are removed; the survivors keep their order.
// In air mode a smoke particle at the end of its lifetime becomes air instead
// (sim/air.h), since the volume it fills must stay filled, and particles leave
// through the far side of an open face's buffer (sim/open_faces.h).
#include "sim/air.h"
#include "sim/deposits.h"
#include "sim/open_faces.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {

void retire(WorldState& w) {
  ParticleView P(w);
  const DomainDef& d = w.scene.domain;
  const bool air = w.air >= 0;
  const float reach = w.open.active ? w.open.depth : 0.0f;
  if (air) {
    bool changed = false;
    for (uint32_t i = 0; i < P.n; ++i) {
      if (P.age[i] >= P.lifetime[i]) {
        turn_into_air(w, i);
        changed = true;
      }
    }
    if (changed) update_mixture_state(w, 0, P.n);
  }
  uint32_t removed = 0;
#pragma omp parallel for schedule(static) reduction(+ : removed)
  for (uint32_t i = 0; i < P.n; ++i) {
    const bool keep = P.age[i] < P.lifetime[i] && !past_buffers(d, reach, {P.x[i], P.y[i], P.z[i]});
    w.scratch.keep[i] = keep ? 1 : 0;
    removed += keep ? 0 : 1;
  }
  if (removed == 0) return;
  if (!w.mixture.aerosols.empty()) {
    for (uint32_t i = 0; i < P.n; ++i) {
      if (w.scratch.keep[i]) continue;
      if (w.part) {
        w.retire_events.push_back({w.steps, aerosol_mass(w, i)});
      } else {
        w.aerosol.retired += aerosol_mass(w, i);
      }
    }
  }
  w.particles.compact(w.scratch.keep);
}

}  // namespace wisp
