// Every scene in scenes/ loads and runs; each does what it is for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

PlyTable last_frame(const RunOut& r) {
  auto frame = read_ply((r.dir / "frames" / frame_file_name(static_cast<int>(r.stats.size()) - 1)).string());
  EXPECT_TRUE(frame) << frame.error().text();
  return frame ? *frame : PlyTable{};
}

// The median horizontal distance of the particles with lo <= y < hi from
// their own centre (a stream that sways is still thin; a few strays do not
// widen it).
double median_radius(const PlyTable& f, double lo, double hi, int& count) {
  std::vector<std::size_t> in;
  double sx = 0, sz = 0;
  for (std::size_t i = 0; i < f.rows; ++i) {
    const double y = f.at(i, "y");
    if (y < lo || y >= hi) continue;
    in.push_back(i);
    sx += f.at(i, "x"); sz += f.at(i, "z");
  }
  count = static_cast<int>(in.size());
  if (in.empty()) return 0.0;
  const double mx = sx / count, mz = sz / count;
  std::vector<double> r;
  for (std::size_t i : in) r.push_back(std::hypot(f.at(i, "x") - mx, f.at(i, "z") - mz));
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
  return r[r.size() / 2];
}

TEST(Scenes, DryIceFogPoursOffTheTableAndPoolsOnTheFloor) {
  RunOut r = run("scenes/dry_ice_table.json", 90);
  const PlyTable f = last_frame(r);
  int on_table = 0, on_floor = 0, above = 0;
  for (std::size_t i = 0; i < f.rows; ++i) {
    const double x = f.at(i, "x"), y = f.at(i, "y"), z = f.at(i, "z");
    ASSERT_FALSE(std::abs(x) < 0.4 && std::abs(z) < 0.25 && std::abs(y - 0.78) < 0.02) << "inside the table";
    if (std::abs(x) < 0.4 && std::abs(z) < 0.25 && y > 0.8 && y < 0.9) ++on_table;
    if (y < 0.15) ++on_floor;
    if (y > 1.0) ++above;
  }
  std::printf("fog: %d on the table, %d on the floor, %d above 1 m, of %zu\n", on_table, on_floor, above, f.rows);
  EXPECT_GT(on_table, 100);
  EXPECT_GT(on_floor, 300);
  EXPECT_LT(above, static_cast<int>(f.rows) / 50);  // heavy fog does not rise
}

TEST(Scenes, CigaretteSmokeRisesAsAThinStreamThatWidens) {
  RunOut r = run("scenes/cigarette.json", 90);
  const PlyTable f = last_frame(r);
  int near_n = 0, high_n = 0;
  const double near_source = median_radius(f, 0.12, 0.2, near_n), high = median_radius(f, 0.35, 0.8, high_n);
  std::printf("cigarette: median radius %.4f m just above the tip (%d), %.4f m higher up (%d)\n", near_source, near_n,
              high, high_n);
  ASSERT_GT(near_n, 20);  // a stream a few particles across
  ASSERT_GT(high_n, 50);
  EXPECT_LT(near_source, 0.015);  // a thin stream, a couple of source radii
  EXPECT_GT(high, 2 * near_source);
}

TEST(Scenes, MushroomCloudRisesAndSpreadsWiderThanItsStem) {
  RunOut r = run("scenes/mushroom_cloud.json", 30);
  const PlyTable f = last_frame(r);
  double cap_y = 0, cap_r2 = 0, stem_r2 = 0;
  int cap = 0, stem = 0;
  for (std::size_t i = 0; i < f.rows; ++i) {
    const double r2 = f.at(i, "x") * f.at(i, "x") + f.at(i, "z") * f.at(i, "z");
    if (f.at(i, "composition") == 0) { cap_y += f.at(i, "y"); cap_r2 += r2; ++cap; }
    else if (f.at(i, "y") < 0.6) { stem_r2 += r2; ++stem; }
  }
  ASSERT_GT(cap, 1000);
  ASSERT_GT(stem, 100);
  cap_y /= cap;
  const double cap_r = std::sqrt(cap_r2 / cap), stem_r = std::sqrt(stem_r2 / stem);
  std::printf("mushroom: cap at %.2f m, median radius %.3f m; stem median radius %.3f m\n", cap_y, cap_r, stem_r);
  EXPECT_GT(cap_y, 1.0);          // from 0.35 m in one second
  EXPECT_GT(cap_r, 0.3 * 0.775);  // wider than the burst's own median radius (0.775 R)
  EXPECT_GT(cap_r, stem_r);
}

TEST(Scenes, KettleSteamIsInvisibleAtTheSpoutAndCondensesFurtherOut) {
  RunOut r = run("scenes/kettle_steam.json", 30);
  EXPECT_GT(r.stats.back()["aerosol_mass"]["steam"].get<double>(), 0.0);  // none was emitted
  const PlyTable f = last_frame(r);
  double near = 0, far = 0;
  int near_n = 0, far_n = 0;
  for (std::size_t i = 0; i < f.rows; ++i) {
    const double dx = f.at(i, "x") - 0.2, dy = f.at(i, "y") - 0.3, dz = f.at(i, "z");
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (d < 0.04) { near += f.at(i, "aerosol_steam"); ++near_n; }
    if (d > 0.15 && d < 0.35) { far += f.at(i, "aerosol_steam"); ++far_n; }
  }
  ASSERT_GT(near_n, 20);
  ASSERT_GT(far_n, 20);
  std::printf("steam droplets: %.2e of the mass at the spout, %.2e further out\n", near / near_n, far / far_n);
  EXPECT_GT(far / far_n, 3 * near / near_n);
}

TEST(Scenes, HotSmokeRisesThroughTheFogLayerAndMixesWithIt) {
  RunOut r = run("scenes/smoke_through_fog.json", 60);
  const PlyTable f = last_frame(r);
  int smoke_above = 0, fog = 0, smoke_with_fog = 0;
  double fog_y = 0;
  for (std::size_t i = 0; i < f.rows; ++i) {
    if (f.at(i, "composition") == 0) { fog_y += f.at(i, "y"); ++fog; continue; }
    if (f.at(i, "y") > 0.4) ++smoke_above;
    if (f.at(i, "aerosol_fog") > 1e-5) ++smoke_with_fog;
  }
  ASSERT_GT(fog, 1000);
  fog_y /= fog;
  std::printf("fog centroid %.3f m; %d smoke particles above the layer, %d carrying fog droplets\n", fog_y,
              smoke_above, smoke_with_fog);
  EXPECT_LT(fog_y, 0.15);  // the layer stays down
  EXPECT_GT(smoke_above, 100);
  EXPECT_GT(smoke_with_fog, 50);
}

}  // namespace
}  // namespace wisp
