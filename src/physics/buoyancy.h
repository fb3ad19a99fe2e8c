#pragma once
// Buoyancy as the reduced gravity of an ideal-gas parcel in still air in
// hydrostatic balance (physics.md section 2): a = g (1 - rho_a / rho_p), with
// rho_a / rho_p from gas.h. Hot parcels rise; cold or heavy ones (CO2, laden
// with droplets) sink; a parcel of air at ambient temperature hovers. Smoke
// feels this instead of g itself; `scale` (solver.buoyancy_scale, default 1)
// is for art direction only.

#include "wisp/gas.h"
#include "wisp/vec3.h"

namespace wisp {

inline Vec3 buoyancy_acceleration(Vec3 gravity, float ambient_over_parcel, float scale) {
  return gravity * (scale * (1.0f - ambient_over_parcel));
}

}  // namespace wisp
