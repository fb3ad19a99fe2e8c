#pragma once
// Triangle meshes read from OBJ and STL files, for colliders. The readers are
// strict: a coordinate that is not a number, a face that names a vertex the
// file does not have, or a file that ends inside a triangle is an error that
// names the file and the line (OBJ, ASCII STL) or the triangle (binary STL),
// never a silent zero. Sizes are bounded (kMaxMeshFileBytes, kMaxMeshTriangles)
// so that a hostile file cannot exhaust memory.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "wisp/error.h"
#include "wisp/vec3.h"

namespace wisp {

struct TriangleMesh {
  std::vector<Vec3> vertices;                    // m, in the file's frame
  std::vector<std::array<uint32_t, 3>> triangles;  // indices into vertices, counter-clockwise seen from outside
};

constexpr std::size_t kMaxMeshFileBytes = std::size_t{256} << 20;
constexpr std::size_t kMaxMeshTriangles = 4'000'000;

// Wavefront OBJ: `v x y z [w]` and `f a b c ...` (a polygon is fanned into
// triangles; indices may be v, v/vt, v//vn or v/vt/vn, negative ones count
// back from the last vertex). Every other statement (vt, vn, g, o, s, usemtl,
// mtllib, l, p, ...) is read past. `origin` names the text in errors.
Expected<TriangleMesh> parse_obj(std::string_view text, std::string_view origin = "<string>");
// STL, binary or ASCII (told apart by the binary header's triangle count
// matching the size, since some binary files also begin with "solid").
Expected<TriangleMesh> parse_stl(std::string_view bytes, std::string_view origin = "<string>");
// Reads a .obj or .stl file (by its extension, case-insensitive).
Expected<TriangleMesh> load_mesh_file(const std::string& path);

}  // namespace wisp
