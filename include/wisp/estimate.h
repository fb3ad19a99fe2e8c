#pragma once
// What a scene will cost, worked out from the scene alone (wisp validate).

#include <cstddef>
#include <string>
#include <vector>

#include "wisp/error.h"
#include "wisp/scene.h"

namespace wisp {

struct SceneEstimate {
  std::size_t peak_particles = 0;  // emitted and alive at once (an upper bound: open borders remove more)
  double peak_time = 0;            // s, when the peak is reached
  std::size_t memory_bytes = 0;    // at the peak, all simulation arrays
  double dt = 0;                   // s, time step for the emitters' speeds at rest density
  double duration = 0;             // s, simulated time
  double steps = 0;                // time steps over the duration at that dt (at least: dt shrinks as smoke speeds
                                   // up); a double, since a scene may ask for more than any integer holds
  std::size_t output_bytes = 0;    // frame files at the peak count, upper bound
  // Things in a valid scene that are probably not what its author meant, each
  // "/json/pointer: what and why" (an emitter outside the domain, one that
  // starts after the run ends, no emitters at all, ...).
  std::vector<std::string> warnings;
};

SceneEstimate estimate(const SceneDef& scene);

// The scene's peak spread over `ranks` processes (mpirun -np N wisp run):
// each process's share of the particles, the ghosts it holds beside them
// (copies of its neighbours' particles one cell deep round its own, with
// each process's part taken as a cube of the particles at the solver's
// spacing, and at most every other particle), and the memory they need. The
// first process also holds the frames' joined pictures (previews, renders,
// VDB grids); no process gathers particles.
struct SpreadEstimate {
  int ranks = 1;
  std::size_t particles_per_rank = 0;
  std::size_t ghosts_per_rank = 0;
  std::size_t memory_per_rank = 0;   // bytes
  std::size_t memory_first_rank = 0; // bytes, with a frame's pictures
};
SpreadEstimate spread_estimate(const SceneDef& scene, const SceneEstimate& estimate, int ranks);

// The most time steps a run may be estimated to need before wisp run refuses
// it (without --force): at a few steps a millisecond, months of computing.
constexpr double kMaxRunSteps = 1e8;

// The steps an estimate counts, as a message says them ("12345", "1.2e+23").
std::string steps_text(double steps);

// When the estimate's steps exceed kMaxRunSteps: what it needs and what to
// change, to follow "SCENE: " in a message or a warning; empty otherwise.
std::string too_many_steps(const SceneDef& scene, const SceneEstimate& estimate);

// Bytes of simulation arrays per particle of the scene (attributes, step scratch, sort
// scratch, the dfsph solves' own), before growth slack; the benchmark reports the
// measured figure.
std::size_t bytes_per_particle(const SceneDef& scene);

// Bytes per particle of the neighbour lists the dfsph solves keep (0 with
// wcsph), with the room they may hold: most of what air mode holds a particle.
std::size_t neighbour_list_bytes_per_particle(const SceneDef& scene);

// Memory this machine has available now (MemAvailable in /proc/meminfo), in
// bytes; 0 when it cannot be told.
std::size_t available_memory_bytes();

// Free bytes for an unprivileged user on the file system that would hold
// `path` (its nearest existing parent folder); 0 when it cannot be told.
std::size_t free_disk_bytes(const std::string& path);

// Whether the machine can take the run: an invalid_input error naming
// scene_path when its estimated steps exceed kMaxRunSteps (a run that would
// never finish), or when the estimated peak memory exceeds the memory available
// (with the estimate and what to change), an io error naming out_dir when the
// estimated frame files exceed its free disk space. Checks what can be told,
// passes the rest.
Status check_resources(const std::string& scene_path, const SceneDef& scene, const SceneEstimate& estimate,
                       const std::string& out_dir);

}  // namespace wisp
