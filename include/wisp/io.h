#pragma once
// Writers of what a run leaves on disk. Every file is written whole to a
// temporary name in its folder and renamed into place, so a reader (or a crash)
// never sees half a file; stats.jsonl, which grows by a line a frame, is
// appended a whole line at a time instead.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "wisp/error.h"
#include "wisp/particles.h"
#include "wisp/scene.h"
#include "wisp/world.h"

namespace wisp {

// Writes bytes to path atomically (temporary file, flush, rename).
Status write_file_atomic(const std::string& path, std::string_view bytes);
// The two ends of write_file_atomic for a file written some other way (by
// every process of a spread run, each its piece): the temporary name to
// write, which remove_unfinished_file() removes until it is finished; then
// the rename into place when `written` holds no error, else its removal.
std::string begin_file_atomic(const std::string& path);
Status finish_file_atomic(const std::string& tmp, const std::string& path, Status written);
// Removes the temporary file write_file_atomic() is writing, if any: for a
// run stopped at once by a signal. Safe to call from a signal handler.
void remove_unfinished_file();
// Appends one line (a newline is added) and flushes it; a failed append is cut
// back so the file still ends with a whole line.
Status append_line(const std::string& path, std::string_view line);

// Binary little-endian PLY of every exported attribute, in registry order.
std::string encode_ply(const Particles& particles);
// Its two parts: the header of a file of `rows` particles with these
// particles' attributes, and the rows of these particles appended to out.
std::string ply_header(const Particles& particles, std::size_t rows);
void append_ply_rows(const Particles& particles, std::string& out);
Status write_ply(const std::string& path, const Particles& particles);

// The colliders' deposition maps as one PLY point set: x y z (m), mass (kg)
// and the collider's index, per bin.
std::string encode_deposits_ply(const std::vector<std::vector<DepositPoint>>& per_collider);

// Reading PLY files back: the one parser of read_ply() and read_frame()
// (wisp/frames.h), for the files wisp writes: binary little-endian, one
// element, properties float, uint or uchar. One policy for errors: a file
// that cannot be read is an io error; anything wrong with its bytes is
// invalid_input, "damaged <frame file|PLY file>: <what is wrong>".
struct PlyLayout {
  struct Property {
    std::string name;
    AttrType type;
  };
  std::vector<Property> properties;
  std::size_t rows = 0;        // of the one element
  std::size_t body = 0;        // bytes before the first row (the header's)
  std::size_t row_bytes = 0;   // of one row, packed
};
// The header at the start of `bytes` (the rows need not follow). Fails with
// invalid_input naming no file, its message what is wrong.
Expected<PlyLayout> parse_ply_header(std::string_view bytes);
// Whether a file of `size` bytes holds exactly the rows `layout` declares
// (the same kind of error as parse_ply_header's otherwise).
Status check_ply_size(const PlyLayout& layout, std::size_t size);

// A PLY of wisp's kind (frames, deposition maps) as attribute names and
// values as doubles, row-major. For tests and tools.
struct PlyTable {
  std::vector<std::string> names;
  std::vector<std::string> types;  // "float", "uchar", "uint"
  std::size_t rows = 0;
  std::vector<double> values;      // rows * names.size()
  double at(std::size_t row, std::string_view name) const;
};
Expected<PlyTable> read_ply(const std::string& path);
// The same from bytes already read; `path` names them in errors.
Expected<PlyTable> decode_ply(std::string_view bytes, const std::string& path);

// Checkpoints (src/io/checkpoint.cpp has the layout). A checkpoint holds a
// World's save_state() at a frame, the fingerprint of the scene that wrote it,
// and a checksum of every other byte. decode fails with an io error for a file
// that is damaged or cut short (any byte, the header's too), and with
// invalid_input for a whole one of another version or scene.
constexpr uint32_t kCheckpointVersion = 4;
constexpr std::size_t kCheckpointHeaderBytes = 40;  // the state follows
struct Checkpoint {
  int frame = 0;
  std::string state;
};
uint64_t scene_fingerprint(const SceneDef& scene);
std::string encode_checkpoint(int frame, uint64_t scene_fingerprint, std::string_view state);
Expected<Checkpoint> decode_checkpoint(std::string_view bytes, uint64_t scene_fingerprint, const std::string& path);
// The checksum a checkpoint file's header should hold for its other bytes (0
// when it is shorter than a header): lets a fuzzer reach past the checksum.
uint64_t checkpoint_checksum(std::string_view file);
// A checkpoint's header, for `state_bytes` of state whose CRC-32 is
// `state_crc`, when the state is written in pieces (src/mpi/); crc_of and
// crc_join make and join the pieces' CRCs (zlib's crc32 and crc32_combine).
std::string checkpoint_header(int frame, uint64_t scene_fingerprint, uint64_t state_bytes, uint32_t state_crc);
uint32_t crc_of(std::string_view bytes, uint32_t crc = 0);
uint32_t crc_join(uint32_t first, uint32_t second, uint64_t second_bytes);

// One stats.jsonl record.
struct FrameStats {
  int frame = 0;
  double time = 0;
  std::size_t particles = 0;
  uint64_t steps = 0;
  double dt = 0;
  double kinetic_energy = 0;        // J
  double centroid[3] = {0, 0, 0};   // m
  double t_min = 0, t_mean = 0, t_max = 0;  // K
  std::vector<std::pair<std::string, std::size_t>> by_composition;
  double mass = 0;                  // kg, of all particles
  // kg of airborne aerosol per composition that carries one, wherever it has mixed to.
  std::vector<std::pair<std::string, double>> aerosol_mass;
  // Scenes with colliders: what each took, where the emitted aerosol is, and
  // the collision tests the culling made against what testing all would have.
  std::vector<ColliderTake> colliders;
  AerosolBalance aerosol;
  CullingCount culling;
  double wall_seconds = 0;
  double dfsph_iterations = -1;     // mean corrections per step so far; < 0: not a dfsph scene (omitted)
  // dfsph scenes, over the steps since the last frame (omitted, < 0, otherwise
  // and in frame 0): mean corrections per step of each solve, and the mean
  // compression the density solve left (fraction of rest density).
  double dfsph_divergence_iterations = -1, dfsph_density_iterations = -1, dfsph_density_error = -1;
  // Air mode: kinetic_energy, centroid and temperature are the smoke's (every
  // particle but the air's), and the air's kinetic energy is here (J).
  bool air = false;
  double air_kinetic_energy = 0;
};
FrameStats measure(const Particles& particles, const SceneDef& scene);
std::string stats_json_line(const FrameStats& s);

}  // namespace wisp
