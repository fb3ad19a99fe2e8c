#pragma once
// Cooling toward ambient (entrainment and radiation): dT/dt = -c_T (T - T_a).

namespace wisp {

inline float cooling_rate(float temperature, float ambient, float rate) {
  return -rate * (temperature - ambient);
}

}  // namespace wisp
