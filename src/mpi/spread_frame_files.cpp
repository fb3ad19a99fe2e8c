#include "mpi/spread_frame_files.h"

#include <algorithm>

#include "mpi/spread_output.h"

#include "wisp/export.h"
#include "wisp/image.h"
#include "wisp/io.h"
#include "wisp/render.h"

namespace wisp {
namespace {

// At most this many values a call: MPI counts are ints.
constexpr std::size_t kPiece = std::size_t{1} << 28;

template <class T, class Call>
void in_pieces(std::span<T> values, Call call) {
  for (std::size_t at = 0; at < values.size(); at += kPiece) {
    call(values.data() + at, static_cast<int>(std::min(kPiece, values.size() - at)));
  }
}

}  // namespace

PieceJoin join_over(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  PieceJoin join;
  join.first = rank == 0;
  join.max = [comm](std::span<float> v) {
    in_pieces(v, [comm](float* p, int n) { MPI_Allreduce(MPI_IN_PLACE, p, n, MPI_FLOAT, MPI_MAX, comm); });
  };
  join.sum = [comm, rank](std::span<int64_t> v) {
    in_pieces(v, [comm, rank](int64_t* p, int n) {
      if (rank == 0) {
        MPI_Reduce(MPI_IN_PLACE, p, n, MPI_INT64_T, MPI_SUM, 0, comm);
      } else {
        MPI_Reduce(p, nullptr, n, MPI_INT64_T, MPI_SUM, 0, comm);
      }
    });
  };
  return join;
}

Status write_frame_file_spread(FrameFile what, const std::string& path, const World& world, SceneGeometry* geometry,
                               MPI_Comm comm) {
  const PieceJoin join = join_over(comm);
  const SceneDef& scene = world.scene();
  const Particles& P = world.particles();
  switch (what) {
    case FrameFile::preview: {
      const auto surfaces = join.first ? world.collider_surfaces(kPreviewSurfaceResolution)
                                       : std::vector<std::vector<Vec3>>{};
      const Image image = render_preview(P, scene, preview_range(scene), surfaces, &join);
      if (!join.first) return std::nullopt;
      return write_file_atomic(path, encode_png(image, ToneMap::preview));
    }
    case FrameFile::render: {
      const RenderDef& render = scene.output.render;
      const VolumeGrid grid = splat(P, scene, render_splat_options(render), &join);
      if (!join.first) return std::nullopt;
      geometry->set_time(world.time());
      return write_file_atomic(path, encode_png(render_volume(grid, *geometry, scene, render)));
    }
    case FrameFile::vdb: return export_vdb(P, scene, scene.output.exports.voxel, path, &join);
    case FrameFile::vtk: return write_vtk_spread(path, P, scene.output.exports.vtk_kind, comm, nullptr);
  }
  return std::nullopt;
}

}  // namespace wisp
