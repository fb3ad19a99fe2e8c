#pragma once
// Running a scene to its outputs: frames/frame_NNNNN.ply, stats.jsonl,
// scene.resolved.json and previews/frame_NNNNN.png in one folder.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wisp/compiled_scene.h"
#include "wisp/error.h"
#include "wisp/profile.h"
#include "wisp/scene.h"

namespace wisp {

struct RunProgress {
  int frame = 0;           // just written
  int frames = 0;          // last frame number
  double time = 0;         // s, simulated
  double end_time = 0;     // s
  std::size_t particles = 0;
  uint64_t steps = 0;
  double wall_seconds = 0;
};

// The shortest time step a run goes on with (s). A smoke scene's step is
// milliseconds; one below a nanosecond comes from a speed or a fixed step no
// run finishes with, and the run stops (a diverged error) rather than loop.
constexpr double kMinTimeStep = 1e-9;

class World;
class Partition;
class SceneGeometry;
struct FrameStats;

// The frame files beside the particle file that a spread run's processes
// make together: pictures and the VDB grid (each process splats its own
// particles), and the VTK particle file (each writes its own rows).
enum class FrameFile { preview, render, vdb, vtk };

// The other processes of a run spread over several (src/mpi/, `mpirun -np N
// wisp run`): the first process runs run_scene and decides what is written;
// the others step beside it and hear from it here, so that none is left
// waiting when it stops. Each frame's particle file and stats every process
// writes and sums its own share of, and each checkpoint, and the VTK
// exports; each picture (previews, renders, VDB grids) every process splats
// its own particles into and the first joins and writes. No particle is
// gathered on one process.
class RunPeers {
 public:
  virtual ~RunPeers() = default;
  // Once, before the world is built (every process builds its share at
  // once): the folder is ready, or the run failed before (the others then
  // stop with the same error).
  virtual void ready(const Status& status) = 0;
  // This process's part of the world (World(scene, part)).
  virtual std::unique_ptr<Partition> partition() = 0;
  // Once, before the first step, after frame 0's files (frame_written): the
  // run starts at first_frame, or failed before. When resuming, `resumed`
  // holds the whole state the run continues from, of which each process
  // (this one too) is given its share.
  virtual void started(const Status& status, int first_frame, World* resumed) = 0;
  // Before a frame's outputs (World::collect_parts(false)): the ledgers and
  // counts of the whole simulation on the first process.
  virtual void gather(World& world) = 0;
  // The frame's particle file, every process writing its own particles;
  // the file's size.
  virtual Expected<std::size_t> write_frame(const std::string& path, const World& world) = 0;
  // A checkpoint at `frame`, every process writing its own particles' part
  // (the ledgers and counts gathered); the file's size.
  virtual Expected<std::size_t> write_checkpoint(const std::string& path, int frame, const World& world) = 0;
  // A frame's file at path of every process's particles: a picture, which
  // each process splats its own particles into and the first joins
  // (PieceJoin) and writes, or a VTK file, which every process writes its
  // own rows of.
  virtual Status write_frame_file(FrameFile what, const std::string& path, const World& world,
                                  SceneGeometry& geometry) = 0;
  // The stats line's particle figures of every process's particles.
  virtual FrameStats measure(const World& world) = 0;
  // After each frame's files, frame 0's too: whether they were written.
  virtual void frame_written(const Status& status) = 0;
  // The signal any process was asked to stop by (0: none), the same on all.
  virtual int stop_signal(int local) = 0;
};

struct RunOptions {
  std::string out_dir;                 // created if missing
  std::optional<int> frames;           // overrides output.frames
  int threads = 0;                     // 0 = every core
  std::function<void(const RunProgress&)> on_frame;  // after each frame is written
  std::function<void(const std::string&)> on_warning;  // what the simulation warns of, as it happens
  // Continue the run in out_dir from its last good checkpoint instead of
  // starting afresh: the frames after it come out byte-identical to an
  // uninterrupted run's.
  bool resume = false;
  // A new run refuses a folder that holds files wisp did not write (they are
  // named in the error); with force it writes beside them, touching none of
  // them. A resume refuses a run whose stats or frames before the checkpoint
  // are missing or damaged; with force it warns and goes on without them.
  bool force = false;
  // Asked after every step: when it returns a signal number, the run writes a
  // checkpoint of where it is (mid-frame) and returns with stopped_by set.
  std::function<int()> stop_requested;
  // Free bytes on the disk that holds a path; free_disk_bytes() unless set
  // (tests stand in for a filling disk). Asked before each frame: a run stops
  // (an io error) while there is still room for a checkpoint, rather than
  // when a write fails.
  std::function<std::size_t(const std::string&)> free_disk;
  // A run spread over processes: the others (null: this is the only one).
  RunPeers* peers = nullptr;
};

struct RunSummary {
  int frames_written = 0;  // frame files written by this call, frame 0 included
  int resumed_from = -1;   // the checkpoint's frame when resuming
  int stopped_by = 0;      // the signal number stop_requested gave, 0 = ran to the end
  double stopped_at = 0;   // s, simulated time of the checkpoint it then wrote
  uint64_t steps = 0;
  double wall_seconds = 0;
  Profile profile;
  std::vector<std::string> warnings;  // everything on_warning was given
};

// What a run spread over processes (RunOptions::peers) cannot do yet: a band
// of air round the smoke (each process would find it round its own smoke
// alone). Refused at its JSON pointer; run_scene refuses it too.
Status refuse_spread(const SceneDef& scene);

// Fails with Error::Kind::io when an output cannot be written and with
// Error::Kind::diverged when the simulation blows up; frames written before
// a failure stay whole and valid.
Expected<RunSummary> run_scene(std::shared_ptr<const CompiledScene> scene, const RunOptions& options);

// The file names of frame k.
std::string frame_file_name(int frame);    // frame_00012.ply
std::string preview_file_name(int frame);  // frame_00012.png
std::string checkpoint_file_name(int frame);  // checkpoint_00012.wisp

// Sets the number of threads the simulation uses (0 = every core).
void set_threads(int threads);

}  // namespace wisp
