// Reading a run's output folder back (wisp/frames.h). Frames are read straight
// into particle columns rather than through read_ply()'s table of doubles (a
// 500k-particle frame is then one read and one copy per column), after the
// header parser they share (io/ply.cpp).
#include "wisp/frames.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "wisp/io.h"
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
  return decode_frame(ss.str(), path);
}

Expected<Particles> decode_frame(std::string_view data, const std::string& path) {
  auto layout = parse_ply_header(data);
  if (!layout) return damaged(path, layout.error().message);
  if (Status e = check_ply_size(*layout, data.size())) return damaged(path, e->message);

  Particles P;
  std::vector<AttrId> ids;
  for (const PlyLayout::Property& c : layout->properties) {
    AttrId a = P.find(c.name);
    if (a == P.attributes().size()) a = P.add(c.name, c.type, true);
    if (P.attributes()[a].type != c.type) {
      return damaged(path, fmt::format("attribute \"{}\" has an unexpected type", c.name));
    }
    ids.push_back(a);
  }
  const auto& cols = layout->properties;
  P.resize(layout->rows);
  const char* p = data.data() + layout->body;
  // Rows are interleaved; one pass per row keeps the file read sequential.
  for (std::size_t r = 0; r < layout->rows; ++r) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      switch (cols[k].type) {
        case AttrType::f32: std::memcpy(&P.f32(ids[k])[r], p, 4); break;
        case AttrType::u32: std::memcpy(&P.u32(ids[k])[r], p, 4); break;
        case AttrType::u8: P.u8(ids[k])[r] = static_cast<uint8_t>(*p); break;
      }
      p += attr_bytes(cols[k].type);
    }
  }
  return P;
}

}  // namespace wisp
