#pragma once
// Files for other tools beside the PLY frames: OpenVDB volumes (Blender,
// Houdini) and VTK XML particle files with a ParaView time series. `wisp
// run` writes them per frame when the scene's output.export asks; `wisp
// export` writes them from a finished run. Every file is written whole
// (io.h's write_file_atomic).

#include <string>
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

// One .vdb: float grids "density" (kg/m^3 of visible aerosol, a fog volume)
// and "temperature" (K, background the ambient), and a vec3 grid "velocity"
// (m/s), in world metres. Voxel (i, j, k)'s centre is at origin + voxel *
// (i, j, k), which is where both Blender and Houdini place index (i, j, k)
// under the grid's linear transform. Only voxels the smoke reaches are stored.
std::string encode_vdb(const VolumeGrid& grid, const SceneDef& scene);

// What one frame's export writes into `dir`, as `exports` asks:
// dir/vdb/frame_NNNNN.vdb, and dir/vtk/frame_NNNNN.vtp (or .vtu) with
// dir/vtk/frames.pvd listing every frame file in dir/vtk/.
Status export_frame(const Particles& particles, const SceneDef& scene, const ExportDef& exports,
                    const std::string& dir, int frame);

}  // namespace wisp
