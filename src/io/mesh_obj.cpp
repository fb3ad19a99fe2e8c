// Wavefront OBJ, read strictly. The common readers take a coordinate they
// cannot parse as zero, which turns a damaged file into a wrong collider; a
// simulation that trusts its boundaries must refuse such a file instead, and
// say where the damage is.
#include <charconv>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "io/mesh_text.h"
#include "wisp/mesh.h"

namespace wisp {
namespace {

struct PendingFace {
  std::array<int64_t, 3> index;  // 1-based as written; resolved once every vertex is known
  std::size_t line;
};

// The vertex index of a face reference "v", "v/vt", "v//vn" or "v/vt/vn".
bool parse_vertex_ref(std::string_view ref, int64_t& index) {
  const std::string_view v = ref.substr(0, ref.find('/'));
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), index);
  return ec == std::errc() && end == v.data() + v.size() && index != 0;
}

}  // namespace

Expected<TriangleMesh> parse_obj(std::string_view text, std::string_view origin) {
  auto fail = [&](std::size_t line, std::string message) {
    return Error{Error::Kind::invalid_input, fmt::format("{}:{}", origin, line), std::move(message)};
  };
  if (text.size() > kMaxMeshFileBytes) {
    return Error{Error::Kind::invalid_input, std::string(origin),
                 fmt::format("is larger than the {} MB a mesh may be", kMaxMeshFileBytes >> 20)};
  }
  TriangleMesh mesh;
  std::vector<PendingFace> faces;
  TextLines lines(text);
  std::vector<std::string_view> tokens;
  while (lines.next(tokens)) {
    if (tokens.empty()) continue;
    const std::string_view op = tokens[0];
    if (op == "v") {
      // x y z, then an optional w or an r g b colour that some writers add.
      if (tokens.size() < 4 || tokens.size() > 8) {
        return fail(lines.line(), fmt::format("a vertex needs 3 coordinates, this one has {}", tokens.size() - 1));
      }
      float c[3];
      for (int k = 0; k < 3; ++k) {
        if (!parse_finite(tokens[k + 1], c[k])) {
          return fail(lines.line(), fmt::format("vertex coordinate \"{}\" is not a finite number", tokens[k + 1]));
        }
      }
      mesh.vertices.push_back({c[0], c[1], c[2]});
    } else if (op == "f") {
      if (tokens.size() < 4) {
        return fail(lines.line(), fmt::format("a face needs at least 3 vertices, this one has {}", tokens.size() - 1));
      }
      std::vector<int64_t> refs(tokens.size() - 1);
      for (std::size_t k = 0; k < refs.size(); ++k) {
        if (!parse_vertex_ref(tokens[k + 1], refs[k])) {
          return fail(lines.line(), fmt::format("face vertex \"{}\" is not a vertex number (1, 2, ... or -1, -2, ...)",
                                                tokens[k + 1]));
        }
        // Negative indices count back from the latest vertex, so they resolve now.
        if (refs[k] < 0) {
          refs[k] += static_cast<int64_t>(mesh.vertices.size()) + 1;
          if (refs[k] < 1) {
            return fail(lines.line(), fmt::format("face vertex {} reaches before the first vertex", tokens[k + 1]));
          }
        }
      }
      if (faces.size() + refs.size() - 2 > kMaxMeshTriangles) {
        return fail(lines.line(), fmt::format("the mesh has more than the {} triangles a mesh may have", kMaxMeshTriangles));
      }
      for (std::size_t k = 1; k + 1 < refs.size(); ++k) faces.push_back({{refs[0], refs[k], refs[k + 1]}, lines.line()});
    }
    // Everything else (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) has no bearing on the solid.
  }
  if (faces.empty()) return Error{Error::Kind::invalid_input, std::string(origin), "has no faces (f lines)"};
  const auto n = static_cast<int64_t>(mesh.vertices.size());
  mesh.triangles.reserve(faces.size());
  for (const PendingFace& f : faces) {
    std::array<uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      if (f.index[k] > n) {
        return fail(f.line, fmt::format("face vertex {} does not exist: the file has {} vertices", f.index[k], n));
      }
      t[k] = static_cast<uint32_t>(f.index[k] - 1);
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

}  // namespace wisp
