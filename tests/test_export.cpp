// Exports: VTK XML particle files read back by parsing them, and OpenVDB
// volumes read back with OpenVDB, against what was written.
#include <gtest/gtest.h>

#include <openvdb/openvdb.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <regex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "support.h"
#include "wisp/export.h"
#include "wisp/volume.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using json = nlohmann::json;

const char* kScene = R"({
  "name": "export blob",
  "domain": {"min": [-0.5, 0, -0.5], "max": [0.5, 1, 0.5], "boundary": "closed"},
  "solver": {"particle_spacing": 0.04},
  "compositions": {"smoke": {"preset": "wood_smoke"}},
  "emitters": [{"composition": "smoke", "mode": "burst", "velocity": [0.1, 0.3, 0],
                "shape": {"type": "sphere", "center": [0.1, 0.5, 0], "radius": 0.12}}],
  "output": {"frames": 2, "fps": 20, "preview_every": 0}
})";

std::string unbase64(const std::string& text) {
  auto value = [](char ch) -> int {
    if (ch >= 'A' && ch <= 'Z') return ch - 'A';
    if (ch >= 'a' && ch <= 'z') return ch - 'a' + 26;
    if (ch >= '0' && ch <= '9') return ch - '0' + 52;
    if (ch == '+') return 62;
    if (ch == '/') return 63;
    return -1;
  };
  std::string out;
  uint32_t acc = 0;
  int bits = 0;
  for (char ch : text) {
    const int v = value(ch);
    if (v < 0) continue;
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xff);
    }
  }
  return out;
}

struct VtkArray {
  std::string type;
  int components = 1;
  std::string bytes;  // without the count
};

// Every DataArray of a VTK XML file by name, decoded.
std::map<std::string, VtkArray> parse_vtk(const std::string& xml) {
  std::map<std::string, VtkArray> out;
  static const std::regex array(
      R"re(<DataArray type="(\w+)" Name="(\w+)" NumberOfComponents="(\d+)" format="binary">\s*([A-Za-z0-9+/=]*)\s*</DataArray>)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), array); it != std::sregex_iterator(); ++it) {
    const std::string raw = unbase64((*it)[4]);
    uint32_t count = 0;
    std::memcpy(&count, raw.data(), 4);
    EXPECT_EQ(count + 4u, raw.size()) << (*it)[2];
    out[(*it)[2]] = {(*it)[1], std::stoi((*it)[3]), raw.substr(4)};
  }
  return out;
}

template <class T>
T element(const VtkArray& a, std::size_t i) {
  T v;
  std::memcpy(&v, a.bytes.data() + i * sizeof(T), sizeof(T));
  return v;
}

TEST(Export, VtkHoldsEveryExportedAttributeAndTheParticlesAsVertices) {
  const SceneDef scene = test::scene_from(kScene);
  World w(test::compiled(scene));
  ASSERT_FALSE(w.step(2e-3));
  const Particles& P = w.particles();
  for (VtkKind kind : {VtkKind::polydata, VtkKind::unstructured}) {
    const std::string xml = encode_vtk(P, kind);
    EXPECT_NE(xml.find(kind == VtkKind::polydata ? "<VTKFile type=\"PolyData\"" : "<VTKFile type=\"UnstructuredGrid\""),
              std::string::npos);
    EXPECT_NE(xml.find(fmt::format("NumberOfPoints=\"{}\"", P.size())), std::string::npos);
    const auto arrays = parse_vtk(xml);
    ASSERT_TRUE(arrays.count("Points"));
    ASSERT_TRUE(arrays.count("velocity"));
    const auto& c = P.core();
    for (std::size_t i = 0; i < P.size(); ++i) {
      ASSERT_EQ(element<float>(arrays.at("Points"), 3 * i + 1), P.f32(c.y)[i]);
      ASSERT_EQ(element<float>(arrays.at("velocity"), 3 * i + 2), P.f32(c.vz)[i]);
      ASSERT_EQ(element<int32_t>(arrays.at("connectivity"), i), static_cast<int32_t>(i));
    }
    for (AttrId a = 0; a < P.attributes().size(); ++a) {
      const AttrInfo& info = P.attributes()[a];
      if (!info.exported || a == c.x || a == c.y || a == c.z) {
        EXPECT_EQ(arrays.count(info.name), 0u) << info.name;
        continue;
      }
      ASSERT_EQ(arrays.count(info.name), 1u) << info.name;
      const VtkArray& arr = arrays.at(info.name);
      for (std::size_t i = 0; i < P.size(); ++i) {
        switch (info.type) {
          case AttrType::f32: ASSERT_EQ(arr.type, "Float32"); ASSERT_EQ(element<float>(arr, i), P.f32(a)[i]); break;
          case AttrType::u32: ASSERT_EQ(arr.type, "UInt32"); ASSERT_EQ(element<uint32_t>(arr, i), P.u32(a)[i]); break;
          case AttrType::u8: ASSERT_EQ(arr.type, "UInt8"); ASSERT_EQ(element<uint8_t>(arr, i), P.u8(a)[i]); break;
        }
      }
    }
    if (kind == VtkKind::unstructured) {
      ASSERT_TRUE(arrays.count("types"));
      EXPECT_EQ(element<uint8_t>(arrays.at("types"), P.size() - 1), 1);  // VTK_VERTEX
    }
  }
}

TEST(Export, PvdListsEveryFrameFileWithItsTime) {
  const SceneDef scene = test::scene_from(kScene);
  World w(test::compiled(scene));
  const auto dir = test::temp_dir("export-pvd");
  ExportDef e;
  e.vtk = true;
  for (int f : {0, 2, 1}) ASSERT_FALSE(export_frame(w.particles(), scene, e, dir.string(), f));
  const std::string pvd = test::read_text(dir / "vtk" / "frames.pvd");
  const auto first = pvd.find("timestep=\"0\" part=\"0\" file=\"frame_00000.vtp\"");
  const auto second = pvd.find("timestep=\"0.05\" part=\"0\" file=\"frame_00001.vtp\"");
  const auto third = pvd.find("timestep=\"0.1\" part=\"0\" file=\"frame_00002.vtp\"");
  ASSERT_NE(first, std::string::npos) << pvd;
  ASSERT_NE(second, std::string::npos) << pvd;
  ASSERT_NE(third, std::string::npos) << pvd;
  EXPECT_LT(first, second);
  EXPECT_LT(second, third);
  EXPECT_TRUE(std::filesystem::exists(dir / "vtk" / "frame_00002.vtp"));
}

TEST(Export, VdbReadsBackAsTheSplattedGridInWorldMetres) {
  const SceneDef scene = test::scene_from(kScene);
  World w(test::compiled(scene));
  ASSERT_FALSE(w.step(2e-3));
  const auto dir = test::temp_dir("export-vdb");
  ExportDef e;
  e.vdb = true;
  e.voxel = 0.02f;
  ASSERT_FALSE(export_frame(w.particles(), scene, e, dir.string(), 3));
  SplatOptions opt;
  opt.voxel = e.voxel;
  const VolumeGrid g = splat(w.particles(), scene, opt);

  openvdb::initialize();
  openvdb::io::File file((dir / "vdb" / "frame_00003.vdb").string());
  file.open();
  auto density = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("density"));
  auto temperature = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("temperature"));
  auto velocity = openvdb::gridPtrCast<openvdb::Vec3SGrid>(file.readGrid("velocity"));
  file.close();
  ASSERT_TRUE(density && temperature && velocity);
  EXPECT_EQ(density->getGridClass(), openvdb::GRID_FOG_VOLUME);
  EXPECT_DOUBLE_EQ(temperature->background(), scene.ambient.temperature);

  // Every voxel of the grid, stored or not, reads back as splatted.
  auto d = density->getConstAccessor();
  auto t = temperature->getConstAccessor();
  auto v = velocity->getConstAccessor();
  std::size_t stored = 0;
  double mass = 0;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t n = g.index(i, j, k);
        const openvdb::Coord ijk(i, j, k);
        ASSERT_EQ(d.getValue(ijk), g.density[n]);
        ASSERT_EQ(t.getValue(ijk), g.temperature[n]);
        ASSERT_EQ(v.getValue(ijk).y(), g.vy[n]);
        stored += d.isValueOn(ijk) ? 1 : 0;
        mass += d.getValue(ijk);
      }
    }
  }
  EXPECT_GT(stored, 100u);
  EXPECT_LT(stored, g.size());  // sparse: only where the smoke is
  // Index (i, j, k) lands on the voxel's centre in world metres.
  const openvdb::Vec3d at = density->indexToWorld(openvdb::Vec3d(3, 4, 5));
  const Vec3 c = g.center(3, 4, 5);
  EXPECT_NEAR(at.x(), c.x, 1e-6);
  EXPECT_NEAR(at.y(), c.y, 1e-6);
  EXPECT_NEAR(at.z(), c.z, 1e-6);
  EXPECT_NEAR(density->voxelSize().x(), 0.02, 1e-7);
  // And the smoke's mass is all there.
  double aerosol = 0;
  const Particles& P = w.particles();
  for (std::size_t i = 0; i < P.size(); ++i) {
    aerosol += static_cast<double>(P.f32(P.find("mass"))[i]) * P.f32(P.find("aerosol_smoke"))[i];
  }
  EXPECT_NEAR(mass * 0.02 * 0.02 * 0.02 / aerosol, 1.0, 0.02);
}


namespace fs = std::filesystem;

std::string scene_with_export(const std::string& exports, int frames) {
  json j = json::parse(kScene);
  j["output"]["frames"] = frames;
  if (!exports.empty()) j["output"]["export"] = json::parse(exports);
  return j.dump();
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Export, RunWritesTheExportsItsSceneAsksForEveryNthFrameAndTheLast) {
  const auto dir = test::temp_dir("export-run");
  test::write_text(dir / "s.json", scene_with_export(R"({"vdb": true, "vtk": true, "vtk_format": "vtu", "every": 2})", 5));
  auto r = test::run_cli("run " + (dir / "s.json").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(names_in(dir / "out" / "vdb"),
            (std::vector<std::string>{"frame_00000.vdb", "frame_00002.vdb", "frame_00004.vdb", "frame_00005.vdb"}));
  EXPECT_EQ(names_in(dir / "out" / "vtk"), (std::vector<std::string>{"frame_00000.vtu", "frame_00002.vtu",
                                                                     "frame_00004.vtu", "frame_00005.vtu", "frames.pvd"}));
  const std::string pvd = test::read_text(dir / "out" / "vtk" / "frames.pvd");
  EXPECT_NE(pvd.find("timestep=\"0.25\" part=\"0\" file=\"frame_00005.vtu\""), std::string::npos) << pvd;
  // The summary names them.
  EXPECT_NE(r.out.find("/vdb/*.vdb"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("/vtk/frames.pvd"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("/render/"), std::string::npos) << r.out;

  // A shorter run into the same folder, without exports, leaves none of them.
  test::write_text(dir / "s.json", scene_with_export("", 2));
  r = test::run_cli("run " + (dir / "s.json").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "vdb"));
  EXPECT_FALSE(fs::exists(dir / "out" / "vtk"));
  EXPECT_EQ(r.out.find("/vtk/"), std::string::npos) << r.out;
}

TEST(Export, ExportCommandWritesAFinishedRunsFramesAsAsked) {
  const auto dir = test::temp_dir("export-cli");
  test::write_text(dir / "s.json", scene_with_export("", 4));
  auto r = test::run_cli("run " + (dir / "s.json").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_cli("export " + (dir / "out").string() + " --format vdb --format vtp --frames 1:3 --every 2 --voxel 0.03");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("exported 1 frames"), std::string::npos) << r.out;
  EXPECT_EQ(names_in(dir / "out" / "vdb"), (std::vector<std::string>{"frame_00002.vdb"}));
  EXPECT_EQ(names_in(dir / "out" / "vtk"), (std::vector<std::string>{"frame_00002.vtp", "frames.pvd"}));
  openvdb::initialize();
  openvdb::io::File file((dir / "out" / "vdb" / "frame_00002.vdb").string());
  file.open();
  EXPECT_NEAR(file.readGrid("density")->voxelSize().x(), 0.03, 1e-7);
  file.close();
  // Into another folder, every frame.
  r = test::run_cli("export " + (dir / "out").string() + " --format vtu --out " + (dir / "elsewhere").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(names_in(dir / "elsewhere" / "vtk").size(), 6u);
}

TEST(Export, ExportCommandRefusesBadArgumentsWithOneLineAndExitCode) {
  const auto dir = test::temp_dir("export-bad");
  test::write_text(dir / "s.json", scene_with_export("", 1));
  auto r = test::run_cli("run " + (dir / "s.json").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string run = (dir / "out").string();
  struct Case {
    std::string args, says;
    int code;
  };
  test::write_text(dir / "file", "x");
  for (const Case& c : std::vector<Case>{
           {"export " + run + " --format obj", "--format", 2},
           {"export " + run, "--format", 2},
           {"export " + dir.string() + " --format vdb", "scene.resolved.json", 2},
           {"export " + run + " --format vdb --frames 5:2", "--frames", 2},
           {"export " + run + " --format vdb --frames 7:9", "no frame", 2},
           {"export " + run + " --format vdb --out " + (dir / "file").string(), "file", 4},
       }) {
    r = test::run_cli(c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace wisp
