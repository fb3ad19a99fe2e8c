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
    // Each particle's molar mass and loading from its own fractions only: a
    // pass over all of them would also round the others' anew, which a part
    // of a spread simulation with none to turn would not (sim/partition.h).
    for (uint32_t i = 0; i < P.n; ++i) {
      if (P.age[i] >= P.lifetime[i]) {
        turn_into_air(w, i);
        update_mixture_state(w, i, i + 1);
      }
    }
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
      if (!w.scratch.keep[i]) count_retired(w, aerosol_mass(w, i), true);
    }
  }
  w.particles.compact(w.scratch.keep);
}

}  // namespace wisp
