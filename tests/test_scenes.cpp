// Every scene in scenes/ loads and runs; each does what it is for.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support.h"
#include "wisp/io.h"
#include "wisp/run.h"

namespace wisp {
namespace {

struct RunOut {
  std::filesystem::path dir;
  std::vector<nlohmann::json> stats;
};

RunOut run(const std::string& scene_path, int frames) {
  RunOut out;
  auto scene = load_scene_file(test::source_path(scene_path));
  EXPECT_TRUE(scene) << scene.error().text();
  if (!scene) return out;
  out.dir = test::temp_dir("scene-" + slug(scene->name));
  RunOptions opt;
  opt.out_dir = out.dir.string();
  opt.frames = frames;
  auto r = run_scene(*scene, opt);
  EXPECT_TRUE(r) << r.error().text();
  std::istringstream lines(test::read_text(out.dir / "stats.jsonl"));
  std::string line;
  while (std::getline(lines, line)) out.stats.push_back(nlohmann::json::parse(line));
  return out;
}

TEST(Scenes, EverySceneFileLoads) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::source_path("scenes"))) {
    if (e.path().extension() != ".json") continue;
    auto s = load_scene_file(e.path().string());
    EXPECT_TRUE(s) << e.path() << ": " << (s ? "" : s.error().text());
    ++count;
  }
  EXPECT_GE(count, 3);
}

TEST(Scenes, DefaultPlumeRisesHitsThePlateAndSpreadsUnderIt) {
  // 1.5 s: the plume has reached the plate at y = 1.2 and spread beneath it.
  RunOut r = run("scenes/default.json", 45);
  ASSERT_EQ(r.stats.size(), 46u);
  const auto& last = r.stats.back();
  EXPECT_GT(last["particles"].get<int>(), 3000);
  EXPECT_GT(last["centroid"][1].get<double>(), 0.6);
  auto frame = read_ply((r.dir / "frames" / frame_file_name(45)).string());
  ASSERT_TRUE(frame) << frame.error().text();
  double widest_under_plate = 0;
  int above_plate = 0;
  for (std::size_t i = 0; i < frame->rows; ++i) {
    const double x = frame->at(i, "x"), y = frame->at(i, "y"), z = frame->at(i, "z");
    ASSERT_FALSE(std::abs(x) < 0.4 && std::abs(z) < 0.4 && std::abs(y - 1.2) < 0.02) << "inside the plate";
    if (y > 1.0 && y < 1.18) widest_under_plate = std::max(widest_under_plate, std::max(std::abs(x), std::abs(z)));
    if (y > 1.25) ++above_plate;
  }
  EXPECT_GT(widest_under_plate, 0.3) << "smoke should spread under the plate toward its edges";
  EXPECT_GT(above_plate, 0) << "smoke should flow round the edges and rise above the plate";
  EXPECT_TRUE(std::filesystem::exists(r.dir / "previews" / preview_file_name(40)));
  EXPECT_TRUE(std::filesystem::exists(r.dir / "previews" / preview_file_name(45)));
}

TEST(Scenes, LatticeAtRestKeepsItsParticlesAndStaysStill) {
  RunOut r = run("scenes/lattice_at_rest.json", 15);
  ASSERT_EQ(r.stats.size(), 16u);
  EXPECT_EQ(r.stats.front()["particles"], r.stats.back()["particles"]);
  // Frames come out at exactly the requested rate, whatever the time steps were.
  for (std::size_t k = 0; k < r.stats.size(); ++k) {
    EXPECT_EQ(r.stats[k]["frame"].get<int>(), static_cast<int>(k));
    EXPECT_EQ(r.stats[k]["time"].get<double>(), static_cast<double>(k) / 30.0) << "frame " << k;
  }
  EXPECT_GT(r.stats.back()["steps"].get<int>(), 15);
  EXPECT_GT(r.stats.front()["particles"].get<int>(), 1000);
  const double m_total = r.stats.back()["particles"].get<double>() * 8e-6;
  // Mean speed from the kinetic energy: far below the sound speed (4.5 m/s).
  EXPECT_LT(std::sqrt(2 * r.stats.back()["kinetic_energy"].get<double>() / m_total), 0.01);
}

TEST(Scenes, CrossWindBendsThePlumeDownwind) {
  RunOut r = run("scenes/crosswind_plume.json", 60);
  ASSERT_EQ(r.stats.size(), 61u);
  const auto& last = r.stats.back();
  EXPECT_GT(last["particles"].get<int>(), 500);
  const double cx = last["centroid"][0].get<double>(), cy = last["centroid"][1].get<double>();
  EXPECT_GT(cx, 0.3) << "the wind blows toward +x";
  EXPECT_GT(cy, 0.2) << "hot smoke still rises";
  EXPECT_NEAR(last["centroid"][2].get<double>(), 0.0, 0.1);
}

}  // namespace
}  // namespace wisp
