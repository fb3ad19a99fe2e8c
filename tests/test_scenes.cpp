// Every scene in scenes/ loads and runs; each does what it is for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "support.h"
#include "wisp/io.h"
#include "wisp/run.h"
#include "wisp/world.h"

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
  auto r = run_scene(test::compiled(*scene), opt);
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

// ---------------------------------------------------------------------------
// The collider scenes. Each runs for as long as its effect takes to show; the
// frame counts are what a single thread manages in a few seconds.

Vec3 position(const PlyTable& f, std::size_t i) {
  return {static_cast<float>(f.at(i, "x")), static_cast<float>(f.at(i, "y")), static_cast<float>(f.at(i, "z"))};
}

// The scene's colliders at t = 0, to ask where the particles are.
World colliders_of(const std::string& scene_path) {
  auto scene = load_scene_file(test::source_path(scene_path));
  EXPECT_TRUE(scene) << scene.error().text();
  return World(test::compiled(scene ? *scene : SceneDef{}));
}

TEST(Scenes, PlatesSmoothVsRoughTheSmokeReachesBothPlatesAndSpreadsFartherUnderGlass) {
  // 1.2 s: the two plumes have risen 0.95 m to the plates (y = 0.98 below) and spread.
  RunOut r = run("scenes/plates_smooth_vs_rough.json", 36);
  const PlyTable f = last_frame(r);
  double spread[2] = {0, 0};
  std::size_t under[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const double cx = side == 0 ? -0.55 : 0.55;  // glass, concrete
    std::vector<double> radius;
    for (std::size_t i = 0; i < f.rows; ++i) {
      const double x = f.at(i, "x") - cx, y = f.at(i, "y"), z = f.at(i, "z");
      if (y > 0.94 && y < 0.98 && std::abs(x) < 0.45 && std::abs(z) < 0.45) radius.push_back(std::hypot(x, z));
    }
    under[side] = radius.size();
    if (radius.empty()) continue;
    std::sort(radius.begin(), radius.end());
    spread[side] = radius[radius.size() * 9 / 10];
  }
  std::printf("plates: %zu particles under the glass plate, 90%% within %.3f m; %zu under the concrete, within %.3f m\n",
              under[0], spread[0], under[1], spread[1]);
  EXPECT_GT(under[0], 100u);
  EXPECT_GT(under[1], 100u);
  EXPECT_GT(spread[0], 1.15 * spread[1]) << "smoke should slide farther under glass than under concrete";
}

TEST(Scenes, DryIceBowlFogSpillsOverTheRim) {
  // The bowl (a shell of a sphere of radius 0.16 at y = 0.38, cut at its
  // equator, the rim) fills and overflows after about 2.5 s.
  RunOut r = run("scenes/dry_ice_bowl.json", 90);
  const PlyTable f = last_frame(r);
  World w = colliders_of("scenes/dry_ice_bowl.json");
  const Vec3 centre{0, 0.38f, 0};
  int spilled = 0, in_bowl = 0;
  for (std::size_t i = 0; i < f.rows; ++i) {
    const Vec3 x = position(f, i);
    for (std::size_t c = 0; c < 2; ++c) ASSERT_GE(w.collider_distance(c, x), 0.0f) << "inside the glass";
    const float d = length(x - centre);
    if (x.y < 0.38f && d > 0.17f) ++spilled;  // outside the bowl, below its rim
    if (x.y < 0.38f && d < 0.15f) ++in_bowl;
  }
  std::printf("bowl: %d particles in it, %d spilled outside below the rim, of %zu\n", in_bowl, spilled, f.rows);
  EXPECT_GT(in_bowl, 1000);
  EXPECT_GT(spilled, 100);
}

TEST(Scenes, ClosedBottleKeepsEverySmokeParticleInside) {
  RunOut r = run("scenes/closed_bottle.json", 30);
  const PlyTable f = last_frame(r);
  World w = colliders_of("scenes/closed_bottle.json");
  ASSERT_GT(f.rows, 1000u);
  float lowest = 1;
  for (std::size_t i = 0; i < f.rows; ++i) lowest = std::min(lowest, w.collider_distance(0, position(f, i)));
  std::printf("bottle: %zu particles, the nearest %.4f m inside the glass\n", f.rows, double(lowest));
  EXPECT_GE(lowest, 0.0f) << "a particle got out of the bottle";
}

TEST(Scenes, ChimneySmokeLeavesTheTopOfThePipe) {
  // The pipe's top is at y = 1.5; the smoke gets there after about 1.3 s.
  RunOut r = run("scenes/chimney.json", 45);
  const PlyTable f = last_frame(r);
  World w = colliders_of("scenes/chimney.json");
  int out_of_top = 0;
  for (std::size_t i = 0; i < f.rows; ++i) {
    const Vec3 x = position(f, i);
    ASSERT_GE(w.collider_distance(0, x), 0.0f) << "inside the pipe's wall";
    if (x.y > 1.5f && std::hypot(x.x, x.z) < 0.3f) ++out_of_top;
  }
  std::printf("chimney: %d of %zu particles above the top of the pipe\n", out_of_top, f.rows);
  EXPECT_GT(out_of_top, 100);
}

TEST(Scenes, FabricScreenLetsSomeSmokeThrough) {
  // The screen is 0.03 m thick at x = 0; the smoke reaches it after 0.8 s.
  RunOut r = run("scenes/fabric_screen.json", 33);
  const PlyTable f = last_frame(r);
  int beyond = 0, in_front = 0;
  for (std::size_t i = 0; i < f.rows; ++i) {
    if (f.at(i, "x") > 0.025) ++beyond;
    if (f.at(i, "x") < -0.015) ++in_front;
  }
  std::printf("fabric screen: %d particles beyond it, %d in front, of %zu\n", beyond, in_front, f.rows);
  EXPECT_GT(beyond, 20);
  EXPECT_GT(in_front, beyond) << "the screen should hold most of the smoke back";
  // The screen filters a little of the glycol fog it lets through.
  ASSERT_TRUE(r.stats.back().contains("colliders"));
  EXPECT_GT(r.stats.back()["colliders"][0]["filtered"].get<double>(), 0.0);
}

TEST(Scenes, FanBladeTurnsTheSmokeAboutItsAxis) {
  // The fan turns at +6 rad/s about y; the smoke's mean angular velocity
  // about that axis, sum (r x v)_y / sum r^2, follows it: 0.13 rad/s after
  // 1/3 s (-0.13 with the fan reversed, 0.000 with it still).
  RunOut r = run("scenes/fan_blade.json", 10);
  const PlyTable f = last_frame(r);
  double l = 0, i2 = 0;
  for (std::size_t i = 0; i < f.rows; ++i) {
    const double x = f.at(i, "x"), z = f.at(i, "z");
    l += z * f.at(i, "vx") - x * f.at(i, "vz");
    i2 += x * x + z * z;
  }
  ASSERT_GT(f.rows, 10000u);
  std::printf("fan: the smoke turns at %.4f rad/s\n", l / i2);
  EXPECT_GT(l / i2, 0.05);
}

TEST(Scenes, KettleMeshKeepsTheSmokeOutOfTheKettle) {
  RunOut r = run("scenes/kettle_mesh.json", 30);
  const PlyTable f = last_frame(r);
  World w = colliders_of("scenes/kettle_mesh.json");
  ASSERT_GT(f.rows, 2000u);
  float deepest = 1;
  for (std::size_t i = 0; i < f.rows; ++i) deepest = std::min(deepest, w.collider_distance(0, position(f, i)));
  std::printf("kettle: %zu particles, the nearest %.4f m from the kettle's surface\n", f.rows, double(deepest));
  EXPECT_GE(deepest, 0.0f) << "a particle is inside the kettle";
}

}  // namespace
}  // namespace wisp
