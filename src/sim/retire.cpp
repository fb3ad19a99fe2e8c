// Stage: retirement. Particles past their lifetime, and in an open domain
// those that left it, are removed; the survivors keep their order.
#include "sim/deposits.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {

void retire(WorldState& w) {
  ParticleView P(w);
  const DomainDef& d = w.scene.domain;
  const bool open = d.boundary == Boundary::open;
  uint32_t removed = 0;
#pragma omp parallel for schedule(static) reduction(+ : removed)
  for (uint32_t i = 0; i < P.n; ++i) {
    bool keep = P.age[i] < P.lifetime[i];
    if (open) {
      keep = keep && P.x[i] >= d.min.x && P.x[i] <= d.max.x && P.y[i] >= d.min.y &&
             P.y[i] <= d.max.y && P.z[i] >= d.min.z && P.z[i] <= d.max.z;
    }
    w.scratch.keep[i] = keep ? 1 : 0;
    removed += keep ? 0 : 1;
  }
  if (removed == 0) return;
  if (!w.mixture.aerosols.empty()) {
    for (uint32_t i = 0; i < P.n; ++i) {
      if (!w.scratch.keep[i]) w.aerosol.retired += aerosol_mass(w, i);
    }
  }
  w.particles.compact(w.scratch.keep);
}

}  // namespace wisp
