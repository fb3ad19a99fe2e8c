// Reading a run's output folder back (wisp/frames.h). Frames are read straight
// into particle columns rather than through read_ply()'s table of doubles: a
// 500k-particle frame is then one read and one copy per column.
#include "wisp/frames.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "wisp/scene_load.h"

namespace wisp {

namespace fs = std::filesystem;

std::string RunFolder::frame_path(int frame) const {
  return (fs::path(dir) / "frames" / fmt::format("frame_{:05d}.ply", frame)).string();
}

Expected<RunFolder> open_run(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return Error{Error::Kind::invalid_input, dir, "not a folder (expected the output folder of wisp run)"};
  }
  const fs::path scene_path = fs::path(dir) / "scene.resolved.json";
  if (!fs::exists(scene_path, ec)) {
    return Error{Error::Kind::invalid_input, dir,
                 "not a run's output folder: it has no scene.resolved.json (expected the folder wisp run wrote)"};
  }
  auto scene = load_compiled_scene(scene_path.string());
  if (!scene) return scene.error();
  RunFolder run{dir, (*scene)->def(), *scene, {}};
  static const std::regex name(R"(frame_(\d{5,9})\.ply)");
  for (const auto& entry : fs::directory_iterator(fs::path(dir) / "frames", ec)) {
    std::smatch m;
    const std::string f = entry.path().filename().string();
    if (std::regex_match(f, m, name)) run.frames.push_back(std::stoi(m[1]));
  }
  if (run.frames.empty()) {
    return Error{Error::Kind::invalid_input, dir, "the run has no frames (frames/frame_NNNNN.ply)"};
  }
  std::sort(run.frames.begin(), run.frames.end());
  return run;
}

namespace {

struct Column {
  std::string name;
  AttrType type;
};

std::size_t bytes_of(AttrType t) { return t == AttrType::u8 ? 1 : 4; }

// Invalid input, not an io error: the file could be read, and what it holds
// is wrong (render and export exit 2 for it, as for any bad input).
Error damaged(const std::string& path, const std::string& what) {
  return Error{Error::Kind::invalid_input, path, fmt::format("damaged frame file: {}", what)};
}

}  // namespace

Expected<Particles> read_frame(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{Error::Kind::io, path, "cannot open the frame file"};
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string data = ss.str();
  const std::size_t end = data.find("end_header\n");
  if (data.rfind("ply\n", 0) != 0 || end == std::string::npos) return damaged(path, "not a PLY file");

  std::vector<Column> cols;
  std::size_t rows = 0;
  bool rows_seen = false;
  std::istringstream header(data.substr(0, end));
  std::string line;
  while (std::getline(header, line)) {
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "format" && line.find("binary_little_endian") == std::string::npos) {
      return damaged(path, "only binary little-endian PLY is read");
    }
    if (word == "element") {
      std::string element;
      if (rows_seen || !(ls >> element >> rows)) return damaged(path, fmt::format("bad element line \"{}\"", line));
      rows_seen = true;
    } else if (word == "property") {
      std::string type, name;
      ls >> type >> name;
      AttrType t;
      if (type == "float") t = AttrType::f32;
      else if (type == "uint") t = AttrType::u32;
      else if (type == "uchar") t = AttrType::u8;
      else return damaged(path, fmt::format("property \"{}\" has type \"{}\" (float, uint or uchar expected)", name, type));
      cols.push_back({name, t});
    }
  }
  std::size_t row_bytes = 0;
  for (const Column& c : cols) row_bytes += bytes_of(c.type);
  const std::size_t body = data.size() - (end + 11);
  if (row_bytes == 0 || body / row_bytes != rows || body % row_bytes != 0) {
    return damaged(path, fmt::format("{} bytes of data for {} particles of {} bytes (cut short?)", body, rows,
                                     row_bytes));
  }

  Particles P;
  std::vector<AttrId> ids;
  for (const Column& c : cols) {
    AttrId a = P.find(c.name);
    if (a == P.attributes().size()) a = P.add(c.name, c.type, true);
    if (P.attributes()[a].type != c.type) {
      return damaged(path, fmt::format("attribute \"{}\" has an unexpected type", c.name));
    }
    ids.push_back(a);
  }
  P.resize(rows);
  const char* p = data.data() + end + 11;
  // Rows are interleaved; one pass per row keeps the file read sequential.
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      switch (cols[k].type) {
        case AttrType::f32: std::memcpy(&P.f32(ids[k])[r], p, 4); p += 4; break;
        case AttrType::u32: std::memcpy(&P.u32(ids[k])[r], p, 4); p += 4; break;
        case AttrType::u8: P.u8(ids[k])[r] = static_cast<uint8_t>(*p); p += 1; break;
      }
    }
  }
  return P;
}

}  // namespace wisp
