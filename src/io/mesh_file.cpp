// Reading a mesh file: the checks that come before its format's reader.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "wisp/mesh.h"

namespace wisp {

Expected<TriangleMesh> load_mesh_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".obj" && ext != ".stl") {
    return Error{Error::Kind::invalid_input, path, "is not a mesh wisp reads: expected a .obj or .stl file"};
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{Error::Kind::invalid_input, path, "no such mesh file"};
  if (std::filesystem::is_directory(path, ec)) {
    return Error{Error::Kind::invalid_input, path, "is a folder, expected a mesh file"};
  }
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxMeshFileBytes) {
    return Error{Error::Kind::invalid_input, path,
                 fmt::format("is {:.1f} MB; a mesh file is at most {} MB", static_cast<double>(size) / 1048576.0,
                             kMaxMeshFileBytes >> 20)};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{Error::Kind::invalid_input, path, "cannot be read (permissions?)"};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ext == ".obj" ? parse_obj(ss.str(), path) : parse_stl(ss.str(), path);
}

}  // namespace wisp
