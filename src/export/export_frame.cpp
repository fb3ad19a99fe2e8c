// One frame's exports into a run's folder (wisp/export.h).
#include <algorithm>
#include <filesystem>
#include <regex>

#include <fmt/format.h>

#include "wisp/export.h"
#include "wisp/io.h"

namespace wisp {
namespace {

namespace fs = std::filesystem;

Status make_dir(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) return Error{Error::Kind::io, p.string(), fmt::format("cannot create folder: {}", ec.message())};
  return std::nullopt;
}

}  // namespace

// The .pvd lists every frame file in the folder, so a run resumed, or
// exported in parts, still gets one whole series.
Status write_vtk_series(const std::string& folder, const SceneDef& scene, const char* ext) {
  const fs::path dir(folder);
  static const std::regex name(R"(frame_(\d{5,9})\.vt[pu])");
  std::vector<std::pair<int, std::string>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string f = entry.path().filename().string();
    if (std::regex_match(f, m, name) && entry.path().extension() == ext) found.emplace_back(std::stoi(m[1]), f);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::pair<double, std::string>> steps;
  steps.reserve(found.size());
  for (const auto& [frame, file] : found) steps.emplace_back(frame / static_cast<double>(scene.output.fps), file);
  return write_file_atomic((dir / "frames.pvd").string(), encode_pvd(steps));
}

Status export_vdb(const Particles& particles, const SceneDef& scene, float voxel, const std::string& path,
                  const PieceJoin* join) {
  SplatOptions opt;
  opt.voxel = voxel;
  const VolumeGrid grid = splat(particles, scene, opt, join);
  if (join != nullptr && !join->first) return std::nullopt;
  if (Status e = make_dir(fs::path(path).parent_path())) return e;
  return write_file_atomic(path, encode_vdb(grid, scene));
}

Status export_frame(const Particles& particles, const SceneDef& scene, const ExportDef& formats,
                    const std::string& dir, int frame) {
  const std::string file = fmt::format("frame_{:05d}", frame);
  if (formats.vdb) {
    const std::string path = (fs::path(dir) / "vdb" / (file + ".vdb")).string();
    if (Status e = export_vdb(particles, scene, formats.voxel, path)) return e;
  }
  if (formats.vtk) {
    const fs::path vtk = fs::path(dir) / "vtk";
    if (Status e = make_dir(vtk)) return e;
    const char* ext = formats.vtk_kind == VtkKind::polydata ? ".vtp" : ".vtu";
    if (Status e = write_file_atomic((vtk / (file + ext)).string(), encode_vtk(particles, formats.vtk_kind))) {
      return e;
    }
    if (Status e = write_vtk_series(vtk.string(), scene, ext)) return e;
  }
  return std::nullopt;
}

}  // namespace wisp
