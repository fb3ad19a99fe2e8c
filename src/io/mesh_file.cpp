// Reading a mesh file: the checks that come before its format's reader.
#include <algorithm>
#include <filesystem>

#include "io/input_file.h"
#include "wisp/mesh.h"

namespace wisp {

Expected<TriangleMesh> load_mesh_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".obj" && ext != ".stl") {
    return Error{Error::Kind::invalid_input, path, "is not a mesh wisp reads: expected a .obj or .stl file"};
  }
  auto bytes = read_input_file(path, "mesh file", "a mesh file", kMaxMeshFileBytes);
  if (!bytes) return bytes.error();
  return ext == ".obj" ? parse_obj(*bytes, path) : parse_stl(*bytes, path);
}

}  // namespace wisp
