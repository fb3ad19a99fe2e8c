#pragma once
// A spread run's frame files beside the PLY (wisp/run.h's FrameFile)
// without gathering the particles. Pictures (previews, renders, VDB grids):
// every process splats its own into the frame's image or grid, whose sums
// are whole multiples of a unit (core/fixed_point.h), and the first process
// adds the pieces and writes the file; the picture is the same bits as one
// process's of every particle. VTK files: every process writes its own rows
// (write_vtk_spread).

#include <mpi.h>

#include <string>

#include "wisp/error.h"
#include "wisp/geometry.h"
#include "wisp/run.h"
#include "wisp/volume.h"
#include "wisp/world.h"

namespace wisp {

// The processes of comm as a PieceJoin (its maxima on all, its sums on the first).
PieceJoin join_over(MPI_Comm comm);

// A frame's file at path of every process's particles. Collective. A
// picture is written by the first process (whose status it is; the others
// get none); a VTK file by all (the same status on all).
// geometry: the scene's colliders, on the first process (the others pass null).
Status write_frame_file_spread(FrameFile what, const std::string& path, const World& world, SceneGeometry* geometry,
                               MPI_Comm comm);

}  // namespace wisp
