// The partition itself, in processes mpirun started (ctest runs this with 2
// and with 3): every process steps a spread world and, beside it, the whole
// simulation in one world of its own; after every frame the first process
// holds both and compares every particle's every attribute, bit for bit.
// Density and pressure are neighbour sums, so this is also the check that
// the ghosts give each process the neighbours one process sees.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "mpi/mpi_partition.h"
#include "mpi/spread_output.h"
#include "mpi/spread_frame_files.h"
#include "sim/world_state.h"
#include "support.h"
#include "wisp/export.h"
#include "wisp/io.h"
#include "wisp/render.h"
#include "wisp/world.h"

using namespace wisp;
using namespace wisp::test;

namespace {

int rank_here() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

std::shared_ptr<const CompiledScene> scene_file(const std::string& rel) {
  auto s = load_compiled_scene(source_path(rel));
  EXPECT_TRUE(s.ok()) << (s ? "" : s.error().text());
  return s ? *s : compiled(SceneDef{});
}

// Whether a and b hold the same particles in the same order, every attribute
// bit for bit; the first difference is reported.
::testing::AssertionResult same_particles(const Particles& a, const Particles& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << a.size() << " particles against " << b.size();
  for (AttrId k = 0; k < a.attributes().size(); ++k) {
    const AttrInfo& info = a.attributes()[k];
    const void* pa = nullptr;
    const void* pb = nullptr;
    switch (info.type) {
      case AttrType::f32: pa = a.f32(k).data(); pb = b.f32(k).data(); break;
      case AttrType::u32: pa = a.u32(k).data(); pb = b.u32(k).data(); break;
      case AttrType::u8: pa = a.u8(k).data(); pb = b.u8(k).data(); break;
    }
    if (a.size() > 0 && std::memcmp(pa, pb, a.size() * info.bytes()) != 0) {
      return ::testing::AssertionFailure() << "attribute " << info.name << " differs";
    }
  }
  return ::testing::AssertionSuccess();
}

struct Pair {
  World one, spread;
  MpiPartition* part;
  explicit Pair(const std::shared_ptr<const CompiledScene>& c) : one(c), spread(c) {
    auto p = std::make_unique<MpiPartition>(MPI_COMM_WORLD);
    part = p.get();
    spread.set_partition(std::move(p));
  }
};

}  // namespace

// Steps the scene spread and whole side by side, comparing after each frame.
// with_aerosol_sinks: the scene deposits, filters and retires aerosol, and
// the check asks that it did.
static void expect_one_processs_frames(const std::shared_ptr<const CompiledScene>& c, bool with_aerosol_sinks = true,
                                       bool with_retirement = true) {
  Pair w(c);
  const SceneDef& s = c->def();
  for (int f = 1; f <= s.output.frames; ++f) {
    const double t = f / static_cast<double>(s.output.fps);
    ASSERT_FALSE(w.one.advance_to(t));
    ASSERT_FALSE(w.spread.advance_to(t));
    w.spread.collect_parts();
    if (rank_here() == 0) {
      EXPECT_TRUE(same_particles(w.one.particles(), w.spread.particles())) << "frame " << f;
      const AerosolBalance a = w.one.aerosol_balance(), b = w.spread.aerosol_balance();
      EXPECT_EQ(a.deposited, b.deposited);
      EXPECT_EQ(a.filtered, b.filtered);
      EXPECT_EQ(a.retired, b.retired);
      EXPECT_EQ(a.emitted, b.emitted);
      for (std::size_t k = 0; k < s.colliders.size(); ++k) {
        const auto da = w.one.deposits(k), db = w.spread.deposits(k);
        ASSERT_EQ(da.size(), db.size());
        for (std::size_t i = 0; i < da.size(); ++i) EXPECT_EQ(da[i].mass, db[i].mass);
      }
      EXPECT_EQ(w.one.max_neighbours(), w.spread.max_neighbours());
      EXPECT_EQ(w.one.mean_neighbours(), w.spread.mean_neighbours());
      EXPECT_EQ(w.one.culling().tests, w.spread.culling().tests);
    }
    w.spread.release_parts();
    EXPECT_EQ(w.one.time(), w.spread.time());
    EXPECT_EQ(w.one.step_count(), w.spread.step_count());
  }
  // The scene does what it is here for: aerosol deposited, filtered, retired.
  if (rank_here() == 0) {
    w.spread.collect_parts();
    const AerosolBalance b = w.spread.aerosol_balance();
    if (with_aerosol_sinks) {
      EXPECT_GT(b.deposited, 0);
      EXPECT_GT(b.filtered, 0);
    }
    if (with_retirement) {
      EXPECT_GT(b.retired, 0);
    }
  } else {
    w.spread.collect_parts();
  }
  w.spread.release_parts();
}

TEST(SpreadMpi, EveryParticleOfEveryFrameIsOneProcesssBitForBit) {
  expect_one_processs_frames(scene_file("tests/scenes/spread_mixed.json"));
}

// The cell_average mode reads means over whole cells: the ghosts' cells must
// be whole too.
TEST(SpreadMpi, InCellAverageModeEveryParticleIsOneProcesssBitForBit) {
  auto s = load_scene_file(source_path("tests/scenes/spread_mixed.json"));
  ASSERT_TRUE(s.ok());
  s->solver.neighbours = NeighbourMode::cell_average;
  expect_one_processs_frames(compiled(*s));
}

// The dfsph solves read the neighbours' values each pass wrote: the ghosts
// take their owners' after every pass, and the mean error each pass stops on
// is one exact sum over every process. (The rotating plate is held still:
// with it, dfsph blows this scene up at 0.39 s in one process too.)
TEST(SpreadMpi, InDfsphModeEveryParticleIsOneProcesssBitForBit) {
  auto s = load_scene_file(source_path("tests/scenes/spread_mixed.json"));
  ASSERT_TRUE(s.ok());
  s->solver.pressure_solver = PressureSolver::dfsph;
  s->colliders[1].motion = MotionDef{};
  expect_one_processs_frames(compiled(*s));
}

// Air mode in a closed box: the domain filled with air particles, bursts
// that replace the air in their shapes, smoke turning into air at the end
// of its lifetime, the walls' terms in the solves.
TEST(SpreadMpi, InAirModeEveryParticleIsOneProcesssBitForBit) {
  expect_one_processs_frames(scene_file("tests/scenes/spread_air.json"), false);
}

// Air through open faces: wind enters through an inflow face's buffer,
// leaves through two outflow faces, and refills their buffers where the flow
// comes back in; the coarse level's operator and right-hand side are summed
// over the processes; the buffers' velocities come from their owners.
TEST(SpreadMpi, InAirModeWithOpenFacesEveryParticleIsOneProcesssBitForBit) {
  expect_one_processs_frames(scene_file("tests/scenes/spread_air_open.json"), false, false);
}

// A burst flying apart in every direction from the middle of the domain:
// particles cross from process to process through every kind of boundary
// between their cells, and the result is still one process's.
TEST(SpreadMpi, ParticlesMovingEveryWayMigrateAndStayOneProcesss) {
  const auto c = compiled(scene_from(R"({
    "domain": {"min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5], "boundary": "open"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.025},
    "compositions": {"smoke": {"aerosol": {"loading": 0.005}}},
    "emitters": [{"mode": "burst", "velocity_jitter": 1.5, "temperature": 293.15,
                  "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 0.15}}],
    "output": {"fps": 60, "frames": 12, "preview_every": 0}
  })"));
  Pair w(c);
  // Which process owns each particle (by id), and where it is.
  auto owners = [&w]() {
    std::map<uint32_t, std::tuple<int, float, float, float>> at;
    const Particles& P = w.spread.particles();
    const auto& core = P.core();
    const int n = static_cast<int>(P.size()), r = rank_here(), size = w.part->size();
    std::vector<int> counts(static_cast<std::size_t>(size));
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::vector<float> mine;
    for (int i = 0; i < n; ++i) {
      mine.insert(mine.end(), {static_cast<float>(P.u32(core.id)[i]), P.f32(core.x)[i], P.f32(core.y)[i],
                               P.f32(core.z)[i], static_cast<float>(r)});
    }
    std::vector<int> bytes(static_cast<std::size_t>(size)), displs(static_cast<std::size_t>(size));
    int total = 0;
    for (int k = 0; k < size; ++k) {
      bytes[k] = counts[k] * 5;
      displs[k] = total;
      total += bytes[k];
    }
    std::vector<float> all(static_cast<std::size_t>(total));
    MPI_Allgatherv(mine.data(), n * 5, MPI_FLOAT, all.data(), bytes.data(), displs.data(), MPI_FLOAT, MPI_COMM_WORLD);
    for (std::size_t k = 0; k + 4 < all.size(); k += 5) {
      at[static_cast<uint32_t>(all[k])] = {static_cast<int>(all[k + 4]), all[k + 1], all[k + 2], all[k + 3]};
    }
    return at;
  };
  std::set<std::tuple<int, int, int>> directions;  // the sign of each axis's move, of the particles that changed owner
  const SceneDef& s = c->def();
  ASSERT_FALSE(w.spread.advance_to(1.0 / s.output.fps));
  ASSERT_FALSE(w.one.advance_to(1.0 / s.output.fps));
  auto before = owners();
  for (int f = 2; f <= s.output.frames; ++f) {
    const double t = f / static_cast<double>(s.output.fps);
    ASSERT_FALSE(w.one.advance_to(t));
    ASSERT_FALSE(w.spread.advance_to(t));
    const auto after = owners();
    for (const auto& [id, now] : after) {
      const auto it = before.find(id);
      if (it == before.end() || std::get<0>(it->second) == std::get<0>(now)) continue;
      const float d[3] = {std::get<1>(now) - std::get<1>(it->second), std::get<2>(now) - std::get<2>(it->second),
                          std::get<3>(now) - std::get<3>(it->second)};
      auto sign = [](float v) { return v > 1e-3f ? 1 : (v < -1e-3f ? -1 : 0); };
      directions.insert({sign(d[0]), sign(d[1]), sign(d[2])});
    }
    before = after;
    w.spread.collect_parts();
    if (rank_here() == 0) {
      EXPECT_TRUE(same_particles(w.one.particles(), w.spread.particles())) << "frame " << f;
    }
    w.spread.release_parts();
  }
  // Every one of the 26 directions a particle can cross a boundary in:
  // through faces (one axis moves), edges (two) and corners (three).
  int crossed = 0;
  for (const auto& d : directions) crossed += d != std::tuple<int, int, int>{0, 0, 0} ? 1 : 0;
  EXPECT_EQ(crossed, 26) << "particles changed process moving in " << crossed << " of the 26 directions";
  uint64_t migrated = w.part->tally().migrated;
  MPI_Allreduce(MPI_IN_PLACE, &migrated, 1, MPI_UINT64_T, MPI_MIN, MPI_COMM_WORLD);
  EXPECT_GT(migrated, 0u) << "a process sent no particle to another";
}

// The ranges stay balanced: each process owns about its share.
TEST(SpreadMpi, EachProcessOwnsItsShareOfTheParticles) {
  const auto c = scene_file("tests/scenes/spread_mixed.json");
  World spread(c);
  auto p = std::make_unique<MpiPartition>(MPI_COMM_WORLD);
  MpiPartition* part = p.get();
  spread.set_partition(std::move(p));
  ASSERT_FALSE(spread.advance_to(10.0 / 30.0));
  const auto n = static_cast<uint64_t>(spread.particles().size());
  const uint64_t total = part->sum(n);
  uint64_t most = n;
  MPI_Allreduce(MPI_IN_PLACE, &most, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
  const double share = static_cast<double>(total) / part->size();
  // Ranges are cut between buckets of whole rows of cells: a few hundred
  // particles at this size.
  EXPECT_LT(static_cast<double>(most), 1.25 * share) << most << " of " << total;
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  // Only the first process prints what passed; every process's failures print.
  if (rank_here() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  int any = failed;
  MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}

// Each frame's file written by every process at once, each its own rows, and
// its stats summed over them: neither gathers the particles, and both are
// one process's bytes and figures.
TEST(SpreadMpi, FrameFilesAndStatsAreEveryProcesssWithoutGatheringAndOneProcesss) {
  const auto c = scene_file("tests/scenes/spread_mixed.json");
  const SceneDef& s = c->def();
  Pair w(c);
  const std::string dir = broadcast_string(rank_here() == 0 ? temp_dir("spread-output").string() : "", 0,
                                           MPI_COMM_WORLD);
  for (int f = 1; f <= 4; ++f) {
    const double t = f / static_cast<double>(s.output.fps);
    ASSERT_FALSE(w.one.advance_to(t));
    ASSERT_FALSE(w.spread.advance_to(t));
    EXPECT_FALSE(w.spread.collect_parts(false)) << "no process holds every particle";
    if (rank_here() == 0) {
      EXPECT_LT(w.spread.particles().size(), w.one.particles().size()) << "the first process gathered them";
    }
    const std::string path = dir + "/frame_" + std::to_string(f) + ".ply";
    std::size_t bytes = 0;
    ASSERT_FALSE(write_ply_spread(path, w.spread.particles(), MPI_COMM_WORLD, &bytes));
    const FrameStats got = measure_spread(w.spread.particles(), s, MPI_COMM_WORLD);
    if (rank_here() == 0) {
      const std::string one = encode_ply(w.one.particles());
      EXPECT_EQ(bytes, one.size());
      EXPECT_TRUE(read_text(path) == one) << "frame " << f << " differs from one process's";
      const FrameStats want = measure(w.one.particles(), s);
      EXPECT_EQ(got.particles, want.particles);
      EXPECT_EQ(got.kinetic_energy, want.kinetic_energy);
      EXPECT_EQ(got.mass, want.mass);
      for (int a = 0; a < 3; ++a) EXPECT_EQ(got.centroid[a], want.centroid[a]);
      EXPECT_EQ(got.t_min, want.t_min);
      EXPECT_EQ(got.t_mean, want.t_mean);
      EXPECT_EQ(got.t_max, want.t_max);
      EXPECT_EQ(got.by_composition, want.by_composition);
      EXPECT_EQ(got.aerosol_mass, want.aerosol_mass);
      EXPECT_EQ(got.aerosol.airborne, want.aerosol.airborne);
      EXPECT_EQ(got.aerosol.airborne, w.one.aerosol_balance().airborne);
      EXPECT_GT(got.aerosol.airborne, 0.0);
    }
    w.spread.release_parts();
  }
  if (rank_here() == 0) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path() << " left behind";
    }
  }
}

// The pictures a spread run draws without gathering the particles (a
// preview, a render, a VDB grid): each process splats its own and the first
// joins them; the files are one process's of every particle, byte for byte.
// spread_mixed's smoke is every particle's; spread_air's aerosol is mixed
// into its air particles, which only the fields (the VDB) draw whole.
TEST(SpreadMpi, PicturesJoinedFromEveryProcesssParticlesAreOneProcesss) {
  for (const char* file : {"tests/scenes/spread_mixed.json", "tests/scenes/spread_air.json"}) {
    auto loaded = load_scene_file(source_path(file));
    ASSERT_TRUE(loaded.ok()) << file;
    SceneDef def = *loaded;
    def.output.render.width = 96;
    def.output.render.height = 72;
    def.output.preview_width = 160;
    def.output.preview_height = 120;
    const auto c = compiled(def);
    const SceneDef& s = c->def();
    Pair w(c);
    const std::string dir = broadcast_string(rank_here() == 0 ? temp_dir("spread-pictures").string() : "", 0,
                                             MPI_COMM_WORLD);
    SceneGeometry geometry(*c);
    for (int f = 2; f <= 6; f += 4) {
      const double t = f / static_cast<double>(s.output.fps);
      ASSERT_FALSE(w.one.advance_to(t));
      ASSERT_FALSE(w.spread.advance_to(t));
      EXPECT_FALSE(w.spread.collect_parts(false));
      const std::string at = dir + "/" + std::to_string(f);
      ASSERT_FALSE(write_frame_file_spread(FrameFile::preview, at + ".preview.png", w.spread, &geometry, MPI_COMM_WORLD));
      ASSERT_FALSE(write_frame_file_spread(FrameFile::render, at + ".render.png", w.spread, &geometry, MPI_COMM_WORLD));
      ASSERT_FALSE(write_frame_file_spread(FrameFile::vdb, at + ".vdb", w.spread, &geometry, MPI_COMM_WORLD));
      // A VDB file carries a random id of its own, so the grid is compared.
      SplatOptions opt;
      opt.voxel = s.output.exports.voxel;
      const PieceJoin join = join_over(MPI_COMM_WORLD);
      const VolumeGrid joined = splat(w.spread.particles(), s, opt, &join);
      if (rank_here() == 0) {
        const Particles& all = w.one.particles();
        EXPECT_LT(w.spread.particles().size(), all.size()) << "the first process gathered them";
        EXPECT_TRUE(read_text(at + ".preview.png") ==
                    encode_preview_png(all, s, preview_range(s), w.one.collider_surfaces(kPreviewSurfaceResolution)))
            << file << " frame " << f << ": the preview differs from one process's";
        EXPECT_TRUE(read_text(at + ".render.png") ==
                    encode_png(render_particles(all, geometry, s, s.output.render, w.one.time())))
            << file << " frame " << f << ": the render differs from one process's";
        const VolumeGrid grid = splat(all, s, opt);
        EXPECT_GT(*std::max_element(grid.density.begin(), grid.density.end()), 0.0f) << file << ": nothing to see";
        EXPECT_EQ(joined.nx, grid.nx);
        EXPECT_EQ(joined.ny, grid.ny);
        EXPECT_EQ(joined.nz, grid.nz);
        EXPECT_EQ(joined.voxel, grid.voxel);
        for (auto field : {&VolumeGrid::density, &VolumeGrid::extinction, &VolumeGrid::scatter_r,
                           &VolumeGrid::temperature, &VolumeGrid::vx, &VolumeGrid::vy, &VolumeGrid::vz}) {
          EXPECT_TRUE(joined.*field == grid.*field) << file << " frame " << f << ": a field of the grid differs";
        }
        EXPECT_EQ(read_text(at + ".vdb").size(), encode_vdb(grid, s).size()) << file << " frame " << f;
      }
      w.spread.release_parts();
    }
  }
}

// A VTK file written by every process at once, each base64-encoding its own
// rows: one process's file byte for byte, however the particles are shared
// (a process with none, or with a single one, whose last three-byte groups
// need bytes of processes further on).
TEST(SpreadMpi, AVtkFileWrittenByEveryProcessIsOneProcesss) {
  const auto c = scene_file("tests/scenes/spread_mixed.json");
  World one(c);
  ASSERT_FALSE(one.advance_to(3.0 / c->def().output.fps));
  const Particles& all = one.particles();
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::size_t n = all.size(), r = static_cast<std::size_t>(rank_here()), parts = static_cast<std::size_t>(size);
  ASSERT_GT(n, 10 * parts);
  const std::string dir = broadcast_string(rank_here() == 0 ? temp_dir("spread-vtk").string() : "", 0, MPI_COMM_WORLD);
  // Each share as [from(r), from(r + 1)).
  const std::vector<std::pair<const char*, std::function<std::size_t(std::size_t)>>> shares = {
      {"even", [&](std::size_t k) { return n * k / parts; }},
      {"none first, then one each", [&](std::size_t k) { return k == parts ? n : k == 0 ? 0 : k - 1; }},
      {"one first, none between", [&](std::size_t k) { return k == parts ? n : k == 0 ? 0 : 1; }},
      {"every row but one on the last", [&](std::size_t k) { return k == parts ? n : k == 0 ? 0 : n - 1; }},
  };
  for (const auto& [name, from] : shares) {
    Particles mine = all;
    mine.keep_range(from(r), from(r + 1));
    for (const VtkKind kind : {VtkKind::polydata, VtkKind::unstructured}) {
      const std::string path = dir + "/frame.vtk";
      std::size_t bytes = 0;
      ASSERT_FALSE(write_vtk_spread(path, mine, kind, MPI_COMM_WORLD, &bytes)) << name;
      if (rank_here() == 0) {
        const std::string want = encode_vtk(all, kind);
        EXPECT_EQ(bytes, want.size()) << name;
        EXPECT_TRUE(read_text(path) == want) << name << ": differs from one process's";
      }
      MPI_Barrier(MPI_COMM_WORLD);
    }
  }
}

// A file no process can create: every process has the same error, naming the
// file, and nothing is left.
TEST(SpreadMpi, AFrameFileThatCannotBeWrittenFailsOnEveryProcessAlike) {
  const auto c = scene_file("tests/scenes/spread_mixed.json");
  Pair w(c);
  ASSERT_FALSE(w.spread.advance_to(1.0 / c->def().output.fps));
  const std::string dir = broadcast_string(rank_here() == 0 ? temp_dir("spread-unwritable").string() : "", 0,
                                           MPI_COMM_WORLD);
  const std::string path = dir + "/no-such-folder/frame_00001.ply";
  const Status e = write_ply_spread(path, w.spread.particles(), MPI_COMM_WORLD, nullptr);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, Error::Kind::io);
  EXPECT_EQ(e->where, path);
  EXPECT_NE(e->message.find("cannot create"), std::string::npos) << e->message;
  int failed = e ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  EXPECT_EQ(failed, 1) << "some process saw no error";
  if (rank_here() == 0) {
    EXPECT_FALSE(std::filesystem::exists(dir + "/no-such-folder"));
  }
}

// A checkpoint written by every process at once, each its part of every
// particle column and its CRC: one process's checkpoint, byte for byte, and
// it decodes.
TEST(SpreadMpi, ACheckpointWrittenByEveryProcessIsOneProcesss) {
  const auto c = scene_file("tests/scenes/spread_mixed.json");
  const SceneDef& s = c->def();
  Pair w(c);
  const std::string dir = broadcast_string(rank_here() == 0 ? temp_dir("spread-checkpoint").string() : "", 0,
                                           MPI_COMM_WORLD);
  const uint64_t fp = scene_fingerprint(s);
  for (int f : {2, 9}) {  // by frame 9 the plate has taken aerosol: the ledgers' tail is not empty
    ASSERT_FALSE(w.one.advance_to(f / static_cast<double>(s.output.fps)));
    ASSERT_FALSE(w.spread.advance_to(f / static_cast<double>(s.output.fps)));
    EXPECT_FALSE(w.spread.collect_parts(false));
    const std::string path = dir + "/checkpoint_" + std::to_string(f) + ".wisp";
    std::size_t bytes = 0;
    ASSERT_FALSE(write_checkpoint_spread(path, f, fp, w.spread, MPI_COMM_WORLD, &bytes));
    if (rank_here() == 0) {
      const std::string one = encode_checkpoint(f, fp, w.one.save_state());
      const std::string got = read_text(path);
      EXPECT_EQ(bytes, one.size());
      EXPECT_TRUE(got == one) << "frame " << f << ": the checkpoint differs from one process's";
      auto decoded = decode_checkpoint(got, fp, path);
      ASSERT_TRUE(decoded) << decoded.error().text();
      EXPECT_EQ(decoded->frame, f);
      if (f == 9) {
        EXPECT_GT(w.one.aerosol_balance().deposited, 0.0);
      }
    }
    w.spread.release_parts();
  }
}

// A world built spread from the start (World(scene, part), as mpirun runs
// build it): each process makes only its share of the initial air, the last
// keeps the bursts at t = 0, and the processes' particles in order are the
// whole world's, before the first step and after every frame.
TEST(SpreadMpi, AWorldBuiltSpreadHoldsItsShareAndIsOneProcesssBitForBit) {
  for (const char* file : {"tests/scenes/spread_air.json", "tests/scenes/spread_air_open.json"}) {
    const auto c = scene_file(file);
    const SceneDef& s = c->def();
    World one(c);
    World spread(c, std::make_unique<MpiPartition>(MPI_COMM_WORLD));
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const auto share = static_cast<double>(one.particles().size()) / size;
    // The exchange places each by its cell: a share, give or take the ranges' rounding.
    EXPECT_LT(static_cast<double>(spread.particles().size()), 1.3 * share) << file;
    EXPECT_GT(static_cast<double>(spread.particles().size()), 0.7 * share) << file;
    for (int f = 0; f <= 4; ++f) {
      if (f > 0) {
        const double t = f / static_cast<double>(s.output.fps);
        ASSERT_FALSE(one.advance_to(t));
        ASSERT_FALSE(spread.advance_to(t));
      }
      EXPECT_EQ(spread.collect_parts(true), rank_here() == 0) << "the first holds every particle, the others theirs";
      if (rank_here() == 0) {
        EXPECT_TRUE(same_particles(one.particles(), spread.particles())) << file << ", frame " << f;
        EXPECT_EQ(one.aerosol_balance().emitted, spread.aerosol_balance().emitted) << file;
      }
      spread.release_parts();
    }
  }
}

// A resumed run's processes each load their run of the checkpoint's
// particles (World::load_share), and go on as one process does.
TEST(SpreadMpi, SharesOfASavedStateGoOnAsTheWholeState) {
  const auto c = scene_file("tests/scenes/spread_mixed.json");
  const SceneDef& s = c->def();
  World one(c);
  ASSERT_FALSE(one.advance_to(3.0 / s.output.fps));
  World spread(c, std::make_unique<MpiPartition>(MPI_COMM_WORLD));
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::size_t n = one.particles().size();
  const auto r = static_cast<std::size_t>(rank), p = static_cast<std::size_t>(size);
  ASSERT_FALSE(spread.load_share(one.save_state_rows(n * r / p, n * (r + 1) / p)));
  EXPECT_EQ(spread.particles().size(), n * (r + 1) / p - n * r / p);
  for (int f = 4; f <= 8; ++f) {
    const double t = f / static_cast<double>(s.output.fps);
    ASSERT_FALSE(one.advance_to(t));
    ASSERT_FALSE(spread.advance_to(t));
    spread.collect_parts(true);
    if (rank == 0) {
      EXPECT_TRUE(same_particles(one.particles(), spread.particles())) << "frame " << f;
    }
    spread.release_parts();
  }
}
