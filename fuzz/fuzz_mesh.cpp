// Fuzz target: the OBJ and STL readers, both on every input. A mesh that
// loads has only finite vertices and triangles whose indices exist; a refusal
// names the file.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "wisp/mesh.h"

namespace {

void check(const wisp::Expected<wisp::TriangleMesh>& mesh, std::string_view origin) {
  if (!mesh) {
    if (mesh.error().where.rfind(origin, 0) != 0 || mesh.error().message.empty()) std::abort();
    return;
  }
  if (mesh->triangles.empty()) std::abort();
  for (const wisp::Vec3& v : mesh->vertices) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) std::abort();
  }
  for (const auto& t : mesh->triangles) {
    for (uint32_t i : t) {
      if (i >= mesh->vertices.size()) std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  check(wisp::parse_obj(bytes, "fuzz.obj"), "fuzz.obj");
  check(wisp::parse_stl(bytes, "fuzz.stl"), "fuzz.stl");
  return 0;
}
