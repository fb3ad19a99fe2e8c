#pragma once
// Buoyancy as the reduced gravity of an ideal-gas parcel in still air in
// hydrostatic balance (docs/physics): a = g (1 - rho_a / rho_p). With the
// molar mass of air, rho_a / rho_p = T / T_a, so a = g (1 - T / T_a): hot
// parcels rise, cold ones sink, and there is no free parameter. Smoke feels
// this instead of g itself. The compositions issue adds molar mass and aerosol
// loading to rho_p.

#include "wisp/vec3.h"

namespace wisp {

inline Vec3 buoyancy_acceleration(Vec3 gravity, float temperature, float ambient_temperature,
                                  float scale) {
  return gravity * (scale * (1.0f - temperature / ambient_temperature));
}

}  // namespace wisp
