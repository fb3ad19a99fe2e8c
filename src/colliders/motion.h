#pragma once
// Kinematic collider motion: where the collider is at a time, and how fast its
// surface moves there. A pose maps the collider's rest placement (as the scene
// gives it) to where it is now:
//   world = pivot + translation + rotate(rotation, rest - pivot).

#include "wisp/quat.h"
#include "wisp/scene.h"

namespace wisp {

struct MotionState {
  Quat rotation;
  Vec3 translation{0, 0, 0};
  Vec3 velocity{0, 0, 0};          // m/s, of the pivot
  Vec3 angular_velocity{0, 0, 0};  // rad/s, world frame
};

// The pose and its rates at time t. Keyframes: linear interpolation (and
// slerp), or "smooth", which eases in and out of every key (smoothstep in
// time) so the collider starts and stops without a jolt.
MotionState motion_at(const MotionDef& m, double t);

}  // namespace wisp
