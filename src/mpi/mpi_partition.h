#pragma once
// sim/partition.h over MPI: the particles of one simulation spread over the
// processes of a communicator by ranges of their cells' sort keys, balanced
// by particle count at every step.

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/partition.h"

namespace wisp {

// Bytes and messages one process sent in its exchanges, since the start.
struct ExchangeTally {
  uint64_t steps = 0;
  uint64_t bytes_sent = 0;
  uint64_t messages_sent = 0;
  uint64_t ghosts = 0;     // ghost copies sent to other processes, summed over steps
  uint64_t migrated = 0;   // particles sent to a new owner
};

class MpiPartition final : public Partition {
 public:
  explicit MpiPartition(MPI_Comm comm);

  void exchange(WorldState& w) override;
  uint64_t sum(uint64_t local) override;
  uint64_t prefix(uint64_t local) override;
  void prefix(uint64_t* values, int count) override;
  void sum(uint64_t* values, int count) override;
  double min(double local) override;
  std::vector<std::byte> gather_on_last(const std::vector<std::byte>& mine) override;
  float max(float local) override;
  Status agree(Status local) override;
  void send_to_ghosts(WorldState& w, std::span<float* const> values) override;
  void take_from_owners() override;
  const std::vector<uint8_t>& copied(WorldState& w) override;
  bool collect(WorldState& w, bool particles) override;
  void release(WorldState& w) override;
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  const ExchangeTally& tally() const { return tally_; }

  // Cells of other processes' particles each process holds copies of, round
  // its own: its particles' neighbours are within one cell. What the
  // neighbour passes compute for those copies comes from their owners
  // (Partition::refresh_ghosts) rather than from a second ring of them.
  static constexpr int kHaloCells = 1;

 private:
  int owner(uint64_t key) const;
  // Sends each process its bytes (out_); what each sent this one lands in
  // in_, in rank order, with its byte counts in in_counts_.
  void all_to_all();
  // Which runs of particles refresh_ghosts sends each process and takes from
  // each, from the grid of this step (once a step, on the first refresh).
  void plan_refresh(const WorldState& w);

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  std::vector<uint64_t> bucket_count_;  // the keys of each bucket, over every process (kept between steps)
  std::vector<uint64_t> splits_;  // the first key of each process's range, and one past the last's
  ExchangeTally tally_;
  // The exchange's buffers, kept from step to step: a fresh one each step
  // costs its pages again, and the transport its setup (a third of the step
  // at a million particles).
  std::vector<std::vector<std::byte>> out_;
  std::vector<std::byte> flat_, in_;
  std::vector<int> in_counts_;
  std::vector<std::vector<uint32_t>> rows_;
  std::vector<std::vector<std::vector<uint32_t>>> thread_rows_;  // each thread's rows_, joined into rows_
  std::vector<uint32_t> key_, seq_;
  std::vector<uint8_t> keep_;
  struct Run {
    uint32_t begin, count;
  };
  std::vector<std::vector<Run>> give_, take_;  // by process
  std::vector<std::size_t> give_count_, take_count_;  // particles in each process's runs
  uint64_t planned_step_ = UINT64_MAX;          // tally_.steps of the plan
  std::vector<uint8_t> copied_;                 // the owned particles in give_'s runs
  // A refresh under way: what each process sends this one, the requests,
  // and the arrays its values go to.
  std::vector<std::vector<std::byte>> from_;
  std::vector<MPI_Request> requests_;
  std::vector<float*> taking_;
  // What collect() replaced on the first process, put back by release().
  std::size_t own_count_ = 0;
  bool collected_ = false;
  uint64_t own_neighbour_sum_ = 0, own_tests_ = 0, own_unculled_ = 0;
  uint32_t own_neighbour_max_ = 0;
  std::size_t own_neighbour_particles_ = 0;
  float own_max_accel_ = 0;
};

}  // namespace wisp
