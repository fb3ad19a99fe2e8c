#pragma once
// One run spread over several processes, on one machine or many, with MPI:
// `mpirun -np N wisp run SCENE`. Built when Open MPI is found (WISP_MPI;
// src/mpi/); every process runs the same command, the first writes the
// files, and they come out byte-identical to a single process's.

#include <memory>

#include "wisp/bench.h"
#include "wisp/compiled_scene.h"
#include "wisp/error.h"
#include "wisp/run.h"
#include "wisp/scene.h"

namespace wisp {

// MPI for the life of a program: started only when mpirun launched the
// process among others (its environment says how many), so a plain `wisp`
// never starts it.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  bool active() const { return size_ > 1; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Whether every process says ok (true when not active): a step that can
  // fail on one process alone (reading the scene) is agreed on before the
  // run starts, so that none waits for one that has stopped.
  bool all(bool ok) const;

 private:
  bool started_ = false;
  int rank_ = 0, size_ = 1;
};

// run_scene on every process of the session; the first reports and writes
// the files, the frames and checkpoints with the others, which return the
// same outcome.
Expected<RunSummary> run_scene_spread(std::shared_ptr<const CompiledScene> scene, const RunOptions& options,
                                      const MpiSession& session);

// The block benchmark spread over the session's processes, `config.threads`
// threads each (wisp bench --suite mpi, under mpirun); the figures are the
// whole block's, the step the slowest process's.
BenchResult run_spread_block_bench(const BenchConfig& config);

}  // namespace wisp
