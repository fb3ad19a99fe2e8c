// A run spread over processes (wisp/spread.h): the first process runs
// run_scene with MpiPeers as its RunPeers; the others build the world and
// step beside it here, calling the world's collective steps in the same
// order, and hear from it at the start and at each frame, frame 0 too.
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "mpi/mpi_partition.h"
#include "mpi/spread_frame_files.h"
#include "mpi/spread_output.h"
#include "run/run_loop.h"
#include "wisp/io.h"
#include "wisp/spread.h"
#include "wisp/world.h"

namespace wisp {
namespace {

// A Status from one process to all: -1 for none, else the kind, then its texts.
Status send_status(Status s, MPI_Comm comm) {
  int kind = s ? static_cast<int>(s->kind) : -1;
  MPI_Bcast(&kind, 1, MPI_INT, 0, comm);
  if (kind < 0) return std::nullopt;
  Error e = s ? *s : Error{};
  e.kind = static_cast<Error::Kind>(kind);
  e.where = broadcast_string(e.where, 0, comm);
  e.message = broadcast_string(e.message, 0, comm);
  return e;
}

// What the first process asks of the others at a frame, each a collective
// step they take beside it (MpiPeers::serve), until the frame is done.
enum class FrameOp : int { gather, write_frame, write_checkpoint, write_frame_file, measure, done };

class MpiPeers final : public RunPeers {
 public:
  explicit MpiPeers(MPI_Comm comm) : comm_(comm) {}

  void ready(const Status& status) override { (void)send_status(status, comm_); }
  Status wait_ready() { return send_status(std::nullopt, comm_); }
  std::unique_ptr<Partition> partition() override { return std::make_unique<MpiPartition>(comm_); }

  void started(const Status& status, int first_frame, World* resumed) override {
    (void)exchange_start(status, first_frame, resumed, nullptr);
  }
  // The others' side of started(): the outcome, and the state to continue from.
  Expected<int> wait_start(World& world) {
    int first = 0;
    return exchange_start(std::nullopt, first, nullptr, &world);
  }

  void gather(World& world) override {
    ask(FrameOp::gather);
    (void)world.collect_parts(false);
  }
  Expected<std::size_t> write_frame(const std::string& path, const World& world) override {
    ask(FrameOp::write_frame, 0, path);
    std::size_t bytes = 0;
    if (Status e = write_ply_spread(path, world.particles(), comm_, &bytes)) return *e;
    return bytes;
  }
  Expected<std::size_t> write_checkpoint(const std::string& path, int frame, const World& world) override {
    ask(FrameOp::write_checkpoint, frame, path);
    std::size_t bytes = 0;
    if (Status e = write_checkpoint_spread(path, frame, scene_fingerprint(world.scene()), world, comm_, &bytes)) {
      return *e;
    }
    return bytes;
  }
  Status write_frame_file(FrameFile what, const std::string& path, const World& world, SceneGeometry& geometry) override {
    ask(FrameOp::write_frame_file, static_cast<int>(what), path);
    return write_frame_file_spread(what, path, world, &geometry, comm_);
  }
  FrameStats measure(const World& world) override {
    ask(FrameOp::measure);
    return measure_spread(world.particles(), world.scene(), comm_);
  }
  void frame_written(const Status& status) override {
    ask(FrameOp::done);
    (void)send_status(status, comm_);
  }
  // The others' side of a frame: each step the first process asks for, to
  // its end, and whether its files were written.
  Status serve(World& world) {
    for (;;) {
      int head[2] = {0, 0};
      MPI_Bcast(head, 2, MPI_INT, 0, comm_);
      const std::string text = broadcast_string(std::string(), 0, comm_);
      switch (static_cast<FrameOp>(head[0])) {
        case FrameOp::gather: (void)world.collect_parts(false); break;
        case FrameOp::write_frame: (void)write_ply_spread(text, world.particles(), comm_, nullptr); break;
        case FrameOp::write_checkpoint:
          (void)write_checkpoint_spread(text, head[1], scene_fingerprint(world.scene()), world, comm_, nullptr);
          break;
        case FrameOp::write_frame_file:
          (void)write_frame_file_spread(static_cast<FrameFile>(head[1]), text, world, nullptr, comm_);
          break;
        case FrameOp::measure: (void)measure_spread(world.particles(), world.scene(), comm_); break;
        case FrameOp::done: return send_status(std::nullopt, comm_);
      }
    }
  }

  int stop_signal(int local) override {
    int any = local;
    MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, comm_);
    return any;
  }

 private:
  Expected<int> exchange_start(const Status& status, int first_frame, World* resumed, World* into) {
    if (Status e = send_status(status, comm_)) return *e;
    int head[2] = {first_frame, resumed != nullptr ? 1 : 0};
    MPI_Bcast(head, 2, MPI_INT, 0, comm_);
    if (head[1] == 0) return head[0];
    // Each process is sent its run of the particles, in process order, and
    // loads it as its share; the first keeps its own.
    int rank = 0, size = 1;
    MPI_Comm_rank(comm_, &rank);
    MPI_Comm_size(comm_, &size);
    std::string mine;
    if (rank == 0) {
      const std::size_t n = resumed->particles().size(), parts = static_cast<std::size_t>(size);
      for (int r = 1; r < size; ++r) {
        const auto k = static_cast<std::size_t>(r);
        send_bytes(resumed->save_state_rows(n * k / parts, n * (k + 1) / parts), r);
      }
      mine = resumed->save_state_rows(0, n / parts);
    } else {
      mine = receive_bytes(0);
    }
    World& world = rank == 0 ? *resumed : *into;
    if (Status e = agree_status(world.load_share(mine), comm_)) return *e;
    return head[0];
  }

  // Bytes to one process, in pieces a count of int can give.
  void send_bytes(const std::string& bytes, int to) {
    auto n = static_cast<uint64_t>(bytes.size());
    MPI_Send(&n, 1, MPI_UINT64_T, to, 0, comm_);
    for (uint64_t at = 0; at < n; at += kPiece) {
      MPI_Send(bytes.data() + at, static_cast<int>(std::min(kPiece, n - at)), MPI_CHAR, to, 0, comm_);
    }
  }
  std::string receive_bytes(int from) {
    uint64_t n = 0;
    MPI_Recv(&n, 1, MPI_UINT64_T, from, 0, comm_, MPI_STATUS_IGNORE);
    std::string bytes(static_cast<std::size_t>(n), '\0');
    for (uint64_t at = 0; at < n; at += kPiece) {
      MPI_Recv(bytes.data() + at, static_cast<int>(std::min(kPiece, n - at)), MPI_CHAR, from, 0, comm_,
               MPI_STATUS_IGNORE);
    }
    return bytes;
  }
  static constexpr uint64_t kPiece = uint64_t{1} << 30;

  void ask(FrameOp op, int flag = 0, const std::string& text = std::string()) {
    int head[2] = {static_cast<int>(op), flag};
    MPI_Bcast(head, 2, MPI_INT, 0, comm_);
    (void)broadcast_string(text, 0, comm_);
  }

  MPI_Comm comm_;
};

// The frame loop of run_scene, less its files.
Expected<RunSummary> follow(std::shared_ptr<const CompiledScene> compiled, const RunOptions& opt, MpiPeers& peers) {
  compiled = with_frames(std::move(compiled), opt.frames);
  const SceneDef& scene = compiled->def();
  set_threads(opt.threads);
  if (Status e = peers.wait_ready()) return *e;
  World world(compiled, peers.partition());
  if (Status e = peers.serve(world)) return *e;  // frame 0's files
  auto first = peers.wait_start(world);
  if (!first) return first.error();
  RunSummary summary;
  int signal = 0;
  StallWatch stall;
  const std::function<bool()> should_stop = [&] {
    if (stall.stalled(world.time(), world.last_dt())) return true;
    signal = peers.stop_signal(opt.stop_requested ? opt.stop_requested() : 0);
    return signal != 0;
  };
  for (int f = *first; f <= scene.output.frames; ++f) {
    const double t = f / static_cast<double>(scene.output.fps);
    if (Status e = world.advance_to(t, should_stop)) return *e;
    if (!stall.why.empty()) return stall_error(scene, world.time(), f, stall.why);
    const bool stopped = world.time() < t;
    if (Status e = peers.serve(world)) return *e;
    if (stopped) {
      summary.stopped_by = signal;
      summary.stopped_at = world.time();
      break;
    }
  }
  summary.steps = world.step_count();
  return summary;
}

int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : 0;
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  // How many the launcher started: Open MPI's mpirun, a PMI launcher, or
  // Slurm's srun (its job step's tasks).
  const int launched =
      std::max({env_int("OMPI_COMM_WORLD_SIZE"), env_int("PMI_SIZE"), env_int("SLURM_STEP_NUM_TASKS")});
  if (launched <= 1) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  started_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

bool MpiSession::all(bool ok) const {
  if (!started_) return ok;
  int v = ok ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return v != 0;
}

MpiSession::~MpiSession() {
  if (started_) MPI_Finalize();
}

Expected<RunSummary> run_scene_spread(std::shared_ptr<const CompiledScene> scene, const RunOptions& options,
                                      const MpiSession& session) {
  if (!session.active()) return run_scene(std::move(scene), options);
  MpiPeers peers(MPI_COMM_WORLD);
  if (session.rank() != 0) return follow(std::move(scene), options, peers);
  RunOptions opt = options;
  opt.peers = &peers;
  return run_scene(std::move(scene), opt);
}

}  // namespace wisp
