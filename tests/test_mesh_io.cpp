// Mesh files: what the OBJ and STL readers accept, and that every damaged
// file is refused with the file and the line or triangle of the damage.
#include <gtest/gtest.h>

#include <cstring>

#include "support.h"
#include "wisp/mesh.h"

namespace wisp {
namespace {

// A unit cube as six quads, corners 1..8; faces wind counter-clockwise from outside.
const char* kCubeObj = R"(# a cube
o cube
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
vn 0 0 1
vt 0 0
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
)";

// Six times the volume enclosed by the mesh: positive for outward winding.
double volume6(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    v += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
  }
  return v;
}

TEST(ObjReader, ReadsACubeOfQuadsAsTwelveOutwardTriangles) {
  auto m = parse_obj(kCubeObj, "cube.obj");
  ASSERT_TRUE(m.ok()) << m.error().text();
  EXPECT_EQ(m->vertices.size(), 8u);
  EXPECT_EQ(m->triangles.size(), 12u);
  EXPECT_NEAR(volume6(*m), 6.0, 1e-6);
  EXPECT_EQ(m->vertices[6], Vec3(1, 1, 1));
}

TEST(ObjReader, ReadsSlashedAndNegativeReferencesCrlfAndColours) {
  const std::string text =
      "v 0 0 0 1 0 0\r\nv 1 0 0 0 1 0\r\nv 0 1 0 0 0 1\r\nv +0 0 1\r\n"
      "f 1/1/1 2//1 3/2\r\nf -4 -2 -1\r\n";
  auto m = parse_obj(text, "t.obj");
  ASSERT_TRUE(m.ok()) << m.error().text();
  ASSERT_EQ(m->triangles.size(), 2u);
  EXPECT_EQ(m->triangles[0], (std::array<uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(m->triangles[1], (std::array<uint32_t, 3>{0, 2, 3}));
}

TEST(ObjReader, AcceptsAFaceNamingAVertexWrittenAfterIt) {
  auto m = parse_obj("v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n", "t.obj");
  ASSERT_TRUE(m.ok()) << m.error().text();
  EXPECT_EQ(m->triangles.size(), 1u);
}

struct BadObj {
  const char* text;
  const char* where;
  const char* says;
};

TEST(ObjReader, RefusesDamageNamingTheLine) {
  const BadObj cases[] = {
      {"v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n", "bad.obj:2", "\"zero\" is not a finite number"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "bad.obj:4", "vertex 4 does not exist"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "bad.obj:4", "\"0\" is not a vertex number"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x/1\n", "bad.obj:4", "\"x/1\" is not a vertex number"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 -4 3\n", "bad.obj:4", "reaches before the first vertex"},
      {"v 0 0 0\nv 1 0\n", "bad.obj:2", "needs 3 coordinates"},
      {"v 0 0 0\nv 1 0 0\nf 1 2\n", "bad.obj:3", "at least 3 vertices"},
      {"v 0 0 0\nv 1 0 nan\n", "bad.obj:2", "not a finite number"},
      {"v 0 0 0\nv 1e39 0 0\n", "bad.obj:2", "not a finite number"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\n", "bad.obj", "has no faces"},
      {"", "bad.obj", "has no faces"},
  };
  for (const BadObj& c : cases) {
    auto m = parse_obj(c.text, "bad.obj");
    ASSERT_FALSE(m.ok()) << c.text;
    EXPECT_EQ(m.error().kind, Error::Kind::invalid_input);
    EXPECT_EQ(m.error().where, c.where) << c.text;
    EXPECT_NE(m.error().message.find(c.says), std::string::npos) << m.error().text();
  }
}

// The cube again, as STL: twelve triangles of three corners each.
std::vector<std::array<Vec3, 3>> cube_triangles() {
  auto m = parse_obj(kCubeObj, "cube.obj");
  std::vector<std::array<Vec3, 3>> out;
  for (const auto& t : m->triangles) out.push_back({m->vertices[t[0]], m->vertices[t[1]], m->vertices[t[2]]});
  return out;
}

std::string ascii_stl(const std::vector<std::array<Vec3, 3>>& tris) {
  std::string s = "solid cube\n";
  for (const auto& t : tris) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (const Vec3& p : t) s += "      vertex " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid cube\n";
}

std::string binary_stl(const std::vector<std::array<Vec3, 3>>& tris, const char* header = "binary cube") {
  std::string s(80, '\0');
  std::memcpy(s.data(), header, std::strlen(header));
  const auto n = static_cast<uint32_t>(tris.size());
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float rec[12] = {0, 0, 0, t[0].x, t[0].y, t[0].z, t[1].x, t[1].y, t[1].z, t[2].x, t[2].y, t[2].z};
    s.append(reinterpret_cast<const char*>(rec), sizeof rec);
    s.append(2, '\0');
  }
  return s;
}

TEST(StlReader, ReadsAsciiAndBinaryAlikeMergingSharedCorners) {
  for (const std::string& bytes : {ascii_stl(cube_triangles()), binary_stl(cube_triangles()),
                                   binary_stl(cube_triangles(), "solid but binary")}) {
    auto m = parse_stl(bytes, "cube.stl");
    ASSERT_TRUE(m.ok()) << m.error().text();
    EXPECT_EQ(m->vertices.size(), 8u);
    EXPECT_EQ(m->triangles.size(), 12u);
    EXPECT_NEAR(volume6(*m), 6.0, 1e-6);
  }
}

TEST(StlReader, RefusesACutShortBinaryFile) {
  std::string bytes = binary_stl(cube_triangles());
  bytes.resize(bytes.size() - 30);
  auto m = parse_stl(bytes, "cut.stl");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().where, "cut.stl");
  EXPECT_NE(m.error().message.find("cut short"), std::string::npos) << m.error().text();
}

TEST(StlReader, RefusesANonFiniteBinaryCornerNamingTheTriangle) {
  auto tris = cube_triangles();
  tris[4][1].y = std::numeric_limits<float>::quiet_NaN();
  auto m = parse_stl(binary_stl(tris), "nan.stl");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().where, "nan.stl: triangle 5");
}

TEST(StlReader, RefusesDamagedAsciiNamingTheLine) {
  const std::string good = ascii_stl(cube_triangles());
  // Line 5 is the first triangle's second vertex.
  std::string bad_number = good;
  const auto at = bad_number.find("vertex", bad_number.find("vertex") + 1);
  bad_number.replace(at, 6, "vertex 1 2 three #");
  const std::pair<std::string, std::string> cases[] = {
      {bad_number, "cut.stl:5"},
      {good.substr(0, good.size() / 2), ""},  // cut inside the facets: the line is the last one read
      {"solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n endloop\n", "cut.stl:6"},
      {"solid x\nendsolid x\n", "cut.stl"},
      {"", "cut.stl"},
  };
  for (const auto& [text, where] : cases) {
    auto m = parse_stl(text, "cut.stl");
    ASSERT_FALSE(m.ok()) << text;
    if (!where.empty()) {
      EXPECT_EQ(m.error().where, where) << m.error().text();
    }
    EXPECT_EQ(m.error().where.rfind("cut.stl", 0), 0u);
  }
}

TEST(MeshFile, ReadsByExtensionAndRefusesWhatIsNotAMesh) {
  const auto dir = test::temp_dir("mesh-file");
  test::write_text(dir / "cube.OBJ", kCubeObj);
  test::write_text(dir / "cube.stl", binary_stl(cube_triangles()));
  test::write_text(dir / "cube.ply", "ply\n");
  auto obj = load_mesh_file((dir / "cube.OBJ").string());
  ASSERT_TRUE(obj.ok()) << obj.error().text();
  auto stl = load_mesh_file((dir / "cube.stl").string());
  ASSERT_TRUE(stl.ok()) << stl.error().text();
  EXPECT_EQ(obj->triangles.size(), stl->triangles.size());

  auto missing = load_mesh_file((dir / "nothing.obj").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no such mesh file"), std::string::npos);
  auto ply = load_mesh_file((dir / "cube.ply").string());
  ASSERT_FALSE(ply.ok());
  EXPECT_NE(ply.error().message.find(".obj or .stl"), std::string::npos);
}

}  // namespace
}  // namespace wisp
