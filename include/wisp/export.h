#pragma once
// Files for other tools beside the PLY frames: OpenVDB volumes (Blender,
// Houdini) and VTK XML particle files with a ParaView time series. `wisp
// run` writes them per frame when the scene's output.export asks; `wisp
// export` writes them from a finished run. Every file is written whole
// (io.h's write_file_atomic).

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "wisp/error.h"
#include "wisp/frames.h"
#include "wisp/particles.h"
#include "wisp/scene.h"
#include "wisp/volume.h"

namespace wisp {

// One VTK XML file of the particles: the positions as its points, and every
// exported attribute as a point-data array under its own name (vx vy vz
// also as the 3-vector "velocity"), base64-encoded binary.
std::string encode_vtk(const Particles& particles, VtkKind kind);
// A ParaView collection: one (time s, file name relative to the .pvd) per frame.
std::string encode_pvd(const std::vector<std::pair<double, std::string>>& steps);

// encode_vtk's file as its writers make it, in one piece or in every
// process's pieces (a spread run): text, and arrays of one row per particle,
// each array's bytes (a 32-bit byte count, then the rows) base64-encoded.
struct VtkArray {
  std::string before;         // the file's text before the array's base64
  std::size_t row_bytes = 0;  // of one particle
  // The rows of the particles given, whose first is the file's `first`th.
  std::function<std::string(uint64_t first)> rows;
};
struct VtkLayout {
  std::vector<VtkArray> arrays;
  std::string tail;  // after the last array
};
// The layout of a file of `total` particles, of which `particles` are a run.
VtkLayout vtk_layout(const Particles& particles, VtkKind kind, uint64_t total);
// The 32-bit byte count that comes before an array's rows of `bytes` bytes.
std::string vtk_array_head(uint64_t bytes);
// bytes in base64, padded with '=' to a multiple of 4 characters.
void append_base64(std::string& out, std::string_view bytes);
// Its length for n bytes.
constexpr uint64_t base64_size(uint64_t n) { return (n + 2) / 3 * 4; }

// One .vdb: float grids "density" (kg/m^3 of visible aerosol, a fog volume)
// and "temperature" (K, background the ambient), and a vec3 grid "velocity"
// (m/s), in world metres. Voxel (i, j, k)'s centre is at origin + voxel *
// (i, j, k), which is where both Blender and Houdini place index (i, j, k)
// under the grid's linear transform. Only voxels the smoke reaches are stored.
std::string encode_vdb(const VolumeGrid& grid, const SceneDef& scene);

// The VDB file of the particles' grid at path, atomically (its folder made;
// voxel: exports.voxel). With `join`, of every process's particles, written
// by join->first alone.
Status export_vdb(const Particles& particles, const SceneDef& scene, float voxel, const std::string& path,
                  const PieceJoin* join = nullptr);

// dir/frames.pvd, listing every .vtp or .vtu (ext) frame file in dir.
Status write_vtk_series(const std::string& dir, const SceneDef& scene, const char* ext);

// What one frame's export writes into `dir`, as `exports` asks:
// dir/vdb/frame_NNNNN.vdb, and dir/vtk/frame_NNNNN.vtp (or .vtu) with
// dir/vtk/frames.pvd listing every frame file in dir/vtk/.
Status export_frame(const Particles& particles, const SceneDef& scene, const ExportDef& exports,
                    const std::string& dir, int frame);

}  // namespace wisp
