#pragma once
// Linear air drag toward the ambient wind w: a = -c_d (v - w), time constant
// 1/c_d: a particle released at rest reaches w (1 - exp(-c_d t)).

#include "wisp/vec3.h"

namespace wisp {

inline Vec3 drag_acceleration(Vec3 v, Vec3 wind, float drag) { return (v - wind) * -drag; }

}  // namespace wisp
