#include "mpi/spread_output.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "io/frame_sums.h"
#include "wisp/export.h"

namespace wisp {
namespace {

std::string mpi_error_text(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(code, text, &len);
  return std::string(text, static_cast<std::size_t>(len));
}

// At most this much a call: MPI counts are ints.
constexpr std::size_t kPiece = std::size_t{1} << 30;

Status write_at(MPI_File fh, uint64_t offset, std::string_view bytes, const std::string& path) {
  for (std::size_t at = 0; at < bytes.size(); at += kPiece) {
    const auto n = static_cast<int>(std::min(kPiece, bytes.size() - at));
    const MPI_Offset where = static_cast<MPI_Offset>(offset) + static_cast<MPI_Offset>(at);
    const int rc = MPI_File_write_at(fh, where, bytes.data() + at, n, MPI_BYTE, MPI_STATUS_IGNORE);
    if (rc != MPI_SUCCESS) return Error{Error::Kind::io, path, "cannot write: " + mpi_error_text(rc)};
  }
  return std::nullopt;
}

}  // namespace

std::string broadcast_string(std::string s, int root, MPI_Comm comm) {
  auto n = static_cast<uint64_t>(s.size());
  MPI_Bcast(&n, 1, MPI_UINT64_T, root, comm);
  s.resize(static_cast<std::size_t>(n));
  for (uint64_t at = 0; at < n; at += kPiece) {
    MPI_Bcast(s.data() + at, static_cast<int>(std::min<uint64_t>(kPiece, n - at)), MPI_CHAR, root, comm);
  }
  return s;
}

Status agree_status(const Status& local, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int first = local ? rank : size;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return std::nullopt;
  Error e = local ? *local : Error{};
  auto kind = static_cast<int>(e.kind);
  MPI_Bcast(&kind, 1, MPI_INT, first, comm);
  e.kind = static_cast<Error::Kind>(kind);
  e.where = broadcast_string(e.where, first, comm);
  e.message = broadcast_string(e.message, first, comm);
  return e;
}

namespace {

std::string_view column_bytes(const Particles& P, AttrId a) {
  const std::span<const std::byte> b = P.column_bytes(a);
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

// This process's place among every process's `count`s: how many come
// before it, and how many in all.
struct Place {
  uint64_t before = 0, total = 0;
};
Place place_of(uint64_t count, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  Place p;
  MPI_Exscan(&count, &p.before, 1, MPI_UINT64_T, MPI_SUM, comm);
  if (rank == 0) p.before = 0;  // Exscan leaves the first's undefined
  MPI_Allreduce(&count, &p.total, 1, MPI_UINT64_T, MPI_SUM, comm);
  return p;
}

// One file every process of comm writes its pieces of, at once: made at a
// temporary name, sized, written, flushed, and renamed into place by the
// first process, or removed, once all are done. `write` writes this
// process's pieces.
template <class Write>
Status write_together(const std::string& path, uint64_t size, MPI_Comm comm, Write write) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  // The first process's temporary name, which its signal handler removes.
  const std::string tmp = broadcast_string(rank == 0 ? begin_file_atomic(path) : std::string(), 0, comm);
  MPI_File fh = MPI_FILE_NULL;
  const int opened = MPI_File_open(comm, tmp.c_str(), MPI_MODE_CREATE | MPI_MODE_WRONLY, MPI_INFO_NULL, &fh);
  Status st;
  if (opened != MPI_SUCCESS) st = Error{Error::Kind::io, path, "cannot create: " + mpi_error_text(opened)};
  st = agree_status(st, comm);
  if (!st) {
    // A temporary file a killed run left could be longer than this one.
    const int sized = MPI_File_set_size(fh, static_cast<MPI_Offset>(size));
    if (sized != MPI_SUCCESS) st = Error{Error::Kind::io, path, "cannot size: " + mpi_error_text(sized)};
    if (!st) {
      st = write([&](uint64_t offset, std::string_view bytes) { return write_at(fh, offset, bytes, path); });
    }
    const int synced = MPI_File_sync(fh);
    if (!st && synced != MPI_SUCCESS) st = Error{Error::Kind::io, path, "cannot flush: " + mpi_error_text(synced)};
  }
  if (fh != MPI_FILE_NULL) MPI_File_close(&fh);
  st = agree_status(st, comm);
  if (rank == 0) st = finish_file_atomic(tmp, path, st);
  return agree_status(st, comm);
}

}  // namespace

Status write_ply_spread(const std::string& path, const Particles& mine, MPI_Comm comm, std::size_t* bytes) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const Place place = place_of(mine.size(), comm);
  const uint64_t before = place.before, total = place.total;
  const std::string header = ply_header(mine, total);
  const uint64_t row = mine.exported_bytes();
  const uint64_t size = header.size() + total * row;
  if (bytes) *bytes = static_cast<std::size_t>(size);
  return write_together(path, size, comm, [&](auto write) -> Status {
    if (rank == 0) {
      if (Status e = write(0, header)) return e;
    }
    std::string rows;
    append_ply_rows(mine, rows);
    return write(header.size() + before * row, rows);
  });
}

Status write_vtk_spread(const std::string& path, const Particles& mine, VtkKind kind, MPI_Comm comm,
                        std::size_t* bytes) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const Place place = place_of(mine.size(), comm);
  const VtkLayout layout = vtk_layout(mine, kind, place.total);
  const std::size_t arrays = layout.arrays.size();

  // Each array's bytes are its count (4 bytes), then every process's rows:
  // this process's run of them [start, end) and where its base64 goes.
  struct Run {
    uint64_t stream = 0, start = 0, end = 0, text_at = 0;
    std::string bytes;
  };
  std::vector<Run> runs(arrays);
  uint64_t at = 0;
  for (std::size_t k = 0; k < arrays; ++k) {
    const VtkArray& a = layout.arrays[k];
    Run& r = runs[k];
    r.stream = 4 + place.total * a.row_bytes;
    r.start = rank == 0 ? 0 : 4 + place.before * a.row_bytes;
    r.end = 4 + (place.before + mine.size()) * a.row_bytes;
    if (rank == 0) r.bytes = vtk_array_head(place.total * a.row_bytes);
    r.bytes += a.rows(place.before);
    at += a.before.size();
    r.text_at = at;
    at += base64_size(r.stream);
  }
  const uint64_t tail_at = at, file_size = at + layout.tail.size();
  if (bytes) *bytes = static_cast<std::size_t>(file_size);

  // A base64 group is three bytes, and a process encodes the groups that
  // start in its run: its last may need the first bytes of the next runs.
  std::vector<char> heads(3 * arrays, 0);
  for (std::size_t k = 0; k < arrays; ++k) {
    const std::size_t n = std::min<std::size_t>(2, runs[k].bytes.size());
    heads[3 * k] = static_cast<char>(n);
    std::copy_n(runs[k].bytes.data(), n, heads.data() + 3 * k + 1);
  }
  std::vector<char> all_heads(heads.size() * static_cast<std::size_t>(size));
  MPI_Allgather(heads.data(), static_cast<int>(heads.size()), MPI_CHAR, all_heads.data(), static_cast<int>(heads.size()),
                MPI_CHAR, comm);

  return write_together(path, file_size, comm, [&](auto write) -> Status {
    if (rank == 0) {
      for (std::size_t k = 0; k < arrays; ++k) {
        const std::string& before = layout.arrays[k].before;
        if (Status e = write(runs[k].text_at - before.size(), before)) return e;
      }
      if (Status e = write(tail_at, layout.tail)) return e;
    }
    for (std::size_t k = 0; k < arrays; ++k) {
      const Run& r = runs[k];
      const uint64_t g0 = (r.start + 2) / 3, g1 = (r.end + 2) / 3;  // the groups [g0, g1)
      if (g1 <= g0) continue;
      // Its whole groups as they are; the last, if cut short, with the bytes that follow.
      const std::string_view own = std::string_view(r.bytes).substr(static_cast<std::size_t>(3 * g0 - r.start));
      const std::size_t whole = own.size() / 3 * 3;
      std::string last(own.substr(whole));
      uint64_t need = std::min(3 * g1, r.stream) - r.end;
      for (int next = rank + 1; next < size && need > 0; ++next) {
        const char* head = all_heads.data() + static_cast<std::size_t>(next) * heads.size() + 3 * k;
        for (int b = 0; b < head[0] && need > 0; ++b, --need) last += head[1 + b];
      }
      std::string text;
      append_base64(text, own.substr(0, whole));
      append_base64(text, last);
      if (Status e = write(r.text_at + 4 * g0, text)) return e;
    }
    return Status{};
  });
}

Status write_checkpoint_spread(const std::string& path, int frame, uint64_t scene_fingerprint, const World& world,
                               MPI_Comm comm, std::size_t* bytes) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const Particles& P = world.particles();
  const uint64_t count = P.size();
  const Place place = place_of(count, comm);
  const uint64_t before = place.before, total = place.total;
  const World::StatePieces pieces = world.state_pieces(total);
  const auto& attrs = P.attributes();
  const std::size_t columns = attrs.size();

  // Where each column's values start in the file: the same on every process
  // (the head's size is the first's, told to all; the tail comes last).
  uint64_t head = pieces.head.size();
  MPI_Bcast(&head, 1, MPI_UINT64_T, 0, comm);
  std::vector<uint64_t> column_at(columns);
  uint64_t at = kCheckpointHeaderBytes + head;
  for (std::size_t a = 0; a < columns; ++a) {
    at += pieces.before_column[a].size();
    column_at[a] = at;
    at += total * attrs[a].bytes();
  }
  const uint64_t tail_at = at;
  uint64_t file_size = tail_at + pieces.tail.size();
  MPI_Bcast(&file_size, 1, MPI_UINT64_T, 0, comm);
  if (bytes) *bytes = static_cast<std::size_t>(file_size);

  // Each process's CRC of its piece of each column, joined in file order on
  // the first with the pieces between them.
  std::vector<uint32_t> crcs(columns);
  for (std::size_t a = 0; a < columns; ++a) crcs[a] = crc_of(column_bytes(P, static_cast<AttrId>(a)));
  std::vector<uint32_t> all_crcs(rank == 0 ? columns * static_cast<std::size_t>(size) : 0);
  std::vector<uint64_t> counts(rank == 0 ? static_cast<std::size_t>(size) : 0);
  MPI_Gather(crcs.data(), static_cast<int>(columns), MPI_UINT32_T, all_crcs.data(), static_cast<int>(columns),
             MPI_UINT32_T, 0, comm);
  MPI_Gather(&count, 1, MPI_UINT64_T, counts.data(), 1, MPI_UINT64_T, 0, comm);
  std::string header;
  if (rank == 0) {
    uint32_t crc = crc_of(pieces.head);
    for (std::size_t a = 0; a < columns; ++a) {
      crc = crc_of(pieces.before_column[a], crc);
      for (int r = 0; r < size; ++r) {
        const auto k = static_cast<std::size_t>(r);
        crc = crc_join(crc, all_crcs[k * columns + a], counts[k] * attrs[a].bytes());
      }
    }
    crc = crc_of(pieces.tail, crc);
    header = checkpoint_header(frame, scene_fingerprint, file_size - kCheckpointHeaderBytes, crc);
  }
  return write_together(path, file_size, comm, [&](auto write) -> Status {
    if (rank == 0) {
      if (Status e = write(0, header + pieces.head)) return e;
      for (std::size_t a = 0; a < columns; ++a) {
        const std::string& name = pieces.before_column[a];
        if (Status e = write(column_at[a] - name.size(), name)) return e;
      }
      if (Status e = write(tail_at, pieces.tail)) return e;
    }
    for (std::size_t a = 0; a < columns; ++a) {
      if (Status e = write(column_at[a] + before * attrs[a].bytes(), column_bytes(P, static_cast<AttrId>(a)))) {
        return e;
      }
    }
    return Status{};
  });
}

FrameStats measure_spread(const Particles& mine, const SceneDef& scene, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  FrameSums sums = frame_sums(mine, scene);
  std::vector<uint64_t> words = sums.words();
  const auto n = static_cast<int>(words.size());
  MPI_Reduce(rank == 0 ? MPI_IN_PLACE : words.data(), words.data(), n, MPI_UINT64_T, MPI_SUM, 0, comm);
  double lows[2] = {sums.t_min, -sums.t_max};
  MPI_Reduce(rank == 0 ? MPI_IN_PLACE : lows, lows, 2, MPI_DOUBLE, MPI_MIN, 0, comm);
  if (rank == 0) {
    sums.set_words(words);
    sums.t_min = lows[0];
    sums.t_max = -lows[1];
  }
  return frame_figures(sums, scene);
}

}  // namespace wisp
