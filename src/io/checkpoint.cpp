// Checkpoint files: a header, then World::save_state()'s bytes.
//   "WISPCKPT"   8 bytes
//   version      uint32, kCheckpointVersion
//   frame        uint32, the frame the state is at
//   scene        uint64, scene_fingerprint() of the scene that wrote it
//   size         uint64, bytes of state that follow
//   checksum     uint64, the CRC-32 (zlib's) of every other byte of the
//                file: the header before it, then the state. Version 3
//                (the same state) had FNV-1a, which only one writer can
//                make; pieces of a CRC combine, so that every process of a
//                spread run checksums the piece it writes (src/mpi/).
//   state        size bytes
// All little-endian. A file that is short or fails its checksum is damaged
// (an io error: the run falls back to an earlier checkpoint); one that is
// whole but of another version or scene is refused (invalid_input). The
// header is inside the checksum so that one flipped byte of the frame or the
// fingerprint reads as damage, not as a frame to resume from or a foreign scene.
#include <zlib.h>

#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "wisp/io.h"
#include "wisp/scene_load.h"

namespace wisp {
namespace {

constexpr char kMagic[8] = {'W', 'I', 'S', 'P', 'C', 'K', 'P', 'T'};
constexpr std::size_t kChecksumAt = 8 + 4 + 4 + 8 + 8;
constexpr std::size_t kHeaderBytes = kChecksumAt + 8;
static_assert(kHeaderBytes == kCheckpointHeaderBytes);
// Version 2 checksummed the state alone; such a file is whole, only older.
constexpr uint32_t kStateOnlyChecksumVersion = 2;
// Version 3: this state, under an FNV-1a checksum; read still.
constexpr uint32_t kFnvChecksumVersion = 3;

constexpr uint64_t kFnvBasis = 14695981039346656037ULL;

uint64_t fnv1a(std::string_view bytes, uint64_t h = kFnvBasis) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

template <class T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
T get(std::string_view in, std::size_t at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof v);
  return v;
}

}  // namespace

uint32_t crc_of(std::string_view bytes, uint32_t crc) {
  if (bytes.empty()) return crc;  // zlib reads a null buffer as a request for the initial value
  return static_cast<uint32_t>(
      crc32_z(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<z_size_t>(bytes.size())));
}

uint32_t crc_join(uint32_t first, uint32_t second, uint64_t second_bytes) {
  return static_cast<uint32_t>(crc32_combine64(first, second, static_cast<z_off64_t>(second_bytes)));
}

uint64_t checkpoint_checksum(std::string_view file) {
  if (file.size() < kHeaderBytes) return 0;
  if (get<uint32_t>(file, 8) <= kFnvChecksumVersion) {
    return fnv1a(file.substr(kHeaderBytes), fnv1a(file.substr(0, kChecksumAt)));
  }
  return crc_of(file.substr(kHeaderBytes), crc_of(file.substr(0, kChecksumAt)));
}

uint64_t scene_fingerprint(const SceneDef& scene) {
  // How many frames a run writes, and how often it writes previews and
  // checkpoints, do not change its state: a run may be resumed to go further,
  // or with other such settings.
  SceneDef s = scene;
  s.output.frames = 0;
  s.output.checkpoint_every = 0;
  s.output.preview_every = 0;
  return fnv1a(scene_to_json(s));
}

std::string checkpoint_header(int frame, uint64_t scene, uint64_t state_bytes, uint32_t state_crc) {
  std::string out(kMagic, sizeof kMagic);
  put(out, kCheckpointVersion);
  put(out, static_cast<uint32_t>(frame));
  put(out, scene);
  put(out, state_bytes);
  put(out, static_cast<uint64_t>(crc_join(crc_of(out), state_crc, state_bytes)));
  return out;
}

std::string encode_checkpoint(int frame, uint64_t scene, std::string_view state) {
  std::string out = checkpoint_header(frame, scene, state.size(), crc_of(state));
  out.append(state);
  return out;
}

Expected<Checkpoint> decode_checkpoint(std::string_view bytes, uint64_t scene, const std::string& path) {
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    return Error{Error::Kind::io, path, "is not a whole wisp checkpoint (too short, or no header)"};
  }
  const auto version = get<uint32_t>(bytes, 8);
  const auto size = get<uint64_t>(bytes, 24);
  const auto sum = get<uint64_t>(bytes, kChecksumAt);
  const std::string_view state = bytes.substr(kHeaderBytes);
  // Whole first: only a header the checksum vouches for may say "another
  // version" or "another scene"; any other mismatch is damage.
  if (version == kStateOnlyChecksumVersion && state.size() == size && fnv1a(state) == sum) {
    return Error{Error::Kind::invalid_input, path,
                 fmt::format("is a checkpoint of format version {}; this wisp reads version {}", version,
                             kCheckpointVersion)};
  }
  if (state.size() != size) {
    return Error{Error::Kind::io, path,
                 fmt::format("is damaged: it holds {} bytes of state, its header says {}", state.size(), size)};
  }
  if (checkpoint_checksum(bytes) != sum) {
    return Error{Error::Kind::io, path, "is damaged: its checksum does not match"};
  }
  if (version != kCheckpointVersion && version != kFnvChecksumVersion) {
    return Error{Error::Kind::invalid_input, path,
                 fmt::format("is a checkpoint of format version {}; this wisp reads versions {} and {}", version,
                             kFnvChecksumVersion, kCheckpointVersion)};
  }
  if (get<uint64_t>(bytes, 16) != scene) {
    return Error{Error::Kind::invalid_input, path,
                 "was written by a different scene (or other settings); resume with the scene that wrote it"};
  }
  const auto frame = get<uint32_t>(bytes, 12);
  if (frame > static_cast<uint32_t>(std::numeric_limits<int>::max())) {
    return Error{Error::Kind::invalid_input, path, fmt::format("names frame {}, which no run writes", frame)};
  }
  return Checkpoint{static_cast<int>(frame), std::string(state)};
}

}  // namespace wisp
