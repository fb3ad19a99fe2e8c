#pragma once
// What a spread run writes of its particles without gathering them on one
// process: each frame's PLY file and each checkpoint, every process writing
// its own part into it at once (MPI-IO), and the stats line's figures,
// summed exactly over the processes (io/frame_sums.h). All of it is
// collective: every process of comm calls it, in the same order.

#include <mpi.h>

#include <cstddef>
#include <string>

#include "wisp/error.h"
#include "wisp/io.h"
#include "wisp/particles.h"
#include "wisp/scene.h"
#include "wisp/world.h"

namespace wisp {

// The particles of every process, in rank order (the order one process
// keeps them in), as one file at path: the bytes write_ply would write of
// them all, whole or not at all (a temporary file renamed into place by
// the first process). The same status on every process; `bytes` gets the
// file's size.
Status write_ply_spread(const std::string& path, const Particles& mine, MPI_Comm comm, std::size_t* bytes);

// The particles of every process, in rank order, as one VTK XML file at
// path: the bytes encode_vtk would write of them all (each process
// base64-encodes its own rows and the one or two bytes of the next
// processes' that complete its last group), whole or not at all; the same
// status on every process; `bytes` gets the file's size.
Status write_vtk_spread(const std::string& path, const Particles& mine, VtkKind kind, MPI_Comm comm,
                        std::size_t* bytes);

// A checkpoint of the world spread over comm's processes at `frame`, as one
// file at path: the bytes encode_checkpoint would write of one process's
// world, every process writing its own part of each particle column and
// checksumming it (the pieces' CRCs joined on the first, which writes the
// rest). The first process's world must hold the ledgers and counts of the
// whole simulation (World::collect_parts). Whole or not at all; the same
// status on every process; `bytes` gets the file's size.
Status write_checkpoint_spread(const std::string& path, int frame, uint64_t scene_fingerprint, const World& world,
                               MPI_Comm comm, std::size_t* bytes);

// The stats line's particle figures of every process's particles, on the
// first process (the others get their own share's).
FrameStats measure_spread(const Particles& mine, const SceneDef& scene, MPI_Comm comm);

// A string of the root process's, on every process.
std::string broadcast_string(std::string s, int root, MPI_Comm comm);
// The first failure of any process (the lowest rank's), the same on all.
Status agree_status(const Status& local, MPI_Comm comm);

}  // namespace wisp
