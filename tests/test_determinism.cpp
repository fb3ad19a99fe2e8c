// Results do not depend on the thread count: 1, 2 and 3 threads write
// byte-identical frame files.
#include <gtest/gtest.h>

#include <filesystem>

#include "support.h"
#include "wisp/run.h"

namespace wisp {
namespace {

void expect_identical_runs(const std::string& scene_path, int frames, const std::string& tag,
                           NeighbourMode mode, PressureSolver solver = PressureSolver::wcsph) {
  auto scene = load_scene_file(test::source_path(scene_path));
  ASSERT_TRUE(scene) << scene.error().text();
  scene->solver.neighbours = mode;
  scene->solver.pressure_solver = solver;
  std::vector<std::filesystem::path> dirs;
  for (int threads : {1, 2, 3}) {
    const auto dir = test::temp_dir(tag + "-t" + std::to_string(threads));
    RunOptions opt;
    opt.out_dir = dir.string();
    opt.frames = frames;
    opt.threads = threads;
    auto r = run_scene(test::compiled(*scene), opt);
    ASSERT_TRUE(r) << r.error().text();
    dirs.push_back(dir);
  }
  int compared = 0;
  for (int f = 0; f <= frames; ++f) {
    const std::string a = test::read_text(dirs[0] / "frames" / frame_file_name(f));
    ASSERT_FALSE(a.empty());
    for (std::size_t k = 1; k < dirs.size(); ++k) {
      const std::string b = test::read_text(dirs[k] / "frames" / frame_file_name(f));
      ASSERT_EQ(a, b) << "frame " << f << " differs between 1 and " << k + 1 << " threads";
    }
    ++compared;
  }
  EXPECT_EQ(compared, frames + 1);
  // Something happened, so the comparison is not of two empty scenes.
  const std::string last = test::read_text(dirs[0] / "frames" / frame_file_name(frames));
  EXPECT_GT(last.size(), 10000u);
}

TEST(Determinism, DefaultSceneExactModeIsByteIdenticalAcrossThreads) {
  expect_identical_runs("scenes/default.json", 20, "det-exact", NeighbourMode::exact);
}

TEST(Determinism, DefaultSceneCellAverageModeIsByteIdenticalAcrossThreads) {
  expect_identical_runs("scenes/default.json", 20, "det-cell", NeighbourMode::cell_average);
}

TEST(Determinism, DefaultSceneDfsphIsByteIdenticalAcrossThreads) {
  // The solves stop on a mean error: it is summed in a fixed order, so the
  // iteration counts, and the frames, agree too.
  expect_identical_runs("scenes/default.json", 20, "det-dfsph", NeighbourMode::exact, PressureSolver::dfsph);
  expect_identical_runs("scenes/default.json", 10, "det-dfsph-cell", NeighbourMode::cell_average, PressureSolver::dfsph);
}

TEST(Determinism, MixingEntrainingAndCondensingCompositionsAreByteIdenticalAcrossThreads) {
  // Fog and smoke mixing, smoke entraining air and splitting, steam condensing.
  expect_identical_runs("scenes/smoke_through_fog.json", 12, "det-fog", NeighbourMode::exact);
  expect_identical_runs("scenes/kettle_steam.json", 12, "det-steam", NeighbourMode::exact);
}

TEST(Determinism, ClosedBoxWithCollisionsIsByteIdenticalAcrossThreads) {
  expect_identical_runs("scenes/lattice_at_rest.json", 5, "det-lattice", NeighbourMode::exact);
}

}  // namespace
}  // namespace wisp
