#pragma once
// One part of a simulation spread over processes (src/mpi/): what the time
// step asks of the other parts. A World without one is the whole simulation,
// and none of this is called.
//
// Each process owns the particles whose cells' sort keys (sim/grid.h) lie in
// its range of them, so that the owned particles of all processes, taken in
// process order, are the order one process would sort them in. For the
// neighbour passes it also holds ghosts, copies of the particles of other
// processes in the cells beside its own, so that every pass over its own
// particles sees what one process would see, in the same order, and gives
// the same bits. What a pass computes for the ghosts themselves (density,
// pressure, vorticity, the dfsph solves' values) their owners compute, and
// refresh_ghosts brings it.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "wisp/error.h"

namespace wisp {

struct WorldState;

class Partition {
 public:
  virtual ~Partition() = default;
  // After the emit stage: the global grid frame; particles this process no
  // longer owns sent to their owners, of those from w.replicated_from on
  // (the same on every process) only its own kept; then the ghosts. Sets
  // w.frame and the owned key range.
  virtual void exchange(WorldState& w) = 0;
  // Sums over all processes, and over the processes before this one.
  virtual uint64_t sum(uint64_t local) = 0;
  virtual uint64_t prefix(uint64_t local) = 0;
  // Element by element over the processes before this one, in place.
  virtual void prefix(uint64_t* values, int count) = 0;
  // Element by element over all processes, in place.
  virtual void sum(uint64_t* values, int count) = 0;
  virtual double min(double local) = 0;
  // Every process's bytes on the last, in process order (empty elsewhere).
  virtual std::vector<std::byte> gather_on_last(const std::vector<std::byte>& mine) = 0;
  virtual float max(float local) = 0;
  // The first failure of any process (the lowest rank's), the same on all.
  virtual Status agree(Status local) = 0;
  // The ghosts take their owners' current values of per-particle arrays,
  // indexed as the grid stage sorted the particles: after the density pass,
  // and in the dfsph solves after each pass, whose next reads on the
  // neighbours what it wrote. A ghost's cell holds on this process the
  // particles its owner's does, in the same order, so the values travel
  // cell by cell without indices. In two halves, so that a pass can go on
  // while they travel (sim/pair_loop.h: pass_with_ghost_values): the values
  // are sent with non-blocking messages once the owned particles that
  // `copied` marks have them, and taken when the ghosts are next read.
  void refresh_ghosts(WorldState& w, std::span<float* const> values) {
    send_to_ghosts(w, values);
    take_from_owners();
  }
  virtual void send_to_ghosts(WorldState& w, std::span<float* const> values) = 0;
  virtual void take_from_owners() = 0;
  // Per particle of this step's grid: 1 for an owned particle some other
  // process holds a copy of.
  virtual const std::vector<uint8_t>& copied(WorldState& w) = 0;
  // World::collect_parts and release_parts.
  virtual bool collect(WorldState& w, bool particles) = 0;
  virtual void release(WorldState& w) = 0;
  virtual int rank() const = 0;
  virtual int size() const = 0;
};

// Aerosol events a part of a spread simulation keeps until its frame is
// written, when the first process adds all of them to its ledgers in the
// order one process would have (sim/deposits.h).
struct DepositEvent {
  uint64_t step = 0;
  uint64_t cell = 0;  // in the grid frame's order
  uint8_t collider = 0;
  float deposit = 0, filtered = 0;
  float rest[3] = {0, 0, 0};
};
struct RetireEvent {
  uint64_t step = 0;
  // The retire stage first turns the particles at the end of their lifetime
  // into air (0), then removes those that leave (1).
  uint32_t removed = 0;
  float aerosol = 0;  // kg
};

}  // namespace wisp
