#include "mpi/mpi_partition.h"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "mpi/spread_output.h"
#include "sim/deposits.h"
#include "sim/world_state.h"

namespace wisp {
namespace {

// Keys are counted in buckets of 2^shift keys to choose the ranges: at most
// 2^14 buckets, so a step's count is one 128 kB sum.
constexpr int kBucketBits = 14;

// The frame's cell of a point, as the grid stage computes it.
struct FrameCells {
  Grid g;
  explicit FrameCells(const GridFrame& f) { g.set_frame(f); }
  void cell(float x, float y, float z, int32_t c[3]) const {
    c[0] = g.frame_coord(x, 0);
    c[1] = g.frame_coord(y, 1);
    c[2] = g.frame_coord(z, 2);
  }
};

// Every process's values on the first, in rank order; `counts` (when given)
// gets each one's byte count there.
template <class T>
std::vector<T> gather_pod(const std::vector<T>& mine, int rank, int size, MPI_Comm comm,
                          std::vector<int>* byte_counts = nullptr, int root = 0) {
  const auto bytes = static_cast<int>(mine.size() * sizeof(T));
  std::vector<int> counts(static_cast<std::size_t>(size)), displs(static_cast<std::size_t>(size));
  MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, root, comm);
  std::vector<T> all;
  if (rank == root) {
    int total = 0;
    for (int r = 0; r < size; ++r) {
      displs[static_cast<std::size_t>(r)] = total;
      total += counts[static_cast<std::size_t>(r)];
    }
    all.resize(static_cast<std::size_t>(total) / sizeof(T));
  }
  MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, root, comm);
  if (byte_counts) *byte_counts = std::move(counts);
  return all;
}

}  // namespace

MpiPartition::MpiPartition(MPI_Comm comm) : comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

int MpiPartition::owner(uint64_t key) const {
  // splits_[r] <= key < splits_[r + 1]
  const auto it = std::upper_bound(splits_.begin(), splits_.end(), key);
  return static_cast<int>(it - splits_.begin()) - 1;
}

void MpiPartition::all_to_all() {
  const auto n = static_cast<std::size_t>(size_);
  std::vector<int> out_counts(n), out_displs(n), in_displs(n);
  in_counts_.assign(n, 0);
  std::size_t bytes = 0;
  for (const auto& o : out_) bytes += o.size();
  flat_.resize(bytes);
  std::size_t at = 0;
  for (std::size_t r = 0; r < n; ++r) {
    out_counts[r] = static_cast<int>(out_[r].size());
    out_displs[r] = static_cast<int>(at);
    if (!out_[r].empty()) std::memcpy(flat_.data() + at, out_[r].data(), out_[r].size());
    at += out_[r].size();
    if (r != static_cast<std::size_t>(rank_) && !out_[r].empty()) {
      tally_.bytes_sent += out_[r].size();
      ++tally_.messages_sent;
    }
  }
  MPI_Alltoall(out_counts.data(), 1, MPI_INT, in_counts_.data(), 1, MPI_INT, comm_);
  int total = 0;
  for (std::size_t r = 0; r < n; ++r) {
    in_displs[r] = total;
    total += in_counts_[r];
  }
  in_.resize(static_cast<std::size_t>(total));
  MPI_Alltoallv(flat_.data(), out_counts.data(), out_displs.data(), MPI_BYTE, in_.data(), in_counts_.data(),
                in_displs.data(), MPI_BYTE, comm_);
}

void MpiPartition::exchange(WorldState& w) {
  Particles& P = w.particles;
  const std::size_t n = P.size(), shared = std::min(w.replicated_from, n);
  const auto& core = P.core();
  const float* x = P.f32(core.x).data();
  const float* y = P.f32(core.y).data();
  const float* z = P.f32(core.z).data();

  // The frame one process would build over all the particles: their box
  // (a process without particles adds nothing to it) and their count.
  float lo[3], hi[3];
  particle_bounds(P, lo, hi);
  if (n == 0) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::numeric_limits<float>::max();
      hi[a] = std::numeric_limits<float>::lowest();
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, lo, 3, MPI_FLOAT, MPI_MIN, comm_);
  MPI_Allreduce(MPI_IN_PLACE, hi, 3, MPI_FLOAT, MPI_MAX, comm_);
  const uint64_t total = sum(shared) + (n - shared);
  if (total == 0) {
    for (int a = 0; a < 3; ++a) lo[a] = hi[a] = 0;
  }
  w.frame = grid_frame(lo, hi, static_cast<std::size_t>(total), w.kernel.support);
  const FrameCells cells(w.frame);
  const GridFrame& f = w.frame;

  // Each particle's key; the keys counted in buckets (the shared particles
  // once, by the first process).
  std::vector<uint32_t>& key = key_;
  key.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    int32_t c[3];
    cells.cell(x[i], y[i], z[i], c);
    key[i] = frame_key(c[0], c[1], c[2]);
  }
  const uint32_t key_max = frame_key(f.dims[0] - 1, static_cast<int32_t>(std::bit_ceil(uint32_t(f.dims[1])) - 1),
                                     static_cast<int32_t>(std::bit_ceil(uint32_t(f.dims[2])) - 1));
  const int shift = std::max(0, static_cast<int>(std::bit_width(key_max)) - kBucketBits);
  const std::size_t buckets = (std::size_t{key_max} >> shift) + 1;
  std::vector<uint64_t>& count = bucket_count_;
  count.assign(buckets, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i < shared || rank_ == 0) ++count[key[i] >> shift];
  }
  MPI_Allreduce(MPI_IN_PLACE, count.data(), static_cast<int>(buckets), MPI_UINT64_T, MPI_SUM, comm_);
  // Process r's range starts at the first bucket with r / size of the
  // particles before it.
  splits_.assign(static_cast<std::size_t>(size_) + 1, 0);
  splits_.back() = std::numeric_limits<uint64_t>::max();
  {
    uint64_t before = 0;
    std::size_t b = 0;
    for (int r = 1; r < size_; ++r) {
      while (b < buckets && before * static_cast<uint64_t>(size_) < static_cast<uint64_t>(r) * total) before += count[b++];
      splits_[static_cast<std::size_t>(r)] = static_cast<uint64_t>(b) << shift;
    }
  }
  w.own_key_lo = splits_[static_cast<std::size_t>(rank_)];
  w.own_key_hi = splits_[static_cast<std::size_t>(rank_) + 1];

  // The processes that hold each particle: the owners of the cells within
  // kHaloCells of its own. A row of cells along x is one run of keys, so
  // its owners are one run of ranks.
  auto find_holders = [&](std::size_t i, std::vector<int>& holders, uint32_t& holders_of) {
    if (key[i] == holders_of) return;
    holders_of = key[i];
    holders.clear();
    int32_t c[3];
    cells.cell(x[i], y[i], z[i], c);
    const int32_t x0 = std::max(0, c[0] - kHaloCells), x1 = std::min(f.dims[0] - 1, c[0] + kHaloCells);
    for (int32_t k = std::max(0, c[2] - kHaloCells); k <= std::min(f.dims[2] - 1, c[2] + kHaloCells); ++k) {
      for (int32_t j = std::max(0, c[1] - kHaloCells); j <= std::min(f.dims[1] - 1, c[1] + kHaloCells); ++j) {
        const int r0 = owner(frame_key(x0, j, k)), r1 = owner(frame_key(x1, j, k));
        for (int r = r0; r <= r1; ++r) holders.push_back(r);
      }
    }
    std::sort(holders.begin(), holders.end());
    holders.erase(std::unique(holders.begin(), holders.end()), holders.end());
  };

  // Each particle's place in one process's order before the sort: the
  // survivors of the last step, process by process; then the particles split
  // off this step, likewise; then the emitted ones, the same everywhere.
  const std::size_t survivors = std::min(w.children_from, shared);
  const uint64_t s_before = prefix(survivors), s_all = sum(survivors);
  const uint64_t c_before = prefix(shared - survivors), c_all = sum(shared - survivors);
  std::vector<uint32_t>& seq = seq_;
  seq.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const uint64_t q = i < survivors ? s_before + i
                       : i < shared  ? s_all + c_before + (i - survivors)
                                     : s_all + c_all + (i - shared);
    seq[i] = static_cast<uint32_t>(q);
  }

  // Each thread a run of the particles, its rows then joined in order (the
  // order they arrive in does not matter: the grid sorts them).
  std::vector<std::vector<uint32_t>>& rows = rows_;
  rows.resize(static_cast<std::size_t>(size_));
  for (auto& r : rows) r.clear();
  std::vector<uint8_t>& keep = keep_;
  keep.assign(n, 0);
  const int threads = n >= 50000 ? omp_get_max_threads() : 1;
  std::vector<std::vector<std::vector<uint32_t>>>& part = thread_rows_;
  part.resize(static_cast<std::size_t>(threads));
  uint64_t migrated = 0, ghosts = 0;
#pragma omp parallel num_threads(threads) reduction(+ : migrated, ghosts)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    std::vector<std::vector<uint32_t>>& mine = part[t];
    mine.resize(static_cast<std::size_t>(size_));
    for (auto& r : mine) r.clear();
    std::vector<int> holders;
    uint32_t holders_of = std::numeric_limits<uint32_t>::max();
    for (std::size_t i = n * t / nt; i < n * (t + 1) / nt; ++i) {
      find_holders(i, holders, holders_of);
      for (int r : holders) {
        if (r == rank_) {
          keep[i] = 1;
        } else if (i < shared) {
          mine[static_cast<std::size_t>(r)].push_back(static_cast<uint32_t>(i));
          if (r == owner(key[i])) {
            ++migrated;
          } else {
            ++ghosts;
          }
        }
      }
    }
  }
  for (std::size_t t = 0; t < static_cast<std::size_t>(threads); ++t) {
    const auto& mine = part[t];
    for (std::size_t r = 0; r < mine.size(); ++r) rows[r].insert(rows[r].end(), mine[r].begin(), mine[r].end());
  }
  tally_.migrated += migrated;
  tally_.ghosts += ghosts;
  // To each process: the rows, then their places in the order.
  out_.resize(static_cast<std::size_t>(size_));
  for (std::size_t r = 0; r < out_.size(); ++r) {
    std::vector<std::byte>& out = out_[r];
    out.clear();
    P.pack_rows(rows[r], out);
    const std::size_t at = out.size();
    out.resize(at + rows[r].size() * sizeof(uint32_t));
    for (std::size_t k = 0; k < rows[r].size(); ++k) {
      std::memcpy(out.data() + at + k * sizeof(uint32_t), &seq[rows[r][k]], sizeof(uint32_t));
    }
  }
  all_to_all();
  const std::vector<std::byte>& in = in_;
  const std::vector<int>& in_counts = in_counts_;
  P.compact(keep);
  std::vector<uint32_t>& order = w.sequence;
  order.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) order.push_back(seq[i]);
  }
  const std::size_t row = P.row_bytes();
  std::size_t at = 0;
  for (int r = 0; r < size_; ++r) {
    const auto bytes = static_cast<std::size_t>(in_counts[static_cast<std::size_t>(r)]);
    const std::size_t got = bytes / (row + sizeof(uint32_t));
    P.append_packed(in.data() + at, got);
    const std::size_t first = order.size();
    order.resize(first + got);
    if (got > 0) std::memcpy(order.data() + first, in.data() + at + got * row, got * sizeof(uint32_t));
    at += bytes;
  }
  ++tally_.steps;
}

uint64_t MpiPartition::sum(uint64_t local) {
  uint64_t s = 0;
  MPI_Allreduce(&local, &s, 1, MPI_UINT64_T, MPI_SUM, comm_);
  return s;
}

void MpiPartition::sum(uint64_t* values, int count) {
  MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_UINT64_T, MPI_SUM, comm_);
}

void MpiPartition::plan_refresh(const WorldState& w) {
  planned_step_ = tally_.steps;
  const Grid& g = w.grid;
  const auto n = static_cast<std::size_t>(size_);
  take_.assign(n, {});
  give_.assign(n, {});
  // To each owner, the frame cells of its that this process holds as
  // ghosts, with their counts, in the order of this grid.
  out_.resize(n);
  for (auto& o : out_) o.clear();
  auto frame_cell = [&g](uint64_t cell, int32_t c[3]) {
    const auto d0 = static_cast<uint64_t>(g.frame_dims[0]), d1 = static_cast<uint64_t>(g.frame_dims[1]);
    c[0] = static_cast<int32_t>(cell % d0);
    c[1] = static_cast<int32_t>(cell / d0 % d1);
    c[2] = static_cast<int32_t>(cell / (d0 * d1));
  };
  auto put = [](std::vector<std::byte>& out, uint64_t v) {
    const std::size_t at = out.size();
    out.resize(at + sizeof v);
    std::memcpy(out.data() + at, &v, sizeof v);
  };
  for (std::size_t c = 0; c < g.begin.size(); ++c) {
    const uint32_t b = g.begin[c], e = g.end[c];
    if (b == e || owns_cell(w, c)) continue;
    const uint64_t cell = g.frame_linear(c);
    int32_t f[3];
    frame_cell(cell, f);
    const auto q = static_cast<std::size_t>(owner(frame_key(f[0], f[1], f[2])));
    take_[q].push_back({b, e - b});
    put(out_[q], cell);
    put(out_[q], e - b);
  }
  all_to_all();
  // What the others asked of this one: the same cells here, each one run.
  std::size_t at = 0;
  for (std::size_t r = 0; r < n; ++r) {
    const auto bytes = static_cast<std::size_t>(in_counts_[r]);
    for (std::size_t o = at; o < at + bytes; o += 2 * sizeof(uint64_t)) {
      uint64_t cell = 0, count = 0;
      std::memcpy(&cell, in_.data() + o, sizeof cell);
      std::memcpy(&count, in_.data() + o + sizeof cell, sizeof count);
      int32_t local[3];
      frame_cell(cell, local);
      bool inside = true;
      for (int a = 0; a < 3; ++a) {
        local[a] -= g.base[a];
        inside = inside && local[a] >= 0 && local[a] < g.dims[a];
      }
      const std::size_t c = inside ? g.linear(local[0], local[1], local[2]) : 0;
      if (!inside || !owns_cell(w, c) || g.end[c] - g.begin[c] != count) {
        // The exchange sends every holder a ghost cell whole: a cell that
        // differs is a fault of this code, and the run cannot go on right.
        std::fprintf(stderr, "error: internal: process %d holds %llu particles of cell %llu of process %d, which has %u\n",
                     static_cast<int>(r), static_cast<unsigned long long>(count), static_cast<unsigned long long>(cell),
                     rank_, inside ? g.end[c] - g.begin[c] : 0u);
        MPI_Abort(comm_, 1);
      }
      give_[r].push_back({g.begin[c], g.end[c] - g.begin[c]});
    }
    at += bytes;
  }
  copied_.assign(w.particles.size(), 0);
  for (const auto& runs : give_) {
    for (const Run& run : runs) std::fill_n(copied_.begin() + run.begin, run.count, uint8_t{1});
  }
  auto counts = [n](const std::vector<std::vector<Run>>& runs, std::vector<std::size_t>& out) {
    out.assign(n, 0);
    for (std::size_t r = 0; r < n; ++r) {
      for (const Run& run : runs[r]) out[r] += run.count;
    }
  };
  counts(give_, give_count_);
  counts(take_, take_count_);
}

const std::vector<uint8_t>& MpiPartition::copied(WorldState& w) {
  if (planned_step_ != tally_.steps) plan_refresh(w);
  return copied_;
}

void MpiPartition::send_to_ghosts(WorldState& w, std::span<float* const> values) {
  if (planned_step_ != tally_.steps) plan_refresh(w);
  constexpr int kTag = 11;  // one refresh at a time: messages between two processes match in order
  const auto n = static_cast<std::size_t>(size_);
  taking_.assign(values.begin(), values.end());
  requests_.clear();
  from_.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    if (take_count_[q] == 0) continue;
    from_[q].resize(take_count_[q] * values.size() * sizeof(float));
    requests_.emplace_back();
    MPI_Irecv(from_[q].data(), static_cast<int>(from_[q].size()), MPI_BYTE, static_cast<int>(q), kTag, comm_,
              &requests_.back());
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (give_count_[r] == 0) continue;
    std::vector<std::byte>& out = out_[r];
    out.resize(give_count_[r] * values.size() * sizeof(float));
    std::byte* put = out.data();
    for (const Run& run : give_[r]) {
      for (const float* v : values) {
        std::memcpy(put, v + run.begin, run.count * sizeof(float));
        put += run.count * sizeof(float);
      }
    }
    requests_.emplace_back();
    MPI_Isend(out.data(), static_cast<int>(out.size()), MPI_BYTE, static_cast<int>(r), kTag, comm_,
              &requests_.back());
    tally_.bytes_sent += out.size();
    ++tally_.messages_sent;
  }
}

void MpiPartition::take_from_owners() {
  MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  requests_.clear();
  for (std::size_t q = 0; q < take_.size(); ++q) {
    const std::byte* get = from_[q].data();
    for (const Run& run : take_[q]) {
      for (float* v : taking_) {
        std::memcpy(v + run.begin, get, run.count * sizeof(float));
        get += run.count * sizeof(float);
      }
    }
  }
}

uint64_t MpiPartition::prefix(uint64_t local) {
  uint64_t s = 0;
  MPI_Exscan(&local, &s, 1, MPI_UINT64_T, MPI_SUM, comm_);
  return rank_ == 0 ? 0 : s;
}

void MpiPartition::prefix(uint64_t* values, int count) {
  MPI_Exscan(MPI_IN_PLACE, values, count, MPI_UINT64_T, MPI_SUM, comm_);
  if (rank_ == 0) std::fill(values, values + count, uint64_t{0});  // Exscan leaves the first's undefined
}

double MpiPartition::min(double local) {
  double m = 0;
  MPI_Allreduce(&local, &m, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return m;
}

std::vector<std::byte> MpiPartition::gather_on_last(const std::vector<std::byte>& mine) {
  return gather_pod(mine, rank_, size_, comm_, nullptr, size_ - 1);
}

float MpiPartition::max(float local) {
  float m = 0;
  MPI_Allreduce(&local, &m, 1, MPI_FLOAT, MPI_MAX, comm_);
  return m;
}

Status MpiPartition::agree(Status local) { return agree_status(local, comm_); }

bool MpiPartition::collect(WorldState& w, bool particles) {
  // Before the first step every process holds every particle already.
  if (w.replicated_all) return true;
  Particles& P = w.particles;
  own_count_ = P.size();
  std::vector<std::byte> all;
  std::vector<int> piece(static_cast<std::size_t>(size_), 0);
  if (particles) {
    // Every particle, in rank order: the order one process keeps them in.
    std::vector<std::byte> mine;
    std::vector<uint32_t> all_rows(P.size());
    for (std::size_t i = 0; i < all_rows.size(); ++i) all_rows[i] = static_cast<uint32_t>(i);
    P.pack_rows(all_rows, mine);
    all = gather_pod(mine, rank_, size_, comm_, &piece);
  }
  // The aerosol events, replayed by the first process in the order one
  // process would have met them: deposits by step, then cell (a cell is one
  // process's), retirements by step, then process.
  std::vector<DepositEvent> deposits = gather_pod(w.deposit_events, rank_, size_, comm_);
  std::vector<RetireEvent> retired = gather_pod(w.retire_events, rank_, size_, comm_);
  w.deposit_events.clear();
  w.retire_events.clear();
  // The counts of the whole simulation.
  uint64_t counts[4] = {w.neighbour_sum, static_cast<uint64_t>(w.neighbour_particles), w.collider_cells.tests,
                        w.collider_cells.unculled};
  MPI_Allreduce(MPI_IN_PLACE, counts, 4, MPI_UINT64_T, MPI_SUM, comm_);
  uint32_t most = w.neighbour_max;
  MPI_Allreduce(MPI_IN_PLACE, &most, 1, MPI_UINT32_T, MPI_MAX, comm_);
  const float accel = max(w.max_accel);
  if (rank_ != 0) return false;

  collected_ = true;
  // Each process's piece holds its particles attribute by attribute.
  const std::size_t row = P.row_bytes();
  std::size_t at = static_cast<std::size_t>(piece[0]);
  for (int r = 1; r < size_ && row > 0 && particles; ++r) {
    const auto bytes = static_cast<std::size_t>(piece[static_cast<std::size_t>(r)]);
    P.append_packed(all.data() + at, bytes / row);
    at += bytes;
  }
  std::stable_sort(deposits.begin(), deposits.end(), [](const DepositEvent& a, const DepositEvent& b) {
    return a.step != b.step ? a.step < b.step : a.cell < b.cell;
  });
  const float spacing = w.scene.solver.particle_spacing;
  for (const DepositEvent& d : deposits) {
    add_deposit(w.ledgers[d.collider - 1u], d.deposit, d.filtered, {d.rest[0], d.rest[1], d.rest[2]}, spacing);
  }
  std::stable_sort(retired.begin(), retired.end(),
                   [](const RetireEvent& a, const RetireEvent& b) {
                     return a.step != b.step ? a.step < b.step : a.removed < b.removed;
                   });
  for (const RetireEvent& r : retired) w.aerosol.retired += r.aerosol;
  own_neighbour_sum_ = w.neighbour_sum;
  own_neighbour_particles_ = w.neighbour_particles;
  own_neighbour_max_ = w.neighbour_max;
  own_tests_ = w.collider_cells.tests;
  own_unculled_ = w.collider_cells.unculled;
  own_max_accel_ = w.max_accel;
  w.neighbour_sum = counts[0];
  w.neighbour_particles = static_cast<std::size_t>(counts[1]);
  w.collider_cells.tests = counts[2];
  w.collider_cells.unculled = counts[3];
  w.neighbour_max = most;
  w.max_accel = accel;
  return particles;
}

void MpiPartition::release(WorldState& w) {
  if (!collected_) return;
  collected_ = false;
  w.particles.resize(own_count_);
  w.neighbour_sum = own_neighbour_sum_;
  w.neighbour_particles = own_neighbour_particles_;
  w.neighbour_max = own_neighbour_max_;
  w.collider_cells.tests = own_tests_;
  w.collider_cells.unculled = own_unculled_;
  w.max_accel = own_max_accel_;
}

}  // namespace wisp
