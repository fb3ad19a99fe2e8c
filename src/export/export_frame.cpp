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

// The .pvd lists every frame file in the folder, so a run resumed, or
// exported in parts, still gets one whole series.
Status write_pvd(const fs::path& dir, const SceneDef& scene, const char* ext) {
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

}  // namespace

Status export_frame(const Particles& particles, const SceneDef& scene, const ExportDef& formats,
                    const std::string& dir, int frame) {
  const std::string file = fmt::format("frame_{:05d}", frame);
  if (formats.vdb) {
    const fs::path vdb = fs::path(dir) / "vdb";
    if (Status e = make_dir(vdb)) return e;
    SplatOptions opt;
    opt.voxel = formats.voxel;
    const VolumeGrid grid = splat(particles, scene, opt);
    if (Status e = write_file_atomic((vdb / (file + ".vdb")).string(), encode_vdb(grid, scene))) return e;
  }
  if (formats.vtk) {
    const fs::path vtk = fs::path(dir) / "vtk";
    if (Status e = make_dir(vtk)) return e;
    const char* ext = formats.vtk_kind == VtkKind::polydata ? ".vtp" : ".vtu";
    if (Status e = write_file_atomic((vtk / (file + ext)).string(), encode_vtk(particles, formats.vtk_kind))) {
      return e;
    }
    if (Status e = write_pvd(vtk, scene, ext)) return e;
  }
  return std::nullopt;
}

}  // namespace wisp
