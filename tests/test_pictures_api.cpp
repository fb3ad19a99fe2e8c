// The public API pictures and exporters build on: frames read back from a
// run's folder, colliders posed and tessellated from the scene alone, and
// particles splatted onto a grid by the SPH kernel.
#include <gtest/gtest.h>

#include <omp.h>

#include <map>
#include <utility>

#include "support.h"
#include "wisp/frames.h"
#include "wisp/geometry.h"
#include "wisp/io.h"
#include "wisp/volume.h"
#include "wisp/world.h"

namespace wisp {
namespace {

const char* kSmokeScene = R"({
  "name": "blob",
  "domain": {"min": [-0.5, 0, -0.5], "max": [0.5, 1, 0.5], "boundary": "closed"},
  "solver": {"particle_spacing": 0.04},
  "compositions": {"smoke": {"preset": "wood_smoke"}},
  "emitters": [{"composition": "smoke", "mode": "burst", "shape": {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.15}}],
  "colliders": [{"shape": {"type": "sphere", "center": [0.3, 0.2, 0.3], "radius": 0.1},
                 "motion": {"velocity": [0, 0.5, 0]}}],
  "output": {"frames": 2, "fps": 20, "preview_every": 0}
})";

TEST(Frames, ReadFrameGivesBackEveryExportedAttribute) {
  const SceneDef scene = test::scene_from(kSmokeScene);
  World w(test::compiled(scene));
  ASSERT_FALSE(w.step(1e-3));
  const auto dir = test::temp_dir("frames-read");
  const std::string path = (dir / "f.ply").string();
  ASSERT_FALSE(write_ply(path, w.particles()));
  auto back = read_frame(path);
  ASSERT_TRUE(back) << back.error().text();
  const Particles& a = w.particles();
  ASSERT_EQ(back->size(), a.size());
  ASSERT_GT(a.size(), 100u);
  for (const AttrInfo& info : a.attributes()) {
    const AttrId in = back->find(info.name);
    if (!info.exported) continue;
    ASSERT_LT(in, back->attributes().size()) << info.name;
    const AttrId id = a.find(info.name);
    for (std::size_t i = 0; i < a.size(); ++i) {
      switch (info.type) {
        case AttrType::f32: ASSERT_EQ(back->f32(in)[i], a.f32(id)[i]) << info.name; break;
        case AttrType::u32: ASSERT_EQ(back->u32(in)[i], a.u32(id)[i]) << info.name; break;
        case AttrType::u8: ASSERT_EQ(back->u8(in)[i], a.u8(id)[i]) << info.name; break;
      }
    }
  }
}

// A damaged frame is bad input (render and export exit 2 for it); one that
// cannot be opened is an io error. Both name the file.
TEST(Frames, DamagedFilesAreInvalidInputMissingOnesIoErrorsNamingTheFile) {
  const SceneDef scene = test::scene_from(kSmokeScene);
  World w(test::compiled(scene));
  const auto dir = test::temp_dir("frames-damaged");
  const std::string bytes = encode_ply(w.particles());
  test::write_text(dir / "cut.ply", bytes.substr(0, bytes.size() - 7));
  auto cut = read_frame((dir / "cut.ply").string());
  ASSERT_FALSE(cut);
  EXPECT_EQ(cut.error().kind, Error::Kind::invalid_input);
  EXPECT_NE(cut.error().text().find("cut.ply"), std::string::npos);
  EXPECT_NE(cut.error().text().find("cut short"), std::string::npos);
  auto missing = read_frame((dir / "none.ply").string());
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, Error::Kind::io);
  EXPECT_NE(missing.error().text().find("none.ply"), std::string::npos);
}

TEST(Frames, OpenRunListsTheFramesOfARunAndRefusesOtherFolders) {
  const auto dir = test::temp_dir("frames-run");
  test::write_text(dir / "blob.json", kSmokeScene);
  const auto r = test::run_cli("run " + (dir / "blob.json").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto run = open_run((dir / "out").string());
  ASSERT_TRUE(run) << run.error().text();
  EXPECT_EQ(run->frames, (std::vector<int>{0, 1, 2}));
  EXPECT_DOUBLE_EQ(run->frame_time(2), 0.1);
  EXPECT_EQ(run->scene.name, "blob");
  EXPECT_TRUE(read_frame(run->frame_path(2)));
  auto not_run = open_run(dir.string());
  ASSERT_FALSE(not_run);
  EXPECT_EQ(not_run.error().kind, Error::Kind::invalid_input);
  EXPECT_NE(not_run.error().text().find("scene.resolved.json"), std::string::npos);
}

TEST(Geometry, SphereMeshIsClosedOnTheSurfaceAndFacesOut) {
  const SceneDef scene = test::scene_from(kSmokeScene);
  SceneGeometry g(*test::compiled(scene));
  ASSERT_EQ(g.size(), 1u);
  const SurfaceMesh m = g.rest_mesh(0, scene.domain.min, scene.domain.max, 32);
  ASSERT_GT(m.indices.size(), 300u);
  ASSERT_EQ(m.indices.size() % 3, 0u);
  const Vec3 c{0.3f, 0.2f, 0.3f};
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    EXPECT_NEAR(length(m.positions[v] - c), 0.1f, 0.004f);
    EXPECT_GT(dot(m.normals[v], normalized(m.positions[v] - c)), 0.98f);
  }
  // Closed: every edge is shared by exactly two triangles, once each way.
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) ++edges[{m.indices[t + e], m.indices[t + (e + 1) % 3]}];
    const Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], d = m.positions[m.indices[t + 2]];
    EXPECT_GT(dot(cross(b - a, d - a), (a + b + d) * (1.0f / 3) - c), 0.0f) << "triangle " << t / 3 << " faces in";
  }
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(edges.count({e.second, e.first}), 1u);
  }
}

TEST(Geometry, CollidersArePosedAtTheTimeAsked) {
  const SceneDef scene = test::scene_from(kSmokeScene);
  SceneGeometry g(*test::compiled(scene));
  EXPECT_NEAR(g.distance(0, {0.3f, 0.2f, 0.3f}), -0.1f, 1e-5f);
  g.set_time(0.4);
  EXPECT_NEAR(g.distance(0, {0.3f, 0.4f, 0.3f}), -0.1f, 1e-5f);
  EXPECT_NEAR(g.distance({0.3f, 0.6f, 0.3f}), 0.1f, 1e-5f);
  const ColliderPlacement at = g.placement(0);
  const Vec3 moved = at.to_world({0.3f, 0.3f, 0.3f});
  EXPECT_NEAR(moved.y, 0.5f, 1e-5f);
  EXPECT_GT(dot(g.normal(0, {0.3f, 0.6f, 0.3f}), Vec3{0, 1, 0}), 0.999f);
  EXPECT_FALSE(g.container(0));
}

TEST(Volume, SplatKeepsTheVisibleAerosolMassAndIsTheSameOnAnyThreadCount) {
  const SceneDef scene = test::scene_from(kSmokeScene);
  World w(test::compiled(scene));
  const Particles& P = w.particles();
  double aerosol = 0;
  const auto mass = P.f32(P.find("mass")), a = P.f32(P.find("aerosol_smoke"));
  for (std::size_t i = 0; i < P.size(); ++i) aerosol += static_cast<double>(mass[i]) * a[i];
  ASSERT_GT(aerosol, 0);
  SplatOptions opt;
  opt.voxel = 0.01f;
  const VolumeGrid g = splat(P, scene, opt);
  double sum = 0;
  for (float d : g.density) sum += d;
  const double cell = static_cast<double>(g.voxel) * g.voxel * g.voxel;
  // The kernel integrates to 1; sampled at a fifth of its support it does to
  // well within a percent.
  EXPECT_NEAR(sum * cell / aerosol, 1.0, 0.01);
  // Extinction is the density times the composition's coefficient.
  const float k = scene.compositions[0].extinction, alb = scene.compositions[0].albedo;
  const std::size_t mid = g.index(g.nx / 2, g.ny / 2, g.nz / 2);
  ASSERT_GT(g.density[mid], 0);
  EXPECT_NEAR(g.extinction[mid] / g.density[mid], k, 1e-3 * k);
  EXPECT_NEAR(g.scatter_r[mid] / g.extinction[mid], alb * scene.compositions[0].color.x, 1e-4);
  // Inside the blob the temperature is the particles' (they share one), and it
  // falls to ambient beyond it.
  EXPECT_NEAR(g.temperature[mid], P.f32(P.core().temperature)[0], 0.01);
  EXPECT_NEAR(g.temperature[g.index(0, 0, 0)], scene.ambient.temperature, 0.01);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const VolumeGrid one = splat(P, scene, opt);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.density, g.density);
  EXPECT_EQ(one.temperature, g.temperature);
  EXPECT_EQ(one.vy, g.vy);
}

TEST(Volume, GridGrowsItsVoxelToStayWithinTheLimit) {
  const SceneDef scene = test::scene_from(kSmokeScene);
  World w(test::compiled(scene));
  SplatOptions opt;
  opt.voxel = 0.002f;
  opt.max_voxels = 100000;
  const VolumeGrid g = splat(w.particles(), scene, opt);
  EXPECT_LE(g.size(), opt.max_voxels);
  EXPECT_GT(g.size(), opt.max_voxels / 2);
  EXPECT_GT(g.voxel, opt.voxel);
}

TEST(Volume, NoParticlesGiveAnEmptyGridAtAmbient) {
  const SceneDef scene = test::scene_from(kSmokeScene);
  const VolumeGrid g = splat(Particles{}, scene);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g.density[0], 0.0f);
  EXPECT_EQ(g.temperature[0], scene.ambient.temperature);
}

// read_ply and read_frame read headers with one parser: what one refuses
// the other refuses, both as invalid input naming the file, each with its
// own "damaged ... file" and the same reason.
TEST(Frames, BothPlyReadersRefuseTheSameHeadersForTheSameReason) {
  const auto dir = test::temp_dir("frames-headers");
  const std::string row(4, '\0');
  const std::string head = "ply\nformat binary_little_endian 1.0\n";
  const std::pair<const char*, std::string> cases[] = {
      {"not a PLY file", "plyx\nend_header\n"},
      {"only binary_little_endian PLY is read", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n"},
      {"has type \"double\" (float, uint or uchar expected)", head + "element vertex 0\nproperty double x\nend_header\n"},
      {"bad element line \"element face 1\"",
       head + "element vertex 1\nproperty float x\nelement face 1\nend_header\n" + row},
      {"4 bytes of data for 2 particles of 4 bytes (cut short?)",
       head + "element vertex 2\nproperty float x\nend_header\n" + row},
      {"for 18446744073709551615 particles",
       head + "element vertex 18446744073709551615\nproperty float x\nend_header\n" + row},
  };
  const std::string path = (dir / "bad.ply").string();
  for (const auto& [why, bytes] : cases) {
    test::write_text(path, bytes);
    const auto table = read_ply(path);
    const auto frame = read_frame(path);
    ASSERT_FALSE(table) << why;
    ASSERT_FALSE(frame) << why;
    EXPECT_EQ(table.error().kind, Error::Kind::invalid_input) << why;
    EXPECT_EQ(frame.error().kind, Error::Kind::invalid_input) << why;
    EXPECT_EQ(table.error().where, path);
    EXPECT_EQ(frame.error().where, path);
    EXPECT_EQ(table.error().message.rfind("damaged PLY file: ", 0), 0u) << table.error().message;
    EXPECT_EQ(frame.error().message.rfind("damaged frame file: ", 0), 0u) << frame.error().message;
    EXPECT_NE(table.error().message.find(why), std::string::npos) << table.error().message;
    EXPECT_NE(frame.error().message.find(why), std::string::npos) << frame.error().message;
  }
  // The same header with its whole body is read by both.
  test::write_text(dir / "good.ply", head + "element vertex 1\nproperty float x\nend_header\n" + row);
  const auto table = read_ply((dir / "good.ply").string());
  const auto frame = read_frame((dir / "good.ply").string());
  ASSERT_TRUE(table) << table.error().text();
  ASSERT_TRUE(frame) << frame.error().text();
  EXPECT_EQ(table->rows, 1u);
  EXPECT_EQ(frame->size(), 1u);
  auto missing = read_ply((dir / "none.ply").string());
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, Error::Kind::io);
}

// The registry knows each attribute's unit and size: frame files, checkpoints
// and the viewer take them from it, and a frame read back has them too.
TEST(Frames, TheRegistryGivesEachAttributesUnitAndSize) {
  const SceneDef scene = test::scene_from(kSmokeScene);
  World w(test::compiled(scene));
  ASSERT_FALSE(w.step(1e-3));
  const Particles& P = w.particles();
  ASSERT_GT(P.size(), 0u);
  auto info = [&](std::string_view name) { return P.attributes()[P.find(name)]; };
  EXPECT_EQ(info("x").unit, "m");
  EXPECT_EQ(info("vy").unit, "m/s");
  EXPECT_EQ(info("density").unit, "kg/m^3");
  EXPECT_EQ(info("temperature").unit, "K");
  EXPECT_EQ(info("molar_mass").unit, "kg/mol");
  EXPECT_EQ(info("aerosol_smoke").unit, "1");
  EXPECT_EQ(info("composition").bytes(), 1u);
  EXPECT_EQ(info("id").bytes(), 4u);
  EXPECT_EQ(attr_unit("aerosol_"), "");  // a family's prefix alone names nothing
  EXPECT_EQ(attr_unit("no_such"), "");
  // 45 bytes for the first twelve (docs/scene-format.md), 4 for each float after.
  std::size_t floats_after = 0;
  for (AttrId a = P.core().id + 1; a < P.attributes().size(); ++a) floats_after += P.attributes()[a].exported;
  EXPECT_EQ(P.exported_bytes(), 45 + 4 * floats_after);
  const std::string ply = encode_ply(P);
  EXPECT_EQ(ply.size() - ply.find("end_header\n") - 11, P.size() * P.exported_bytes());
  const auto back = decode_frame(ply, "f.ply");
  ASSERT_TRUE(back) << back.error().text();
  EXPECT_EQ(back->attributes()[back->find("aerosol_smoke")].unit, "1");
  EXPECT_EQ(back->exported_bytes(), P.exported_bytes());
}

}  // namespace
}  // namespace wisp
