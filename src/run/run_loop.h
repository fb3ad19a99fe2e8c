#pragma once
// What run_scene's frame loop shares with the other processes of a spread
// run (src/mpi/), which must step and stop where it does.

#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "wisp/run.h"

namespace wisp {

// The scene with output.frames replaced by `frames` when given.
std::shared_ptr<const CompiledScene> with_frames(std::shared_ptr<const CompiledScene> scene,
                                                 const std::optional<int>& frames);

// A run whose time no longer advances would loop for ever: t + dt == t once
// dt is below t's precision, or a step so short no run finishes. Checked
// after every step.
struct StallWatch {
  double last_time = -1;
  std::string why;
  bool stalled(double time, double dt) {
    if (time == last_time) {
      why = fmt::format("the time stopped advancing: t + dt == t at t = {:.6g} s with dt = {:.3g} s", time, dt);
    } else if (dt < kMinTimeStep) {
      why = fmt::format("the time step fell to {:.3g} s at t = {:.6g} s, below the {:.0e} s under which no run "
                        "finishes", dt, time, kMinTimeStep);
    }
    last_time = time;
    return !why.empty();
  }
};

// The error a stalled run stops with.
Error stall_error(const SceneDef& scene, double time, int frame, const std::string& why);

}  // namespace wisp
